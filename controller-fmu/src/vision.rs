//! Vision processing (§II-D): from the intact aponeurosis links' midpoints, the surface y(x, z) by
//! Delaunay-based linear interpolation (as Matlab's `TriScatteredInterp`; the triangulation is `spade`'s),
//! the guide line at the maximum intact height (per column, the top intact layer), its least-squares
//! quadratic fit (eq. 7), and the camera: sampled every `vision_period`, held in between.

use crate::trajectory::Quadratic;
use serde::{Deserialize, Serialize};
use spade::{DelaunayTriangulation, FloatTriangulation, HasPosition, Point2, Triangulation};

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
            VisionError::TooFewColumns(n) => write!(f, "only {n} column(s) with an intact link; a quadratic needs 3"),
            VisionError::BadFit(m) => write!(f, "guide line cannot be fitted: {m}"),
        }
    }
}

/// Steepest guide line accepted (|dy/dx|, i.e. 45°); the cell's is at most 0.22 (12.6°).
pub const MAX_GUIDE_SLOPE: f64 = 1.0;
/// Midpoints farther than this from the world origin (m) are treated as sensor garbage and ignored.
pub const PLAUSIBLE_RADIUS: f64 = 5.0;
/// How far from the nearest column the camera sees (in column spacings) the guide line's fit still stands
/// for it: the cut starts and ends one spacing beyond the block's first and last columns (docs/design.md §3.7).
pub const GUIDE_REACH: f64 = 2.0;
/// Guide-line samples per segment between neighbouring columns' top links.
pub const SAMPLES_PER_SEGMENT: usize = 4;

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
        let (mut vertices, mut skipped) = (vec![], 0);
        for p @ [x, y, z] in points {
            let v = Vertex { position: Point2::new(x, z), y };
            if plausible_point(&p) && spade::validate_vertex(&v).is_ok() {
                vertices.push(v);
            } else {
                skipped += 1;
            }
        }
        // Every vertex is valid, so the bulk load cannot fail.
        (Self { tri: DelaunayTriangulation::bulk_load(vertices).unwrap_or_default() }, skipped)
    }

    pub fn num_points(&self) -> usize {
        self.tri.num_vertices()
    }

    /// y at (x, z), or None outside the convex hull of the points.
    pub fn y_at(&self, x: f64, z: f64) -> Option<f64> {
        if !(x.is_finite() && z.is_finite()) {
            return None;
        }
        self.tri.barycentric().interpolate(|v| v.data().y, Point2::new(x, z))
    }
}

/// y at each guide point (x, z) on the Delaunay interpolant of the intact midpoints `all`, as Matlab's
/// `TriScatteredInterp` gives it; where rounding puts a point just off their hull, the straight line's y
/// that [`guide_samples`] pairs with it.
fn guide_heights(all: &[[f64; 3]], guide: &[(f64, f64, f64)]) -> Vec<f64> {
    let (surface, _) = Surface::new(all.iter().copied());
    guide.iter().map(|&(x, z, outside)| surface.y_at(x, z).unwrap_or(outside)).collect()
}

/// Per column of `layers` links, the intact link with the greatest height: the column's index and the
/// link's midpoint, by x.
fn column_tops(links: &[LinkObservation], layers: usize) -> Vec<(usize, [f64; 3])> {
    let mut tops: Vec<(usize, [f64; 3])> = links
        .chunks(layers.max(1))
        .enumerate()
        .filter_map(|(c, col)| {
            let top = col.iter().filter(|l| plausible(l)).max_by(|a, b| a.p[2].total_cmp(&b.p[2]));
            top.map(|l| (c, l.p))
        })
        .collect();
    tops.sort_by(|a, b| a.1[0].total_cmp(&b.1[0]));
    tops
}

/// The spacing of the link columns along x (m), from the tops of the first and last columns seen and
/// their indices (0 with fewer than two columns).
fn column_pitch(tops: &[(usize, [f64; 3])]) -> f64 {
    let first = tops.iter().min_by_key(|t| t.0);
    let last = tops.iter().max_by_key(|t| t.0);
    match (first, last) {
        (Some(a), Some(b)) if b.0 > a.0 => (b.1[0] - a.1[0]).abs() / (b.0 - a.0) as f64,
        _ => 0.0,
    }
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
    /// x of each column's top intact link, ascending (m): where the camera sees the guide line.
    pub columns: Vec<f64>,
    /// Spacing of the link columns along x (m), from the columns seen.
    pub column_pitch: f64,
}

