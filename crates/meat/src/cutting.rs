//! Knife cutting of the aponeurosis links (paper §II-C, eqs. 3–6).
//!
//! Default, [`CutTest::Swept`]: a link is cut when some point of the knife tip's segment over the
//! step, `p(s) = p_prev + s (p_now − p_prev)`, s ∈ [0, 1], lies within `d` (m) of the link's
//! segment in the xy plane *and* is at or below the link, `z(s) ≤ min(z₁, z₂)` (eq. 3). The set of
//! s within `d` is an interval (the distance to a convex set is convex along a line) and z(s) is
//! linear, so the test checks the interval's deepest end. It depends on the knife path only, not on
//! how the path is sampled: no link is skipped at any step size. Links are taken at their
//! positions in `state` (the meat moves little against the knife over one step).
//!
//! Option, [`CutTest::Instantaneous`]: the paper's test at `p_now` only: eq. (3); eqs. (4)-(5),
//! the link's xy bounding box, grown by `d` on each side (as printed, a link along y has a box of
//! zero width in x and could never be cut); and eq. (6) read as a distance: as printed,
//! `(y₂ − y₁)(x₂ − x_c) − (y₂ − y_k)(x₂ − x₁) < d` is an unnormalized cross product (units m²,
//! not comparable to a distance) with a typo y_k → y_c; we divide it by the link's xy length and
//! compare its absolute value with `d`.

use crate::dynamics::link_end_coordinate;
use crate::model::MeatModel;
use crate::state::MeatState;

/// Which cut test.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CutTest {
    /// Swept knife-tip segment over the step (default).
    #[default]
    Swept,
    /// The paper's instantaneous test, eqs. (3)-(6), corrected as documented above.
    Instantaneous,
}

/// Cutting parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CutParams {
    /// Tolerance d (m).
    pub tolerance: f64,
    /// Test.
    pub test: CutTest,
}

impl Default for CutParams {
    fn default() -> Self {
        Self { tolerance: 2e-3, test: CutTest::Swept }
    }
}

type P2 = [f64; 2];

fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}
fn dot(a: P2, b: P2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Distance from point `p` to segment `a b` (xy).
pub fn point_segment_distance(p: P2, a: P2, b: P2) -> f64 {
    let ab = sub(b, a);
    let l2 = dot(ab, ab);
    let t = if l2 > 0.0 { (dot(sub(p, a), ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
    let c = [a[0] + t * ab[0] - p[0], a[1] + t * ab[1] - p[1]];
    dot(c, c).sqrt()
}

fn lerp(a: P2, b: P2, s: f64) -> P2 {
    [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]
}

/// Swept test for one link: knife from `k0` to `k1` (x, y, z), link ends `a`, `b` (x, y, z).
pub fn swept_cuts(k0: [f64; 3], k1: [f64; 3], a: [f64; 3], b: [f64; 3], d: f64) -> bool {
    let z_link = a[2].min(b[2]);
    // eq. (3) cannot hold anywhere on the segment
    if k0[2].min(k1[2]) > z_link {
        return false;
    }
    let (p0, p1, a2, b2) = ([k0[0], k0[1]], [k1[0], k1[1]], [a[0], a[1]], [b[0], b[1]]);
    let dist = |s: f64| point_segment_distance(lerp(p0, p1, s), a2, b2);
    // minimize the convex dist(s) on [0, 1] by golden-section search, then refine exactly at
    // crossings (segment–segment intersection) which the search approaches only to tolerance.
    let s_star = closest_parameter(p0, p1, a2, b2, &dist);
    if dist(s_star) > d {
        return false;
    }
    let z = |s: f64| k0[2] + s * (k1[2] - k0[2]);
    if z(s_star) <= z_link {
        return true;
    }
    // deepest end of {s : dist(s) ≤ d}, on the side where z decreases
    let (mut inside, mut outside) = if k1[2] < k0[2] { (s_star, 1.0) } else { (s_star, 0.0) };
    // z is monotone along the path: if even its deepest end is above the link, so is every
    // point of the interval (saves the bisection whenever the knife does not descend enough)
    if z(outside) > z_link {
        return false;
    }
    if dist(outside) <= d {
        return true;
    }
    for _ in 0..60 {
        let mid = 0.5 * (inside + outside);
        if dist(mid) <= d {
            inside = mid;
        } else {
            outside = mid;
        }
    }
    z(inside) <= z_link
}

/// Parameter s ∈ [0, 1] of the knife segment point closest to the link segment.
fn closest_parameter(p0: P2, p1: P2, a: P2, b: P2, dist: &dyn Fn(f64) -> f64) -> f64 {
    // proper intersection of the two segments: distance 0 at the crossing
    let r = sub(p1, p0);
    let s_ab = sub(b, a);
    let den = r[0] * s_ab[1] - r[1] * s_ab[0];
    if den.abs() > 1e-18 {
        let ap = sub(a, p0);
        let s = (ap[0] * s_ab[1] - ap[1] * s_ab[0]) / den;
        let t = (ap[0] * r[1] - ap[1] * r[0]) / den;
        if (0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t) {
            return s;
        }
    }
    // otherwise the minimum is at a segment end or at a foot of perpendicular from a link end
    let l2 = dot(r, r);
    let foot = |e: P2| if l2 > 0.0 { (dot(sub(e, p0), r) / l2).clamp(0.0, 1.0) } else { 0.0 };
    [0.0, 1.0, foot(a), foot(b)]
        .into_iter()
        .fold((f64::INFINITY, 0.0), |(bd, bs), s| {
            let v = dist(s);
            if v < bd {
                (v, s)
            } else {
                (bd, bs)
            }
        })
        .1
}

/// The paper's instantaneous test at knife position `k`, eqs. (3)-(6) as documented.
pub fn instantaneous_cuts(k: [f64; 3], a: [f64; 3], b: [f64; 3], d: f64) -> bool {
    // eq. (3)
    if k[2] > a[2].min(b[2]) {
        return false;
    }
    // eqs. (4), (5), box grown by d
    if k[0] < a[0].min(b[0]) - d || k[0] > a[0].max(b[0]) + d || k[1] < a[1].min(b[1]) - d || k[1] > a[1].max(b[1]) + d
    {
        return false;
    }
    // eq. (6), y_k → y_c, normalized: distance from the knife to the link's line
    let cross = (b[1] - a[1]) * (b[0] - k[0]) - (b[1] - k[1]) * (b[0] - a[0]);
    let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
    if len == 0.0 {
        return ((k[0] - a[0]).powi(2) + (k[1] - a[1]).powi(2)).sqrt() < d;
    }
    (cross / len).abs() < d
}

/// Precomputed broad phase of [`cut`] (built with the model).
///
/// Each link end's displacement component c is bounded by Cauchy–Schwarz per mode group,
/// `|u_c| ≤ ‖R_c,rigid‖ |q_rigid| + min(‖R_c,el‖ |q_el|, ‖R_c,el / ω‖ ‖ω q_el‖)` (A has no rigid
/// modes). The energy norm `‖ω q‖` (² = twice the modal strain energy) against the static
/// flexibility `‖R/ω‖` is tight for the quasi-static, low-mode response of the pull; the plain
/// norm is the better one for white modal noise (the seeded bench state); both are valid, so the
/// smaller is taken. B's rigid in-plane modes are split off because B slides and yaws by
/// centimetres while they have no z component, so the depth bound stays tight. The links are
/// also sorted by rest x, so one binary search finds those whose column can reach the knife's
/// swept x-range: a step costs O(log n + candidates), and the exact (modal) end positions are
/// computed for the few candidates only. Conservative bounds: the cut set is exactly that of
/// testing every link (a test checks it).
#[derive(Clone, Debug, Default)]
pub(crate) struct BroadPhase {
    /// Links sorted by the lower rest x of their two ends (ties by index).
    order: Vec<usize>,
    /// That lower rest x, in `order` (m).
    x_lo: Vec<f64>,
    /// Largest rest x-extent of a link (m).
    x_extent: f64,
    /// Lower rest z of each link's two ends, in `order` (m).
    z_lo: Vec<f64>,
    /// Per link and component c (x, y, z), row norms: `[c]` A plain, `[3 + c]` A over ω,
    /// `[6 + c]` B rigid, `[9 + c]` B elastic plain, `[12 + c]` B elastic over ω.
    norms: Vec<[f64; 15]>,
    /// Largest x norm over the links of each of the five groups.
    x_norm_max: [f64; 5],
    /// Largest z norm over the links of each of the five groups.
    z_norm_max: [f64; 5],
    /// ω of A's modes (rad/s).
    omega_a: Vec<f64>,
    /// Ones, one per mode of A.
    ones_a: Vec<f64>,
    /// Per mode of B: ω for elastic modes, 0 for rigid ones.
    omega_b_el: Vec<f64>,
    /// Per mode of B: 1 for elastic modes, 0 for rigid ones.
    mask_b_el: Vec<f64>,
    /// Indices into q_B of B's rigid modes (and of any mode without a positive ω).
    rigid_b: Vec<usize>,
}

/// `(Σ (m_i x_i)², Σ (w_i x_i)²)` in one pass, four partial sums each (vectorizes; fixed order).
fn weighted_sq2(m: &[f64], w: &[f64], x: &[f64]) -> (f64, f64) {
    let n = m.len().min(w.len()).min(x.len());
    let (m, w, x) = (&m[..n], &w[..n], &x[..n]);
    let mut p = [0.0; 4];
    let mut e = [0.0; 4];
    for ((mc, wc), xc) in m.chunks_exact(4).zip(w.chunks_exact(4)).zip(x.chunks_exact(4)) {
        for l in 0..4 {
            let (t, u) = (mc[l] * xc[l], wc[l] * xc[l]);
            p[l] += t * t;
            e[l] += u * u;
        }
    }
    let (mut tp, mut te) = (0.0, 0.0);
    for j in n - n % 4..n {
        let (t, u) = (m[j] * x[j], w[j] * x[j]);
        tp += t * t;
        te += u * u;
    }
    (((p[0] + p[2]) + (p[1] + p[3])) + tp, ((e[0] + e[2]) + (e[1] + e[3])) + te)
}

impl BroadPhase {
    /// From the model's link rows and rest positions, `rigid[i]` (mode i of B is rigid) and the
    /// stacked `omega` (rad/s).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        n_a: usize,
        n_b: usize,
        rows_a: &[f64],
        rows_b: &[f64],
        rest_a: &[[f64; 3]],
        rest_b: &[[f64; 3]],
        rigid: &[bool],
        omega: &[f64],
    ) -> Self {
        let w = |i: usize| omega.get(i).copied().unwrap_or(0.0);
        // a mode of B without a positive ω cannot be energy-weighted: bound it with the rigid
        // ones. A is clamped, all elastic; a non-positive ω there gives an infinite energy
        // bound, so the plain one is used (min), never a skipped link.
        let is_rigid = |i: usize| rigid.get(i).copied().unwrap_or(false) || !(w(n_a + i) > 0.0);
        let rigid_b: Vec<usize> = (0..n_b).filter(|&i| is_rigid(i)).collect();
        let omega_a: Vec<f64> = (0..n_a).map(w).collect();
        let ones_a = vec![1.0; n_a];
        let omega_b_el: Vec<f64> = (0..n_b).map(|i| if is_rigid(i) { 0.0 } else { w(n_a + i) }).collect();
        let mask_b_el: Vec<f64> = (0..n_b).map(|i| if is_rigid(i) { 0.0 } else { 1.0 }).collect();
        let n_links = rest_a.len().min(rest_b.len());
        let sq = |x: f64| x * x;
        let mut norms = Vec::with_capacity(n_links);
        for l in 0..n_links {
            let mut nl = [0.0; 15];
            for c in 0..3 {
                let ra = rows_a.get((3 * l + c) * n_a..(3 * l + c + 1) * n_a).unwrap_or(&[]);
                let rb = rows_b.get((3 * l + c) * n_b..(3 * l + c + 1) * n_b).unwrap_or(&[]);
                nl[c] = ra.iter().map(|v| v * v).sum::<f64>().sqrt();
                nl[3 + c] = ra.iter().enumerate().map(|(i, v)| sq(v / w(i))).sum::<f64>().sqrt();
                for (i, v) in rb.iter().enumerate() {
                    if is_rigid(i) {
                        nl[6 + c] += v * v;
                    } else {
                        nl[9 + c] += v * v;
                        nl[12 + c] += sq(v / w(n_a + i));
                    }
                }
                for k in [6, 9, 12] {
                    nl[k + c] = nl[k + c].sqrt();
                }
            }
            norms.push(nl);
        }
        let lo = |l: usize| rest_a[l][0].min(rest_b[l][0]);
        let mut order: Vec<usize> = (0..n_links).collect();
        order.sort_by(|&i, &j| lo(i).total_cmp(&lo(j)).then(i.cmp(&j)));
        let x_lo = order.iter().map(|&l| lo(l)).collect();
        let x_extent = (0..n_links).map(|l| (rest_a[l][0] - rest_b[l][0]).abs()).fold(0.0, f64::max);
        let z_lo = order.iter().map(|&l| rest_a[l][2].min(rest_b[l][2])).collect();
        let x_norm_max = [0, 3, 6, 9, 12].map(|k| norms.iter().map(|nl| nl[k]).fold(0.0, f64::max));
        let z_norm_max = [2, 5, 8, 11, 14].map(|k| norms.iter().map(|nl| nl[k]).fold(0.0, f64::max));
        Self {
            order,
            x_lo,
            x_extent,
            z_lo,
            norms,
            x_norm_max,
            z_norm_max,
            omega_a,
            ones_a,
            omega_b_el,
            mask_b_el,
            rigid_b,
        }
    }
}

/// Relative safety margin on the displacement bounds (they are computed in floating point).
const BOUND_MARGIN: f64 = 1.0 + 1e-9;

/// Cuts every intact link the knife tip cuts over the step from `knife_prev` to `knife_now`
/// (m, world); returns how many were cut now. Deterministic: each link's test depends only on the
/// state and the knife path, never on the others' outcome, so the cut set does not depend on the
/// visiting order (the broad phase visits the links by rest x).
pub fn cut(
    model: &MeatModel,
    state: &mut MeatState,
    knife_prev: [f64; 3],
    knife_now: [f64; 3],
    params: &CutParams,
) -> usize {
    let d = params.tolerance;
    let na = model.n_a;
    let bp = &model.broad;
    // group magnitudes: A plain and energy norm, B rigid, B elastic plain and energy norm
    let (qa, qb) = state.q.split_at(na.min(state.q.len()));
    let (a_p, a_e) = weighted_sq2(&bp.ones_a, &bp.omega_a, qa);
    let (b_p, b_e) = weighted_sq2(&bp.mask_b_el, &bp.omega_b_el, qb);
    let (a_p, a_e, b_p, b_e) = (a_p.sqrt(), a_e.sqrt(), b_p.sqrt(), b_e.sqrt());
    let b_r = bp.rigid_b.iter().map(|&i| qb.get(i).map_or(0.0, |v| v * v)).sum::<f64>().sqrt();
    let (k0, k1) = match params.test {
        CutTest::Swept => (knife_prev, knife_now),
        CutTest::Instantaneous => (knife_now, knife_now),
    };
    let kmin = [k0[0].min(k1[0]) - d, k0[1].min(k1[1]) - d, k0[2].min(k1[2])];
    let kmax = [k0[0].max(k1[0]) + d, k0[1].max(k1[1]) + d];
    // largest x and z displacement bounds over all links (A end or B end)
    let group_bounds = |m: &[f64; 5]| {
        let a = (m[0] * a_p).min(m[1] * a_e);
        let b = m[2] * b_r + (m[3] * b_p).min(m[4] * b_e);
        BOUND_MARGIN * a.max(b)
    };
    let (bx, bz) = (group_bounds(&bp.x_norm_max), group_bounds(&bp.z_norm_max));
    // links whose rest x-interval, grown by bx, meets the knife's swept x-range ± d
    let first = bp.x_lo.partition_point(|&x| x < kmin[0] - bx - bp.x_extent);
    let last = bp.x_lo.partition_point(|&x| x <= kmax[0] + bx).max(first);
    let mut n_cut = 0;
    let window = bp.order.get(first..last).unwrap_or(&[]).iter().zip(bp.z_lo.get(first..last).unwrap_or(&[]));
    for (&l, &z_lo) in window {
        // eq. (3) cannot hold even with the largest z bound (one contiguous compare per link)
        if kmin[2] > z_lo + bz {
            continue;
        }
        if !state.intact.get(l).copied().unwrap_or(false) {
            continue;
        }
        // per-link, per-component bounds on rest positions
        let nl = &bp.norms[l];
        let ba = [0, 1, 2].map(|c| BOUND_MARGIN * (nl[c] * a_p).min(nl[3 + c] * a_e));
        let bb = [0, 1, 2].map(|c| BOUND_MARGIN * (nl[6 + c] * b_r + (nl[9 + c] * b_p).min(nl[12 + c] * b_e)));
        let (ra, rb) = (model.link_rest_a[l], model.link_rest_b[l]);
        if kmin[2] > (ra[2] + ba[2]).min(rb[2] + bb[2]) {
            continue;
        }
        let lo = [(ra[0] - ba[0]).min(rb[0] - bb[0]), (ra[1] - ba[1]).min(rb[1] - bb[1])];
        let hi = [(ra[0] + ba[0]).max(rb[0] + bb[0]), (ra[1] + ba[1]).max(rb[1] + bb[1])];
        if kmax[0] < lo[0] || kmin[0] > hi[0] || kmax[1] < lo[1] || kmin[1] > hi[1] {
            continue;
        }
        // exact depth first (two of the six modal rows): both tests start with eq. (3),
        // `min(z_k) > min(z_A, z_B)` → no cut, on the same bits as the full positions
        let (za, zb) = link_end_coordinate(model, state, l, 2);
        if kmin[2] > za.min(zb) {
            continue;
        }
        // the rest of the positions (same arithmetic as `link_end_positions`)
        let (xa, xb) = link_end_coordinate(model, state, l, 0);
        let (ya, yb) = link_end_coordinate(model, state, l, 1);
        let (a, b) = ([xa, ya, za], [xb, yb, zb]);
        let hit = match params.test {
            CutTest::Swept => swept_cuts(k0, k1, a, b, d),
            CutTest::Instantaneous => instantaneous_cuts(k1, a, b, d),
        };
        if hit {
            state.intact[l] = false;
            n_cut += 1;
        }
    }
    n_cut
}
