//! The cutting robot's control law (§III-B): Cartesian computed torque (eq. 15), redundancy resolution in
//! joint space with null-space damping (eq. 16 as docs/design.md §3 corrects it) and the joint torques (eq. 17).
//! The shared pieces (the controller's robot model, the redundancy resolution, the pose error) live here
//! too; the pulling robot uses them.

use crate::trajectory::{knife_rotation, Desired};
use lwr::{Data, Matrix6, Matrix6x7, Model, Robot, Vector3, Vector6, Vector7};
use serde::{Deserialize, Serialize};

/// The controller's own copy of a robot's model (the plant's is not visible to it) and its workspace.
#[derive(Clone, Debug)]
pub struct RobotModel {
    pub model: Model,
    pub data: Data,
}

impl RobotModel {
    /// The LWR4+ of `robot` with viscous friction `friction` (N·m·s/rad, every joint; docs/design.md §3: the
    /// nominal 0.1 of the plant) and every link's mass and inertia multiplied by `mass_scale` (a model
    /// error for robustness tests; 1 = exact). Invalid values fall back to 0 friction / scale 1.
    pub fn new(robot: Robot, friction: f64, mass_scale: f64) -> Self {
        let mut model = Model::lwr4_robot(robot);
        let _ = model.set_viscous_friction(Vector7::repeat(friction.max(0.0)));
        if mass_scale.is_finite() && mass_scale > 0.0 && mass_scale != 1.0 {
            let _ = model.scale_inertials(mass_scale);
        }
        let data = Data::new(&model);
        Self { model, data }
    }

    /// FK, J, J̇q̇, tool velocity, A and H at (q, q̇), all in `self.data`.
    pub fn update(&mut self, q: &Vector7, qd: &Vector7) {
        self.data.update_all(&self.model, q, qd);
    }

    /// FK, J, J̇q̇ and tool velocity at (q, q̇) in `self.data`: all that the laws read before their torque,
    /// which [`RobotModel::computed_torque`] then takes from the same frames (A and H are not formed).
    pub fn update_kinematics(&mut self, q: &Vector7, qd: &Vector7) {
        self.data.update_kinematics(&self.model, q, qd);
    }

    /// τ = A w + H (eq. 17) at the q of the last [`RobotModel::update_kinematics`] and at q̇ `qd`: one RNEA
    /// with q̈ = w on the frames already in `self.data`, which is A w + H without forming A or H.
    pub fn computed_torque(&mut self, qd: &Vector7, w: &Vector7) -> Vector7 {
        lwr::rnea::rnea_from_frames(&self.model, &mut self.data, qd, w, None)
    }
}

/// w = J⁺w_x + P Z with P = I − J⁺J and Z = −k_n q̇ (eq. 16 with the projection in joint space, as
/// docs/design.md §3 corrects it: the paper's J⁺(w_x + P Z) adds a joint vector to a Cartesian one), with
/// J⁺ = Jᵀ(JJᵀ)⁻¹. Regrouped as w = Z + Jᵀ(JJᵀ)⁻¹(w_x − J Z), so that one solve replaces J⁺ and the
/// projector. Where JJᵀ has no factor (J⁺ taken as 0) it gives w = Z.
pub fn joint_acceleration(j: &Matrix6x7, wx: &Vector6, qd: &Vector7, kn: f64) -> Vector7 {
    let z = -kn * qd;
    match jjt_solve(j, &(wx - j * z)) {
        Some(y) => z + j.transpose() * y,
        None => z,
    }
}

/// y = (JJᵀ)⁻¹ b by Cholesky, or, near a singularity where that factorization fails,
/// y = (JJᵀ + λ²I)⁻¹ b with λ = 1e-3, which keeps J⁺ finite; None if both fail.
///
/// Written out, each pivot inverted once, rather than nalgebra's `Cholesky::solve`: the two round
/// differently, and the published results of both experiments are this rounding's (the meat's
/// single-precision products carry an ulp of the puller's torque into visible digits).
fn jjt_solve(j: &Matrix6x7, b: &Vector6) -> Option<Vector6> {
    let jjt: Matrix6 = j * j.transpose();
    let l = cholesky_inverse_pivots(jjt).or_else(|| cholesky_inverse_pivots(jjt + Matrix6::identity() * 1e-6))?;
    let mut y = *b;
    for i in 0..6 {
        y[i] *= l[(i, i)];
        for r in i + 1..6 {
            y[r] -= y[i] * l[(r, i)];
        }
    }
    for i in (0..6).rev() {
        let mut dot = 0.0;
        for r in i + 1..6 {
            dot += l[(r, i)] * y[r];
        }
        y[i] = (y[i] - dot) * l[(i, i)];
    }
    Some(y)
}

