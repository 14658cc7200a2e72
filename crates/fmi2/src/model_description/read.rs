//! Reading `modelDescription.xml` into a [`ModelDescription`] with a real XML parser (`roxmltree`).
//!
//! The reader is lenient where the standard allows variety and strict where the importer depends on a
//! value: unknown elements and attributes (vendor annotations, `author`, `displayUnit`, `<Derivatives>`,
//! `<ModelExchange>`, …) are ignored; a missing required attribute is an error that names the attribute
//! and, for a variable, the variable. Attributes a variable inherits from its `declaredType`
//! (`<TypeDefinitions>`) are resolved here, the variable's own attributes taking precedence
//! (FMI 2.0 §2.2.3). `Enumeration` variables are read as Integer (they are set and got with
//! `fmi2SetInteger`/`fmi2GetInteger`).

use super::{
    Causality, CoSimulation, DefaultExperiment, Initial, ModelDescription, ModelStructure, ScalarVariable, Unknown,
    Variability, VariableKind,
};
use roxmltree::{Document, Node};
use std::collections::HashMap;
use std::str::FromStr;

/// Why a model description could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The text is not well-formed XML.
    #[error("not well-formed XML: {0}")]
    Xml(#[from] roxmltree::Error),
    /// The root element is not `<fmiModelDescription>`.
    #[error("the root element is <{0}>, expected <fmiModelDescription>")]
    Root(String),
    /// A required attribute is absent. `context` names the element, and for a variable its index and name.
    #[error("{context}: missing required attribute `{attribute}`")]
    MissingAttribute { context: String, attribute: &'static str },
    /// An attribute's value cannot be read as what the standard says it is.
    #[error("{context}: attribute `{attribute}` = {value:?} is not {expected}")]
    InvalidAttribute { context: String, attribute: &'static str, value: String, expected: &'static str },
    /// A `<ScalarVariable>` has none of `<Real>`, `<Integer>`, `<Boolean>`, `<String>`, `<Enumeration>`.
    #[error("{context}: no type element (Real, Integer, Boolean, String or Enumeration)")]
    MissingType { context: String },
}

/// Parses the text of a `modelDescription.xml` (FMI 2.0).
pub fn parse(xml: &str) -> Result<ModelDescription, ReadError> {
    let doc = Document::parse(xml)?;
    let root = doc.root_element();
    if root.tag_name().name() != "fmiModelDescription" {
        return Err(ReadError::Root(root.tag_name().name().to_owned()));
    }
    let ctx = || "<fmiModelDescription>".to_owned();
    let type_definitions = child(root, "TypeDefinitions").map(read_type_definitions).unwrap_or_default();

    let co_simulation = child(root, "CoSimulation").map(read_co_simulation).transpose()?;
    let units = child(root, "UnitDefinitions")
        .map(|u| children(u, "Unit").filter_map(|n| n.attribute("name").map(str::to_owned)).collect())
        .unwrap_or_default();
    let log_categories = match child(root, "LogCategories") {
        Some(lc) => children(lc, "Category")
            .map(|n| {
                let name = required(n, "name", || "<LogCategories>/<Category>".to_owned())?;
                Ok((name.to_owned(), n.attribute("description").map(str::to_owned)))
            })
            .collect::<Result<_, ReadError>>()?,
        None => Vec::new(),
    };
    let default_experiment = child(root, "DefaultExperiment")
        .map(|n| {
            let c = || "<DefaultExperiment>".to_owned();
            Ok::<_, ReadError>(DefaultExperiment {
                start_time: optional(n, "startTime", c)?,
                stop_time: optional(n, "stopTime", c)?,
                tolerance: optional(n, "tolerance", c)?,
                step_size: optional(n, "stepSize", c)?,
            })
        })
        .transpose()?;
    let variables = match child(root, "ModelVariables") {
        Some(mv) => children(mv, "ScalarVariable")
            .enumerate()
            .map(|(i, n)| read_variable(n, i + 1, &type_definitions))
            .collect::<Result<_, _>>()?,
        None => Vec::new(),
    };
    let model_structure = match child(root, "ModelStructure") {
        Some(ms) => ModelStructure {
            outputs: read_unknowns(ms, "Outputs")?,
            initial_unknowns: read_unknowns(ms, "InitialUnknowns")?,
        },
        None => ModelStructure::default(),
    };

    Ok(ModelDescription {
        fmi_version: required(root, "fmiVersion", ctx)?.to_owned(),
        model_name: required(root, "modelName", ctx)?.to_owned(),
        guid: required(root, "guid", ctx)?.to_owned(),
        description: root.attribute("description").map(str::to_owned),
        author: root.attribute("author").map(str::to_owned),
        version: root.attribute("version").map(str::to_owned),
        generation_tool: root.attribute("generationTool").map(str::to_owned),
        variable_naming_convention: root.attribute("variableNamingConvention").map(str::to_owned),
        co_simulation,
        units,
        log_categories,
        default_experiment,
        variables,
        model_structure,
    })
}

/// The first child element with this (local) name.
fn child<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    node.children().find(|n| n.is_element() && n.tag_name().name() == name)
}

