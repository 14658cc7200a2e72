//! The controller of the meat-cutting cell (Long, Khalil & Martinet, ICAR 2013, §II-D and §III) and its
//! FMI 2.0 Co-Simulation glue (model identifier `controller`).
#![deny(unsafe_code)]

pub mod trajectory;
pub mod vision;
pub mod cutting_robot;
pub mod pulling_robot;
pub mod sequencer;
pub mod controller;
pub mod fmu;

fmi2::export_fmu!(fmu::ControllerFmu);
