//! The puller's grasp patch on muscle B (docs/design.md §2): node selection, RBE3-style weights and the
//! linear map from the patch's nodal displacements to its mean displacement and least-squares
//! small rotation.
//!
//! With weights `w_i` (Σ w = 1), reference point `r_g = Σ w_i X_i` and `d_i = u_i − u_g`:
//! `u_g = Σ w_i u_i`, and the rotation θ minimizing `Σ w_i |d_i − θ × (X_i − r_g)|²` is
//! `θ = (Σ w_i J_i)⁻¹ Σ w_i r_i × d_i` with `r_i = X_i − r_g`, `J_i = |r_i|² I − r_i r_iᵀ`.
//! The grasp wrench (force F, moment M about `r_g`) enters the nodes by the transpose of the same
//! map, so the two are power-consistent (F·u̇_g + M·θ̇ = Σ f_i·u̇_i).

use nalgebra::{Matrix3, Vector3};

use crate::mesh::HexMesh;

/// The patch box: nodes with |x − cx| ≤ half_x, |y − cy| ≤ half_y and z ≥ z_top − depth (m).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
// A section of the meat description (docs/meat-description.md): missing fields keep their defaults.
#[serde(default, deny_unknown_fields)]
pub struct GraspPatchSpec {
    /// Centre x (m).
    pub center_x: f64,
    /// Centre y (m).
    pub center_y: f64,
    /// Half width along x (m).
    pub half_x: f64,
    /// Half width along y (m).
    pub half_y: f64,
    /// Top face z (m).
    pub z_top: f64,
    /// Depth below the top face (m).
    pub depth: f64,
}

impl Default for GraspPatchSpec {
    fn default() -> Self {
        // docs/design.md §2: 0.06 m (x) × 0.04 m (y) around (0.50, 0.31), from the top face 0.04 m down.
        Self { center_x: 0.50, center_y: 0.31, half_x: 0.03, half_y: 0.02, z_top: 0.37, depth: 0.04 }
    }
}

/// Minimum number of patch nodes; a coarse mesh with fewer nodes in the box takes the nearest ones.
pub const MIN_PATCH_NODES: usize = 8;

/// Selects the patch nodes of `mesh` (ascending indices). If fewer than [`MIN_PATCH_NODES`] lie in
/// the box (coarse meshes), the [`MIN_PATCH_NODES`] nodes nearest to the box centre are taken.
pub fn select_patch_nodes(mesh: &HexMesh, spec: &GraspPatchSpec) -> Vec<usize> {
    let eps = 1e-9;
    let mut nodes: Vec<usize> = mesh
        .nodes
        .iter()
        .enumerate()
        .filter(|(_, p)| {
            (p[0] - spec.center_x).abs() <= spec.half_x + eps
                && (p[1] - spec.center_y).abs() <= spec.half_y + eps
                && p[2] >= spec.z_top - spec.depth - eps
        })
        .map(|(i, _)| i)
        .collect();
    if nodes.len() < MIN_PATCH_NODES {
        let c = [spec.center_x, spec.center_y, spec.z_top - 0.5 * spec.depth];
        let mut all: Vec<(f64, usize)> = mesh
            .nodes
            .iter()
            .enumerate()
            .map(|(i, p)| ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2), i))
            .collect();
        all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        nodes = all.iter().take(MIN_PATCH_NODES).map(|x| x.1).collect();
        nodes.sort_unstable();
    }
    nodes
}

/// Linear map from the patch's stacked nodal displacements (3 per node, m) to
/// `[u_g (m); θ (rad)]`, row-major 6 × 3n. Returns `None` if the nodes are collinear.
pub fn motion_map(positions: &[[f64; 3]], weights: &[f64]) -> Option<Vec<[f64; 6]>> {
    let n = positions.len();
    let mut rg = Vector3::zeros();
    for (p, w) in positions.iter().zip(weights) {
        rg += Vector3::from(*p) * *w;
    }
    let mut j = Matrix3::zeros();
    for (p, w) in positions.iter().zip(weights) {
        let r = Vector3::from(*p) - rg;
        j += (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * *w;
    }
    let jinv = j.try_inverse()?;
    // θ = J⁻¹ Σ w_i r_i × (u_i − u_g); Σ w_i r_i = 0, so the u_g term drops: θ = J⁻¹ Σ w_i [r_i]× u_i.
    let mut cols = vec![[0.0; 6]; 3 * n];
    for (i, (p, w)) in positions.iter().zip(weights).enumerate() {
        let r = Vector3::from(*p) - rg;
        let rx = r.cross_matrix();
        let t = jinv * rx * *w;
        for c in 0..3 {
            let col = &mut cols[3 * i + c];
            col[c] = *w;
            for k in 0..3 {
                col[3 + k] = t[(k, c)];
            }
        }
    }
    Some(cols)
}

/// Weighted reference point `r_g = Σ w_i X_i` (m).
pub fn reference_point(positions: &[[f64; 3]], weights: &[f64]) -> [f64; 3] {
    let mut rg = [0.0; 3];
    for (p, w) in positions.iter().zip(weights) {
        for k in 0..3 {
            rg[k] += w * p[k];
        }
    }
    rg
}