/// All child elements with this (local) name.
fn children<'a, 'i: 'a>(node: Node<'a, 'i>, name: &'a str) -> impl Iterator<Item = Node<'a, 'i>> + 'a {
    node.children().filter(move |n| n.is_element() && n.tag_name().name() == name)
}

fn required<'a>(
    node: Node<'a, '_>,
    attribute: &'static str,
    context: impl Fn() -> String,
) -> Result<&'a str, ReadError> {
    node.attribute(attribute).ok_or_else(|| ReadError::MissingAttribute { context: context(), attribute })
}

/// A value type as the XML Schema spells it (`xs:double`, `xs:int`, `xs:boolean`, `xs:unsignedInt`).
trait XsValue: Sized {
    const EXPECTED: &'static str;
    fn read(s: &str) -> Option<Self>;
}

impl XsValue for f64 {
    const EXPECTED: &'static str = "a real number";
    fn read(s: &str) -> Option<Self> {
        // xs:double spells infinity INF; Rust's parser accepts that and also inf/infinity/NaN.
        f64::from_str(s.trim()).ok()
    }
}

impl XsValue for i32 {
    const EXPECTED: &'static str = "a 32-bit integer";
    fn read(s: &str) -> Option<Self> {
        i32::from_str(s.trim()).ok()
    }
}

impl XsValue for u32 {
    const EXPECTED: &'static str = "an unsigned 32-bit integer";
    fn read(s: &str) -> Option<Self> {
        u32::from_str(s.trim()).ok()
    }
}

impl XsValue for bool {
    const EXPECTED: &'static str = "a boolean (true, false, 1 or 0)";
    fn read(s: &str) -> Option<Self> {
        match s.trim() {
            "true" | "1" => Some(true),
            "false" | "0" => Some(false),
            _ => None,
        }
    }
}

fn optional<T: XsValue>(
    node: Node,
    attribute: &'static str,
    context: impl Fn() -> String,
) -> Result<Option<T>, ReadError> {
    match node.attribute(attribute) {
        None => Ok(None),
        Some(s) => T::read(s).map(Some).ok_or_else(|| ReadError::InvalidAttribute {
            context: context(),
            attribute,
            value: s.to_owned(),
            expected: T::EXPECTED,
        }),
    }
}

fn flag(node: Node, attribute: &'static str, context: impl Fn() -> String) -> Result<bool, ReadError> {
    Ok(optional(node, attribute, context)?.unwrap_or(false))
}

