//! Writing `modelDescription.xml` from a [`ModelDescription`]. The output is deterministic (no
//! generation date), so the checked-in copies in `modelDescription/` can be compared byte for byte and the
//! GUID can be derived from the content.

use super::{Causality, Initial, ModelDescription, Unknown, Variability, VariableKind};
use std::fmt::Write;

/// Escapes the five XML special characters for use in an attribute value.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            // Attribute-value normalization would turn these into spaces: keep them as references.
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c => out.push(c),
        }
    }
    out
}

/// A Real as the XML writes it: Rust's shortest representation that reads back to the same bits.
pub fn real(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else if x.is_nan() {
        "NaN".to_owned()
    } else if x > 0.0 {
        "INF".to_owned()
    } else {
        "-INF".to_owned()
    }
}

fn attr(out: &mut String, name: &str, value: &str) {
    let _ = write!(out, " {name}=\"{}\"", escape(value));
}

fn opt_attr(out: &mut String, name: &str, value: Option<&str>) {
    if let Some(v) = value {
        attr(out, name, v);
    }
}

fn flag(out: &mut String, name: &str, value: bool) {
    attr(out, name, if value { "true" } else { "false" });
}

pub fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn unknowns(out: &mut String, tag: &str, list: &[Unknown]) {
    if list.is_empty() {
        return;
    }
    let _ = writeln!(out, "    <{tag}>");
    for u in list {
        let _ = write!(out, "      <Unknown index=\"{}\"", u.index);
        if let Some(deps) = &u.dependencies {
            let d: Vec<String> = deps.iter().map(|d| d.to_string()).collect();
            let _ = write!(out, " dependencies=\"{}\"", d.join(" "));
        }
        out.push_str("/>\n");
    }
    let _ = writeln!(out, "    </{tag}>");
}

/// The XML text of a model description.
pub fn to_xml(md: &ModelDescription) -> String {
    let mut o = String::with_capacity(256 + 200 * md.variables.len());
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    o.push_str("<!-- Generated from the variable list in code by crates/fmi2; do not edit by hand. -->\n");
    o.push_str("<fmiModelDescription");
    attr(&mut o, "fmiVersion", &md.fmi_version);
    attr(&mut o, "modelName", &md.model_name);
    attr(&mut o, "guid", &md.guid);
    opt_attr(&mut o, "description", md.description.as_deref());
    opt_attr(&mut o, "author", md.author.as_deref());
    opt_attr(&mut o, "version", md.version.as_deref());
    opt_attr(&mut o, "generationTool", md.generation_tool.as_deref());
    opt_attr(&mut o, "variableNamingConvention", md.variable_naming_convention.as_deref());
    o.push_str(" numberOfEventIndicators=\"0\">\n");

    if let Some(cs) = &md.co_simulation {
        o.push_str("  <CoSimulation");
        attr(&mut o, "modelIdentifier", &cs.model_identifier);
        flag(&mut o, "needsExecutionTool", cs.needs_execution_tool);
        flag(&mut o, "canHandleVariableCommunicationStepSize", cs.can_handle_variable_communication_step_size);
        flag(&mut o, "canInterpolateInputs", cs.can_interpolate_inputs);
        attr(&mut o, "maxOutputDerivativeOrder", &cs.max_output_derivative_order.to_string());
        flag(&mut o, "canRunAsynchronuously", cs.can_run_asynchronuously);
        flag(&mut o, "canBeInstantiatedOnlyOncePerProcess", cs.can_be_instantiated_only_once_per_process);
        flag(&mut o, "canNotUseMemoryManagementFunctions", cs.can_not_use_memory_management_functions);
        flag(&mut o, "canGetAndSetFMUstate", cs.can_get_and_set_fmu_state);
        flag(&mut o, "canSerializeFMUstate", cs.can_serialize_fmu_state);
        flag(&mut o, "providesDirectionalDerivative", cs.provides_directional_derivative);
        o.push_str("/>\n");
    }

    if !md.units.is_empty() {
        o.push_str("  <UnitDefinitions>\n");
        for u in &md.units {
            let _ = writeln!(o, "    <Unit name=\"{}\"/>", escape(u));
        }
        o.push_str("  </UnitDefinitions>\n");
    }

    if !md.log_categories.is_empty() {
        o.push_str("  <LogCategories>\n");
        for (name, desc) in &md.log_categories {
            o.push_str("    <Category");
            attr(&mut o, "name", name);
            opt_attr(&mut o, "description", desc.as_deref());
            o.push_str("/>\n");
        }
        o.push_str("  </LogCategories>\n");
    }

    if let Some(de) = &md.default_experiment {
        o.push_str("  <DefaultExperiment");
        for (name, v) in [
            ("startTime", de.start_time),
            ("stopTime", de.stop_time),
            ("tolerance", de.tolerance),
            ("stepSize", de.step_size),
        ] {
            if let Some(v) = v {
                attr(&mut o, name, &real(v));
            }
        }
        o.push_str("/>\n");
    }

    o.push_str("  <ModelVariables>\n");
    for (i, v) in md.variables.iter().enumerate() {
        let _ = writeln!(o, "    <!-- index {} -->", i + 1);
        o.push_str("    <ScalarVariable");
        attr(&mut o, "name", &v.name);
        attr(&mut o, "valueReference", &v.value_reference.to_string());
        opt_attr(&mut o, "description", v.description.as_deref());
        attr(&mut o, "causality", causality_str(v.causality));
        attr(&mut o, "variability", variability_str(v.variability));
        if let Some(init) = v.initial {
            attr(&mut o, "initial", initial_str(init));
        }
        o.push_str(">\n      ");
        match &v.kind {
            VariableKind::Real { start, unit, min, max } => {
                o.push_str("<Real");
                opt_attr(&mut o, "unit", unit.as_deref());
                if let Some(m) = min {
                    attr(&mut o, "min", &real(*m));
                }
                if let Some(m) = max {
                    attr(&mut o, "max", &real(*m));
                }
                if let Some(s) = start {
                    attr(&mut o, "start", &real(*s));
                }
            }
            VariableKind::Integer { start, min, max } => {
                o.push_str("<Integer");
                for (name, x) in [("min", min), ("max", max), ("start", start)] {
                    if let Some(x) = x {
                        attr(&mut o, name, &x.to_string());
                    }
                }
            }
            VariableKind::Boolean { start } => {
                o.push_str("<Boolean");
                if let Some(s) = start {
                    flag(&mut o, "start", *s);
                }
            }
            VariableKind::String { start } => {
                o.push_str("<String");
                opt_attr(&mut o, "start", start.as_deref());
            }
        }
        o.push_str("/>\n    </ScalarVariable>\n");
    }
    o.push_str("  </ModelVariables>\n");

    o.push_str("  <ModelStructure>\n");
    unknowns(&mut o, "Outputs", &md.model_structure.outputs);
    unknowns(&mut o, "InitialUnknowns", &md.model_structure.initial_unknowns);
    o.push_str("  </ModelStructure>\n");
    o.push_str("</fmiModelDescription>\n");
    o
}
