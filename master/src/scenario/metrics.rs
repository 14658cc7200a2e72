//! The scenario metrics of docs/design.md §6, from the recorded `results.csv`.
//!
//! The guide line is measured independently of the controller, from the plant's ground-truth link midpoints
//! and flags (`truth.link[k].*`, not what the camera saw), against the loaded meat's geometry
//! ([`MeatGeometry`]: its link grid and surface, not the default block's): the deformed aponeurosis surface
//! y(x, z) is interpolated on the 13 × 10 grid of all link midpoints (piecewise linear in x along each layer
//! using the midpoints' recorded x and y, linear in z between the two layers bracketing the knife at their
//! rest depths, as the midpoints move less than 1.5 mm in z, which changes y by under 0.25 mm through the
//! default surface's 0.15 slope in z). Below the bottom layer (the last passage may cut there: on the default
//! block at 0.27 m, 5 mm below it) the bottom layer is continued with the described surface's shape. The
//! distance is perpendicular in the xy plane: |y_knife − y_s(x_knife, z_knife)| / √(1 + (∂y_s/∂x)²). Only
//! samples whose knife x lies within the grid (the links' x range) count.

use super::geometry::MeatGeometry;
use crate::error::{Error, Result};
use cell_interface::grid::LINKS;
use cell_interface::names::{self, Joint, Robot, CONTROLLER, PLANT};
use cell_interface::Phase;
use std::path::Path;

/// The pulling force set point (N).
pub const PULL: f64 = 100.0;
/// The controller's recorded `phase` while cutting.
pub const PHASE_CUT: f64 = Phase::Cut.number() as f64;

/// The recorded columns the metrics and figures need.
#[derive(Debug, Default)]
pub struct Data {
    pub t: Vec<f64>,
    pub knife: [Vec<f64>; 3],
    pub target: [Vec<f64>; 3],
    pub guide: [Vec<f64>; 3],
    pub guide_dy: Vec<f64>,
    pub passage: Vec<f64>,
    pub phase: Vec<f64>,
    pub fy: Vec<f64>,
    pub links_intact: Vec<f64>,
    pub opening: Vec<f64>,
    /// Puller joint positions, 7 per row.
    pub puller_q: Vec<[f64; 7]>,
    /// True link midpoints and flags, `LINKS` per row (k = column·10 + layer).
    pub link_x: Vec<f64>,
    pub link_y: Vec<f64>,
    pub link_intact: Vec<bool>,
    /// The controller's `plan_feasible` per row; empty when the results do not have it.
    pub plan_feasible: Vec<bool>,
    /// The meat the plant ran.
    pub meat: MeatGeometry,
}

impl Data {
    pub fn rows(&self) -> usize {
        self.t.len()
    }

    pub fn links_x(&self, row: usize) -> &[f64] {
        &self.link_x[row * LINKS..(row + 1) * LINKS]
    }

    pub fn links_y(&self, row: usize) -> &[f64] {
        &self.link_y[row * LINKS..(row + 1) * LINKS]
    }

    pub fn links_intact(&self, row: usize) -> &[bool] {
        &self.link_intact[row * LINKS..(row + 1) * LINKS]
    }

