//! FMI glue only: the variable table (docs/design.md §4 names, 1-based arrays) mapped onto
//! [`crate::controller`]'s parameters, inputs and outputs, and the [`FmuModel`] implementation.
//!
//! Outputs follow the inputs without delay: a setter marks them stale and the first getter recomputes
//! them from the inputs at the current communication point (commands are then held over the step,
//! a zero-order hold). Messages raised during such a lazy evaluation are logged at the next call that
//! has a logger (`fmi2DoStep`).

use crate::controller::{Controller, Inputs, Message, Outputs, Params, LINKS};
use cell_interface::names::{self, Joint, Robot};
use cell_interface::Phase;
use fmi2::export::variables::RealParam;
use fmi2::export::{Context, FmuModel, Log, ModelError, ModelInfo, Shared, VariableTable};
use fmi2::model_description::{Causality, DefaultExperiment, ScalarVariable, Variability, VariableKind};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

const REAL_PARAMS: &[RealParam<Params>] = fmi2::real_params![Params;
    "cutter.kp", "1/s2", "Cutting robot: proportional gain K_p of eq. (15), every Cartesian axis", |p| p.cutting.kp;
    "cutter.kd", "1/s", "Cutting robot: derivative gain K_d of eq. (15)", |p| p.cutting.kd;
    "cutter.kn", "1/s", "Cutting robot: null-space damping k_n, Z = -k_n qd (eq. 16)", |p| p.cutting.kn;
    "puller.lambda_y", "1/kg", "Pulling robot: inverse desired inertia Lambda along y (eq. 20)", |p| p.pulling.lambda_y;
    "puller.kd_y", "N.s/m", "Pulling robot: damping K_d along y", |p| p.pulling.kd_y;
    "puller.kf_y", "1", "Pulling robot: force gain K_f along y", |p| p.pulling.kf_y;
    "puller.lambda", "1/kg", "Pulling robot: Lambda on the other five axes (x, z, rotations)", |p| p.pulling.lambda;
    "puller.kp", "N/m", "Pulling robot: K_p on the other five axes", |p| p.pulling.kp;
    "puller.kd", "N.s/m", "Pulling robot: K_d on the other five axes", |p| p.pulling.kd;
    "puller.kf", "1", "Pulling robot: K_f on the other five axes (0: position hold, the set point is along y only)", |p| p.pulling.kf;
    "puller.dead_zone", "m", "Pulling robot: half-width of the dead zone of the y position spring", |p| p.pulling.dead_zone;
    "puller.dead_zone_stiffness", "N/m", "Pulling robot: stiffness of the y position spring beyond the dead zone", |p| p.pulling.dead_zone_stiffness;
    "puller.kn", "1/s", "Pulling robot: null-space damping k_n", |p| p.pulling.kn;
    "pull_force", "N", "Pull set point along +y (the wrench the robot exerts on the meat)", |p| p.pull_force;
    "pull_ramp", "s", "Time over which the pull ramps (quintic) from 0 to pull_force", |p| p.pull_ramp;
    names::DURATIONS[0], "s", "Approach move to above the start extremity", |p| p.sequence.t_move;
    names::DURATIONS[1], "s", "Descent to the passage depth", |p| p.sequence.t_descend;
    names::DURATIONS[2], "s", "Cut along the guide curve", |p| p.sequence.t_cut;
    names::DURATIONS[3], "s", "Rise above the meat after the cut", |p| p.sequence.t_rise;
    names::DURATIONS[4], "s", "Return to home", |p| p.sequence.t_return;
    names::DEPTHS[0], "m", "Knife-tip height of passage 1 (Table II)", |p| p.sequence.depths[0];
    names::DEPTHS[1], "m", "Knife-tip height of passage 2 (Table II)", |p| p.sequence.depths[1];
    names::DEPTHS[2], "m", "Knife-tip height of passage 3 (Table II)", |p| p.sequence.depths[2];
    names::DEPTHS[3], "m", "Knife-tip height of passage 4 (Table II)", |p| p.sequence.depths[3];
    names::DEPTHS[4], "m", "Knife-tip height of passage 5 (Table II)", |p| p.sequence.depths[4];
    "block.x_start", "m", "Low-x extremity of the block", |p| p.sequence.x_start;
    "block.x_end", "m", "High-x extremity of the block", |p| p.sequence.x_end;
    "approach_margin", "m", "The cut runs from x_start - margin to x_end + margin", |p| p.sequence.margin;
    "safe_height", "m", "Knife-tip height of the approach, rise and return moves", |p| p.sequence.z_safe;
    "home.x", "m", "Home knife-tip position x (heading 0)", |p| p.sequence.home[0];
    "home.y", "m", "Home knife-tip position y", |p| p.sequence.home[1];
    "home.z", "m", "Home knife-tip position z", |p| p.sequence.home[2];
    "vision_period", "s", "Camera sample period (sample-and-hold)", |p| p.vision_period;
    "dy_filter", "s", "Time constant of the first-order low-pass on the local update dy (Experiment 2)", |p| p.dy_filter;
    "mass_scale", "1", "Scale of every link's mass and inertia in the controller's robot model (1 = exact)", |p| p.mass_scale;
    "friction", "N.m.s/rad", "Viscous joint friction in the controller's robot model (the plant's nominal 0.1)", |p| p.friction;
];

