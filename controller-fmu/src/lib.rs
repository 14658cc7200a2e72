//! The controller of the meat-cutting cell (Long, Khalil & Martinet, ICAR 2013, §II-D and §III) and its
//! FMI 2.0 Co-Simulation glue (model identifier `controller`).
#![deny(unsafe_code)]
// `!(x > 0.0)` is deliberate throughout: it is true for NaN, which must take the safe branch.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod controller;
pub mod cutting_robot;
pub mod feasibility;
pub mod fmu;
pub mod pulling_robot;
pub mod sequencer;
pub mod trajectory;
pub mod vision;

fmi2::export_fmu!(fmu::ControllerFmu);