    /// Reads the columns from a `results.csv` written with [`super::record`] of a run on `meat`.
    pub fn read(path: &Path, meat: MeatGeometry) -> Result<Data> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
        let col = |name: &str| -> Result<usize> {
            header
                .iter()
                .position(|h| *h == name)
                .ok_or_else(|| Error::config(format!("{}: no column `{name}`", path.display())))
        };
        let c_t = col("time")?;
        let plant = |name: &str| col(&format!("{PLANT}.{name}"));
        let controller = |name: &str| col(&format!("{CONTROLLER}.{name}"));
        let three = |f: &dyn Fn(&str) -> Result<usize>, names: [&str; 3]| -> Result<[usize; 3]> {
            Ok([f(names[0])?, f(names[1])?, f(names[2])?])
        };
        let c_k = three(&plant, names::KNIFE)?;
        let c_tg = three(&controller, names::TARGET)?;
        let c_g = three(&controller, names::GUIDE)?;
        let c_dy = controller(names::GUIDE_DY)?;
        let c_pa = controller(names::PASSAGE)?;
        let c_ph = controller(names::PHASE)?;
        let c_fy = plant(&names::wrench(1))?;
        let c_nl = plant(names::LINKS_INTACT)?;
        let c_op = plant(names::OPENING)?;
        let c_q: Vec<usize> =
            (0..names::JOINTS).map(|i| plant(&names::joint(Robot::Puller, Joint::Q, i))).collect::<Result<_>>()?;
        let c_lx: Vec<usize> = (0..LINKS).map(|k| plant(&names::truth_link_coord(k, 0))).collect::<Result<_>>()?;
        let c_ly: Vec<usize> = (0..LINKS).map(|k| plant(&names::truth_link_coord(k, 1))).collect::<Result<_>>()?;
        let c_li: Vec<usize> = (0..LINKS).map(|k| plant(&names::truth_link_intact(k))).collect::<Result<_>>()?;
        let c_pf = controller(names::PLAN_FEASIBLE).ok();
        let mut d = Data { meat, ..Data::default() };
        let mut fields: Vec<f64> = Vec::with_capacity(header.len());
        for (n, line) in lines.enumerate() {
            if line.is_empty() {
                continue;
            }
            fields.clear();
            for f in line.split(',') {
                fields.push(f.parse::<f64>().unwrap_or(f64::NAN));
            }
            if fields.len() != header.len() {
                return Err(Error::config(format!(
                    "{}: row {} has {} fields, the header {}",
                    path.display(),
                    n + 2,
                    fields.len(),
                    header.len()
                )));
            }
            d.t.push(fields[c_t]);
            for i in 0..3 {
                d.knife[i].push(fields[c_k[i]]);
                d.target[i].push(fields[c_tg[i]]);
                d.guide[i].push(fields[c_g[i]]);
            }
            d.guide_dy.push(fields[c_dy]);
            d.passage.push(fields[c_pa]);
            d.phase.push(fields[c_ph]);
            d.fy.push(fields[c_fy]);
            d.links_intact.push(fields[c_nl]);
            d.opening.push(fields[c_op]);
            let mut q = [0.0; 7];
            for (qi, &c) in q.iter_mut().zip(&c_q) {
                *qi = fields[c];
            }
            d.puller_q.push(q);
            d.link_x.extend(c_lx.iter().map(|&c| fields[c]));
            d.link_y.extend(c_ly.iter().map(|&c| fields[c]));
            d.link_intact.extend(c_li.iter().map(|&c| fields[c] != 0.0));
            d.plan_feasible.extend(c_pf.map(|c| fields[c] != 0.0));
        }
        Ok(d)
    }

    /// The puller's tool-point y (m) at every row, by forward kinematics of its recorded joints (the plant
    /// has no tool-position output).
    pub fn puller_y(&self) -> Vec<f64> {
        let model = lwr::Model::lwr4_puller();
        let mut data = lwr::Data::new(&model);
        self.puller_q
            .iter()
            .map(|q| lwr::kinematics::forward(&model, &mut data, &lwr::Vector7::from_column_slice(q)).translation.y)
            .collect()
    }
}

/// The knife's distance to the top-intact guide line at row `i` (guide y, perpendicular distance).
pub fn top_guide_distance(d: &Data, i: usize) -> Option<(f64, f64)> {
    let (x, y) = (d.knife[0][i], d.knife[1][i]);
    let (yg, s) = d.meat.top_intact_guide(d.links_x(i), d.links_y(i), d.links_intact(i), x)?;
    Some((yg, perpendicular(y, yg, s)))
}

/// Perpendicular xy distance from (x, y) to a curve through (x, yc) of slope s.
pub fn perpendicular(y: f64, yc: f64, slope: f64) -> f64 {
    (y - yc).abs() / (1.0 + slope * slope).sqrt()
}

