//! FMI 2.0 Co-Simulation for this project: the one crate that holds FFI and `unsafe`.
//!
//! - [`sys`]: the standard's C types and function-pointer types.
//! - [`model_description`]: the content of `modelDescription.xml` as data, its writer and its reader.
//! - [`export`]: what a model implements ([`export::FmuModel`]) and the machinery behind the
//!   [`export_fmu!`] macro that turns it into a complete FMI 2.0 CS binary: the instance state machine,
//!   the logger, value-reference checks, FMU state snapshots and their serialization.
//! - [`import`]: loading a foreign `.fmu` (unzip, parse, dlopen) and a safe typed wrapper around an instance.
//! - [`pack`]: writing a `.fmu` archive.

pub mod export;
pub mod import;
pub mod model_description;
pub mod pack;
pub mod sys;
