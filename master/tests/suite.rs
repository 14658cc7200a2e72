//! The integration tests of this crate, as one test binary: each file of `tests/` is a module here (a
//! binary per file would link the crate and its dependencies once per file).
//! `soak.rs` stays its own binary: it measures the process's own memory.

mod common;
mod experiment_metrics;
mod interrupt;
mod meat_file;
mod other_meat;
mod replay;
mod run;
mod scenario;
mod scenario_is_a_run;
