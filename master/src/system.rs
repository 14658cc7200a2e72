//! The FMUs of a run: each loaded once and given an instance name, which qualifies its variables on the
//! command line and in files (`plant.cutter.q[1]` is variable `cutter.q[1]` of instance `plant`).
//!
//! Instance names: `--plant` and `--controller` give `plant` and `controller`; a positional FMU is named
//! by `NAME=PATH`, or else by its model identifier (a second FMU with the same identifier gets `_2`, …).
//! Names may not contain `.` or `=`, so a qualified name splits unambiguously at its first dot.

use crate::error::{Error, Result};
use fmi2::import::{names, Fmu};
use fmi2::model_description::{BaseType, ScalarVariable, SetPhase};
use std::path::{Path, PathBuf};

/// One FMU of the run and its instance name.
#[derive(Debug, Clone)]
pub struct Component {
    pub name: String,
    pub fmu: Fmu,
}

impl Component {
    pub fn variables(&self) -> &[ScalarVariable] {
        &self.fmu.model_description().variables
    }

    pub fn model(&self) -> &str {
        &self.fmu.model_description().model_name
    }
}

/// A variable of one component: indices into the run's components and into that FMU's variable list.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarRef {
    pub component: usize,
    pub variable: usize,
}

/// The components of a run, in stepping order (the order matters for Gauss–Seidel).
#[derive(Debug, Clone, Default)]
pub struct System {
    pub components: Vec<Component>,
}

/// Checks an instance name given by the user or a file.
pub fn check_instance_name(name: &str) -> Result<()> {
    if name.is_empty() || name.contains(['.', '=']) || name.chars().any(char::is_whitespace) {
        return Err(Error::config(format!(
            "instance name `{name}` is not allowed: it must be non-empty, without `.`, `=` or spaces"
        )));
    }
    Ok(())
}

impl System {
    /// Loads the FMU at `path` as instance `name` (or one derived from its model identifier).
    pub fn add(&mut self, name: Option<&str>, path: &Path) -> Result<usize> {
        let fmu = Fmu::load(path)?;
        let name = match name {
            Some(n) => {
                check_instance_name(n)?;
                if self.index(n).is_some() {
                    return Err(Error::config(format!(
                        "two FMUs are named `{n}`; give each a different name (NAME=PATH)"
                    )));
                }
                n.to_owned()
            }
            None => {
                let md = fmu.model_description();
                let base: String = md
                    .model_identifier()
                    .unwrap_or(&md.model_name)
                    .chars()
                    .map(|c| if c == '.' || c == '=' || c.is_whitespace() { '_' } else { c })
                    .collect();
                let base = if base.is_empty() { "fmu".to_owned() } else { base };
                let mut name = base.clone();
                let mut k = 2;
                while self.index(&name).is_some() {
                    name = format!("{base}_{k}");
                    k += 1;
                }
                name
            }
        };
        self.components.push(Component { name, fmu });
        Ok(self.components.len() - 1)
    }

    pub fn index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    pub fn names(&self) -> Vec<&str> {
        self.components.iter().map(|c| c.name.as_str()).collect()
    }

    pub fn variable(&self, r: VarRef) -> Option<&ScalarVariable> {
        self.components.get(r.component)?.variables().get(r.variable)
    }

    /// `instance.variable`, as shown to the user and in CSV headers.
    pub fn qualified(&self, r: VarRef) -> String {
        match (self.components.get(r.component), self.variable(r)) {
            (Some(c), Some(v)) => format!("{}.{}", c.name, v.name),
            _ => format!("?{}.{}", r.component, r.variable),
        }
    }

    /// The variable `name` of component `component`, or an error suggesting the nearest name.
    pub fn find_in(&self, component: usize, name: &str) -> Result<VarRef> {
        let c = self.components.get(component).ok_or_else(|| Error::config(format!("no component {component}")))?;
        match c.variables().iter().position(|v| v.name == name) {
            Some(variable) => Ok(VarRef { component, variable }),
            None => {
                let hint = names::suggest(name, c.variables().iter().map(|v| v.name.as_str()))
                    .map(|s| format!("; did you mean `{}.{s}`?", c.name))
                    .unwrap_or_default();
                Err(Error::config(format!(
                    "FMU {} (instance `{}`, {}): no variable named `{name}`{hint}",
                    c.model(),
                    c.name,
                    c.fmu.path().display()
                )))
            }
        }
    }

