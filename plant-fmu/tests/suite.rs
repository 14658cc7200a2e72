//! The integration tests of this crate, as one test binary: each file of `tests/` is a module here (a
//! binary per file would link the crate and its dependencies once per file).

mod camera;
mod cell;
mod common;
mod corrupt_modal_file;
mod energy_balance;
mod fmu;
mod grasp_spring;
mod meat_file;
mod model_description;