/// What a value reference points at.
#[derive(Clone, Copy, Debug)]
enum Slot {
    Param(usize),
    LocalUpdate,
    Passages,
    CutterQ(usize),
    CutterQd(usize),
    PullerQ(usize),
    PullerQd(usize),
    Wrench(usize),
    LinkCoord(usize, usize),
    LinkIntact(usize),
    CutterTau(usize),
    PullerTau(usize),
    Target(usize),
    Guide(usize),
    GuideDy,
    Passage,
    Phase,
    PlanFeasible,
}

/// The variables and, indexed by value reference, their slots.
type Table = (Vec<ScalarVariable>, Vec<Slot>);

/// The table, shared by the live instances (freed with the last: see [`Shared`]).
fn table() -> Arc<Table> {
    static TABLE: Shared<Table> = Shared::new();
    TABLE.get_or_build(build_table)
}

fn build_table() -> Table {
    let mut t = VariableTable::new();
    let mut slots = vec![];
    let defaults = Params::default();
    let inputs = Inputs::default();
    for (i, p) in REAL_PARAMS.iter().enumerate() {
        t.real_parameter(p.name, (p.get)(&defaults), p.unit, p.description);
        slots.push(Slot::Param(i));
    }
    t.boolean_parameter(names::LOCAL_UPDATE, false, "Experiment 2 (online local update of the desired y, eqs. 18-19) when true; Experiment 1 (guide fitted once per passage) when false");
    slots.push(Slot::LocalUpdate);
    t.integer_parameter(
        names::PASSAGES,
        cell_interface::passages::PASSAGES as i32,
        "Number of passages to run (1..5, the first ones of Table II)",
    );
    slots.push(Slot::Passages);
    type JointArray = (Robot, Joint, &'static str, [f64; 7], fn(usize) -> Slot);
    let arrays: [JointArray; 4] = [
        (Robot::Cutter, Joint::Q, "Cutting robot joint position", inputs.cutter_q, Slot::CutterQ),
        (Robot::Cutter, Joint::Qd, "Cutting robot joint velocity", inputs.cutter_qd, Slot::CutterQd),
        (Robot::Puller, Joint::Q, "Pulling robot joint position", inputs.puller_q, Slot::PullerQ),
        (Robot::Puller, Joint::Qd, "Pulling robot joint velocity", inputs.puller_qd, Slot::PullerQd),
    ];
    for (robot, j, desc, start, slot) in arrays {
        for (i, s) in start.iter().enumerate() {
            t.real_input(&names::joint(robot, j, i), *s, j.unit(), &format!("{desc}, joint {}", i + 1));
            slots.push(slot(i));
        }
    }
    for (i, w) in names::WRENCH_COMPONENTS.iter().enumerate() {
        t.real_input(
            &names::wrench(i),
            0.0,
            names::wrench_unit(i),
            &format!("{w} the puller exerts on the meat (world axes, moment about the tool point)"),
        );
        slots.push(Slot::Wrench(i));
    }
    for (k, l) in inputs.links.iter().enumerate() {
        for (c, axis) in names::AXES.iter().enumerate() {
            t.real_input(
                &names::link_coord(k, c),
                l.p[c],
                "m",
                &format!("Midpoint of aponeurosis link {} (world {axis})", k + 1),
            );
            slots.push(Slot::LinkCoord(k, c));
        }
        t.push(
            &names::link_intact(k),
            Causality::Input,
            Variability::Discrete,
            None,
            VariableKind::Boolean { start: Some(true) },
            &format!("Whether aponeurosis link {} is intact", k + 1),
        );
        slots.push(Slot::LinkIntact(k));
    }
    for (robot, slot, eq) in
        [(Robot::Cutter, Slot::CutterTau as fn(usize) -> Slot, "17"), (Robot::Puller, Slot::PullerTau, "20")]
    {
        let who = if robot == Robot::Cutter { "Cutting" } else { "Pulling" };
        for i in 0..names::JOINTS {
            t.real_output(
                &names::joint(robot, Joint::Tau, i),
                Joint::Tau.unit(),
                &format!("{who} robot joint torque {} (eq. {eq})", i + 1),
            );
            slots.push(slot(i));
        }
    }
    for (i, (name, a)) in names::TARGET.iter().zip(names::AXES).enumerate() {
        t.real_output(name, "m", &format!("Desired knife-tip position {a}"));
        slots.push(Slot::Target(i));
    }
    for (i, name) in names::GUIDE.iter().enumerate() {
        t.real_output(
            name,
            "",
            &format!(
                "Coefficient a{i} of the latest camera guide line y = a2 x^2 + a1 x + a0 (eq. 7; units m^(1-{i}))"
            ),
        );
        slots.push(Slot::Guide(i));
    }
    t.real_output(
        names::GUIDE_DY,
        "m",
        "Filtered local update dy added to the desired y during the cut (eqs. 18-19; 0 in Experiment 1)",
    );
    slots.push(Slot::GuideDy);
    t.integer_output(names::PASSAGE, "Current passage, 1-based (0 before the first guide line, passages+1 when done)");
    slots.push(Slot::Passage);
    t.integer_output(names::PHASE, &format!("Phase: {}", Phase::legend()));
    slots.push(Slot::Phase);
    t.boolean_output(
        names::PLAN_FEASIBLE,
        "False from the first passage whose plan failed a check (the cut out of the cutting robot's reach, intact \
         links outside the cut's x range, the approach height not above the links, a depth that cuts no link) or \
         whose cut went where the camera sees no guide line near the knife; the log says which",
    );
    slots.push(Slot::PlanFeasible);
    debug_assert_eq!(t.len(), slots.len());
    debug_assert_eq!(LINKS, inputs.links.len());
    (t.build(), slots)
}

fn no_variable(vr: u32) -> String {
    format!("no variable with value reference {vr}")
}

/// The FMU instance.
pub struct ControllerFmu {
    table: Arc<Table>,
    controller: Controller,
    inputs: Inputs,
    passages: i32,
    start_time: f64,
    /// The communication point the outputs refer to.
    time: f64,
    /// Inputs changed since the outputs were computed.
    dirty: bool,
    pending: Vec<Message>,
}

/// The FMU state snapshot: everything that evolves, the inputs and the parameters.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot {
    params: Params,
    passages: i32,
    state: crate::controller::State,
    inputs: Inputs,
    start_time: f64,
    time: f64,
    dirty: bool,
}

