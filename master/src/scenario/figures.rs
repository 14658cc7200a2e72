//! The scenario's SVG figures (plotters, SVG backend): per experiment the knife path against the guide
//! lines per passage (paper Figs. 7, 8), the pulling force and the puller's y position (Fig. 9), the
//! links intact over time; and the comparison of the two experiments.

use super::metrics::{self, Data, Metrics, PHASE_CUT};
use super::Outcome;
use crate::error::{Error, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

type Dyn = Box<dyn std::error::Error>;
type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// One line of a chart.
pub struct Line {
    pub label: String,
    pub color: RGBColor,
    pub width: u32,
    pub points: Vec<(f64, f64)>,
}

fn line(label: &str, color: RGBColor, width: u32, points: Vec<(f64, f64)>) -> Line {
    Line { label: label.to_owned(), color, width, points }
}

fn bounds(lines: &[Line]) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for (x, y) in lines.iter().flat_map(|l| l.points.iter()).filter(|(x, y)| x.is_finite() && y.is_finite()) {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    let fix = |a: f64, b: f64| {
        if !a.is_finite() {
            (0.0, 1.0)
        } else if b - a < 1e-9 {
            (a - 0.5, b + 0.5)
        } else {
            let p = 0.06 * (b - a);
            (a - p, b + p)
        }
    };
    (fix(x0, x1), fix(y0, y1))
}

/// A line chart of `lines` in `area`.
pub fn chart(area: &Area, title: &str, x_desc: &str, y_desc: &str, lines: &[Line]) -> std::result::Result<(), Dyn> {
    let ((x0, x1), (y0, mut y1)) = bounds(lines);
    if lines.len() > 1 {
        // Headroom for the legend box at the top, so it covers no data: its height (≈ 13 px per
        // entry plus padding) as a fraction of the plotting height (the area less caption, margins
        // and the x label area).
        let plot_px = (area.dim_in_pixel().1 as f64 - 90.0).max(60.0);
        let frac = ((lines.len() as f64 * 13.0 + 16.0) / plot_px).min(0.6);
        y1 = y0 + (y1 - y0) / (1.0 - frac);
    }
    let mut c = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    c.configure_mesh().x_desc(x_desc).y_desc(y_desc).x_labels(6).y_labels(6).draw()?;
    for l in lines {
        let style = l.color.stroke_width(l.width);
        c.draw_series(LineSeries::new(
            l.points.iter().copied().filter(|(x, y)| x.is_finite() && y.is_finite()),
            style,
        ))?
        .label(l.label.clone())
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
    }
    if lines.len() > 1 {
        c.configure_series_labels()
            .position(SeriesLabelPosition::UpperMiddle)
            .background_style(WHITE.mix(0.7))
            .border_style(BLACK)
            .label_font(("sans-serif", 11))
            .draw()?;
    }
    Ok(())
}

const KNIFE: RGBColor = RGBColor(200, 30, 30);
const PLANNED: RGBColor = RGBColor(120, 120, 120);
const INITIAL: RGBColor = RGBColor(30, 90, 200);
const CURRENT: RGBColor = RGBColor(20, 150, 60);
const CONTROLLER: RGBColor = RGBColor(230, 140, 0);
const SURFACE0: RGBColor = RGBColor(140, 170, 230);
const SURFACE: RGBColor = RGBColor(140, 210, 150);

/// Rows of passage `p`'s cut.
pub fn cut_rows(d: &Data, p: u32) -> Vec<usize> {
    (0..d.rows()).filter(|&i| d.passage[i] == p as f64 && d.phase[i] == PHASE_CUT).collect()
}

fn mm(v: f64) -> f64 {
    v * 1e3
}

/// The xy lines of one passage: initial guide (the surface at the cut's start, at its depth), the
/// controller's planned path (target), the current guide (the surface under the knife), the knife.
pub fn passage_lines(d: &Data, p: u32) -> Vec<Line> {
    let rows = cut_rows(d, p);
    let Some(&i0) = rows.first() else { return Vec::new() };
    let z = d.knife[2][i0];
    let (xs, ys) = (d.links_x(i0), d.links_y(i0));
    let (x_lo, x_hi) = d.meat.x_span();
    let along = |k: usize| x_lo + (x_hi - x_lo) * k as f64 / 120.0;
    let initial: Vec<(f64, f64)> = (0..=120)
        .filter_map(|k| {
            let x = along(k);
            d.meat.surface(xs, ys, x, z).map(|(y, _)| (mm(x), mm(y)))
        })
        .collect();
    let (a0, a1, a2) = (d.guide[0][i0], d.guide[1][i0], d.guide[2][i0]);
    let fitted: Vec<(f64, f64)> = (0..=120)
        .map(|k| {
            let x = along(k);
            (mm(x), mm(a2 * x * x + a1 * x + a0))
        })
        .collect();
    let planned = rows.iter().map(|&i| (mm(d.target[0][i]), mm(d.target[1][i]))).collect();
    let surface = rows
        .iter()
        .filter_map(|&i| metrics::surface_distance(d, i).map(|(ys, _, _)| (mm(d.knife[0][i]), mm(ys))))
        .collect();
    let current = rows
        .iter()
        .filter_map(|&i| metrics::top_guide_distance(d, i).map(|(yg, _)| (mm(d.knife[0][i]), mm(yg))))
        .collect();
    let initial_top: Vec<(f64, f64)> = (0..=120)
        .filter_map(|k| {
            let x = along(k);
            d.meat.top_intact_guide(xs, ys, d.links_intact(i0), x).map(|(y, _)| (mm(x), mm(y)))
        })
        .collect();
    let knife = rows.iter().map(|&i| (mm(d.knife[0][i]), mm(d.knife[1][i]))).collect();
    vec![
        line("initial guide line (top intact links, cut start)", INITIAL, 2, initial_top),
        line("surface at knife depth, cut start", SURFACE0, 1, initial),
        line("controller's camera fit at cut start", CONTROLLER, 1, fitted),
        line("planned path (target)", PLANNED, 1, planned),
        line("current guide line (top intact links under knife)", CURRENT, 2, current),
        line("surface at knife depth under knife", SURFACE, 1, surface),
        line("knife tip", KNIFE, 2, knife),
    ]
}

/// Distance to the current guide line (mm) against x (mm) for passage `p`.
pub fn distance_vs_x(d: &Data, p: u32) -> Vec<(f64, f64)> {
    cut_rows(d, p)
        .into_iter()
        .filter_map(|i| metrics::top_guide_distance(d, i).map(|(_, dist)| (mm(d.knife[0][i]), mm(dist))))
        .collect()
}

const PASSAGE_COLORS: [RGBColor; 5] = [
    RGBColor(200, 30, 30),
    RGBColor(230, 140, 0),
    RGBColor(20, 150, 60),
    RGBColor(30, 90, 200),
    RGBColor(130, 40, 160),
];

/// An SVG of `size` pixels at `path`, drawn by `draw` on a white background.
fn svg(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&Area) -> std::result::Result<(), Dyn>,
) -> std::result::Result<(), Dyn> {
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)?;
    draw(&root)?;
    root.present()?;
    Ok(())
}

