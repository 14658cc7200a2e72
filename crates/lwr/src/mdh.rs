//! The Khalil MDH joint transform and fast products with its rotation.
//!
//! `T_{j-1,j} = Rot_x(α_j) Trans_x(d_j) Rot_z(θ_j) Trans_z(r_j)` (Khalil & Kleinfinger 1986; the paper's
//! Table I). Its rotation is `R = Rot_x(α) Rot_z(θ)` and its translation `p = (d, −r sin α, r cos α)`,
//! the origin of frame j in frame j−1, which does **not** depend on θ. The algorithms exploit this:
//! every product with `R` is done as two plane rotations (8 multiplications for a vector instead of 9
//! for a general matrix, and far fewer for symmetric matrices).

use crate::math::{Matrix3, Vector3};

/// The twists α of Table I are all 0 or ±π/2, where `Rot_x(α)` is a signed permutation of y and z:
/// the products with it then need no multiplication. [`Twist::General`] is any other α.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) enum Twist {
    Zero,
    HalfPi,
    MinusHalfPi,
    #[default]
    General,
}

/// Constant part of one MDH joint: the twist `Rot_x(α)` and the offset `p`, precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MdhGeometry {
    /// cos α, sin α.
    pub ca: f64,
    pub sa: f64,
    /// cos 2α, sin 2α (for similarity transforms of symmetric matrices).
    pub c2a: f64,
    pub s2a: f64,
    /// Origin of frame j in frame j−1 (m): `(d, −r sin α, r cos α)`.
    pub p: Vector3,
    /// `p != 0`: lets the algorithms skip the translation terms of joints 1, 2, 4 and 6 of the LWR.
    pub has_offset: bool,
    /// Which of the special twists (ca, sa) is, after the snap in [`MdhGeometry::new`].
    pub twist: Twist,
}

impl MdhGeometry {
    pub fn new(alpha: f64, d: f64, r: f64) -> Self {
        // Snap the twists that are multiples of π/2 (all of Table I) to exact 0/±1, so that the
        // products below are exact signed permutations. The change is ≤ 6e-17 per entry.
        let snap = |x: f64| {
            if x.abs() < 1e-15 {
                0.0
            } else if (x.abs() - 1.0).abs() < 1e-15 {
                x.signum()
            } else {
                x
            }
        };
        let (sa, ca) = alpha.sin_cos();
        let (ca, sa) = (snap(ca), snap(sa));
        let p = Vector3::new(d, -r * sa, r * ca);
        let twist = if ca == 1.0 && sa == 0.0 {
            Twist::Zero
        } else if ca == 0.0 && sa == 1.0 {
            Twist::HalfPi
        } else if ca == 0.0 && sa == -1.0 {
            Twist::MinusHalfPi
        } else {
            Twist::General
        };
        Self { ca, sa, c2a: ca * ca - sa * sa, s2a: 2.0 * ca * sa, p, has_offset: p != Vector3::zeros(), twist }
    }
}

/// The rotation `R_{j-1,j} = Rot_x(α) Rot_z(θ)` of one joint at one configuration.
/// Its columns are the axes of frame j in frame j−1.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct MdhRotation {
    pub ca: f64,
    pub sa: f64,
    pub c2a: f64,
    pub s2a: f64,
    pub cq: f64,
    pub sq: f64,
    pub c2q: f64,
    pub s2q: f64,
    pub twist: Twist,
}

impl MdhRotation {
    /// The rotation at θ, given `sq` = sin θ and `cq` = cos θ.
    #[inline]
    pub fn new(g: &MdhGeometry, sq: f64, cq: f64) -> Self {
        Self {
            ca: g.ca,
            sa: g.sa,
            c2a: g.c2a,
            s2a: g.s2a,
            cq,
            sq,
            c2q: cq * cq - sq * sq,
            s2q: 2.0 * cq * sq,
            twist: g.twist,
        }
    }

    /// `Rot_x(α) (y, z)ᵀ = (ca y − sa z, sa y + ca z)`. For the special twists the same values without
    /// the products by 0 and ±1 (exact, so equal to the general expression up to the sign of a zero).
    #[inline(always)]
    fn rot_x(&self, y: f64, z: f64) -> (f64, f64) {
        match self.twist {
            Twist::Zero => (y, z),
            Twist::HalfPi => (-z, y),
            Twist::MinusHalfPi => (z, -y),
            Twist::General => (self.ca * y - self.sa * z, self.sa * y + self.ca * z),
        }
    }

