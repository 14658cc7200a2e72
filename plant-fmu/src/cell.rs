//! The cell (docs/design.md §2), plain Rust without FMI: both LWR4+ arms driven by joint torques with
//! viscous joint friction, the puller's 6-D grasp spring to muscle B's grasp patch, the modal meat
//! with its aponeurosis links and table friction, and the knife cutting links at every internal step.
//!
//! # Integrator
//! Semi-implicit (symplectic) Euler on the whole coupled state, one force evaluation per internal
//! step (default 1 ms): every force (joint torques, friction, grasp spring, modal stiffness, links,
//! table friction) is evaluated at `(q, v)`, then `v += h a`, then `q += h v` with the new `v`. The
//! meat's linear damping (modal and links) and the table friction's slope at rest are taken
//! implicitly ([`meat::implicit`]: `Δv = h (M + h C₀)⁻¹ F`, a matrix cached per set of intact links),
//! everything else explicitly. First order, symplectic for the springs, one evaluation per step.
//!
//! Stability: the explicit rates must keep `h ω < 2` (undamped mode) and `h d < 2` (damping rate d).
//! The test `stability_margins_of_the_default_cell` computes them (grasp translation and rotation, the
//! highest meat mode with all links, grasp damping, joint friction at the lightest joint) and asserts
//! h·rate < 1 for each at the default 1 ms. The two stiff rates, the modal + link damping and the table
//! friction's slope μN/v_reg at rest, are the implicit ones. The convergence test
//! (`halving_the_internal_step_…`) checks that halving the step changes the key figures by less than
//! 1 % and cuts the same links.
//!
//! # Grasp spring
//! The puller's tool point is tied to the material point `p_att = r_g + d₀ + u + θ × d₀` of B,
//! with `r_g` the patch reference point, `(u, θ)` the patch's RBE3 displacement and small rotation,
//! and `d₀ = p_tool(q₀) − r_g` the initial offset (so the spring carries no force at the start).
//! Force on the tool `f = −k (p_tool − p_att) − c (v_tool − ṗ_att)`; moment
//! `m = −k_r (φ − θ) − c_r (ω_tool − θ̇)` with `φ = log(R_tool R_tool(q₀)ᵀ)`. The meat receives
//! `−f` at `p_att` and `−m`, i.e. `[−f; −m + d₀ × (−f)]` about `r_g` (power-consistent with the
//! linearized `p_att`). The force sensor reads `[−f; −m]`: the wrench the robot exerts on the meat
//! at the tool point, world axes.

use cell_interface::names::{self, Joint, Robot as Arm};
use lwr::math::log3;
use lwr::{aba, kinematics, Data, Matrix3, Model, Robot, Vector3, Vector6, Vector7};
use meat::modal_file::ModalData;
use meat::{CutParams, CutTest, MeatModel, MeatParams, MeatState, MeatWorkspace};
use serde::{Deserialize, Serialize};

/// Which cut test runs at every internal step (see [`meat::cutting`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum CutMode {
    /// The knife tip's swept segment over the step (default): no link is skipped at any step size.
    #[default]
    Swept,
    /// The paper's instantaneous test, eqs. (3)-(6) (eq. 6 normalized, typo y_k → y_c corrected).
    Instantaneous,
}

/// The cell's parameters (docs/design.md §2 defaults). Fixed after initialization.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellParams {
    /// Initial joint positions of the cutting robot (rad).
    pub cutter_q0: [f64; 7],
    /// Initial joint positions of the pulling robot (rad).
    pub puller_q0: [f64; 7],
    /// Viscous friction of every joint of both robots (N·m·s/rad).
    pub joint_friction: f64,
    /// Grasp spring translational stiffness (N/m).
    pub grasp_stiffness: f64,
    /// Grasp spring rotational stiffness (N·m/rad).
    pub grasp_rot_stiffness: f64,
    /// Grasp spring translational damping (N·s/m).
    pub grasp_damping: f64,
    /// Grasp spring rotational damping (N·m·s/rad).
    pub grasp_rot_damping: f64,
    /// Aponeurosis link stiffness per direction (N/m).
    pub link_stiffness: f64,
    /// Aponeurosis link damping per direction (N·s/m).
    pub link_damping: f64,
    /// Table friction coefficient μ on B's bottom (regularized Coulomb).
    pub table_friction: f64,
    /// Regularization velocity of the table friction (m/s); 0.01 m/s by default, twice the modal file's
    /// 5 mm/s (the implicit friction slope is stable for any value).
    pub friction_velocity: f64,
    /// Modal damping ratio ζ of the elastic and correction modes.
    pub modal_damping: f64,
    /// Cut tolerance d (m).
    pub cut_tolerance: f64,
    /// Cut test.
    pub cut_test: CutMode,
    /// Internal (fixed) integration step (s), 1 ms by default: a fully explicit scheme would need 0.25 ms;
    /// with the meat's damping implicit, 1 ms is stable and converged (module docs, docs/design.md §2.9).
    pub internal_step: f64,
    /// Knife drag: impulse (N·s) on the knife tip per link cut, opposite to its motion.
    pub knife_drag: f64,
    /// Frame period of the simulated camera (s); 0: vision outputs at every communication point
    /// (see [`crate::camera`]).
    pub camera_period: f64,
}