/// The knife path against the guide lines, a panel per passage, and the distance to the current guide
/// line over x (paper Figs. 7 and 8).
fn draw_paths(root: &Area, exp: &str, d: &Data, m: &Metrics) -> std::result::Result<(), Dyn> {
    let title = match exp {
        "exp1" => "Experiment 1: guide line fitted at each passage's start (cf. paper Fig. 7)",
        "exp2" => "Experiment 2: local updates of the guide line (cf. paper Fig. 8)",
        other => other,
    };
    let root = root.titled(title, ("sans-serif", 22))?;
    let panels = root.split_evenly((2, 3));
    for (k, area) in panels.iter().enumerate().take(m.passages.len().min(5)) {
        let p = (k + 1) as u32;
        let z = cut_rows(d, p).first().map(|&i| d.knife[2][i]).unwrap_or(f64::NAN);
        chart(area, &format!("passage {p} (z = {z:.3} m)"), "x (mm)", "y (mm)", &passage_lines(d, p))?;
    }
    if let Some(area) = panels.get(5) {
        let lines: Vec<Line> = (1..=m.passages.len().min(5) as u32)
            .map(|p| line(&format!("passage {p}"), PASSAGE_COLORS[(p - 1) as usize], 2, distance_vs_x(d, p)))
            .collect();
        chart(area, "knife to current guide line during the cuts", "x (mm)", "distance (mm)", &lines)?;
    }
    Ok(())
}

/// The pulling force, and the puller's tool y with the layer opening (paper Fig. 9).
fn draw_force(root: &Area, exp: &str, d: &Data) -> std::result::Result<(), Dyn> {
    let root =
        root.titled(&format!("{exp}: pulling force and position in y (cf. paper Fig. 9)"), ("sans-serif", 20))?;
    let (top, bottom) = root.split_vertically(400);
    chart(
        &top,
        "force the puller exerts on the meat, y (puller.wrench[2])",
        "time (s)",
        "f_y (N)",
        &[line("f_y", KNIFE, 2, d.t.iter().copied().zip(d.fy.iter().copied()).collect())],
    )?;
    let py = d.puller_y();
    let y0 = py.first().copied().unwrap_or(0.0);
    chart(
        &bottom,
        "puller tool y (forward kinematics of puller.q) and layer opening",
        "time (s)",
        "mm",
        &[
            line("puller tool y − y(0)", INITIAL, 2, d.t.iter().zip(&py).map(|(&t, &y)| (t, mm(y - y0))).collect()),
            line(
                "opening (mean over intact links)",
                CURRENT,
                2,
                d.t.iter().zip(&d.opening).map(|(&t, &o)| (t, mm(o))).collect(),
            ),
        ],
    )
}