impl GuideLine {
    /// Distance (m) along x from `x` to the nearest column the guide line was extracted from.
    pub fn distance_to_columns(&self, x: f64) -> f64 {
        self.columns.iter().map(|c| (c - x).abs()).fold(f64::INFINITY, f64::min)
    }

    /// Whether the camera sees the guide line at `x`: a column it was extracted from lies within
    /// [`GUIDE_REACH`] column spacings. Farther, the fit would be extrapolated from columns elsewhere.
    pub fn sees(&self, x: f64) -> bool {
        self.distance_to_columns(x) <= GUIDE_REACH * self.column_pitch
    }

    /// The guide line's y at `x` (eq. 7's curve), where the camera sees it ([`GuideLine::sees`]).
    pub fn y_near(&self, x: f64) -> Option<f64> {
        self.sees(x).then(|| self.curve.y(x))
    }
}

/// Extracts the guide line from the links (ordered column-major, `layers` per column, top layer first
/// in the nominal grid; the top link is found by height, not by index) and fits eq. (7).
pub fn guide_line(links: &[LinkObservation], layers: usize) -> Result<GuideLine, VisionError> {
    let intact: Vec<[f64; 3]> = links.iter().filter(|l| plausible(l)).map(|l| l.p).collect();
    if intact.is_empty() {
        return Err(VisionError::NoIntactLinks);
    }
    let indexed = column_tops(links, layers);
    if indexed.len() < 3 {
        return Err(VisionError::TooFewColumns(indexed.len()));
    }
    let column_pitch = column_pitch(&indexed);
    let tops: Vec<[f64; 3]> = indexed.iter().map(|t| t.1).collect();
    // Sample the surface along the polyline through the tops.
    let guide = guide_samples(&tops);
    let heights = guide_heights(&intact, &guide);
    let mut points: Vec<[f64; 2]> = guide.iter().zip(heights).map(|(g, y)| [g.0, y]).collect();
    if let Some(last) = tops.last() {
        points.push([last[0], last[1]]);
    }
    let curve = fit_quadratic(&points)?;
    let (x_lo, x_hi) = (tops[0][0], tops[tops.len() - 1][0]);
    let steepest = curve.slope(x_lo).abs().max(curve.slope(x_hi).abs());
    if !(steepest <= MAX_GUIDE_SLOPE) {
        return Err(VisionError::BadFit(format!("slope {steepest:.3} exceeds {MAX_GUIDE_SLOPE}")));
    }
    let z_top = tops.iter().map(|p| p[2]).sum::<f64>() / tops.len() as f64;
    let columns = tops.iter().map(|p| p[0]).collect();
    Ok(GuideLine { points, curve, z_top, intact: intact.len(), columns, column_pitch })
}

/// An intact link with a plausible midpoint.
fn plausible(l: &LinkObservation) -> bool {
    l.intact && plausible_point(&l.p)
}

