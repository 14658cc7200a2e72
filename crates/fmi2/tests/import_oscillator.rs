//! The importer against the workspace's own test FMU `oscillator` (`cargo run -p xtask -- pack oscillator`):
//! a simulation against the closed form, independent instances, FMU state save/restore/serialize, every
//! getter and setter, and illegal calls that must fail with a log message.
//!
//! The FMU is looked for at `$OSCILLATOR_FMU`, `$CARGO_TARGET_DIR/fmu/oscillator.fmu`, then
//! `<workspace>/target/fmu/oscillator.fmu`. If it is missing the tests say so and pass, unless
//! `REQUIRE_ALL` is set (the test command sets it after packing).

use fmi2::import::{Fmu, ImportError, Instance, LogRecord, StepOutcome};
use fmi2::sys::{fmi2Status, fmi2StatusKind};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

fn fmu_path() -> Option<PathBuf> {
    let workspace = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let candidates = [
        std::env::var_os("OSCILLATOR_FMU").map(PathBuf::from),
        std::env::var_os("CARGO_TARGET_DIR").map(|d| PathBuf::from(d).join("fmu/oscillator.fmu")),
        Some(workspace.join("target/fmu/oscillator.fmu")),
    ];
    let found = candidates.into_iter().flatten().find(|p| p.is_file());
    if found.is_none() {
        skip("oscillator.fmu not found; run `cargo run -p xtask -- pack oscillator`");
    }
    found
}

/// Skips the test, saying why, unless the test command requires every test to run (`REQUIRE_ALL` set, as
/// scripts/test.sh does): then a skip is a failure.
fn skip(reason: &str) {
    assert!(std::env::var_os("REQUIRE_ALL").is_none(), "{reason} (REQUIRE_ALL is set: a skipped test fails)");
    eprintln!("SKIPPED: {reason}");
}

/// The log messages an instance received.
type Log = Arc<Mutex<Vec<LogRecord>>>;

fn instance(fmu: &Fmu, name: &str) -> (Instance, Log) {
    let log: Log = Arc::default();
    let sink = Arc::clone(&log);
    let inst = fmu
        .instantiate(name, false, false, move |r| {
            if let Ok(mut v) = sink.lock() {
                v.push(r)
            }
        })
        .expect("instantiate");
    (inst, log)
}

fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.variable(name).expect("variable exists").value_reference
}

/// Closed form of m ẍ + c ẋ + k x = 0 (underdamped): (x, v) at t.
fn closed_form(m: f64, k: f64, c: f64, x0: f64, v0: f64, t: f64) -> (f64, f64) {
    let a = c / (2.0 * m); // ζω
    let wd = (k / m - a * a).sqrt(); // ω√(1-ζ²)
    let b = (v0 + a * x0) / wd;
    let (s, co) = (wd * t).sin_cos();
    let e = (-a * t).exp();
    (e * (x0 * co + b * s), e * (v0 * co + (-a * b - wd * x0) * s))
}

fn initialize(inst: &mut Instance) {
    inst.setup_experiment(None, 0.0, Some(10.0)).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
}

#[test]
fn simulation_matches_the_closed_form() {
    let Some(path) = fmu_path() else { return };
    let fmu = Fmu::load(&path).expect("load oscillator");
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
    assert!(fmu.resource_uri().starts_with("file:///"), "{}", fmu.resource_uri());
    assert_eq!(fmu.path(), path);
    let (mut inst, _log) = instance(&fmu, "osc");
    let (x, v, f) = (vr(&fmu, "x"), vr(&fmu, "v"), vr(&fmu, "F"));
    let params: Vec<u32> = ["m", "k", "c", "x0", "v0"].iter().map(|n| vr(&fmu, n)).collect();

    initialize(&mut inst);
    let mut p = [0.0; 5];
    inst.get_real(&params, &mut p).expect("parameters");
    let [m, k, c, x0, v0] = p;

    let h = 0.01;
    let mut worst: f64 = 0.0;
    let mut out = [0.0; 2];
    for n in 0..1000 {
        let t = n as f64 * h;
        inst.set_real(&[f], &[0.0]).expect("set F");
        assert_eq!(inst.do_step(t, h, true).expect("step"), StepOutcome::Completed);
        inst.get_real(&[x, v], &mut out).expect("get x, v");
        let (xe, ve) = closed_form(m, k, c, x0, v0, t + h);
        worst = worst.max((out[0] - xe).abs()).max((out[1] - ve).abs());
    }
    assert!(worst < 1e-7, "max deviation from the closed form {worst:e}");
    assert!((inst.time().expect("time") - 10.0).abs() < 1e-9);

    let mut steps = [0];
    inst.get_integer(&[vr(&fmu, "steps")], &mut steps).expect("steps");
    assert_eq!(steps[0], 10_000, "1 ms internal steps over 10 s");
    let mut at_rest = [true];
    inst.get_boolean(&[vr(&fmu, "at_rest")], &mut at_rest).expect("at_rest");
    assert!(!at_rest[0]);
    assert!(!inst.get_boolean_status(fmi2StatusKind::fmi2Terminated).unwrap_or(false));
    inst.terminate().expect("terminate");
}