/// The links intact over time, with the controller's passage.
fn draw_links(root: &Area, exp: &str, d: &Data) -> std::result::Result<(), Dyn> {
    chart(
        root,
        &format!("{exp}: aponeurosis links intact"),
        "time (s)",
        "links intact",
        &[
            line(
                cell_interface::names::LINKS_INTACT,
                KNIFE,
                2,
                d.t.iter().copied().zip(d.links_intact.iter().copied()).collect(),
            ),
            line(
                "controller passage × 20",
                PLANNED,
                1,
                d.t.iter().zip(&d.passage).map(|(&t, &p)| (t, 20.0 * p)).collect(),
            ),
        ],
    )
}

fn draw_experiment(out: &Path, exp: &str, d: &Data, m: &Metrics) -> std::result::Result<Vec<PathBuf>, Dyn> {
    let files = [
        out.join(format!("{exp}-paths.svg")),
        out.join(format!("{exp}-force.svg")),
        out.join(format!("{exp}-links.svg")),
    ];
    let [paths, force, links] = &files;
    svg(paths, (1500, 900), |root| draw_paths(root, exp, d, m))?;
    svg(force, (1000, 800), |root| draw_force(root, exp, d))?;
    svg(links, (900, 450), |root| draw_links(root, exp, d))?;
    Ok(files.into())
}

/// Draws one experiment's figures into `out`.
pub fn experiment(out: &Path, exp: &str, d: &Data, m: &Metrics) -> Result<Vec<PathBuf>> {
    draw_experiment(out, exp, d, m).map_err(|e| Error::config(format!("drawing the {exp} figures: {e}")))
}

fn bars(area: &Area, title: &str, y_desc: &str, groups: &[(String, Vec<f64>)]) -> std::result::Result<(), Dyn> {
    let n = groups.iter().map(|g| g.1.len()).max().unwrap_or(0);
    let top =
        groups.iter().flat_map(|g| g.1.iter().copied()).filter(|v| v.is_finite()).fold(0.0f64, f64::max).max(1e-3)
            * 1.15;
    let mut c = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(0.5..(n as f64 + 0.5), 0.0..top)?;
    c.configure_mesh()
        .x_desc(cell_interface::names::PASSAGE)
        .y_desc(y_desc)
        .x_labels(n.max(1))
        .x_label_formatter(&|x| format!("{x:.0}"))
        .disable_x_mesh()
        .draw()?;
    let w = 0.8 / groups.len().max(1) as f64;
    for (g, (name, vals)) in groups.iter().enumerate() {
        let color = [KNIFE, INITIAL, CURRENT][g % 3];
        c.draw_series(vals.iter().enumerate().filter(|(_, v)| v.is_finite()).map(|(k, &v)| {
            let x0 = (k + 1) as f64 - 0.4 + g as f64 * w;
            Rectangle::new([(x0, 0.0), (x0 + w * 0.95, v)], color.filled())
        }))?
        .label(name.clone())
        .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], color.filled()));
    }
    c.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw()?;
    Ok(())
}

fn draw_comparison(root: &Area, outcomes: &[Outcome]) -> std::result::Result<(), Dyn> {
    let root = root.titled("Experiment 1 vs 2 per passage: knife tip to the current guide line and to the surface at its depth; links left", ("sans-serif", 20))?;
    let panels = root.split_evenly((1, 4));
    let name = |o: &Outcome| o.summary.experiment.clone();
    let rms: Vec<(String, Vec<f64>)> =
        outcomes.iter().map(|o| (name(o), o.metrics.passages.iter().map(|p| mm(p.to_guide.rms())).collect())).collect();
    let max: Vec<(String, Vec<f64>)> =
        outcomes.iter().map(|o| (name(o), o.metrics.passages.iter().map(|p| mm(p.to_guide.max)).collect())).collect();
    let links: Vec<(String, Vec<f64>)> =
        outcomes.iter().map(|o| (name(o), o.metrics.passages.iter().map(|p| p.links_intact_after).collect())).collect();
    let depth: Vec<(String, Vec<f64>)> = outcomes
        .iter()
        .map(|o| (name(o), o.metrics.passages.iter().map(|p| mm(p.to_surface.rms())).collect()))
        .collect();
    bars(&panels[0], "to guide line (top intact links): RMS", "mm", &rms)?;
    bars(&panels[1], "to guide line: max", "mm", &max)?;
    bars(&panels[2], "to surface at knife depth: RMS", "mm", &depth)?;
    bars(&panels[3], "links intact after the passage", "links", &links)
}

/// The comparison figure of the experiments, `root/comparison.svg`.
pub fn comparison(root: &Path, outcomes: &[Outcome]) -> Result<Vec<PathBuf>> {
    let path = root.join("comparison.svg");
    svg(&path, (1600, 450), |root| draw_comparison(root, outcomes))
        .map_err(|e| Error::config(format!("drawing {}: {e}", path.display())))?;
    Ok(vec![path])
}