impl ControllerFmu {
    fn slot(&self, vr: u32) -> Result<Slot, String> {
        self.table.1.get(vr as usize).copied().ok_or_else(|| no_variable(vr))
    }

    fn outputs(&mut self) -> &Outputs {
        if self.dirty {
            let mut msgs = vec![];
            self.controller.compute(self.time, &self.inputs, &mut msgs);
            self.pending.extend(msgs);
            self.dirty = false;
        }
        &self.controller.state.outputs
    }

    fn flush(&mut self, log: &Log) {
        for m in self.pending.drain(..) {
            if m.warning {
                log.warning(&m.text);
            } else {
                log.event(&m.text);
            }
        }
    }

    fn apply_passages(&mut self) {
        let n = self.passages.clamp(1, 5) as usize;
        // the parameters keep every depth: each stays readable, as the model description declares it
        self.controller.params.sequence.passages = n;
    }
}

impl FmuModel for ControllerFmu {
    type State = Snapshot;

    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "controller",
            model_name: "controller",
            description: "Controller of the meat-cutting cell (Long, Khalil & Martinet, ICAR 2013): vision guide line, passage sequencer, Cartesian computed torque for the cutter, impedance for the puller",
            author: "meat-cutting-cell developers",
            version: env!("CARGO_PKG_VERSION"),
            needs_resources: false,
            default_experiment: Some(DefaultExperiment { start_time: Some(0.0), stop_time: Some(45.0), tolerance: None, step_size: Some(1e-3) }),
        }
    }

    fn variables() -> Vec<ScalarVariable> {
        table().0.clone()
    }

    fn instantiate(_ctx: &Context) -> Result<Self, String> {
        Ok(Self {
            table: table(),
            controller: Controller::new(Params::default()),
            inputs: Inputs::default(),
            passages: 5,
            start_time: 0.0,
            time: 0.0,
            dirty: true,
            pending: vec![],
        })
    }

    fn setup_experiment(&mut self, start_time: f64, _stop_time: Option<f64>, _tolerance: Option<f64>) {
        self.start_time = start_time;
        self.time = start_time;
    }

    fn exit_initialization_mode(&mut self, log: &Log) -> Result<(), ModelError> {
        let p = &self.controller.params;
        let positive = [
            p.vision_period,
            p.sequence.t_move,
            p.sequence.t_descend,
            p.sequence.t_cut,
            p.sequence.t_rise,
            p.sequence.t_return,
        ];
        if positive.iter().any(|d| !(*d > 0.0)) {
            return Err(ModelError::error("vision_period and every duration must be > 0"));
        }
        if !(p.mass_scale > 0.0) || p.friction < 0.0 || p.dy_filter < 0.0 || p.pull_ramp < 0.0 {
            return Err(ModelError::error("mass_scale must be > 0; friction, dy_filter and pull_ramp >= 0"));
        }
        if !(1..=5).contains(&self.passages) {
            log.warning(&format!("passages = {} is outside 1..5; clamped", self.passages));
        }
        self.apply_passages();
        self.controller.reset();
        self.time = self.start_time;
        // The camera sample and first plan at t₀ come from the inputs set by now: a master that sets them in
        // initialization mode from the plant's outputs (ours does) gets the connected meat, one that does not,
        // their start values (the default meat at rest), never the garbage of a zero first step.
        self.dirty = true;
        self.outputs();
        self.flush(log);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &Log) -> Result<(), ModelError> {
        // Commands at t from the inputs at t (already computed if an output was read), held over the step.
        self.time = t;
        self.outputs();
        self.controller.advance(h);
        self.flush(log);
        let o = &self.controller.state.outputs;
        if !o.cutter_tau.iter().chain(&o.puller_tau).all(|x| x.is_finite()) {
            // Unreachable by construction (held commands are finite); a guard, not a behaviour.
            return Err(ModelError::error("non-finite torque"));
        }
        self.time = t + h;
        self.dirty = true;
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        Ok(match self.slot(vr)? {
            Slot::Param(i) => (REAL_PARAMS[i].get)(&self.controller.params),
            Slot::CutterQ(i) => self.inputs.cutter_q[i],
            Slot::CutterQd(i) => self.inputs.cutter_qd[i],
            Slot::PullerQ(i) => self.inputs.puller_q[i],
            Slot::PullerQd(i) => self.inputs.puller_qd[i],
            Slot::Wrench(i) => self.inputs.puller_wrench[i],
            Slot::LinkCoord(k, c) => self.inputs.links.get(k).map(|l| l.p[c]).unwrap_or(0.0),
            Slot::CutterTau(i) => self.outputs().cutter_tau[i],
            Slot::PullerTau(i) => self.outputs().puller_tau[i],
            Slot::Target(i) => self.outputs().target[i],
            Slot::Guide(i) => self.outputs().guide[i],
            Slot::GuideDy => self.outputs().dy,
            _ => return Err(format!("{vr} is not a Real")),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let slot = self.slot(vr)?;
        if !value.is_finite() {
            return Err("value must be finite".to_owned());
        }
        match slot {
            Slot::Param(i) => {
                (REAL_PARAMS[i].set)(&mut self.controller.params, value);
                // The robot models and the camera derive from the parameters.
                self.controller.reset();
            }
            Slot::CutterQ(i) => self.inputs.cutter_q[i] = value,
            Slot::CutterQd(i) => self.inputs.cutter_qd[i] = value,
            Slot::PullerQ(i) => self.inputs.puller_q[i] = value,
            Slot::PullerQd(i) => self.inputs.puller_qd[i] = value,
            Slot::Wrench(i) => self.inputs.puller_wrench[i] = value,
            Slot::LinkCoord(k, c) => {
                if let Some(l) = self.inputs.links.get_mut(k) {
                    l.p[c] = value;
                }
            }
            _ => return Err(format!("{vr} is not a settable Real")),
        }
        self.dirty = true;
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        match self.slot(vr)? {
            Slot::Passages => Ok(self.passages),
            Slot::Passage => Ok(self.outputs().passage),
            Slot::Phase => Ok(self.outputs().phase),
            _ => Err(format!("{vr} is not an Integer")),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        match self.slot(vr)? {
            Slot::Passages => {
                self.passages = value;
                Ok(())
            }
            _ => Err(format!("{vr} is not a settable Integer")),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        match self.slot(vr)? {
            Slot::LocalUpdate => Ok(self.controller.params.local_update),
            Slot::LinkIntact(k) => Ok(self.inputs.links.get(k).map(|l| l.intact).unwrap_or(false)),
            Slot::PlanFeasible => Ok(self.outputs().plan_feasible),
            _ => Err(format!("{vr} is not a Boolean")),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        match self.slot(vr)? {
            Slot::LocalUpdate => self.controller.params.local_update = value,
            Slot::LinkIntact(k) => {
                if let Some(l) = self.inputs.links.get_mut(k) {
                    l.intact = value;
                }
            }
            _ => return Err(format!("{vr} is not a settable Boolean")),
        }
        self.dirty = true;
        Ok(())
    }

    fn save_state(&self) -> Snapshot {
        Snapshot {
            params: self.controller.params.clone(),
            passages: self.passages,
            state: self.controller.state.clone(),
            inputs: self.inputs.clone(),
            start_time: self.start_time,
            time: self.time,
            dirty: self.dirty,
        }
    }

    fn restore_state(&mut self, s: &Snapshot) {
        self.controller = Controller::new(s.params.clone());
        self.controller.state = s.state.clone();
        self.passages = s.passages;
        self.inputs = s.inputs.clone();
        self.start_time = s.start_time;
        self.time = s.time;
        self.dirty = s.dirty;
        self.pending.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn instance() -> ControllerFmu {
        let ctx = Context { instance_name: "c".to_owned(), resource_dir: None, visible: false };
        ControllerFmu::instantiate(&ctx).expect("instantiates")
    }

    /// Setting inputs marks the outputs stale and a refused value does not; a batch read gives what
    /// value-by-value reads give (outputs computed on demand), and the index and message of a failure.
    #[test]
    fn batches_equal_value_by_value() {
        let table = table();
        let vars = &table.0;
        let vr = |name: &str| vars.iter().find(|v| v.name == name).map(|v| v.value_reference).expect(name);
        let inputs = ["cutter.q[2]", "puller.qd[7]", "puller.wrench[2]", "link[3].z", "link[130].x", "cutter.q[1]"];
        let vrs: Vec<u32> = inputs.iter().map(|n| vr(n)).collect();
        let values = [0.3, -0.1, 95.0, 0.31, 0.61, -0.2];
        let (mut one, mut batch) = (instance(), instance());
        one.outputs();
        batch.outputs();
        for (v, x) in vrs.iter().zip(&values) {
            one.set_real(*v, *x).expect("settable");
        }
        assert!(!batch.dirty);
        for (v, x) in vrs.iter().zip(&values) {
            batch.set_real(*v, *x).expect("settable");
        }
        assert!(batch.dirty);
        assert_eq!(one.inputs, batch.inputs);
        let outputs = ["cutter.tau[1]", "puller.tau[7]", "target.x", "guide.a2", "guide.dy", "link[3].z", "cutter.kp"];
        let read: Vec<u32> = outputs.iter().map(|n| vr(n)).collect();
        let each: Vec<f64> = read.iter().map(|v| one.get_real(*v).expect("a Real")).collect();
        let mut all = vec![0.0; read.len()];
        batch.get_reals(&read, &mut all).expect("Reals");
        assert_eq!(each, all);
        assert_eq!(all[5], 0.31);
        // Failures: the message of set_real, and outputs stale only if a value was set.
        batch.outputs();
        let bad = [vr("cutter.q[3]"), vr("cutter.tau[1]")];
        assert_eq!(batch.set_real(bad[1], 1.0), Err(format!("{} is not a settable Real", bad[1])));
        assert_eq!(batch.set_real(bad[0], f64::INFINITY), Err("value must be finite".to_owned()));
        assert!(!batch.dirty);
        assert_eq!(batch.get_reals(&[bad[0], 9999], &mut all[..2]), Err((1, no_variable(9999))));
    }

    #[test]
    fn table_and_slots_agree() {
        let table = table();
        let (vars, slots) = &*table;
        assert_eq!(vars.len(), slots.len());
        assert!(vars.iter().any(|v| v.name == "link[130].intact"));
        assert!(vars.iter().any(|v| v.name == "puller.wrench[6]"));
        for (i, v) in vars.iter().enumerate() {
            assert_eq!(v.value_reference as usize, i);
        }
    }
}
