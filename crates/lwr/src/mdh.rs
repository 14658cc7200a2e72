//! The Khalil MDH joint transform and fast products with its rotation.
//!
//! `T_{j-1,j} = Rot_x(α_j) Trans_x(d_j) Rot_z(θ_j) Trans_z(r_j)` (Khalil & Kleinfinger 1986; the paper's
//! Table I). Its rotation is `R = Rot_x(α) Rot_z(θ)` and its translation `p = (d, −r sin α, r cos α)`,
//! the origin of frame j in frame j−1, which does **not** depend on θ. The algorithms exploit this:
//! every product with `R` is done as two plane rotations (8 multiplications for a vector instead of 9
//! for a general matrix, and far fewer for symmetric matrices).

use crate::math::{Matrix3, Vector3};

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
}

impl MdhGeometry {
    pub fn new(alpha: f64, d: f64, r: f64) -> Self {
        // Snap the twists that are multiples of π/2 (all of Table I) to exact 0/±1, so that the
        // products below are exact signed permutations. The change is ≤ 6e-17 per entry.
        let snap = |x: f64| if x.abs() < 1e-15 { 0.0 } else if (x.abs() - 1.0).abs() < 1e-15 { x.signum() } else { x };
        let (sa, ca) = alpha.sin_cos();
        let (ca, sa) = (snap(ca), snap(sa));
        let p = Vector3::new(d, -r * sa, r * ca);
        Self { ca, sa, c2a: ca * ca - sa * sa, s2a: 2.0 * ca * sa, p, has_offset: p != Vector3::zeros() }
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
}

impl MdhRotation {
    #[inline]
    pub fn new(g: &MdhGeometry, theta: f64) -> Self {
        let (sq, cq) = theta.sin_cos();
        Self { ca: g.ca, sa: g.sa, c2a: g.c2a, s2a: g.s2a, cq, sq, c2q: cq * cq - sq * sq, s2q: 2.0 * cq * sq }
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
        Vector3::new(u0, self.ca * u1 - self.sa * v.z, self.sa * u1 + self.ca * v.z)
    }

    /// `Rᵀ v`: a vector of frame j−1 expressed in frame j.
    #[inline]
    pub fn apply_t(&self, v: &Vector3) -> Vector3 {
        let u1 = self.ca * v.y + self.sa * v.z;
        let u2 = -self.sa * v.y + self.ca * v.z;
        Vector3::new(self.cq * v.x + self.sq * u1, -self.sq * v.x + self.cq * u1, u2)
    }

    /// `M R` (used by forward kinematics: `⁰R_j = ⁰R_{j-1} R_{j-1,j}`).
    #[inline]
    pub fn right_mul(&self, m: &Matrix3) -> Matrix3 {
        let c0 = m.column(0).into_owned();
        let c1 = m.column(1) * self.ca + m.column(2) * self.sa;
        let c2 = m.column(2) * self.ca - m.column(1) * self.sa;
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
        // Rot_x(α) T Rot_x(α)ᵀ: the same in the (y, z) plane by α.
        let a = 0.5 * (t11 + t22);
        let b = 0.5 * (t11 - t22);
        let u11 = a + b * self.c2a - t12 * self.s2a;
        let u22 = a - b * self.c2a + t12 * self.s2a;
        let u12 = b * self.s2a + t12 * self.c2a;
        let u01 = self.ca * t01 - self.sa * t02;
        let u02 = self.sa * t01 + self.ca * t02;
        Matrix3::new(t00, u01, u02, u01, u11, u12, u02, u12, u22)
    }

    /// `R M Rᵀ` for a general `M` given in frame j, result in frame j−1.
    #[inline]
    pub fn rotate(&self, m: &Matrix3) -> Matrix3 {
        // Rows then columns, each a plane rotation: Rot_z first, then Rot_x.
        let (cq, sq, ca, sa) = (self.cq, self.sq, self.ca, self.sa);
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
        let s1 = r1 * ca - r2 * sa;
        let s2 = r1 * sa + r2 * ca;
        // Q Rot_xᵀ: columns 1, 2 mix.
        let q = |r: &nalgebra::RowVector3<f64>| {
            nalgebra::RowVector3::new(r[0], r[1] * ca - r[2] * sa, r[1] * sa + r[2] * ca)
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
            for &q in &[0.0, 0.4, -2.1] {
                let r = MdhRotation::new(&g, q);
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
}
