//! Data an FMU library builds once and shares between its live instances (its model description, its
//! variable table), freed with the last of them.
//!
//! A `static` would hold it for the life of the process, and a library's statics are never dropped: a host
//! that loads and unloads the library again and again (a study running many points in one process, a test
//! harness) would lose the data's memory at every load. Here the static holds a [`Weak`] only; the
//! instances hold the [`Arc`]. What stays behind when the library is unloaded is the `Weak`'s empty block,
//! the size of `T` itself (its heap contents are freed with the last instance).

use std::sync::{Arc, Mutex, PoisonError, Weak};

pub struct Shared<T> {
    slot: Mutex<Weak<T>>,
}

impl<T> Shared<T> {
    pub const fn new() -> Self {
        Self { slot: Mutex::new(Weak::new()) }
    }

    /// The value the live instances share, or a new one built by `build` when none is alive.
    pub fn get_or_build(&self, build: impl FnOnce() -> T) -> Arc<T> {
        match self.get_or_try_build(|| Ok::<T, std::convert::Infallible>(build())) {
            Ok(t) => t,
            Err(never) => match never {},
        }
    }

    /// As [`Shared::get_or_build`] for a build that can fail; a failure is not kept (the next call builds
    /// again).
    pub fn get_or_try_build<E>(&self, build: impl FnOnce() -> Result<T, E>) -> Result<Arc<T>, E> {
        // A panic while building leaves the slot as it was (empty or dead), so a poisoned lock is usable.
        let mut weak = self.slot.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(t) = weak.upgrade() {
            return Ok(t);
        }
        let t = Arc::new(build()?);
        *weak = Arc::downgrade(&t);
        Ok(t)
    }
}

impl<T> Default for Shared<T> {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    #[test]
    fn built_once_while_alive_and_freed_with_the_last_holder() {
        let shared = Shared::new();
        let builds = Cell::new(0);
        let build = || {
            builds.set(builds.get() + 1);
            vec![1.0_f64; 1000]
        };
        let a = shared.get_or_build(build);
        let b = shared.get_or_build(build);
        assert!(Arc::ptr_eq(&a, &b));
        assert_eq!(builds.get(), 1);
        let weak = Arc::downgrade(&a);
        drop((a, b));
        assert!(weak.upgrade().is_none(), "the data is freed with its last holder");
        let c = shared.get_or_build(build);
        assert_eq!(builds.get(), 2, "a value is built again once none is alive");
        assert_eq!(c.len(), 1000);
    }

    #[test]
    fn a_failed_build_is_not_kept() {
        let shared: Shared<u32> = Shared::new();
        assert_eq!(shared.get_or_try_build(|| Err("bad table")), Err("bad table"));
        assert_eq!(*shared.get_or_try_build(|| Ok::<_, &str>(7)).expect("built"), 7);
    }
}
