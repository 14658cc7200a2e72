//! The meat the metrics measure (docs/design.md §6): where the plant's links are at rest (the link grid, which
//! the ground-truth midpoints follow) and the aponeurosis surface's shape below the bottom layer, from the meat
//! description the plant's modal file records (docs/meat-description.md); the default meat's without one. The
//! layers' depths, the columns' spacing and the x range are the loaded meat's, not the default block's.

use cell_interface::grid::{COLUMNS, LAYERS};
use meat::cutting::CutParams;
use meat::description::MeatDescription;
use meat::geometry::BlockGeometry;
use meat::links::LinkGrid;
use meat::surface::CuttingSurface;

/// The loaded meat's link grid, surface and layer.
#[derive(Debug, Clone)]
pub struct MeatGeometry {
    /// Where the links are at rest: 13 columns × 10 layers (the FMUs' interface), placed by the meat.
    pub grid: LinkGrid,
    /// The described surface y_s(x, z) (m), at rest.
    surface: CuttingSurface,
    /// The aponeurosis layer's thickness g (m).
    layer_thickness: f64,
}

impl Default for MeatGeometry {
    fn default() -> Self {
        let block = BlockGeometry::default();
        MeatGeometry { grid: LinkGrid::default(), surface: block.surface, layer_thickness: block.layer_thickness }
    }
}

/// y and ∂y/∂x of layer `l` at `x`, piecewise linear over its 13 columns' midpoints; `None` outside them.
fn layer_y(xs: &[f64], ys: &[f64], l: usize, x: f64) -> Option<(f64, f64)> {
    for c in 0..COLUMNS - 1 {
        let (i0, i1) = (c * LAYERS + l, (c + 1) * LAYERS + l);
        let (x0, x1) = (xs[i0], xs[i1]);
        if x >= x0 && x <= x1 && x1 > x0 {
            let s = (ys[i1] - ys[i0]) / (x1 - x0);
            return Some((ys[i0] + s * (x - x0), s));
        }
    }
    None
}

impl MeatGeometry {
    /// The geometry of the meat `description` describes; the default meat's for None (a modal file that
    /// records no description is the default meat's, or the plant's is not known).
    pub fn of(description: Option<&MeatDescription>) -> MeatGeometry {
        let Some(d) = description else { return MeatGeometry::default() };
        // The description was checked when it was reduced; a surface that no longer builds leaves the default.
        let surface = d.reduce_params().map(|p| p.geometry.surface).unwrap_or_default();
        MeatGeometry { grid: d.link_grid(), surface, layer_thickness: d.block.layer_thickness }
    }

    /// Half the aponeurosis layer plus the plant's default cut tolerance, g/2 + d (m): how far from the surface the knife
    /// still cuts links without leaving the closed layer.
    pub fn layer_half_width(&self) -> f64 {
        0.5 * self.layer_thickness + CutParams::default().tolerance
    }

    /// The x range the figures draw (m): the columns and half a spacing either side.
    pub fn x_span(&self) -> (f64, f64) {
        let g = &self.grid;
        (g.x_first - 0.5 * g.x_step, g.x_first + (COLUMNS as f64 - 0.5) * g.x_step)
    }

    /// The aponeurosis surface at (x, z) from one row's true link midpoints `xs`, `ys`: (y, ∂y/∂x), piecewise
    /// linear in x along each layer, linear in z between the two layers bracketing z at their rest depths (the
    /// midpoints move little in z). Above the top layer, the top layer; below the bottom one (the last
    /// passage may cut there), the bottom layer continued with the described surface's shape.
    pub fn surface(&self, xs: &[f64], ys: &[f64], x: f64, z: f64) -> Option<(f64, f64)> {
        let bottom = LAYERS - 1;
        if z >= self.grid.layer_z(0) {
            return layer_y(xs, ys, 0, x);
        }
        let z_bottom = self.grid.layer_z(bottom);
        if z <= z_bottom {
            let below = self.surface.y(x, z) - self.surface.y(x, z_bottom);
            return layer_y(xs, ys, bottom, x).map(|(y, s)| (y + below, s));
        }
        let step = self.grid.z_step;
        let l = (((self.grid.z_top - z) / step).floor() as usize).min(bottom - 1);
        let w = (self.grid.layer_z(l) - z) / step;
        let (ya, sa) = layer_y(xs, ys, l, x)?;
        let (yb, sb) = layer_y(xs, ys, l + 1, x)?;
        Some(((1.0 - w) * ya + w * yb, (1.0 - w) * sa + w * sb))
    }

