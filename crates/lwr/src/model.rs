//! [`Model`]: the constant data of one serial 7-joint revolute MDH chain (Pinocchio's `Model`).
//!
//! Frames (Khalil MDH, the paper's Table I): frame j is attached to link j, its z axis is the axis of
//! joint j, and `T_{j-1,j} = Rot_x(α_j) Trans_x(d_j) Rot_z(q_j + θ0_j) Trans_z(r_j)`. Frame 0 is
//! fixed; its placement in the world frame is the model's `base`. The tool point is a fixed point of
//! link 7 (frame-7 coordinates `tool_offset`), and the tool frame has the orientation of frame 7.
//!
//! The joint torque τ_j is the torque the actuator applies to link j about +z_j (N·m).

use crate::error::ModelError;
use crate::math::{Matrix3, Placement, Vector3, Vector7, NJ};
use crate::mdh::MdhGeometry;
use crate::params::Params;

/// Geometric parameters of joint j (MDH, Khalil notation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MdhJoint {
    /// Twist α_j about x_{j-1} (rad).
    pub alpha: f64,
    /// Distance d_j along x_{j-1} (m).
    pub d: f64,
    /// Offset r_j along z_j (m).
    pub r: f64,
    /// θ_j = q_j + theta_offset (rad).
    pub theta_offset: f64,
}

/// Inertial parameters of link j, in frame j.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertial {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in frame j (m).
    pub com: Vector3,
    /// Inertia about the centre of mass, axes of frame j (kg·m²).
    pub inertia_com: Matrix3,
}

/// Joint limits (symmetric for velocity and torque).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Lower position limits (rad).
    pub q_min: Vector7,
    /// Upper position limits (rad).
    pub q_max: Vector7,
    /// Velocity limits |q̇_j| ≤ qd_max_j (rad/s).
    pub qd_max: Vector7,
    /// Torque limits |τ_j| ≤ tau_max_j (N·m).
    pub tau_max: Vector7,
}

/// Which robot of the cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Robot {
    /// The cutting robot; frame 0 at [0, 0, 0.3105] m (its flange at the world origin).
    Cutter,
    /// The pulling robot; frame 0 at [0, 0.4, 0.3105] m.
    Puller,
}

impl Robot {
    /// Both robots.
    pub const ALL: [Robot; 2] = [Robot::Cutter, Robot::Puller];

    /// "cutter" or "puller", as in the json files.
    pub fn name(self) -> &'static str {
        match self {
            Robot::Cutter => "cutter",
            Robot::Puller => "puller",
        }
    }

    /// Placement of MDH frame 0 in the world frame (`bases` in lwr_params.json; world-aligned).
    pub fn base(self) -> Placement {
        let b = &Params::lwr4().bases;
        let p = match self {
            Robot::Cutter => b.cutter,
            Robot::Puller => b.puller,
        };
        Placement::from_translation(Vector3::from(p))
    }

    /// Initial joint configuration (rad) from `initial_configurations` in lwr_params.json:
    /// tool z pointing down (`R_init` of the paper's eq. 12), elbow up.
    pub fn initial_configuration(self) -> Vector7 {
        let ic = &Params::lwr4().initial_configurations;
        Vector7::from(match self {
            Robot::Cutter => ic.cutter.q,
            Robot::Puller => ic.puller.q,
        })
    }
}

/// Constant data of a 7-joint revolute MDH chain: geometry, inertials, limits, base placement,
/// tool point, gravity, and the optional joint-side terms (rotor inertia, viscous friction).
///
/// Built once, never changed by the algorithms; every per-call workspace lives in [`crate::Data`].
/// The fields are private because some derived constants are cached; use the accessors and the
/// `set_*`/`scale_*` methods, which validate their input and refresh the caches.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    joints: [MdhJoint; NJ],
    inertials: [Inertial; NJ],
    limits: Limits,
    base: Placement,
    tool_offset: Vector3,
    gravity: Vector3,
    rotor_inertia: Vector7,
    viscous_friction: Vector7,
    // Derived, refreshed by `refresh`.
    pub(crate) geometry: [MdhGeometry; NJ],
    /// m_j c_j, frame j (kg·m).
    pub(crate) first_moment: [Vector3; NJ],
    /// Inertia about the origin of frame j, axes of frame j (kg·m²): I_c − m [c×]².
    pub(crate) inertia_origin: [Matrix3; NJ],
    /// Gravity in frame-0 axes (m/s²).
    pub(crate) gravity_base: Vector3,
}

