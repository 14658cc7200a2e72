//! The packed plant FMU (target/fmu/plant.fmu) through the workspace's importer: it computes exactly
//! what the cell model computes, cuts the links a scripted knife passes, saves and restores its
//! state bit-identically, refuses bad input naming the variable and recovers after fmi2Reset, and
//! refuses a missing or foreign modal file.

use crate::common;

use common::{cell, computed_torque, gravity, layers_above, meat_energy_by_definition, KnifeScript};
use fmi2::export::{Context, FmuModel};
use fmi2::import::{Fmu, Instance};
use fmi2::model_description::{Causality, ScalarVariable, Variability, VariableKind};
use lwr::Vector7;
use plant::cell::CellParams;

struct Plant {
    inst: Instance,
    log: common::Messages,
    vr: std::collections::HashMap<String, u32>,
    /// Every Real output, in value-reference order.
    real_outputs: Vec<u32>,
}

impl Plant {
    fn new() -> Self {
        Self::with(&[])
    }

    /// Instantiated and initialized with the given Real parameters.
    fn with(params: &[(&str, f64)]) -> Self {
        let mut p = Self::instantiated();
        p.init_with(params);
        p
    }

    /// Instantiated, not initialized.
    fn instantiated() -> Self {
        let fmu = Fmu::load(common::plant_fmu()).expect("the FMU loads");
        let (inst, log, vr) = common::instantiate_logged(&fmu);
        let real_outputs = (fmu.model_description().variables.iter())
            .filter(|v| v.causality == Causality::Output && matches!(v.kind, VariableKind::Real { .. }))
            .map(|v| v.value_reference)
            .collect();
        Self { inst, log, vr, real_outputs }
    }

    fn init(&mut self) {
        self.init_with(&[]);
    }

    fn init_with(&mut self, params: &[(&str, f64)]) {
        self.inst.setup_experiment(None, 0.0, None).expect("setup");
        for (name, value) in params {
            self.inst.set_real(&[self.vr[*name]], &[*value]).expect("parameter");
        }
        self.inst.enter_initialization_mode().expect("init");
        self.inst.exit_initialization_mode().expect("exit init");
    }

    fn vrs(&self, name: &str, n: usize) -> Vec<u32> {
        (1..=n).map(|i| self.vr[&format!("{name}[{i}]")]).collect()
    }

    fn reals(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        self.inst.get_real(vrs, &mut out).expect("get");
        out
    }

    fn arm(&mut self, name: &str) -> Vector7 {
        let v = self.vrs(name, 7);
        Vector7::from_vec(self.reals(&v))
    }

    fn set_tau(&mut self, robot: &str, tau: &Vector7) {
        let v = self.vrs(&format!("{robot}.tau"), 7);
        self.inst.set_real(&v, tau.as_slice()).expect("set tau");
    }

    fn links_intact(&mut self) -> i32 {
        let mut n = [0];
        self.inst.get_integer(&[self.vr["links_intact"]], &mut n).expect("get");
        n[0]
    }

    /// Step `i` (1 ms) of a scripted knife path: the cutter tracks `script` by computed torque, the
    /// puller holds itself against gravity.
    fn knife_step(&mut self, script: &KnifeScript, mc: &lwr::Model, mp: &lwr::Model, i: usize) {
        let t = i as f64 * 1e-3;
        let (q, qd, pq) = (self.arm("cutter.q"), self.arm("cutter.qd"), self.arm("puller.q"));
        let (q_des, qd_des) = script.desired(t);
        self.set_tau("cutter", &computed_torque(mc, &q, &qd, &q_des, &qd_des));
        self.set_tau("puller", &gravity(mp, &pq));
        self.inst.do_step(t, 1e-3, true).expect("step");
    }

    /// Every Real output, in value-reference order.
    fn all_outputs(&mut self) -> Vec<f64> {
        let vrs = self.real_outputs.clone();
        self.reals(&vrs)
    }
}

