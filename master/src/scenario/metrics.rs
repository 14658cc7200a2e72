//! The scenario metrics of DESIGN §6, from the recorded `results.csv`.
//!
//! The guide line is measured independently of the controller, from the plant's link midpoints: the
//! deformed aponeurosis surface y(x, z) is interpolated on the 13 × 10 grid of all link midpoints
//! (piecewise linear in x along each layer using the midpoints' recorded x and y, linear in z between the
//! two layers bracketing the knife; the layers' nominal depths are used for z, as the midpoints move less
//! than 1.5 mm in z, which changes y by under 0.25 mm through the surface's 0.15 slope in z). Below the
//! bottom layer (passage 5 cuts at 0.27 m, the bottom layer is at 0.275 m) the bottom layer is continued
//! with the design's slope ∂y/∂z = 0.15. The distance is perpendicular in the xy plane:
//! |y_knife − y_s(x_knife, z_knife)| / √(1 + (∂y_s/∂x)²). Only samples whose knife x lies within the grid
//! (the links' x range) count.

use crate::error::{Error, Result};
use std::path::Path;

pub const COLUMNS: usize = 13;
pub const LAYERS: usize = 10;
pub const LINKS: usize = COLUMNS * LAYERS;
/// Depth of the top layer (m) and the spacing of the layers.
pub const TOP_LAYER_Z: f64 = 0.365;
pub const LAYER_DZ: f64 = 0.01;
/// The design's ∂y_s/∂z (DESIGN §2), used only below the bottom layer.
pub const DESIGN_DYDZ: f64 = 0.15;
/// Half the aponeurosis thickness plus the cutting tolerance, g/2 + d (m).
pub const LAYER_HALF_WIDTH: f64 = 0.002 + 0.002;
/// The pulling force set point (N).
pub const PULL: f64 = 100.0;
/// The controller's `phase` value while cutting.
pub const PHASE_CUT: f64 = 3.0;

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
    /// Link midpoints, `LINKS` per row (k = column·10 + layer).
    pub link_x: Vec<f64>,
    pub link_y: Vec<f64>,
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

    /// Reads the columns from a `results.csv` written with [`super::RECORD`].
    pub fn read(path: &Path) -> Result<Data> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
        let col = |name: &str| -> Result<usize> {
            header.iter().position(|h| *h == name).ok_or_else(|| Error::config(format!("{}: no column `{name}`", path.display())))
        };
        let c_t = col("time")?;
        let c_k = [col("plant.knife.x")?, col("plant.knife.y")?, col("plant.knife.z")?];
        let c_tg = [col("controller.target.x")?, col("controller.target.y")?, col("controller.target.z")?];
        let c_g = [col("controller.guide.a0")?, col("controller.guide.a1")?, col("controller.guide.a2")?];
        let c_dy = col("controller.guide.dy")?;
        let c_pa = col("controller.passage")?;
        let c_ph = col("controller.phase")?;
        let c_fy = col("plant.puller.wrench[2]")?;
        let c_li = col("plant.links_intact")?;
        let c_op = col("plant.opening")?;
        let c_q: Vec<usize> = (1..=7).map(|i| col(&format!("plant.puller.q[{i}]"))).collect::<Result<_>>()?;
        let c_lx: Vec<usize> = (1..=LINKS).map(|k| col(&format!("plant.link[{k}].x"))).collect::<Result<_>>()?;
        let c_ly: Vec<usize> = (1..=LINKS).map(|k| col(&format!("plant.link[{k}].y"))).collect::<Result<_>>()?;
        let mut d = Data::default();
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
                return Err(Error::config(format!("{}: row {} has {} fields, the header {}", path.display(), n + 2, fields.len(), header.len())));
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
            d.links_intact.push(fields[c_li]);
            d.opening.push(fields[c_op]);
            let mut q = [0.0; 7];
            for (qi, &c) in q.iter_mut().zip(&c_q) {
                *qi = fields[c];
            }
            d.puller_q.push(q);
            d.link_x.extend(c_lx.iter().map(|&c| fields[c]));
            d.link_y.extend(c_ly.iter().map(|&c| fields[c]));
        }
        Ok(d)
    }

    /// The puller's tool-point y (m) at every row, by forward kinematics of its recorded joints (the plant
    /// has no tool-position output).
    pub fn puller_y(&self) -> Vec<f64> {
        let model = lwr::Model::lwr4_puller();
        let mut data = lwr::Data::new(&model);
        self.puller_q.iter().map(|q| lwr::kinematics::forward(&model, &mut data, &lwr::Vector7::from_column_slice(q)).translation.y).collect()
    }
}

