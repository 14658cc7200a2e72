//! Vision processing (§II-D): from the intact aponeurosis links' midpoints, the surface y(x, z) by
//! Delaunay-based linear interpolation (as Matlab's `TriScatteredInterp`; the triangulation is `spade`'s),
//! the guide line at the maximum intact height (per column, the top intact layer), its least-squares
//! quadratic fit (eq. 7), and the camera: sampled every `vision_period`, held in between.

use crate::trajectory::Quadratic;
use serde::{Deserialize, Serialize};
use spade::handles::{FaceHandle, FixedFaceHandle, InnerTag};
use spade::{
    DelaunayTriangulation, FloatTriangulation, HasPosition, Point2, PositionInTriangulation,
    Triangulation,
};

/// One link as the plant publishes it: midpoint (world, m) and whether it is intact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinkObservation {
    pub p: [f64; 3],
    pub intact: bool,
}

/// Why no guide line came out of a camera sample.
#[derive(Clone, Debug, PartialEq)]
pub enum VisionError {
    /// No intact link with a plausible midpoint.
    NoIntactLinks,
    /// Fewer than three columns with an intact link: a quadratic cannot be fitted.
    TooFewColumns(usize),
    /// The fit is ill-conditioned or gives an implausible curve (non-finite, or steeper than
    /// [`MAX_GUIDE_SLOPE`] over the block).
    BadFit(String),
}

impl std::fmt::Display for VisionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            VisionError::NoIntactLinks => write!(f, "no intact link with a plausible midpoint"),
            VisionError::TooFewColumns(n) => write!(
                f,
                "only {n} column(s) with an intact link; a quadratic needs 3"
            ),
            VisionError::BadFit(m) => write!(f, "guide line cannot be fitted: {m}"),
        }
    }
}

/// Steepest guide line accepted (|dy/dx|, i.e. 45°); the cell's is at most 0.22 (12.6°).
pub const MAX_GUIDE_SLOPE: f64 = 1.0;
/// Midpoints farther than this from the world origin (m) are treated as sensor garbage and ignored.
pub const PLAUSIBLE_RADIUS: f64 = 5.0;
/// Guide-line samples per segment between neighbouring columns' top links.
pub const SAMPLES_PER_SEGMENT: usize = 4;
/// Links per column, from the top intact one down, that the guide line's interpolation triangulates
/// first (see [`guide_heights`]); the guide points lie among the top two.
const NEAR_LAYERS: usize = 2;

#[derive(Clone, Copy, Debug)]
struct Vertex {
    position: Point2<f64>,
    y: f64,
}

impl HasPosition for Vertex {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.position
    }
}

/// The surface y(x, z) interpolated linearly over a Delaunay triangulation of scattered (x, z) points.
pub struct Surface {
    tri: DelaunayTriangulation<Vertex>,
}

impl Surface {
    /// Triangulates points [x, y, z]; non-finite or implausible ones are skipped (returns how many).
    pub fn new(points: impl IntoIterator<Item = [f64; 3]>) -> (Self, usize) {
        let points = points.into_iter();
        // Room for n vertices, ≤ 3n edges and ≤ 2n faces up front: the same insertions without the
        // regrowth of spade's arrays.
        let n = points.size_hint().0;
        let mut tri = DelaunayTriangulation::<Vertex>::with_capacity(n, 3 * n, 2 * n);
        let mut skipped = 0;
        for [x, y, z] in points {
            let ok = [x, y, z].iter().all(|c| c.is_finite())
                && (x * x + y * y + z * z).sqrt() < PLAUSIBLE_RADIUS;
            if !ok
                || tri
                    .insert(Vertex {
                        position: Point2::new(x, z),
                        y,
                    })
                    .is_err()
            {
                skipped += 1;
            }
        }
        (Self { tri }, skipped)
    }

    pub fn num_points(&self) -> usize {
        self.tri.num_vertices()
    }

    /// y at (x, z), or None outside the convex hull of the points.
    pub fn y_at(&self, x: f64, z: f64) -> Option<f64> {
        if !(x.is_finite() && z.is_finite()) {
            return None;
        }
        self.tri
            .barycentric()
            .interpolate(|v| v.data().y, Point2::new(x, z))
    }

