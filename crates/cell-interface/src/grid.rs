//! The aponeurosis link grid (docs/design.md §2): 13 columns along x × 10 layers in z, the FMUs'
//! `link[1..130]`. Links are ordered column-major from low x, top layer first:
//! `k = column · LAYERS + layer` (0-based; the variable names are 1-based).
//!
//! The layers lie midway between the depths of Table II ([`crate::passages::DEPTHS`]), so each passage
//! cuts exactly two layers with a 5 mm margin either way.

/// Columns of the grid (along x).
pub const COLUMNS: usize = 13;
/// Layers of the grid (along z, top first).
pub const LAYERS: usize = 10;
/// Links in the grid.
pub const LINKS: usize = COLUMNS * LAYERS;

/// x of the first column (m).
pub const X_FIRST: f64 = 0.38;
/// Column spacing along x (m): columns at 0.38, 0.40, …, 0.62.
pub const X_STEP: f64 = 0.02;
/// z of the top layer (m).
pub const Z_TOP: f64 = 0.365;
/// Layer spacing downwards (m): layers at 0.365, 0.355, …, 0.275.
pub const Z_STEP: f64 = 0.01;

/// The link index of (column, layer), both 0-based.
pub const fn link(column: usize, layer: usize) -> usize {
    column * LAYERS + layer
}

/// The column of link `k` (0-based).
pub const fn column(k: usize) -> usize {
    k / LAYERS
}

/// The layer of link `k` (0-based, 0 = top).
pub const fn layer(k: usize) -> usize {
    k % LAYERS
}

/// x of a column's links in the undeformed cell (m).
pub fn column_x(column: usize) -> f64 {
    X_FIRST + X_STEP * column as f64
}

/// z of a layer's links in the undeformed cell (m).
pub fn layer_z(layer: usize) -> f64 {
    Z_TOP - Z_STEP * layer as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_spans_the_block_and_its_layers_sit_between_the_passage_depths() {
        assert_eq!(LINKS, 130);
        assert!((column_x(COLUMNS - 1) - 0.62).abs() < 1e-12);
        assert!((layer_z(LAYERS - 1) - 0.275).abs() < 1e-12);
        // Passage p cuts layers 2p and 2p + 1, each 5 mm from the passage depth's neighbours.
        for (p, depth) in crate::passages::DEPTHS.iter().enumerate() {
            assert!((layer_z(2 * p + 1) - depth - 0.005).abs() < 1e-12);
        }
        for k in 0..LINKS {
            assert_eq!(link(column(k), layer(k)), k);
        }
    }
}
