//! Inverse kinematics of the tool pose by damped least squares (Levenberg–Marquardt on the pose
//! error), for setting up initial states and tests.
//!
//! Error `e = [p_d − p; log(R_d Rᵀ)]` in world axes (m, rad), matching the `[v; ω]` rows of the
//! tool Jacobian; step `Δq = Jᵀ (J Jᵀ + λ² 1)⁻¹ e`, limited to `max_step` (rad, ∞-norm), and clamped
//! to the position limits when `clamp_to_limits` is set. The robot is redundant (7 joints, 6
//! constraints): the solution found is the one the iteration reaches from the initial guess.

use crate::data::Data;
use crate::error::IkError;
use crate::math::{log3, Matrix6, Placement, Vector3, Vector6, Vector7};
use crate::model::Model;

/// Settings of [`solve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions {
    /// Iteration budget.
    pub max_iterations: usize,
    /// Convergence threshold on |p_d − p| (m).
    pub position_tolerance: f64,
    /// Convergence threshold on the rotation angle of R_d Rᵀ (rad).
    pub orientation_tolerance: f64,
    /// Damping λ (m or rad): trades accuracy per step for robustness near singularities.
    pub damping: f64,
    /// Largest joint change per iteration (rad).
    pub max_step: f64,
    /// Keep every iterate within the model's position limits.
    pub clamp_to_limits: bool,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self {
            max_iterations: 200,
            position_tolerance: 1e-10,
            orientation_tolerance: 1e-10,
            damping: 1e-3,
            max_step: 0.2,
            clamp_to_limits: true,
        }
    }
}

/// A converged IK solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution {
    /// Joint positions (rad).
    pub q: Vector7,
    /// Iterations used.
    pub iterations: usize,
    /// |p_d − p| at `q` (m).
    pub position_error: f64,
    /// Angle of R_d Rᵀ at `q` (rad).
    pub orientation_error: f64,
}

fn pose_error(target: &Placement, tool: &Placement) -> Vector6 {
    let ep = target.translation - tool.translation;
    let eo = log3(&(target.rotation * tool.rotation.transpose()));
    Vector6::new(ep.x, ep.y, ep.z, eo.x, eo.y, eo.z)
}

/// Joint positions that put the tool frame at `target` (world frame: rotation = desired axes of
/// frame 7, translation = desired tool point), starting from `q0`.
pub fn solve(
    model: &Model,
    data: &mut Data,
    target: &Placement,
    q0: &Vector7,
    options: &IkOptions,
) -> Result<IkSolution, IkError> {
    let finite = target.rotation.iter().chain(target.translation.iter()).chain(q0.iter()).all(|x| x.is_finite());
    if !finite {
        return Err(IkError::NotFinite);
    }
    let limits = *model.limits();
    let clamp = |q: &mut Vector7| {
        if options.clamp_to_limits {
            for k in 0..7 {
                q[k] = q[k].clamp(limits.q_min[k], limits.q_max[k]);
            }
        }
    };
    let mut q = *q0;
    clamp(&mut q);
    let lambda2 = options.damping * options.damping;
    let mut e = Vector6::zeros();
    for it in 0..=options.max_iterations {
        crate::jacobian::tool_jacobian(model, data, &q);
        e = pose_error(target, &data.tool);
        let ep = Vector3::new(e[0], e[1], e[2]).norm();
        let eo = Vector3::new(e[3], e[4], e[5]).norm();
        if ep <= options.position_tolerance && eo <= options.orientation_tolerance {
            return Ok(IkSolution { q, iterations: it, position_error: ep, orientation_error: eo });
        }
        if it == options.max_iterations {
            break;
        }
        let j = &data.jacobian;
        let jjt = j * j.transpose() + Matrix6::identity() * lambda2;
        let Some(chol) = jjt.cholesky() else { break };
        let mut dq = j.tr_mul(&chol.solve(&e));
        let big = dq.amax();
        if big > options.max_step {
            dq *= options.max_step / big;
        }
        q += dq;
        clamp(&mut q);
    }
    Err(IkError::NoConvergence {
        iterations: options.max_iterations,
        position_error: Vector3::new(e[0], e[1], e[2]).norm(),
        orientation_error: Vector3::new(e[3], e[4], e[5]).norm(),
        q: q.into(),
    })
}
