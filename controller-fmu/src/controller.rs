//! The whole controller of the cell, plain Rust: parameters, inputs, outputs and one `step` per
//! communication point. Vision, trajectory, both control laws and the sequencer come from their modules;
//! this file wires them and gives every bad input a defined, logged behaviour (never a panic, never a
//! non-finite torque).

use crate::cutting_robot::{cutting_torque, CuttingGains, RobotModel};
use crate::feasibility::check_passage;
use crate::pulling_robot::{pull_set_point, pulling_torque, PullingGains};
use crate::sequencer::{Phase, SequenceConfig, Sequencer, SequencerEvent};
use crate::trajectory::{heading_of, Desired, Quadratic};
use crate::vision::{Camera, CameraEvent, LinkObservation, GUIDE_REACH};
use lwr::{Matrix3, Robot, Vector3, Vector6, Vector7};
use serde::{Deserialize, Serialize};

/// Number of aponeurosis links and layers per column (the cell's grid).
pub use cell_interface::grid::{LAYERS, LINKS};

/// Every gain, duration and depth (SI units; see the FMU's parameter descriptions).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub cutting: CuttingGains,
    pub pulling: PullingGains,
    /// Pull set point along +y (N) and its ramp time (s).
    pub pull_force: f64,
    pub pull_ramp: f64,
    pub sequence: SequenceConfig,
    /// Camera sample period (s).
    pub vision_period: f64,
    /// Experiment 2 (eqs. 18–19) when true, Experiment 1 when false.
    pub local_update: bool,
    /// Time constant of the Δy low-pass (s).
    pub dy_filter: f64,
    /// Mass/inertia scale of the controller's robot model (1 = exact).
    pub mass_scale: f64,
    /// Viscous joint friction of the controller's robot model (N·m·s/rad).
    pub friction: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            cutting: CuttingGains::default(),
            pulling: PullingGains::default(),
            pull_force: 100.0,
            pull_ramp: 1.0,
            sequence: SequenceConfig::default(),
            vision_period: 0.04,
            local_update: false,
            dy_filter: 0.1,
            mass_scale: 1.0,
            friction: 0.1,
        }
    }
}

/// What the controller reads (the plant's outputs of the same names).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    pub cutter_q: [f64; 7],
    pub cutter_qd: [f64; 7],
    pub puller_q: [f64; 7],
    pub puller_qd: [f64; 7],
    /// [fx, fy, fz, mx, my, mz] the puller exerts on the meat (world, moment about the tool point).
    pub puller_wrench: [f64; 6],
    pub links: Vec<LinkObservation>,
}

impl Default for Inputs {
    /// Sensible defaults: both robots at rest in their initial configurations, no wrench, the undeformed
    /// grid all intact (so the controller alone runs meaningfully).
    fn default() -> Self {
        Self {
            cutter_q: Robot::Cutter.initial_configuration().into(),
            cutter_qd: [0.0; 7],
            puller_q: Robot::Puller.initial_configuration().into(),
            puller_qd: [0.0; 7],
            puller_wrench: [0.0; 6],
            links: crate::vision::nominal_links(),
        }
    }
}

/// What the controller writes.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub cutter_tau: [f64; 7],
    pub puller_tau: [f64; 7],
    /// Desired knife tip (m).
    pub target: [f64; 3],
    /// The latest camera guide line (eq. 7 coefficients; zeros before the first good sample).
    pub guide: [f64; 3],
    /// The filtered local update Δy (m; 0 in Experiment 1).
    pub dy: f64,
    /// 1-based passage (0 before the first, number of passages + 1 when done).
    pub passage: i32,
    pub phase: i32,
    /// False from the first passage whose plan failed a check of [`crate::feasibility`] on, or whose cut
    /// went where the camera sees no guide line ([`Controller::note_guide_at_knife`]).
    pub plan_feasible: bool,
}

/// A message for the log: `warning` ones are defined behaviours for bad input.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    pub warning: bool,
    pub text: String,
}

