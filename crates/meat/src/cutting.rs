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

use crate::dynamics::link_end_positions;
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
    if dist(outside) <= d {
        return z(outside) <= z_link;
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
    let mut cands = vec![0.0, 1.0];
    let l2 = dot(r, r);
    if l2 > 0.0 {
        for e in [a, b] {
            cands.push((dot(sub(e, p0), r) / l2).clamp(0.0, 1.0));
        }
    }
    cands.into_iter().fold((f64::INFINITY, 0.0), |(bd, bs), s| {
        let v = dist(s);
        if v < bd {
            (v, s)
        } else {
            (bd, bs)
        }
    }).1
}

/// The paper's instantaneous test at knife position `k`, eqs. (3)-(6) as documented.
pub fn instantaneous_cuts(k: [f64; 3], a: [f64; 3], b: [f64; 3], d: f64) -> bool {
    // eq. (3)
    if k[2] > a[2].min(b[2]) {
        return false;
    }
    // eqs. (4), (5), box grown by d
    if k[0] < a[0].min(b[0]) - d || k[0] > a[0].max(b[0]) + d || k[1] < a[1].min(b[1]) - d || k[1] > a[1].max(b[1]) + d {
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

/// Cuts every intact link the knife tip cuts over the step from `knife_prev` to `knife_now`
/// (m, world); returns how many were cut now. Deterministic: links are visited in order.
pub fn cut(model: &MeatModel, state: &mut MeatState, knife_prev: [f64; 3], knife_now: [f64; 3], params: &CutParams) -> usize {
    let d = params.tolerance;
    let na = model.n_a;
    let qa = state.q[..na].iter().map(|x| x * x).sum::<f64>().sqrt();
    let qb = state.q[na..].iter().map(|x| x * x).sum::<f64>().sqrt();
    let (k0, k1) = match params.test {
        CutTest::Swept => (knife_prev, knife_now),
        CutTest::Instantaneous => (knife_now, knife_now),
    };
    let kmin = [k0[0].min(k1[0]) - d, k0[1].min(k1[1]) - d, k0[2].min(k1[2])];
    let kmax = [k0[0].max(k1[0]) + d, k0[1].max(k1[1]) + d];
    let mut n_cut = 0;
    for l in 0..model.n_links() {
        if !state.intact.get(l).copied().unwrap_or(false) {
            continue;
        }
        // broad phase on rest positions grown by a bound of the end displacements
        let (ra, rb) = (model.link_rest_a[l], model.link_rest_b[l]);
        let (ba, bb) = (model.link_norm_a[l] * qa, model.link_norm_b[l] * qb);
        if kmin[2] > (ra[2] + ba).min(rb[2] + bb) {
            continue;
        }
        let lo = [(ra[0] - ba).min(rb[0] - bb), (ra[1] - ba).min(rb[1] - bb)];
        let hi = [(ra[0] + ba).max(rb[0] + bb), (ra[1] + ba).max(rb[1] + bb)];
        if kmax[0] < lo[0] || kmin[0] > hi[0] || kmax[1] < lo[1] || kmin[1] > hi[1] {
            continue;
        }
        let (a, b) = link_end_positions(model, state, l);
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
