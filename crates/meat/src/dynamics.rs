//! Modal dynamics of the two muscles (paper §II-B): modal stiffness and damping, the
//! aponeurosis links, table friction on B, and the grasp wrench; plus energy and a
//! velocity-Verlet helper.
//!
//! Per mode i (modal mass m_i = 1): `m_i q̈_i = −ω_i² q_i − 2ζω_i q̇_i + Q_i`, with
//! `Q = −K_L (q + (c/k) q̇) + Σ_p R_pᵀ f_p + G_gᵀ w`. Because every link has the same k and c in
//! every direction, the link damping matrix is `(c/k) K_L` and one n × n product gives both.
//! Friction at point p: `f_p = −μ N_p v_p / √(|v_p|² + v_reg²)` on the in-plane velocity
//! `v_p = R_p q̇_B`. Gravity is not applied: the rest state is the loaded equilibrium
//! (small-displacement linear model), gravity only sets the table normal forces.

use crate::kernels;
use crate::model::MeatModel;
use crate::state::{MeatState, MeatWorkspace};

/// Most links removed at once by downdates; more (a restore, a reset) rebuild `K_L` from scratch.
const MAX_DOWNDATED_LINKS: usize = 8;

/// Brings `K_L` (and the implicit operators built with it) up to date with the intact flags.
///
/// `K_L = k GᵀG` with `G = [−R_A, R_B]` stacked over the intact links' three directions.
/// - Built from scratch (first use, links restored, many removed at once): the Gram matrix of the
///   rows of `Gᵀ` (one contiguous row per mode), exactly symmetric.
/// - At a cut (flags only cleared since the last update, at most eight links): a rank-3 downdate
///   per removed link, `K_L −= Σ s sᵀ` with the link's rows `s = √k G_l,c` (each entry pair (i, j),
///   (j, i) gets the same products in the same order, so it stays exactly symmetric), and the
///   implicit operators follow by Woodbury ([`crate::implicit`]): O(n²) per link where a rebuild
///   is O(n² · links) and the inverse O(n³).
///   The result's last bits then depend on the order links were cut in, which is why an FMU state
///   saves these matrices ([`MeatWorkspace::link_operators`]).
pub fn update_link_matrix(model: &MeatModel, intact: &[bool], ws: &mut MeatWorkspace) {
    let old = match ws.built_for.take() {
        Some(old) if old[..] == intact[..] => {
            ws.built_for = Some(old);
            return;
        }
        old => old,
    };
    let removed: Vec<usize> = match &old {
        // only clearings, some links left: a cut
        Some(o)
            if o.len() == intact.len()
                && o.iter().zip(intact).all(|(&was, &now)| was || !now)
                && intact.contains(&true) =>
        {
            (0..intact.len()).filter(|&l| o[l] && !intact[l]).collect()
        }
        _ => Vec::new(),
    };
    if let (Some(o), 1..=MAX_DOWNDATED_LINKS) = (&old, removed.len()) {
        downdate(model, &removed, ws);
        crate::implicit::follow_cut(model, o, intact, ws);
    } else {
        build_link_matrix(model, intact, ws);
    }
    kernels::round_to_f32(&ws.link_matrix, &mut ws.link_matrix32);
    ws.built_for = Some(intact.to_vec());
}

/// `K_L` from scratch (see [`update_link_matrix`]).
fn build_link_matrix(model: &MeatModel, intact: &[bool], ws: &mut MeatWorkspace) {
    let (na, nb) = (model.n_a, model.n_b);
    let n = na + nb;
    let k = model.params.link_stiffness;
    let links: Vec<usize> = (0..model.n_links()).filter(|&l| intact.get(l).copied().unwrap_or(false)).collect();
    let m = 3 * links.len();
    // Gᵀ, n × m row-major: column r = 3·(intact link) + direction
    let gt = &mut ws.link_rows_t;
    gt.clear();
    gt.resize(n * m, 0.0);
    for (li, &l) in links.iter().enumerate() {
        for c in 0..3 {
            let r = 3 * li + c;
            let ra = &model.link_rows_a[(l * 3 + c) * na..(l * 3 + c + 1) * na];
            let rb = &model.link_rows_b[(l * 3 + c) * nb..(l * 3 + c + 1) * nb];
            // Δ = u_B − u_A = G q
            for (i, v) in ra.iter().enumerate() {
                gt[i * m + r] = -v;
            }
            for (i, v) in rb.iter().enumerate() {
                gt[(na + i) * m + r] = *v;
            }
        }
    }
    kernels::gram(gt, n, m, k, &mut ws.link_matrix);
}

