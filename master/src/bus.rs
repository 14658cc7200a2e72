//! The bus: the current value of every variable the master reads, one vector per base type. The stepping
//! loop fills it from the FMUs' outputs and sets inputs from it; the CSV writer and the summary read it.

use fmi2::model_description::BaseType;

/// Where a variable's current value lives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Slot {
    pub kind: BaseType,
    pub index: usize,
}

/// The current value of every read variable, by base type.
#[derive(Debug, Default)]
pub struct Bus {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
    pub string: Vec<String>,
}

impl Bus {
    /// A bus of the same shape holding 0, 0, false and "".
    pub fn zeros(&self) -> Bus {
        Bus {
            real: vec![0.0; self.real.len()],
            integer: vec![0; self.integer.len()],
            boolean: vec![false; self.boolean.len()],
            string: vec![String::new(); self.string.len()],
        }
    }

    /// The value at `slot` as a number (Boolean 0/1; a String reads as NaN), for statistics and plots.
    pub fn number(&self, slot: Slot) -> f64 {
        match slot.kind {
            BaseType::Real => self.real.get(slot.index).copied().unwrap_or(f64::NAN),
            BaseType::Integer => self.integer.get(slot.index).map_or(f64::NAN, |&v| f64::from(v)),
            BaseType::Boolean => self.boolean.get(slot.index).map_or(f64::NAN, |&v| f64::from(u8::from(v))),
            BaseType::String => f64::NAN,
        }
    }
}