    /// y at (x, z) as [`Surface::y_at`] on the Delaunay triangulation of `all` gives it (`outside` off
    /// its hull), where `all` holds this surface's points and more: Some only when that follows from
    /// this surface's triangulation alone. That is when (x, z)
    /// - is one of its vertices and no other point of `all` sits there;
    /// - lies strictly inside one of its triangles, or exactly on an edge of one, whose circumcircle
    ///   has every other point of `all` strictly outside (see [`circle_is_clear`]). Such a triangle is
    ///   Delaunay for `all` too and, with no fourth point on its circle, in every Delaunay
    ///   triangulation of `all`, so the full one interpolates (x, z) on the same triangle or edge;
    /// - lies on, or strictly beyond, one of its hull edges that is an edge of the hull of `all` too
    ///   (see [`hull_edge_is_clear`]): then the full triangulation has (x, z) on that edge, or off its
    ///   hull. (The guide points between two top links on the hull lie on it, or round to just off.)
    ///
    /// The weights are spade's; only their rounding may differ (the order of the vertices).
    /// `clear` lists the triangles already shown to pass [`circle_is_clear`] (neighbouring guide points
    /// often share one).
    fn y_at_as_in(
        &self,
        x: f64,
        z: f64,
        outside: f64,
        all: &[[f64; 3]],
        clear: &mut Vec<FixedFaceHandle<InnerTag>>,
    ) -> Option<f64> {
        let mut is_clear = |face: &FaceHandle<InnerTag, Vertex, (), (), ()>| {
            let known = clear.contains(&face.fix());
            known
                || (circle_is_clear(face, all) && {
                    clear.push(face.fix());
                    true
                })
        };
        if !(x.is_finite() && z.is_finite()) {
            return None;
        }
        let q = Point2::new(x, z);
        // The sums spade's `interpolate` forms.
        match self.tri.locate(q) {
            PositionInTriangulation::OnVertex(v) => {
                let v = self.tri.vertex(v);
                let here = all.iter().filter(|p| at(p, v.position())).count();
                (here == 1).then(|| 0.0 + v.data().y * 1.0)
            }
            PositionInTriangulation::OnEdge(e) => {
                let edge = self.tri.directed_edge(e);
                // An edge of a clear triangle, or a hull edge that is one of the full hull too.
                let shown = match (edge.face().as_inner(), edge.rev().face().as_inner()) {
                    (Some(f), Some(g)) => is_clear(&f) || is_clear(&g),
                    (Some(_), None) => hull_edge_is_clear(edge.rev().positions(), all),
                    (None, Some(_)) => hull_edge_is_clear(edge.positions(), all),
                    (None, None) => false,
                };
                if !shown {
                    return None;
                }
                let [v0, v1] = edge.vertices();
                let w1 = edge.project_point(q).relative_position();
                Some(0.0 + v0.data().y * (1.0 - w1) + v1.data().y * w1)
            }
            PositionInTriangulation::OnFace(f) => {
                let face = self.tri.face(f);
                if !is_clear(&face) {
                    return None;
                }
                let [va, vb, vc] = face.vertices();
                let [wa, wb, wc] = face.barycentric_interpolation(q);
                Some(0.0 + va.data().y * wa + vb.data().y * wb + vc.data().y * wc)
            }
            PositionInTriangulation::OutsideOfConvexHull(e) => {
                // Strictly beyond a hull edge (spade's has the point on its left) that is one of the
                // full hull too.
                let [from, to] = self.tri.directed_edge(e).positions();
                let beyond = robust::orient2d(coord(from), coord(to), coord(q)) > 0.0;
                (beyond && hull_edge_is_clear([from, to], all)).then_some(outside)
            }
            PositionInTriangulation::NoTriangulation => None,
        }
    }
}

fn coord(p: Point2<f64>) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

/// Whether `p` ([x, y, z]) sits at the position (x, z) `v`.
fn at(p: &[f64; 3], v: Point2<f64>) -> bool {
    p[0] == v.x && p[2] == v.y
}

