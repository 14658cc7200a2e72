//! The importer's errors. Each names the FMU (its file, or its model and instance), and for a failed call the
//! function, the status, the variables involved and the simulation time.

use crate::model_description::read::ReadError;
use crate::sys::fmi2Status;
use std::fmt;
use std::path::PathBuf;

/// Why an FMU could not be loaded or an FMU call failed.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// The `.fmu` file cannot be opened (it does not exist, or is unreadable).
    #[error("FMU {}: cannot open the file: {source}", path.display())]
    Open { path: PathBuf, source: std::io::Error },
    /// The file is not a zip archive, or a broken one.
    #[error("FMU {}: not a zip archive (an .fmu is a zip file): {source}", path.display())]
    NotAZip { path: PathBuf, source: zip::result::ZipError },
    /// An archive entry would be written outside the extraction directory (absolute path or `..`).
    #[error("FMU {}: archive entry {entry:?} points outside the FMU's directory; refusing to extract it", path.display())]
    UnsafeEntry { path: PathBuf, entry: String },
    /// Extracting the archive failed (disk full, permissions, a corrupt entry).
    #[error("FMU {}: extracting the archive: {reason}", path.display())]
    Extract { path: PathBuf, reason: String },
    /// The archive has no `modelDescription.xml` at its root.
    #[error("FMU {}: no modelDescription.xml at the root of the archive", path.display())]
    MissingModelDescription { path: PathBuf },
    /// `modelDescription.xml` is not valid (not UTF-8, not XML, or lacking what the standard requires).
    #[error("FMU {}: modelDescription.xml: {source}", path.display())]
    ModelDescription { path: PathBuf, source: ReadError },
    /// The FMU is not an FMI 2.0 FMU.
    #[error("FMU {} (model {model}): fmiVersion is {version:?}; only FMI 2.0 is supported", path.display())]
    UnsupportedVersion { path: PathBuf, model: String, version: String },
    /// The model description has no `<CoSimulation>` element (e.g. a Model Exchange-only FMU).
    #[error("FMU {} (model {model}): no <CoSimulation> element; only FMI 2.0 Co-Simulation FMUs can be imported", path.display())]
    NotCoSimulation { path: PathBuf, model: String },
    /// There is no binary for this platform.
    #[error(
        "FMU {} (model {model}): missing binary {expected}{}",
        path.display(),
        if platforms.is_empty() { String::from(" (the archive has no binaries at all)") } else { format!(" (the archive has binaries for: {})", platforms.join(", ")) }
    )]
    MissingBinary { path: PathBuf, model: String, expected: String, platforms: Vec<String> },
    /// The FMU binary needs libpython (a pythonfmu FMU), and it could not be found or loaded.
    #[error("FMU {} (model {model}): the binary needs libpython, which could not be loaded: {reason} (set FMI2_LIBPYTHON to its absolute path)", path.display())]
    LibPython { path: PathBuf, model: String, reason: String },
    /// `dlopen` of the FMU binary failed.
    #[error("FMU {} (model {model}): cannot load {binary}: {reason}", path.display())]
    LoadLibrary { path: PathBuf, model: String, binary: String, reason: String },
    /// The binary lacks functions every FMI 2.0 Co-Simulation FMU must export.
    #[error("FMU {} (model {model}): the binary does not export {}", path.display(), missing.join(", "))]
    MissingSymbols { path: PathBuf, model: String, missing: Vec<String> },
    /// An FMU call returned fmi2Discard, fmi2Error, fmi2Fatal or fmi2Pending.
    #[error("{fmu}: {function}{} returned {}{}", Variables(variables), status.name(), At(*time))]
    FmuCall {
        fmu: InstanceLabel,
        function: &'static str,
        status: fmi2Status,
        time: Option<f64>,
        variables: Vec<String>,
    },
    /// `fmi2Instantiate` returned NULL.
    #[error("{fmu}: fmi2Instantiate failed (returned NULL); see the FMU's log messages")]
    InstantiateFailed { fmu: InstanceLabel },
    /// A call on an instance that earlier answered fmi2Fatal: the standard allows no further call.
    #[error("{fmu}: {function} not called: the instance returned fmi2Fatal earlier and is unusable")]
    Poisoned { fmu: InstanceLabel, function: &'static str },
    /// No variable of this name.
    #[error("FMU {fmu}: no variable named `{name}`{}", suggestion.as_ref().map(|s| format!("; did you mean `{s}`?")).unwrap_or_default())]
    UnknownVariable { fmu: String, name: String, suggestion: Option<String> },
    /// An argument the importer cannot pass to the FMU (slices of different lengths, a string with NUL, a
    /// state handle of another instance).
    #[error("{fmu}: {function}: {reason}")]
    InvalidArgument { fmu: InstanceLabel, function: &'static str, reason: String },
}

/// Which instance of which model an error is about.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InstanceLabel {
    /// `modelName` of the FMU.
    pub model: String,
    /// The instance name given to `fmi2Instantiate`.
    pub instance: String,
}

impl fmt::Display for InstanceLabel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "FMU {} (instance `{}`)", self.model, self.instance)
    }
}

/// The variable names of a failed get/set call, at most a few, in parentheses.
struct Variables<'a>(&'a [String]);

impl fmt::Display for Variables<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const SHOWN: usize = 5;
        if self.0.is_empty() {
            return Ok(());
        }
        let shown: Vec<&str> = self.0.iter().take(SHOWN).map(String::as_str).collect();
        write!(f, "({}", shown.join(", "))?;
        if self.0.len() > SHOWN {
            write!(f, ", … {} more", self.0.len() - SHOWN)?;
        }
        write!(f, ")")
    }
}

/// " at t = …" when the time is known.
struct At(Option<f64>);

impl fmt::Display for At {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(t) => write!(f, " at t = {t} s"),
            None => Ok(()),
        }
    }
}
