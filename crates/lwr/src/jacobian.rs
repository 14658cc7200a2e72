//! Geometric Jacobian of the tool point (the paper's `J_i`, eq. 1: `ẋ = J q̇`).
//!
//! Column j (joint j, revolute): `[z_j × (p_tool − o_j); z_j]`, world axes, rows `[v; ω]` as in
//! `reference/lwr/README.md`. (Pinocchio's `LOCAL_WORLD_ALIGNED` frame Jacobian of the `tool` frame.)

use crate::data::Data;
use crate::math::{Matrix6x7, Vector7, NJ};
use crate::model::Model;

/// Computes the 6×7 tool Jacobian at `q` (also updates `data.frames` and `data.tool`).
/// Rows 0..3: ∂v/∂q̇ (m/rad·s⁻¹ → m/s), rows 3..6: ∂ω/∂q̇, world axes.
pub fn tool_jacobian<'a>(model: &Model, data: &'a mut Data, q: &Vector7) -> &'a Matrix6x7 {
    crate::kinematics::forward(model, data, q);
    compute_from_frames(model, data);
    &data.jacobian
}

/// The Jacobian from the frames already in `data` (after [`crate::kinematics::forward`]).
pub(crate) fn compute_from_frames(_model: &Model, data: &mut Data) {
    let pt = data.tool.translation;
    for k in 0..NJ {
        let f = &data.frames[k + 1];
        let z = f.rotation.column(2).into_owned();
        let v = z.cross(&(pt - f.translation));
        let mut col = data.jacobian.column_mut(k);
        col[0] = v.x;
        col[1] = v.y;
        col[2] = v.z;
        col[3] = z.x;
        col[4] = z.y;
        col[5] = z.z;
    }
}