#[test]
fn the_fmu_computes_what_the_cell_model_computes() {
    let mut p = Plant::new();
    let mut c = cell(CellParams::default());
    for i in 0..100 {
        p.inst.do_step(i as f64 * 1e-3, 1e-3, true).expect("step");
        c.advance(1e-3).expect("finite");
    }
    for (name, q) in
        [("cutter.q", c.state().cutter.q), ("puller.q", c.state().puller.q), ("puller.qd", c.state().puller.qd)]
    {
        let f = p.arm(name);
        assert!((f - q).amax() <= 1e-12, "{name}: FMU {f} vs model {q}");
    }
    let w = c.sensor_wrench();
    let fw = p.reals(&p.vrs("puller.wrench", 6));
    for i in 0..6 {
        assert!((fw[i] - w[i]).abs() <= 1e-9 * (1.0 + w[i].abs()), "wrench[{i}]: {} vs {}", fw[i], w[i]);
    }
    // the sagging puller loads the meat: the FMU's energy is the cell's, and its definition
    let e = p.reals(&[p.vr["meat.energy"]])[0];
    let (model, by_definition) = (c.meat_energy(), meat_energy_by_definition(&c));
    assert!(e > 0.0 && (e - model).abs() <= 1e-9 * model, "meat.energy {e} vs the cell's {model} J");
    assert!((e - by_definition).abs() <= 1e-6 * by_definition, "meat.energy {e} vs {by_definition} J by definition");
}

/// The scripted knife pass at depth 0.35 m (3 s at 1 ms): links intact after each step, and each link's
/// flag at the end.
fn scripted_pass(p: &mut Plant) -> (Vec<i32>, Vec<bool>) {
    let c = cell(CellParams::default());
    let (mc, mp) = (c.cutter_model().clone(), c.puller_model().clone());
    let q_home = p.arm("cutter.q");
    let script = KnifeScript::cut_at(&mc, &q_home, 0.35);
    let mut intact_over_time = vec![];
    for i in 0..3000 {
        p.knife_step(&script, &mc, &mp, i);
        intact_over_time.push(p.links_intact());
    }
    let vrs: Vec<u32> = (1..=130).map(|k| p.vr[&format!("link[{k}].intact")]).collect();
    let mut intact = vec![false; 130];
    p.inst.get_boolean(&vrs, &mut intact).expect("get");
    (intact_over_time, intact)
}

#[test]
fn a_scripted_knife_path_at_depth_0_35_cuts_exactly_the_top_two_layers() {
    let mut p = Plant::new();
    let (intact_over_time, intact) = scripted_pass(&mut p);
    let expected = layers_above(0.35);
    for k in 0..130 {
        assert_eq!(intact[k], !expected[k], "link {} (column {}, layer {})", k + 1, k / 10 + 1, k % 10 + 1);
    }
    assert_eq!(p.links_intact(), 104);
    // links_intact drops monotonically, column by column, while the knife passes
    assert!(intact_over_time.windows(2).all(|w| w[1] <= w[0]));
    assert_eq!(intact_over_time[999], 130, "nothing is cut before the knife reaches the block");
    let knife = p.reals(&[p.vr["knife.x"], p.vr["knife.y"], p.vr["knife.z"]]);
    assert!((knife[2] - 0.40).abs() < 2e-3, "the knife rose back: {knife:?}");
}

/// The paper's instantaneous cut test (eqs. 3–6, `cut_test = 1`) cuts the links the default swept test
/// cuts when the knife is slow: here about 0.2 mm per internal step, against the 2 mm tolerance d.
#[test]
fn the_papers_instantaneous_test_cuts_what_the_swept_test_cuts_on_a_slow_knife() {
    let pass = |cut_test: i32, tolerance: f64| {
        let mut p = Plant::instantiated();
        p.inst.setup_experiment(None, 0.0, None).expect("setup");
        p.inst.set_integer(&[p.vr["cut_test"]], &[cut_test]).expect("cut_test is a parameter");
        p.inst.set_real(&[p.vr["cut_tolerance"]], &[tolerance]).expect("cut_tolerance is a parameter");
        p.inst.enter_initialization_mode().expect("init");
        p.inst.exit_initialization_mode().expect("exit init");
        scripted_pass(&mut p)
    };
    let (swept, instantaneous) = (pass(0, 2e-3), pass(1, 2e-3));
    assert_eq!(swept.0.last(), Some(&104), "the swept test cuts the top two layers");
    assert_eq!(swept.1, instantaneous.1, "the same links cut by both tests");
    // the instantaneous test is the one that ran: with a 1 µm tolerance it misses links the knife passes
    let (missed, _) = pass(1, 1e-6);
    assert!(missed.last().is_some_and(|&n| n > 104), "{:?} links intact", missed.last());
}

