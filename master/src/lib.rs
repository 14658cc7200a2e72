//! The co-simulation master: loads any FMI 2.0 Co-Simulation FMUs, connects outputs to inputs (by equal
//! name, a JSON file or an SSP `SystemStructure.ssd`), steps them at one fixed communication interval in
//! Jacobi or Gauss–Seidel order, and records a streaming CSV, a summary JSON and SVG plots.
//!
//! Each module uses only those listed above it:
//! - [`interrupt`]: SIGINT and SIGTERM, noted for the stepping loop to stop between steps.
//! - [`error`]: the master's error type.
//! - [`system`]: the FMUs of a run, their instance names, `--set` values.
//! - [`connections`]: which output feeds which input, and the report of what is not connected.
//! - [`ssp`]: reading the components and connections of an SSP `.ssd` file.
//! - [`bus`]: the current value of every variable read, by base type.
//! - [`fmu_log`]: `fmu.log`, the FMUs' messages.
//! - [`csv`]: `results.csv`, the recorded variables row by row.
//! - [`plot`]: SVG figures of the recorded variables.
//! - [`replay`]: `replay.glb` and `replay.html`, the run in 3-D, from its rows and the plant's modal file.
//! - [`progress`]: the progress bar.
//! - [`stepping`]: initialization and the fixed-step loop (`t = t0 + n·h`), the inputs set when they change.
//! - [`summary`]: `summary.json`, its schema.
//! - [`args`]: the options of a run and of the FMUs it loads ([`args::load_system`]).
//! - [`run`]: one run, from the options to the files in its output folder.
//! - [`scenario`]: the paper's experiments 1 and 2, their metrics (docs/design.md §6) and figures (Figs. 7–9).
//! - [`demo`]: the no-argument run; builds and packs the FMUs it needs.
//! - [`info`]: `master info` and `master validate`.
//! - [`bench`]: `master bench`, the per-step overhead.
//! - [`cli`]: the command line: parses and dispatches.
#![deny(unsafe_code)]

pub mod args;
pub mod bench;
pub mod bus;
pub mod cli;
pub mod connections;
pub mod csv;
pub mod demo;
pub mod error;
pub mod fmu_log;
pub mod info;
pub mod interrupt;
pub mod plot;
pub mod progress;
pub mod replay;
pub mod run;
pub mod scenario;
pub mod ssp;
pub mod stepping;
pub mod summary;
pub mod system;

pub use error::Error;
