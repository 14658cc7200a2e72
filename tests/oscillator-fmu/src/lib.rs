//! Test FMU `oscillator`: a damped harmonic oscillator `m ẍ + c ẋ + k x = F`, exported through
//! `crates/fmi2` to prove the FMI layer before the cell's physics arrives.
//!
//! It integrates with classical RK4 at a fixed internal step (`h_int`, default 1 ms) inside each
//! `fmi2DoStep`, the last sub-step shortened to land on the communication point — the same scheme the
//! plant uses. With F = 0 the closed form is
//! `x(t) = e^{-ζω t} (x0 cos ω_d t + (v0 + ζω x0)/ω_d sin ω_d t)`, ω = √(k/m), ζ = c/(2√(km)), ω_d = ω√(1-ζ²),
//! which the tests compare against (RK4's global error at 1 ms is about 1e-10 here).
//!
//! It carries one variable of each base type so the tests exercise every getter and setter: the Integer
//! output `steps` (internal steps taken), the Boolean output `at_rest`, the String parameter `label`.

#![deny(unsafe_code)]

use fmi2::export::{Context, FmuModel, Log, ModelError, ModelInfo, VariableTable};
use fmi2::model_description::{DefaultExperiment, ScalarVariable};
use serde::{Deserialize, Serialize};

/// The most internal steps one `fmi2DoStep` takes.
const MAX_INTERNAL_STEPS: u64 = 1_000_000;

/// Value references, in the order [`Oscillator::variables`] assigns them.
mod vr {
    pub const M: u32 = 0;
    pub const K: u32 = 1;
    pub const C: u32 = 2;
    pub const X0: u32 = 3;
    pub const V0: u32 = 4;
    pub const H_INT: u32 = 5;
    pub const F: u32 = 6;
    pub const X: u32 = 7;
    pub const V: u32 = 8;
    pub const ENERGY: u32 = 9;
    pub const STEPS: u32 = 10;
    pub const AT_REST: u32 = 11;
    pub const LABEL: u32 = 12;
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Oscillator {
    // Parameters.
    m: f64,
    k: f64,
    c: f64,
    x0: f64,
    v0: f64,
    h_int: f64,
    label: String,
    // Input.
    force: f64,
    // State.
    x: f64,
    v: f64,
    steps: i32,
}

impl Oscillator {
    fn accel(&self, x: f64, v: f64) -> f64 {
        (self.force - self.c * v - self.k * x) / self.m
    }

    /// One classical RK4 step of length `h`.
    fn rk4(&mut self, h: f64) {
        let (x, v) = (self.x, self.v);
        let (k1x, k1v) = (v, self.accel(x, v));
        let (k2x, k2v) = (v + 0.5 * h * k1v, self.accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v));
        let (k3x, k3v) = (v + 0.5 * h * k2v, self.accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v));
        let (k4x, k4v) = (v + h * k3v, self.accel(x + h * k3x, v + h * k3v));
        self.x = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        self.v = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        self.steps = self.steps.wrapping_add(1);
    }

    fn energy(&self) -> f64 {
        0.5 * self.m * self.v * self.v + 0.5 * self.k * self.x * self.x
    }
}