fn check_inertial(joint: usize, i: &Inertial) -> Result<(), ModelError> {
    let finite =
        i.mass.is_finite() && i.com.iter().all(|x| x.is_finite()) && i.inertia_com.iter().all(|x| x.is_finite());
    if !finite {
        return Err(ModelError::NotFinite { joint, what: "inertial" });
    }
    if i.mass <= 0.0 {
        return Err(ModelError::Inertia { joint, what: "mass must be > 0" });
    }
    let m = &i.inertia_com;
    let scale = m.abs().max().max(f64::MIN_POSITIVE);
    if (m - m.transpose()).abs().max() > 1e-12 * scale {
        return Err(ModelError::Inertia { joint, what: "inertia not symmetric" });
    }
    let ev = m.symmetric_eigenvalues();
    let mut e = [ev[0], ev[1], ev[2]];
    e.sort_by(f64::total_cmp);
    if e[0] <= 0.0 {
        return Err(ModelError::Inertia { joint, what: "inertia not positive definite" });
    }
    if e[0] + e[1] < e[2] * (1.0 - 1e-9) {
        return Err(ModelError::Inertia { joint, what: "principal moments violate the triangle inequality" });
    }
    Ok(())
}

fn check_base(base: &Placement) -> Result<(), ModelError> {
    let finite = base.rotation.iter().chain(base.translation.iter()).all(|x| x.is_finite());
    let orth = (base.rotation.transpose() * base.rotation - Matrix3::identity()).abs().max() < 1e-9;
    if !(finite && orth && base.rotation.determinant() > 0.0) {
        return Err(ModelError::Argument("base must be finite, its rotation a proper rotation"));
    }
    Ok(())
}