/// `K_L −= Σ s sᵀ` over the rows `s = √k G_l,c` of the `removed` links, left in `ws.cut_rows`
/// (r × n) for the operators' update.
fn downdate(model: &MeatModel, removed: &[usize], ws: &mut MeatWorkspace) {
    let (na, nb) = (model.n_a, model.n_b);
    let n = na + nb;
    let sk = model.params.link_stiffness.sqrt();
    let rows = &mut ws.cut_rows;
    rows.clear();
    rows.resize(3 * removed.len() * n, 0.0);
    for (row, (l, c)) in rows.chunks_exact_mut(n).zip(removed.iter().flat_map(|&l| (0..3).map(move |c| (l, c)))) {
        let ra = &model.link_rows_a[(l * 3 + c) * na..(l * 3 + c + 1) * na];
        let rb = &model.link_rows_b[(l * 3 + c) * nb..(l * 3 + c + 1) * nb];
        for (x, v) in row[..na].iter_mut().zip(ra) {
            *x = -sk * v;
        }
        for (x, v) in row[na..].iter_mut().zip(rb) {
            *x = sk * v;
        }
    }
    let r = 3 * removed.len();
    let mut coef = vec![0.0; r];
    for (j, col) in ws.link_matrix.chunks_exact_mut(n).enumerate() {
        for (c, s) in coef.iter_mut().zip(rows.chunks_exact(n)) {
            *c = -s[j];
        }
        kernels::scatter(rows, &coef, col);
    }
}

/// Modal accelerations q̈ (returned in `ws.acc`) for the state and the grasp wrench
/// `w = [F (N); M (N·m)]` applied to the meat at [`MeatModel::grasp_reference`], world frame.
/// All in f64: the reference evaluation (the plant's implicit update takes the link product in
/// single precision, see [`crate::implicit`]).
pub fn modal_accelerations<'w>(
    model: &MeatModel,
    state: &MeatState,
    grasp_wrench: &[f64; 6],
    ws: &'w mut MeatWorkspace,
) -> &'w [f64] {
    modal_forces(model, state, grasp_wrench, Products::Double, ws);
    for (a, im) in ws.acc.iter_mut().zip(&model.inv_mass) {
        *a *= im;
    }
    &ws.acc
}

/// The precision of the products of the forces: the dense link product `K_L (q + τ q̇)` and the
/// friction points' velocities and forces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Products {
    /// f64 matrices and inputs.
    Double,
    /// Single-precision copies of the matrices and inputs, f64 accumulation (`kernels::scatter_f32`).
    Single,
}

/// `y += rowsᵀ x` (the scatter) in the requested precision: the f64 `rows`, or their single-precision
/// copy `rows32` with `x` rounded into the scratch `x32` (at least as long as `x`).
pub(crate) fn scatter_in(products: Products, rows: &[f64], rows32: &[f32], x: &[f64], x32: &mut [f32], y: &mut [f64]) {
    match products {
        Products::Double => kernels::scatter(rows, x, y),
        Products::Single => {
            let x32 = &mut x32[..x.len()];
            kernels::round_to_f32(x, x32);
            kernels::scatter_f32(rows32, x32, y);
        }
    }
}