impl FmuModel for Oscillator {
    type State = Self;

    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "oscillator",
            model_name: "oscillator",
            description: "Damped harmonic oscillator m x'' + c x' + k x = F (test FMU of crates/fmi2)",
            author: "meat-cutting-cell developers",
            version: env!("CARGO_PKG_VERSION"),
            needs_resources: false,
            default_experiment: Some(DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(10.0),
                tolerance: None,
                step_size: Some(0.01),
            }),
        }
    }

    fn variables() -> Vec<ScalarVariable> {
        let mut t = VariableTable::new();
        let m = t.real_parameter("m", 1.0, "kg", "Mass");
        t.with_range(m, Some(1e-9), None);
        t.real_parameter(
            "k",
            4.0 * std::f64::consts::PI * std::f64::consts::PI,
            "N/m",
            "Spring stiffness (1 Hz with m = 1)",
        );
        t.real_parameter("c", 0.4, "N.s/m", "Viscous damping");
        t.real_parameter("x0", 1.0, "m", "Initial position");
        t.real_parameter("v0", 0.0, "m/s", "Initial velocity");
        let h = t.real_parameter("h_int", 1e-3, "s", "Internal RK4 step");
        t.with_range(h, Some(1e-9), Some(1.0));
        t.real_input("F", 0.0, "N", "External force");
        t.real_output("x", "m", "Position");
        t.real_output("v", "m/s", "Velocity");
        t.real_output("energy", "J", "Kinetic plus elastic energy");
        t.integer_output("steps", "Internal RK4 steps taken since initialization");
        t.boolean_output("at_rest", "True when |x| and |v| are below 1e-6");
        t.string_parameter("label", "oscillator", "Free text echoed back (exercises String get/set)");
        debug_assert_eq!(t.len() as u32, vr::LABEL + 1);
        t.build()
    }

    fn instantiate(_ctx: &Context) -> Result<Self, String> {
        Ok(Self {
            m: 1.0,
            k: 4.0 * std::f64::consts::PI * std::f64::consts::PI,
            c: 0.4,
            x0: 1.0,
            v0: 0.0,
            h_int: 1e-3,
            label: "oscillator".to_owned(),
            force: 0.0,
            x: 1.0,
            v: 0.0,
            steps: 0,
        })
    }

    fn exit_initialization_mode(&mut self, log: &Log) -> Result<(), ModelError> {
        self.x = self.x0;
        self.v = self.v0;
        self.steps = 0;
        // Finite parameters can still overflow the energy output (k = 1e300, say): refused, not reported as inf.
        if !self.energy().is_finite() {
            return Err(ModelError::error(format!("the energy at x0 = {}, v0 = {} is not finite", self.x, self.v)));
        }
        log.event(&format!("initialized at x = {}, v = {}", self.x, self.v));
        Ok(())
    }

    fn check_step(&self, h: f64) -> Result<(), String> {
        // A bounded number of internal steps per call, so that any step returns in bounded time.
        let n = h / self.h_int;
        if n > MAX_INTERNAL_STEPS as f64 {
            return Err(format!("{n:.3e} internal steps of {} s, more than {MAX_INTERNAL_STEPS}", self.h_int));
        }
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, _log: &Log) -> Result<(), ModelError> {
        // Fixed internal steps, the last one shortened: the number of sub-steps is computed from h, not by
        // accumulating, so the same h always gives the same arithmetic.
        let n = (h / self.h_int - 1e-9).ceil().max(1.0) as u64;
        let full = n - 1;
        for _ in 0..full {
            self.rk4(self.h_int);
        }
        self.rk4(h - full as f64 * self.h_int);
        if !(self.x.is_finite() && self.v.is_finite() && self.energy().is_finite()) {
            return Err(ModelError::error(format!("the state became non-finite (x = {}, v = {})", self.x, self.v)));
        }
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        Ok(match vr {
            vr::M => self.m,
            vr::K => self.k,
            vr::C => self.c,
            vr::X0 => self.x0,
            vr::V0 => self.v0,
            vr::H_INT => self.h_int,
            vr::F => self.force,
            vr::X => self.x,
            vr::V => self.v,
            vr::ENERGY => self.energy(),
            _ => return Err(format!("{vr} is not a Real")),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err("value must be finite".to_owned());
        }
        let slot = match vr {
            vr::M => &mut self.m,
            vr::K => &mut self.k,
            vr::C => &mut self.c,
            vr::X0 => &mut self.x0,
            vr::V0 => &mut self.v0,
            vr::H_INT => &mut self.h_int,
            vr::F => &mut self.force,
            _ => return Err(format!("{vr} is not a settable Real")),
        };
        *slot = value;
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        match vr {
            vr::STEPS => Ok(self.steps),
            _ => Err(format!("{vr} is not an Integer")),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        match vr {
            vr::AT_REST => Ok(self.x.abs() < 1e-6 && self.v.abs() < 1e-6),
            _ => Err(format!("{vr} is not a Boolean")),
        }
    }

    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        match vr {
            vr::LABEL => Ok(self.label.clone()),
            _ => Err(format!("{vr} is not a String")),
        }
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        match vr {
            vr::LABEL => {
                self.label = value.to_owned();
                Ok(())
            }
            _ => Err(format!("{vr} is not a String")),
        }
    }

    fn save_state(&self) -> Self {
        self.clone()
    }

    fn restore_state(&mut self, state: &Self) {
        *self = state.clone();
    }
}

fmi2::export_fmu!(Oscillator);