/// The lower Cholesky factor L of a symmetric `a` (left-looking, its lower triangle read), with 1/Lᵢᵢ
/// in place of each pivot Lᵢᵢ; None if a pivot is not > 0 (as nalgebra's `cholesky`).
fn cholesky_inverse_pivots(mut a: Matrix6) -> Option<Matrix6> {
    for c in 0..6 {
        for k in 0..c {
            let f = a[(c, k)];
            for r in c..6 {
                a[(r, c)] -= f * a[(r, k)];
            }
        }
        let d = a[(c, c)];
        if !(d > 0.0) {
            return None;
        }
        let inv = 1.0 / d.sqrt();
        a[(c, c)] = inv;
        for r in c + 1..6 {
            a[(r, c)] *= inv;
        }
    }
    Some(a)
}

/// The pose error [Δp; Δφ] (world axes): Δp = p^d − p, Δφ = log(R^d Rᵀ) (axis-angle).
pub fn pose_error(p_d: &Vector3, r_d: &lwr::Matrix3, data: &Data) -> Vector6 {
    let dp = p_d - data.tool.translation;
    let dphi = lwr::math::log3(&(r_d * data.tool.rotation.transpose()));
    Vector6::new(dp[0], dp[1], dp[2], dphi[0], dphi[1], dphi[2])
}

/// Gains of eq. (15), the same on every Cartesian axis (docs/design.md §3: ω = 50 rad/s, ζ = 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CuttingGains {
    /// K_p (s⁻²).
    pub kp: f64,
    /// K_d (s⁻¹).
    pub kd: f64,
    /// Null-space damping k_n (s⁻¹).
    pub kn: f64,
}

impl Default for CuttingGains {
    fn default() -> Self {
        Self { kp: 2500.0, kd: 100.0, kn: 10.0 }
    }
}

/// Result of one evaluation of the law.
#[derive(Clone, Copy, Debug)]
pub struct CuttingCommand {
    pub tau: Vector7,
    /// [Δp; Δφ] at this step.
    pub error: Vector6,
}