/// Everything that evolves (what an FMU state snapshot holds).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    pub camera: Camera,
    pub sequencer: Option<Sequencer>,
    /// Filtered Δy (m) and its rate (m/s).
    pub dy: f64,
    pub dy_rate: f64,
    /// The puller's set-point pose, taken from its first valid measurement.
    pub puller_hold: Option<([f64; 3], [[f64; 3]; 3])>,
    /// Start time of the run (the pull ramp starts here).
    pub t0: Option<f64>,
    pub last_cutter_tau: [f64; 7],
    pub last_puller_tau: [f64; 7],
    /// Whether each robot's inputs are currently rejected (so a run of bad inputs is logged once).
    pub cutter_bad: bool,
    pub puller_bad: bool,
    pub outputs: Outputs,
    /// Largest position and orientation tracking errors of the cutter during cuts (m, rad): diagnostics.
    pub max_cut_error: [f64; 2],
    /// Whether every passage so far passed the plan checks ([`crate::feasibility`]) and had the guide line
    /// at the knife throughout its cut.
    pub plan_feasible: bool,
    /// The last passage (1-based) whose local update held Δy for want of the guide line at the knife.
    pub update_held_in: Option<usize>,
}

/// The controller: parameters, the controller's robot models (derived from the parameters) and state.
#[derive(Clone, Debug)]
pub struct Controller {
    pub params: Params,
    cutter: RobotModel,
    puller: RobotModel,
    pub state: State,
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Joint readings farther than this outside the limits (rad), or faster than this multiple of the
/// velocity limits, are sensor garbage.
const Q_SLACK: f64 = 0.5;
const QD_FACTOR: f64 = 3.0;
/// A measured force (N) or moment (N·m) beyond these is garbage.
const MAX_FORCE: f64 = 5000.0;
const MAX_MOMENT: f64 = 500.0;

/// Every joint's reading within the slack of its limits (a NaN fails every comparison, ±∞ the limits,
/// so finiteness needs no test of its own).
fn joints_plausible(robot: &RobotModel, q: &[f64; 7], qd: &[f64; 7]) -> bool {
    let l = robot.model.limits();
    (0..7)
        .all(|i| q[i] >= l.q_min[i] - Q_SLACK && q[i] <= l.q_max[i] + Q_SLACK && qd[i].abs() <= QD_FACTOR * l.qd_max[i])
}

/// A finite wrench within [`MAX_FORCE`] and [`MAX_MOMENT`].
fn wrench_plausible(w: &[f64; 6]) -> bool {
    finite(w) && w[..3].iter().all(|f| f.abs() <= MAX_FORCE) && w[3..].iter().all(|m| m.abs() <= MAX_MOMENT)
}

fn event(t: f64, text: impl std::fmt::Display) -> Message {
    Message { warning: false, text: format!("t = {t:.3} s: {text}") }
}

fn warning(t: f64, text: impl std::fmt::Display) -> Message {
    Message { warning: true, text: format!("t = {t:.3} s: {text}") }
}

/// Records whether a robot's `readings` are plausible at t; logs only the changes, so a run of bad
/// inputs gives one warning and its end one event.
fn note_plausibility(bad: &mut bool, ok: bool, t: f64, robot: &str, readings: &str, log: &mut Vec<Message>) {
    let unchanged = *bad != ok;
    if unchanged {
        return;
    }
    *bad = !ok;
    log.push(if ok {
        event(t, format_args!("{robot} sensors plausible again"))
    } else {
        warning(t, format_args!("implausible {robot} {readings} readings; holding the last good torques"))
    });
}

impl Controller {
    pub fn new(params: Params) -> Self {
        let cutter = RobotModel::new(Robot::Cutter, params.friction, params.mass_scale);
        let puller = RobotModel::new(Robot::Puller, params.friction, params.mass_scale);
        let state = State {
            camera: Camera::new(params.vision_period),
            sequencer: None,
            dy: 0.0,
            dy_rate: 0.0,
            puller_hold: None,
            t0: None,
            last_cutter_tau: [0.0; 7],
            last_puller_tau: [0.0; 7],
            cutter_bad: false,
            puller_bad: false,
            outputs: Outputs { plan_feasible: true, ..Outputs::default() },
            max_cut_error: [0.0; 2],
            plan_feasible: true,
            update_held_in: None,
        };
        Self { params, cutter, puller, state }
    }

