//! The co-simulation master: loads any FMI 2.0 Co-Simulation FMUs, connects outputs to inputs (by equal
//! name, a JSON file or an SSP `SystemStructure.ssd`), steps them at one fixed communication interval in
//! Jacobi or Gauss–Seidel order, and records a streaming CSV, a summary JSON and SVG plots.
//!
//! - [`system`]: the FMUs of a run, their instance names, `--set` values.
//! - [`connections`]: which output feeds which input, and the report of what is not connected.
//! - [`ssp`]: reading the components and connections of an SSP `.ssd` file.
//! - [`stepping`]: the signal bus, initialization and the fixed-step loop (`t = t0 + n·h`).
//! - [`results`]: the CSV writer, the summary, the FMU log.
//! - [`plot`]: SVG figures of the recorded variables.
//! - [`scenario`]: the paper's experiments 1 and 2, their metrics (DESIGN §6) and figures (Figs. 7–9).
//! - [`cli`]: the command line (`run`, `info`, `validate`, `bench`, and the no-argument demo).
#![deny(unsafe_code)]

pub mod bench;
pub mod cli;
pub mod connections;
pub mod demo;
pub mod error;
pub mod info;
pub mod plot;
pub mod progress;
pub mod results;
pub mod scenario;
pub mod ssp;
pub mod stepping;
pub mod system;

pub use error::Error;