    /// `Rot_x(α)ᵀ (y, z)ᵀ = (ca y + sa z, −sa y + ca z)`, special twists as in [`MdhRotation::rot_x`].
    #[inline(always)]
    fn rot_x_t(&self, y: f64, z: f64) -> (f64, f64) {
        match self.twist {
            Twist::Zero => (y, z),
            Twist::HalfPi => (z, -y),
            Twist::MinusHalfPi => (-z, y),
            Twist::General => (self.ca * y + self.sa * z, -self.sa * y + self.ca * z),
        }
    }

    /// The 3×3 matrix `R`.
    #[cfg(test)]
    pub fn matrix(&self) -> Matrix3 {
        let (ca, sa, cq, sq) = (self.ca, self.sa, self.cq, self.sq);
        Matrix3::new(cq, -sq, 0.0, ca * sq, ca * cq, -sa, sa * sq, sa * cq, ca)
    }

    /// `R v`: a vector of frame j expressed in frame j−1.
    #[inline]
    pub fn apply(&self, v: &Vector3) -> Vector3 {
        let u0 = self.cq * v.x - self.sq * v.y;
        let u1 = self.sq * v.x + self.cq * v.y;
        let (u1, u2) = self.rot_x(u1, v.z);
        Vector3::new(u0, u1, u2)
    }

    /// `Rᵀ v`: a vector of frame j−1 expressed in frame j.
    #[inline]
    pub fn apply_t(&self, v: &Vector3) -> Vector3 {
        let (u1, u2) = self.rot_x_t(v.y, v.z);
        Vector3::new(self.cq * v.x + self.sq * u1, -self.sq * v.x + self.cq * u1, u2)
    }

    /// `M R` (used by forward kinematics: `⁰R_j = ⁰R_{j-1} R_{j-1,j}`).
    #[inline]
    pub fn right_mul(&self, m: &Matrix3) -> Matrix3 {
        let c0 = m.column(0).into_owned();
        // [c1 c2] = [m1 m2] Rot_x(α) (the y-z block): row by row, Rot_x(α)ᵀ applied to (m_i1, m_i2).
        let (mut c1, mut c2) = (Vector3::zeros(), Vector3::zeros());
        for i in 0..3 {
            (c1[i], c2[i]) = self.rot_x_t(m[(i, 1)], m[(i, 2)]);
        }
        let d0 = c0 * self.cq + c1 * self.sq;
        let d1 = c1 * self.cq - c0 * self.sq;
        Matrix3::from_columns(&[d0, d1, c2])
    }

    /// `R S Rᵀ` for a symmetric `S` given in frame j, result in frame j−1 (symmetric; both triangles
    /// are written). Only the upper triangle of `S` is read.
    #[inline]
    pub fn rotate_sym(&self, s: &Matrix3) -> Matrix3 {
        // Rot_z(θ) S Rot_z(θ)ᵀ: a plane rotation of the (x, y) block by θ, written with 2θ.
        let a = 0.5 * (s[(0, 0)] + s[(1, 1)]);
        let b = 0.5 * (s[(0, 0)] - s[(1, 1)]);
        let t00 = a + b * self.c2q - s[(0, 1)] * self.s2q;
        let t11 = a - b * self.c2q + s[(0, 1)] * self.s2q;
        let t01 = b * self.s2q + s[(0, 1)] * self.c2q;
        let t02 = self.cq * s[(0, 2)] - self.sq * s[(1, 2)];
        let t12 = self.sq * s[(0, 2)] + self.cq * s[(1, 2)];
        let t22 = s[(2, 2)];
        // Rot_x(α) T Rot_x(α)ᵀ: the same in the (y, z) plane by α (2α = 0 or ±π for the special twists:
        // c2a = ±1, s2a = 0, and the same sums as the general case).
        let a = 0.5 * (t11 + t22);
        let b = 0.5 * (t11 - t22);
        let (u11, u22, u12) = match self.twist {
            Twist::Zero => (a + b, a - b, t12),
            Twist::HalfPi | Twist::MinusHalfPi => (a - b, a + b, -t12),
            Twist::General => {
                (a + b * self.c2a - t12 * self.s2a, a - b * self.c2a + t12 * self.s2a, b * self.s2a + t12 * self.c2a)
            }
        };
        let (u01, u02) = self.rot_x(t01, t02);
        Matrix3::new(t00, u01, u02, u01, u11, u12, u02, u12, u22)
    }