    /// The current guide line as docs/design.md §3 defines it, from the plant alone: per column the midpoint of
    /// the top intact link, piecewise linear in x; (y, ∂y/∂x) at `x`. Before the first column with an intact
    /// link (in the last passage nothing intact remains behind the knife, which is at most one column spacing
    /// behind the first intact column) the first segment is continued for up to
    /// [`GUIDE_EXTRAPOLATION`] column spacings; `None` elsewhere outside the intact columns.
    pub fn top_intact_guide(&self, xs: &[f64], ys: &[f64], intact: &[bool], x: f64) -> Option<(f64, f64)> {
        let top = |c: usize| (0..LAYERS).map(|l| c * LAYERS + l).find(|&i| intact[i]);
        let mut prev: Option<usize> = None;
        let mut first: Option<(usize, usize)> = None;
        for c in 0..COLUMNS {
            let Some(i1) = top(c) else { continue };
            if let Some(i0) = prev {
                let (x0, x1) = (xs[i0], xs[i1]);
                if x1 > x0 && first.is_none() {
                    first = Some((i0, i1));
                }
                if x >= x0 && x <= x1 && x1 > x0 {
                    let s = (ys[i1] - ys[i0]) / (x1 - x0);
                    return Some((ys[i0] + s * (x - x0), s));
                }
            }
            prev = Some(i1);
        }
        let (i0, i1) = first?;
        if x < xs[i0] && x >= xs[i0] - GUIDE_EXTRAPOLATION * self.grid.x_step {
            let s = (ys[i1] - ys[i0]) / (xs[i1] - xs[i0]);
            return Some((ys[i0] + s * (x - xs[i0]), s));
        }
        None
    }
}

/// How far before the first intact column the guide line is continued, in column spacings: one and a bit.
pub const GUIDE_EXTRAPOLATION: f64 = 1.25;

#[cfg(test)]
mod tests {
    use super::*;

    /// The default surface y_s(x, z) of docs/design.md §2, which the long, deep example meat keeps.
    fn y_s(x: f64, z: f64) -> f64 {
        0.22 + 0.8 * (x - 0.5) * (x - 0.5) + 0.15 * (z - 0.32)
    }

    /// The long, deep example meat's geometry and its links at rest on its surface.
    fn long_deep() -> (MeatGeometry, Vec<f64>, Vec<f64>) {
        let toml = include_str!("../../../examples/meats/long-deep.toml");
        let g = MeatGeometry::of(Some(&MeatDescription::from_toml(toml).expect("the example reads")));
        let (xs, ys) = (0..g.grid.len()).map(|k| g.grid.point(k)).map(|(x, z)| (x, y_s(x, z))).unzip();
        (g, xs, ys)
    }

    #[test]
    fn the_surface_is_measured_on_the_meats_layers_not_the_default_blocks() {
        let (g, xs, ys) = long_deep();
        assert!((g.grid.layer_z(9) - 0.256).abs() < 1e-12 && (g.grid.x_step - 0.024).abs() < 1e-12, "{:?}", g.grid);
        // within the grid, and below the bottom layer (the last passage cuts at 0.25 m): the surface to the
        // linear interpolation's error in x, y_s,xx · 0.024² / 8 = 1.6 · 0.024² / 8 m
        for (x, z) in [(0.36, 0.36), (0.5, 0.30), (0.64, 0.262), (0.45, 0.25), (0.62, 0.364)] {
            let (y, _) = g.surface(&xs, &ys, x, z).expect("on the grid");
            assert!((y - y_s(x, z)).abs() <= 1.6 * 0.024 * 0.024 / 8.0, "({x}, {z}): {y} vs {}", y_s(x, z));
        }
        assert!(g.surface(&xs, &ys, 0.35, 0.3).is_none() && g.surface(&xs, &ys, 0.65, 0.3).is_none());
        // the default block's layers put the same links 2.8 mm off at 0.26 m
        let (y, _) = MeatGeometry::default().surface(&xs, &ys, 0.5, 0.26).expect("on the grid");
        assert!((y - y_s(0.5, 0.26)).abs() > 2.5e-3, "{y}");
        let (lo, hi) = g.x_span();
        assert!((lo - 0.344).abs() < 1e-12 && (hi - 0.656).abs() < 1e-12);
        // the closed layer the knife should stay in: the meat's g/2 + d
        assert_eq!(MeatGeometry::default().layer_half_width(), 0.004);
        let thick = MeatDescription::from_toml("[block]\nlayer_thickness = 0.006").expect("a description");
        assert!((MeatGeometry::of(Some(&thick)).layer_half_width() - 0.005).abs() < 1e-15);
    }

    #[test]
    fn the_guide_line_is_continued_a_column_spacing_and_a_bit_before_the_first_intact_column() {
        let (g, xs, ys) = long_deep();
        // columns 0..=4 cut through: the first intact column is 5, at 0.476 m
        let intact: Vec<bool> = (0..g.grid.len()).map(|k| k / LAYERS > 4).collect();
        let x5 = g.grid.point(5 * LAYERS).0;
        assert!(g.top_intact_guide(&xs, &ys, &intact, x5 - 1.2 * 0.024).is_some());
        assert!(g.top_intact_guide(&xs, &ys, &intact, x5 - 1.3 * 0.024).is_none());
    }
}
