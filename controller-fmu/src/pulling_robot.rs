//! The pulling robot's impedance control (§III-C, eq. 20 as docs/design.md §3 states it):
//! w_x = ẍ^d + Λ(K_d Δẋ + K_p Δx + K_f(h_d − h)) − J̇q̇, w = J⁺w_x + P(−k_n q̇), τ = A w + H + Jᵀh,
//! with h the wrench the robot exerts on the meat (world axes, moment about the tool point; the plant's
//! `puller.wrench`). With the measured wrench compensated by Jᵀh, the tool obeys
//! ẍ = Λ(K_d Δẋ + K_p Δx + K_f(h_d − h)); along y, K_p is a dead-zone spring so that the force, not the
//! position, sets the steady state (docs/design.md §3).

use crate::cutting_robot::{joint_acceleration, pose_error, RobotModel};
use lwr::{Matrix3, Vector3, Vector6, Vector7};
use serde::{Deserialize, Serialize};

/// Impedance parameters: along y (the pull direction) and, shared, on the other five Cartesian axes
/// (x, z and the three rotations, world axes).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PullingGains {
    /// Λ along y, the inverse desired inertia (kg⁻¹).
    pub lambda_y: f64,
    /// K_d along y (N·s/m).
    pub kd_y: f64,
    /// K_f along y (dimensionless).
    pub kf_y: f64,
    /// Λ on the other axes (kg⁻¹, or (kg·m²)⁻¹ for rotations, read loosely as the paper's λ).
    pub lambda: f64,
    /// K_p on the other axes (N/m, N·m/rad).
    pub kp: f64,
    /// K_d on the other axes (N·s/m, N·m·s/rad).
    pub kd: f64,
    /// K_f on the other axes (0: pure position hold; the design sets a force only along y).
    pub kf: f64,
    /// Half-width of the dead zone of the y position spring (m).
    pub dead_zone: f64,
    /// Stiffness of the y position spring outside the dead zone (N/m).
    pub dead_zone_stiffness: f64,
    /// Null-space damping k_n (s⁻¹).
    pub kn: f64,
}

impl Default for PullingGains {
    fn default() -> Self {
        // docs/design.md §3: along y Λ = 0.5, K_d = 180, K_f = 1; other directions Λ = 1, K_p = 2500, K_d = 100.
        Self {
            lambda_y: 0.5,
            kd_y: 180.0,
            kf_y: 1.0,
            lambda: 1.0,
            kp: 2500.0,
            kd: 100.0,
            kf: 0.0,
            dead_zone: 0.04,
            dead_zone_stiffness: 5000.0,
            kn: 10.0,
        }
    }
}

/// The dead-zone spring force along y for a position error Δy = y^d − y (N): zero inside ±dead_zone,
/// linear beyond, continuous.
pub fn dead_zone_force(dy: f64, dead_zone: f64, k: f64) -> f64 {
    if dy > dead_zone {
        k * (dy - dead_zone)
    } else if dy < -dead_zone {
        k * (dy + dead_zone)
    } else {
        0.0
    }
}

/// The pull set point h_d,y at time t: a quintic ramp from 0 to `force` over `ramp` seconds, then held.
pub fn pull_set_point(force: f64, ramp: f64, t: f64) -> f64 {
    crate::trajectory::quintic(force, ramp, t).0
}

#[derive(Clone, Copy, Debug)]
pub struct PullingCommand {
    pub tau: Vector7,
    pub error: Vector6,
}

#[allow(clippy::too_many_arguments)]
/// Eq. (20) for a fixed set-point pose (p^d, R^d) at rest, desired wrench `h_d`, measured wrench `h`.
pub fn pulling_torque(
    robot: &mut RobotModel,
    q: &Vector7,
    qd: &Vector7,
    p_d: &Vector3,
    r_d: &Matrix3,
    h_d: &Vector6,
    h: &Vector6,
    g: &PullingGains,
) -> PullingCommand {
    robot.update_kinematics(q, qd);
    let data = &robot.data;
    let error = pose_error(p_d, r_d, data);
    let dxd = -data.tool_velocity;
    let mut wx = -data.jdot_qd;
    for i in 0..6 {
        let (lambda, kd, kf, spring) = if i == 1 {
            (g.lambda_y, g.kd_y, g.kf_y, dead_zone_force(error[1], g.dead_zone, g.dead_zone_stiffness))
        } else {
            (g.lambda, g.kd, g.kf, g.kp * error[i])
        };
        wx[i] += lambda * (kd * dxd[i] + spring + kf * (h_d[i] - h[i]));
    }
    let w = joint_acceleration(&data.jacobian, &wx, qd, g.kn);
    let jt_h = data.jacobian.transpose() * h;
    let tau = robot.computed_torque(qd, &w) + jt_h;
    PullingCommand { tau, error }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dead_zone_is_continuous_and_odd() {
        assert_eq!(dead_zone_force(0.03, 0.04, 5000.0), 0.0);
        assert!((dead_zone_force(0.06, 0.04, 5000.0) - 100.0).abs() < 1e-9);
        assert!((dead_zone_force(-0.06, 0.04, 5000.0) + 100.0).abs() < 1e-9);
        assert!(dead_zone_force(0.040_000_001, 0.04, 5000.0) < 1e-4);
    }

    #[test]
    fn ramp_reaches_the_set_point_smoothly() {
        assert_eq!(pull_set_point(100.0, 1.0, 0.0), 0.0);
        assert!((pull_set_point(100.0, 1.0, 0.5) - 50.0).abs() < 1e-12);
        assert_eq!(pull_set_point(100.0, 1.0, 3.0), 100.0);
    }
}