impl Default for CellParams {
    fn default() -> Self {
        let q0 = |r: Robot| {
            let q = r.initial_configuration();
            [q[0], q[1], q[2], q[3], q[4], q[5], q[6]]
        };
        Self {
            cutter_q0: q0(Robot::Cutter),
            puller_q0: q0(Robot::Puller),
            joint_friction: 0.1,
            grasp_stiffness: 2e4,
            grasp_rot_stiffness: 50.0,
            grasp_damping: 20.0,
            grasp_rot_damping: 0.05,
            link_stiffness: 400.0,
            link_damping: 2.0,
            table_friction: 0.3,
            friction_velocity: 1e-2,
            modal_damping: 0.1,
            cut_tolerance: CutParams::default().tolerance,
            cut_test: CutMode::Swept,
            internal_step: 1e-3,
            knife_drag: 0.0,
            camera_period: 0.04,
        }
    }
}

impl CellParams {
    /// Checks every parameter; the message names the first bad one (by its FMU name).
    pub fn check(&self) -> Result<(), String> {
        let nonneg = [
            ("joint_friction", self.joint_friction),
            ("grasp_stiffness", self.grasp_stiffness),
            ("grasp_rot_stiffness", self.grasp_rot_stiffness),
            ("grasp_damping", self.grasp_damping),
            ("grasp_rot_damping", self.grasp_rot_damping),
            ("link_stiffness", self.link_stiffness),
            ("link_damping", self.link_damping),
            ("table_friction", self.table_friction),
            ("modal_damping", self.modal_damping),
            ("cut_tolerance", self.cut_tolerance),
            ("knife_drag", self.knife_drag),
            (names::CAMERA_PERIOD, self.camera_period),
        ];
        for (name, v) in nonneg {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be finite and >= 0"));
            }
        }
        if !(self.friction_velocity > 0.0 && self.friction_velocity.is_finite()) {
            return Err(format!("table_friction_velocity = {} must be > 0", self.friction_velocity));
        }
        if !(self.internal_step > 0.0 && self.internal_step <= 0.01) {
            return Err(format!("internal_step = {} s must be in (0, 0.01]", self.internal_step));
        }
        for (robot, q) in [(Arm::Cutter, &self.cutter_q0), (Arm::Puller, &self.puller_q0)] {
            if let Some(i) = q.iter().position(|x| !x.is_finite()) {
                return Err(format!("{} must be finite", names::joint(robot, Joint::Q0, i)));
            }
        }
        Ok(())
    }
}

/// Joint positions (rad) and velocities (rad/s) of one robot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ArmState {
    /// Joint positions (rad).
    #[serde(with = "seven")]
    pub q: Vector7,
    /// Joint velocities (rad/s).
    #[serde(with = "seven")]
    pub qd: Vector7,
}

/// A `Vector7` serialized as its seven components (`#[serde(with = "seven")]`).
pub(crate) mod seven {
    use lwr::Vector7;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(v: &Vector7, s: S) -> Result<S::Ok, S::Error> {
        <[f64; 7]>::from(*v).serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vector7, D::Error> {
        <[f64; 7]>::deserialize(d).map(Vector7::from)
    }
}

/// Everything that evolves: what an FMU state snapshot must hold to resume bit-identically.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CellState {
    /// Cutting robot.
    pub cutter: ArmState,
    /// Pulling robot.
    pub puller: ArmState,
    /// Meat modal state and link flags.
    pub meat: MeatState,
    /// Knife tip at the cutter's q (m, world): the end of the last internal step's swept segment and the
    /// start of the next one.
    pub knife: [f64; 3],
    /// Knife drag impulse still to apply to the tool over the next internal step (N·s, world).
    pub drag_impulse: [f64; 3],
    /// Internal steps taken since initialization.
    pub steps: u64,
}