/// Generalized modal forces `Q − Ω² q − D q̇` (the right-hand side before the modal masses), in
/// `ws.acc`; see [`modal_accelerations`].
pub(crate) fn modal_forces(
    model: &MeatModel,
    state: &MeatState,
    grasp_wrench: &[f64; 6],
    products: Products,
    ws: &mut MeatWorkspace,
) {
    update_link_matrix(model, &state.intact, ws);
    let (na, nb) = (model.n_a, model.n_b);
    let n = na + nb;
    let tau =
        if model.params.link_stiffness != 0.0 { model.params.link_damping / model.params.link_stiffness } else { 0.0 };
    // acc = −ω² q − 2ζω q̇ − K_L (q + τ q̇): because the link damping is τ K_L, one product with
    // K_L gives both link terms. K_L is stored by columns, so the product is a scatter of its
    // columns, fed −(q + τ q̇) so that it adds.
    for ((x, q), v) in ws.tmp.iter_mut().zip(&state.q).zip(&state.v) {
        *x = -(q + tau * v);
    }
    for (((a, k), d), (q, v)) in
        ws.acc.iter_mut().zip(&model.stiffness).zip(&model.damping).zip(state.q.iter().zip(&state.v))
    {
        *a = -k * q - d * v;
    }
    scatter_in(
        products,
        &ws.link_matrix[..n * n],
        &ws.link_matrix32[..n * n],
        &ws.tmp[..n],
        &mut ws.tmp32,
        &mut ws.acc[..n],
    );
    let vb = &state.v[na..];
    let acc_b = &mut ws.acc[na..];
    // table friction on B: in-plane point velocities v_p = R_p q̇_B (scatter of the transposed
    // rows), regularized Coulomb force per point, then back into modal forces by R_pᵀ
    let mu = model.params.friction;
    if mu > 0.0 {
        let vr2 = model.params.friction_velocity.powi(2);
        let fric = &mut ws.friction[..2 * model.friction_normal.len()];
        fric.iter_mut().for_each(|f| *f = 0.0);
        scatter_in(products, &model.friction_cols, &model.friction_cols32, vb, &mut ws.tmp32, fric);
        for (f, nf) in fric.chunks_exact_mut(2).zip(&model.friction_normal) {
            [f[0], f[1]] = table_friction(mu, *nf, [f[0], f[1]], vr2);
        }
        scatter_in(products, &model.friction_rows, &model.friction_rows32, fric, &mut ws.tmp32, acc_b);
    }
    // grasp wrench, projected in by the transpose of the patch motion map
    kernels::scatter(&model.grasp_rows, grasp_wrench, acc_b);
}

/// Mechanical energy (J): modal kinetic + modal strain + link spring energy.
///
/// The modal terms are sums in f64; the link term `½ qᵀ K_L q` uses the single-precision copy of
/// `K_L` that the implicit step keeps in cache (f64 accumulation, within 10⁻⁶ of the link energy;
/// tested against the links' elongations).
pub fn energy(model: &MeatModel, state: &MeatState, ws: &mut MeatWorkspace) -> f64 {
    update_link_matrix(model, &state.intact, ws);
    let n = model.n_modes();
    let mut e = 0.0;
    for i in 0..n {
        e += 0.5 * (state.v[i] * state.v[i] / model.inv_mass[i] + model.stiffness[i] * state.q[i] * state.q[i]);
    }
    // K_L q into `tmp` (the column scatter), then ½ qᵀ (K_L q)
    ws.tmp[..n].iter_mut().for_each(|x| *x = 0.0);
    scatter_in(
        Products::Single,
        &ws.link_matrix[..n * n],
        &ws.link_matrix32[..n * n],
        &state.q[..n],
        &mut ws.tmp32,
        &mut ws.tmp[..n],
    );
    e + 0.5 * kernels::dot(&ws.tmp[..n], &state.q[..n])
}

/// Patch motion: displacement (m) and small rotation (rad) of the grasp patch about
/// [`MeatModel::grasp_reference`], and their rates, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspMotion {
    /// Weighted mean displacement (m).
    pub displacement: [f64; 3],
    /// Least-squares small rotation vector (rad).
    pub rotation: [f64; 3],
    /// Velocity (m/s).
    pub velocity: [f64; 3],
    /// Angular velocity (rad/s).
    pub angular_velocity: [f64; 3],
}

