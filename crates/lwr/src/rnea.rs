//! Inverse dynamics by the recursive Newton–Euler algorithm (Khalil & Dombre, ch. 9), in the MDH
//! link frames, with an optional external wrench at the tool point: the paper's eq. (2).
//!
//! Sign convention (reference/lwr/README.md): the wrench `F = [f; m]` is exerted **by the environment
//! on the tool**, world axes, moment about the tool point, and
//! `A(q) q̈ + H(q, q̇) = τ + Jᵀ F`, so `rnea(q, q̇, q̈, F) = A q̈ + H − Jᵀ F`.
//! The paper writes eq. (2) as `τ = A q̈ + H + Jᵀ h` with `h` the wrench the robot exerts on the
//! environment: `h = −F`. Same equation.
//!
//! `H = C q̇ + g + f_v ∘ q̇` includes the model's viscous friction (zero unless set) and the rotor
//! inertias enter as `I_a ∘ q̈`.
//!
//! Forward pass (frame j, gravity folded into the base acceleration `a_0 = −g`):
//! `ω_j = Rᵀω_{j-1} + q̇_j z`, `ω̇_j = Rᵀω̇_{j-1} + Rᵀω_{j-1} × q̇_j z + q̈_j z`,
//! `a_j = Rᵀ(a_{j-1} + ω̇_{j-1} × p_j + ω_{j-1} × (ω_{j-1} × p_j))`;
//! link wrench about o_j with first moment `ms = m c` and inertia `J_o` about o_j:
//! `F_j = m a_j + ω̇_j × ms + ω_j × (ω_j × ms)`, `N_j = J_o ω̇_j + ω_j × J_o ω_j + ms × a_j`.
//! Backward pass: `f_j = F_j + R f_{j+1}`, `n_j = N_j + R n_{j+1} + p_{j+1} × R f_{j+1}`, `τ_j = n_j · z_j`.

use crate::data::Data;
use crate::math::{Vector3, Vector6, Vector7, NJ};
use crate::model::Model;

/// `(f, n)` of an external wrench on link 7, frame-7 axes, moment about o_7.
type LocalWrench = (Vector3, Vector3);

/// Converts a world wrench at the tool point to frame 7 (needs `data.frames` current).
pub(crate) fn wrench_to_frame7(model: &Model, data: &Data, wrench: &Vector6) -> LocalWrench {
    let r7t = data.frames[NJ].rotation.transpose();
    let f = r7t * Vector3::new(wrench[0], wrench[1], wrench[2]);
    let m = r7t * Vector3::new(wrench[3], wrench[4], wrench[5]);
    // Moment about o_7 = moment about the tool point + (tool − o_7) × f.
    (f, m + model.tool_offset().cross(&f))
}

/// Inverse dynamics τ = A(q) q̈ + H(q, q̇) − Jᵀ F (N·m), eq. (2). `wrench_on_tool` is F = [f (N); m (N·m)]
/// exerted by the environment on the tool, world axes, moment about the tool point.
/// Stores τ in `data.tau`.
pub fn rnea(
    model: &Model,
    data: &mut Data,
    q: &Vector7,
    qd: &Vector7,
    qdd: &Vector7,
    wrench_on_tool: Option<&Vector6>,
) -> Vector7 {
    crate::kinematics::prepare_dynamics(model, data, q, wrench_on_tool.is_some());
    rnea_from_frames(model, data, qd, qdd, wrench_on_tool)
}

/// [`rnea`] at the configuration of the last [`crate::kinematics::forward`] on `data` (or
/// [`Data::update_kinematics`], [`Data::update_all`], or any call that runs it): τ = A(q) q̈ + H(q, q̇) − Jᵀ F
/// (N·m), eq. (2), reusing the joint rotations and frames already in `data` instead of recomputing them
/// from q. The caller guarantees that `data` holds the kinematics of the intended q. With q̈ = w this is
/// the computed-torque law τ = A w + H of eq. (17) without forming A: one Newton–Euler pass with q̈
/// replaced by w (how Khalil & Dombre evaluate the computed-torque law) costs less than CRBA plus H
/// plus the product. Same wrench convention as [`rnea`]. Stores τ in `data.tau`.
pub fn rnea_from_frames(
    model: &Model,
    data: &mut Data,
    qd: &Vector7,
    qdd: &Vector7,
    wrench_on_tool: Option<&Vector6>,
) -> Vector7 {
    let ext = wrench_on_tool.map(|w| wrench_to_frame7(model, data, w));
    data.tau = compute_from_rotations(model, data, qd, Some(qdd), true, ext);
    data.tau
}