impl CellState {
    /// Copies `other` into `self` without allocating (same sizes).
    pub fn copy_from(&mut self, other: &CellState) {
        self.cutter = other.cutter;
        self.puller = other.puller;
        self.meat.q.clone_from(&other.meat.q);
        self.meat.v.clone_from(&other.meat.v);
        self.meat.intact.clone_from(&other.meat.intact);
        self.knife = other.knife;
        self.drag_impulse = other.drag_impulse;
        self.steps = other.steps;
    }
}

/// Grasp spring forces at one state.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct GraspForces {
    /// Wrench the meat exerts on the puller's tool (N, N·m; world, moment about the tool point):
    /// the `F` of `lwr`'s `A q̈ + H = τ + Jᵀ F`.
    pub on_tool: Vector6,
    /// Wrench on the meat about the patch reference point r_g (N, N·m; world), as
    /// [`meat::modal_accelerations`] takes it.
    pub on_meat: [f64; 6],
}

/// Constant data of the grasp spring derived from the initial state.
#[derive(Clone, Copy, Debug, PartialEq)]
struct GraspRest {
    /// d₀ = tool point at q₀ − r_g (m, world).
    offset: Vector3,
    /// Tool orientation at q₀.
    rotation: Matrix3,
}

/// The most internal steps one [`Cell::advance`] takes (100 s of simulated time at the default 1 ms step), so
/// that every step returns in bounded time: a longer communication step is refused rather than walked through.
pub const MAX_INTERNAL_STEPS: u64 = 100_000;

/// A failed step: the state was restored to the start of the step.
#[derive(Clone, Debug, PartialEq)]
pub struct StepError {
    /// What went wrong, naming the variable (FMU names).
    pub message: String,
}

/// The cell model and its workspaces.
///
/// Invariant: `cutter_data` and `puller_data` hold both arms' kinematics at the state's q, and `grasp`
/// the grasp forces at the state. Every change of the state ends in [`Cell::evaluate_at_state`], so the
/// step's dynamics and the outputs (sensor, knife) share one kinematics pass per arm and internal step.
#[derive(Clone, Debug)]
pub struct Cell {
    params: CellParams,
    cutter: Model,
    puller: Model,
    cutter_data: Data,
    puller_data: Data,
    meat: MeatModel,
    ws: MeatWorkspace,
    cut: CutParams,
    rest: GraspRest,
    state: CellState,
    grasp: GraspForces,
    backup: CellState,
    /// Cutting robot joint torques (N·m), held over a step.
    pub cutter_tau: Vector7,
    /// Pulling robot joint torques (N·m), held over a step.
    pub puller_tau: Vector7,
}

fn v7(a: &[f64; 7]) -> Vector7 {
    Vector7::from_column_slice(a)
}

/// An LWR4+ model with the cell's viscous friction (N·m·s/rad) at every joint.
fn with_joint_friction(mut model: Model, friction: f64) -> Result<Model, String> {
    model.set_viscous_friction(Vector7::from_element(friction)).map_err(|e| format!("joint_friction: {e}"))?;
    Ok(model)
}

