//! SSP 1.0 `SystemStructure.ssd`: the components (`<ssd:Component name=… source=…>`) and the connections
//! (`<ssd:Connection startElement startConnector endElement endConnector>`) of one flat system. Elements
//! are matched by local name, so the namespace prefix does not matter; what the master does not use
//! (geometry, signal dictionaries, units) is ignored. Not supported, and said so: nested systems,
//! connections to the system's own connectors, parameter bindings (use `--set`).

use crate::connections::{ConnectionSpec, ConnectionsFile};
use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// One `<Component>`: its name and its FMU, resolved against the `.ssd`'s folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SsdComponent {
    pub name: String,
    pub source: PathBuf,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ssd {
    pub system_name: String,
    pub components: Vec<SsdComponent>,
    pub connections: ConnectionsFile,
    pub warnings: Vec<String>,
}

/// Reads an `.ssd` file.
pub fn read(path: &Path) -> Result<Ssd> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let base = path.parent().unwrap_or(Path::new("."));
    parse(&text, base).map_err(|e| Error::config(format!("{}: {e}", path.display())))
}

/// Parses `.ssd` text; component sources are resolved against `base`.
pub fn parse(text: &str, base: &Path) -> Result<Ssd, String> {
    let doc = roxmltree::Document::parse(text).map_err(|e| format!("not valid XML: {e}"))?;
    let root = doc.root_element();
    if root.tag_name().name() != "SystemStructureDescription" {
        return Err(format!("root element is <{}>, expected <ssd:SystemStructureDescription>", root.tag_name().name()));
    }
    let system =
        root.children().find(|n| n.is_element() && n.tag_name().name() == "System").ok_or("no <ssd:System> element")?;
    let system_name = system.attribute("name").unwrap_or("system").to_owned();
    let mut ssd =
        Ssd { system_name, components: Vec::new(), connections: ConnectionsFile::default(), warnings: Vec::new() };
    for child in system.children().filter(|n| n.is_element()) {
        match child.tag_name().name() {
            "Elements" => {
                for e in child.children().filter(|n| n.is_element()) {
                    match e.tag_name().name() {
                        "Component" => {
                            let line = doc.text_pos_at(e.range().start).row;
                            let name = e.attribute("name").ok_or(format!("line {line}: <Component> without name"))?;
                            let source = e
                                .attribute("source")
                                .ok_or(format!("line {line}: component `{name}` has no source"))?;
                            if let Some(t) = e.attribute("type") {
                                if t != "application/x-fmu-sharedlibrary" {
                                    return Err(format!("line {line}: component `{name}` has type {t}; only FMUs (application/x-fmu-sharedlibrary) are supported"));
                                }
                            }
                            let source = source.strip_prefix("file://").unwrap_or(source);
                            let source =
                                if Path::new(source).is_absolute() { PathBuf::from(source) } else { base.join(source) };
                            if e.children().any(|n| n.is_element() && n.tag_name().name() == "ParameterBindings") {
                                ssd.warnings
                                    .push(format!("component `{name}`: parameter bindings are ignored (use --set)"));
                            }
                            ssd.components.push(SsdComponent { name: name.to_owned(), source });
                        }
                        "System" => return Err("nested systems are not supported".into()),
                        other => ssd.warnings.push(format!("element <{other}> ignored")),
                    }
                }
            }
            "Connections" => {
                for c in child.children().filter(|n| n.is_element() && n.tag_name().name() == "Connection") {
                    let line = doc.text_pos_at(c.range().start).row;
                    let attr = |a: &str| c.attribute(a);
                    let (Some(se), Some(sc), Some(ee), Some(ec)) =
                        (attr("startElement"), attr("startConnector"), attr("endElement"), attr("endConnector"))
                    else {
                        return Err(format!(
                            "line {line}: <Connection> without startElement/endElement: connections to the system's own connectors are not supported"
                        ));
                    };
                    ssd.connections
                        .connections
                        .push(ConnectionSpec { from: format!("{se}.{sc}"), to: format!("{ee}.{ec}") });
                }
            }
            "ParameterBindings" => ssd.warnings.push("system parameter bindings are ignored (use --set)".into()),
            _ => {}
        }
    }
    Ok(ssd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_components_and_connections() {
        let text = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="chain">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="osc" type="application/x-fmu-sharedlibrary" source="resources/oscillator.fmu"/>
      <ssd:Component name="gain" source="/abs/wide.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="osc" startConnector="x" endElement="gain" endConnector="u[1]"/>
      <ssd:Connection startElement="gain" startConnector="y[1]" endElement="osc" endConnector="F"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>"#;
        let ssd = parse(text, Path::new("/base")).expect("parses");
        assert_eq!(
            ssd.components[0],
            SsdComponent { name: "osc".into(), source: "/base/resources/oscillator.fmu".into() }
        );
        assert_eq!(ssd.components[1].source, PathBuf::from("/abs/wide.fmu"));
        assert_eq!(ssd.connections.connections[1], ConnectionSpec { from: "gain.y[1]".into(), to: "osc.F".into() });
        assert!(!ssd.connections.equal_names);
    }

    #[test]
    fn reads_the_cells_checked_in_ssd() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../ssp/cell.ssd");
        let ssd = read(&path).expect("ssp/cell.ssd reads");
        let names: Vec<_> = ssd.components.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["plant", "controller"]);
        assert!(ssd.components[0].source.ends_with("ssp/resources/plant.fmu"), "{:?}", ssd.components[0].source);
        assert!(ssd.warnings.is_empty(), "{:?}", ssd.warnings);
        let c = &ssd.connections.connections;
        assert!(
            c.iter().all(|k| k.from.split_once('.').map(|(_, v)| v) == k.to.split_once('.').map(|(_, v)| v)),
            "equal names"
        );
        assert!(c.iter().any(|k| k.from == "plant.link[130].intact" && k.to == "controller.link[130].intact"));
        assert!(c.iter().any(|k| k.from == "controller.puller.tau[7]" && k.to == "plant.puller.tau[7]"));
    }

    #[test]
    fn refuses_what_it_cannot_do() {
        assert!(parse("<a/>", Path::new(".")).unwrap_err().contains("root element"));
        let ext = r#"<SystemStructureDescription><System><Connections><Connection startConnector="x" endElement="b" endConnector="u"/></Connections></System></SystemStructureDescription>"#;
        assert!(parse(ext, Path::new(".")).unwrap_err().contains("own connectors"));
    }
}