/// Sets a parameter to its start value.
fn set_start(p: &mut Plant, v: &ScalarVariable) -> Result<(), fmi2::import::ImportError> {
    let vr = [v.value_reference];
    match &v.kind {
        VariableKind::Real { start: Some(s), .. } => p.inst.set_real(&vr, &[*s]),
        VariableKind::Integer { start: Some(s), .. } => p.inst.set_integer(&vr, &[*s]),
        VariableKind::Boolean { start: Some(s) } => p.inst.set_boolean(&vr, &[*s]),
        VariableKind::String { start: Some(s) } => p.inst.set_string(&vr, &[s.as_str()]),
        _ => Ok(()),
    }
}

/// The plant's parameters are declared fixed: each is accepted before initialization and refused after
/// it with a message naming it, and the refusals leave the instance stepping.
#[test]
fn fixed_parameters_are_accepted_before_initialization_and_refused_after() {
    let fmu = Fmu::load(common::plant_fmu()).expect("the FMU loads");
    let params: Vec<ScalarVariable> =
        fmu.model_description().variables.iter().filter(|v| v.causality == Causality::Parameter).cloned().collect();
    assert!(params.len() >= 29, "{} parameters", params.len());
    let mut p = Plant::instantiated();
    p.inst.setup_experiment(None, 0.0, None).expect("setup");
    for v in &params {
        assert_eq!(v.variability, Variability::Fixed, "{}", v.name);
        set_start(&mut p, v).unwrap_or_else(|e| panic!("{} refused before initialization: {e}", v.name));
    }
    p.inst.enter_initialization_mode().expect("init");
    p.inst.exit_initialization_mode().expect("exit init");
    for v in &params {
        assert!(set_start(&mut p, v).is_err(), "{} accepted after initialization", v.name);
        let last = p.log.lock().expect("log").last().cloned().unwrap_or_default();
        assert!(last.contains(&format!("`{}`", v.name)) && last.contains("cannot be set"), "{}: {last}", v.name);
    }
    p.inst.do_step(0.0, 1e-3, true).expect("steps after the refusals");
}

#[test]
fn an_fmu_state_saved_mid_run_continues_bit_identically() {
    let c = cell(CellParams::default());
    let mp = c.puller_model().clone();
    let drive = |p: &mut Plant, from: usize, to: usize| {
        let mut outputs = vec![];
        for i in from..to {
            let q = p.arm("puller.q");
            p.set_tau("puller", &(gravity(&mp, &q) + Vector7::from_element(0.3)));
            p.set_tau("cutter", &Vector7::from_element(-0.2));
            p.inst.do_step(i as f64 * 1e-3, 1e-3, true).expect("step");
            outputs.extend(p.all_outputs().iter().map(|x| x.to_bits()));
        }
        outputs
    };
    // The perfect camera, and a noisy one that drops frames and publishes them two frames late (saved with
    // frames held back and its random streams part-way).
    let noisy = [("camera_period", 0.01), ("camera_noise", 1e-3), ("camera_dropout", 0.3), ("camera_latency", 0.02)];
    for params in [&[][..], &noisy[..]] {
        let mut p = Plant::with(params);
        drive(&mut p, 0, 55);
        let state = p.inst.get_fmu_state().expect("get state");
        let bytes = p.inst.serialize_fmu_state(&state).expect("serialize");
        let reference = drive(&mut p, 55, 100);
        // restore in place
        p.inst.set_fmu_state(&state).expect("set state");
        assert!(reference == drive(&mut p, 55, 100), "{params:?}: restored in place");
        // restore from the serialized bytes into a fresh instance (default parameters: the state carries them)
        let mut q = Plant::new();
        let s2 = q.inst.deserialize_fmu_state(&bytes).expect("deserialize");
        q.inst.set_fmu_state(&s2).expect("set state");
        assert!(reference == drive(&mut q, 55, 100), "{params:?}: restored into a fresh instance");
    }
}