    /// Rebuilds the derived robot models after the parameters changed (before the run starts).
    pub fn reset(&mut self) {
        *self = Self::new(self.params.clone());
    }

    /// The commands at communication point `t` from the inputs at `t` (held over the step that follows).
    /// Idempotent in `t`: calling it twice at the same time gives the same outputs.
    pub fn compute(&mut self, t: f64, inp: &Inputs, log: &mut Vec<Message>) -> Outputs {
        let t0 = *self.state.t0.get_or_insert(t);
        self.update_camera(t, t0, &inp.links, log);
        let guide = self.state.camera.curve();

        let cutter_ok = joints_plausible(&self.cutter, &inp.cutter_q, &inp.cutter_qd);
        note_plausibility(&mut self.state.cutter_bad, cutter_ok, t, "cutter", "joint", log);
        if cutter_ok && self.state.sequencer.is_none() {
            self.start_sequencer(t, &inp.cutter_q);
        }
        let mut target = self.state.outputs.target;
        if let Some(d) = self.desired_knife_state(t, guide, &inp.cutter_q, &inp.links, log) {
            target = d.p;
            if cutter_ok {
                self.command_cutter(&d, inp);
            }
        }
        self.note_guide_at_knife(t, target[0], log);

        let puller_ok =
            joints_plausible(&self.puller, &inp.puller_q, &inp.puller_qd) && wrench_plausible(&inp.puller_wrench);
        note_plausibility(&mut self.state.puller_bad, puller_ok, t, "puller", "joint or wrench", log);
        if puller_ok {
            self.command_puller(t - t0, inp);
        }

        self.publish(target, guide)
    }

    /// The camera's sample-and-hold of the guide line (§II-D); a failed sample keeps the last line.
    fn update_camera(&mut self, t: f64, t0: f64, links: &[LinkObservation], log: &mut Vec<Message>) {
        match self.state.camera.update(t - t0, links, LAYERS) {
            CameraEvent::Failed { error, first: true } => {
                log.push(warning(t, format_args!("vision: {error}; holding the last guide line")))
            }
            CameraEvent::Recovered => log.push(event(t, "vision recovered")),
            _ => {}
        }
    }

    /// Starts the sequence from the knife's measured pose, so that a first configuration away from
    /// home gives no jump in the desired trajectory.
    fn start_sequencer(&mut self, t: f64, q: &[f64; 7]) {
        let pose = *lwr::kinematics::forward(&self.cutter.model, &mut self.cutter.data, &Vector7::from(*q));
        let p = pose.translation;
        self.state.sequencer = Some(Sequencer::new(t, [p[0], p[1], p[2]], heading_of(&pose.rotation)));
    }

    /// The desired knife state at t (None until the sequence has started), passages and phases advanced.
    /// In Experiment 2 the cut follows the guide shifted by the filtered Δy and its rate (eqs. 18–19):
    /// Δy goes in while the knife was cutting when the step began (so the rise starts where the cut
    /// ended), its rate while it cuts after.
    fn desired_knife_state(
        &mut self,
        t: f64,
        guide: Option<Quadratic>,
        q: &[f64; 7],
        links: &[LinkObservation],
        log: &mut Vec<Message>,
    ) -> Option<Desired> {
        let seq = self.state.sequencer.as_mut()?;
        let local = self.params.local_update;
        let dy = if local && seq.is_cutting() { self.state.dy } else { 0.0 };
        let mut events = vec![];
        let mut d = seq.step(t, guide, dy, &self.params.sequence, &mut events);
        if local && seq.is_cutting() {
            d.v[1] += self.state.dy_rate;
        }
        for e in events {
            match e {
                SequencerEvent::PassageStarted { passage, curve } => {
                    log.push(event(
                        t,
                        format_args!(
                            "passage {passage}: guide y = {:.5} x² + {:.5} x + {:.5}",
                            curve.a2, curve.a1, curve.a0
                        ),
                    ));
                    self.check_plan(t, passage, &curve, q, links, log);
                }
                SequencerEvent::NoGuide { passage } => {
                    log.push(warning(t, format_args!("no guide line for passage {passage}; retracting and waiting")))
                }
                SequencerEvent::PhaseChanged(_) => {}
            }
        }
        Some(d)
    }

