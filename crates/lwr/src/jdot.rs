//! `J̇ q̇` of the tool point (eqs. 1, 15, 20): the tool acceleration at q̈ = 0.
//!
//! Forward recursion in world axes, using that `o_j − o_{j-1}` is fixed in link j−1 (MDH) and that
//! `z_j` turns with link j:
//! `ω_j = ω_{j-1} + q̇_j z_j`, `ω̇_j = ω̇_{j-1} + ω_{j-1} × q̇_j z_j`,
//! `a_j = a_{j-1} + ω̇_{j-1} × Δ_j + ω_{j-1} × (ω_{j-1} × Δ_j)`, `Δ_j = o_j − o_{j-1}`,
//! and the same rigid transport from o_7 to the tool point. `a` is the classical acceleration
//! (d²p/dt², not the spatial acceleration), as the fixtures and Pinocchio's
//! `getFrameClassicalAcceleration` define it.

use crate::data::Data;
use crate::math::{Vector3, Vector6, Vector7, NJ};
use crate::model::Model;

/// Computes `J̇ q̇ = [a; ω̇]` of the tool point at (q, q̇): m/s² and rad/s², world axes.
/// Also updates `data.frames` and `data.tool`; stores the result in `data.jdot_qd`.
pub fn tool_jdot_qd(model: &Model, data: &mut Data, q: &Vector7, qd: &Vector7) -> Vector6 {
    crate::kinematics::forward(model, data, q);
    compute_from_frames(model, data, qd);
    data.jdot_qd
}

/// `J̇ q̇` from the frames already in `data`.
pub(crate) fn compute_from_frames(_model: &Model, data: &mut Data, qd: &Vector7) {
    let mut w = Vector3::zeros();
    let mut wd = Vector3::zeros();
    let mut a = Vector3::zeros();
    for k in 0..NJ {
        let delta = data.frames[k + 1].translation - data.frames[k].translation;
        a += wd.cross(&delta) + w.cross(&w.cross(&delta));
        let zqd = data.frames[k + 1].rotation.column(2) * qd[k];
        wd += w.cross(&zqd);
        w += zqd;
    }
    let delta = data.tool.translation - data.frames[NJ].translation;
    a += wd.cross(&delta) + w.cross(&w.cross(&delta));
    data.jdot_qd = Vector6::new(a.x, a.y, a.z, wd.x, wd.y, wd.z);
}
