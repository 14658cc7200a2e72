//! Geometry of the meat block of docs/design.md §2: bounds, aponeurosis layer around the cutting surface
//! `y_s(x, z)` ([`crate::surface`]).
//!
//! All lengths in metres, world frame (z up, table top at z = 0.27 m).

use crate::surface::CuttingSurface;

/// The two-muscle block: muscle A from `y_a_outer` to `y_s − g/2`, muscle B from `y_s + g/2` to `y_b_outer`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
// The meat description's `[block]` (docs/meat-description.md); the surface is its own section.
#[serde(default, deny_unknown_fields)]
pub struct BlockGeometry {
    /// Block extent along x (m).
    pub x_min: f64,
    /// Block extent along x (m).
    pub x_max: f64,
    /// Bottom of the block = table top (m).
    pub z_min: f64,
    /// Top of the block (m).
    pub z_max: f64,
    /// A's clamped outer face, y (m).
    pub y_a_outer: f64,
    /// B's free outer face, y (m).
    pub y_b_outer: f64,
    /// Aponeurosis layer thickness `g` (m), centred on `y_s`.
    pub layer_thickness: f64,
    /// The cutting surface.
    #[serde(skip)]
    pub surface: CuttingSurface,
}

impl Default for BlockGeometry {
    fn default() -> Self {
        Self {
            x_min: 0.38,
            x_max: 0.62,
            z_min: 0.27,
            z_max: 0.37,
            y_a_outer: 0.10,
            y_b_outer: 0.34,
            layer_thickness: 0.004,
            surface: CuttingSurface::default(),
        }
    }
}

impl BlockGeometry {
    /// y of A's face at the layer (m): `y_s − g/2`.
    pub fn y_face_a(&self, x: f64, z: f64) -> f64 {
        self.surface.y(x, z) - 0.5 * self.layer_thickness
    }
    /// y of B's face at the layer (m): `y_s + g/2`.
    pub fn y_face_b(&self, x: f64, z: f64) -> f64 {
        self.surface.y(x, z) + 0.5 * self.layer_thickness
    }
}