    /// The plan checks of passage `passage` (1-based) on `curve`, from the cutter at `q`, against the `links`
    /// the camera sees: each failed check is a warning, and `plan_feasible` goes false.
    fn check_plan(
        &mut self,
        t: f64,
        passage: usize,
        curve: &Quadratic,
        q: &[f64; 7],
        links: &[LinkObservation],
        log: &mut Vec<Message>,
    ) {
        let cfg = &self.params.sequence;
        let Some(depth) = cfg.depths.get(passage.wrapping_sub(1)).copied() else { return };
        for problem in check_passage(&mut self.cutter, q, curve, depth, cfg, links) {
            log.push(warning(t, format_args!("passage {passage}: {problem}")));
            self.state.plan_feasible = false;
        }
    }

    /// In experiment 2, while the knife cuts at `x` where the camera sees no column of the guide line (its fit
    /// would be extrapolated, [`crate::vision::GuideLine::sees`]), Δy holds ([`Controller::advance`]): warns
    /// once per passage and lowers `plan_feasible`, the meat having left the guide line the cut follows (§3.9).
    fn note_guide_at_knife(&mut self, t: f64, x: f64, log: &mut Vec<Message>) {
        let (Some(seq), Some((_, g))) = (self.state.sequencer.as_ref(), self.state.camera.held.as_ref()) else {
            return;
        };
        let passage = seq.passage + 1;
        let cutting = self.params.local_update && seq.cut_curve().is_some();
        if !cutting || g.sees(x) || self.state.update_held_in == Some(passage) {
            return;
        }
        let (first, last) =
            (g.columns.first().copied().unwrap_or(f64::NAN), g.columns.last().copied().unwrap_or(f64::NAN));
        log.push(warning(
            t,
            format_args!(
                "passage {passage}: the knife at x = {x:.3} m is {:.3} m from the nearest column the camera sees \
                 (x {first:.3} to {last:.3} m), beyond {GUIDE_REACH} column spacings of {:.3} m: the guide line's fit \
                 is not the meat there; the local update holds Δy = {:.1} mm",
                g.distance_to_columns(x),
                g.column_pitch,
                self.state.dy * 1e3
            ),
        ));
        self.state.update_held_in = Some(passage);
        self.state.plan_feasible = false;
    }

    /// The cutting robot's torques for the desired state `d` (eqs. 15–17), clamped to the limits and
    /// held if not finite; the largest tracking errors of the cuts are kept as diagnostics.
    fn command_cutter(&mut self, d: &Desired, inp: &Inputs) {
        let (q, qd) = (Vector7::from(inp.cutter_q), Vector7::from(inp.cutter_qd));
        let c = cutting_torque(&mut self.cutter, &q, &qd, d, &self.params.cutting);
        let tau = saturate(&c.tau, &self.cutter.model.limits().tau_max);
        if finite(tau.as_slice()) {
            self.state.last_cutter_tau = tau.into();
        }
        if self.state.sequencer.as_ref().is_some_and(Sequencer::is_cutting) {
            let e = &mut self.state.max_cut_error;
            e[0] = e[0].max(c.error.fixed_rows::<3>(0).norm());
            e[1] = e[1].max(c.error.fixed_rows::<3>(3).norm());
        }
    }