    /// Resolves `instance.variable`. With `allow_unqualified`, a bare variable name is accepted when exactly
    /// one component has it.
    pub fn resolve(&self, qualified: &str, allow_unqualified: bool) -> Result<VarRef> {
        if let Some((inst, rest)) = qualified.split_once('.') {
            if let Some(c) = self.index(inst) {
                // `plant.cutter.q[1]`: instance `plant`; but a variable literally named `plant.x` of an
                // unqualified lookup is tried below when the instance does not have `rest`.
                match self.find_in(c, rest) {
                    Ok(r) => return Ok(r),
                    Err(e) if !allow_unqualified => return Err(e),
                    Err(e) => {
                        if let Ok(r) = self.resolve_bare(qualified) {
                            return Ok(r);
                        }
                        return Err(e);
                    }
                }
            }
        }
        if allow_unqualified {
            return self.resolve_bare(qualified);
        }
        let inst = qualified.split_once('.').map_or(qualified, |(i, _)| i);
        let hint = names::suggest(inst, self.names()).map(|s| format!("; did you mean `{s}`?")).unwrap_or_default();
        Err(Error::config(format!(
            "`{qualified}`: expected INSTANCE.VARIABLE, and there is no instance `{inst}` (instances: {}){hint}",
            self.names().join(", ")
        )))
    }

    fn resolve_bare(&self, name: &str) -> Result<VarRef> {
        let hits: Vec<VarRef> = self
            .components
            .iter()
            .enumerate()
            .filter_map(|(ci, c)| {
                c.variables().iter().position(|v| v.name == name).map(|vi| VarRef { component: ci, variable: vi })
            })
            .collect();
        match hits.as_slice() {
            [one] => Ok(*one),
            [] => {
                let all: Vec<String> = self
                    .components
                    .iter()
                    .flat_map(|c| c.variables().iter().map(move |v| format!("{}.{}", c.name, v.name)))
                    .collect();
                let bare_hint = self.components.iter().find_map(|c| {
                    names::suggest(name, c.variables().iter().map(|v| v.name.as_str()))
                        .map(|s| format!("{}.{s}", c.name))
                });
                let hint = bare_hint
                    .or_else(|| names::suggest(name, all.iter().map(String::as_str)))
                    .map(|s| format!("; did you mean `{s}`?"))
                    .unwrap_or_default();
                Err(Error::config(format!(
                    "no FMU of this run ({}) has a variable `{name}`{hint}",
                    self.names().join(", ")
                )))
            }
            many => Err(Error::config(format!(
                "`{name}` is a variable of several FMUs ({}); qualify it as INSTANCE.{name}",
                many.iter()
                    .map(|r| self.components.get(r.component).map_or("?", |c| c.name.as_str()))
                    .collect::<Vec<_>>()
                    .join(", ")
            ))),
        }
    }
}

/// A value for `fmi2Set*`, parsed according to the variable's type.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn parse(base: BaseType, text: &str) -> Result<Value, String> {
        let t = text.trim();
        match base {
            BaseType::Real => t.parse::<f64>().map(Value::Real).map_err(|_| format!("`{text}` is not a Real number")),
            BaseType::Integer => {
                t.parse::<i32>().map(Value::Integer).map_err(|_| format!("`{text}` is not a 32-bit Integer"))
            }
            BaseType::Boolean => match t.to_ascii_lowercase().as_str() {
                "true" | "1" => Ok(Value::Boolean(true)),
                "false" | "0" => Ok(Value::Boolean(false)),
                _ => Err(format!("`{text}` is not a Boolean (true, false, 1 or 0)")),
            },
            BaseType::String => Ok(Value::String(text.to_owned())),
        }
    }
}

/// One `--set NAME=VALUE`, resolved.
#[derive(Debug, Clone)]
pub struct Setting {
    pub target: VarRef,
    pub value: Value,
}

/// Parses `NAME=VALUE`; NAME is `INSTANCE.VARIABLE`, or a bare variable name that exactly one FMU has.
pub fn parse_setting(system: &System, text: &str) -> Result<Setting> {
    let Some((name, value)) = text.split_once('=') else {
        return Err(Error::config(format!("--set `{text}`: expected NAME=VALUE (e.g. --set plant.k=400)")));
    };
    let target = system.resolve(name.trim(), true).map_err(|e| Error::config(format!("--set {text}: {e}")))?;
    let var = system.variable(target).ok_or_else(|| Error::config(format!("--set {text}: internal: no variable")))?;
    if !var.settable_in(SetPhase::Instantiated) {
        return Err(Error::config(format!(
            "--set {text}: {} cannot be set before initialization (causality {:?}, variability {:?}{})",
            system.qualified(target),
            var.causality,
            var.variability,
            if var.kind.has_start() { "" } else { ", no start value" }
        )));
    }
    let value = Value::parse(var.kind.base_type(), value).map_err(|e| {
        Error::config(format!("--set {text}: {e} ({} is {:?})", system.qualified(target), var.kind.base_type()))
    })?;
    Ok(Setting { target, value })
}

/// `NAME=PATH` or `PATH` of a positional FMU argument.
pub fn split_named_path(arg: &str) -> (Option<&str>, PathBuf) {
    match arg.split_once('=') {
        Some((name, path)) if !name.is_empty() && !name.contains('/') => (Some(name), PathBuf::from(path)),
        _ => (None, PathBuf::from(arg)),
    }
}
