//! The passages of the paper's Table II (docs/design.md §3): the knife-tip height of each cut.

/// Knife-tip height of passages 1 to 5 (m), Table II.
pub const DEPTHS: [f64; 5] = [0.35, 0.33, 0.31, 0.29, 0.27];

/// Number of passages of the paper's scenario.
pub const PASSAGES: usize = DEPTHS.len();