impl Cell {
    /// Builds the cell from the modal data (as read from the modal file) and parameters, at its
    /// initial state: arms at rest at q₀, meat at rest, all links intact.
    pub fn new(data: ModalData, params: CellParams) -> Result<Self, String> {
        params.check()?;
        let meat_params = MeatParams {
            link_stiffness: params.link_stiffness,
            link_damping: params.link_damping,
            friction: params.table_friction,
            friction_velocity: params.friction_velocity,
            damping_ratio: params.modal_damping,
        };
        let meat = MeatModel::with_params(data, meat_params).map_err(|e| format!("modal data: {e}"))?;
        let cutter = with_joint_friction(Model::lwr4_cutter(), params.joint_friction)?;
        let puller = with_joint_friction(Model::lwr4_puller(), params.joint_friction)?;
        let (mut cutter_data, mut puller_data) = (Data::new(&cutter), Data::new(&puller));
        let tool = *kinematics::forward(&puller, &mut puller_data, &v7(&params.puller_q0));
        let rest =
            GraspRest { offset: tool.translation - Vector3::from(meat.grasp_reference), rotation: tool.rotation };
        let knife = kinematics::forward(&cutter, &mut cutter_data, &v7(&params.cutter_q0)).translation;
        let state = CellState {
            cutter: ArmState { q: v7(&params.cutter_q0), qd: Vector7::zeros() },
            puller: ArmState { q: v7(&params.puller_q0), qd: Vector7::zeros() },
            meat: MeatState::new(&meat),
            knife: [knife.x, knife.y, knife.z],
            drag_impulse: [0.0; 3],
            steps: 0,
        };
        let test = match params.cut_test {
            CutMode::Swept => CutTest::Swept,
            CutMode::Instantaneous => CutTest::Instantaneous,
        };
        let mut cell = Self {
            cut: CutParams { tolerance: params.cut_tolerance, test },
            params,
            cutter,
            puller,
            cutter_data,
            puller_data,
            ws: MeatWorkspace::new(&meat),
            meat,
            rest,
            backup: state.clone(),
            state,
            grasp: GraspForces::default(),
            cutter_tau: Vector7::zeros(),
            puller_tau: Vector7::zeros(),
        };
        cell.evaluate_at_state();
        Ok(cell)
    }

    /// The evolving state.
    pub fn state(&self) -> &CellState {
        &self.state
    }

    /// Puts the cell in state `state` (same sizes: of this cell, e.g. a saved copy of its own).
    pub fn set_state(&mut self, state: &CellState) {
        self.state.copy_from(state);
        self.evaluate_at_state();
    }

    /// Re-establishes the invariant of [`Cell`] after a change of the state: both arms' forward kinematics
    /// (the puller's with its tool velocity) and the grasp forces.
    fn evaluate_at_state(&mut self) {
        kinematics::forward(&self.cutter, &mut self.cutter_data, &self.state.cutter.q);
        self.grasp = self.grasp_forces_from_kinematics();
    }

    /// Parameters in force.
    pub fn params(&self) -> &CellParams {
        &self.params
    }

    /// The meat model.
    pub fn meat(&self) -> &MeatModel {
        &self.meat
    }

    /// The cutting robot's model (viscous friction included).
    pub fn cutter_model(&self) -> &Model {
        &self.cutter
    }

    /// The pulling robot's model (viscous friction included).
    pub fn puller_model(&self) -> &Model {
        &self.puller
    }

    /// Grasp spring forces at the current state (see the module docs).
    pub fn grasp_forces(&self) -> GraspForces {
        self.grasp
    }

