//! The 8-node trilinear hexahedron: shape functions, stiffness and consistent mass by 2×2×2 Gauss
//! quadrature, and strains. Units: positions m, stiffness N/m, mass kg, strain dimensionless
//! (Voigt order xx, yy, zz, γxy, γyz, γzx with engineering shear).

use nalgebra::{Matrix3, SMatrix, Vector3};

use crate::material::Material;

/// Element stiffness (24 × 24, N/m), dof order (node, component).
pub type ElementStiffness = SMatrix<f64, 24, 24>;
/// Strain-displacement matrix at a point (6 × 24, 1/m).
pub type StrainDisplacement = SMatrix<f64, 6, 24>;

/// Natural coordinates of the eight nodes.
pub const NODE_XI: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

/// The 2×2×2 Gauss points (weights all 1).
pub fn gauss_points() -> [[f64; 3]; 8] {
    let g = 1.0 / 3f64.sqrt();
    let mut p = [[0.0; 3]; 8];
    for (a, xi) in NODE_XI.iter().enumerate() {
        p[a] = [xi[0] * g, xi[1] * g, xi[2] * g];
    }
    p
}

/// Shape functions N_a(ξ).
pub fn shape(xi: [f64; 3]) -> [f64; 8] {
    let mut n = [0.0; 8];
    for (a, c) in NODE_XI.iter().enumerate() {
        n[a] = 0.125 * (1.0 + c[0] * xi[0]) * (1.0 + c[1] * xi[1]) * (1.0 + c[2] * xi[2]);
    }
    n
}

/// Derivatives ∂N_a/∂ξ_j.
pub fn shape_derivatives(xi: [f64; 3]) -> [[f64; 3]; 8] {
    let mut d = [[0.0; 3]; 8];
    for (a, c) in NODE_XI.iter().enumerate() {
        let f = [1.0 + c[0] * xi[0], 1.0 + c[1] * xi[1], 1.0 + c[2] * xi[2]];
        d[a] = [0.125 * c[0] * f[1] * f[2], 0.125 * c[1] * f[0] * f[2], 0.125 * c[2] * f[0] * f[1]];
    }
    d
}

/// Strain-displacement matrix and Jacobian determinant at `xi` for nodes `x` (m).
/// Returns `None` for a degenerate or inverted element (det J ≤ 0).
pub fn strain_displacement(x: &[[f64; 3]; 8], xi: [f64; 3]) -> Option<(StrainDisplacement, f64)> {
    let dn = shape_derivatives(xi);
    // J_ij = ∂x_i/∂ξ_j
    let mut j = Matrix3::zeros();
    for a in 0..8 {
        for r in 0..3 {
            for c in 0..3 {
                j[(r, c)] += x[a][r] * dn[a][c];
            }
        }
    }
    let det = j.determinant();
    if det <= 0.0 {
        return None;
    }
    let jinv_t = j.try_inverse()?.transpose();
    let mut b = StrainDisplacement::zeros();
    for a in 0..8 {
        let g: Vector3<f64> = jinv_t * Vector3::new(dn[a][0], dn[a][1], dn[a][2]);
        let c = 3 * a;
        b[(0, c)] = g[0];
        b[(1, c + 1)] = g[1];
        b[(2, c + 2)] = g[2];
        b[(3, c)] = g[1];
        b[(3, c + 1)] = g[0];
        b[(4, c + 1)] = g[2];
        b[(4, c + 2)] = g[1];
        b[(5, c)] = g[2];
        b[(5, c + 2)] = g[0];
    }
    Some((b, det))
}

/// Element stiffness `K_e = Σ_g Bᵀ D B det J` (N/m), 2×2×2 Gauss.
pub fn stiffness(x: &[[f64; 3]; 8], mat: &Material) -> Option<ElementStiffness> {
    let d = mat.d_matrix();
    let mut k = ElementStiffness::zeros();
    for xi in gauss_points() {
        let (b, det) = strain_displacement(x, xi)?;
        k += b.transpose() * (d * b) * det;
    }
    Some(k)
}

/// Consistent mass `M_ab = Σ_g ρ N_a N_b det J` (kg) per component; the 24 × 24 matrix is
/// `M_ab ⊗ I₃`, so the scalar 8 × 8 block is returned.
pub fn mass(x: &[[f64; 3]; 8], density: f64) -> Option<SMatrix<f64, 8, 8>> {
    let mut m = SMatrix::<f64, 8, 8>::zeros();
    for xi in gauss_points() {
        let (_, det) = strain_displacement(x, xi)?;
        let n = shape(xi);
        for a in 0..8 {
            for b in 0..8 {
                m[(a, b)] += density * n[a] * n[b] * det;
            }
        }
    }
    Some(m)
}

/// Volume (m³), 2×2×2 Gauss (exact for the trilinear map).
pub fn volume(x: &[[f64; 3]; 8]) -> Option<f64> {
    let mut v = 0.0;
    for xi in gauss_points() {
        v += strain_displacement(x, xi)?.1;
    }
    Some(v)
}

/// Strain (Voigt, engineering shear) at `xi` for nodal displacements `u` (m).
pub fn strain(x: &[[f64; 3]; 8], u: &[[f64; 3]; 8], xi: [f64; 3]) -> Option<[f64; 6]> {
    let (b, _) = strain_displacement(x, xi)?;
    let mut e = [0.0; 6];
    for (r, er) in e.iter_mut().enumerate() {
        for a in 0..8 {
            for c in 0..3 {
                *er += b[(r, 3 * a + c)] * u[a][c];
            }
        }
    }
    Some(e)
}

/// Largest absolute principal strain of a Voigt strain (engineering shear).
pub fn max_principal_strain(e: &[f64; 6]) -> f64 {
    let t = Matrix3::new(e[0], 0.5 * e[3], 0.5 * e[5], 0.5 * e[3], e[1], 0.5 * e[4], 0.5 * e[5], 0.5 * e[4], e[2]);
    t.symmetric_eigenvalues().iter().fold(0.0f64, |m, v| m.max(v.abs()))
}