/// Depth of layer `l` (0 = top).
pub fn layer_z(l: usize) -> f64 {
    TOP_LAYER_Z - LAYER_DZ * l as f64
}

/// y and ∂y/∂x of layer `l` at `x`, piecewise linear over its 13 columns; `None` outside them.
fn layer_y(xs: &[f64], ys: &[f64], l: usize, x: f64) -> Option<(f64, f64)> {
    for c in 0..COLUMNS - 1 {
        let (i0, i1) = (c * LAYERS + l, (c + 1) * LAYERS + l);
        let (x0, x1) = (xs[i0], xs[i1]);
        if x >= x0 && x <= x1 && x1 > x0 {
            let s = (ys[i1] - ys[i0]) / (x1 - x0);
            return Some((ys[i0] + s * (x - x0), s));
        }
    }
    None
}

/// The aponeurosis surface at (x, z) from the link midpoints `xs`, `ys` of one row: (y, ∂y/∂x).
pub fn surface(xs: &[f64], ys: &[f64], x: f64, z: f64) -> Option<(f64, f64)> {
    let bottom = LAYERS - 1;
    if z >= layer_z(0) {
        return layer_y(xs, ys, 0, x);
    }
    if z <= layer_z(bottom) {
        return layer_y(xs, ys, bottom, x).map(|(y, s)| (y + DESIGN_DYDZ * (z - layer_z(bottom)), s));
    }
    let l = (((TOP_LAYER_Z - z) / LAYER_DZ).floor() as usize).min(bottom - 1);
    let w = (layer_z(l) - z) / LAYER_DZ;
    let (ya, sa) = layer_y(xs, ys, l, x)?;
    let (yb, sb) = layer_y(xs, ys, l + 1, x)?;
    Some(((1.0 - w) * ya + w * yb, (1.0 - w) * sa + w * sb))
}

/// Perpendicular xy distance from (x, y) to a curve through (x, yc) of slope s.
pub fn perpendicular(y: f64, yc: f64, slope: f64) -> f64 {
    (y - yc).abs() / (1.0 + slope * slope).sqrt()
}

/// The knife's distance to the surface at row `i` (signed y difference, perpendicular distance).
pub fn surface_distance(d: &Data, i: usize) -> Option<(f64, f64, f64)> {
    let (x, y, z) = (d.knife[0][i], d.knife[1][i], d.knife[2][i]);
    let (ys, s) = surface(d.links_x(i), d.links_y(i), x, z)?;
    Some((ys, y - ys, perpendicular(y, ys, s)))
}

/// The knife's distance to the controller's latest guide curve y = a2 x² + a1 x + a0 at row `i`.
pub fn guide_distance(d: &Data, i: usize) -> f64 {
    let (x, y) = (d.knife[0][i], d.knife[1][i]);
    let (a0, a1, a2) = (d.guide[0][i], d.guide[1][i], d.guide[2][i]);
    perpendicular(y, a2 * x * x + a1 * x + a0, 2.0 * a2 * x + a1)
}

/// One passage's figures.
#[derive(Debug, Clone, Default)]
pub struct Passage {
    pub passage: u32,
    pub links_intact_after: f64,
    pub cut_start: f64,
    pub cut_end: f64,
    pub cut_samples: usize,
    /// Samples with the knife within the link grid's x range.
    pub measured_samples: usize,
    pub rms_surface: f64,
    pub max_surface: f64,
    pub rms_guide: f64,
    pub max_guide: f64,
    pub force_mean: f64,
    pub force_max_dev: f64,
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
    pub rms_surface: f64,
    pub max_surface: f64,
    pub rms_guide: f64,
    pub max_guide: f64,
    pub force_mean: f64,
    pub force_max_dev: f64,
    /// Largest perpendicular knife–surface distance during the cuts, against g/2 + d.
    pub max_excursion: f64,
    pub within_layer: bool,
    pub puller_y_initial: f64,
    pub puller_y_final: f64,
}

