//! The integration tests of this crate, as one test binary: each file of `tests/` is a module here (a
//! binary per file would link the crate and its dependencies once per file).

mod cantilever;
mod common;
mod description;
mod meat;
mod modal_decay;
mod modal_file;
mod patch;
