//! The meat's state (what an FMU state save copies) and the per-step workspace.

use crate::model::MeatModel;
use serde::{Deserialize, Serialize};

/// Modal coordinates and velocities of both muscles, stacked `[A; B]`, and the link flags.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeatState {
    /// Modal coordinates q (kg^½·m).
    pub q: Vec<f64>,
    /// Modal velocities q̇.
    pub v: Vec<f64>,
    /// Link k is intact (not yet cut).
    pub intact: Vec<bool>,
}

impl MeatState {
    /// At rest, all links intact.
    pub fn new(model: &MeatModel) -> Self {
        Self { q: vec![0.0; model.n_modes()], v: vec![0.0; model.n_modes()], intact: vec![true; model.n_links()] }
    }
    /// Number of intact links.
    pub fn links_intact(&self) -> usize {
        self.intact.iter().filter(|&&b| b).count()
    }
}

/// Scratch memory, caches, and the link operators.
///
/// Everything here but the link operators is scratch or a deterministic function of the state. The
/// link operators (`link_matrix` and the implicit update's `W⁻¹`) are updated by rank-3 downdates
/// when links are cut ([`crate::dynamics::update_link_matrix`]), so their last bits depend on the
/// order the links were cut in: an FMU state that must resume bit-identically saves them with
/// [`MeatWorkspace::link_operators`] and puts them back with [`MeatWorkspace::restore_link_operators`].
#[derive(Clone, Debug)]
pub struct MeatWorkspace {
    /// Modal link stiffness `K_L = k Σ_intact G_kᵀ G_k`, column-major n × n (N/m in modal units); exactly
    /// symmetric.
    pub link_matrix: Vec<f64>,
    /// `link_matrix` in single precision, for the per-step product of the implicit update.
    pub(crate) link_matrix32: Vec<f32>,
    /// Intact flags `link_matrix` was built for (`None`: not built yet).
    pub(crate) built_for: Option<Vec<bool>>,
    /// Rows `√k G_l,c` of the links being removed, r × n (scratch of the downdates).
    pub(crate) cut_rows: Vec<f64>,
    /// A product's input rounded to single precision (scratch).
    pub(crate) tmp32: Vec<f32>,
    /// Modal accelerations of the last call.
    pub acc: Vec<f64>,
    pub(crate) tmp: Vec<f64>,
    /// `Gᵀ` of the intact links, scratch of `update_link_matrix`.
    pub(crate) link_rows_t: Vec<f64>,
    /// Friction point velocities, then forces, `[p·2 + c]`.
    pub(crate) friction: Vec<f64>,
    pub(crate) state_tmp: Option<MeatState>,
    /// Row of [`crate::dynamics::mean_opening_fast`] and the intact flags it was built for.
    pub(crate) opening_row: Vec<f64>,
    pub(crate) opening_for: Option<Vec<bool>>,
    /// `W⁻¹` of the implicit update for the last step lengths (see [`crate::implicit`]).
    pub(crate) implicit: Vec<crate::implicit::ImplicitOperator>,
}

impl MeatWorkspace {
    /// Workspace sized for `model`.
    pub fn new(model: &MeatModel) -> Self {
        let n = model.n_modes();
        Self {
            link_matrix: vec![0.0; n * n],
            link_matrix32: vec![0.0; n * n],
            built_for: None,
            cut_rows: Vec::new(),
            tmp32: vec![0.0; n.max(2 * model.friction_normal.len())],
            acc: vec![0.0; n],
            tmp: vec![0.0; n],
            link_rows_t: Vec::new(),
            friction: vec![0.0; 2 * model.friction_normal.len()],
            state_tmp: None,
            implicit: Vec::new(),
            opening_row: Vec::new(),
            opening_for: None,
        }
    }
}

/// The link operators of a [`MeatWorkspace`] (`K_L`, the intact flags it is for, and the cached
/// implicit operators), as an FMU state saves them; see [`MeatWorkspace`] for why.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LinkOperators {
    built_for: Option<Vec<bool>>,
    link_matrix: Vec<f64>,
    implicit: Vec<crate::implicit::ImplicitOperator>,
}

impl MeatWorkspace {
    /// A copy of the link operators (≈ 120 kB per cached step length and 120 kB for `K_L` at the
    /// default size).
    pub fn link_operators(&self) -> LinkOperators {
        LinkOperators {
            built_for: self.built_for.clone(),
            link_matrix: self.link_matrix.clone(),
            implicit: self.implicit.clone(),
        }
    }

    /// The cached implicit operator `(M + h C₀)⁻¹` for step length `h` and the intact flags the link
    /// matrix is built for, row-major n × n (for inspection and tests); `None` if not cached.
    pub fn implicit_operator(&self, h: f64) -> Option<&[f64]> {
        let intact = self.built_for.as_deref()?;
        self.implicit.iter().find(|op| op.h() == h && op.intact() == intact).map(|op| op.w_inv())
    }

    /// Puts back link operators saved by [`MeatWorkspace::link_operators`] from a workspace of
    /// `model`. Returns `false`, changing nothing, if their sizes are not `model`'s.
    pub fn restore_link_operators(&mut self, model: &MeatModel, ops: &LinkOperators) -> bool {
        let n = model.n_modes();
        let flags = |f: &[bool]| f.len() == model.n_links();
        let fits = ops.link_matrix.len() == n * n
            && ops.built_for.as_deref().is_none_or(flags)
            && ops.implicit.iter().all(|op| op.fits(n * n) && flags(op.intact()));
        if !fits {
            return false;
        }
        self.built_for.clone_from(&ops.built_for);
        self.link_matrix.clone_from(&ops.link_matrix);
        crate::kernels::round_to_f32(&self.link_matrix, &mut self.link_matrix32);
        self.implicit = ops.implicit.clone();
        self.implicit.iter_mut().for_each(|op| op.refresh_single());
        true
    }
}
