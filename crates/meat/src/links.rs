//! Aponeurosis links (docs/design.md §2): the default grid (the cell's 13 × 10, `cell_interface::grid`) of point pairs
//! facing each other
//! across the layer, and their attachment to each muscle's layer face by the face's bilinear
//! shape functions (the face of the hexahedra is bilinear in (x, z) on the structured mesh).
//!
//! Link order: column-major from low x, top layer first: `k = column · n_layers + layer`.

use crate::mesh::MuscleMesh;

/// Grid of link points in (x, z) (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkGrid {
    /// x of the first column (m).
    pub x_first: f64,
    /// Column spacing (m).
    pub x_step: f64,
    /// Number of columns.
    pub n_columns: usize,
    /// z of the top layer (m).
    pub z_top: f64,
    /// Layer spacing downwards (m).
    pub z_step: f64,
    /// Number of layers.
    pub n_layers: usize,
}

impl Default for LinkGrid {
    fn default() -> Self {
        use cell_interface::grid;
        Self {
            x_first: grid::X_FIRST,
            x_step: grid::X_STEP,
            n_columns: grid::COLUMNS,
            z_top: grid::Z_TOP,
            z_step: grid::Z_STEP,
            n_layers: grid::LAYERS,
        }
    }
}

impl LinkGrid {
    /// Number of links.
    pub fn len(&self) -> usize {
        self.n_columns * self.n_layers
    }
    /// True if the grid has no link.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// (x, z) of link `k` (m).
    pub fn point(&self, k: usize) -> (f64, f64) {
        let (col, layer) = (k / self.n_layers, k % self.n_layers);
        (self.x_first + self.x_step * col as f64, self.layer_z(layer))
    }
    /// z of layer `layer` (m).
    pub fn layer_z(&self, layer: usize) -> f64 {
        self.z_top - self.z_step * layer as f64
    }
    /// Layer index of link `k` (0 = top).
    pub fn layer(&self, k: usize) -> usize {
        k % self.n_layers
    }
}

/// A point attached to a muscle: `X = Σ w_a X_a`, `u = Σ w_a u_a` over a few mesh nodes.
#[derive(Clone, Debug, PartialEq)]
pub struct Attachment {
    /// (mesh node index, shape-function weight); weights sum to 1.
    pub nodes: Vec<(usize, f64)>,
}

impl Attachment {
    /// Rest position (m).
    pub fn position(&self, mm: &MuscleMesh) -> [f64; 3] {
        let mut p = [0.0; 3];
        for &(n, w) in &self.nodes {
            for (k, pk) in p.iter_mut().enumerate() {
                *pk += w * mm.mesh.nodes[n][k];
            }
        }
        p
    }
}

/// Attaches the point of the layer face at (x, z) (m). Points outside the face are clamped onto
/// it. Weights below 1e-12 are dropped, so a point on a node line uses two nodes, at a node one.
pub fn attach(mm: &MuscleMesh, x: f64, z: f64) -> Attachment {
    let r = mm.mesh.res;
    let j = mm.layer_j();
    let p0 = mm.mesh.nodes[mm.mesh.node_index(0, j, 0)];
    let p1 = mm.mesh.nodes[mm.mesh.node_index(r.nx, j, r.nz)];
    let sx = ((x - p0[0]) / (p1[0] - p0[0]) * r.nx as f64).clamp(0.0, r.nx as f64);
    let sz = ((z - p0[2]) / (p1[2] - p0[2]) * r.nz as f64).clamp(0.0, r.nz as f64);
    let i = (sx.floor() as usize).min(r.nx - 1);
    let k = (sz.floor() as usize).min(r.nz - 1);
    let (fx, fz) = (sx - i as f64, sz - k as f64);
    let cand = [
        (mm.mesh.node_index(i, j, k), (1.0 - fx) * (1.0 - fz)),
        (mm.mesh.node_index(i + 1, j, k), fx * (1.0 - fz)),
        (mm.mesh.node_index(i, j, k + 1), (1.0 - fx) * fz),
        (mm.mesh.node_index(i + 1, j, k + 1), fx * fz),
    ];
    let nodes: Vec<(usize, f64)> = cand.into_iter().filter(|c| c.1 > 1e-12).collect();
    let s: f64 = nodes.iter().map(|c| c.1).sum();
    Attachment { nodes: nodes.into_iter().map(|(n, w)| (n, w / s)).collect() }
}