/// Saved while the knife is cutting (links already cut, more to come), restored in place and into
/// a fresh instance from the serialized bytes: every output, the meat's energy included (it reads
/// the link matrix, which the state must carry since cuts downdate it), continues bit for bit.
#[test]
fn an_fmu_state_saved_between_cuts_continues_bit_identically() {
    let mut p = Plant::new();
    let c = cell(CellParams::default());
    let (mc, mp) = (c.cutter_model().clone(), c.puller_model().clone());
    let script = KnifeScript::cut_at(&mc, &p.arm("cutter.q"), 0.35);
    let drive = |p: &mut Plant, from: usize, to: usize| (from..to).for_each(|i| p.knife_step(&script, &mc, &mp, i));
    drive(&mut p, 0, 1600);
    let cut_at_save = 130 - p.links_intact();
    let state = p.inst.get_fmu_state().expect("get state");
    let bytes = p.inst.serialize_fmu_state(&state).expect("serialize");
    drive(&mut p, 1600, 2200);
    let cut_after = 130 - p.links_intact();
    assert!(
        cut_at_save > 0 && cut_after > cut_at_save,
        "links cut before the save ({cut_at_save}) and after it ({cut_after})"
    );
    let reference: Vec<u64> = p.all_outputs().iter().map(|x| x.to_bits()).collect();
    p.inst.set_fmu_state(&state).expect("set state");
    drive(&mut p, 1600, 2200);
    let same = |a: &[u64], b: Vec<f64>| a.iter().zip(&b).position(|(x, y)| *x != y.to_bits());
    assert_eq!(same(&reference, p.all_outputs()), None, "restored in place: first differing output");
    let mut q = Plant::new();
    let s2 = q.inst.deserialize_fmu_state(&bytes).expect("deserialize");
    q.inst.set_fmu_state(&s2).expect("set state");
    drive(&mut q, 1600, 2200);
    assert_eq!(
        same(&reference, q.all_outputs()),
        None,
        "restored from bytes into a fresh instance: first differing output"
    );
}

#[test]
fn bad_input_is_refused_naming_the_variable_and_reset_recovers() {
    let mut p = Plant::new();
    let vr = p.vr["cutter.tau[3]"];
    assert!(p.inst.set_real(&[vr], &[f64::INFINITY]).is_err());
    assert!(p.log.lock().expect("log").iter().any(|m| m.contains("cutter.tau[3]")), "{:?}", p.log.lock().expect("log"));
    assert!(p.inst.set_real(&[vr], &[f64::NAN]).is_err());
    // a finite but absurd torque overflows the state: the step fails with the variable's name
    p.inst.set_real(&[vr], &[0.0]).expect("finite");
    p.inst.do_step(0.0, 1e-3, true).expect("step");
    let before = p.arm("cutter.q");
    let big = p.vr["puller.tau[2]"];
    p.inst.set_real(&[big], &[f64::MAX]).expect("finite");
    assert!(p.inst.do_step(1e-3, 1e-3, true).is_err());
    assert!(p.log.lock().expect("log").iter().any(|m| m.contains("puller.q")), "{:?}", p.log.lock().expect("log"));
    // never garbage: getters stay allowed in the Error state, and give the state at the start of the
    // failed step
    let mut after = [0.0; 7];
    p.inst.get_real(&p.vrs("cutter.q", 7), &mut after).expect("getters are allowed after a failed step");
    assert_eq!(Vector7::from(after), before);
    // after fmi2Reset the instance is a fresh one: the same outputs, bit for bit, over the same steps
    p.inst.reset().expect("reset");
    p.init();
    let mut fresh = Plant::new();
    for i in 0..10 {
        p.inst.do_step(i as f64 * 1e-3, 1e-3, true).expect("usable after reset");
        fresh.inst.do_step(i as f64 * 1e-3, 1e-3, true).expect("step");
    }
    let bits = |p: &mut Plant| p.all_outputs().iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&mut p), bits(&mut fresh));
}

#[test]
fn a_communication_step_too_long_to_take_is_refused_at_once_and_the_instance_steps_on() {
    let mut p = Plant::new();
    p.inst.do_step(0.0, 1e-3, true).expect("step");
    let before: Vec<u64> = p.all_outputs().iter().map(|x| x.to_bits()).collect();
    for h in [1e300, 1e6, f64::MAX] {
        let started = std::time::Instant::now();
        assert!(p.inst.do_step(1e-3, h, true).is_err(), "h = {h}");
        // bounded time: a refusal does no work (a loose bound for a loaded machine)
        assert!(started.elapsed().as_secs_f64() < 1.0, "h = {h} took {:?}", started.elapsed());
        let log = p.log.lock().expect("log").join("\n");
        assert!(
            log.contains(&format!("communicationStepSize {h:e} s refused")) && log.contains("internal steps"),
            "{log}"
        );
    }
    let after: Vec<u64> = p.all_outputs().iter().map(|x| x.to_bits()).collect();
    assert_eq!(before, after, "a refused step changes nothing");
    // not in the Error state: the next step is taken, and a long but allowed one too
    p.inst.do_step(1e-3, 1e-3, true).expect("the instance steps on");
    p.inst.do_step(2e-3, 0.05, true).expect("50 internal steps are allowed");
}