fn read_co_simulation(n: Node) -> Result<CoSimulation, ReadError> {
    let c = || "<CoSimulation>".to_owned();
    Ok(CoSimulation {
        model_identifier: required(n, "modelIdentifier", c)?.to_owned(),
        needs_execution_tool: flag(n, "needsExecutionTool", c)?,
        can_handle_variable_communication_step_size: flag(n, "canHandleVariableCommunicationStepSize", c)?,
        can_interpolate_inputs: flag(n, "canInterpolateInputs", c)?,
        max_output_derivative_order: optional(n, "maxOutputDerivativeOrder", c)?.unwrap_or(0),
        can_run_asynchronuously: flag(n, "canRunAsynchronuously", c)?,
        can_be_instantiated_only_once_per_process: flag(n, "canBeInstantiatedOnlyOncePerProcess", c)?,
        can_not_use_memory_management_functions: flag(n, "canNotUseMemoryManagementFunctions", c)?,
        can_get_and_set_fmu_state: flag(n, "canGetAndSetFMUstate", c)?,
        can_serialize_fmu_state: flag(n, "canSerializeFMUstate", c)?,
        provides_directional_derivative: flag(n, "providesDirectionalDerivative", c)?,
    })
}

/// The attributes a `<SimpleType>` gives the variables that declare it; unreadable values are ignored here
/// (they would only matter through a variable, which then falls back to its own attributes).
#[derive(Debug, Clone, Default)]
struct SimpleType {
    unit: Option<String>,
    min: Option<String>,
    max: Option<String>,
}

fn read_type_definitions(n: Node) -> HashMap<String, SimpleType> {
    let mut types = HashMap::new();
    for st in children(n, "SimpleType") {
        let Some(name) = st.attribute("name") else { continue };
        // The type element is the SimpleType's only element child: Real, Integer, Boolean, String, Enumeration.
        let Some(ty) = st.children().find(|c| c.is_element()) else { continue };
        types.insert(
            name.to_owned(),
            SimpleType {
                unit: ty.attribute("unit").map(str::to_owned),
                min: ty.attribute("min").map(str::to_owned),
                max: ty.attribute("max").map(str::to_owned),
            },
        );
    }
    types
}

fn causality(s: &str) -> Option<Causality> {
    Some(match s {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => Causality::Independent,
        _ => return None,
    })
}

fn variability(s: &str) -> Option<Variability> {
    Some(match s {
        "constant" => Variability::Constant,
        "fixed" => Variability::Fixed,
        "tunable" => Variability::Tunable,
        "discrete" => Variability::Discrete,
        "continuous" => Variability::Continuous,
        _ => return None,
    })
}

fn initial(s: &str) -> Option<Initial> {
    Some(match s {
        "exact" => Initial::Exact,
        "approx" => Initial::Approx,
        "calculated" => Initial::Calculated,
        _ => return None,
    })
}

/// Reads an enumerated attribute with its default when absent.
fn enumerated<T>(
    node: Node,
    attribute: &'static str,
    expected: &'static str,
    parse: fn(&str) -> Option<T>,
    context: &impl Fn() -> String,
) -> Result<Option<T>, ReadError> {
    match node.attribute(attribute) {
        None => Ok(None),
        Some(s) => parse(s).map(Some).ok_or_else(|| ReadError::InvalidAttribute {
            context: context(),
            attribute,
            value: s.to_owned(),
            expected,
        }),
    }
}

