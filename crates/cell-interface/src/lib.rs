//! The facts of the meat-cutting cell that the plant, the controller and the master share, each written
//! once (docs/design.md §4): the FMUs' variable names ([`names`]), the 13 × 10 aponeurosis link grid
//! ([`grid`]), the passage depths of the paper's Table II ([`passages`]) and the controller's phases
//! ([`Phase`]). A change made here reaches every crate; a crate that spelled a name itself would not
//! follow it, so a workspace test fails when one does (`xtask/tests/source_rules.rs`).
#![forbid(unsafe_code)]

pub mod grid;
pub mod names;
pub mod passages;
mod phase;

pub use phase::Phase;