/// The knife's distance to the surface at row `i` (signed y difference, perpendicular distance).
pub fn surface_distance(d: &Data, i: usize) -> Option<(f64, f64, f64)> {
    let (x, y, z) = (d.knife[0][i], d.knife[1][i], d.knife[2][i]);
    let (ys, s) = d.meat.surface(d.links_x(i), d.links_y(i), x, z)?;
    Some((ys, y - ys, perpendicular(y, ys, s)))
}

/// The knife's distance to the controller's latest guide curve y = a2 x² + a1 x + a0 at row `i`.
pub fn guide_distance(d: &Data, i: usize) -> f64 {
    let (x, y) = (d.knife[0][i], d.knife[1][i]);
    let (a0, a1, a2) = (d.guide[0][i], d.guide[1][i], d.guide[2][i]);
    perpendicular(y, a2 * x * x + a1 * x + a0, 2.0 * a2 * x + a1)
}

/// RMS and max of a distance over samples.
#[derive(Debug, Clone, Copy, Default)]
pub struct Dist {
    pub n: usize,
    pub sum_sq: f64,
    pub max: f64,
}

impl Dist {
    pub fn add(&mut self, v: f64) {
        self.n += 1;
        self.sum_sq += v * v;
        self.max = self.max.max(v);
    }

    pub fn merge(&mut self, o: &Dist) {
        self.n += o.n;
        self.sum_sq += o.sum_sq;
        self.max = self.max.max(o.max);
    }

    pub fn rms(&self) -> f64 {
        if self.n == 0 {
            f64::NAN
        } else {
            (self.sum_sq / self.n as f64).sqrt()
        }
    }
}

/// Mean and largest |f − 100 N| of the pull.
#[derive(Debug, Clone, Copy, Default)]
pub struct Force {
    pub n: usize,
    pub sum: f64,
    pub max_dev: f64,
}

impl Force {
    pub fn add(&mut self, f: f64) {
        self.n += 1;
        self.sum += f;
        self.max_dev = self.max_dev.max((f - PULL).abs());
    }

    pub fn merge(&mut self, o: &Force) {
        self.n += o.n;
        self.sum += o.sum;
        self.max_dev = self.max_dev.max(o.max_dev);
    }

    pub fn mean(&self) -> f64 {
        if self.n == 0 {
            f64::NAN
        } else {
            self.sum / self.n as f64
        }
    }
}

/// One passage's figures (during its cut phase).
#[derive(Debug, Clone, Default)]
pub struct Passage {
    pub passage: u32,
    pub links_intact_after: f64,
    /// The puller's tool y (m) at the passage's last row.
    pub puller_y_after: f64,
    pub cut_start: f64,
    pub cut_end: f64,
    pub cut_samples: usize,
    /// To the current guide line: the top intact links' midpoints under the knife (docs/design.md §3's guide line).
    pub to_guide: Dist,
    /// To the aponeurosis surface at the knife's depth (all link midpoints, interpolated in z).
    pub to_surface: Dist,
    /// To the controller's own latest guide curve `guide.a*`.
    pub to_controller: Dist,
    pub force: Force,
    /// Largest (surface distance − (g/2 + opening/2 + d)): > 0 means the knife left the (opened) layer.
    pub open_layer_margin: f64,
}

/// An experiment's metrics.
#[derive(Debug, Clone, Default)]
pub struct Metrics {
    pub passages: Vec<Passage>,
    pub links_intact_initial: f64,
    pub links_intact_final: f64,
    pub final_opening: f64,
    pub final_time: f64,
    pub wall_time: f64,
    pub real_time_factor: f64,
    pub to_guide: Dist,
    pub to_surface: Dist,
    pub to_controller: Dist,
    pub force: Force,
    /// The pull over the cuts of every passage but the last (during the last B comes free and the pull
    /// cannot be held against nothing).
    pub force_before_last: Force,
    /// Largest knife–surface distance during the cuts, against g/2 + d.
    pub max_excursion: f64,
    /// The meat's g/2 + d (m).
    pub layer_half_width: f64,
    pub within_layer: bool,
    pub open_layer_margin: f64,
    pub within_open_layer: bool,
    pub puller_y_initial: f64,
    pub puller_y_final: f64,
    /// Whether the controller found every passage's plan feasible (docs/design.md §3.9); None when not recorded.
    pub plan_feasible: Option<bool>,
}

