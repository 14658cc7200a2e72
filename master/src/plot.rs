//! SVG figures of the recorded variables (plotters, SVG backend only): one figure per array or scalar
//! (`plant.cutter.q[1..7]` together), at most `max_figures` figures of at most [`MAX_LINES`] lines each.
//! Samples are kept in memory decimated to at most about 2·[`MAX_POINTS`] per line (every other one is
//! dropped when the buffer fills), so memory stays bounded on any run length.

use crate::error::{Error, Result};
use plotters::prelude::*;
use std::path::{Path, PathBuf};

pub const MAX_POINTS: usize = 2000;
pub const MAX_LINES: usize = 10;

/// One figure: a title and the CSV columns it shows.
#[derive(Debug, Clone)]
pub struct Figure {
    pub title: String,
    pub columns: Vec<usize>,
    pub labels: Vec<String>,
}

/// Groups qualified names `inst.name[k]` by `inst.name`, in first-seen order.
pub fn figures(names: &[String], max_figures: usize) -> (Vec<Figure>, usize) {
    let mut figs: Vec<Figure> = Vec::new();
    for (i, n) in names.iter().enumerate() {
        let base = match n.rfind('[') {
            Some(p) if n.ends_with(']') => &n[..p],
            _ => n.as_str(),
        };
        match figs.iter_mut().find(|f| f.title == base) {
            Some(f) => {
                if f.columns.len() < MAX_LINES {
                    f.columns.push(i);
                    f.labels.push(n.clone());
                }
            }
            None => figs.push(Figure { title: base.to_owned(), columns: vec![i], labels: vec![n.clone()] }),
        }
    }
    let dropped = figs.len().saturating_sub(max_figures);
    figs.truncate(max_figures);
    (figs, dropped)
}

/// Decimated samples of the plotted columns.
pub struct Samples {
    columns: Vec<usize>,
    stride: u64,
    seen: u64,
    times: Vec<f64>,
    values: Vec<Vec<f64>>,
}

impl Samples {
    pub fn new(columns: Vec<usize>) -> Samples {
        let n = columns.len();
        Samples {
            columns,
            stride: 1,
            seen: 0,
            times: Vec::with_capacity(2 * MAX_POINTS),
            values: vec![Vec::with_capacity(2 * MAX_POINTS); n],
        }
    }

    /// Offers one row; `value(col)` gives the numeric value of a CSV column.
    pub fn offer(&mut self, t: f64, value: impl Fn(usize) -> f64) {
        let take = self.seen.is_multiple_of(self.stride);
        self.seen += 1;
        if !take {
            return;
        }
        self.times.push(t);
        for (vals, &c) in self.values.iter_mut().zip(&self.columns) {
            vals.push(value(c));
        }
        if self.times.len() >= 2 * MAX_POINTS {
            halve(&mut self.times);
            for v in &mut self.values {
                halve(v);
            }
            self.stride *= 2;
        }
    }

    fn series(&self, column: usize) -> Option<&[f64]> {
        self.columns.iter().position(|&c| c == column).and_then(|i| self.values.get(i)).map(Vec::as_slice)
    }
}

fn halve(v: &mut Vec<f64>) {
    let kept: Vec<f64> = v.iter().step_by(2).copied().collect();
    *v = kept;
}

fn file_name(title: &str) -> String {
    let s: String = title
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.' { c } else { '_' })
        .collect();
    format!("{s}.svg")
}

/// Draws every figure into `dir`; returns the files written.
pub fn render(dir: &Path, figures: &[Figure], samples: &Samples) -> Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    for fig in figures {
        let path = dir.join(file_name(&fig.title));
        draw(&path, fig, samples).map_err(|e| Error::config(format!("plotting {}: {e}", path.display())))?;
        written.push(path);
    }
    Ok(written)
}

fn draw(path: &Path, fig: &Figure, s: &Samples) -> std::result::Result<(), Box<dyn std::error::Error>> {
    let (t0, t1) = match (s.times.first(), s.times.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        (Some(&a), _) => (a, a + 1.0),
        _ => (0.0, 1.0),
    };
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for &c in &fig.columns {
        for &v in s.series(c).unwrap_or(&[]).iter().filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (-1.0, 1.0);
    }
    if hi - lo < 1e-12 * (1.0 + lo.abs()) {
        (lo, hi) = (lo - 0.5 * (1.0 + lo.abs()) * 1e-3, hi + 0.5 * (1.0 + hi.abs()) * 1e-3);
    }
    let pad = 0.05 * (hi - lo);
    let root = SVGBackend::new(path, (900, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&fig.title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))?;
    chart.configure_mesh().x_desc("time (s)").draw()?;
    for (k, (&c, label)) in fig.columns.iter().zip(&fig.labels).enumerate() {
        let color = Palette99::pick(k).to_rgba();
        let data = s.series(c).unwrap_or(&[]);
        chart
            .draw_series(LineSeries::new(
                s.times.iter().zip(data).filter(|(_, v)| v.is_finite()).map(|(&t, &v)| (t, v)),
                color.stroke_width(2),
            ))?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    root.present()?;
    Ok(())
}
