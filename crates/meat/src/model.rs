//! The constant meat model the plant runs: per-muscle modal diagonals and, as contiguous rows,
//! the mode shapes at the link ends, the grasp patch map and the table friction points.
//!
//! Modal coordinates are stacked `q = [q_A; q_B]` (A's `n_a` modes first). Mode shapes are in
//! metres per unit modal coordinate, so `q` has units kg^½·m and modal masses are 1.

use crate::error::ModalFileError;
use crate::grasp::{motion_map, reference_point};
use crate::modal_file::{ModalData, MuscleData};

/// Tunable physical parameters (defaults from the modal file).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeatParams {
    /// Link stiffness k per direction (N/m).
    pub link_stiffness: f64,
    /// Link damping c per direction (N·s/m).
    pub link_damping: f64,
    /// Table friction coefficient μ (0 disables friction).
    pub friction: f64,
    /// Regularization velocity of the Coulomb friction (m/s): f = −μN v/√(|v|² + v_reg²).
    pub friction_velocity: f64,
    /// Modal damping ratio ζ of every elastic and correction mode (rigid modes undamped).
    pub damping_ratio: f64,
}

/// The constant model.
#[derive(Clone, Debug)]
pub struct MeatModel {
    /// Modes of A.
    pub n_a: usize,
    /// Modes of B.
    pub n_b: usize,
    /// Parameters in force.
    pub params: MeatParams,
    /// Modal stiffness ω² per stacked mode ((rad/s)²).
    pub stiffness: Vec<f64>,
    /// Modal damping 2ζω per stacked mode (1/s).
    pub damping: Vec<f64>,
    /// Inverse modal masses.
    pub inv_mass: Vec<f64>,
    /// Rest position of each link's A end (m, world).
    pub link_rest_a: Vec<[f64; 3]>,
    /// Rest position of each link's B end (m, world).
    pub link_rest_b: Vec<[f64; 3]>,
    /// A-end rows: `link_rows_a[(k·3 + c)·n_a + i]` = displacement component c of link k's A end
    /// per unit q_A,i (m).
    pub link_rows_a: Vec<f64>,
    /// B-end rows, likewise with n_b.
    pub link_rows_b: Vec<f64>,
    /// Grasp reference point r_g (m, world): the patch's weighted rest centroid.
    pub grasp_reference: [f64; 3],
    /// Grasp rows: `grasp_rows[r·n_b + i]`, r = 0..3 displacement (m), 3..6 rotation (rad) of the patch.
    pub grasp_rows: Vec<f64>,
    /// Friction point rows: `friction_rows[(p·2 + c)·n_b + i]`, c = x, y (m).
    pub friction_rows: Vec<f64>,
    /// The same shapes transposed, `friction_cols[i·2P + p·2 + c]` (P friction points), so the
    /// point velocities are contiguous column updates. Derived from `friction_rows` at
    /// construction: edit neither afterwards.
    pub friction_cols: Vec<f64>,
    /// Slope of the table friction at rest on B's modes, `Σ_p (μ N_p / v_reg) R_pᵀ R_p`, n_b × n_b
    /// (symmetric): the friction's Jacobian at zero velocity, taken implicitly by
    /// [`crate::implicit`]. Derived at construction.
    pub friction_slope: Vec<f64>,
    /// Normal force at each friction point (N).
    pub friction_normal: Vec<f64>,
    /// `friction_cols` and `friction_rows` in single precision, for the plant's implicit update
    /// (see [`crate::implicit`], "Precision"). Derived at construction.
    pub(crate) friction_cols32: Vec<f32>,
    pub(crate) friction_rows32: Vec<f32>,
    /// Midpoint map for [`crate::dynamics::link_midpoints`], single precision: row i (stacked mode
    /// i) holds ½ × that mode's displacement of every link end, `[k·3 + c]` over the links (one
    /// contiguous row per mode, for the scatter). Derived at construction.
    pub(crate) midpoint_cols: Vec<f32>,
    /// Rest midpoints, `[k·3 + c]` (m, world).
    pub(crate) midpoint_rest: Vec<f64>,
    /// The file content (surface nodes and shapes for visualisation).
    pub data: ModalData,
    /// Broad phase of [`crate::cutting::cut`], derived from the link rows and rest positions.
    pub(crate) broad: crate::cutting::BroadPhase,
}

fn end_rows(m: &MuscleData, end: &[(u32, f64)]) -> Vec<f64> {
    let n = m.n_modes();
    let mut rows = vec![0.0; 3 * n];
    for &(node, w) in end {
        for c in 0..3 {
            for (r, s) in rows[c * n..(c + 1) * n].iter_mut().zip(m.row(node as usize, c)) {
                *r += w * s;
            }
        }
    }
    rows
}

fn end_position(m: &MuscleData, end: &[(u32, f64)]) -> [f64; 3] {
    let mut p = [0.0; 3];
    for &(node, w) in end {
        for (c, pc) in p.iter_mut().enumerate() {
            *pc += w * m.positions[node as usize][c];
        }
    }
    p
}

impl MeatModel {
    /// Builds the model with the file's default parameters.
    pub fn new(data: ModalData) -> Result<Self, ModalFileError> {
        let p = data.params;
        let params = MeatParams {
            link_stiffness: p.link_stiffness,
            link_damping: p.link_damping,
            friction: p.friction,
            friction_velocity: p.friction_velocity,
            damping_ratio: p.damping_ratio,
        };
        Self::with_params(data, params)
    }

