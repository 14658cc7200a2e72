//! Fixed-size type aliases and the rigid placement type shared by every algorithm.
//!
//! Everything is stack-allocated: the chain has [`NJ`] = 7 revolute joints, so every vector and
//! matrix has a size known at compile time and no algorithm touches the heap.

use nalgebra::{SMatrix, SVector};

/// Number of joints (and moving links) of the chain.
pub const NJ: usize = 7;

/// 3-vector (m, m/s, rad/s, N, N·m, … as documented where used).
pub type Vector3 = nalgebra::Vector3<f64>;
/// 6-vector; twists and wrenches are ordered `[linear; angular]` unless a doc says otherwise.
pub type Vector6 = SVector<f64, 6>;
/// Joint-space vector (rad, rad/s, rad/s², N·m).
pub type Vector7 = SVector<f64, NJ>;
/// 3×3 matrix (rotations, rotational inertias).
pub type Matrix3 = nalgebra::Matrix3<f64>;
/// 6×6 matrix.
pub type Matrix6 = SMatrix<f64, 6, 6>;
/// Joint-space matrix (the inertia matrix A(q), kg·m²).
pub type Matrix7 = SMatrix<f64, NJ, NJ>;
/// Geometric Jacobian of the tool point: rows `[v; ω]`, columns joints 1..7.
pub type Matrix6x7 = SMatrix<f64, 6, NJ>;
/// Transposed Jacobian shape.
pub type Matrix7x6 = SMatrix<f64, NJ, 6>;

/// A rigid placement `x_a = rotation · x_b + translation` of frame b in frame a (Pinocchio's `SE3`,
/// the paper's homogeneous matrix `x_i = [R p; 0 1]` of eq. (1)).
///
/// `rotation` has the axes of frame b as its columns, expressed in frame a; `translation` is the
/// origin of frame b in frame a (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// Rotation matrix of frame b relative to frame a (columns: b's axes in a's coordinates).
    pub rotation: Matrix3,
    /// Origin of frame b in frame a (m).
    pub translation: Vector3,
}

impl Default for Placement {
    fn default() -> Self {
        Self::identity()
    }
}

impl Placement {
    /// The identity placement.
    pub fn identity() -> Self {
        Self { rotation: Matrix3::identity(), translation: Vector3::zeros() }
    }

    /// A pure translation (frame b has the orientation of frame a).
    pub fn from_translation(translation: Vector3) -> Self {
        Self { rotation: Matrix3::identity(), translation }
    }

    /// From a rotation and a translation. The rotation is taken as given (not re-orthonormalised).
    pub fn new(rotation: Matrix3, translation: Vector3) -> Self {
        Self { rotation, translation }
    }

    /// Maps a point given in frame b to frame a.
    #[inline]
    pub fn act_point(&self, p: &Vector3) -> Vector3 {
        self.rotation * p + self.translation
    }

    /// Composition `self · other`: if `self` is b in a and `other` is c in b, the result is c in a.
    #[inline]
    pub fn compose(&self, other: &Placement) -> Placement {
        Placement {
            rotation: self.rotation * other.rotation,
            translation: self.rotation * other.translation + self.translation,
        }
    }

    /// The inverse placement (a in b).
    pub fn inverse(&self) -> Placement {
        let rt = self.rotation.transpose();
        Placement { rotation: rt, translation: -(rt * self.translation) }
    }

    /// The 4×4 homogeneous matrix `[R p; 0 1]`.
    pub fn to_homogeneous(&self) -> nalgebra::Matrix4<f64> {
        let mut m = nalgebra::Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.translation);
        m
    }
}

/// Rotation vector `θ·u` (rad) of a rotation matrix: the inverse of Rodrigues' formula (log map of
/// SO(3)). Robust near 0 and near π. The input is assumed orthonormal.
pub fn log3(r: &Matrix3) -> Vector3 {
    let v = Vector3::new(r[(2, 1)] - r[(1, 2)], r[(0, 2)] - r[(2, 0)], r[(1, 0)] - r[(0, 1)]);
    let c = ((r.trace() - 1.0) * 0.5).clamp(-1.0, 1.0);
    let s = 0.5 * v.norm();
    let theta = s.atan2(c);
    if theta < 1e-6 {
        // θ/(2 sin θ) → 1/2 (1 + θ²/6)
        return v * (0.5 * (1.0 + theta * theta / 6.0));
    }
    if theta > std::f64::consts::PI - 1e-4 {
        // Near π the antisymmetric part vanishes: take the axis from the symmetric part R + Rᵀ = 2 u uᵀ (1 − cos θ) + 2
        // cos θ 1.
        let b = (r + r.transpose()) * 0.5 - Matrix3::identity() * c;
        let (mut k, mut best) = (0, b[(0, 0)]);
        for i in 1..3 {
            if b[(i, i)] > best {
                best = b[(i, i)];
                k = i;
            }
        }
        let mut axis = b.column(k).into_owned();
        let n = axis.norm();
        if n > 0.0 {
            axis /= n;
        }
        if axis.dot(&v) < 0.0 {
            axis = -axis;
        }
        return axis * theta;
    }
    v * (theta / (2.0 * theta.sin()))
}

/// Rotation matrix of a rotation vector `θ·u` (Rodrigues' formula, exp map of SO(3)).
pub fn exp3(w: &Vector3) -> Matrix3 {
    nalgebra::Rotation3::new(*w).into_inner()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log3_inverts_exp3_near_zero_generic_and_near_pi() {
        let axis = Vector3::new(0.3, -0.5, 0.81).normalize();
        for &theta in &[0.0, 1e-9, 1e-5, 0.3, 2.0, 3.1, std::f64::consts::PI - 1e-5, std::f64::consts::PI - 1e-9] {
            let w = axis * theta;
            let back = log3(&exp3(&w));
            assert!((back - w).amax() < 1e-7, "θ = {theta}: {back:?} vs {w:?}");
        }
        // Exactly π: the sign of the axis is arbitrary, the rotation is not.
        let r = exp3(&(axis * std::f64::consts::PI));
        assert!((exp3(&log3(&r)) - r).amax() < 1e-12);
        // The paper's R_init (eq. 12) is a rotation by π about y.
        let r_init = Matrix3::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0);
        let w = log3(&r_init);
        assert!((w.norm() - std::f64::consts::PI).abs() < 1e-12 && w.x.abs() < 1e-12 && w.z.abs() < 1e-12);
    }

    #[test]
    fn placement_compose_inverse_roundtrip() {
        let a = Placement::new(exp3(&Vector3::new(0.1, 0.2, -0.3)), Vector3::new(1.0, 2.0, 3.0));
        let b = Placement::new(exp3(&Vector3::new(-0.4, 0.0, 0.9)), Vector3::new(-0.5, 0.1, 0.0));
        let p = Vector3::new(0.7, -0.2, 0.4);
        assert!((a.compose(&b).act_point(&p) - a.act_point(&b.act_point(&p))).amax() < 1e-15);
        let id = a.compose(&a.inverse());
        assert!((id.rotation - Matrix3::identity()).amax() < 1e-15 && id.translation.amax() < 1e-15);
        let h = a.to_homogeneous();
        assert_eq!(h[(0, 3)], 1.0);
        assert_eq!(h[(3, 3)], 1.0);
    }
}