/// Computes the metrics from the recorded data.
pub fn compute(d: &Data, seq: &super::Sequence, wall: f64, final_time: f64) -> Metrics {
    let n = d.rows();
    let py = d.puller_y();
    let mut m = Metrics {
        links_intact_initial: d.links_intact.first().copied().unwrap_or(f64::NAN),
        links_intact_final: d.links_intact.last().copied().unwrap_or(f64::NAN),
        final_opening: d.opening.last().copied().unwrap_or(f64::NAN),
        final_time,
        wall_time: wall,
        real_time_factor: final_time / wall.max(1e-9),
        open_layer_margin: f64::NEG_INFINITY,
        plan_feasible: (!d.plan_feasible.is_empty()).then(|| d.plan_feasible.iter().all(|f| *f)),
        ..Default::default()
    };
    for p in 1..=seq.passages {
        let pf = p as f64;
        let mut q = Passage {
            passage: p,
            cut_start: f64::NAN,
            cut_end: f64::NAN,
            open_layer_margin: f64::NEG_INFINITY,
            ..Default::default()
        };
        #[allow(clippy::needless_range_loop)] // i indexes a dozen columns and the link rows
        for i in 0..n {
            if d.passage[i] == pf {
                q.links_intact_after = d.links_intact[i];
                q.puller_y_after = py[i];
            }
            if d.passage[i] != pf || d.phase[i] != PHASE_CUT {
                continue;
            }
            if q.cut_samples == 0 {
                q.cut_start = d.t[i];
            }
            q.cut_end = d.t[i];
            q.cut_samples += 1;
            q.force.add(d.fy[i]);
            if let Some((_, _, dist)) = surface_distance(d, i) {
                q.to_surface.add(dist);
                q.to_controller.add(guide_distance(d, i));
                q.open_layer_margin =
                    q.open_layer_margin.max(dist - (d.meat.layer_half_width() + 0.5 * d.opening[i].max(0.0)));
            }
            if let Some((_, dist)) = top_guide_distance(d, i) {
                q.to_guide.add(dist);
            }
        }
        m.to_guide.merge(&q.to_guide);
        m.to_surface.merge(&q.to_surface);
        m.to_controller.merge(&q.to_controller);
        m.force.merge(&q.force);
        if p < seq.passages {
            m.force_before_last.merge(&q.force);
        }
        m.open_layer_margin = m.open_layer_margin.max(q.open_layer_margin);
        m.passages.push(q);
    }
    m.max_excursion = m.to_surface.max;
    m.layer_half_width = d.meat.layer_half_width();
    m.within_layer = m.to_surface.n > 0 && m.max_excursion <= m.layer_half_width;
    m.within_open_layer = m.to_surface.n > 0 && m.open_layer_margin <= 0.0;
    m.puller_y_initial = py.first().copied().unwrap_or(f64::NAN);
    m.puller_y_final = py.last().copied().unwrap_or(f64::NAN);
    m
}

impl Metrics {
    pub fn one_line(&self) -> String {
        format!(
            "links {} -> {:?}; to guide line rms {:.2} mm, max {:.2} mm; to surface at depth rms {:.2}, max {:.2} mm; pull {:.2} N (max dev {:.2} N; before the last passage {:.2} N); opening {:.1} mm; {:.1} s wall, RTF {:.2}",
            self.links_intact_initial,
            self.passages.iter().map(|p| p.links_intact_after).collect::<Vec<_>>(),
            self.to_guide.rms() * 1e3,
            self.to_guide.max * 1e3,
            self.to_surface.rms() * 1e3,
            self.to_surface.max * 1e3,
            self.force.mean(),
            self.force.max_dev,
            self.force_before_last.max_dev,
            self.final_opening * 1e3,
            self.wall_time,
            self.real_time_factor
        )
    }
}

