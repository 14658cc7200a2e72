//! Receiving an FMU's log messages: the C shim `logger.c` formats the variadic call and hands the text to
//! [`fmi2rs_log_forward`], which passes a [`LogRecord`] to the instance's Rust sink.

use crate::sys::{fmi2ComponentEnvironment, fmi2Status, fmi2String};
use std::ffi::{c_char, c_int, c_void, CStr};
use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// One message an FMU sent through the `fmi2CallbackLogger`.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// The instance name the FMU passed (our own name for the instance if it passed NULL).
    pub instance: String,
    /// The status the FMU attached to the message.
    pub status: fmi2Status,
    /// The log category; `None` when the FMU passed NULL (pythonfmu does).
    pub category: Option<String>,
    /// The formatted message.
    pub message: String,
}

impl fmt::Display for LogRecord {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}] {}", self.status.name(), self.instance)?;
        if let Some(c) = &self.category {
            write!(f, " ({c})")?;
        }
        write!(f, ": {}", self.message)
    }
}

/// Where an instance's log messages go. It runs on the thread that called into the FMU, inside that call.
pub type LogSink = Box<dyn Fn(LogRecord) + Send>;

/// The value of `FMI2RS_ENV_MAGIC` in `logger.c`.
const ENV_MAGIC: u64 = 0x0066_6d69_3272_7321;

type ForwardFn = unsafe extern "C" fn(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// The `componentEnvironment` of one instance. Its first two fields are `struct fmi2rs_env` of `logger.c`.
#[repr(C)]
pub(crate) struct LoggerEnv {
    magic: u64,
    forward: ForwardFn,
    instance_name: String,
    sink: LogSink,
}

impl LoggerEnv {
    /// A boxed environment: its address is what the FMU gets, so it must not move while the instance lives.
    pub(crate) fn new(instance_name: &str, sink: LogSink) -> Box<Self> {
        Box::new(Self { magic: ENV_MAGIC, forward: fmi2rs_log_forward, instance_name: instance_name.to_owned(), sink })
    }
}

extern "C" {
    /// The variadic `fmi2CallbackLogger` of `logger.c`.
    pub(crate) fn fmi2rs_logger(
        env: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: c_int,
        category: fmi2String,
        message: fmi2String,
        ...
    );
    /// `calloc`, as `fmi2CallbackAllocateMemory`.
    pub(crate) fn fmi2rs_calloc(nobj: usize, size: usize) -> *mut c_void;
    /// `free`, as `fmi2CallbackFreeMemory`.
    pub(crate) fn fmi2rs_free(obj: *mut c_void);
}

/// A C string from the FMU as Rust text; `None` for NULL. Invalid UTF-8 is replaced, not refused.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string valid for the duration of the call.
unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-null and NUL-terminated per this function's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// Called by `logger.c` with the formatted message. A panic in the sink is caught here: unwinding into the
/// FMU's C frames would abort the process.
///
/// # Safety
/// `env` points to a live [`LoggerEnv`] (`logger.c` checked its magic number); the strings are NULL or
/// NUL-terminated and valid during the call.
unsafe extern "C" fn fmi2rs_log_forward(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: env is the `LoggerEnv` we passed as componentEnvironment; the instance owns the box and
        // keeps it alive until after fmi2FreeInstance. Only shared access is taken.
        let env = unsafe { &*(env as *const LoggerEnv) };
        // SAFETY: the FMU's strings are NULL or NUL-terminated for the duration of the logger call.
        let (instance, category, message) = unsafe { (text(instance_name), text(category), text(message)) };
        (env.sink)(LogRecord {
            instance: instance.unwrap_or_else(|| env.instance_name.clone()),
            status: fmi2Status::from_raw(status),
            category,
            message: message.unwrap_or_default(),
        });
    }));
    if outcome.is_err() {
        eprintln!("fmi2: a log sink panicked; the message was dropped");
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    #[test]
    fn the_c_shim_formats_and_forwards() {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let s = Arc::clone(&seen);
        let env = LoggerEnv::new("fallback", Box::new(move |r| s.lock().map(|mut v| v.push(r)).unwrap_or(())));
        let p = &*env as *const LoggerEnv as *mut c_void;
        let long = "x".repeat(5000);
        let long_c = std::ffi::CString::new(long.clone()).expect("no NUL");
        // SAFETY: p is a live LoggerEnv; every string is NUL-terminated; the formats match their arguments.
        unsafe {
            fmi2rs_logger(
                p,
                c"inst".as_ptr(),
                1,
                c"logEvents".as_ptr(),
                c"t=%g n=%d %s".as_ptr(),
                0.5f64,
                3 as c_int,
                c"ok".as_ptr(),
            );
            fmi2rs_logger(p, std::ptr::null(), 3, std::ptr::null(), c"%s".as_ptr(), long_c.as_ptr());
            fmi2rs_logger(p, c"inst".as_ptr(), 0, std::ptr::null(), std::ptr::null());
        }
        let seen = seen.lock().expect("not poisoned");
        assert_eq!(seen.len(), 3);
        assert_eq!(
            seen[0],
            LogRecord {
                instance: "inst".into(),
                status: fmi2Status::fmi2Warning,
                category: Some("logEvents".into()),
                message: "t=0.5 n=3 ok".into()
            }
        );
        assert_eq!(seen[1].instance, "fallback");
        assert_eq!(seen[1].category, None);
        assert_eq!(seen[1].message, long, "longer than the shim's stack buffer");
        assert_eq!(seen[2].message, "");
    }

    #[test]
    fn a_panicking_sink_does_not_unwind_into_c() {
        let env = LoggerEnv::new("p", Box::new(|_| panic!("sink bug")));
        let p = &*env as *const LoggerEnv as *mut c_void;
        // SAFETY: as above; the panic is caught in fmi2rs_log_forward.
        unsafe { fmi2rs_logger(p, c"p".as_ptr(), 0, c"c".as_ptr(), c"m".as_ptr()) };
    }

    #[test]
    fn a_foreign_environment_is_refused_by_the_shim() {
        let not_ours = [0u64; 4];
        // SAFETY: the shim only reads the first 16 bytes of env, which exist; the magic check fails.
        unsafe {
            fmi2rs_logger(not_ours.as_ptr() as *mut c_void, c"x".as_ptr(), 0, c"c".as_ptr(), c"m".as_ptr());
            fmi2rs_logger(std::ptr::null_mut(), c"x".as_ptr(), 0, c"c".as_ptr(), c"m".as_ptr());
        }
    }
}
