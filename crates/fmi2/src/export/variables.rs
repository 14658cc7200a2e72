//! Building a model's variable table, and checking it against the rules of FMI 2.0 §2.2.7 before it is
//! written into a model description.

use crate::model_description::{Causality, Initial, ScalarVariable, Variability, VariableKind};
use std::collections::HashSet;

/// Builds the variable list in order, assigning value references 0, 1, 2, … so that a model can map them
/// to its fields with plain arithmetic. Each adder returns the value reference it assigned.
#[derive(Debug, Default)]
pub struct VariableTable {
    vars: Vec<ScalarVariable>,
}

fn opt(s: &str) -> Option<String> {
    Some(s.to_owned()).filter(|s| !s.is_empty())
}

impl VariableTable {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds any variable; the value reference is assigned here.
    pub fn push(
        &mut self,
        name: &str,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        kind: VariableKind,
        description: &str,
    ) -> u32 {
        let vr = self.vars.len() as u32;
        self.vars.push(ScalarVariable {
            name: name.to_owned(),
            value_reference: vr,
            description: opt(description),
            causality,
            variability,
            initial,
            kind,
        });
        vr
    }

    fn real(start: Option<f64>, unit: &str) -> VariableKind {
        VariableKind::Real { start, unit: opt(unit), min: None, max: None }
    }

    /// A fixed Real parameter (set before initialization only).
    pub fn real_parameter(&mut self, name: &str, start: f64, unit: &str, description: &str) -> u32 {
        self.push(name, Causality::Parameter, Variability::Fixed, None, Self::real(Some(start), unit), description)
    }

    /// A tunable Real parameter (may also change between steps).
    pub fn real_tunable(&mut self, name: &str, start: f64, unit: &str, description: &str) -> u32 {
        self.push(name, Causality::Parameter, Variability::Tunable, None, Self::real(Some(start), unit), description)
    }

    /// A continuous Real input.
    pub fn real_input(&mut self, name: &str, start: f64, unit: &str, description: &str) -> u32 {
        self.push(name, Causality::Input, Variability::Continuous, None, Self::real(Some(start), unit), description)
    }

    /// A continuous Real output (initial = calculated).
    pub fn real_output(&mut self, name: &str, unit: &str, description: &str) -> u32 {
        self.push(name, Causality::Output, Variability::Continuous, None, Self::real(None, unit), description)
    }

    /// A discrete Integer output.
    pub fn integer_output(&mut self, name: &str, description: &str) -> u32 {
        let kind = VariableKind::Integer { start: None, min: None, max: None };
        self.push(name, Causality::Output, Variability::Discrete, None, kind, description)
    }

    /// A fixed Integer parameter.
    pub fn integer_parameter(&mut self, name: &str, start: i32, description: &str) -> u32 {
        let kind = VariableKind::Integer { start: Some(start), min: None, max: None };
        self.push(name, Causality::Parameter, Variability::Fixed, None, kind, description)
    }

    /// A discrete Boolean output.
    pub fn boolean_output(&mut self, name: &str, description: &str) -> u32 {
        self.push(
            name,
            Causality::Output,
            Variability::Discrete,
            None,
            VariableKind::Boolean { start: None },
            description,
        )
    }

    /// A fixed Boolean parameter.
    pub fn boolean_parameter(&mut self, name: &str, start: bool, description: &str) -> u32 {
        let kind = VariableKind::Boolean { start: Some(start) };
        self.push(name, Causality::Parameter, Variability::Fixed, None, kind, description)
    }

    /// A fixed String parameter.
    pub fn string_parameter(&mut self, name: &str, start: &str, description: &str) -> u32 {
        let kind = VariableKind::String { start: Some(start.to_owned()) };
        self.push(name, Causality::Parameter, Variability::Fixed, None, kind, description)
    }

    /// Sets `min` and `max` of the Real variable `vr` (the exporter refuses values outside them).
    pub fn with_range(&mut self, vr: u32, lo: Option<f64>, hi: Option<f64>) -> &mut Self {
        if let Some(VariableKind::Real { min, max, .. }) = self.vars.get_mut(vr as usize).map(|v| &mut v.kind) {
            *min = lo;
            *max = hi;
        }
        self
    }

    /// Sets `min` and `max` of the Integer variable `vr` (the exporter refuses values outside them).
    pub fn with_integer_range(&mut self, vr: u32, lo: Option<i32>, hi: Option<i32>) -> &mut Self {
        if let Some(VariableKind::Integer { min, max, .. }) = self.vars.get_mut(vr as usize).map(|v| &mut v.kind) {
            *min = lo;
            *max = hi;
        }
        self
    }

    pub fn len(&self) -> usize {
        self.vars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vars.is_empty()
    }

    pub fn build(self) -> Vec<ScalarVariable> {
        self.vars
    }
}

/// Checks a variable list against the standard's combination rules, naming the first offending variable.
pub fn check(vars: &[ScalarVariable]) -> Result<(), String> {
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in vars {
        let name = &v.name;
        if name.is_empty() {
            return Err("a variable has an empty name".to_owned());
        }
        if !names.insert(name.as_str()) {
            return Err(format!("variable name `{name}` is used twice"));
        }
        if !vrs.insert(v.value_reference) {
            return Err(format!("value reference {} of `{name}` is used twice", v.value_reference));
        }
        let has_start = v.kind.has_start();
        match v.causality {
            Causality::Input | Causality::Parameter if !has_start => {
                return Err(format!("`{name}`: inputs and parameters need a start value"));
            }
            Causality::Input if v.initial.is_some() => {
                return Err(format!("`{name}`: inputs must not have an `initial` attribute"));
            }
            Causality::Parameter if !matches!(v.variability, Variability::Fixed | Variability::Tunable) => {
                return Err(format!("`{name}`: parameters are fixed or tunable"));
            }
            _ => {}
        }
        if v.effective_initial() == Some(Initial::Calculated) && has_start {
            return Err(format!("`{name}`: a calculated variable must not have a start value"));
        }
        if let VariableKind::Real { start: Some(s), min, max, .. } = &v.kind {
            if min.is_some_and(|m| *s < m) || max.is_some_and(|m| *s > m) {
                return Err(format!("`{name}`: start value {s} outside [min, max]"));
            }
        }
    }
    Ok(())
}

/// One Real parameter of a model's parameter struct `P`: its FMI name, unit and description, and how to
/// read and write it. A model keeps a `const` table of these (built with [`real_params!`](crate::real_params))
/// so that its variable table, getters and setters all come from one list.
pub struct RealParam<P> {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    pub get: fn(&P) -> f64,
    pub set: fn(&mut P, f64),
}

/// Builds a `&'static [RealParam<P>]` from lines `"name", "unit", "description", |p| p.field;`.
#[macro_export]
macro_rules! real_params {
    ($params:ty; $( $name:expr, $unit:literal, $desc:literal, |$p:ident| $field:expr ;)*) => {
        &[$( $crate::export::variables::RealParam::<$params> {
            name: $name,
            unit: $unit,
            description: $desc,
            get: |$p: &$params| $field,
            set: |$p: &mut $params, v: f64| $field = v,
        }, )*]
    };
}