/// Whether the hull edge from → to of a subset of `all` (the outside on its left) is an edge of the
/// hull of `all` too, and so of every triangulation of it: each other point of `all` lies strictly to
/// its right, or on its line beyond the segment, and its ends are present once each. Sides are decided
/// exactly; on the line, a point within 1e-9 of the segment's length of it counts as on it.
fn hull_edge_is_clear([from, to]: [Point2<f64>; 2], all: &[[f64; 3]]) -> bool {
    let (dx, dz) = (to.x - from.x, to.y - from.y);
    let mut ends = 0;
    for p in all {
        let p2 = Point2::new(p[0], p[2]);
        if at(p, from) || at(p, to) {
            ends += 1;
            continue;
        }
        let side = robust::orient2d(coord(from), coord(to), coord(p2));
        if side > 0.0 {
            return false;
        }
        if side == 0.0 {
            let along = ((p2.x - from.x) * dx + (p2.y - from.y) * dz) / (dx * dx + dz * dz);
            if along > -1e-9 && along < 1.0 + 1e-9 {
                return false;
            }
        }
    }
    ends == 2
}

/// Whether every point of `all` other than the triangle's three vertices (each present once) lies
/// strictly outside its circumcircle, decided exactly by the predicate spade itself uses.
fn circle_is_clear(face: &FaceHandle<InnerTag, Vertex, (), (), ()>, all: &[[f64; 3]]) -> bool {
    let [a, b, c] = face.positions();
    // > 0 when a, b, c run counterclockwise, which the sign of incircle assumes.
    let turn = robust::orient2d(coord(a), coord(b), coord(c));
    // The float circumcircle screens out the points far from the rim. Its centre is off by about
    // 1e-16·(r/longest edge) relative to r, so while r ≤ 1e6·longest a point more than 1e-6 r² beyond
    // the rim (in squared distance) is outside for certain. The hull's slivers (three nearly collinear
    // top links) have r of tens of metres, r/longest ≈ 1e3.
    let (centre, r2) = face.circumcircle();
    let longest = [a.distance_2(b), b.distance_2(c), c.distance_2(a)]
        .into_iter()
        .fold(0.0, f64::max);
    if turn == 0.0 || !(r2 <= 1e12 * longest) {
        return false;
    }
    let mut vertices = 0;
    for p in all {
        let p2 = Point2::new(p[0], p[2]);
        if p2.distance_2(centre) > r2 * (1.0 + 1e-6) {
            continue;
        }
        // Near the rim or inside; the vertices themselves are on the rim, so they are counted here
        // (were one screened out by rounding, the count below would only reject the triangle).
        if at(p, a) || at(p, b) || at(p, c) {
            vertices += 1;
        } else if robust::incircle(coord(a), coord(b), coord(c), coord(p2)) * turn >= 0.0 {
            // Inside or on the circle.
            return false;
        }
    }
    vertices == 3
}

/// y at each guide point (x, z) on the Delaunay interpolant of the intact midpoints `all`
/// (`outside`, the third member, where (x, z) is off their hull).
///
/// Triangulating all of them (up to 130) is most of a camera sample, yet the guide points lie in the
/// top layers. So [`near_heights`] tries the top links alone first; where it cannot settle every
/// point, all of them are taken from the full triangulation, as before.
fn guide_heights(
    links: &[LinkObservation],
    layers: usize,
    all: &[[f64; 3]],
    guide: &[(f64, f64, f64)],
) -> Vec<f64> {
    near_heights(links, layers, all, guide).unwrap_or_else(|| full_heights(all, guide))
}

/// [`guide_heights`] from the triangulation of all the points.
fn full_heights(all: &[[f64; 3]], guide: &[(f64, f64, f64)]) -> Vec<f64> {
    let (surface, _) = Surface::new(all.iter().copied());
    guide
        .iter()
        .map(|&(x, z, outside)| surface.y_at(x, z).unwrap_or(outside))
        .collect()
}

