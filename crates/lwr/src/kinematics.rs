//! Forward kinematics of every MDH frame and of the tool point (the paper's `x_i`, eq. 1), and the
//! tool-point velocity.
//!
//! `⁰T_j = ⁰T_{j-1} T_{j-1,j}` with `T_{j-1,j} = Rot_x(α_j) Trans_x(d_j) Rot_z(q_j + θ0_j) Trans_z(r_j)`,
//! then `world T_j = base · ⁰T_j`. The tool point is `o_7 + R_7 · tool_offset` (0.10 m along z7).

use crate::data::Data;
use crate::math::{Placement, Vector6, Vector7, NJ};
use crate::mdh::MdhRotation;
use crate::model::Model;

/// Updates only the joint rotations `R_{j-1,j}(q_j)` (what RNEA and ABA need). The 7 sines and cosines
/// come from one [`crate::trig::sin_cos_8`] (the eighth lane is a 0).
#[inline]
pub(crate) fn update_joint_rotations(model: &Model, data: &mut Data, q: &Vector7) {
    let joints = model.joints();
    let mut theta = [0.0; 8];
    for k in 0..NJ {
        theta[k] = q[k] + joints[k].theta_offset;
    }
    let (s, c) = crate::trig::sin_cos_8(&theta);
    for k in 0..NJ {
        data.rot[k] = MdhRotation::new(&model.geometry[k], s[k], c[k]);
    }
}

/// What the dynamics passes need of the kinematics at `q`: the joint rotations, and the frames too when
/// a tool wrench must be brought into frame 7 (`frames`). The `*_from_frames` passes then run on them.
pub(crate) fn prepare_dynamics(model: &Model, data: &mut Data, q: &Vector7, frames: bool) {
    if frames {
        forward(model, data, q);
    } else {
        update_joint_rotations(model, data, q);
    }
}

/// Computes the world placement of frames 0..7 (`data.frames`) and of the tool (`data.tool`) at
/// joint positions `q` (rad). Returns the tool placement: rotation = axes of frame 7 in world
/// coordinates, translation = tool point in the world frame (m).
pub fn forward<'a>(model: &Model, data: &'a mut Data, q: &Vector7) -> &'a Placement {
    update_joint_rotations(model, data, q);
    data.frames[0] = *model.base();
    for k in 0..NJ {
        let g = &model.geometry[k];
        let parent = data.frames[k];
        // o_j = o_{j-1} + ⁰R_{j-1} p_j: p_j is constant in frame j−1 (MDH).
        let translation = if g.has_offset { parent.translation + parent.rotation * g.p } else { parent.translation };
        data.frames[k + 1] = Placement { rotation: data.rot[k].right_mul(&parent.rotation), translation };
    }
    let f7 = data.frames[NJ];
    data.tool = Placement { rotation: f7.rotation, translation: f7.act_point(model.tool_offset()) };
    &data.tool
}

/// Tool-point twist `[v; ω]` at (q, q̇): linear velocity of the tool point (m/s) and angular
/// velocity of link 7 (rad/s), world axes, `= J q̇` (eq. 1). Also updates frames, tool and
/// `data.jacobian`, and stores the twist in `data.tool_velocity`.
pub fn tool_velocity(model: &Model, data: &mut Data, q: &Vector7, qd: &Vector7) -> Vector6 {
    crate::jacobian::tool_jacobian(model, data, q);
    data.tool_velocity = data.jacobian * qd;
    data.tool_velocity
}