fn rms(sum_sq: f64, n: usize) -> f64 {
    if n == 0 { f64::NAN } else { (sum_sq / n as f64).sqrt() }
}

/// Computes the metrics from the recorded data.
pub fn compute(d: &Data, seq: &super::Sequence, wall: f64, final_time: f64) -> Metrics {
    let n = d.rows();
    let mut m = Metrics {
        links_intact_initial: d.links_intact.first().copied().unwrap_or(f64::NAN),
        links_intact_final: d.links_intact.last().copied().unwrap_or(f64::NAN),
        final_opening: d.opening.last().copied().unwrap_or(f64::NAN),
        final_time,
        wall_time: wall,
        real_time_factor: final_time / wall.max(1e-9),
        ..Default::default()
    };
    let (mut all_s, mut all_g, mut all_n, mut all_f, mut all_fn) = (0.0, 0.0, 0usize, 0.0, 0usize);
    for p in 1..=seq.passages {
        let pf = p as f64;
        let mut q = Passage { passage: p, cut_start: f64::NAN, cut_end: f64::NAN, ..Default::default() };
        let (mut ss, mut sg, mut sf) = (0.0, 0.0, 0.0);
        for i in 0..n {
            if d.passage[i] == pf {
                q.links_intact_after = d.links_intact[i];
            }
            if d.passage[i] != pf || d.phase[i] != PHASE_CUT {
                continue;
            }
            if q.cut_samples == 0 {
                q.cut_start = d.t[i];
            }
            q.cut_end = d.t[i];
            q.cut_samples += 1;
            let dev = d.fy[i] - PULL;
            sf += d.fy[i];
            q.force_max_dev = q.force_max_dev.max(dev.abs());
            if let Some((_, _, dist)) = surface_distance(d, i) {
                let g = guide_distance(d, i);
                q.measured_samples += 1;
                ss += dist * dist;
                sg += g * g;
                q.max_surface = q.max_surface.max(dist);
                q.max_guide = q.max_guide.max(g);
            }
        }
        q.rms_surface = rms(ss, q.measured_samples);
        q.rms_guide = rms(sg, q.measured_samples);
        q.force_mean = if q.cut_samples > 0 { sf / q.cut_samples as f64 } else { f64::NAN };
        all_s += ss;
        all_g += sg;
        all_n += q.measured_samples;
        all_f += sf;
        all_fn += q.cut_samples;
        m.max_surface = m.max_surface.max(q.max_surface);
        m.max_guide = m.max_guide.max(q.max_guide);
        m.force_max_dev = m.force_max_dev.max(q.force_max_dev);
        m.passages.push(q);
    }
    m.rms_surface = rms(all_s, all_n);
    m.rms_guide = rms(all_g, all_n);
    m.force_mean = if all_fn > 0 { all_f / all_fn as f64 } else { f64::NAN };
    m.max_excursion = m.max_surface;
    m.within_layer = m.max_excursion <= LAYER_HALF_WIDTH;
    let py = d.puller_y();
    m.puller_y_initial = py.first().copied().unwrap_or(f64::NAN);
    m.puller_y_final = py.last().copied().unwrap_or(f64::NAN);
    m
}

fn num(v: f64) -> serde_json::Value {
    crate::results::json_number(v)
}

