//! Geometry of the meat block of docs/design.md §2: bounds, cutting surface `y_s(x, z)`, aponeurosis layer.
//!
//! All lengths in metres, world frame (z up, table top at z = 0.27 m).

/// The curved, leaning cutting surface `y_s(x, z) = y0 + cx·(x − x0)² + cz·(z − z0)` (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CuttingSurface {
    /// Offset `y0` (m).
    pub y0: f64,
    /// Curvature along x, `cx` (1/m).
    pub cx: f64,
    /// Centre of the curvature, `x0` (m).
    pub x0: f64,
    /// Lean along z, `cz` (dimensionless, dy/dz).
    pub cz: f64,
    /// Reference height of the lean, `z0` (m).
    pub z0: f64,
}

impl Default for CuttingSurface {
    fn default() -> Self {
        // docs/design.md §2: y_s(x, z) = 0.22 + 0.8·(x − 0.50)² + 0.15·(z − 0.32)
        Self { y0: 0.22, cx: 0.8, x0: 0.50, cz: 0.15, z0: 0.32 }
    }
}

impl CuttingSurface {
    /// `y_s(x, z)` (m), world frame.
    pub fn y(&self, x: f64, z: f64) -> f64 {
        self.y0 + self.cx * (x - self.x0).powi(2) + self.cz * (z - self.z0)
    }
}

/// The two-muscle block: muscle A from `y_a_outer` to `y_s − g/2`, muscle B from `y_s + g/2` to `y_b_outer`.
#[derive(Clone, Copy, Debug, PartialEq)]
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
