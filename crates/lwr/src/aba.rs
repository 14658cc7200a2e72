//! Forward dynamics by the articulated-body algorithm (Featherstone 2008, table 7.1), in the MDH
//! link frames: q̈ = A⁻¹(τ + Jᵀ F − H), the plant's integrand (eq. 2 solved for q̈).
//!
//! Spatial vectors are `[ω; v]` (motion) and `[n; f]` (force) at the origin of the link frame, in its
//! axes; the articulated inertia is kept in 3×3 blocks `[[I, H], [Hᵀ, M]]`. The joint motion subspace
//! of every (revolute, MDH) joint is S = [z; 0] = e₃, so `U = I^A S` is the third column of I^A and
//! `D = I^A_{33} + I_a`. Gravity enters as the base acceleration `[0; −g]`. Viscous friction
//! (−f_v q̇) and the rotor inertia I_a enter as in [`crate::rnea`], and the wrench sign is the same:
//! F on the tool from the environment, world axes, moment about the tool point.

use crate::data::{ArticulatedInertia, Data};
use crate::math::{Matrix3, Vector3, Vector6, Vector7, NJ};
use crate::model::Model;

/// q̈ (rad/s²) at (q, q̇) under joint torques τ (N·m) and an optional wrench F = [f (N); m (N·m)] that
/// the environment exerts on the tool (world axes, moment about the tool point), so that
/// `A(q) q̈ + H(q, q̇) = τ + Jᵀ F`. Stores q̈ in `data.qdd`.
pub fn aba(
    model: &Model,
    data: &mut Data,
    q: &Vector7,
    qd: &Vector7,
    tau: &Vector7,
    wrench_on_tool: Option<&Vector6>,
) -> Vector7 {
    crate::kinematics::prepare_dynamics(model, data, q, wrench_on_tool.is_some());
    aba_from_frames(model, data, qd, tau, wrench_on_tool)
}

/// [`aba`] at the configuration of the last [`crate::kinematics::forward`] on `data` (or any call that runs
/// it, e.g. [`crate::kinematics::tool_velocity`]): the joint rotations and, for a wrench, the frames already
/// in `data` are used instead of being recomputed from q. The caller guarantees that `data` holds the
/// kinematics of the intended q. Same arguments otherwise, same results to the bit. Stores q̈ in `data.qdd`.
pub fn aba_from_frames(
    model: &Model,
    data: &mut Data,
    qd: &Vector7,
    tau: &Vector7,
    wrench_on_tool: Option<&Vector6>,
) -> Vector7 {
    let ext = wrench_on_tool.map(|w| crate::rnea::wrench_to_frame7(model, data, w));
    compute_from_rotations(model, data, qd, tau, ext);
    data.qdd
}

pub(crate) fn compute_from_rotations(
    model: &Model,
    data: &mut Data,
    qd: &Vector7,
    tau: &Vector7,
    ext: Option<(Vector3, Vector3)>,
) {
    // Pass 1: velocities, bias accelerations, rigid inertias and bias forces.
    let mut w = Vector3::zeros();
    let mut v = Vector3::zeros();
    for k in 0..NJ {
        let g = &model.geometry[k];
        let rot = &data.rot[k];
        if g.has_offset {
            v += w.cross(&g.p);
        }
        v = rot.apply_t(&v);
        w = rot.apply_t(&w);
        let qdk = qd[k];
        w.z += qdk;
        // c = v × (q̇ e_z) (joint bias acceleration)
        data.c_w[k] = Vector3::new(qdk * w.y, -qdk * w.x, 0.0);
        data.c_v[k] = Vector3::new(qdk * v.y, -qdk * v.x, 0.0);
        let ms = &model.first_moment[k];
        let jo = &model.inertia_origin[k];
        let mass = model.inertials()[k].mass;
        data.ia[k] = ArticulatedInertia { i: *jo, h: ms.cross_matrix(), m: Matrix3::from_diagonal_element(mass) };
        // Momentum [n; f] = I v, then the bias force v ×* (I v).
        let n_mom = jo * w + ms.cross(&v);
        let f_mom = v * mass + w.cross(ms);
        data.n[k] = w.cross(&n_mom) + v.cross(&f_mom);
        data.f[k] = w.cross(&f_mom);
    }
    if let Some((fe, ne)) = ext {
        data.f[NJ - 1] -= fe;
        data.n[NJ - 1] -= ne;
    }
    // Pass 2: articulated inertias and bias forces, tip to base.
    let fv = model.viscous_friction();
    let rotor = model.rotor_inertia();
    for k in (0..NJ).rev() {
        let ia = data.ia[k];
        let u_w = ia.i.column(2).into_owned();
        let u_v = ia.h.row(2).transpose();
        let d_inv = 1.0 / (u_w.z + rotor[k]);
        let u = tau[k] - fv[k] * qd[k] - data.n[k].z;
        data.u_w[k] = u_w;
        data.u_v[k] = u_v;
        data.d_inv[k] = d_inv;
        data.u[k] = u;
        if k == 0 {
            break;
        }
        // I^a = I^A − U Uᵀ / D
        let i_a = ia.i - u_w * u_w.transpose() * d_inv;
        let h_a = ia.h - u_w * u_v.transpose() * d_inv;
        let m_a = ia.m - u_v * u_v.transpose() * d_inv;
        // p^a = p^A + I^a c + U u / D
        let (cw, cv) = (&data.c_w[k], &data.c_v[k]);
        let ud = u * d_inv;
        let pn = data.n[k] + i_a * cw + h_a * cv + u_w * ud;
        let pf = data.f[k] + h_a.tr_mul(cw) + m_a * cv + u_v * ud;
        // Transform to the parent frame: rotate, then shift the reference point by p.
        let rot = &data.rot[k];
        let g = &model.geometry[k];
        let mut ri = rot.rotate_sym(&i_a);
        let mut rh = rot.rotate(&h_a);
        let rm = rot.rotate_sym(&m_a);
        let rf = rot.apply(&pf);
        let mut rn = rot.apply(&pn);
        if g.has_offset {
            // Shift from o_j to o_{j-1}: H ← H + [p×]M, I ← I + [p×]Hᵀ − H_new [p×].
            let p = g.p.cross_matrix();
            let h_new = rh + p * rm;
            ri += p * rh.transpose() - h_new * p;
            rh = h_new;
            rn += g.p.cross(&rf);
        }
        let parent = &mut data.ia[k - 1];
        parent.i += ri;
        parent.h += rh;
        parent.m += rm;
        data.n[k - 1] += rn;
        data.f[k - 1] += rf;
    }
    // Pass 3: accelerations, base to tip. Base spatial acceleration [0; −g] (gravity).
    let mut wd = Vector3::zeros();
    let mut a = -model.gravity_base;
    for k in 0..NJ {
        let g = &model.geometry[k];
        let rot = &data.rot[k];
        if g.has_offset {
            a += wd.cross(&g.p);
        }
        a = rot.apply_t(&a) + data.c_v[k];
        wd = rot.apply_t(&wd) + data.c_w[k];
        let qdd = (data.u[k] - data.u_w[k].dot(&wd) - data.u_v[k].dot(&a)) * data.d_inv[k];
        data.qdd[k] = qdd;
        wd.z += qdd;
    }
}
