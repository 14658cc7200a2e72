//! Damped oscillator test FMU.
