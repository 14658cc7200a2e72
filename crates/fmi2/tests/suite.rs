//! The integration tests of this crate, as one test binary: each file of `tests/` is a module here (a
//! binary per file would link the crate and its dependencies once per file).
//! `soak.rs` and `fuzz_state_machine.rs` stay their own binaries: the one measures the process's own memory, the other runs long under a flag.

mod exported_abi;
mod import_errors;
mod import_model_descriptions;
mod import_oscillator;
mod import_pythonfmu;