/// The grasp patch's RBE3-style motion.
pub fn grasp_patch_motion(model: &MeatModel, state: &MeatState) -> GraspMotion {
    let (na, nb) = (model.n_a, model.n_b);
    let mut u = [0.0; 6];
    let mut v = [0.0; 6];
    for r in 0..6 {
        let row = &model.grasp_rows[r * nb..(r + 1) * nb];
        u[r] = kernels::dot(row, &state.q[na..]);
        v[r] = kernels::dot(row, &state.v[na..]);
    }
    GraspMotion {
        displacement: [u[0], u[1], u[2]],
        rotation: [u[3], u[4], u[5]],
        velocity: [v[0], v[1], v[2]],
        angular_velocity: [v[3], v[4], v[5]],
    }
}

fn row_dot(rows: &[f64], n: usize, r: usize, x: &[f64]) -> f64 {
    kernels::dot(&rows[r * n..(r + 1) * n], x)
}

/// The table's regularized Coulomb friction on one point of B's bottom (N, world x, y):
/// `f = −μ N v / √(|v|² + v_reg²)` at the point's in-plane velocity `v` (m/s), normal force `normal` (N)
/// and `v_reg2` = v_reg².
#[inline]
pub fn table_friction(mu: f64, normal: f64, v: [f64; 2], v_reg2: f64) -> [f64; 2] {
    let s = -mu * normal / (v[0] * v[0] + v[1] * v[1] + v_reg2).sqrt();
    [s * v[0], s * v[1]]
}

/// Displacements of link `k`'s two ends (A end, B end) (m).
pub fn link_end_displacements(model: &MeatModel, q: &[f64], k: usize) -> ([f64; 3], [f64; 3]) {
    let (na, nb) = (model.n_a, model.n_b);
    let mut ua = [0.0; 3];
    let mut ub = [0.0; 3];
    for c in 0..3 {
        ua[c] = row_dot(&model.link_rows_a, na, 3 * k + c, &q[..na]);
        ub[c] = row_dot(&model.link_rows_b, nb, 3 * k + c, &q[na..]);
    }
    (ua, ub)
}

/// Coordinate `c` (0 x, 1 y, 2 z) of link `k`'s two ends (A end, B end) (m, world); the same
/// arithmetic as [`link_end_positions`], so the same bits, for one component.
pub(crate) fn link_end_coordinate(model: &MeatModel, state: &MeatState, k: usize, c: usize) -> (f64, f64) {
    let (na, nb) = (model.n_a, model.n_b);
    let ua = row_dot(&model.link_rows_a, na, 3 * k + c, &state.q[..na]);
    let ub = row_dot(&model.link_rows_b, nb, 3 * k + c, &state.q[na..]);
    (model.link_rest_a[k][c] + ua, model.link_rest_b[k][c] + ub)
}

/// Current positions of link `k`'s two ends (A end, B end) (m, world).
pub fn link_end_positions(model: &MeatModel, state: &MeatState, k: usize) -> ([f64; 3], [f64; 3]) {
    let (ua, ub) = link_end_displacements(model, &state.q, k);
    let pa = model.link_rest_a[k];
    let pb = model.link_rest_b[k];
    ([pa[0] + ua[0], pa[1] + ua[1], pa[2] + ua[2]], [pb[0] + ub[0], pb[1] + ub[1], pb[2] + ub[2]])
}

/// Force of each link on its B end (N, world; A's end gets the opposite); zero for cut links.
/// `f = −k Δ − c Δ̇` with Δ the displacement of the B end relative to the A end.
pub fn link_forces(model: &MeatModel, state: &MeatState) -> Vec<[f64; 3]> {
    let (k, c) = (model.params.link_stiffness, model.params.link_damping);
    (0..model.n_links())
        .map(|l| {
            if !state.intact.get(l).copied().unwrap_or(false) {
                return [0.0; 3];
            }
            let (ua, ub) = link_end_displacements(model, &state.q, l);
            let (va, vb) = link_end_displacements(model, &state.v, l);
            [0, 1, 2].map(|i| -k * (ub[i] - ua[i]) - c * (vb[i] - va[i]))
        })
        .collect()
}

