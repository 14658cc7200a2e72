//! The rows of a `results.csv` that make the replay's frames, by column name.

use crate::error::{Error, Result};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The frames' rows of a results.csv, every column parsed.
pub struct Columns {
    path: PathBuf,
    index: HashMap<String, usize>,
    /// `values[column][frame]`.
    values: Vec<Vec<f64>>,
    /// What the replay needs (`--record` patterns), for the error on a missing column.
    needed: Vec<String>,
}

impl Columns {
    /// Reads the rows of the frames at `fps` from `path` (only those are parsed past their time); `needed` are
    /// the patterns a missing column's error names.
    pub fn read(path: &Path, fps: f64, needed: Vec<String>) -> Result<Columns> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let mut lines = text.lines().filter(|l| !l.is_empty());
        let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
        let rows: Vec<&str> = lines.collect();
        let time = |l: &str| l.split(',').next().and_then(|f| f.parse::<f64>().ok()).unwrap_or(f64::NAN);
        let times: Vec<f64> = rows.iter().map(|l| time(l)).collect();
        let mut values = vec![Vec::new(); header.len()];
        for r in frame_rows(&times, fps) {
            let fields: Vec<&str> = rows[r].split(',').collect();
            if fields.len() != header.len() {
                let (n, h) = (fields.len(), header.len());
                return Err(Error::config(format!("{}: row {} has {n} fields, the header {h}", path.display(), r + 2)));
            }
            for (column, f) in values.iter_mut().zip(fields) {
                column.push(f.parse::<f64>().unwrap_or(f64::NAN));
            }
        }
        let index = header.iter().enumerate().map(|(i, h)| (h.to_string(), i)).collect();
        Ok(Columns { path: path.to_owned(), index, values, needed })
    }

    /// The column `name` at every frame, or an error that names it and everything the replay needs recorded.
    pub fn column(&self, name: &str) -> Result<&[f64]> {
        self.index.get(name).map(|&i| &self.values[i][..]).ok_or_else(|| {
            Error::config(format!(
                "{}: no column `{name}`: a replay needs the run to record {} (`master run --replay` adds them)",
                self.path.display(),
                self.needed.join(" ")
            ))
        })
    }

    /// The number of frames.
    pub fn frames(&self) -> usize {
        self.values.first().map_or(0, Vec::len)
    }
}

/// The rows of the frames at `fps` from the first row's time to the last: for each frame time the nearest row.
fn frame_rows(t: &[f64], fps: f64) -> Vec<usize> {
    let (Some(&t0), Some(&t1)) = (t.first(), t.last()) else { return Vec::new() };
    if t1.partial_cmp(&t0).is_none_or(|o| o.is_lt()) {
        return Vec::new();
    }
    // a frame within a microsecond of the last row is kept (the stop time is a multiple of 1/fps)
    let n = ((t1 - t0) * fps + 1e-6).floor() as usize + 1;
    let mut row = 0;
    (0..n)
        .map(|f| {
            let tf = t0 + f as f64 / fps;
            while row + 1 < t.len() && t[row + 1] <= tf {
                row += 1;
            }
            match t.get(row + 1) {
                Some(&next) if next - tf < tf - t[row] => row + 1,
                _ => row,
            }
        })
        .collect()
}
