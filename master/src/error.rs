//! The master's errors. Every message names what failed: the FMU (file, or model and instance), the FMI
//! function, the variables and the simulation time where they are known (the importer's
//! [`ImportError`] already carries them for FMU calls).

use crate::interrupt::Signal;
use fmi2::import::ImportError;
use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Loading an FMU or an FMU call failed.
    #[error(transparent)]
    Import(#[from] ImportError),
    /// The command line, a connections file or an `.ssd` asks for something inconsistent.
    #[error("{0}")]
    Config(String),
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    /// A step was not completed (fmi2Discard without the FMU asking to terminate).
    #[error("FMU {model} (instance `{instance}`): fmi2DoStep from t = {t} s over h = {h} s returned fmi2Discard{}; a fixed-step master cannot redo the step, the run stops here", last_successful.map(|l| format!(" (last successful time {l} s)")).unwrap_or_default())]
    Discarded { model: String, instance: String, t: f64, h: f64, last_successful: Option<f64> },
    /// A signal stopped the experiments before they all finished (each interrupted run kept its results).
    #[error("interrupted by {0}: an experiment not finished has no scenario metrics or figures, and the comparison and metrics.md are not written")]
    Interrupted(Signal),
}

impl Error {
    pub fn config(msg: impl Into<String>) -> Self {
        Self::Config(msg.into())
    }

    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io { path: path.into(), source }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
