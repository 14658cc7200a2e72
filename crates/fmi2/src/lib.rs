//! FMI 2.0 Co-Simulation: the one crate that holds FFI and `unsafe`.
