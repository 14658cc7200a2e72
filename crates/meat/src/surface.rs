//! The aponeurosis (cutting) surface `y_s(x, z)` of docs/design.md §2: a polynomial in x and z, or a
//! height map sampled on a uniform grid and interpolated by bicubic Catmull-Rom (docs/meat-description.md).
//!
//! Lengths in metres, world frame.

/// The cutting surface `y_s(x, z)` (m): the meat description's choice.
#[derive(Clone, Debug, PartialEq)]
pub enum CuttingSurface {
    /// `Σ c_ij (x − x_c)^i (z − z_c)^j`.
    Polynomial(PolynomialSurface),
    /// Sampled y values, interpolated C¹.
    HeightMap(HeightMap),
}

impl Default for CuttingSurface {
    fn default() -> Self {
        Self::Polynomial(PolynomialSurface::default())
    }
}

impl CuttingSurface {
    /// `y_s(x, z)` (m), world frame.
    pub fn y(&self, x: f64, z: f64) -> f64 {
        match self {
            Self::Polynomial(p) => p.y(x, z),
            Self::HeightMap(h) => h.y(x, z),
        }
    }
}

/// `y_s(x, z) = Σ_ij c_ij (x − x_c)^i (z − z_c)^j` (m).
#[derive(Clone, Debug, PartialEq)]
pub struct PolynomialSurface {
    /// Centre x_c (m).
    pub center_x: f64,
    /// Centre z_c (m).
    pub center_z: f64,
    /// `coefficients[i][j]` multiplies `(x − x_c)^i (z − z_c)^j` (m^(1−i−j)); missing entries are 0.
    pub coefficients: Vec<Vec<f64>>,
}

impl Default for PolynomialSurface {
    fn default() -> Self {
        // docs/design.md §2: y_s(x, z) = 0.22 + 0.8·(x − 0.50)² + 0.15·(z − 0.32)
        Self { center_x: 0.50, center_z: 0.32, coefficients: vec![vec![0.22, 0.15], vec![], vec![0.8]] }
    }
}

impl PolynomialSurface {
    /// `y_s(x, z)` (m). Summed over the powers of z outside those of x, so that the default surface
    /// rounds exactly as `y0 + cx·(x − x0)² + cz·(z − z0)` does.
    pub fn y(&self, x: f64, z: f64) -> f64 {
        let (dx, dz) = (x - self.center_x, z - self.center_z);
        let max_j = self.coefficients.iter().map(Vec::len).max().unwrap_or(0);
        let mut sum = 0.0;
        let mut pz = 1.0;
        for j in 0..max_j {
            let mut px = 1.0;
            for row in &self.coefficients {
                if let Some(c) = row.get(j) {
                    sum += c * px * pz;
                }
                px *= dx;
            }
            pz *= dz;
        }
        sum
    }
}

/// A height map: y values on a uniform grid over `x_range × z_range`, interpolated by the tensor
/// product of uniform Catmull-Rom splines (local, C¹, exact for quadratics in each direction).
/// Outside the grid, (x, z) is clamped onto it.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightMap {
    x_range: [f64; 2],
    z_range: [f64; 2],
    /// Grid points along x and along z (each ≥ 3).
    nx: usize,
    nz: usize,
    /// The grid values with one ghost node on every side, row-major over z: `(nx + 2) × (nz + 2)`.
    padded: Vec<f64>,
}

impl HeightMap {
    /// Minimum number of grid points along each axis (the ghost nodes extrapolate quadratically).
    pub const MIN_POINTS: usize = 3;

    /// A height map from `rows[j][i]` = y at (x_i, z_j), x_i and z_j spaced uniformly over the
    /// ranges (m). `None` if the rows are ragged or fewer than [`Self::MIN_POINTS`] along an axis.
    pub fn new(x_range: [f64; 2], z_range: [f64; 2], rows: &[Vec<f64>]) -> Option<Self> {
        let (nz, nx) = (rows.len(), rows.first()?.len());
        if nx < Self::MIN_POINTS || nz < Self::MIN_POINTS || rows.iter().any(|r| r.len() != nx) {
            return None;
        }
        let w = nx + 2;
        let mut padded = vec![0.0; w * (nz + 2)];
        for (j, row) in rows.iter().enumerate() {
            let line = &mut padded[(j + 1) * w..(j + 2) * w];
            line[1..=nx].copy_from_slice(row);
            line[0] = ghost(line[1], line[2], line[3]);
            line[nx + 1] = ghost(line[nx], line[nx - 1], line[nx - 2]);
        }
        for i in 0..w {
            let at = |j: usize| padded[j * w + i];
            let (low, high) = (ghost(at(1), at(2), at(3)), ghost(at(nz), at(nz - 1), at(nz - 2)));
            padded[i] = low;
            padded[(nz + 1) * w + i] = high;
        }
        Some(Self { x_range, z_range, nx, nz, padded })
    }

    /// `y_s(x, z)` (m).
    pub fn y(&self, x: f64, z: f64) -> f64 {
        let (i, wx) = cell(x, self.x_range, self.nx);
        let (j, wz) = cell(z, self.z_range, self.nz);
        let w = self.nx + 2;
        let mut sum = 0.0;
        for (b, wb) in wz.iter().enumerate() {
            let row = &self.padded[(j + b) * w + i..(j + b) * w + i + 4];
            sum += wb * row.iter().zip(&wx).map(|(y, wa)| y * wa).sum::<f64>();
        }
        sum
    }
}

/// The ghost node beyond `p0` (with `p1`, `p2` further in) that continues the quadratic through the three,
/// so the end tangent is the second-order one-sided difference.
fn ghost(p0: f64, p1: f64, p2: f64) -> f64 {
    3.0 * p0 - 3.0 * p1 + p2
}

/// The padded index of the first of the four nodes around `s` on `n` uniform points over `range`, and
/// their Catmull-Rom weights.
fn cell(s: f64, range: [f64; 2], n: usize) -> (usize, [f64; 4]) {
    let t = ((s - range[0]) / (range[1] - range[0]) * (n - 1) as f64).clamp(0.0, (n - 1) as f64);
    let i = (t.floor() as usize).min(n - 2);
    let u = t - i as f64;
    let (u2, u3) = (u * u, u * u * u);
    let w = [
        0.5 * (-u + 2.0 * u2 - u3),
        0.5 * (2.0 - 5.0 * u2 + 3.0 * u3),
        0.5 * (u + 4.0 * u2 - 3.0 * u3),
        0.5 * (-u2 + u3),
    ];
    (i, w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The polynomial's sum order rounds as today's closed form: the default meat's mesh is unchanged bit for bit.
    #[test]
    fn the_default_polynomial_rounds_as_the_closed_form() {
        let p = PolynomialSurface::default();
        for k in 0..=200 {
            let (x, z) = (0.38 + 0.24 * k as f64 / 200.0, 0.27 + 0.1 * ((k * 7) % 201) as f64 / 200.0);
            let closed = 0.22 + 0.8 * (x - 0.50f64).powi(2) + 0.15 * (z - 0.32);
            assert_eq!(p.y(x, z).to_bits(), closed.to_bits(), "({x}, {z})");
        }
    }
}