fn ctx(dir: &std::path::Path) -> Context {
    Context { instance_name: "t".into(), resource_dir: Some(dir.to_owned()), visible: false }
}

#[test]
fn a_missing_or_foreign_modal_file_is_a_clear_error() {
    let dir = std::env::temp_dir().join(format!("plant-res-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let e = plant::fmu::PlantFmu::instantiate(&ctx(&dir)).err().expect("missing file");
    assert!(e.contains("meat.modes") && e.contains("xtask"), "{e}");
    let mut bytes = b"MEATMODL".to_vec();
    bytes.extend_from_slice(&99u32.to_le_bytes());
    std::fs::write(dir.join("meat.modes"), &bytes).expect("write");
    let e = plant::fmu::PlantFmu::instantiate(&ctx(&dir)).err().expect("wrong version");
    assert!(e.contains("version 99"), "{e}");
    let no_dir = Context { instance_name: "t".into(), resource_dir: None, visible: false };
    assert!(plant::fmu::PlantFmu::instantiate(&no_dir).is_err());
    let _ = std::fs::remove_dir_all(&dir);
}

/// The camera (plant::camera): with `camera_period` 0.04 s the link primitives are frames taken at
/// k·0.04 s and held in between; at the frame times they are bit for bit the per-step values of
/// `camera_period = 0`, so a controller sampling at 0.04 s sees the same either way. The held
/// frame is part of the FMU state.
#[test]
fn vision_outputs_are_camera_frames_held_between_frame_times() {
    let pull = |p: &mut Plant, t: f64| {
        let q = p.arm("puller.q");
        let model = lwr::Model::lwr4_puller();
        let mut d = lwr::Data::new(&model);
        let j = *lwr::jacobian::tool_jacobian(&model, &mut d, &q);
        let f = lwr::Vector6::new(0.0, 40.0 * (t / 0.1).min(1.0), 0.0, 0.0, 0.0, 0.0);
        let tau = gravity(&model, &q) + j.transpose() * f;
        p.set_tau("puller", &tau);
        let c = lwr::Model::lwr4_cutter();
        let qc = p.arm("cutter.q");
        p.set_tau("cutter", &gravity(&c, &qc));
    };
    let mut held = Plant::with(&[("camera_period", 0.04)]);
    let mut live = Plant::with(&[("camera_period", 0.0)]);
    let ys: Vec<u32> = (1..=130).map(|k| held.vr[&format!("link[{k}].y")]).collect();
    let (mut changes, mut live_moved) = (0, 0);
    let mut last = held.reals(&ys);
    let mut saved = None;
    for i in 0..200 {
        let t = i as f64 * 1e-3;
        pull(&mut held, t);
        pull(&mut live, t);
        held.inst.do_step(t, 1e-3, true).expect("step");
        live.inst.do_step(t, 1e-3, true).expect("step");
        let (h, l) = (held.reals(&ys), live.reals(&ys));
        let frame_time = (i + 1) % 40 == 0;
        if frame_time {
            assert_eq!(
                h.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                l.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                "frame at step {}",
                i + 1
            );
        } else {
            assert_eq!(h, last, "held between frames (step {})", i + 1);
            live_moved += usize::from(h != l);
        }
        changes += usize::from(h != last);
        last = h;
        if i == 100 {
            saved = Some((held.inst.get_fmu_state().expect("state"), last.clone()));
        }
    }
    assert_eq!(changes, 5, "one new frame every 40 ms over 0.2 s");
    assert!(live_moved > 150, "the meat moves, so per-step primitives differ from the held frame: {live_moved} of 195");
    // restore mid-frame: the frame held at the save comes back with the state
    let (state, frame) = saved.expect("saved");
    held.inst.set_fmu_state(&state).expect("restore");
    assert_eq!(held.reals(&ys), frame);
}