    /// The pulling robot's torques (eq. 20) at `elapsed` seconds into the run: the pose held where the
    /// first plausible reading found it, the pull set point ramped along y. Clamped, held if not finite.
    fn command_puller(&mut self, elapsed: f64, inp: &Inputs) {
        let (q, qd) = (Vector7::from(inp.puller_q), Vector7::from(inp.puller_qd));
        let (p, r) = *self.state.puller_hold.get_or_insert_with(|| {
            let pose = lwr::kinematics::forward(&self.puller.model, &mut self.puller.data, &q);
            (pose.translation.into(), pose.rotation.into())
        });
        let h_d = Vector6::new(
            0.0,
            pull_set_point(self.params.pull_force, self.params.pull_ramp, elapsed),
            0.0,
            0.0,
            0.0,
            0.0,
        );
        let (p, r, h) = (Vector3::from(p), Matrix3::from(r), Vector6::from(inp.puller_wrench));
        let c = pulling_torque(&mut self.puller, &q, &qd, &p, &r, &h_d, &h, &self.params.pulling);
        let tau = saturate(&c.tau, &self.puller.model.limits().tau_max);
        if finite(tau.as_slice()) {
            self.state.last_puller_tau = tau.into();
        }
    }

    /// Stores and returns the outputs of this communication point.
    fn publish(&mut self, target: [f64; 3], guide: Option<Quadratic>) -> Outputs {
        let seq = self.state.sequencer.as_ref();
        let g = guide.unwrap_or(Quadratic { a0: 0.0, a1: 0.0, a2: 0.0 });
        self.state.outputs = Outputs {
            cutter_tau: self.state.last_cutter_tau,
            puller_tau: self.state.last_puller_tau,
            target,
            guide: [g.a0, g.a1, g.a2],
            dy: self.state.dy,
            passage: seq.map_or(0, Sequencer::passage_number),
            phase: seq.map_or(Phase::Hold, |s| s.phase).number(),
            plan_feasible: self.state.plan_feasible,
        };
        self.state.outputs.clone()
    }

    /// Advances the internal filters over the step [t, t + h] (after [`Controller::compute`] at t).
    pub fn advance(&mut self, h: f64) {
        let seq = match self.state.sequencer.as_ref() {
            Some(s) => s,
            None => return,
        };
        // Eq. (19) needs y_g at the knife: where the camera sees no column near it, Δy holds.
        let raw = match (self.params.local_update, seq.cut_curve(), self.state.camera.held.as_ref()) {
            (true, Some(fitted), Some((_, current))) => {
                let x = self.state.outputs.target[0];
                current.y_near(x).map_or(self.state.dy, |y_g| y_g - fitted.y(x))
            }
            (true, Some(_), None) => self.state.dy, // no camera: hold
            _ => 0.0,
        };
        if !(h > 0.0) {
            return;
        }
        // First-order low-pass, exact for a held input: y += (u − y)(1 − e^{−h/T}).
        let tf = self.params.dy_filter;
        let a = if tf > 0.0 { 1.0 - (-h / tf).exp() } else { 1.0 };
        let next = self.state.dy + (raw - self.state.dy) * a;
        self.state.dy_rate = if tf > 0.0 { (raw - next) / tf } else { 0.0 };
        self.state.dy = if next.is_finite() { next } else { 0.0 };
        if !self.state.dy_rate.is_finite() {
            self.state.dy_rate = 0.0;
        }
    }