/// Eqs. (15)–(17): w_x = ẍ^d + K_d Δẋ + K_p Δx − J̇q̇; w = J⁺w_x + P(−k_n q̇); τ = A w + H.
pub fn cutting_torque(
    robot: &mut RobotModel,
    q: &Vector7,
    qd: &Vector7,
    d: &Desired,
    g: &CuttingGains,
) -> CuttingCommand {
    robot.update_kinematics(q, qd);
    let data = &robot.data;
    let r_d = knife_rotation(d.theta);
    let error = pose_error(&d.position(), &r_d, data);
    // Desired twist and acceleration: ω^d = θ̇ e_z, ω̇^d = θ̈ e_z (see trajectory::knife_rotation).
    let xd_d = Vector6::new(d.v[0], d.v[1], d.v[2], 0.0, 0.0, d.theta_d);
    let xdd_d = Vector6::new(d.a[0], d.a[1], d.a[2], 0.0, 0.0, d.theta_dd);
    let dxd = xd_d - data.tool_velocity;
    // eq. (15)
    let wx = xdd_d + dxd * g.kd + error * g.kp - data.jdot_qd;
    // eq. (16), corrected
    let w = joint_acceleration(&data.jacobian, &wx, qd, g.kn);
    // eq. (17)
    let tau = robot.computed_torque(qd, &w);
    CuttingCommand { tau, error }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// J⁺ = Jᵀ(JJᵀ)⁻¹ formed explicitly from nalgebra's Cholesky, with the same damped fallback as
    /// [`jjt_solve`] (0 where both fail).
    fn pseudo_inverse(j: &Matrix6x7) -> lwr::Matrix7x6 {
        let jjt = j * j.transpose();
        match jjt.cholesky().or_else(|| (jjt + Matrix6::identity() * 1e-6).cholesky()) {
            Some(ch) => j.transpose() * ch.inverse(),
            None => lwr::Matrix7x6::zeros(),
        }
    }

    #[test]
    fn pseudo_inverse_and_projector() {
        let mut r = RobotModel::new(Robot::Cutter, 0.1, 1.0);
        let q = Robot::Cutter.initial_configuration();
        r.update(&q, &Vector7::zeros());
        let j = r.data.jacobian;
        let jp = pseudo_inverse(&j);
        assert!((j * jp - Matrix6::identity()).norm() < 1e-10);
        // The damping term lies in the null space: J P Z = 0.
        let qd = Vector7::from([0.1, -0.2, 0.3, 0.0, 0.5, -0.1, 0.2]);
        let w = joint_acceleration(&j, &Vector6::zeros(), &qd, 10.0);
        assert!((j * w).norm() < 1e-10);
        // A singular Jacobian still gives a finite answer.
        let zero = Matrix6x7::zeros();
        assert!(pseudo_inverse(&zero).iter().all(|x| x.is_finite()));
    }

    #[test]
    fn joint_acceleration_equals_the_explicit_projector_form() {
        // The solve form against J⁺w_x + (I − J⁺J)Z with J⁺ and P formed explicitly, over a spread of
        // configurations, one near the stretched-elbow singularity (q4 = 1e-4) and a zero Jacobian.
        // The two differ by rounding amplified by the conditioning of JJᵀ (≈ 1e-16 relative per unit
        // of its condition number), so the bound scales with it.
        let mut r = RobotModel::new(Robot::Cutter, 0.1, 1.0);
        let q0 = Robot::Cutter.initial_configuration();
        let qd = Vector7::from([0.1, -0.2, 0.3, 0.05, 0.5, -0.1, 0.2]);
        let wx = Vector6::new(0.3, -0.2, 0.1, 0.5, -0.4, 0.2);
        let explicit = |j: &Matrix6x7| {
            let jp = pseudo_inverse(j);
            jp * wx + (lwr::Matrix7::identity() - jp * j) * (-10.0 * qd)
        };
        let mut js: Vec<Matrix6x7> = (0..20)
            .map(|k| {
                let s = k as f64;
                let q = q0 + Vector7::from_fn(|i, _| 0.6 * (1.3 * s + 0.7 * i as f64).sin());
                r.update(&q, &qd);
                r.data.jacobian
            })
            .collect();
        let mut q = q0;
        q[3] = 1e-4;
        r.update(&q, &qd);
        js.push(r.data.jacobian);
        for j in &js {
            let jjt = j * j.transpose();
            let cond = jjt.norm() * jjt.try_inverse().map(|m| m.norm()).unwrap_or(f64::INFINITY);
            let (w, e) = (joint_acceleration(j, &wx, &qd, 10.0), explicit(j));
            assert!((w - e).norm() <= (1e-14 + 1e-16 * cond) * e.norm(), "{w} vs {e} (cond {cond:e})");
        }
        let zero = Matrix6x7::zeros();
        assert_eq!(joint_acceleration(&zero, &wx, &qd, 10.0), explicit(&zero));
    }

    #[test]
    fn a_rank_deficient_jacobian_takes_the_damped_solve() {
        // A zero row of J makes JJᵀ singular: the undamped factorization fails, the damped one is
        // used, as nalgebra's Cholesky of JJᵀ + λ²I gives it.
        let mut r = RobotModel::new(Robot::Cutter, 0.1, 1.0);
        r.update(&Robot::Cutter.initial_configuration(), &Vector7::zeros());
        let mut j = r.data.jacobian;
        j.row_mut(2).fill(0.0);
        let jjt = j * j.transpose();
        assert!(cholesky_inverse_pivots(jjt).is_none() && jjt.cholesky().is_none());
        let (wx, qd) =
            (Vector6::new(0.3, -0.2, 0.1, 0.5, -0.4, 0.2), Vector7::from([0.1, -0.2, 0.3, 0.05, 0.5, -0.1, 0.2]));
        let z = -10.0 * qd;
        let damped =
            (jjt + Matrix6::identity() * 1e-6).cholesky().map(|ch| z + j.transpose() * ch.solve(&(wx - j * z)));
        let w = joint_acceleration(&j, &wx, &qd, 10.0);
        assert!(damped.is_some_and(|e| (w - e).norm() <= 1e-9 * e.norm()), "{w} vs {damped:?}");
    }

    /// Joint accelerations and Jacobians over a spread of configurations of both robots (a passage's
    /// worth of the workspace), with non-zero q̇.
    fn spread(n: usize) -> Vec<(RobotModel, Vector7, Vector7)> {
        (0..n)
            .map(|k| {
                let robot = if k % 2 == 0 { Robot::Cutter } else { Robot::Puller };
                let s = k as f64;
                let q = robot.initial_configuration() + Vector7::from_fn(|i, _| 0.7 * (1.3 * s + 0.7 * i as f64).sin());
                let qd = Vector7::from_fn(|i, _| 0.4 * (0.9 * s - 1.1 * i as f64).cos());
                (RobotModel::new(robot, 0.1, 1.0), q, qd)
            })
            .collect()
    }

    #[test]
    fn computed_torque_equals_a_w_plus_h() {
        // The RNEA at q̈ = w against A w + H from CRBA and the RNEA at q̈ = 0, for accelerations of the
        // size the laws command.
        let mut worst: f64 = 0.0;
        for (k, (mut r, q, qd)) in spread(40).into_iter().enumerate() {
            let w = Vector7::from_fn(|i, _| 3.0 * (0.5 * k as f64 + 1.7 * i as f64).sin());
            r.update(&q, &qd);
            let reference = r.data.mass_matrix * w + r.data.nonlinear_effects;
            r.update_kinematics(&q, &qd);
            let tau = r.computed_torque(&qd, &w);
            worst = worst.max((tau - reference).amax() / reference.amax());
        }
        assert!(worst < 1e-14, "max relative difference {worst:e}");
    }

    #[test]
    fn at_rest_on_target_the_law_is_gravity_compensation() {
        let mut r = RobotModel::new(Robot::Cutter, 0.1, 1.0);
        let q = Robot::Cutter.initial_configuration();
        let d = Desired::at_rest([0.36, 0.21, 0.45], 0.0);
        let c = cutting_torque(&mut r, &q, &Vector7::zeros(), &d, &CuttingGains::default());
        let g = lwr::rnea::gravity(&r.model, &mut r.data, &q);
        assert!(c.error.norm() < 1e-9, "{:?}", c.error);
        assert!((c.tau - g).norm() < 1e-5, "{} vs {}", c.tau, g);
    }
}
