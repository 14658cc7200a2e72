//! Which output feeds which input.
//!
//! By default an input is fed by the output of the same name of another FMU (docs/design.md §4: a controller
//! needs only the plant's names). A connections file replaces that: JSON
//! `{"equal_names": false, "connections": [{"from": "osc.x", "to": "gain.u[1]"}, …]}` (or the bare list;
//! `equal_names: true` adds the equal-name connections for the inputs the list leaves open), or an SSP
//! `.ssd` (read by the `ssp` module). Every endpoint is `INSTANCE.VARIABLE`; a misspelt one gets the nearest name.
//!
//! Checks: source an output, target an input, each input fed at most once, base types equal (Integer to
//! Real is refused too: FMI 2.0 connects equal types only), declared units equal (a unit mismatch is a
//! warning, the values pass unchanged). The report lists the inputs nobody feeds: they keep their start
//! values.

use crate::error::{Error, Result};
use crate::system::{System, VarRef};
use fmi2::model_description::Causality;
use serde::Deserialize;
use std::collections::HashMap;
use std::path::Path;

/// One connection as written in a file.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionSpec {
    pub from: String,
    pub to: String,
}

/// A connections file's content.
#[derive(Debug, Clone, Default, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionsFile {
    /// Also connect equal names for the inputs the list leaves unconnected.
    #[serde(default)]
    pub equal_names: bool,
    pub connections: Vec<ConnectionSpec>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum JsonForm {
    File(ConnectionsFile),
    List(Vec<ConnectionSpec>),
}

/// Reads a JSON connections file.
pub fn read_json(path: &Path) -> Result<ConnectionsFile> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    // Parse once for a precise syntax error; then into one of the two accepted shapes.
    let value: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| Error::config(format!("{}: not valid JSON: {e}", path.display())))?;
    match serde_json::from_value::<JsonForm>(value) {
        Ok(JsonForm::File(f)) => Ok(f),
        Ok(JsonForm::List(connections)) => Ok(ConnectionsFile { equal_names: false, connections }),
        Err(_) => Err(Error::config(format!(
            "{}: expected {{\"connections\": [{{\"from\": \"INSTANCE.OUTPUT\", \"to\": \"INSTANCE.INPUT\"}}, …], \"equal_names\": false}} or the bare list",
            path.display()
        ))),
    }
}

/// A resolved connection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Connection {
    pub from: VarRef,
    pub to: VarRef,
}

/// The connections of a run and what the checks found.
#[derive(Debug, Clone, Default)]
pub struct Connections {
    pub connections: Vec<Connection>,
    /// Inputs nobody feeds (they keep their start values).
    pub unconnected_inputs: Vec<VarRef>,
    /// Unit mismatches and other things worth reading.
    pub warnings: Vec<String>,
}

impl Connections {
    /// Resolves `specs` (or, with `None`, the equal-name default) against the system.
    pub fn build(system: &System, file: Option<&ConnectionsFile>) -> Result<Connections> {
        let mut out = Connections::default();
        let mut fed: HashMap<VarRef, VarRef> = HashMap::new();
        let mut errors = Vec::new();
        if let Some(file) = file {
            for spec in &file.connections {
                match resolve_one(system, spec) {
                    Ok(c) => {
                        if let Some(prev) = fed.get(&c.to) {
                            errors.push(format!(
                                "{} is fed twice: by {} and by {}",
                                system.qualified(c.to),
                                system.qualified(*prev),
                                system.qualified(c.from)
                            ));
                            continue;
                        }
                        check_types(system, c, &mut errors, &mut out.warnings);
                        fed.insert(c.to, c.from);
                        out.connections.push(c);
                    }
                    Err(e) => errors.push(e.to_string()),
                }
            }
        }
        if file.is_none_or(|f| f.equal_names) {
            equal_names(system, &mut fed, &mut out, &mut errors);
        }
        if !errors.is_empty() {
            return Err(Error::config(format!("connections:\n  - {}", errors.join("\n  - "))));
        }
        for (ci, c) in system.components.iter().enumerate() {
            for (vi, v) in c.variables().iter().enumerate() {
                let r = VarRef { component: ci, variable: vi };
                if v.causality == Causality::Input && !fed.contains_key(&r) {
                    out.unconnected_inputs.push(r);
                }
            }
        }
        Ok(out)
    }

