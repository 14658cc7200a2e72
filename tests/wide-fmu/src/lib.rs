//! Benchmark FMU `wide`: 300 Real inputs `u[1..300]` and 300 Real outputs `y[1..300]`, with
//! `y = gain · u` after each step. Its own work is negligible, so a master's loop over it (set all inputs,
//! doStep, get all outputs) measures the master's and the FMI layer's overhead — the size of the cell's
//! exchange (about 600 variables).

#![deny(unsafe_code)]

use fmi2::export::{Context, FmuModel, Log, ModelError, ModelInfo, VariableTable};
use fmi2::model_description::ScalarVariable;
use serde::{Deserialize, Serialize};

pub const N: usize = 300;
const GAIN: u32 = 0;
const U0: u32 = 1;
const Y0: u32 = U0 + N as u32;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Wide {
    gain: f64,
    u: Vec<f64>,
    y: Vec<f64>,
}

impl FmuModel for Wide {
    type State = Self;

    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "wide",
            model_name: "wide",
            description: "300 inputs, 300 outputs, y = gain * u (benchmark FMU of crates/fmi2)",
            author: "meat-cutting-cell developers",
            version: env!("CARGO_PKG_VERSION"),
            needs_resources: false,
            default_experiment: None,
        }
    }

    fn variables() -> Vec<ScalarVariable> {
        let mut t = VariableTable::new();
        t.real_parameter("gain", 1.0, "", "Output gain");
        for i in 1..=N {
            t.real_input(&format!("u[{i}]"), 0.0, "", "Input");
        }
        for i in 1..=N {
            t.real_output(&format!("y[{i}]"), "", "gain * u[i] after the last step");
        }
        t.build()
    }

    fn instantiate(_ctx: &Context) -> Result<Self, String> {
        Ok(Self { gain: 1.0, u: vec![0.0; N], y: vec![0.0; N] })
    }

    fn do_step(&mut self, _t: f64, _h: f64, _log: &Log) -> Result<(), ModelError> {
        for (y, u) in self.y.iter_mut().zip(&self.u) {
            *y = self.gain * u;
        }
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        let i = vr as usize;
        match vr {
            GAIN => Ok(self.gain),
            _ if vr < Y0 => self.u.get(i - U0 as usize).copied().ok_or_else(|| format!("{vr}?")),
            _ => self.y.get(i - Y0 as usize).copied().ok_or_else(|| format!("{vr}?")),
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        match vr {
            GAIN => self.gain = value,
            _ => *self.u.get_mut(vr as usize - U0 as usize).ok_or_else(|| format!("{vr}?"))? = value,
        }
        Ok(())
    }

    fn save_state(&self) -> Self {
        self.clone()
    }

    fn restore_state(&mut self, state: &Self) {
        *self = state.clone();
    }
}

fmi2::export_fmu!(Wide);