/// [`guide_heights`] from the triangulation of the top [`NEAR_LAYERS`] links of each column, when
/// [`Surface::y_at_as_in`] shows for every guide point that the full triangulation gives it on the same
/// triangle or edge (to rounding). None if one cannot be shown (the nearly undeformed grid is nearly
/// cocircular, its slivers' circles too large to trust), or if the top links are all the links.
fn near_heights(
    links: &[LinkObservation],
    layers: usize,
    all: &[[f64; 3]],
    guide: &[(f64, f64, f64)],
) -> Option<Vec<f64>> {
    // Per column, the links at or above its NEAR_LAYERS-th highest height, in link order.
    let mut near = Vec::with_capacity(all.len());
    let mut heights = Vec::with_capacity(layers);
    for col in links.chunks(layers.max(1)) {
        heights.clear();
        heights.extend(col.iter().filter(|l| plausible(l)).map(|l| l.p[2]));
        heights.sort_by(|a, b| b.total_cmp(a));
        if let Some(&cut) = heights.get(NEAR_LAYERS - 1).or(heights.last()) {
            near.extend(
                col.iter()
                    .filter(|l| plausible(l) && l.p[2] >= cut)
                    .map(|l| l.p),
            );
        }
    }
    if near.len() == all.len() {
        return None;
    }
    let (local, _) = Surface::new(near.iter().copied());
    let mut clear = Vec::with_capacity(guide.len());
    guide
        .iter()
        .map(|&(x, z, outside)| local.y_at_as_in(x, z, outside, all, &mut clear))
        .collect()
}

/// Per column of `layers` links, the intact link with the greatest height (its midpoint), by x.
fn column_tops(links: &[LinkObservation], layers: usize) -> Vec<[f64; 3]> {
    let mut tops: Vec<[f64; 3]> = links
        .chunks(layers.max(1))
        .filter_map(|col| {
            col.iter()
                .filter(|l| plausible(l))
                .max_by(|a, b| a.p[2].total_cmp(&b.p[2]))
                .map(|l| l.p)
        })
        .collect();
    tops.sort_by(|a, b| a[0].total_cmp(&b[0]));
    tops
}

/// The guide points (x, z) along the polyline through the tops, [`SAMPLES_PER_SEGMENT`] per segment,
/// each with the straight line's y between the two tops. Each segment lies in the convex hull of the
/// points, so the interpolation is defined there; the straight line only guards rounding at the hull.
fn guide_samples(tops: &[[f64; 3]]) -> Vec<(f64, f64, f64)> {
    let mut guide = Vec::with_capacity(tops.len() * SAMPLES_PER_SEGMENT);
    for w in tops.windows(2) {
        let (a, b) = (w[0], w[1]);
        for i in 0..SAMPLES_PER_SEGMENT {
            let u = i as f64 / SAMPLES_PER_SEGMENT as f64;
            let (x, z) = (a[0] + u * (b[0] - a[0]), a[2] + u * (b[2] - a[2]));
            guide.push((x, z, a[1] + u * (b[1] - a[1])));
        }
    }
    guide
}

/// The guide line of one camera sample: points (x, y) along the top intact layer, and their fit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GuideLine {
    pub points: Vec<[f64; 2]>,
    pub curve: Quadratic,
    /// Mean height of the top intact links (m).
    pub z_top: f64,
    pub intact: usize,
}

/// Extracts the guide line from the links (ordered column-major, `layers` per column, top layer first
/// in the nominal grid; the top link is found by height, not by index) and fits eq. (7).
pub fn guide_line(links: &[LinkObservation], layers: usize) -> Result<GuideLine, VisionError> {
    let intact: Vec<[f64; 3]> = links.iter().filter(|l| plausible(l)).map(|l| l.p).collect();
    if intact.is_empty() {
        return Err(VisionError::NoIntactLinks);
    }
    let tops = column_tops(links, layers);
    if tops.len() < 3 {
        return Err(VisionError::TooFewColumns(tops.len()));
    }
    // Sample the surface along the polyline through the tops.
    let guide = guide_samples(&tops);
    let heights = guide_heights(links, layers, &intact, &guide);
    let mut points: Vec<[f64; 2]> = guide.iter().zip(heights).map(|(g, y)| [g.0, y]).collect();
    if let Some(last) = tops.last() {
        points.push([last[0], last[1]]);
    }
    let curve = fit_quadratic(&points)?;
    let (x_lo, x_hi) = (tops[0][0], tops[tops.len() - 1][0]);
    let steepest = curve.slope(x_lo).abs().max(curve.slope(x_hi).abs());
    if !(steepest <= MAX_GUIDE_SLOPE) {
        return Err(VisionError::BadFit(format!(
            "slope {steepest:.3} exceeds {MAX_GUIDE_SLOPE}"
        )));
    }
    let z_top = tops.iter().map(|p| p[2]).sum::<f64>() / tops.len() as f64;
    Ok(GuideLine {
        points,
        curve,
        z_top,
        intact: intact.len(),
    })
}