fn read_variable(n: Node, index: usize, types: &HashMap<String, SimpleType>) -> Result<ScalarVariable, ReadError> {
    let name = n.attribute("name");
    let context = || match name {
        Some(name) => format!("ScalarVariable #{index} `{name}`"),
        None => format!("ScalarVariable #{index}"),
    };
    let name = required(n, "name", context)?;
    let value_reference: u32 = optional(n, "valueReference", context)?
        .ok_or(ReadError::MissingAttribute { context: context(), attribute: "valueReference" })?;
    let causality = enumerated(
        n,
        "causality",
        "one of parameter, calculatedParameter, input, output, local, independent",
        causality,
        &context,
    )?
    .unwrap_or(Causality::Local);
    let variability =
        enumerated(n, "variability", "one of constant, fixed, tunable, discrete, continuous", variability, &context)?
            .unwrap_or(Variability::Continuous);
    let initial = enumerated(n, "initial", "one of exact, approx, calculated", initial, &context)?;

    let ty = n
        .children()
        .find(|c| {
            c.is_element() && matches!(c.tag_name().name(), "Real" | "Integer" | "Boolean" | "String" | "Enumeration")
        })
        .ok_or_else(|| ReadError::MissingType { context: context() })?;
    let declared = ty.attribute("declaredType").and_then(|t| types.get(t));
    // An attribute of the variable's type element, else of its declared type.
    let inherited = |attribute: &'static str| -> Option<String> {
        ty.attribute(attribute).map(str::to_owned).or_else(|| {
            declared.and_then(|d| match attribute {
                "unit" => d.unit.clone(),
                "min" => d.min.clone(),
                "max" => d.max.clone(),
                _ => None,
            })
        })
    };
    let kind = match ty.tag_name().name() {
        "Real" => VariableKind::Real {
            start: optional(ty, "start", context)?,
            unit: inherited("unit"),
            min: read_inherited(inherited("min"), "min", &context)?,
            max: read_inherited(inherited("max"), "max", &context)?,
        },
        "Boolean" => VariableKind::Boolean { start: optional(ty, "start", context)? },
        "String" => VariableKind::String { start: ty.attribute("start").map(str::to_owned) },
        // Integer and Enumeration.
        _ => VariableKind::Integer {
            start: optional(ty, "start", context)?,
            min: read_inherited(inherited("min"), "min", &context)?,
            max: read_inherited(inherited("max"), "max", &context)?,
        },
    };

    Ok(ScalarVariable {
        name: name.to_owned(),
        value_reference,
        description: n.attribute("description").map(str::to_owned),
        causality,
        variability,
        initial,
        kind,
    })
}

fn read_inherited<T: XsValue>(
    value: Option<String>,
    attribute: &'static str,
    context: &impl Fn() -> String,
) -> Result<Option<T>, ReadError> {
    match value {
        None => Ok(None),
        Some(s) => T::read(&s).map(Some).ok_or_else(|| ReadError::InvalidAttribute {
            context: context(),
            attribute,
            value: s,
            expected: T::EXPECTED,
        }),
    }
}

