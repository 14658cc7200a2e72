//! `master replay DIR`: the replay of a run written earlier, from its `results.csv` and the modal file of the
//! plant FMU its `summary.json` names (or the one given), with the run's `meat_file` setting if it had one.

use super::Written;
use crate::error::{Error, Result};
use cell_interface::names::{MEAT_FILE, PLANT};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The part of a run's `summary.json` (`crate::summary::Summary`) that locates the plant's modal file.
#[derive(Deserialize, Default)]
struct RunSummary {
    #[serde(default)]
    fmus: Vec<FmuEntry>,
    experiment: Option<ExperimentEntry>,
}

#[derive(Deserialize)]
struct FmuEntry {
    instance: String,
    path: PathBuf,
}

#[derive(Deserialize)]
struct ExperimentEntry {
    /// The run's `--set NAME=VALUE` arguments.
    #[serde(default)]
    settings: Vec<String>,
}

impl RunSummary {
    /// `dir/summary.json`, or nothing known when there is none (the plant must then be given).
    fn read(dir: &Path) -> Result<RunSummary> {
        let path = dir.join("summary.json");
        match std::fs::read_to_string(&path) {
            Ok(text) => serde_json::from_str(&text).map_err(|e| Error::config(format!("{}: {e}", path.display()))),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(RunSummary::default()),
            Err(e) => Err(Error::io(path, e)),
        }
    }

    fn plant(&self) -> Option<&Path> {
        self.fmus.iter().find(|f| f.instance == PLANT).map(|f| f.path.as_path())
    }

    /// The value of the last `--set plant.meat_file=…` (or the bare `meat_file=…`) of the run.
    fn meat_file(&self) -> Option<&str> {
        let settings = self.experiment.as_ref().map_or(&[][..], |e| &e.settings[..]);
        settings.iter().rev().find_map(|s| {
            let (name, value) = s.split_once('=')?;
            let name = name.trim();
            let name = name.strip_prefix(PLANT).and_then(|n| n.strip_prefix('.')).unwrap_or(name);
            (name == MEAT_FILE).then_some(value.trim())
        })
    }
}

/// Writes `dir/replay.glb` and `dir/replay.html` from `dir/results.csv`; the plant FMU is `plant`, else the
/// one `dir/summary.json` names, and its modal file the one `meat_file` names, else the run's setting.
pub fn write(dir: &Path, plant: Option<&Path>, meat_file: Option<&str>) -> Result<Written> {
    let summary = RunSummary::read(dir)?;
    let plant = plant.or(summary.plant()).ok_or_else(|| {
        Error::config(format!(
            "{}: no summary.json naming the instance `{PLANT}`'s FMU: give it with --plant",
            dir.display()
        ))
    })?;
    let fmu = fmi2::import::Fmu::load(plant).map_err(|e| {
        Error::config(format!("{e} (the plant FMU of {}; another one can be given with --plant)", dir.display()))
    })?;
    super::write(dir, &super::modal_file(&fmu, meat_file.or(summary.meat_file())))
}