impl Metrics {
    pub fn to_json(&self) -> serde_json::Value {
        let mm = |v: f64| num(v * 1e3);
        serde_json::json!({
            "links_intact_initial": num(self.links_intact_initial),
            "links_intact_after_passage": self.passages.iter().map(|p| num(p.links_intact_after)).collect::<Vec<_>>(),
            "links_intact_final": num(self.links_intact_final),
            "final_opening_mm": mm(self.final_opening),
            "puller_y_initial_m": num(self.puller_y_initial),
            "puller_y_final_m": num(self.puller_y_final),
            "wall_time_s": num(self.wall_time),
            "real_time_factor": num(self.real_time_factor),
            "cut": {
                "distance_to_surface_rms_mm": mm(self.rms_surface),
                "distance_to_surface_max_mm": mm(self.max_surface),
                "distance_to_controller_guide_rms_mm": mm(self.rms_guide),
                "distance_to_controller_guide_max_mm": mm(self.max_guide),
                "pull_force_mean_n": num(self.force_mean),
                "pull_force_max_deviation_n": num(self.force_max_dev),
                "pull_force_max_deviation_pct": num(self.force_max_dev / PULL * 100.0),
                "max_excursion_mm": mm(self.max_excursion),
                "layer_half_width_mm": mm(LAYER_HALF_WIDTH),
                "within_layer": self.within_layer,
            },
            "passages": self.passages.iter().map(|p| serde_json::json!({
                "passage": p.passage,
                "links_intact_after": num(p.links_intact_after),
                "cut_start_s": num(p.cut_start),
                "cut_end_s": num(p.cut_end),
                "cut_samples": p.cut_samples,
                "measured_samples": p.measured_samples,
                "distance_to_surface_rms_mm": mm(p.rms_surface),
                "distance_to_surface_max_mm": mm(p.max_surface),
                "distance_to_controller_guide_rms_mm": mm(p.rms_guide),
                "distance_to_controller_guide_max_mm": mm(p.max_guide),
                "pull_force_mean_n": num(p.force_mean),
                "pull_force_max_deviation_n": num(p.force_max_dev),
            })).collect::<Vec<_>>(),
            "definitions": "distances: perpendicular xy distance from the knife tip to the aponeurosis surface interpolated on all link midpoints at the knife's x and z (surface), or to the controller's latest guide curve guide.a* (controller_guide), during phase 3 (cut) samples with the knife inside the links' x range; force: plant.puller.wrench[2] during the cuts; excursion: the largest surface distance, against g/2 + d",
        })
    }

    pub fn one_line(&self) -> String {
        format!(
            "links {} -> {:?}; distance to surface rms {:.2} mm, max {:.2} mm; pull {:.2} N (max dev {:.2} N); opening {:.1} mm; {:.1} s wall, RTF {:.2}",
            self.links_intact_initial,
            self.passages.iter().map(|p| p.links_intact_after).collect::<Vec<_>>(),
            self.rms_surface * 1e3,
            self.max_surface * 1e3,
            self.force_mean,
            self.force_max_dev,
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
    let mut row = |label: &str, f: &dyn Fn(&Metrics) -> String| {
        s.push_str(&format!("| {label} |"));
        for (_, m) in exps {
            s.push_str(&format!(" {} |", f(m)));
        }
        s.push('\n');
    };
    row("links intact after passages 1–5", &|m| m.passages.iter().map(|p| format!("{}", p.links_intact_after)).collect::<Vec<_>>().join(" → "));
    row("knife–surface distance, RMS per passage (mm)", &|m| m.passages.iter().map(|p| format!("{:.2}", p.rms_surface * 1e3)).collect::<Vec<_>>().join(" / "));
    row("knife–surface distance, max per passage (mm)", &|m| m.passages.iter().map(|p| format!("{:.2}", p.max_surface * 1e3)).collect::<Vec<_>>().join(" / "));
    row("knife–surface distance, RMS / max over all cuts (mm)", &|m| format!("{:.2} / {:.2}", m.rms_surface * 1e3, m.max_surface * 1e3));
    row("knife–controller guide curve, RMS / max (mm)", &|m| format!("{:.2} / {:.2}", m.rms_guide * 1e3, m.max_guide * 1e3));
    row("within aponeurosis ± d (max excursion ≤ 4 mm)", &|m| format!("{} ({:.2} mm)", if m.within_layer { "yes" } else { "no" }, m.max_excursion * 1e3));
    row("pull force during cuts: mean (N)", &|m| format!("{:.2}", m.force_mean));
    row("pull force during cuts: max |f − 100| (N)", &|m| format!("{:.2} ({:.1} %)", m.force_max_dev, m.force_max_dev));
    row("final opening (mm)", &|m| format!("{:.1}", m.final_opening * 1e3));
    row("puller tool y: start → end (m)", &|m| format!("{:.4} → {:.4}", m.puller_y_initial, m.puller_y_final));
    row("simulated / wall time (s), real-time factor", &|m| format!("{:.1} / {:.1}, {:.2}", m.final_time, m.wall_time, m.real_time_factor));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn perpendicular_distance_to_a_sloped_line() {
        // y = x: the point (0, 1) is 1/√2 away.
        assert!((perpendicular(1.0, 0.0, 1.0) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
    }
}
