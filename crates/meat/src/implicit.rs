//! Linearly implicit velocity update of the meat: what lets the plant step the meat at 1 ms.
//!
//! The stiff rates of the meat are not its springs (highest modal frequency with all links
//! ≈ 900 1/s) but its damping: modal and link damping reach ≈ 1700 1/s, and the regularized table
//! friction, whose slope at rest μN/v_reg acts on the light bottom nodes, ≈ 3200 1/s. An explicit
//! scheme needs h·rate < 2 for each, so a step well below 1 ms. Here the linear damping and the
//! friction's slope at rest are taken implicitly and everything else explicitly (a linearly
//! implicit Euler step with a frozen Jacobian, a "W-method"):
//!
//! ```text
//! W = M + h C₀,   C₀ = D + (c/k) K_L + C_f        (C_f = Σ_p (μN_p/v_reg) R_pᵀR_p, friction slope at rest)
//! q̇ₙ₊₁ = q̇ₙ + h W⁻¹ F(qₙ, q̇ₙ)                     (F: every force of `modal_accelerations`, before M⁻¹)
//! qₙ₊₁ = qₙ + h q̇ₙ₊₁                              (symplectic in the springs)
//! ```
//!
//! For the linear damping this is exactly backward Euler in the damping force
//! (`M(q̇ₙ₊₁ − q̇ₙ) = h(−K qₙ − C₀ q̇ₙ₊₁ + f)`), so any damping rate is stable; the springs keep the
//! symplectic limit h·ω < 2. The friction's true force stays explicit, and its slope
//! `∂f/∂v ∈ [−b, 0]` (largest at rest, b = μN/v_reg) means the explicit remainder `f + b v` has a
//! slope in [0, b] that the implicit `b` more than absorbs: stable for any h, exact at rest and in
//! steady sliding. The scheme is first order, like the plant's semi-implicit Euler, and has the
//! same equilibria (F = 0).
//!
//! Cost: one n × n product by the cached `W⁻¹` on top of the forces. `W⁻¹` is built (Gauss–Jordan,
//! n³) when a step length is first used, and follows each cut by a Woodbury update of rank 3 per
//! link removed (O(n²), [`follow_cut`]); two step lengths are cached (a communication step's full
//! sub-steps and its shortened last one).
//!
//! **Precision.** The two dense per-step products, `K_L (q + τ q̇)` in the forces and `W⁻¹ F`
//! here, run on single-precision copies of the matrices and inputs, with blocks of eight products
//! summed in f32 and accumulated in f64 (`kernels::scatter_f32`): twice the elements per
//! instruction of f64, half the cache footprint. What that costs in accuracy: each product is
//! within ≈ 3·10⁻⁷ of the sum of its terms' magnitudes. For `W⁻¹ F` that is a 10⁻⁷-relative perturbation of a fixed
//! matrix,
//! which leaves the equilibria exact (F = 0 gives Δq̇ = 0 whatever the operator's rounding); for
//! the link forces it is a perturbation of the same order of the link stiffness. Against an f64
//! LU solve of `h W⁻¹ F` the increment differs by 1.3·10⁻⁷ of its largest component, B shifted
//! by centimetres included (test `single_precision_increment_matches_an_f64_solve`): far below the
//! model's own errors (the modal truncation's 10⁻³, the 1 ms step's 10⁻⁵). The f64 matrices are
//! the reference the copies are rounded from; [`crate::modal_accelerations`] (the
//! explicit evaluation) uses them. Everything stays deterministic and bit-identical across SIMD
//! widths (tested).

use crate::dynamics::{modal_forces, scatter_in, Products};
use crate::kernels;
use crate::model::MeatModel;
use crate::state::{MeatState, MeatWorkspace};
use serde::{Deserialize, Serialize};

/// A cached `W⁻¹` for one step length and one set of intact links.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(crate) struct ImplicitOperator {
    h: f64,
    intact: Vec<bool>,
    /// `W⁻¹`, n × n (row-major as computed; used by columns, i.e. its transpose, equal up to
    /// round-off since W is symmetric).
    w_inv: Vec<f64>,
    /// `w_inv` rounded to single precision, for the per-step product (derived, not saved).
    #[serde(skip)]
    w_inv32: Vec<f32>,
}