/// A finite point within [`PLAUSIBLE_RADIUS`] of the origin.
fn plausible_point(p: &[f64; 3]) -> bool {
    p.iter().all(|c| c.is_finite()) && (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() < PLAUSIBLE_RADIUS
}

/// Least-squares fit of y = a₂x² + a₁x + a₀ (eq. 7). The abscissae are centred and scaled before the
/// normal equations are solved, so the 3×3 system stays well conditioned.
pub fn fit_quadratic(points: &[[f64; 2]]) -> Result<Quadratic, VisionError> {
    let n = points.len();
    if n < 3 {
        return Err(VisionError::BadFit(format!("{n} points")));
    }
    let mean = points.iter().map(|p| p[0]).sum::<f64>() / n as f64;
    let spread = points.iter().map(|p| (p[0] - mean).abs()).fold(0.0, f64::max);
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
    let b = ata.cholesky().map(|c| c.solve(&aty)).filter(|b| b.iter().all(|x| x.is_finite())).ok_or_else(|| {
        VisionError::BadFit("the points do not determine a quadratic (fewer than 3 distinct x)".into())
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
        Self { period: if period > 0.0 { period } else { 0.04 }, next: 0, held: None, failing: false }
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

/// y_s(x, z) of docs/design.md §2 (m).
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
            assert!((s.y_at(x, z).unwrap() - plane(x, z)).abs() < 1e-13, "at {x} {z}");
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
            let (x, z) = (0.38 + 0.24 * ((i as f64 * 0.618) % 1.0), 0.275 + 0.09 * ((i as f64 * 0.377) % 1.0));
            let e = (s.y_at(x, z).unwrap() - nominal_surface(x, z)).abs();
            worst = worst.max(e);
        }
        assert!(worst <= bound * (1.0 + 1e-9) && worst > 0.0, "{worst} vs {bound}");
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

    /// y at q on the Delaunay interpolant of `pts` found by brute force: a triangle of three points that
    /// holds q (to rounding) and whose circumcircle holds no other point; None off their hull. For
    /// points in general position (no four cocircular), as the random sets below are.
    fn brute_force_delaunay_y(pts: &[[f64; 3]], q: [f64; 2]) -> Option<f64> {
        let xz = |p: &[f64; 3]| [p[0], p[2]];
        let cross =
            |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
        let n = pts.len();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    let (a, b, c) = (xz(&pts[i]), xz(&pts[j]), xz(&pts[k]));
                    let area = cross(a, b, c);
                    if area.abs() < 1e-12 {
                        continue;
                    }
                    let w = [cross(b, c, q) / area, cross(c, a, q) / area, cross(a, b, q) / area];
                    if w.iter().any(|&w| w < -1e-12) {
                        continue;
                    }
                    // In-circle test: > 0 for d inside the circle through a, b, c (counterclockwise).
                    let inside = |d: [f64; 2]| {
                        let r = |p: [f64; 2]| [p[0] - d[0], p[1] - d[1], (p[0] - d[0]).powi(2) + (p[1] - d[1]).powi(2)];
                        let (a, b, c) = (r(a), r(b), r(c));
                        let det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                            + a[2] * (b[0] * c[1] - b[1] * c[0]);
                        det * area.signum() > 0.0
                    };
                    let empty = (0..n).all(|m| m == i || m == j || m == k || !inside(xz(&pts[m])));
                    if empty {
                        return Some(w[0] * pts[i][1] + w[1] * pts[j][1] + w[2] * pts[k][1]);
                    }
                }
            }
        }
        None
    }

    #[test]
    fn guide_heights_are_the_delaunay_interpolation() {
        // Link sets as the camera sees them mid-passage: the nominal grid with a twist
        // y += 0.5 (x − 0.5)(z − 0.32) (so that the two diagonals of a cell interpolate differently, by
        // ~2e-5 m: a wrong triangle would show), every coordinate perturbed by up to 1 or 3 mm, and
        // 0–2 top links of each column cut.
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for (set, amp) in [1e-3, 3e-3, 1e-3].into_iter().enumerate() {
            let mut links = nominal_links();
            for col in links.chunks_mut(10) {
                let cut = ((rng.next() + 1.0) * 1.5) as usize;
                for (layer, l) in col.iter_mut().enumerate() {
                    l.p[1] += 0.5 * (l.p[0] - 0.5) * (l.p[2] - 0.32);
                    for c in &mut l.p {
                        *c += amp * rng.next();
                    }
                    l.intact = layer >= cut;
                }
            }
            let all: Vec<[f64; 3]> = links.iter().filter(|l| plausible(l)).map(|l| l.p).collect();
            let tops: Vec<[f64; 3]> = column_tops(&links, 10).into_iter().map(|t| t.1).collect();
            let guide = guide_samples(&tops);
            let heights = guide_heights(&all, &guide);
            assert_eq!(heights.len(), 4 * 12);
            for (i, (&(x, z, outside), y)) in guide.iter().zip(&heights).enumerate() {
                let want = brute_force_delaunay_y(&all, [x, z]).unwrap_or(outside);
                assert!((y - want).abs() <= 1e-12, "set {set}, point {i}: {y} vs {want}");
            }
        }
    }

    #[test]
    fn a_lower_link_above_the_top_polyline_is_not_missed() {
        // Column 1's third link sits just above the segment from column 1's top down to column 2's,
        // and its second link just below: that segment is no edge of the triangulation, so the guide
        // points on it take y from the triangles across it, not from the straight line between the
        // tops (y has a twist, so the two differ by ~3e-4 m). A family of slopes, so that some guide
        // points land exactly on the segment and some round just off it.
        let link = |x: f64, z: f64| LinkObservation { p: [x, 0.2 + (x - 0.4) * (z - 0.3), z], intact: true };
        let mut off_the_line = 0;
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
            let tops: Vec<[f64; 3]> = column_tops(&links, 3).into_iter().map(|t| t.1).collect();
            let guide = guide_samples(&tops);
            for (&(x, z, outside), y) in guide.iter().zip(guide_heights(&all, &guide)) {
                let want = brute_force_delaunay_y(&all, [x, z]).unwrap_or(outside);
                assert!((y - want).abs() <= 1e-12, "slope {k}: {y} vs {want}");
                off_the_line += usize::from((want - outside).abs() > 1e-5);
            }
        }
        assert!(off_the_line > 0, "no guide point off the straight line: the test would not see a wrong triangle");
    }

    #[test]
    fn fit_recovers_known_coefficients() {
        let q = Quadratic { a0: 0.42, a1: -0.8, a2: 0.8 };
        let pts: Vec<[f64; 2]> = (0..29).map(|i| 0.36 + 0.01 * i as f64).map(|x| [x, q.y(x)]).collect();
        let f = fit_quadratic(&pts).unwrap();
        assert!((f.a0 - q.a0).abs() < 1e-11 && (f.a1 - q.a1).abs() < 1e-11 && (f.a2 - q.a2).abs() < 1e-11, "{f:?}");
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
        let want = Quadratic { a0: 0.42 + 0.15 * 0.045, a1: -0.8, a2: 0.8 };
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

    /// The camera sees the guide line within two column spacings of a column it comes from: over the whole cut
    /// (one spacing beyond the block) with every column, and not far past the last ones left.
    #[test]
    fn the_guide_line_is_seen_near_its_columns_only() {
        let g = guide_line(&nominal_links(), 10).unwrap();
        assert!((g.column_pitch - 0.02).abs() < 1e-12 && g.columns.len() == 13, "{g:?}");
        assert!((0..=30).all(|i| g.sees(0.34 + 0.01 * i as f64)), "every x of the cut and a spacing beyond");
        let mut left = nominal_links();
        left.iter_mut().enumerate().for_each(|(k, l)| l.intact = k / 10 < 4);
        let g = guide_line(&left, 10).unwrap();
        assert_eq!(g.columns.len(), 4);
        assert!((g.column_pitch - 0.02).abs() < 1e-12);
        assert!(g.sees(0.44 + 0.0399) && !g.sees(0.44 + 0.0401) && g.y_near(0.5).is_none());
        assert_eq!(g.y_near(0.45), Some(g.curve.y(0.45)));
        // columns 0, 2 and 9 only: the spacing still follows from their indices, and the gap is not seen
        let mut sparse = nominal_links();
        sparse.iter_mut().enumerate().for_each(|(k, l)| l.intact = [0, 2, 9].contains(&(k / 10)));
        let g = guide_line(&sparse, 10).unwrap();
        assert!((g.column_pitch - 0.02).abs() < 1e-12);
        assert!(g.sees(0.44) && !g.sees(0.50) && g.sees(0.53));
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
        steep.iter_mut().for_each(|l| l.p[1] = 30.0 * (l.p[0] - 0.5) * (l.p[0] - 0.5));
        assert!(matches!(guide_line(&steep, 10), Err(VisionError::BadFit(_))));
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
        assert!(matches!(cam.update(0.08, &none, 10), CameraEvent::Failed { first: true, .. }));
        assert!(matches!(cam.update(0.12, &none, 10), CameraEvent::Failed { first: false, .. }));
        assert_eq!(cam.held.as_ref().map(|h| h.0), Some(0.04)); // held, not lost
        assert_eq!(cam.update(0.16, &links, 10), CameraEvent::Recovered);
    }
}
