//! Statics of the two muscles held together by the intact links under a pull on B's grasp
//! patch, full FE (sparse Cholesky on all free dofs) and modal (the truncated bases); used to
//! measure the modal convergence against docs/design.md §2's prototype figures.
//!
//! B needs something to react the pull: the links (table friction is off in statics; B's
//! in-plane rigid motion is restrained only by the links; its bottom stays fixed in z).

use nalgebra::{DMatrix, DVector};

use crate::assembly::{element_nodes, solve_spd, Triplets};
use crate::element::{max_principal_strain, strain};
use crate::error::MeatError;
use crate::grasp::motion_map;
use crate::links::Attachment;
use crate::mesh::HexMesh;
use crate::pipeline::Reduction;
use crate::reduction::{to_nodal, MuscleModes};

/// Static response figures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticsResult {
    /// Intact links.
    pub n_intact: usize,
    /// Mean over intact links of the opening Δ_y (m); equals F_y/(n k) by B's equilibrium.
    pub mean_opening: f64,
    /// Largest link elongation |Δ| over intact links (m).
    pub max_elongation: f64,
    /// Grasp patch displacement (m).
    pub grasp_displacement: [f64; 3],
    /// Grasp patch rotation (rad).
    pub grasp_rotation: [f64; 3],
    /// Largest absolute principal strain at element centres, both muscles.
    pub peak_strain: f64,
    /// 90th percentile of that strain over the elements.
    pub strain_p90: f64,
}

fn end_disp(att: &Attachment, u: &[[f64; 3]]) -> [f64; 3] {
    let mut d = [0.0; 3];
    for &(n, w) in &att.nodes {
        for c in 0..3 {
            d[c] += w * u[n][c];
        }
    }
    d
}

fn element_strains(mesh: &HexMesh, u: &[[f64; 3]], out: &mut Vec<f64>) {
    for (e, conn) in mesh.elements.iter().enumerate() {
        let x = element_nodes(mesh, e);
        let ue = conn.map(|n| u[n]);
        if let Some(s) = strain(&x, &ue, [0.0; 3]) {
            out.push(max_principal_strain(&s));
        }
    }
}