    /// Grasp spring forces at the state: the puller's tool velocity (and with it its forward kinematics)
    /// at the state's (q, q̇), then the spring of the module docs.
    fn grasp_forces_from_kinematics(&mut self) -> GraspForces {
        let s = &self.state;
        let p = &self.params;
        let twist = kinematics::tool_velocity(&self.puller, &mut self.puller_data, &s.puller.q, &s.puller.qd);
        let tool = self.puller_data.tool;
        let g = meat::grasp_patch_motion(&self.meat, &s.meat);
        let (u, th) = (Vector3::from(g.displacement), Vector3::from(g.rotation));
        let (ud, thd) = (Vector3::from(g.velocity), Vector3::from(g.angular_velocity));
        let d0 = self.rest.offset;
        let rg = Vector3::from(self.meat.grasp_reference);
        let att = rg + d0 + u + th.cross(&d0);
        let att_v = ud + thd.cross(&d0);
        let v_tool = Vector3::new(twist[0], twist[1], twist[2]);
        let w_tool = Vector3::new(twist[3], twist[4], twist[5]);
        let f = -(tool.translation - att) * p.grasp_stiffness - (v_tool - att_v) * p.grasp_damping;
        let phi = log3(&(tool.rotation * self.rest.rotation.transpose()));
        let m = -(phi - th) * p.grasp_rot_stiffness - (w_tool - thd) * p.grasp_rot_damping;
        let fm = -f;
        let mm = -m + d0.cross(&fm);
        GraspForces {
            on_tool: Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z),
            on_meat: [fm.x, fm.y, fm.z, mm.x, mm.y, mm.z],
        }
    }

    /// The force sensor: the wrench the puller exerts on the meat at its tool point
    /// `[fx, fy, fz, mx, my, mz]` (N, N·m; world axes).
    pub fn sensor_wrench(&self) -> [f64; 6] {
        let w = self.grasp.on_tool;
        [-w[0], -w[1], -w[2], -w[3], -w[4], -w[5]]
    }

    /// One internal step of length `h` (s), semi-implicit Euler (see the module docs): every force at the
    /// step's start, then the velocities, then the positions with the new velocities; then the cut test.
    fn substep(&mut self, h: f64) {
        let g = self.grasp;
        let (qdd_p, qdd_c) = self.arm_accelerations(&g, h);
        let dv = meat::implicit_velocity_increment(&self.meat, &self.state.meat, &g.on_meat, h, &mut self.ws);
        let s = &mut self.state;
        for (arm, qdd) in [(&mut s.puller, qdd_p), (&mut s.cutter, qdd_c)] {
            arm.qd += qdd * h;
            arm.q += arm.qd * h;
        }
        for ((q, v), d) in s.meat.q.iter_mut().zip(s.meat.v.iter_mut()).zip(dv) {
            *v += d;
            *q += h * *v;
        }
        self.evaluate_at_state();
        self.cut_links();
        self.state.steps += 1;
    }

    /// Joint accelerations `(puller, cutter)` (rad/s²) at the state: the puller under the grasp wrench, the
    /// cutter under the pending knife drag impulse, spread over this step of length `h` (s). The arms'
    /// kinematics at the state are those the invariant of [`Cell`] keeps.
    fn arm_accelerations(&mut self, g: &GraspForces, h: f64) -> (Vector7, Vector7) {
        let s = &mut self.state;
        let qdd_p =
            aba::aba_from_frames(&self.puller, &mut self.puller_data, &s.puller.qd, &self.puller_tau, Some(&g.on_tool));
        let drag = (s.drag_impulse != [0.0; 3]).then(|| {
            let f = Vector3::from(s.drag_impulse) / h;
            Vector6::new(f.x, f.y, f.z, 0.0, 0.0, 0.0)
        });
        s.drag_impulse = [0.0; 3];
        let qdd_c =
            aba::aba_from_frames(&self.cutter, &mut self.cutter_data, &s.cutter.qd, &self.cutter_tau, drag.as_ref());
        (qdd_p, qdd_c)
    }

    /// Cuts the links the knife tip crossed over the internal step just taken (docs/design.md §2: cutting at every
    /// internal step), and sets the knife drag impulse for the next step.
    fn cut_links(&mut self) {
        let t = self.cutter_data.tool.translation;
        let now = [t.x, t.y, t.z];
        let s = &mut self.state;
        let n_cut = meat::cut(&self.meat, &mut s.meat, s.knife, now, &self.cut);
        if n_cut > 0 && self.params.knife_drag > 0.0 {
            let d = Vector3::from(now) - Vector3::from(s.knife);
            let n = d.norm();
            if n > 0.0 {
                let j = -d * (self.params.knife_drag * n_cut as f64 / n);
                s.drag_impulse = [j.x, j.y, j.z];
            }
        }
        s.knife = now;
    }

    /// The number of internal steps that advance the cell by `h` (s): `internal_step` each, the last one
    /// shortened to land on `h`; computed from `h`, never accumulated, so the same `h` always gives the same
    /// arithmetic. A step size that is not positive and finite, or that needs more than
    /// [`MAX_INTERNAL_STEPS`], is refused (so that a step returns in bounded time).
    pub fn internal_steps(&self, h: f64) -> Result<u64, StepError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(StepError { message: format!("communication step size {h} must be > 0 and finite") });
        }
        let n = (h / self.params.internal_step - 1e-9).ceil().max(1.0);
        if n > MAX_INTERNAL_STEPS as f64 {
            return Err(StepError {
                message: format!(
                    "a step of {h:e} s needs {n:.3e} internal steps of {} s, more than the {MAX_INTERNAL_STEPS} one \
                     step may take",
                    self.params.internal_step
                ),
            });
        }
        Ok(n as u64)
    }

    /// Advances the cell by `h` (s) in [`Cell::internal_steps`]. On failure (a non-finite state) the state is
    /// restored to the start of the step and the error names the first non-finite variable.
    pub fn advance(&mut self, h: f64) -> Result<(), StepError> {
        let n = self.internal_steps(h)?;
        let hi = self.params.internal_step;
        self.backup.copy_from(&self.state);
        for _ in 1..n {
            self.substep(hi);
        }
        self.substep(h - (n - 1) as f64 * hi);
        if let Some(name) = self.first_non_finite() {
            self.state.copy_from(&self.backup);
            self.evaluate_at_state();
            return Err(StepError {
                message: format!(
                    "{name} became non-finite during the step; the state was restored to the step's start"
                ),
            });
        }
        Ok(())
    }

    /// The first non-finite state variable, by its FMU (or descriptive) name.
    pub fn first_non_finite(&self) -> Option<String> {
        let s = &self.state;
        let arms = [
            ((Arm::Cutter, Joint::Q), &s.cutter.q),
            ((Arm::Cutter, Joint::Qd), &s.cutter.qd),
            ((Arm::Puller, Joint::Q), &s.puller.q),
            ((Arm::Puller, Joint::Qd), &s.puller.qd),
        ];
        // Checked every step and nearly always finite: one branch-free pass (it vectorizes) before the search.
        let finite = |v: &[f64]| v.iter().fold(true, |ok, x| ok & x.is_finite());
        if arms.iter().all(|(_, v)| finite(v.as_slice())) && finite(&s.meat.q) && finite(&s.meat.v) {
            return None;
        }
        for ((robot, j), v) in arms {
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Some(names::joint(robot, j, i));
            }
        }
        if let Some(i) = s.meat.q.iter().position(|x| !x.is_finite()) {
            return Some(format!("meat modal coordinate {} (meat.energy)", i + 1));
        }
        if let Some(i) = s.meat.v.iter().position(|x| !x.is_finite()) {
            return Some(format!("meat modal velocity {} (meat.energy)", i + 1));
        }
        None
    }

    /// Knife tip, the cutter's tool point (m, world), at the current state (kept by the step, see
    /// [`CellState::knife`]).
    pub fn knife(&self) -> [f64; 3] {
        self.state.knife
    }

    /// Link midpoints (m, world), link order, docs/design.md §2.4: the vision primitive of §II-D.
    pub fn link_midpoints(&self) -> Vec<[f64; 3]> {
        meat::link_midpoints(&self.meat, &self.state.meat)
    }

    /// Intact links.
    pub fn links_intact(&self) -> usize {
        self.state.meat.links_intact()
    }

    /// Mean layer opening (m).
    pub fn opening(&mut self) -> f64 {
        meat::dynamics::mean_opening_fast(&self.meat, &self.state.meat, &mut self.ws)
    }

    /// Meat mechanical energy (J): modal kinetic + strain + link springs.
    pub fn meat_energy(&mut self) -> f64 {
        meat::energy(&self.meat, &self.state.meat, &mut self.ws)
    }

    /// Force of every link on its B end (N, world; zero for cut links).
    pub fn link_forces(&self) -> Vec<[f64; 3]> {
        meat::link_forces(&self.meat, &self.state.meat)
    }

    /// The meat's link operators (`K_L` and the implicit update's `W⁻¹`, downdated at each cut, so
    /// history-dependent in their last bits; see [`meat::MeatWorkspace`]): an FMU state saves them
    /// along with [`Cell::state`] to resume bit-identically.
    pub fn link_operators(&self) -> meat::LinkOperators {
        self.ws.link_operators()
    }

    /// Puts back link operators saved by [`Cell::link_operators`]; `false` (nothing changed) if
    /// their sizes are not this model's.
    pub fn restore_link_operators(&mut self, ops: &meat::LinkOperators) -> bool {
        self.ws.restore_link_operators(&self.meat, ops)
    }

    /// Table friction force on each friction point of B (N, world x, y) at the current velocities.
    pub fn friction_forces(&self) -> Vec<[f64; 2]> {
        let m = &self.meat;
        let (na, nb) = (m.n_a, m.n_b);
        let vb = &self.state.meat.v[na..];
        let vr2 = m.params.friction_velocity.powi(2);
        let dot = |r: usize| m.friction_rows[r * nb..(r + 1) * nb].iter().zip(vb).map(|(a, b)| a * b).sum::<f64>();
        let velocity = |p: usize| [dot(2 * p), dot(2 * p + 1)];
        m.friction_normal
            .iter()
            .enumerate()
            .map(|(p, nf)| meat::dynamics::table_friction(m.params.friction, *nf, velocity(p), vr2))
            .collect()
    }
}
