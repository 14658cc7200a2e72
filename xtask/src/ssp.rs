//! The SSP 1.0 system description of the cell, `ssp/cell.ssd`, generated from the checked-in model
//! descriptions: one `<ssd:Component>` per FMU with a `<ssd:Connector>` for each of its inputs and outputs
//! (name, kind and base type as in `modelDescription.xml`), and one `<ssd:Connection>` per input, from the
//! output of the same name of another component (the master's default wiring, docs/design.md §4).
//!
//! Every input must have exactly one such output: besides being the cell's contract, an input connector
//! left unconnected is silently wired to the previous input's source by `fmpy.ssp.simulate_ssp` (0.3.32,
//! `get_connections`), so the generator refuses to write one. Outputs nobody reads (the plant's `knife.x`,
//! the controller's `target.x`, …) are declared too, so masters that record connectors record them.

use fmi2::model_description::write::escape;
use fmi2::model_description::{BaseType, Causality, ModelDescription};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The system's name in the generated file.
pub const SYSTEM_NAME: &str = "cell";

/// The components of `ssp/cell.ssd`: instance name and model identifier (`modelDescription/<id>.xml`, and
/// `resources/<id>.fmu` inside an `.ssp` archive).
pub const CELL: &[(&str, &str)] = &[("plant", "plant"), ("controller", "controller")];

/// One component of a generated system.
pub struct SsdComponent<'a> {
    /// Instance name (`startElement`/`endElement`).
    pub name: &'a str,
    /// `source`: the FMU, relative to the `.ssd` (in an `.ssp`, relative to the archive root).
    pub source: &'a str,
    pub md: &'a ModelDescription,
}

/// The names and base types of a component's variables of one causality, in model-description order.
fn io<'a>(c: &SsdComponent<'a>, causality: Causality) -> impl Iterator<Item = (&'a str, BaseType)> {
    c.md.variables.iter().filter(move |v| v.causality == causality).map(|v| (v.name.as_str(), v.kind.base_type()))
}

fn type_element(t: BaseType) -> &'static str {
    match t {
        BaseType::Real => "<ssc:Real/>",
        BaseType::Integer => "<ssc:Integer/>",
        BaseType::Boolean => "<ssc:Boolean/>",
        BaseType::String => "<ssc:String/>",
    }
}