fn summarize(red: &Reduction, intact: &[bool], ua: &[[f64; 3]], ub: &[[f64; 3]]) -> StaticsResult {
    let mut n = 0;
    let (mut sum, mut max) = (0.0, 0.0f64);
    for (l, (ea, eb)) in red.links.iter().enumerate() {
        if !intact.get(l).copied().unwrap_or(false) {
            continue;
        }
        let (da, db) = (end_disp(ea, ua), end_disp(eb, ub));
        let d = [db[0] - da[0], db[1] - da[1], db[2] - da[2]];
        sum += d[1];
        max = max.max((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt());
        n += 1;
    }
    let mesh_b = &red.fe_b.mesh.mesh;
    let pos: Vec<[f64; 3]> = red.patch_nodes.iter().map(|&p| mesh_b.nodes[p]).collect();
    let cols = motion_map(&pos, &red.patch_weights).unwrap_or_default();
    let mut g = [0.0; 6];
    for (j, &p) in red.patch_nodes.iter().enumerate() {
        for c in 0..3 {
            if let Some(col) = cols.get(3 * j + c) {
                for r in 0..6 {
                    g[r] += col[r] * ub[p][c];
                }
            }
        }
    }
    let mut strains = Vec::new();
    element_strains(&red.fe_a.mesh.mesh, ua, &mut strains);
    element_strains(mesh_b, ub, &mut strains);
    strains.sort_by(f64::total_cmp);
    let peak = strains.last().copied().unwrap_or(0.0);
    let p90 = strains.get((0.9 * strains.len() as f64) as usize).copied().unwrap_or(0.0);
    StaticsResult {
        n_intact: n,
        mean_opening: if n > 0 { sum / n as f64 } else { 0.0 },
        max_elongation: max,
        grasp_displacement: [g[0], g[1], g[2]],
        grasp_rotation: [g[3], g[4], g[5]],
        peak_strain: peak,
        strain_p90: p90,
    }
}

/// Full FE statics: pull `force` (N) on B's grasp patch, links of stiffness `k` (N/m).
pub fn full_fe_statics(red: &Reduction, intact: &[bool], force: [f64; 3], k: f64) -> Result<StaticsResult, MeatError> {
    let (da, db) = (&red.fe_a.dofs, &red.fe_b.dofs);
    let off = da.n_free;
    let n = off + db.n_free;
    let mut raw: Vec<(usize, usize, f64)> = Vec::with_capacity(red.fe_a.k.entries.len() + red.fe_b.k.entries.len());
    raw.extend(red.fe_a.k.entries.iter().copied());
    raw.extend(red.fe_b.k.entries.iter().map(|&(r, c, v)| (r + off, c + off, v)));
    for (l, (ea, eb)) in red.links.iter().enumerate() {
        if !intact.get(l).copied().unwrap_or(false) {
            continue;
        }
        for c in 0..3 {
            let stencil: Vec<(usize, f64)> = ea
                .nodes
                .iter()
                .filter_map(|&(nd, w)| da.get(nd, c).map(|i| (i, -w)))
                .chain(eb.nodes.iter().filter_map(|&(nd, w)| db.get(nd, c).map(|i| (i + off, w))))
                .collect();
            for &(i, wi) in &stencil {
                for &(j, wj) in &stencil {
                    raw.push((i, j, k * wi * wj));
                }
            }
        }
    }
    let kt = Triplets::merge(n, raw);
    let mut f = vec![0.0; n];
    for (&p, &w) in red.patch_nodes.iter().zip(&red.patch_weights) {
        for c in 0..3 {
            if let Some(i) = db.get(p, c) {
                f[i + off] += w * force[c];
            }
        }
    }
    let u = solve_spd(&kt, &[f])?.remove(0);
    let ua = to_nodal(da, red.fe_a.mesh.mesh.nodes.len(), &u[..off]);
    let ub = to_nodal(db, red.fe_b.mesh.mesh.nodes.len(), &u[off..]);
    Ok(summarize(red, intact, &ua, &ub))
}

/// Modal statics with the bases `ma`, `mb` (as the plant sees them): `(Ω² + K_L) q = G_gᵀ F`.
pub fn modal_statics(
    red: &Reduction,
    ma: &MuscleModes,
    mb: &MuscleModes,
    intact: &[bool],
    force: [f64; 3],
    k: f64,
) -> Result<StaticsResult, MeatError> {
    let mut data = red.modal_data(ma, mb);
    data.params.link_stiffness = k;
    let model = crate::model::MeatModel::new(data).map_err(|e| MeatError::InvalidParameter(e.to_string()))?;
    let mut ws = crate::state::MeatWorkspace::new(&model);
    crate::dynamics::update_link_matrix(&model, intact, &mut ws);
    let n = model.n_modes();
    let kmat = DMatrix::from_fn(n, n, |i, j| ws.link_matrix[j * n + i] + if i == j { model.stiffness[i] } else { 0.0 });
    let mut rhs = DVector::zeros(n);
    for r in 0..3 {
        for i in 0..model.n_b {
            rhs[model.n_a + i] += model.grasp_rows[r * model.n_b + i] * force[r];
        }
    }
    let q = kmat.cholesky().ok_or(MeatError::NotPositiveDefinite("modal statics (B unrestrained?)"))?.solve(&rhs);
    let expand = |modes: &MuscleModes, q: &[f64], dofs: &crate::assembly::DofMap, nn: usize| {
        let mut u = vec![0.0; dofs.n_free];
        for (j, qj) in q.iter().enumerate() {
            for (i, ui) in u.iter_mut().enumerate() {
                *ui += modes.shapes[(i, j)] * qj;
            }
        }
        to_nodal(dofs, nn, &u)
    };
    let qv: Vec<f64> = q.iter().copied().collect();
    let ua = expand(ma, &qv[..model.n_a], &red.fe_a.dofs, red.fe_a.mesh.mesh.nodes.len());
    let ub = expand(mb, &qv[model.n_a..], &red.fe_b.dofs, red.fe_b.mesh.mesh.nodes.len());
    Ok(summarize(red, intact, &ua, &ub))
}

/// Intact flags with the top `cut_layers` layers of `n_layers` cut (link order, docs/design.md §2.4).
pub fn top_layers_cut(n_links: usize, n_layers: usize, cut_layers: usize) -> Vec<bool> {
    (0..n_links).map(|k| k % n_layers >= cut_layers).collect()
}