/// A Markdown table of the experiments side by side.
pub fn markdown_table(exps: &[(String, &Metrics)]) -> String {
    let mut s = String::new();
    s.push_str("| metric |");
    for (name, _) in exps {
        s.push_str(&format!(" {name} |"));
    }
    s.push_str("\n|---|");
    for _ in exps {
        s.push_str("---|");
    }
    s.push('\n');
    let per = |m: &Metrics, f: &dyn Fn(&Passage) -> f64| {
        m.passages.iter().map(|p| format!("{:.2}", f(p))).collect::<Vec<_>>().join(" / ")
    };
    let mut row = |label: &str, f: &dyn Fn(&Metrics) -> String| {
        s.push_str(&format!("| {label} |"));
        for (_, m) in exps {
            s.push_str(&format!(" {} |", f(m)));
        }
        s.push('\n');
    };
    row("links intact after each passage", &|m| {
        m.passages.iter().map(|p| format!("{}", p.links_intact_after)).collect::<Vec<_>>().join(" → ")
    });
    row("knife–guide line (top intact links) RMS per passage (mm)", &|m| per(m, &|p| p.to_guide.rms() * 1e3));
    row("knife–guide line max per passage (mm)", &|m| per(m, &|p| p.to_guide.max * 1e3));
    row("knife–guide line RMS / max, all cuts (mm)", &|m| {
        format!("{:.2} / {:.2}", m.to_guide.rms() * 1e3, m.to_guide.max * 1e3)
    });
    row("knife–surface at knife depth RMS per passage (mm)", &|m| per(m, &|p| p.to_surface.rms() * 1e3));
    row("knife–surface at knife depth max per passage (mm)", &|m| per(m, &|p| p.to_surface.max * 1e3));
    row("knife–controller's guide curve RMS / max (mm)", &|m| {
        format!("{:.2} / {:.2}", m.to_controller.rms() * 1e3, m.to_controller.max * 1e3)
    });
    row("within layer ± d, closed (max ≤ 4 mm)", &|m| {
        format!("{} (max {:.2} mm)", if m.within_layer { "yes" } else { "no" }, m.max_excursion * 1e3)
    });
    row("within the opened layer (g/2 + opening/2 + d)", &|m| {
        format!("{} (margin {:+.2} mm)", if m.within_open_layer { "yes" } else { "no" }, m.open_layer_margin * 1e3)
    });
    row("pull during cuts: mean per passage (N)", &|m| per(m, &|p| p.force.mean()));
    row("pull during cuts: max abs(f − 100 N) per passage (N)", &|m| per(m, &|p| p.force.max_dev));
    row("pull, cuts before the last: mean, max dev (N)", &|m| {
        format!(
            "{:.2}, {:.2} ({:.1} %)",
            m.force_before_last.mean(),
            m.force_before_last.max_dev,
            m.force_before_last.max_dev / PULL * 100.0
        )
    });
    row("final opening (mm)", &|m| format!("{:.1}", m.final_opening * 1e3));
    row("puller tool y − y(0) after each passage, and at the end (mm)", &|m| {
        format!(
            "{} ; {:.1}",
            m.passages
                .iter()
                .map(|p| format!("{:.1}", (p.puller_y_after - m.puller_y_initial) * 1e3))
                .collect::<Vec<_>>()
                .join(" → "),
            (m.puller_y_final - m.puller_y_initial) * 1e3
        )
    });
    row("controller's plan feasible (docs/design.md §3.9)", &|m| {
        m.plan_feasible.map_or("not recorded".to_owned(), |f| if f { "yes" } else { "no" }.to_owned())
    });
    row("simulated / wall time (s), real-time factor", &|m| {
        format!("{:.1} / {:.1}, {:.2}", m.final_time, m.wall_time, m.real_time_factor)
    });
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use cell_interface::grid::{self, layer_z, COLUMNS, LAYERS};

    fn surface(xs: &[f64], ys: &[f64], x: f64, z: f64) -> Option<(f64, f64)> {
        MeatGeometry::default().surface(xs, ys, x, z)
    }

    fn top_intact_guide(xs: &[f64], ys: &[f64], intact: &[bool], x: f64) -> Option<(f64, f64)> {
        MeatGeometry::default().top_intact_guide(xs, ys, intact, x)
    }

    fn grid(f: impl Fn(f64, f64) -> f64) -> (Vec<f64>, Vec<f64>) {
        let mut xs = vec![0.0; LINKS];
        let mut ys = vec![0.0; LINKS];
        for c in 0..COLUMNS {
            for l in 0..LAYERS {
                let x = 0.38 + 0.02 * c as f64;
                xs[c * LAYERS + l] = x;
                ys[c * LAYERS + l] = f(x, layer_z(l));
            }
        }
        (xs, ys)
    }

    #[test]
    fn surface_of_a_plane_is_exact_and_slopes_right() {
        let (xs, ys) = grid(|x, z| 0.2 + 0.1 * x + 0.15 * (z - 0.32));
        for &(x, z) in &[(0.38, 0.35), (0.5, 0.33), (0.61, 0.31), (0.45, 0.365), (0.55, 0.27)] {
            let (y, s) = surface(&xs, &ys, x, z).unwrap();
            assert!((y - (0.2 + 0.1 * x + 0.15 * (z - 0.32))).abs() < 1e-12, "{x} {z}: {y}");
            assert!((s - 0.1).abs() < 1e-9);
        }
        assert!(surface(&xs, &ys, 0.37, 0.33).is_none());
        assert!(surface(&xs, &ys, 0.63, 0.33).is_none());
    }

    #[test]
    fn top_intact_guide_follows_the_top_intact_layer_and_continues_before_the_first_column() {
        let (xs, ys) = grid(|x, z| x + z);
        let mut intact = vec![true; LINKS];
        // Column 0..5 cut down to layer 2 (their top intact is layer 2), the rest intact from layer 0.
        for c in 0..6 {
            for l in 0..2 {
                intact[c * LAYERS + l] = false;
            }
        }
        let (y, _) = top_intact_guide(&xs, &ys, &intact, 0.42).unwrap();
        assert!((y - (0.42 + layer_z(2))).abs() < 1e-12);
        let (y, _) = top_intact_guide(&xs, &ys, &intact, 0.55).unwrap();
        assert!((y - (0.55 + layer_z(0))).abs() < 1e-12);
        // Everything cut in columns 0..5: continued up to 25 mm before column 6 (x = 0.50).
        for c in 0..6 {
            for l in 0..LAYERS {
                intact[c * LAYERS + l] = false;
            }
        }
        let (y, s) = top_intact_guide(&xs, &ys, &intact, 0.49).unwrap();
        assert!((y - (0.49 + layer_z(0))).abs() < 1e-12 && (s - 1.0).abs() < 1e-9);
        assert!(top_intact_guide(&xs, &ys, &intact, 0.47).is_none());
    }

    #[test]
    fn perpendicular_distance_to_a_sloped_line() {
        // y = x: the point (0, 1) is 1/√2 away.
        assert!((perpendicular(1.0, 0.0, 1.0) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
    }

    /// A synthetic record with answers worked out by hand: links on the plane y = 0.22 + 0.15 (z − 0.32)
    /// (no slope in x, so perpendicular distances are plain y differences), two passages of three cut rows
    /// each between rows of other phases, the top two layers cut in passage 2.
    #[test]
    fn compute_on_a_synthetic_record_gives_the_worked_answers() {
        let plane = |_x: f64, z: f64| 0.22 + 0.15 * (z - 0.32);
        let (xs, ys) = grid(plane);
        let mut d = Data::default();
        // (passage, phase, knife x, knife z, knife y offset from the plane, f_y, links intact)
        let rows = [
            (1.0, 1.0, 0.30, 0.45, 0.0, 50.0, 130.0),
            (1.0, PHASE_CUT, 0.40, 0.35, 0.001, 99.0, 130.0),
            (1.0, PHASE_CUT, 0.50, 0.35, 0.001, 101.0, 120.0),
            (1.0, PHASE_CUT, 0.60, 0.35, -0.001, 102.0, 104.0),
            (1.0, 4.0, 0.64, 0.45, 0.0, 80.0, 104.0),
            (2.0, PHASE_CUT, 0.40, 0.33, 0.0, 100.5, 104.0),
            (2.0, PHASE_CUT, 0.50, 0.33, 0.0, 97.0, 90.0),
            (2.0, PHASE_CUT, 0.60, 0.33, 0.0, 100.0, 78.0),
        ];
        for (i, &(passage, phase, x, z, dy, fy, links)) in rows.iter().enumerate() {
            d.t.push(i as f64 * 0.01);
            d.knife[0].push(x);
            d.knife[1].push(plane(x, z) + dy);
            d.knife[2].push(z);
            // the controller's guide curve: the plane at the top layer, y = a0
            d.guide[0].push(plane(x, layer_z(0)));
            d.guide[1].push(0.0);
            d.guide[2].push(0.0);
            for k in 0..3 {
                d.target[k].push(0.0);
            }
            d.guide_dy.push(0.0);
            d.passage.push(passage);
            d.phase.push(phase);
            d.fy.push(fy);
            d.links_intact.push(links);
            d.opening.push(0.0);
            d.puller_q.push([0.0; 7]);
            d.link_x.extend(&xs);
            d.link_y.extend(&ys);
            // in passage 2 the top two layers are cut
            d.link_intact.extend((0..LINKS).map(|k| passage < 2.0 || grid::layer(k) >= 2));
        }
        let seq =
            super::super::Sequence { t_move: 1.0, t_descend: 1.0, t_cut: 1.0, t_rise: 1.0, t_return: 1.0, passages: 2 };
        let m = compute(&d, &seq, 2.0, 8.0);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
        let (p1, p2) = (&m.passages[0], &m.passages[1]);
        // the cut windows: only the rows of phase 3, links intact at each passage's last row
        assert_eq!((p1.cut_samples, p2.cut_samples), (3, 3));
        assert!(close(p1.cut_start, 0.01) && close(p1.cut_end, 0.03) && close(p2.cut_start, 0.05));
        assert_eq!((p1.links_intact_after, p2.links_intact_after), (104.0, 78.0));
        // the surface at the knife's depth: 1 mm off in passage 1, on it in passage 2
        assert!(close(p1.to_surface.max, 0.001) && close(p1.to_surface.rms(), 0.001) && close(p2.to_surface.max, 0.0));
        // the top intact guide: layer 0 (z = 0.365) in passage 1, layer 2 (z = 0.345) in passage 2
        let lean = |dz: f64| 0.15 * dz;
        let p1_guide =
            [lean(0.35 - 0.365) + 0.001, lean(0.35 - 0.365) + 0.001, lean(0.35 - 0.365) - 0.001].map(f64::abs);
        assert!(close(p1.to_guide.max, p1_guide.iter().copied().fold(0.0, f64::max)), "{:?}", p1.to_guide);
        let rms = (p1_guide.iter().map(|v| v * v).sum::<f64>() / 3.0).sqrt();
        assert!(close(p1.to_guide.rms(), rms));
        assert!(close(p2.to_guide.max, lean(0.345 - 0.33)) && close(p2.to_guide.rms(), lean(0.345 - 0.33)));
        // the controller's curve is the top layer's line
        assert!(close(p1.to_controller.max, p1.to_guide.max));
        // the pull: mean and largest deviation from 100 N over the cut rows only; before the last passage
        assert!(close(p1.force.mean(), (99.0 + 101.0 + 102.0) / 3.0) && close(p1.force.max_dev, 2.0));
        assert!(close(p2.force.max_dev, 3.0) && close(m.force.max_dev, 3.0) && close(m.force_before_last.max_dev, 2.0));
        // the closed layer g/2 + d = 4 mm holds; the final state and the real-time factor
        assert!(m.within_layer && close(m.max_excursion, 0.001));
        assert_eq!((m.links_intact_initial, m.links_intact_final), (130.0, 78.0));
        assert!(close(m.real_time_factor, 4.0));
    }
}