    /// A human-readable report (for stderr).
    pub fn report(&self, system: &System) -> String {
        let mut s = format!("{} connection(s)", self.connections.len());
        if self.unconnected_inputs.is_empty() {
            s.push_str(", every input connected");
        } else {
            let names: Vec<String> = self.unconnected_inputs.iter().map(|r| system.qualified(*r)).collect();
            s.push_str(&format!(
                "; {} unconnected input(s) keep their start values: {}",
                names.len(),
                abbreviate(&names, 12)
            ));
        }
        for w in &self.warnings {
            s.push_str(&format!("\nwarning: {w}"));
        }
        s
    }
}

/// At most `n` names, then "… and K more".
pub fn abbreviate(names: &[String], n: usize) -> String {
    if names.len() <= n {
        names.join(", ")
    } else {
        format!("{} … and {} more", names[..n].join(", "), names.len() - n)
    }
}

fn resolve_one(system: &System, spec: &ConnectionSpec) -> Result<Connection> {
    let from =
        system.resolve(spec.from.trim(), false).map_err(|e| Error::config(format!("from `{}`: {e}", spec.from)))?;
    let to = system.resolve(spec.to.trim(), false).map_err(|e| Error::config(format!("to `{}`: {e}", spec.to)))?;
    let (Some(fv), Some(tv)) = (system.variable(from), system.variable(to)) else {
        return Err(Error::config("internal: unresolved variable"));
    };
    if fv.causality != Causality::Output {
        return Err(Error::config(format!(
            "{} → {}: the source is not an output (causality {:?})",
            spec.from, spec.to, fv.causality
        )));
    }
    if tv.causality != Causality::Input {
        return Err(Error::config(format!(
            "{} → {}: the target is not an input (causality {:?})",
            spec.from, spec.to, tv.causality
        )));
    }
    if from.component == to.component {
        return Err(Error::config(format!(
            "{} → {}: an FMU's output cannot feed its own input here (no algebraic loops inside one FMU)",
            spec.from, spec.to
        )));
    }
    Ok(Connection { from, to })
}

fn check_types(system: &System, c: Connection, errors: &mut Vec<String>, warnings: &mut Vec<String>) {
    let (Some(f), Some(t)) = (system.variable(c.from), system.variable(c.to)) else { return };
    let (fb, tb) = (f.kind.base_type(), t.kind.base_type());
    if fb != tb {
        errors.push(format!(
            "{} ({fb:?}) → {} ({tb:?}): type mismatch",
            system.qualified(c.from),
            system.qualified(c.to)
        ));
        return;
    }
    if let (Some(fu), Some(tu)) = (f.kind.unit(), t.kind.unit()) {
        if fu != tu {
            warnings.push(format!(
                "{} [{fu}] → {} [{tu}]: unit mismatch (values are passed unchanged)",
                system.qualified(c.from),
                system.qualified(c.to)
            ));
        }
    }
}

fn equal_names(system: &System, fed: &mut HashMap<VarRef, VarRef>, out: &mut Connections, errors: &mut Vec<String>) {
    // Outputs by name, across components.
    let mut outputs: HashMap<&str, Vec<VarRef>> = HashMap::new();
    for (ci, c) in system.components.iter().enumerate() {
        for (vi, v) in c.variables().iter().enumerate() {
            if v.causality == Causality::Output {
                outputs.entry(v.name.as_str()).or_default().push(VarRef { component: ci, variable: vi });
            }
        }
    }
    for (ci, c) in system.components.iter().enumerate() {
        for (vi, v) in c.variables().iter().enumerate() {
            let to = VarRef { component: ci, variable: vi };
            if v.causality != Causality::Input || fed.contains_key(&to) {
                continue;
            }
            let sources: Vec<VarRef> = outputs
                .get(v.name.as_str())
                .map(|s| s.iter().copied().filter(|s| s.component != ci).collect())
                .unwrap_or_default();
            match sources.as_slice() {
                [] => {}
                [from] => {
                    let conn = Connection { from: *from, to };
                    check_types(system, conn, errors, &mut out.warnings);
                    fed.insert(to, *from);
                    out.connections.push(conn);
                }
                many => errors.push(format!(
                    "input {} has several equal-name sources ({}); write the connections in a file (--connections)",
                    system.qualified(to),
                    many.iter().map(|r| system.qualified(*r)).collect::<Vec<_>>().join(", ")
                )),
            }
        }
    }
}