    /// Builds the model with explicit parameters.
    pub fn with_params(data: ModalData, params: MeatParams) -> Result<Self, ModalFileError> {
        let (n_a, n_b) = (data.a.n_modes(), data.b.n_modes());
        let mut stiffness = Vec::with_capacity(n_a + n_b);
        let mut damping = Vec::with_capacity(n_a + n_b);
        let mut inv_mass = Vec::with_capacity(n_a + n_b);
        for m in [&data.a, &data.b] {
            for i in 0..m.n_modes() {
                let mm = m.modal_mass[i];
                if !(mm > 0.0) {
                    return Err(ModalFileError::Corrupt(format!("modal mass {mm} of mode {i}")));
                }
                let w = m.omega[i];
                let zeta = if m.kind[i] == crate::reduction::ModeKind::Rigid { 0.0 } else { params.damping_ratio };
                stiffness.push(w * w);
                damping.push(2.0 * zeta * w);
                inv_mass.push(1.0 / mm);
            }
        }
        let mut link_rows_a = Vec::new();
        let mut link_rows_b = Vec::new();
        let mut link_rest_a = Vec::new();
        let mut link_rest_b = Vec::new();
        for l in &data.links {
            let ra = end_rows(&data.a, &l.a);
            let rb = end_rows(&data.b, &l.b);
            link_rows_a.extend(ra);
            link_rows_b.extend(rb);
            link_rest_a.push(end_position(&data.a, &l.a));
            link_rest_b.push(end_position(&data.b, &l.b));
        }
        let pos: Vec<[f64; 3]> = data.grasp_nodes.iter().map(|&n| data.b.positions[n as usize]).collect();
        let cols = motion_map(&pos, &data.grasp_weights)
            .ok_or_else(|| ModalFileError::Corrupt("grasp patch nodes are collinear".into()))?;
        let mut grasp_rows = vec![0.0; 6 * n_b];
        for (j, &node) in data.grasp_nodes.iter().enumerate() {
            for c in 0..3 {
                let col = cols[3 * j + c];
                let shape = data.b.row(node as usize, c);
                for r in 0..6 {
                    for (g, s) in grasp_rows[r * n_b..(r + 1) * n_b].iter_mut().zip(shape) {
                        *g += col[r] * s;
                    }
                }
            }
        }
        let mut friction_rows = Vec::with_capacity(data.table_nodes.len() * 2 * n_b);
        for &node in &data.table_nodes {
            friction_rows.extend_from_slice(data.b.row(node as usize, 0));
            friction_rows.extend_from_slice(data.b.row(node as usize, 1));
        }
        let n_rows = 2 * data.table_nodes.len();
        let friction_cols: Vec<f64> =
            (0..n_b * n_rows).map(|k| friction_rows[(k % n_rows) * n_b + k / n_rows]).collect();
        // the friction's slope at rest, b_p = μ N_p / v_reg per point: its Jacobian ∂f/∂q̇_B at q̇ = 0
        // projected on B's modes, Σ_p b_p R_pᵀ R_p (the stiffest rate of the meat, see `implicit`)
        let mut friction_slope = vec![0.0; n_b * n_b];
        for (p, nf) in data.table_normal.iter().enumerate() {
            let b = params.friction * nf / params.friction_velocity;
            for r in
                [&friction_rows[(2 * p) * n_b..(2 * p + 1) * n_b], &friction_rows[(2 * p + 1) * n_b..(2 * p + 2) * n_b]]
            {
                for (i, ri) in r.iter().enumerate() {
                    for (c, rj) in friction_slope[i * n_b..(i + 1) * n_b].iter_mut().zip(r) {
                        *c += b * ri * rj;
                    }
                }
            }
        }
        let n_l = link_rest_a.len();
        let mut midpoint_cols = vec![0.0f32; (n_a + n_b) * 3 * n_l];
        for (i, row) in midpoint_cols.chunks_exact_mut(3 * n_l).enumerate() {
            for (kc, x) in row.iter_mut().enumerate() {
                let v = if i < n_a { link_rows_a[kc * n_a + i] } else { link_rows_b[kc * n_b + i - n_a] };
                *x = (0.5 * v) as f32;
            }
        }
        let midpoint_rest =
            (0..3 * n_l).map(|kc| 0.5 * (link_rest_a[kc / 3][kc % 3] + link_rest_b[kc / 3][kc % 3])).collect();
        let rigid: Vec<bool> = data.b.kind.iter().map(|k| *k == crate::reduction::ModeKind::Rigid).collect();
        let omega: Vec<f64> = data.a.omega.iter().chain(&data.b.omega).copied().collect();
        let broad = crate::cutting::BroadPhase::new(
            n_a,
            n_b,
            &link_rows_a,
            &link_rows_b,
            &link_rest_a,
            &link_rest_b,
            &rigid,
            &omega,
        );
        Ok(Self {
            broad,
            n_a,
            n_b,
            params,
            stiffness,
            damping,
            inv_mass,
            link_rest_a,
            link_rest_b,
            link_rows_a,
            link_rows_b,
            grasp_reference: reference_point(&pos, &data.grasp_weights),
            grasp_rows,
            friction_cols32: crate::kernels::to_f32(&friction_cols),
            friction_rows32: crate::kernels::to_f32(&friction_rows),
            friction_rows,
            friction_cols,
            friction_slope,
            friction_normal: data.table_normal.clone(),
            midpoint_cols,
            midpoint_rest,
            data,
        })
    }

    /// Loads a modal file (e.g. from the FMU's resources/).
    pub fn load(path: &std::path::Path) -> Result<Self, ModalFileError> {
        Self::new(ModalData::read(path)?)
    }

    /// Total number of modal coordinates.
    pub fn n_modes(&self) -> usize {
        self.n_a + self.n_b
    }

    /// Number of links.
    pub fn n_links(&self) -> usize {
        self.link_rest_a.len()
    }
}