#[test]
fn strings_and_booleans() {
    let Some(path) = fmu_path() else { return };
    let fmu = Fmu::load(&path).expect("load");
    let (mut inst, _log) = instance(&fmu, "s");
    let label = vr(&fmu, "label");
    inst.set_string(&[label], &["héllo wörld % %s"]).expect("set label");
    assert!(matches!(inst.set_string(&[label], &["nul\0inside"]), Err(ImportError::InvalidArgument { .. })));
    // x0 = v0 = 0: at rest.
    inst.set_real(&[vr(&fmu, "x0"), vr(&fmu, "v0")], &[0.0, 0.0]).expect("set x0 v0");
    // Getters are not allowed before initialization mode (FMI 2.0 CS state table).
    initialize(&mut inst);
    let mut out = [String::new()];
    inst.get_string(&[label], &mut out).expect("get label");
    assert_eq!(out[0], "héllo wörld % %s");
    inst.do_step(0.0, 0.1, true).expect("step");
    let mut at_rest = [false];
    inst.get_boolean(&[vr(&fmu, "at_rest")], &mut at_rest).expect("at_rest");
    assert!(at_rest[0]);
    assert!(matches!(inst.get_real(&[0, 1], &mut [0.0]), Err(ImportError::InvalidArgument { .. })), "length mismatch");
}

#[test]
fn two_instances_are_independent() {
    let Some(path) = fmu_path() else { return };
    let fmu = Fmu::load(&path).expect("load");
    let (mut a, _) = instance(&fmu, "a");
    let (mut b, _) = instance(&fmu, "b");
    let (x, x0) = (vr(&fmu, "x"), vr(&fmu, "x0"));
    b.set_real(&[x0], &[2.0]).expect("b's x0");
    initialize(&mut a);
    initialize(&mut b);
    let (mut xa, mut xb) = ([0.0], [0.0]);
    // Interleaved steps, b at half a's step size for the first second.
    for n in 0..100 {
        a.do_step(n as f64 * 0.01, 0.01, true).expect("a step");
        b.do_step(n as f64 * 0.01, 0.005, true).expect("b step half");
        b.do_step(n as f64 * 0.01 + 0.005, 0.005, true).expect("b step half");
    }
    a.get_real(&[x], &mut xa).expect("a x");
    b.get_real(&[x], &mut xb).expect("b x");
    let (m, k, c) = (1.0, 4.0 * std::f64::consts::PI.powi(2), 0.4);
    assert!((xa[0] - closed_form(m, k, c, 1.0, 0.0, 1.0).0).abs() < 1e-8, "{}", xa[0]);
    assert!((xb[0] - closed_form(m, k, c, 2.0, 0.0, 1.0).0).abs() < 1e-8, "{}", xb[0]);
    drop(a);
    // b survives a's drop (and the Fmu's).
    drop(fmu);
    b.do_step(1.0, 0.01, true).expect("b after a and the Fmu are gone");
}

