//! Isotropic linear-elastic material and its constitutive matrix (Voigt order xx, yy, zz, xy, yz, zx).

use nalgebra::SMatrix;

/// Linear-elastic isotropic material.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
// A section of the meat description (docs/meat-description.md): missing fields keep their defaults.
#[serde(default, deny_unknown_fields)]
pub struct Material {
    /// Young's modulus E (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio ν (dimensionless).
    pub poisson_ratio: f64,
    /// Density ρ (kg/m³).
    pub density: f64,
}

impl Default for Material {
    fn default() -> Self {
        // docs/design.md §2: the stiff end of raw beef.
        Self { youngs_modulus: 200e3, poisson_ratio: 0.4, density: 1050.0 }
    }
}

impl Material {
    /// Constitutive matrix D (Pa) for engineering shear strains (γ = 2ε).
    pub fn d_matrix(&self) -> SMatrix<f64, 6, 6> {
        let (e, nu) = (self.youngs_modulus, self.poisson_ratio);
        let lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
        let mu = e / (2.0 * (1.0 + nu));
        let mut d = SMatrix::<f64, 6, 6>::zeros();
        for i in 0..3 {
            for j in 0..3 {
                d[(i, j)] = lambda;
            }
            d[(i, i)] = lambda + 2.0 * mu;
            d[(i + 3, i + 3)] = mu;
        }
        d
    }
}