impl ImplicitOperator {
    /// The operator has `nn` entries and a usable step length (a restored state is checked).
    pub(crate) fn fits(&self, nn: usize) -> bool {
        self.w_inv.len() == nn && self.h > 0.0 && self.h.is_finite()
    }

    pub(crate) fn intact(&self) -> &[bool] {
        &self.intact
    }

    pub(crate) fn h(&self) -> f64 {
        self.h
    }

    pub(crate) fn w_inv(&self) -> &[f64] {
        &self.w_inv
    }

    /// Rounds `w_inv` into `w_inv32` (after a build, a downdate or a restore).
    pub(crate) fn refresh_single(&mut self) {
        self.w_inv32.resize(self.w_inv.len(), 0.0);
        kernels::round_to_f32(&self.w_inv, &mut self.w_inv32);
    }
}

/// Most step lengths kept at once.
const CACHED: usize = 2;

/// The link damping over stiffness, τ = c/k (s): the link damping matrix is τ K_L.
fn link_tau(model: &MeatModel) -> f64 {
    let p = &model.params;
    if p.link_stiffness != 0.0 {
        p.link_damping / p.link_stiffness
    } else {
        0.0
    }
}

/// Builds `W⁻¹ = (M + h C₀)⁻¹` for the link matrix in `ws` (already built for `intact`).
fn build(model: &MeatModel, h: f64, intact: &[bool], link_matrix: &[f64]) -> ImplicitOperator {
    let (na, nb) = (model.n_a, model.n_b);
    let n = na + nb;
    let tau = link_tau(model);
    // W row-major (symmetric, so also column-major), then inverted in place
    let mut w = vec![0.0; n * n];
    for (i, row) in w.chunks_exact_mut(n).enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let mut c = tau * link_matrix[j * n + i];
            if i >= na && j >= na {
                c += model.friction_slope[(i - na) * nb + (j - na)];
            }
            if i == j {
                c += model.damping[i];
            }
            let m = if i == j { 1.0 / model.inv_mass[i] } else { 0.0 };
            *x = m + h * c;
        }
    }
    // M > 0 and C₀ ⪰ 0 (modal damping ≥ 0, K_L = k GᵀG, C_f a sum of b RᵀR): W is SPD in exact arithmetic;
    // parameters so large that it overflows (μ = 1e300) make the factorization fail. Then the operator is NaN,
    // so the step's velocities are, and the caller's non-finite check refuses the step (no panic).
    if !kernels::invert_spd_in_place(&mut w, n) {
        w.fill(f64::NAN);
    }
    let mut op = ImplicitOperator { h, intact: intact.to_vec(), w_inv: w, w_inv32: Vec::new() };
    op.refresh_single();
    op
}

/// Follows a cut from the intact flags `old` to `new` (a subset): the cached operators built for
/// `old` get the Woodbury update for the removed links' rows in `ws.cut_rows` (`s_a = √k G_l,c`,
/// r × n, as [`crate::dynamics::update_link_matrix`] leaves them), the others are dropped.
///
/// Removing links takes `h τ Σ_a s_a s_aᵀ` off `W`, so with `P = W⁻¹` and `Z = P [s_1 … s_r]`:
/// `P' = P + hτ Z S⁻¹ Zᵀ`, `S = I − hτ [s_a · z_c]` (r × r, positive definite because `W'` is).
/// An operator whose `S` is not (round-off on a corrupt model) is dropped and rebuilt from `K_L`
/// when next needed.
pub(crate) fn follow_cut(model: &MeatModel, old: &[bool], new: &[bool], ws: &mut MeatWorkspace) {
    let n = model.n_modes();
    let alpha_per_h = link_tau(model);
    for mut op in std::mem::take(&mut ws.implicit) {
        if op.intact != old {
            continue;
        }
        let alpha = op.h * alpha_per_h;
        if alpha == 0.0 || woodbury(&mut op.w_inv, n, &ws.cut_rows, alpha) {
            op.intact = new.to_vec();
            op.refresh_single();
            ws.implicit.push(op);
        }
    }
}