impl Model {
    /// Builds and validates a model. `base` is frame 0 in the world, `tool_offset` the tool point in
    /// frame 7 (m), `gravity` the gravity acceleration in the world frame (m/s²). Rotor inertia and
    /// viscous friction start at 0.
    pub fn new(
        joints: [MdhJoint; NJ],
        inertials: [Inertial; NJ],
        limits: Limits,
        base: Placement,
        tool_offset: Vector3,
        gravity: Vector3,
    ) -> Result<Model, ModelError> {
        for (k, j) in joints.iter().enumerate() {
            if ![j.alpha, j.d, j.r, j.theta_offset].iter().all(|x| x.is_finite()) {
                return Err(ModelError::NotFinite { joint: k + 1, what: "MDH parameter" });
            }
        }
        for (k, i) in inertials.iter().enumerate() {
            check_inertial(k + 1, i)?;
        }
        for k in 0..NJ {
            let (lo, hi) = (limits.q_min[k], limits.q_max[k]);
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(ModelError::Limits { joint: k + 1, what: "need finite q_min < q_max" });
            }
            if !(limits.qd_max[k] > 0.0 && limits.tau_max[k] > 0.0) {
                return Err(ModelError::Limits { joint: k + 1, what: "qd_max and tau_max must be > 0" });
            }
        }
        check_base(&base)?;
        if !tool_offset.iter().chain(gravity.iter()).all(|x| x.is_finite()) {
            return Err(ModelError::Argument("tool offset and gravity must be finite"));
        }
        let mut m = Model {
            joints,
            inertials,
            limits,
            base,
            tool_offset,
            gravity,
            rotor_inertia: Vector7::zeros(),
            viscous_friction: Vector7::zeros(),
            geometry: [MdhGeometry::new(0.0, 0.0, 0.0); NJ],
            first_moment: [Vector3::zeros(); NJ],
            inertia_origin: [Matrix3::zeros(); NJ],
            gravity_base: Vector3::zeros(),
        };
        m.refresh();
        Ok(m)
    }

    /// Builds a model from a parsed parameter file and a base placement, including the file's
    /// rotor inertias and viscous friction (both 0 in lwr_params.json).
    pub fn from_params(p: &Params, base: Placement) -> Result<Model, ModelError> {
        if p.joints.len() != NJ {
            return Err(ModelError::JointCount(p.joints.len()));
        }
        let mut joints = [MdhJoint { alpha: 0.0, d: 0.0, r: 0.0, theta_offset: 0.0 }; NJ];
        let mut inertials = [Inertial { mass: 1.0, com: Vector3::zeros(), inertia_com: Matrix3::identity() }; NJ];
        let z = Vector7::zeros();
        let mut limits = Limits { q_min: z, q_max: z, qd_max: z, tau_max: z };
        let (mut rotor, mut friction) = (z, z);
        for (k, jp) in p.joints.iter().enumerate() {
            if jp.sigma != 0 {
                return Err(ModelError::NotRevolute { joint: k + 1, sigma: jp.sigma });
            }
            joints[k] = MdhJoint { alpha: jp.alpha, d: jp.d, r: jp.r, theta_offset: jp.theta_offset };
            let ic = &jp.inertia_com;
            inertials[k] = Inertial {
                mass: jp.mass,
                com: Vector3::from(jp.com),
                inertia_com: Matrix3::new(
                    ic[0][0], ic[0][1], ic[0][2], ic[1][0], ic[1][1], ic[1][2], ic[2][0], ic[2][1], ic[2][2],
                ),
            };
            limits.q_min[k] = jp.q_min;
            limits.q_max[k] = jp.q_max;
            limits.qd_max[k] = jp.qd_max;
            limits.tau_max[k] = jp.tau_max;
            rotor[k] = jp.rotor_inertia;
            friction[k] = jp.viscous_friction;
        }
        let tool = Vector3::new(0.0, 0.0, p.tool_point_offset_z7);
        let mut m = Model::new(joints, inertials, limits, base, tool, Vector3::from(p.gravity))?;
        m.set_rotor_inertia(rotor)?;
        m.set_viscous_friction(friction)?;
        Ok(m)
    }

    /// The KUKA LWR4+ of lwr_params.json with frame 0 at `base` (world frame).
    pub fn lwr4(base: Placement) -> Model {
        // The embedded file is validated by the `lwr4_models_build` test; this cannot fail at run time.
        #[allow(clippy::expect_used)]
        Model::from_params(Params::lwr4(), base).expect("embedded lwr_params.json describes a valid model")
    }

    /// The LWR4+ of the given robot of the cell (its `bases` entry).
    pub fn lwr4_robot(robot: Robot) -> Model {
        Model::lwr4(robot.base())
    }

    /// The cutting robot: frame 0 at [0, 0, 0.3105] m in the world.
    pub fn lwr4_cutter() -> Model {
        Model::lwr4_robot(Robot::Cutter)
    }

    /// The pulling robot: frame 0 at [0, 0.4, 0.3105] m in the world.
    pub fn lwr4_puller() -> Model {
        Model::lwr4_robot(Robot::Puller)
    }

    fn refresh(&mut self) {
        for k in 0..NJ {
            let j = &self.joints[k];
            self.geometry[k] = MdhGeometry::new(j.alpha, j.d, j.r);
            let i = &self.inertials[k];
            let c = i.com;
            self.first_moment[k] = c * i.mass;
            // Parallel-axis theorem: I_o = I_c + m (|c|² 1 − c cᵀ).
            self.inertia_origin[k] =
                i.inertia_com + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * i.mass;
        }
        self.gravity_base = self.base.rotation.transpose() * self.gravity;
    }

    /// MDH parameters of joint `j` (0-based index: `j = 0` is joint 1).
    pub fn joints(&self) -> &[MdhJoint; NJ] {
        &self.joints
    }
    /// Inertial parameters of every link (index 0 = link 1), in the link's MDH frame.
    pub fn inertials(&self) -> &[Inertial; NJ] {
        &self.inertials
    }
    /// Joint limits.
    pub fn limits(&self) -> &Limits {
        &self.limits
    }
    /// Placement of MDH frame 0 in the world frame.
    pub fn base(&self) -> &Placement {
        &self.base
    }
    /// Tool point in frame 7 (m); [0, 0, 0.10] for the LWR of the cell.
    pub fn tool_offset(&self) -> &Vector3 {
        &self.tool_offset
    }
    /// Gravity acceleration in the world frame (m/s²); [0, 0, −9.81] by default.
    pub fn gravity(&self) -> &Vector3 {
        &self.gravity
    }
    /// Rotor inertia reflected to each joint (kg·m²), added to the diagonal of A(q).
    pub fn rotor_inertia(&self) -> &Vector7 {
        &self.rotor_inertia
    }
    /// Viscous friction coefficients f_v (N·m·s/rad). The friction torque −f_v q̇ acts on each joint;
    /// [`crate::rnea`], H(q, q̇) and [`crate::aba`] include it, so `A q̈ + H = τ (+ Jᵀ F)` with
    /// `H = C q̇ + g + f_v ∘ q̇`. The gravity vector g and the inertia matrix A do not.
    pub fn viscous_friction(&self) -> &Vector7 {
        &self.viscous_friction
    }
    /// Total mass of the seven links (kg).
    pub fn total_mass(&self) -> f64 {
        self.inertials.iter().map(|i| i.mass).sum()
    }

    /// Moves frame 0 (world frame). The rotation must be orthonormal.
    pub fn set_base(&mut self, base: Placement) -> Result<(), ModelError> {
        check_base(&base)?;
        self.base = base;
        self.refresh();
        Ok(())
    }

    /// Sets gravity in the world frame (m/s²), e.g. zero for the energy tests.
    pub fn set_gravity(&mut self, gravity: Vector3) -> Result<(), ModelError> {
        if !gravity.iter().all(|x| x.is_finite()) {
            return Err(ModelError::Argument("gravity must be finite"));
        }
        self.gravity = gravity;
        self.refresh();
        Ok(())
    }

    /// Sets the viscous friction coefficients (N·m·s/rad, ≥ 0). The plant uses 0.1 on every joint
    /// (docs/design.md §2.1); the json and the controller's model have 0.
    pub fn set_viscous_friction(&mut self, fv: Vector7) -> Result<(), ModelError> {
        if !fv.iter().all(|x| x.is_finite() && *x >= 0.0) {
            return Err(ModelError::Argument("viscous friction must be finite and >= 0"));
        }
        self.viscous_friction = fv;
        Ok(())
    }

    /// Sets the rotor inertias (kg·m², ≥ 0).
    pub fn set_rotor_inertia(&mut self, ia: Vector7) -> Result<(), ModelError> {
        if !ia.iter().all(|x| x.is_finite() && *x >= 0.0) {
            return Err(ModelError::Argument("rotor inertia must be finite and >= 0"));
        }
        self.rotor_inertia = ia;
        Ok(())
    }

    /// Replaces the inertial parameters of link `link` (1..=7).
    pub fn set_inertial(&mut self, link: usize, inertial: Inertial) -> Result<(), ModelError> {
        if !(1..=NJ).contains(&link) {
            return Err(ModelError::Argument("link index must be in 1..=7"));
        }
        check_inertial(link, &inertial)?;
        self.inertials[link - 1] = inertial;
        self.refresh();
        Ok(())
    }

    /// Multiplies the mass and the inertia of link `link` (1..=7) by `factor` (> 0), keeping its
    /// centre of mass: a model error for the controller's robustness tests.
    pub fn scale_link_inertial(&mut self, link: usize, factor: f64) -> Result<(), ModelError> {
        if !(factor.is_finite() && factor > 0.0) {
            return Err(ModelError::Argument("scale factor must be finite and > 0"));
        }
        if !(1..=NJ).contains(&link) {
            return Err(ModelError::Argument("link index must be in 1..=7"));
        }
        let i = &mut self.inertials[link - 1];
        i.mass *= factor;
        i.inertia_com *= factor;
        self.refresh();
        Ok(())
    }

    /// Multiplies every link's mass and inertia by `factor` (> 0): A, C and g all scale by `factor`.
    pub fn scale_inertials(&mut self, factor: f64) -> Result<(), ModelError> {
        for link in 1..=NJ {
            self.scale_link_inertial(link, factor)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lwr4_models_build() {
        let c = Model::lwr4_cutter();
        let p = Model::lwr4_puller();
        assert_eq!(c.base().translation, Vector3::new(0.0, 0.0, 0.3105));
        assert_eq!(p.base().translation, Vector3::new(0.0, 0.4, 0.3105));
        assert!((c.total_mass() - 13.1).abs() < 1e-12);
        assert_eq!(c.viscous_friction(), &Vector7::zeros());
        assert_eq!(c.limits().tau_max[0], 176.0);
        assert!((c.limits().q_max[1] - 120f64.to_radians()).abs() < 1e-15);
    }

    #[test]
    fn invalid_parameters_are_rejected() {
        let mut m = Model::lwr4_cutter();
        assert!(m.scale_inertials(0.0).is_err());
        assert!(m.scale_inertials(f64::NAN).is_err());
        assert!(m.scale_link_inertial(8, 1.1).is_err());
        assert!(m.set_viscous_friction(Vector7::repeat(-0.1)).is_err());
        let bad = Inertial {
            mass: 1.0,
            com: Vector3::zeros(),
            inertia_com: Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0)),
        };
        assert!(matches!(m.set_inertial(3, bad), Err(ModelError::Inertia { joint: 3, .. })));
        let mut r = Matrix3::identity();
        r[(0, 0)] = 2.0;
        assert!(m.set_base(Placement::new(r, Vector3::zeros())).is_err());
        assert_eq!(m, Model::lwr4_cutter(), "rejected changes leave the model untouched");
    }

    #[test]
    fn scaling_scales_mass_and_inertia() {
        let mut m = Model::lwr4_cutter();
        m.scale_inertials(1.2).unwrap();
        assert!((m.total_mass() - 1.2 * 13.1).abs() < 1e-12);
        let i0 = Model::lwr4_cutter().inertials()[4];
        assert_eq!(m.inertials()[4].com, i0.com);
        assert!((m.inertials()[4].inertia_com - i0.inertia_com * 1.2).norm() < 1e-15);
    }
}