/// An intact link with a finite midpoint within [`PLAUSIBLE_RADIUS`] of the origin.
fn plausible(l: &LinkObservation) -> bool {
    l.intact && l.p.iter().all(|c| c.is_finite()) && norm(&l.p) < PLAUSIBLE_RADIUS
}

fn norm(p: &[f64; 3]) -> f64 {
    (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()
}

/// Least-squares fit of y = a₂x² + a₁x + a₀ (eq. 7). The abscissae are centred and scaled before the
/// normal equations are solved, so the 3×3 system stays well conditioned.
pub fn fit_quadratic(points: &[[f64; 2]]) -> Result<Quadratic, VisionError> {
    let n = points.len();
    if n < 3 {
        return Err(VisionError::BadFit(format!("{n} points")));
    }
    let mean = points.iter().map(|p| p[0]).sum::<f64>() / n as f64;
    let spread = points
        .iter()
        .map(|p| (p[0] - mean).abs())
        .fold(0.0, f64::max);
    if !(spread > 1e-6) {
        return Err(VisionError::BadFit("all points at the same x".into()));
    }
    let mut ata = nalgebra::Matrix3::<f64>::zeros();
    let mut aty = nalgebra::Vector3::<f64>::zeros();
    for p in points {
        let u = (p[0] - mean) / spread;
        let row = nalgebra::Vector3::new(1.0, u, u * u);
        ata += row * row.transpose();
        aty += row * p[1];
    }
    let b = ata
        .cholesky()
        .map(|c| c.solve(&aty))
        .filter(|b| b.iter().all(|x| x.is_finite()))
        .ok_or_else(|| {
            VisionError::BadFit(
                "the points do not determine a quadratic (fewer than 3 distinct x)".into(),
            )
        })?;
    // y = b0 + b1 u + b2 u², u = (x − m)/s.
    let (m, s) = (mean, spread);
    let a2 = b[2] / (s * s);
    let a1 = b[1] / s - 2.0 * b[2] * m / (s * s);
    let a0 = b[0] - b[1] * m / s + b[2] * m * m / (s * s);
    let q = Quadratic { a0, a1, a2 };
    if !q.is_finite() {
        return Err(VisionError::BadFit("non-finite coefficients".into()));
    }
    Ok(q)
}

/// The camera: samples at t = n·period (n = 0, 1, …), holds the last guide line in between. A sample
/// that yields no guide line keeps the previous one (and says so once per run of failures).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    pub period: f64,
    /// Index of the next sample.
    next: u64,
    /// The latest good guide line and the time of its sample.
    pub held: Option<(f64, GuideLine)>,
    /// Whether the latest sample failed.
    pub failing: bool,
}

/// What a call to [`Camera::update`] did.
#[derive(Clone, Debug, PartialEq)]
pub enum CameraEvent {
    None,
    Sampled,
    /// The sample failed (first failure of a run: `first` is true, so callers log once).
    Failed {
        error: VisionError,
        first: bool,
    },
    Recovered,
}

impl Camera {
    pub fn new(period: f64) -> Self {
        Self {
            period: if period > 0.0 { period } else { 0.04 },
            next: 0,
            held: None,
            failing: false,
        }
    }

    /// Takes a sample if one is due at time `t` (the communication point, zero-order hold of the inputs).
    pub fn update(&mut self, t: f64, links: &[LinkObservation], layers: usize) -> CameraEvent {
        let due = self.next as f64 * self.period;
        if t + 1e-9 * self.period.max(1.0) < due {
            return CameraEvent::None;
        }
        // Next sample: the first multiple of the period after t (a long step skips samples, no backlog).
        self.next = ((t / self.period + 1e-9).floor() as u64).saturating_add(1);
        match guide_line(links, layers) {
            Ok(g) => {
                self.held = Some((t, g));
                let was = std::mem::replace(&mut self.failing, false);
                if was {
                    CameraEvent::Recovered
                } else {
                    CameraEvent::Sampled
                }
            }
            Err(error) => {
                let first = !self.failing;
                self.failing = true;
                CameraEvent::Failed { error, first }
            }
        }
    }

    pub fn curve(&self) -> Option<Quadratic> {
        self.held.as_ref().map(|(_, g)| g.curve)
    }
}