#[test]
fn fmu_state_get_set_and_serialize() {
    let Some(path) = fmu_path() else { return };
    let fmu = Fmu::load(&path).expect("load");
    let cs = fmu.model_description().co_simulation.clone().expect("CS");
    assert!(cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
    let (mut inst, _) = instance(&fmu, "st");
    let xv = [vr(&fmu, "x"), vr(&fmu, "v")];
    initialize(&mut inst);
    let h = 0.01;
    let mut t = 0.0;
    let step = |inst: &mut Instance, t: &mut f64| {
        inst.do_step(*t, h, false).expect("step");
        *t += h;
    };
    for _ in 0..50 {
        step(&mut inst, &mut t);
    }
    let saved = inst.get_fmu_state().expect("get state");
    let mut at_save = [0.0; 2];
    inst.get_real(&xv, &mut at_save).expect("x v");
    let t_save = t;
    for _ in 0..30 {
        step(&mut inst, &mut t);
    }
    let mut later = [0.0; 2];
    inst.get_real(&xv, &mut later).expect("x v");
    assert_ne!(later, at_save);

    inst.set_fmu_state(&saved).expect("set state");
    let mut now = [0.0; 2];
    inst.get_real(&xv, &mut now).expect("x v");
    assert_eq!(now, at_save, "restored bit for bit");
    // Re-running from the restored state reproduces the same trajectory bit for bit.
    let mut t = t_save;
    for _ in 0..30 {
        step(&mut inst, &mut t);
    }
    inst.get_real(&xv, &mut now).expect("x v");
    assert_eq!(now, later);

    let bytes = inst.serialize_fmu_state(&saved).expect("serialize");
    assert!(!bytes.is_empty());
    let restored = inst.deserialize_fmu_state(&bytes).expect("deserialize");
    inst.set_fmu_state(&restored).expect("set deserialized");
    inst.get_real(&xv, &mut now).expect("x v");
    assert_eq!(now, at_save);
    inst.update_fmu_state(&restored).expect("overwrite a state");

    // Into another instance of the same FMU.
    let (mut other, _) = instance(&fmu, "other");
    initialize(&mut other);
    let theirs = other.deserialize_fmu_state(&bytes).expect("deserialize in other");
    other.set_fmu_state(&theirs).expect("set in other");
    other.get_real(&xv, &mut now).expect("x v");
    assert_eq!(now, at_save);
    // A handle of one instance is refused by another.
    assert!(matches!(other.set_fmu_state(&saved), Err(ImportError::InvalidArgument { .. })));

    inst.free_fmu_state(saved).expect("free");
    // `restored` and `theirs` are freed when their instances drop.
    assert!(matches!(inst.deserialize_fmu_state(b"garbage"), Err(ImportError::FmuCall { .. })));
}

#[test]
fn illegal_calls_fail_and_are_logged() {
    let Some(path) = fmu_path() else { return };
    let fmu = Fmu::load(&path).expect("load");

    // A step before initialization.
    let (mut inst, log) = instance(&fmu, "early");
    let err = inst.do_step(0.0, 0.01, true).expect_err("doStep in Instantiated");
    match &err {
        ImportError::FmuCall { function, status, .. } => {
            assert_eq!(*function, "fmi2DoStep");
            assert_eq!(*status, fmi2Status::fmi2Error);
        }
        other => panic!("{other:?}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains("oscillator")
            && msg.contains("`early`")
            && msg.contains("fmi2DoStep")
            && msg.contains("fmi2Error"),
        "{msg}"
    );
    {
        let log = log.lock().expect("log");
        let record = log.iter().find(|r| r.message.contains("fmi2DoStep")).expect("the FMU logged the illegal call");
        assert_eq!(record.status, fmi2Status::fmi2Error);
        assert_eq!(record.instance, "early");
    }
    // Out of the error state by reset, then a normal run.
    inst.reset().expect("reset");
    initialize(&mut inst);
    inst.do_step(0.0, 0.01, true).expect("step after reset");

    // An unknown value reference names itself and the time.
    let (mut inst, log) = instance(&fmu, "unknown");
    initialize(&mut inst);
    inst.do_step(0.0, 0.5, true).expect("step");
    let err = inst.get_real(&[vr(&fmu, "x"), 999], &mut [0.0; 2]).expect_err("vr 999");
    let msg = err.to_string();
    assert!(msg.contains("fmi2GetReal") && msg.contains("x, value reference 999") && msg.contains("t = 0.5"), "{msg}");
    assert!(log.lock().expect("log").iter().any(|r| r.message.contains("999")), "logged");

    // Setting a parameter after initialization is refused by the FMU.
    let (mut inst, log) = instance(&fmu, "late");
    initialize(&mut inst);
    let err = inst.set_real(&[vr(&fmu, "m")], &[2.0]).expect_err("fixed parameter after init");
    assert!(err.to_string().contains("`m`") || err.to_string().contains("(m)"), "{err}");
    assert!(!log.lock().expect("log").is_empty());
}

#[test]
fn variables_by_name_with_suggestions() {
    let Some(path) = fmu_path() else { return };
    let fmu = Fmu::load(&path).expect("load");
    assert_eq!(fmu.variable("x0").expect("x0").value_reference, 3);
    let err = fmu.variable("energi").expect_err("typo");
    assert!(matches!(&err, ImportError::UnknownVariable { suggestion: Some(s), .. } if s == "energy"), "{err:?}");
    assert!(err.to_string().contains("did you mean `energy`?"), "{err}");
    let err = fmu.variable("completely different").expect_err("unknown");
    assert!(matches!(err, ImportError::UnknownVariable { suggestion: None, .. }));
}

#[test]
fn log_sink_gets_debug_messages_when_logging_is_on() {
    let Some(path) = fmu_path() else { return };
    let fmu = Fmu::load(&path).expect("load");
    let log: Log = Arc::default();
    let sink = Arc::clone(&log);
    let mut inst = fmu
        .instantiate("dbg", false, true, move |r| {
            if let Ok(mut v) = sink.lock() {
                v.push(r)
            }
        })
        .expect("instantiate");
    initialize(&mut inst);
    inst.set_debug_logging(false, &[]).expect("logging off");
    inst.set_debug_logging(true, &["logEvents"]).expect("one category");
    assert!(inst.set_debug_logging(true, &["noSuchCategory"]).is_err());
    let log = log.lock().expect("log");
    assert!(
        log.iter().any(|r| r.category.as_deref() == Some("logEvents") && r.message.contains("initialized")),
        "{log:?}"
    );
}

#[test]
fn dropping_mid_simulation_and_from_another_thread() {
    let Some(path) = fmu_path() else { return };
    let fmu = Fmu::load(&path).expect("load");
    let dir = fmu.directory().to_owned();
    let (mut inst, _) = instance(&fmu, "moved");
    initialize(&mut inst);
    let _state = inst.get_fmu_state().expect("state left for drop to free");
    let handle = std::thread::spawn(move || {
        inst.do_step(0.0, 0.01, true).expect("step on another thread");
        drop(inst); // terminates, frees the state and the instance
    });
    handle.join().expect("thread");
    drop(fmu);
    assert!(!dir.exists(), "the extracted directory is removed with the last user");
}