/// `P ← P + α Z S⁻¹ Zᵀ` with `Z = P U`, `S = I − α Uᵀ Z`, for the r rows of `u` (r × n): the inverse
/// of `P⁻¹ − α U Uᵀ`. `P` is stored as its transpose (row-major W⁻¹ used by columns, see
/// [`ImplicitOperator`]), which the symmetric update does not distinguish. `false` if `S` is not
/// positive definite.
fn woodbury(p: &mut [f64], n: usize, u: &[f64], alpha: f64) -> bool {
    let r = u.len() / n;
    let mut z = vec![0.0; r * n];
    for (za, ua) in z.chunks_exact_mut(n).zip(u.chunks_exact(n)) {
        kernels::scatter(p, ua, za);
    }
    let mut s = vec![0.0; r * r];
    for a in 0..r {
        for c in a..r {
            let (ua, uc) = (&u[a * n..(a + 1) * n], &u[c * n..(c + 1) * n]);
            let (za, zc) = (&z[a * n..(a + 1) * n], &z[c * n..(c + 1) * n]);
            // uᵀ P u is symmetric; averaging the two round-offs keeps S exactly so
            let v = 0.5 * (kernels::dot(ua, zc) + kernels::dot(uc, za));
            let e = if a == c { 1.0 - alpha * v } else { -alpha * v };
            s[a * r + c] = e;
            s[c * r + a] = e;
        }
    }
    if !kernels::invert_spd_in_place(&mut s, r) {
        return false;
    }
    // Y = S⁻¹ Z (rows y_a = Σ_c S⁻¹_ac z_c), then row i of P gets Σ_a (α y_a[i]) z_a
    let mut y = vec![0.0; r * n];
    for (ya, sa) in y.chunks_exact_mut(n).zip(s.chunks_exact(r)) {
        kernels::scatter(&z, sa, ya);
    }
    let mut coef = vec![0.0; r];
    for (i, row) in p.chunks_exact_mut(n).enumerate() {
        for (c, ya) in coef.iter_mut().zip(y.chunks_exact(n)) {
            *c = alpha * ya[i];
        }
        kernels::scatter(&z, &coef, row);
    }
    true
}

/// The velocity increment `h W⁻¹ F(q, q̇)` of one step of length `h` (s) with the grasp wrench
/// `w` (as [`crate::modal_accelerations`] takes it), returned in `ws.acc`. The caller then does
/// `q̇ += Δq̇; q += h q̇`.
pub fn implicit_velocity_increment<'w>(
    model: &MeatModel,
    state: &MeatState,
    grasp_wrench: &[f64; 6],
    h: f64,
    ws: &'w mut MeatWorkspace,
) -> &'w [f64] {
    // the forces first: they bring the link matrix (and the operators, at a cut) up to date
    modal_forces(model, state, grasp_wrench, Products::Single, ws);
    let k = match ws.implicit.iter().position(|op| op.h == h && op.intact == state.intact) {
        Some(k) => k,
        None => {
            let op = build(model, h, &state.intact, &ws.link_matrix);
            if ws.implicit.len() == CACHED {
                ws.implicit.remove(0);
            }
            ws.implicit.push(op);
            ws.implicit.len() - 1
        }
    };
    let n = model.n_modes();
    ws.tmp[..n].iter_mut().for_each(|x| *x = 0.0);
    // W⁻¹ F as a sum of W⁻¹'s columns weighted by F (column-major storage), in single precision
    let op = &ws.implicit[k];
    scatter_in(Products::Single, &op.w_inv, &op.w_inv32, &ws.acc[..n], &mut ws.tmp32, &mut ws.tmp[..n]);
    for (a, t) in ws.acc.iter_mut().zip(&ws.tmp) {
        *a = h * t;
    }
    &ws.acc
}
