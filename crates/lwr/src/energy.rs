//! Mechanical energy of the chain, computed from the link velocities (independently of A(q)), for
//! energy-conservation checks.

use crate::data::Data;
use crate::math::{Vector3, Vector7, NJ};
use crate::model::Model;

/// Kinetic energy (J): Σ_j ½ m_j |v_cj|² + ½ ω_jᵀ I_cj ω_j, with the link velocities of a world-axes
/// forward recursion. Rotor inertias add ½ I_a q̇². Also updates `data.frames`.
pub fn kinetic_energy(model: &Model, data: &mut Data, q: &Vector7, qd: &Vector7) -> f64 {
    crate::kinematics::forward(model, data, q);
    let mut w = Vector3::zeros();
    let mut v = Vector3::zeros(); // velocity of the origin of the current frame
    let mut e = 0.0;
    for k in 0..NJ {
        let delta = data.frames[k + 1].translation - data.frames[k].translation;
        v += w.cross(&delta);
        let r = &data.frames[k + 1].rotation;
        w += r.column(2) * qd[k];
        let inr = &model.inertials()[k];
        let c = r * inr.com;
        let vc = v + w.cross(&c);
        let wl = r.tr_mul(&w);
        e += 0.5 * inr.mass * vc.norm_squared() + 0.5 * wl.dot(&(inr.inertia_com * wl));
        e += 0.5 * model.rotor_inertia()[k] * qd[k] * qd[k];
    }
    e
}

/// Potential energy (J) in the gravity field of the model: −Σ_j m_j g · c_j (world frame, zero at the
/// world origin). Also updates `data.frames`.
pub fn potential_energy(model: &Model, data: &mut Data, q: &Vector7) -> f64 {
    crate::kinematics::forward(model, data, q);
    let g = model.gravity();
    let mut e = 0.0;
    for k in 0..NJ {
        let inr = &model.inertials()[k];
        let c = data.frames[k + 1].act_point(&inr.com);
        e -= inr.mass * g.dot(&c);
    }
    e
}