/// H(q, q̇) = C(q, q̇) q̇ + g(q) + f_v ∘ q̇ (N·m), eq. (2): RNEA at q̈ = 0 (Pinocchio's
/// `nonLinearEffects` when friction is zero). Stores it in `data.nonlinear_effects`.
pub fn nonlinear_effects(model: &Model, data: &mut Data, q: &Vector7, qd: &Vector7) -> Vector7 {
    crate::kinematics::update_joint_rotations(model, data, q);
    data.nonlinear_effects = compute_from_rotations(model, data, qd, None, true, None);
    data.nonlinear_effects
}

/// g(q) (N·m): the joint torques that hold the arm still (RNEA at q̇ = q̈ = 0). Stores it in
/// `data.gravity_torque`.
pub fn gravity(model: &Model, data: &mut Data, q: &Vector7) -> Vector7 {
    crate::kinematics::update_joint_rotations(model, data, q);
    data.gravity_torque = gravity_from_rotations(model, data);
    data.gravity_torque
}

/// RNEA with q̇ = q̈ = 0: the base acceleration −g is only rotated into each frame, the link wrench
/// about o_j is (m a_j, ms_j × a_j), and the backward pass is the general one.
pub(crate) fn gravity_from_rotations(model: &Model, data: &mut Data) -> Vector7 {
    let mut a = -model.gravity_base;
    for k in 0..NJ {
        a = data.rot[k].apply_t(&a);
        data.f[k] = a * model.inertials()[k].mass;
        data.n[k] = model.first_moment[k].cross(&a);
    }
    backward(model, data)
}

/// C(q, q̇) q̇ (N·m): the Coriolis and centrifugal torques alone (no gravity, no friction).
pub fn coriolis(model: &Model, data: &mut Data, q: &Vector7, qd: &Vector7) -> Vector7 {
    crate::kinematics::update_joint_rotations(model, data, q);
    let with_friction = compute_from_rotations(model, data, qd, None, false, None);
    with_friction - model.viscous_friction().component_mul(qd)
}

/// RNEA from the joint rotations already in `data.rot`.
pub(crate) fn compute_from_rotations(
    model: &Model,
    data: &mut Data,
    qd: &Vector7,
    qdd: Option<&Vector7>,
    with_gravity: bool,
    ext: Option<LocalWrench>,
) -> Vector7 {
    let mut w = Vector3::zeros();
    let mut wd = Vector3::zeros();
    let mut a = if with_gravity { -model.gravity_base } else { Vector3::zeros() };
    for k in 0..NJ {
        let g = &model.geometry[k];
        let rot = &data.rot[k];
        if g.has_offset {
            a += wd.cross(&g.p) + w.cross(&w.cross(&g.p));
        }
        a = rot.apply_t(&a);
        let wp = rot.apply_t(&w);
        let qdk = qd[k];
        w = Vector3::new(wp.x, wp.y, wp.z + qdk);
        wd = rot.apply_t(&wd);
        // Rᵀω_{j-1} × q̇_j z = q̇_j (ω_y, −ω_x, 0)
        wd.x += qdk * wp.y;
        wd.y -= qdk * wp.x;
        if let Some(qdd) = qdd {
            wd.z += qdd[k];
        }
        let ms = &model.first_moment[k];
        let jo = &model.inertia_origin[k];
        let mass = model.inertials()[k].mass;
        data.f[k] = a * mass + wd.cross(ms) + w.cross(&w.cross(ms));
        data.n[k] = jo * wd + w.cross(&(jo * w)) + ms.cross(&a);
    }
    if let Some((fe, ne)) = ext {
        data.f[NJ - 1] -= fe;
        data.n[NJ - 1] -= ne;
    }
    let mut tau = backward(model, data);
    tau += model.viscous_friction().component_mul(qd);
    if let Some(qdd) = qdd {
        tau += model.rotor_inertia().component_mul(qdd);
    }
    tau
}

/// Backward pass: sums the link wrenches `data.f`, `data.n` from the tip, returns τ_j = n_j · z_j.
#[inline]
fn backward(model: &Model, data: &Data) -> Vector7 {
    let mut tau = Vector7::zeros();
    let mut f = Vector3::zeros();
    let mut n = Vector3::zeros();
    for k in (0..NJ).rev() {
        if k + 1 < NJ {
            let rot = &data.rot[k + 1];
            let rf = rot.apply(&f);
            n = rot.apply(&n);
            if model.geometry[k + 1].has_offset {
                n += model.geometry[k + 1].p.cross(&rf);
            }
            f = rf;
        }
        f += data.f[k];
        n += data.n[k];
        tau[k] = n.z;
    }
    tau
}