/// Midpoint of each link's two ends (m, world): the vision primitive of §II-D.
///
/// One product of the stacked modal coordinates with a constant midpoint map (`MeatModel`'s
/// `midpoint_cols`, ½ of the link rows, transposed) in single precision with f64 accumulation
/// (`kernels::scatter_f32`). The rounding is ≈ 10⁻⁷ of the displacements (nanometres; tested
/// against [`link_end_positions`]), far below any camera's resolution.
pub fn link_midpoints(model: &MeatModel, state: &MeatState) -> Vec<[f64; 3]> {
    let mut y = model.midpoint_rest.clone();
    kernels::scatter_f32(&model.midpoint_cols, &kernels::to_f32(&state.q), &mut y);
    y.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect()
}

/// [`mean_opening`] as one dot product: the opening is linear in q, `o · q` with
/// `o = (1/n) Σ_l (−R_A,y,l ; R_B,y,l)` over the links it averages, a row cached in `ws` for the
/// current intact flags (rebuilt when they change).
pub fn mean_opening_fast(model: &MeatModel, state: &MeatState, ws: &mut MeatWorkspace) -> f64 {
    if ws.opening_for.as_deref() != Some(&state.intact[..]) {
        let (na, nb) = (model.n_a, model.n_b);
        let any = state.intact.iter().any(|&b| b);
        let links: Vec<usize> =
            (0..model.n_links()).filter(|&l| !any || state.intact.get(l).copied().unwrap_or(false)).collect();
        let row = &mut ws.opening_row;
        row.clear();
        row.resize(na + nb, 0.0);
        let w = if links.is_empty() { 0.0 } else { 1.0 / links.len() as f64 };
        for &l in &links {
            let ra = &model.link_rows_a[(3 * l + 1) * na..(3 * l + 2) * na];
            let rb = &model.link_rows_b[(3 * l + 1) * nb..(3 * l + 2) * nb];
            row[..na].iter_mut().zip(ra).for_each(|(o, r)| *o -= w * r);
            row[na..].iter_mut().zip(rb).for_each(|(o, r)| *o += w * r);
        }
        ws.opening_for = Some(state.intact.clone());
    }
    kernels::dot(&ws.opening_row, &state.q)
}

/// Mean layer opening (m): mean over intact links of Δ_y (the links lie along y at rest, so this
/// is the widening of the layer); over all links when none is intact.
pub fn mean_opening(model: &MeatModel, state: &MeatState) -> f64 {
    let mut s = 0.0;
    let mut n = 0usize;
    let any = state.intact.iter().any(|&b| b);
    for l in 0..model.n_links() {
        if any && !state.intact.get(l).copied().unwrap_or(false) {
            continue;
        }
        let (ua, ub) = link_end_displacements(model, &state.q, l);
        s += ub[1] - ua[1];
        n += 1;
    }
    if n == 0 {
        0.0
    } else {
        s / n as f64
    }
}

/// One velocity-Verlet (kick-drift-kick) step of length `h` (s) with a constant grasp wrench.
/// Second order and symplectic without damping and friction; velocity-dependent forces use the
/// half-step velocity (explicit). A helper for tests; the plant may use its own integrator.
pub fn integrate_verlet(
    model: &MeatModel,
    state: &mut MeatState,
    grasp_wrench: &[f64; 6],
    h: f64,
    ws: &mut MeatWorkspace,
) {
    let mut tmp = ws.state_tmp.take().unwrap_or_else(|| state.clone());
    {
        let a = modal_accelerations(model, state, grasp_wrench, ws);
        for i in 0..state.q.len() {
            state.v[i] += 0.5 * h * a[i];
            state.q[i] += h * state.v[i];
        }
    }
    tmp.q.clone_from(&state.q);
    tmp.v.clone_from(&state.v);
    tmp.intact.clone_from(&state.intact);
    let a = modal_accelerations(model, &tmp, grasp_wrench, ws);
    for i in 0..state.q.len() {
        state.v[i] += 0.5 * h * a[i];
    }
    ws.state_tmp = Some(tmp);
}
