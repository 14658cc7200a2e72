//! [`Data`]: the per-call workspace and results of the algorithms (Pinocchio's `Data`).
//!
//! Built once from a [`Model`] with [`Data::new`]; every array is fixed-size and lives inside the
//! struct, so no algorithm allocates. Each algorithm writes its result into a documented field and
//! also returns it. A field is valid after the algorithm that writes it was called, for the inputs of
//! that call; nothing is cached implicitly between calls.

use crate::math::{Matrix3, Matrix6x7, Matrix7, Placement, Vector3, Vector6, Vector7, NJ};
use crate::mdh::MdhRotation;
use crate::model::Model;

/// Articulated-body inertia of one link in its own frame, about its frame origin, in 3×3 blocks of
/// the spatial inertia `[[I, H], [Hᵀ, M]]` acting on `[ω; v]` and giving `[n; f]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct ArticulatedInertia {
    pub i: Matrix3,
    pub h: Matrix3,
    pub m: Matrix3,
}

/// Workspace and results for one [`Model`].
#[derive(Clone, Debug, PartialEq)]
pub struct Data {
    /// World placement of MDH frames 0..7 (`frames[j]` = frame j; `frames[0]` = the base).
    /// Written by [`crate::kinematics::forward`].
    pub frames: [Placement; NJ + 1],
    /// World placement of the tool frame: origin at the tool point, axes of frame 7
    /// (the paper's `x_i = [R_i p_i; 0 1]`, eq. 1). Written by [`crate::kinematics::forward`].
    pub tool: Placement,
    /// Geometric Jacobian of the tool point, world axes, rows `[v; ω]` (eq. 1: `ẋ = J q̇`).
    /// Written by [`crate::jacobian::tool_jacobian`].
    pub jacobian: Matrix6x7,
    /// `J̇ q̇` = `[a; ω̇]` of the tool point at q̈ = 0: classical acceleration of the tool point (m/s²)
    /// and angular acceleration of link 7 (rad/s²), world axes (eq. 1, 15, 20).
    /// Written by [`crate::jdot::tool_jdot_qd`].
    pub jdot_qd: Vector6,
    /// `[v; ω]` of the tool point (m/s, rad/s), world axes. Written by [`crate::kinematics::tool_velocity`]
    /// and [`Data::update_all`].
    pub tool_velocity: Vector6,
    /// Joint-space inertia matrix A(q) (kg·m², both triangles; eq. 2), including the rotor inertias.
    /// Written by [`crate::crba::mass_matrix`].
    pub mass_matrix: Matrix7,
    /// H(q, q̇) = C(q, q̇) q̇ + g(q) + f_v ∘ q̇ (N·m; eq. 2). Written by [`crate::rnea::nonlinear_effects`].
    pub nonlinear_effects: Vector7,
    /// g(q): the torques that hold the arm still against gravity (N·m). Written by [`crate::rnea::gravity`].
    pub gravity_torque: Vector7,
    /// Inverse-dynamics result τ (N·m). Written by [`crate::rnea::rnea`].
    pub tau: Vector7,
    /// Forward-dynamics result q̈ (rad/s²). Written by [`crate::aba::aba`] and
    /// [`crate::forward_dynamics::forward_dynamics_cholesky`].
    pub qdd: Vector7,

    // ---- scratch ----
    /// R_{j-1,j} of every joint at the last q.
    pub(crate) rot: [MdhRotation; NJ],
    /// Local-frame (frame j) angular velocity, angular acceleration, origin acceleration (RNEA) or
    /// spatial velocity parts (ABA).
    pub(crate) w: [Vector3; NJ],
    pub(crate) wd: [Vector3; NJ],
    pub(crate) a: [Vector3; NJ],
    /// Local force and moment (RNEA), or articulated bias force `[n; f]` (ABA).
    pub(crate) f: [Vector3; NJ],
    pub(crate) n: [Vector3; NJ],
    /// ABA: articulated inertias, bias accelerations `c = [c_ω; c_v]`, `U = I^A S`, `D`, `u`.
    pub(crate) ia: [ArticulatedInertia; NJ],
    pub(crate) c_w: [Vector3; NJ],
    pub(crate) c_v: [Vector3; NJ],
    pub(crate) u_w: [Vector3; NJ],
    pub(crate) u_v: [Vector3; NJ],
    pub(crate) d_inv: [f64; NJ],
    pub(crate) u: [f64; NJ],
    /// CRBA: world composite inertia of links j..7 about the world origin (mass, first moment,
    /// rotational inertia) and the Plücker joint axes `[z_j; o_j × z_j]`.
    pub(crate) comp_mass: [f64; NJ],
    pub(crate) comp_h: [Vector3; NJ],
    pub(crate) comp_k: [Matrix3; NJ],
}

impl Data {
    /// A workspace for `model` (all results zero, frames at identity).
    pub fn new(_model: &Model) -> Data {
        let z3 = [Vector3::zeros(); NJ];
        Data {
            frames: [Placement::identity(); NJ + 1],
            tool: Placement::identity(),
            jacobian: Matrix6x7::zeros(),
            jdot_qd: Vector6::zeros(),
            tool_velocity: Vector6::zeros(),
            mass_matrix: Matrix7::zeros(),
            nonlinear_effects: Vector7::zeros(),
            gravity_torque: Vector7::zeros(),
            tau: Vector7::zeros(),
            qdd: Vector7::zeros(),
            rot: [MdhRotation::default(); NJ],
            w: z3,
            wd: z3,
            a: z3,
            f: z3,
            n: z3,
            ia: [ArticulatedInertia::default(); NJ],
            c_w: z3,
            c_v: z3,
            u_w: z3,
            u_v: z3,
            d_inv: [0.0; NJ],
            u: [0.0; NJ],
            comp_mass: [0.0; NJ],
            comp_h: z3,
            comp_k: [Matrix3::zeros(); NJ],
        }
    }

    /// Everything the controller needs each step, in one pass that shares the kinematics:
    /// frames and tool pose, J, J̇q̇, tool velocity, A(q) and H(q, q̇) (eqs. 1, 2, 15–17, 20).
    /// Equivalent to calling `forward`, `tool_jacobian`, `tool_jdot_qd`, `tool_velocity`,
    /// `mass_matrix` and `nonlinear_effects` in turn.
    pub fn update_all(&mut self, model: &Model, q: &Vector7, qd: &Vector7) {
        self.update_kinematics(model, q, qd);
        crate::crba::compute_from_frames(model, self);
        self.nonlinear_effects = crate::rnea::compute_from_rotations(model, self, qd, None, true, None);
    }

    /// The kinematic part of [`Data::update_all`] alone: frames and tool pose, J, tool velocity and
    /// J̇q̇ at (q, q̇) (eqs. 1, 15, 20), from one forward-kinematics pass; A and H are not touched.
    /// A computed-torque law needs no more than this: it can evaluate τ = A w + H (eq. 17) as one
    /// RNEA at q̈ = w on the same frames, [`crate::rnea::rnea_from_frames`], instead of forming A.
    pub fn update_kinematics(&mut self, model: &Model, q: &Vector7, qd: &Vector7) {
        crate::kinematics::forward(model, self, q);
        crate::jacobian::compute_from_frames(model, self);
        self.tool_velocity = self.jacobian * qd;
        crate::jdot::compute_from_frames(model, self, qd);
    }
}