    /// One communication step: outputs from the inputs at `t`, then the filters advanced to `t + h`.
    pub fn step(&mut self, t: f64, h: f64, inp: &Inputs, log: &mut Vec<Message>) -> Outputs {
        let out = self.compute(t, inp, log);
        self.advance(h);
        out
    }
}

/// Clamps each torque to ±its limit (N·m); a non-finite entry stays NaN, so the caller holds the last good torques.
fn saturate(tau: &Vector7, max: &Vector7) -> Vector7 {
    Vector7::from_fn(|i, _| {
        let t = tau[i];
        if t.is_finite() {
            t.clamp(-max[i], max[i])
        } else {
            f64::NAN
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_inputs_give_finite_torques_and_start_passage_one() {
        let mut c = Controller::new(Params::default());
        let mut log = vec![];
        let inp = Inputs::default();
        let out = c.step(0.0, 1e-3, &inp, &mut log);
        assert!(finite(&out.cutter_tau) && finite(&out.puller_tau));
        assert_eq!((out.passage, out.phase), (1, Phase::Approach.number()));
        assert!(log.iter().all(|m| !m.warning), "{log:?}");
        assert!(out.plan_feasible);
        // At rest at home and on the grasp, with no wrench and no pull yet: the torques are the gravity
        // torques of the controller's models (the knife's target is its measured pose, to rounding).
        for (robot, q, tau) in
            [(Robot::Cutter, inp.cutter_q, out.cutter_tau), (Robot::Puller, inp.puller_q, out.puller_tau)]
        {
            let mut m = RobotModel::new(robot, c.params.friction, c.params.mass_scale);
            let g = lwr::rnea::gravity(&m.model, &mut m.data, &Vector7::from(q));
            assert!(g.amax() > 1.0 && (Vector7::from(tau) - g).amax() < 1e-6 * g.amax(), "{robot:?}: {tau:?} vs {g}");
        }
    }

    #[test]
    fn a_plan_the_robot_cannot_carry_out_is_reported_and_the_output_flag_falls() {
        let mut params = Params::default();
        params.sequence.x_start = 1.3;
        params.sequence.x_end = 1.6;
        let mut c = Controller::new(params);
        let mut log = vec![];
        let out = c.step(0.0, 1e-3, &Inputs::default(), &mut log);
        assert_eq!(out.passage, 1);
        assert!(!out.plan_feasible);
        let warnings: Vec<&str> = log.iter().filter(|m| m.warning).map(|m| m.text.as_str()).collect();
        assert!(
            warnings.iter().any(|w| w.contains("passage 1: the cut is out of the cutting robot's reach")),
            "{warnings:?}"
        );
        assert!(warnings.iter().any(|w| w.contains("outside the cut's x range")), "{warnings:?}");
        // the controller still commands (the checks report, they do not stop the sequence)
        assert!(finite(&out.cutter_tau) && finite(&out.puller_tau));
        // latched: still false later
        assert!(!c.step(1e-3, 1e-3, &Inputs::default(), &mut log).plan_feasible);
    }

    #[test]
    fn bad_inputs_hold_the_last_command_and_log_once() {
        let mut c = Controller::new(Params::default());
        let mut log = vec![];
        let good = Inputs::default();
        let first = c.step(0.0, 1e-3, &good, &mut log);
        let mut bad = good.clone();
        bad.cutter_q[2] = 1e6;
        bad.puller_wrench[1] = f64::NAN;
        bad.links.iter_mut().for_each(|l| l.intact = false);
        let mut outs = vec![];
        for i in 1..100 {
            outs.push(c.step(i as f64 * 1e-3, 1e-3, &bad, &mut log));
        }
        for o in &outs {
            assert_eq!(o.cutter_tau, first.cutter_tau);
            assert_eq!(o.puller_tau, first.puller_tau);
        }
        let warnings = log.iter().filter(|m| m.warning).count();
        assert_eq!(warnings, 3, "{log:?}"); // cutter, puller, vision: once each
                                            // Good inputs again: the outputs are, to the bit, those of a controller
                                            // that never saw the bad
                                            // ones (nothing of the bad run is left in the state; the held guide line is
                                            // the same curve).
        let back = c.step(0.1, 1e-3, &good, &mut log);
        let mut fresh = Controller::new(Params::default());
        let reference = (0..=100).map(|i| fresh.step(i as f64 * 1e-3, 1e-3, &good, &mut vec![])).last();
        assert_eq!(Some(&back), reference.as_ref());
        assert!(log.last().is_some_and(|m| !m.warning && m.text.contains("puller sensors plausible again")), "{log:?}");
    }

    #[test]
    fn reset_gives_a_fresh_controller() {
        let mut c = Controller::new(Params { local_update: true, ..Params::default() });
        let mut fresh = c.clone();
        let inp = Inputs::default();
        for i in 0..3000 {
            c.step(i as f64 * 1e-3, 1e-3, &inp, &mut vec![]);
        }
        c.reset();
        for i in 0..100 {
            let t = 3.0 + i as f64 * 1e-3;
            assert_eq!(c.step(t, 1e-3, &inp, &mut vec![]), fresh.step(t, 1e-3, &inp, &mut vec![]), "t = {t}");
        }
    }

    #[test]
    fn without_any_guide_line_the_cutter_waits_at_a_safe_height() {
        let mut c = Controller::new(Params::default());
        let mut log = vec![];
        let mut inp = Inputs::default();
        inp.links.clear();
        for i in 0..50 {
            let o = c.step(i as f64 * 1e-3, 1e-3, &inp, &mut log);
            assert_eq!(o.phase, Phase::Hold.number());
            assert!(finite(&o.cutter_tau) && o.target[2] >= 0.45 - 1e-9);
        }
        assert!(log.iter().any(|m| m.warning && m.text.contains("vision")));
    }

    #[test]
    fn implausible_joint_readings_are_non_finite_or_beyond_the_slack() {
        let c = Controller::new(Params::default());
        let (q, qd) = (Inputs::default().cutter_q, [0.1; 7]);
        assert!(joints_plausible(&c.cutter, &q, &qd));
        let l = *c.cutter.model.limits();
        for bad in
            [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, l.q_max[3] + Q_SLACK + 1e-9, l.q_min[3] - Q_SLACK - 1e-9]
        {
            let mut b = q;
            b[3] = bad;
            assert!(!joints_plausible(&c.cutter, &b, &qd), "q = {bad}");
        }
        for bad in [f64::NAN, f64::INFINITY, -QD_FACTOR * l.qd_max[6] * 1.001] {
            let mut b = qd;
            b[6] = bad;
            assert!(!joints_plausible(&c.cutter, &q, &b), "qd = {bad}");
        }
    }

    #[test]
    fn compute_is_idempotent_in_time() {
        let mut c = Controller::new(Params { local_update: true, ..Params::default() });
        let mut log = vec![];
        let inp = Inputs::default();
        let a = c.compute(0.0, &inp, &mut log);
        let b = c.compute(0.0, &inp, &mut log);
        assert_eq!(a, b);
    }

    /// Experiment 2 to mid-cut of passage 1 on the nominal grid, then `seen` columns intact, each raised by 1 cm
    /// per column from the first (a valley the fit follows where it is seen); Δy before the change, after
    /// 0.5 s, and the log of that half second.
    fn half_a_second_on(seen: std::ops::Range<usize>) -> (f64, f64, bool, Vec<Message>) {
        let mut c = Controller::new(Params { local_update: true, ..Params::default() });
        let nominal = Inputs::default();
        let h = 1e-3;
        let mut t = 0.0;
        for _ in 0..4500 {
            c.step(t, h, &nominal, &mut vec![]);
            t += h;
        }
        let before = c.state.dy;
        let mut bent = nominal.clone();
        for (k, l) in bent.links.iter_mut().enumerate() {
            let column = k / LAYERS;
            l.intact = seen.contains(&column);
            l.p[1] += 0.01 * column as f64;
        }
        let mut log = vec![];
        let mut feasible = true;
        for _ in 0..500 {
            feasible = c.step(t, h, &bent, &mut log).plan_feasible;
            t += h;
        }
        (before, c.state.dy, feasible, log)
    }

    /// The irregular valley's last passage (docs/results.md "Other meats"): the knife past the last columns the
    /// camera still sees, whose fit extrapolated there lies centimetres off the meat. Eq. (19) has no y_g there,
    /// so Δy holds (bit for bit), the controller says so once and `plan_feasible` falls; with the columns
    /// around the knife seen, the same valley is followed.
    #[test]
    fn the_local_update_holds_where_the_camera_sees_no_column_near_the_knife() {
        let (before, after, feasible, log) = half_a_second_on(0..4);
        assert_eq!(after.to_bits(), before.to_bits(), "Δy {before} → {after}");
        let warnings: Vec<&str> = log.iter().filter(|m| m.warning).map(|m| m.text.as_str()).collect();
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        assert!(
            warnings[0].contains("passage 1: the knife at x = 0.") && warnings[0].contains("holds"),
            "{warnings:?}"
        );
        assert!(!feasible);

        let (before, after, feasible, log) = half_a_second_on(0..13);
        assert!((after - before).abs() > 0.01, "the valley seen at the knife is followed: Δy {before} → {after}");
        assert!(feasible && log.iter().all(|m| !m.warning), "{log:?}");
    }
}