    /// `R M Rᵀ` for a general `M` given in frame j, result in frame j−1.
    #[inline]
    pub fn rotate(&self, m: &Matrix3) -> Matrix3 {
        // Rows then columns, each a plane rotation: Rot_z first, then Rot_x.
        let (cq, sq) = (self.cq, self.sq);
        // N = Rot_z M: rows 0, 1 mix.
        let r0 = m.row(0) * cq - m.row(1) * sq;
        let r1 = m.row(0) * sq + m.row(1) * cq;
        let r2 = m.row(2).into_owned();
        // P = N Rot_zᵀ: columns 0, 1 mix.
        let p = |r: &nalgebra::RowVector3<f64>| {
            nalgebra::RowVector3::new(r[0] * cq - r[1] * sq, r[0] * sq + r[1] * cq, r[2])
        };
        let (r0, r1, r2) = (p(&r0), p(&r1), p(&r2));
        // Q = Rot_x P: rows 1, 2 mix.
        let (mut s1, mut s2) = (r1, r2);
        for i in 0..3 {
            (s1[i], s2[i]) = self.rot_x(r1[i], r2[i]);
        }
        // Q Rot_xᵀ: columns 1, 2 mix.
        let q = |r: &nalgebra::RowVector3<f64>| {
            let (y, z) = self.rot_x(r[1], r[2]);
            nalgebra::RowVector3::new(r[0], y, z)
        };
        Matrix3::from_rows(&[q(&r0), q(&s1), q(&s2)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geoms() -> Vec<MdhGeometry> {
        [0.0, std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2, 0.3]
            .iter()
            .map(|&a| MdhGeometry::new(a, 0.1, 0.4))
            .collect()
    }

    #[test]
    fn structured_products_match_dense_matrices() {
        let v = Vector3::new(0.3, -1.2, 0.7);
        let m = Matrix3::new(1.0, 2.0, -3.0, 0.5, -0.4, 0.9, 2.2, -1.1, 0.6);
        let s = m + m.transpose();
        for g in geoms() {
            for &q in &[0.0f64, 0.4, -2.1] {
                let r = MdhRotation::new(&g, q.sin(), q.cos());
                let dense = Matrix3::new(1.0, 0.0, 0.0, 0.0, g.ca, -g.sa, 0.0, g.sa, g.ca)
                    * nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), q).into_inner();
                assert!((r.matrix() - dense).norm() < 1e-15);
                assert!((r.apply(&v) - dense * v).norm() < 1e-14);
                assert!((r.apply_t(&v) - dense.transpose() * v).norm() < 1e-14);
                assert!((r.right_mul(&m) - m * dense).norm() < 1e-14);
                assert!((r.rotate(&m) - dense * m * dense.transpose()).norm() < 1e-13);
                assert!((r.rotate_sym(&s) - dense * s * dense.transpose()).norm() < 1e-13);
            }
        }
    }

    #[test]
    fn special_twists_give_the_general_products_bit_for_bit() {
        // The permutation shortcuts against the general formulas with the same (snapped) ca, sa: equal
        // to the bit (== also takes −0 for 0, the one difference products by exact zeros can make).
        let v = Vector3::new(0.3, -1.2, 0.7);
        let m = Matrix3::new(1.0, 2.0, -3.0, 0.5, -0.4, 0.9, 2.2, -1.1, 0.6);
        let s = m + m.transpose();
        let mut special = 0;
        for g in geoms() {
            for &q in &[0.0f64, 0.4, -2.1] {
                let r = MdhRotation::new(&g, q.sin(), q.cos());
                special += usize::from(r.twist != Twist::General);
                let general = MdhRotation { twist: Twist::General, ..r };
                assert_eq!(r.apply(&v), general.apply(&v));
                assert_eq!(r.apply_t(&v), general.apply_t(&v));
                assert_eq!(r.right_mul(&m), general.right_mul(&m));
                assert_eq!(r.rotate(&m), general.rotate(&m));
                assert_eq!(r.rotate_sym(&s), general.rotate_sym(&s));
            }
        }
        assert_eq!(special, 9);
    }
}