fn read_unknowns(ms: Node, tag: &'static str) -> Result<Vec<Unknown>, ReadError> {
    let Some(list) = child(ms, tag) else { return Ok(Vec::new()) };
    children(list, "Unknown")
        .enumerate()
        .map(|(i, u)| {
            let context = || format!("<ModelStructure>/<{tag}>/<Unknown> #{}", i + 1);
            let index: u32 = optional(u, "index", context)?
                .ok_or(ReadError::MissingAttribute { context: context(), attribute: "index" })?;
            let dependencies = match u.attribute("dependencies") {
                None => None,
                Some(s) => Some(
                    s.split_whitespace()
                        .map(|d| {
                            d.parse::<usize>().map_err(|_| ReadError::InvalidAttribute {
                                context: context(),
                                attribute: "dependencies",
                                value: s.to_owned(),
                                expected: "a list of variable indices",
                            })
                        })
                        .collect::<Result<Vec<_>, _>>()?,
                ),
            };
            Ok(Unknown { index: index as usize, dependencies })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::{write, BaseType};
    use super::*;

    fn real(
        name: &str,
        vr: u32,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
    ) -> ScalarVariable {
        ScalarVariable {
            name: name.to_owned(),
            value_reference: vr,
            description: Some(format!("the {name} <&> \"quoted\" 'x'\nsecond line")),
            causality,
            variability,
            initial,
            kind: VariableKind::Real { start: None, unit: None, min: None, max: None },
        }
    }

    /// A model description that uses every feature the writer can write.
    fn varied() -> ModelDescription {
        let mut variables = vec![
            ScalarVariable {
                kind: VariableKind::Real {
                    start: Some(0.1),
                    unit: Some("m".into()),
                    min: Some(-1e300),
                    max: Some(f64::INFINITY),
                },
                ..real("cutter.q[1]", 0, Causality::Parameter, Variability::Fixed, Some(Initial::Exact))
            },
            ScalarVariable {
                kind: VariableKind::Real { start: None, unit: Some("N.m".into()), min: Some(-176.0), max: Some(176.0) },
                ..real("cutter.tau[1]", 1, Causality::Input, Variability::Continuous, None)
            },
            real("knife.x", 2, Causality::Output, Variability::Continuous, Some(Initial::Calculated)),
            ScalarVariable {
                kind: VariableKind::Real { start: Some(1.0 / 3.0), unit: None, min: None, max: None },
                ..real("opening", 3, Causality::Output, Variability::Continuous, Some(Initial::Approx))
            },
            real("mass", 4, Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated)),
            ScalarVariable {
                kind: VariableKind::Real { start: Some(-0.0), unit: None, min: None, max: None },
                ..real("internal", 5, Causality::Local, Variability::Continuous, None)
            },
            real("time", 6, Causality::Independent, Variability::Continuous, None),
            ScalarVariable {
                kind: VariableKind::Integer { start: Some(-7), min: Some(i32::MIN), max: Some(i32::MAX) },
                ..real("links_intact", 7, Causality::Output, Variability::Discrete, None)
            },
            ScalarVariable {
                kind: VariableKind::Boolean { start: Some(true) },
                ..real("local_update", 8, Causality::Parameter, Variability::Tunable, None)
            },
            ScalarVariable {
                kind: VariableKind::Boolean { start: None },
                ..real("link[1].intact", 9, Causality::Output, Variability::Discrete, None)
            },
            ScalarVariable {
                kind: VariableKind::String { start: Some("a & b < c".into()) },
                ..real("label", 10, Causality::Parameter, Variability::Fixed, None)
            },
            ScalarVariable {
                kind: VariableKind::Real { start: Some(2.5), unit: None, min: None, max: None },
                ..real("pi", 11, Causality::Local, Variability::Constant, None)
            },
        ];
        variables[2].description = None;
        let model_structure = ModelStructure::derive(&variables);
        ModelDescription {
            fmi_version: "2.0".into(),
            model_name: "varied".into(),
            guid: "{8c4e810f-3df3-4a00-8276-176fa3c9f000}".into(),
            description: Some("A model with every feature".into()),
            author: Some("The meat-cutting cell authors".into()),
            version: Some("0.1.0".into()),
            generation_tool: Some("fmi2 (Rust)".into()),
            variable_naming_convention: Some("structured".into()),
            co_simulation: Some(CoSimulation::ours("varied")),
            units: vec!["m".into(), "N.m".into()],
            log_categories: crate::model_description::LOG_CATEGORIES
                .iter()
                .map(|(n, d)| ((*n).to_owned(), Some((*d).to_owned())))
                .chain([("logNoDescription".to_owned(), None)])
                .collect(),
            default_experiment: Some(DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(45.0),
                tolerance: None,
                step_size: Some(1e-3),
            }),
            variables,
            model_structure,
        }
    }

    #[test]
    fn round_trip_of_the_writer() {
        let md = varied();
        let xml = write::to_xml(&md);
        let back = parse(&xml).expect("the writer's output parses");
        assert_eq!(back, md);
        // Bit-exact reals (negative zero included).
        match (&back.variables[5].kind, &md.variables[5].kind) {
            (VariableKind::Real { start: Some(a), .. }, VariableKind::Real { start: Some(b), .. }) => {
                assert_eq!(a.to_bits(), b.to_bits())
            }
            _ => panic!("variable 5 is a Real with a start"),
        }
    }

    #[test]
    fn round_trip_with_dependencies() {
        let mut md = varied();
        md.model_structure.outputs[0].dependencies = Some(vec![1, 2]);
        md.model_structure.outputs[1].dependencies = Some(vec![]);
        assert_eq!(parse(&write::to_xml(&md)).expect("parses"), md);
    }

    #[test]
    fn minimal_description_without_optional_parts() {
        let md = parse(r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g"/>"#).expect("parses");
        assert_eq!(md.model_name, "m");
        assert!(md.co_simulation.is_none());
        assert!(md.variables.is_empty());
        assert!(md.default_experiment.is_none());
    }

    /// In the style of Reference-FMUs' BouncingBall (3.0 tools also write 2.0 files like this one): both
    /// interfaces, type definitions, derivatives, vendor annotations, attributes this reader does not model.
    const BOUNCING_BALL: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="BouncingBall"
  description="This model calculates the trajectory, over time, of a ball dropped from a height of 1 m."
  author="Modelica Association"
  copyright="Copyright (c) 2020 Modelica Association"
  license="2-Clause BSD"
  guid="{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}"
  generationTool="Reference FMUs (development build)"
  generationDateAndTime="2024-01-01T00:00:00Z"
  numberOfEventIndicators="1">

  <ModelExchange modelIdentifier="BouncingBall" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true">
    <SourceFiles><File name="all.c"/></SourceFiles>
  </ModelExchange>

  <CoSimulation modelIdentifier="BouncingBall" canHandleVariableCommunicationStepSize="1" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true">
    <SourceFiles><File name="all.c"/></SourceFiles>
  </CoSimulation>

  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Position"><Real quantity="Position" unit="m"/></SimpleType>
    <SimpleType name="Velocity"><Real quantity="Velocity" unit="m/s" min="-100" max="100"/></SimpleType>
    <SimpleType name="Acceleration"><Real quantity="Acceleration" unit="m/s2"/></SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Log events"/>
    <Category name="logStatusError" description="Log error messages"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="3" stepSize="1e-2"/>

  <VendorAnnotations><Tool name="x"><anything a="b"/></Tool></VendorAnnotations>

  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="1" causality="output" variability="continuous" initial="exact" description="Position of the ball">
      <Real declaredType="Position" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="2" causality="local" variability="continuous" initial="calculated" description="Derivative of h">
      <Real declaredType="Velocity" derivative="2" max="50"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="3" causality="output" variability="continuous" initial="exact" canHandleMultipleSetPerTimeInstant="false">
      <Real declaredType="Velocity" start="0" reinit="true"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="5" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Acceleration" start="-9.81" derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="e" valueReference="6" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.7" min="0.5" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="7" causality="parameter" variability="fixed">
      <Enumeration declaredType="Mode" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="v_min" valueReference="4" variability="constant">
      <Real declaredType="Velocity" start="0.1"/>
      <Annotations><Tool name="y"/></Annotations>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
      <Unknown index="4"/>
    </Outputs>
    <Derivatives>
      <Unknown index="2" dependencies="4"/>
      <Unknown index="3" dependencies="5"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2" dependencies=""/>
      <Unknown index="4" dependencies="1  5" dependenciesKind="dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

    #[test]
    fn third_party_bouncing_ball() {
        let md = parse(BOUNCING_BALL).expect("a Reference-FMUs-style file parses");
        assert_eq!(md.model_name, "BouncingBall");
        assert_eq!(md.author.as_deref(), Some("Modelica Association"));
        let cs = md.co_simulation.as_ref().expect("has CoSimulation");
        assert_eq!(cs.model_identifier, "BouncingBall");
        assert!(cs.can_handle_variable_communication_step_size, "`1` is a legal xs:boolean");
        assert!(cs.can_get_and_set_fmu_state && !cs.needs_execution_tool);
        assert_eq!(md.units, ["m", "m/s", "m/s2"]);
        assert_eq!(md.log_categories.len(), 2);
        assert_eq!(md.default_experiment.as_ref().and_then(|d| d.step_size), Some(0.01));
        assert_eq!(md.variables.len(), 8);

        let h = md.variable("h").expect("h");
        assert_eq!(h.kind, VariableKind::Real { start: Some(1.0), unit: Some("m".into()), min: None, max: None });
        // Inherited from the declared type, with the variable's own max taking precedence.
        let dh = md.variable("der(h)").expect("der(h)");
        assert_eq!(
            dh.kind,
            VariableKind::Real { start: None, unit: Some("m/s".into()), min: Some(-100.0), max: Some(50.0) }
        );
        let v_min = md.variable("v_min").expect("v_min");
        assert_eq!(v_min.causality, Causality::Local, "causality defaults to local");
        assert_eq!(v_min.variability, Variability::Constant);
        let mode = md.variable("mode").expect("mode");
        assert_eq!(mode.kind.base_type(), BaseType::Integer, "Enumeration is read as Integer");
        assert_eq!(md.variable("time").map(|v| v.causality), Some(Causality::Independent));

        assert_eq!(
            md.model_structure.outputs,
            [Unknown { index: 2, dependencies: None }, Unknown { index: 4, dependencies: None }]
        );
        assert_eq!(
            md.model_structure.initial_unknowns,
            [Unknown { index: 2, dependencies: Some(vec![]) }, Unknown { index: 4, dependencies: Some(vec![1, 5]) }]
        );
    }

    #[test]
    fn missing_required_attribute_names_attribute_and_variable() {
        let xml = BOUNCING_BALL.replace(r#"name="e" valueReference="6""#, r#"name="e""#);
        let err = parse(&xml).expect_err("valueReference is required");
        let msg = err.to_string();
        assert!(msg.contains("valueReference") && msg.contains("`e`") && msg.contains("#6"), "{msg}");

        let xml = BOUNCING_BALL.replace(r#"<ScalarVariable name="g" "#, "<ScalarVariable ");
        let msg = parse(&xml).expect_err("name is required").to_string();
        assert!(msg.contains("`name`") && msg.contains("ScalarVariable #5"), "{msg}");

        let xml = BOUNCING_BALL.replace(r#"guid="{1AE5E10D-9521-4DE3-80B9-D0EAAA7D5AF1}""#, "");
        let msg = parse(&xml).expect_err("guid is required").to_string();
        assert!(msg.contains("`guid`") && msg.contains("fmiModelDescription"), "{msg}");

        let xml = BOUNCING_BALL.replace(r#"<CoSimulation modelIdentifier="BouncingBall""#, "<CoSimulation");
        let msg = parse(&xml).expect_err("modelIdentifier is required").to_string();
        assert!(msg.contains("`modelIdentifier`") && msg.contains("CoSimulation"), "{msg}");
    }

    #[test]
    fn invalid_values_are_errors_not_panics() {
        let xml = BOUNCING_BALL.replace(r#"start="0.7""#, r#"start="zero point seven""#);
        let msg = parse(&xml).expect_err("bad real").to_string();
        assert!(msg.contains("`e`") && msg.contains("start") && msg.contains("zero point seven"), "{msg}");

        let xml = BOUNCING_BALL.replace(r#"valueReference="6""#, r#"valueReference="-6""#);
        assert!(parse(&xml).expect_err("negative vr").to_string().contains("unsigned"));

        let xml = BOUNCING_BALL
            .replace(r#"causality="parameter" variability="tunable""#, r#"causality="param" variability="tunable""#);
        assert!(parse(&xml).expect_err("bad causality").to_string().contains("param"));

        let xml = BOUNCING_BALL.replace("<Real start=\"0.7\" min=\"0.5\" max=\"1\"/>", "");
        assert!(matches!(parse(&xml), Err(ReadError::MissingType { .. })));

        assert!(matches!(parse("<fmiModelDescription"), Err(ReadError::Xml(_))));
        assert!(matches!(parse("<html/>"), Err(ReadError::Root(r)) if r == "html"));
        assert!(matches!(parse(""), Err(ReadError::Xml(_))));
    }

    #[test]
    fn special_reals() {
        let xml = BOUNCING_BALL.replace(r#"start="0.7" min="0.5" max="1""#, r#"start=" 7E-1 " min="-INF" max="INF""#);
        let md = parse(&xml).expect("xs:double spellings");
        assert_eq!(
            md.variable("e").map(|v| v.kind.clone()),
            Some(VariableKind::Real {
                start: Some(0.7),
                unit: None,
                min: Some(f64::NEG_INFINITY),
                max: Some(f64::INFINITY)
            })
        );
    }
}
