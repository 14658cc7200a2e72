//! SIGINT and SIGTERM during a run (docs/design.md §5): the first one is only noted, and the stepping loop,
//! which asks [`requested`] between communication steps, ends the run there and keeps its results; a second
//! one ends the process at once, with the exit status of a process killed by that signal. The command line
//! installs the handlers for `master run` and `master` alone; elsewhere (`info`, `bench`, a library user) the
//! signals keep their default action.

use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::flag;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

/// A signal that interrupts a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Signal {
    /// Ctrl-C.
    #[serde(rename = "SIGINT")]
    Int,
    /// `kill`'s default, and what a batch system or `timeout` sends.
    #[serde(rename = "SIGTERM")]
    Term,
}

impl Signal {
    const ALL: [Signal; 2] = [Signal::Int, Signal::Term];

    fn number(self) -> i32 {
        match self {
            Signal::Int => SIGINT,
            Signal::Term => SIGTERM,
        }
    }

    /// The signal of that number, if it is one of ours (0, none, is not). Cold: off the per-step path.
    #[cold]
    fn from_number(n: usize) -> Option<Signal> {
        match i32::try_from(n) {
            Ok(SIGINT) => Some(Signal::Int),
            Ok(SIGTERM) => Some(Signal::Term),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Signal::Int => "SIGINT",
            Signal::Term => "SIGTERM",
        }
    }

    /// The exit status a shell gives a process ended by this signal: 128 + its number (130, 143).
    pub fn exit_code(self) -> i32 {
        128 + self.number()
    }
}

impl std::fmt::Display for Signal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The number of the signal received (0 until one is), set by the handler.
fn received() -> &'static Arc<AtomicUsize> {
    static RECEIVED: OnceLock<Arc<AtomicUsize>> = OnceLock::new();
    RECEIVED.get_or_init(Arc::default)
}

/// Installs the handlers of SIGINT and SIGTERM, once per process (later calls do nothing: a second set
/// would end the process on the first signal).
pub fn install() -> std::io::Result<()> {
    static INSTALLED: AtomicBool = AtomicBool::new(false);
    if INSTALLED.swap(true, Ordering::SeqCst) {
        return Ok(());
    }
    let armed = Arc::new(AtomicBool::new(false));
    for s in Signal::ALL {
        // Registered first, so it runs before the flag below is set: it exits only on a later signal.
        flag::register_conditional_shutdown(s.number(), s.exit_code(), Arc::clone(&armed))?;
        flag::register(s.number(), Arc::clone(&armed))?;
        flag::register_usize(s.number(), Arc::clone(received()), s.number() as usize)?;
    }
    Ok(())
}

/// The signal that asked the run to stop, if one did: one atomic load, cheap enough for every step.
#[inline]
pub fn requested() -> Option<Signal> {
    match received().load(Ordering::Relaxed) {
        0 => None,
        n => Signal::from_number(n),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signals_map_to_the_shells_exit_codes_and_back() {
        assert_eq!((Signal::Int.exit_code(), Signal::Term.exit_code()), (130, 143));
        for s in Signal::ALL {
            assert_eq!(Signal::from_number(s.number() as usize), Some(s));
            assert_eq!(serde_json::to_value(s).ok(), Some(serde_json::Value::from(s.name())));
        }
        assert_eq!(Signal::from_number(0), None, "0 is no signal received");
        assert_eq!(Signal::from_number(9), None);
    }
}