/// The cell's nominal aponeurosis grid (`cell_interface::grid`), for defaults and tests, on
/// y_s(x, z) = 0.22 + 0.8(x − 0.5)² + 0.15(z − 0.32).
pub fn nominal_links() -> Vec<LinkObservation> {
    use cell_interface::grid;
    (0..grid::LINKS)
        .map(|k| {
            let (x, z) = (grid::column_x(grid::column(k)), grid::layer_z(grid::layer(k)));
            LinkObservation { p: [x, nominal_surface(x, z), z], intact: true }
        })
        .collect()
}

/// y_s(x, z) of DESIGN §2 (m).
pub fn nominal_surface(x: f64, z: f64) -> f64 {
    0.22 + 0.8 * (x - 0.5) * (x - 0.5) + 0.15 * (z - 0.32)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(f: impl Fn(f64, f64) -> f64) -> Vec<[f64; 3]> {
        let mut v = vec![];
        for c in 0..13 {
            for l in 0..10 {
                let (x, z) = (0.38 + 0.02 * c as f64, 0.365 - 0.01 * l as f64);
                v.push([x, f(x, z), z]);
            }
        }
        v
    }

    #[test]
    fn interpolation_reproduces_a_plane_everywhere() {
        let plane = |x: f64, z: f64| 0.1 + 0.3 * x - 0.7 * z;
        let (s, skipped) = Surface::new(grid(plane));
        assert_eq!((s.num_points(), skipped), (130, 0));
        for p in grid(plane) {
            assert!((s.y_at(p[0], p[2]).unwrap() - p[1]).abs() < 1e-14);
        }
        for i in 0..50 {
            let (x, z) = (0.381 + 0.0047 * i as f64, 0.276 + 0.0017 * i as f64);
            assert!(
                (s.y_at(x, z).unwrap() - plane(x, z)).abs() < 1e-13,
                "at {x} {z}"
            );
        }
        assert_eq!(s.y_at(0.2, 0.3), None);
    }

    #[test]
    fn interpolation_of_a_quadratic_surface_within_linear_error() {
        let (s, _) = Surface::new(grid(nominal_surface));
        for p in grid(nominal_surface) {
            assert!((s.y_at(p[0], p[2]).unwrap() - p[1]).abs() < 1e-14);
        }
        // Linear interpolation on triangles of legs hx = 0.02, hz = 0.01: the error of a function with
        // y_xx = 1.6, y_zz = 0 is at most y_xx·hx²/8 = 8e-5 m.
        let bound = 1.6 * 0.02 * 0.02 / 8.0;
        let mut worst: f64 = 0.0;
        for i in 0..200 {
            let (x, z) = (
                0.38 + 0.24 * ((i as f64 * 0.618) % 1.0),
                0.275 + 0.09 * ((i as f64 * 0.377) % 1.0),
            );
            let e = (s.y_at(x, z).unwrap() - nominal_surface(x, z)).abs();
            worst = worst.max(e);
        }
        assert!(
            worst <= bound * (1.0 + 1e-9) && worst > 0.0,
            "{worst} vs {bound}"
        );
    }

    /// A seeded xorshift generator: uniform in [-1, 1).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
    }

    #[test]
    fn guide_heights_from_the_top_links_are_those_of_the_full_triangulation() {
        // Whenever the top links settle every guide point, the heights are those of the full
        // triangulation to rounding. The random sets add a twist y += 0.5 (x − 0.5)(z − 0.32), so that
        // the two diagonals of a grid cell interpolate differently (by ~2e-5 m): a wrong triangle would
        // show. Rounding differs with the order of a triangle's vertices (here by 1e-16 m at most;
        // the bound leaves room for the hull's slivers, whose barycentric weights amplify it).
        // Link sets: the nominal grid (exactly cocircular; its guide points lie on the hull), the
        // smooth deformation of the benches, and random ones: perturbations from 1e-9 m (nearly
        // degenerate) to 5 mm, uneven cuts (0-2 or 0-4 top links gone per column), holes, garbage. Most settle: all but
        // the nearly degenerate and the steep ones.
        let mut sets = vec![nominal_links()];
        let mut smooth = nominal_links();
        for l in smooth.iter_mut() {
            let [x, _, z] = l.p;
            l.p[0] += 0.02 * (x - 0.5) + 0.0004 * (37.0 * z + 11.0 * x).sin();
            l.p[2] += 0.0006 + 0.005 * (z - 0.32) + 0.0002 * (23.0 * x).cos();
        }
        sets.push(smooth);
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for k in 0..300 {
            let amp = [1e-9, 1e-6, 1e-4, 1e-3, 5e-3][k % 5];
            let mut links = nominal_links();
            for col in links.chunks_mut(10) {
                // Every third set uncut; the others with 0-2 top links of each column gone (as mid-way
                // through a passage), one in four of them with 0-4 (steeper than the cell's).
                let most = if k % 4 == 1 { 5.0 } else { 3.0 };
                let cut = if k % 3 == 0 {
                    0
                } else {
                    ((rng.next() + 1.0) * 0.5 * most) as usize
                };
                for (layer, l) in col.iter_mut().enumerate() {
                    l.p[1] += 0.5 * (l.p[0] - 0.5) * (l.p[2] - 0.32);
                    l.p[0] += amp * rng.next();
                    l.p[1] += amp * rng.next();
                    l.p[2] += amp * rng.next();
                    l.intact = layer >= cut && !(k % 7 == 0 && rng.next() > 0.9);
                    // and holes
                }
            }
            if k % 11 == 0 {
                links[37].p = [f64::NAN, 0.2, 0.3];
                links[58].p = [1e9, 0.2, 0.3];
            }
            sets.push(links);
        }
        let (mut settled, mut cases, mut worst) = (0, 0, 0.0f64);
        for (n, links) in sets.iter().enumerate() {
            let all: Vec<[f64; 3]> = links.iter().filter(|l| plausible(l)).map(|l| l.p).collect();
            let tops = column_tops(links, 10);
            if tops.len() < 3 {
                continue;
            }
            let guide = guide_samples(&tops);
            let full = full_heights(&all, &guide);
            cases += 1;
            match near_heights(links, 10, &all, &guide) {
                Some(near) => {
                    settled += 1;
                    for (i, (a, b)) in near.iter().zip(&full).enumerate() {
                        assert!((a - b).abs() <= 1e-12, "set {n}, point {i}: {a} vs {b}");
                        worst = worst.max((a - b).abs());
                    }
                }
                None => assert!(n > 1, "set {n} (nominal or smooth) should settle"),
            }
        }
        assert!(settled * 3 >= cases * 2, "{settled} of {cases} settled");
        eprintln!("{settled} of {cases} link sets settled from the top links; largest difference {worst:e} m");
    }

    #[test]
    fn a_lower_link_above_the_top_polyline_is_not_missed() {
        // Column 1's third link (not among the top two that are triangulated first) sits just above the
        // segment from column 1's top down to column 2's, and its second link just below: the full
        // triangulation has no edge along that segment, while it is a hull edge of the top links. Guide
        // points on the segment (or rounded just off it) must not be settled from the top links alone
        // (y has a twist, so the answers would differ by ~3e-4 m). A family of slopes, so that some
        // guide points land exactly on the segment and some round outside.
        let link = |x: f64, z: f64| LinkObservation {
            p: [x, 0.2 + (x - 0.4) * (z - 0.3), z],
            intact: true,
        };
        for k in 0..40 {
            let z2 = 0.30 + 0.0007 * k as f64;
            let links = vec![
                link(0.40, 0.40),
                link(0.40, 0.39),
                link(0.40, 0.38),
                link(0.42, 0.40),
                link(0.43, 0.5 * (0.40 + z2) - 0.003),
                link(0.436, 0.40 + (z2 - 0.40) * 0.8 + 0.002),
                link(0.44, z2),
                link(0.44, z2 - 0.01),
                link(0.44, z2 - 0.02),
            ];
            let all: Vec<[f64; 3]> = links.iter().map(|l| l.p).collect();
            let guide = guide_samples(&column_tops(&links, 3));
            let full = full_heights(&all, &guide);
            if let Some(near) = near_heights(&links, 3, &all, &guide) {
                for (a, b) in near.iter().zip(&full) {
                    assert!((a - b).abs() <= 1e-12, "slope {k}: {a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn fit_recovers_known_coefficients() {
        let q = Quadratic {
            a0: 0.42,
            a1: -0.8,
            a2: 0.8,
        };
        let pts: Vec<[f64; 2]> = (0..29)
            .map(|i| 0.36 + 0.01 * i as f64)
            .map(|x| [x, q.y(x)])
            .collect();
        let f = fit_quadratic(&pts).unwrap();
        assert!(
            (f.a0 - q.a0).abs() < 1e-11
                && (f.a1 - q.a1).abs() < 1e-11
                && (f.a2 - q.a2).abs() < 1e-11,
            "{f:?}"
        );
        assert!(fit_quadratic(&[[0.4, 0.2], [0.4, 0.3], [0.4, 0.1]]).is_err());
        assert!(fit_quadratic(&[[0.4, 0.2], [0.5, 0.3]]).is_err());
    }

    #[test]
    fn guide_line_of_the_nominal_grid_is_the_surface_at_the_top_layer() {
        let links = nominal_links();
        let g = guide_line(&links, 10).unwrap();
        // The top layer z = 0.365: y = 0.22 + 0.8(x−0.5)² + 0.15·0.045 — points between columns carry the
        // linear-interpolation error (≤ 8e-5 m), so the fit is close but not exact.
        assert!((g.z_top - 0.365).abs() < 1e-12 && g.intact == 130);
        let want = Quadratic {
            a0: 0.42 + 0.15 * 0.045,
            a1: -0.8,
            a2: 0.8,
        };
        for x in [0.36, 0.5, 0.64] {
            assert!((g.curve.y(x) - want.y(x)).abs() < 1e-4, "x {x}");
        }
        // Cut the top two layers: the guide moves down to z = 0.345.
        let mut cut = links.clone();
        for (k, l) in cut.iter_mut().enumerate() {
            if k % 10 < 2 {
                l.intact = false;
            }
        }
        let g2 = guide_line(&cut, 10).unwrap();
        assert!((g2.z_top - 0.345).abs() < 1e-12 && g2.intact == 104);
        assert!((g2.curve.y(0.5) - want.y(0.5) + 0.15 * 0.02).abs() < 1e-4);
    }

    #[test]
    fn bad_inputs_give_errors_not_panics() {
        let mut links = nominal_links();
        links.iter_mut().for_each(|l| l.intact = false);
        assert_eq!(guide_line(&links, 10), Err(VisionError::NoIntactLinks));
        // Only two columns left.
        for l in links.iter_mut().take(20) {
            l.intact = true;
        }
        assert_eq!(guide_line(&links, 10), Err(VisionError::TooFewColumns(2)));
        // Garbage midpoints are ignored; NaN too.
        let mut links = nominal_links();
        links[3].p = [f64::NAN, 0.0, 0.0];
        links[4].p = [1e9, 0.2, 0.3];
        assert!(guide_line(&links, 10).is_ok());
        // A wildly steep "surface" is rejected.
        let mut steep = nominal_links();
        steep
            .iter_mut()
            .for_each(|l| l.p[1] = 30.0 * (l.p[0] - 0.5) * (l.p[0] - 0.5));
        assert!(matches!(
            guide_line(&steep, 10),
            Err(VisionError::BadFit(_))
        ));
        assert_eq!(guide_line(&[], 10), Err(VisionError::NoIntactLinks));
    }

    #[test]
    fn camera_samples_at_multiples_of_the_period_and_holds() {
        let links = nominal_links();
        let mut cam = Camera::new(0.04);
        assert_eq!(cam.update(0.0, &links, 10), CameraEvent::Sampled);
        assert_eq!(cam.update(0.001, &links, 10), CameraEvent::None);
        assert_eq!(cam.update(0.039, &links, 10), CameraEvent::None);
        assert_eq!(cam.update(0.04, &links, 10), CameraEvent::Sampled);
        let mut none = links.clone();
        none.iter_mut().for_each(|l| l.intact = false);
        assert!(matches!(
            cam.update(0.08, &none, 10),
            CameraEvent::Failed { first: true, .. }
        ));
        assert!(matches!(
            cam.update(0.12, &none, 10),
            CameraEvent::Failed { first: false, .. }
        ));
        assert_eq!(cam.held.as_ref().map(|h| h.0), Some(0.04)); // held, not lost
        assert_eq!(cam.update(0.16, &links, 10), CameraEvent::Recovered);
    }
}
