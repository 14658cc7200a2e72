//! `fmu.log`: every message of every FMU, prefixed by its instance name, also echoed on stderr (above the
//! progress bar), and counted per status for the summary.

use crate::error::{Error, Result};
use fmi2::import::LogRecord;
use fmi2::sys::fmi2Status;
use indicatif::ProgressBar;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use std::sync::{Arc, Mutex, PoisonError};

/// Collects the FMUs' log messages: to `fmu.log`, and to stderr without tearing the progress bar.
#[derive(Default)]
pub struct LogHub {
    inner: Mutex<LogInner>,
}

#[derive(Default)]
struct LogInner {
    file: Option<BufWriter<File>>,
    bar: Option<ProgressBar>,
    /// Messages per status (OK, Warning, Discard, Error, Fatal, Pending).
    counts: [u64; 6],
    /// The latest fmi2Error or fmi2Fatal message, as written to fmu.log.
    last_failure: Option<String>,
    quiet: bool,
}

impl LogHub {
    /// A hub writing to `path` (if given); `quiet` keeps OK-status messages off stderr.
    pub fn new(path: Option<&Path>, quiet: bool) -> Result<Arc<LogHub>> {
        let file = match path {
            Some(p) => Some(BufWriter::new(File::create(p).map_err(|e| Error::io(p, e))?)),
            None => None,
        };
        Ok(Arc::new(LogHub { inner: Mutex::new(LogInner { file, quiet, ..LogInner::default() }) }))
    }

    /// Shows stderr messages above this bar.
    pub fn set_bar(&self, bar: ProgressBar) {
        self.inner.lock().unwrap_or_else(PoisonError::into_inner).bar = Some(bar);
    }

    /// The log sink for the instance `component`.
    pub fn sink(self: &Arc<Self>, component: &str) -> impl Fn(LogRecord) + Send + 'static {
        let hub = Arc::clone(self);
        let component = component.to_owned();
        move |r: LogRecord| hub.log(&component, &r)
    }

    fn log(&self, component: &str, r: &LogRecord) {
        let mut inner = self.inner.lock().unwrap_or_else(PoisonError::into_inner);
        let k = r.status as usize;
        if let Some(c) = inner.counts.get_mut(k) {
            *c += 1;
        }
        let category = r.category.as_deref().unwrap_or("-");
        let line = if r.instance == component {
            format!("{component}: [{}] {category}: {}", r.status.name(), r.message)
        } else {
            format!("{component} (FMU calls itself `{}`): [{}] {category}: {}", r.instance, r.status.name(), r.message)
        };
        if let Some(f) = inner.file.as_mut() {
            let _ = writeln!(f, "{line}");
            let _ = f.flush();
        }
        if matches!(r.status, fmi2Status::fmi2Error | fmi2Status::fmi2Fatal) {
            inner.last_failure = Some(line.clone());
        }
        if inner.quiet && r.status == fmi2Status::fmi2OK {
            return;
        }
        match &inner.bar {
            Some(bar) => bar.suspend(|| eprintln!("{line}")),
            None => eprintln!("{line}"),
        }
    }

    /// The latest fmi2Error or fmi2Fatal message of any FMU (`instance: [status] category: message`): why a
    /// call that failed failed, in the FMU's words.
    pub fn last_failure(&self) -> Option<String> {
        self.inner.lock().unwrap_or_else(PoisonError::into_inner).last_failure.clone()
    }

    /// Messages counted per status: OK, Warning, Discard, Error, Fatal, Pending.
    pub fn counts(&self) -> [u64; 6] {
        self.inner.lock().unwrap_or_else(PoisonError::into_inner).counts
    }
}
