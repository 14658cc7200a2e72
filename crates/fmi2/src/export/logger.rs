//! The FMU side of FMI logging: the host's `fmi2CallbackLogger`, the categories of `<LogCategories>`, and
//! the rules of `fmi2SetDebugLogging`.
//!
//! Messages about a failed call (categories `logStatusWarning` … `logStatusFatal`) are not debug messages:
//! they are sent whatever `loggingOn` says, so that an error is never silent, unless the host switched that
//! category off by name. Debug messages (`logEvents`) are sent only when logging is on for their category
//! or for `logAll`. Every message is passed as `"%s"` plus one NUL-terminated string, so a `%` in a message
//! can never be read as a format directive by the host's variadic logger.

use crate::model_description::LOG_CATEGORIES;
use crate::sys::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};
use std::cell::Cell;
use std::ffi::CString;

/// Index of a category in [`LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events = 0,
    StatusWarning = 1,
    StatusDiscard = 2,
    StatusError = 3,
    StatusFatal = 4,
    All = 5,
}

impl Category {
    /// The category a message of this status belongs to.
    pub fn for_status(status: fmi2Status) -> Self {
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Pending => Self::Events,
            fmi2Status::fmi2Warning => Self::StatusWarning,
            fmi2Status::fmi2Discard => Self::StatusDiscard,
            fmi2Status::fmi2Error => Self::StatusError,
            fmi2Status::fmi2Fatal => Self::StatusFatal,
        }
    }

    fn name(self) -> &'static str {
        LOG_CATEGORIES[self as usize].0
    }
}

/// The host's logger and what it wants to hear.
#[derive(Debug)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; LOG_CATEGORIES.len()],
    /// The messages sent, for the exporter's own tests (a Rust test cannot define the C variadic callback).
    #[cfg(test)]
    captured: Option<std::sync::Arc<std::sync::Mutex<Vec<String>>>>,
}

impl Logger {
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let instance_name = CString::new(instance_name.replace('\0', " ")).unwrap_or_default();
        let mut l = Self {
            callback,
            env,
            instance_name,
            enabled: [true; LOG_CATEGORIES.len()],
            #[cfg(test)]
            captured: None,
        };
        l.set_debug(logging_on);
        l
    }

    /// A logger without a callback that keeps the messages it would send in `sink`.
    #[cfg(test)]
    pub(crate) fn capture(instance_name: &str, sink: std::sync::Arc<std::sync::Mutex<Vec<String>>>) -> Self {
        let mut l = Self::new(None, std::ptr::null_mut(), instance_name, false);
        l.captured = Some(sink);
        l
    }

    fn set_debug(&mut self, on: bool) {
        self.enabled[Category::Events as usize] = on;
        self.enabled[Category::All as usize] = on;
    }

    /// `fmi2SetDebugLogging`: with no categories, debug logging is switched on or off; with categories,
    /// exactly those are switched. An unknown category name is an error (its name is returned).
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.set_debug(logging_on);
            return Ok(());
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => return Err(c.clone()),
            }
        }
        for i in idx {
            self.enabled[i] = logging_on;
        }
        Ok(())
    }

    fn wants(&self, category: Category) -> bool {
        self.enabled[category as usize] || self.enabled[Category::All as usize]
    }

    /// Sends one message if its category is enabled.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.wants(category) {
            return;
        }
        #[cfg(test)]
        if let Some(sink) = &self.captured {
            sink.lock().unwrap_or_else(|e| e.into_inner()).push(message.to_owned());
        }
        let Some(callback) = self.callback else { return };
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        let cat = CString::new(category.name()).unwrap_or_default();
        // SAFETY: the host gave us this callback and environment in fmi2Instantiate and keeps them valid for
        // the instance's lifetime (FMI 2.0 §2.1.5); every pointer passed is a live NUL-terminated string,
        // and the format "%s" consumes exactly the one vararg given.
        unsafe {
            callback(self.env, self.instance_name.as_ptr(), status as i32, cat.as_ptr(), c"%s".as_ptr(), msg.as_ptr());
        }
    }

    /// Logs a message about a call that returns `status`, in the category of that status.
    pub fn status(&self, status: fmi2Status, message: &str) {
        self.log(status, Category::for_status(status), message);
    }

    /// A debug message (category `logEvents`).
    pub fn event(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, Category::Events, message);
    }
}

/// The handle through which a model logs during a call. A warning also raises the call's returned status
/// to fmi2Warning.
pub struct Log<'a> {
    logger: &'a Logger,
    worst: Cell<fmi2Status>,
}

impl<'a> Log<'a> {
    /// A handle on `logger`: the exporter makes one per call; a model's own tests can make one on a logger
    /// without callback (`Logger::new(None, null_mut(), name, false)`) to call the model's methods directly.
    pub fn new(logger: &'a Logger) -> Self {
        Self { logger, worst: Cell::new(fmi2Status::fmi2OK) }
    }

    /// A debug message (shown when debug logging is on).
    pub fn event(&self, message: &str) {
        self.logger.event(message);
    }

    /// A warning: always shown, and the call returns fmi2Warning.
    pub fn warning(&self, message: &str) {
        self.logger.status(fmi2Status::fmi2Warning, message);
        self.worst.set(self.worst.get().max(fmi2Status::fmi2Warning));
    }

    pub(crate) fn worst(&self) -> fmi2Status {
        self.worst.get()
    }
}