/// The `SystemStructure.ssd` text of the components wired by equal names; deterministic (no date), so a
/// checked-in copy can be compared byte for byte. `origin` names, for the header comment, what it was
/// generated from.
pub fn system_structure(system: &str, components: &[SsdComponent], origin: &str) -> Result<String, String> {
    // Connections, by input: (source component, name, target component).
    let mut connections = Vec::new();
    for (ti, target) in components.iter().enumerate() {
        for (name, t) in io(target, Causality::Input) {
            let sources: Vec<_> = components
                .iter()
                .enumerate()
                .filter(|(si, _)| *si != ti)
                .filter_map(|(_, s)| io(s, Causality::Output).find(|(n, _)| *n == name).map(|(_, st)| (s.name, st)))
                .collect();
            match sources.as_slice() {
                [(source, st)] if *st == t => connections.push((*source, name, target.name)),
                [(source, st)] => return Err(format!("input `{}.{name}` is {t:?} but output `{source}.{name}` is {st:?}", target.name)),
                [] => {
                    return Err(format!(
                        "input `{}.{name}` has no output of the same name in another component (an SSP input connector must be connected)",
                        target.name
                    ))
                }
                many => {
                    let names: Vec<_> = many.iter().map(|(s, _)| format!("{s}.{name}")).collect();
                    return Err(format!("input `{}.{name}` has more than one source: {}", target.name, names.join(", ")));
                }
            }
        }
    }
    // Listed by source component, then in the order of the target's inputs.
    connections.sort_by_key(|(source, _, _)| components.iter().position(|c| c.name == *source));

    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    // A comment may not contain "--", so the command is named without its separator.
    let _ = writeln!(
        x,
        "<!-- Generated from {} by the xtask command `ssp` (xtask/src/ssp.rs); do not edit. -->",
        origin.replace("--", "- -")
    );
    let _ = writeln!(
        x,
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="{}" generationTool="meat-cutting-cell xtask">"#,
        escape(system)
    );
    let _ = writeln!(x, r#"  <ssd:System name="{}">"#, escape(system));
    let _ = writeln!(x, "    <ssd:Elements>");
    for c in components {
        let _ = writeln!(
            x,
            r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="{}">"#,
            escape(c.name),
            escape(c.source)
        );
        let _ = writeln!(x, "        <ssd:Connectors>");
        for (kind, causality) in [("input", Causality::Input), ("output", Causality::Output)] {
            for (name, t) in io(c, causality) {
                let _ = writeln!(
                    x,
                    r#"          <ssd:Connector name="{}" kind="{kind}">{}</ssd:Connector>"#,
                    escape(name),
                    type_element(t)
                );
            }
        }
        let _ = writeln!(x, "        </ssd:Connectors>");
        let _ = writeln!(x, "      </ssd:Component>");
    }
    let _ = writeln!(x, "    </ssd:Elements>");
    let _ = writeln!(x, "    <ssd:Connections>");
    for (source, name, target) in &connections {
        let (s, n, t) = (escape(source), escape(name), escape(target));
        let _ = writeln!(
            x,
            r#"      <ssd:Connection startElement="{s}" startConnector="{n}" endElement="{t}" endConnector="{n}"/>"#
        );
    }
    let _ = writeln!(x, "    </ssd:Connections>");
    let _ = writeln!(x, "  </ssd:System>");
    let _ = writeln!(x, "</ssd:SystemStructureDescription>");
    Ok(x)
}

/// The checked-in system description.
pub fn cell_path() -> PathBuf {
    crate::workspace_root().join("ssp").join("cell.ssd")
}

/// `ssp/cell.ssd` as generated from `modelDescription/plant.xml` and `modelDescription/controller.xml`.
pub fn cell_ssd() -> Result<String, String> {
    let mut mds = Vec::new();
    for (_, id) in CELL {
        let path = crate::workspace_root().join("modelDescription").join(format!("{id}.xml"));
        let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        mds.push(fmi2::model_description::read::parse(&text).map_err(|e| format!("{}: {e}", path.display()))?);
    }
    let sources: Vec<String> = CELL.iter().map(|(_, id)| format!("resources/{id}.fmu")).collect();
    let components: Vec<SsdComponent> = CELL
        .iter()
        .zip(&sources)
        .zip(&mds)
        .map(|(((name, _), source), md)| SsdComponent { name, source, md })
        .collect();
    let origin: Vec<String> = CELL.iter().map(|(_, id)| format!("modelDescription/{id}.xml")).collect();
    system_structure(SYSTEM_NAME, &components, &origin.join(" and "))
}

/// Writes `ssp/cell.ssd`; returns its path.
pub fn write_cell() -> Result<PathBuf, String> {
    let text = cell_ssd()?;
    let path = cell_path();
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Compares `ssp/cell.ssd` with what the model descriptions generate; says how to regenerate it.
pub fn check_cell() -> Result<(), String> {
    let regen = "regenerate it with `cargo run -p xtask -- ssp` and commit the result";
    fmi2::export::check_generated_file(&cell_path(), &cell_ssd()?, "system description", regen)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn md(vars: &str) -> ModelDescription {
        let xml = format!(
            r#"<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" modelName="m" guid="g"><CoSimulation modelIdentifier="m"/><ModelVariables>{vars}</ModelVariables><ModelStructure/></fmiModelDescription>"#
        );
        fmi2::model_description::read::parse(&xml).expect("a valid model description")
    }

    const A: &str = r#"<ScalarVariable name="x[1]" valueReference="0" causality="output"><Real/></ScalarVariable>
        <ScalarVariable name="ok" valueReference="1" causality="output" variability="discrete"><Boolean/></ScalarVariable>
        <ScalarVariable name="u" valueReference="2" causality="input"><Real start="0"/></ScalarVariable>
        <ScalarVariable name="k" valueReference="3" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>"#;

    #[test]
    fn connects_inputs_to_outputs_of_the_same_name() {
        let a = md(A);
        let b =
            md(r#"<ScalarVariable name="x[1]" valueReference="0" causality="input"><Real start="0"/></ScalarVariable>
            <ScalarVariable name="ok" valueReference="1" causality="input"><Boolean start="true"/></ScalarVariable>
            <ScalarVariable name="u" valueReference="2" causality="output"><Real/></ScalarVariable>"#);
        let comps = [
            SsdComponent { name: "a", source: "resources/a.fmu", md: &a },
            SsdComponent { name: "b", source: "resources/b.fmu", md: &b },
        ];
        let text = system_structure("s", &comps, "test -- files").expect("generates");
        assert!(text.contains(r#"<ssd:Connector name="ok" kind="output"><ssc:Boolean/></ssd:Connector>"#), "{text}");
        assert!(!text.contains(r#"name="k""#), "parameters are not connectors");
        let conns: Vec<&str> = text.lines().filter(|l| l.contains("<ssd:Connection ")).map(str::trim).collect();
        assert_eq!(
            conns,
            [
                r#"<ssd:Connection startElement="a" startConnector="x[1]" endElement="b" endConnector="x[1]"/>"#,
                r#"<ssd:Connection startElement="a" startConnector="ok" endElement="b" endConnector="ok"/>"#,
                r#"<ssd:Connection startElement="b" startConnector="u" endElement="a" endConnector="u"/>"#,
            ]
        );
        // What the master reads back is what was meant.
        let ssd = roxmltree::Document::parse(&text).expect("well-formed XML");
        assert_eq!(ssd.descendants().filter(|n| n.has_tag_name("Component")).count(), 2);
    }

    #[test]
    fn refuses_unconnected_ambiguous_and_mistyped_inputs() {
        let a = md(A);
        let alone = [SsdComponent { name: "a", source: "a.fmu", md: &a }];
        assert!(system_structure("s", &alone, "t").unwrap_err().contains("`a.u` has no output of the same name"));
        let b = md(r#"<ScalarVariable name="u" valueReference="0" causality="output"><Integer/></ScalarVariable>"#);
        let typed =
            [SsdComponent { name: "a", source: "a.fmu", md: &a }, SsdComponent { name: "b", source: "b.fmu", md: &b }];
        assert!(system_structure("s", &typed, "t").unwrap_err().contains("is Real but output `b.u` is Integer"));
        let c = md(r#"<ScalarVariable name="u" valueReference="0" causality="output"><Real/></ScalarVariable>"#);
        let two = [
            SsdComponent { name: "a", source: "a.fmu", md: &a },
            SsdComponent { name: "c1", source: "c.fmu", md: &c },
            SsdComponent { name: "c2", source: "c.fmu", md: &c },
        ];
        assert!(system_structure("s", &two, "t").unwrap_err().contains("more than one source: c1.u, c2.u"));
    }
}
