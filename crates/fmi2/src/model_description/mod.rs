//! The content of an FMI 2.0 `modelDescription.xml`, as plain data shared by both directions: the exporter
//! builds it from a model's variable table and writes it ([`write`]), the importer parses it ([`read`]).
//! Only what Co-Simulation needs is modelled; a reader ignores what it does not know.

pub mod read;
pub mod write;

/// `causality` of a ScalarVariable (FMI 2.0 §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` of a ScalarVariable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// `initial` of a ScalarVariable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Base type of a variable (FMI value references are unique per base type; ours are unique overall).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

/// The type element of a ScalarVariable with its attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    Real { start: Option<f64>, unit: Option<String>, min: Option<f64>, max: Option<f64> },
    Integer { start: Option<i32>, min: Option<i32>, max: Option<i32> },
    Boolean { start: Option<bool> },
    String { start: Option<String> },
}

impl VariableKind {
    pub fn base_type(&self) -> BaseType {
        match self {
            Self::Real { .. } => BaseType::Real,
            Self::Integer { .. } => BaseType::Integer,
            Self::Boolean { .. } => BaseType::Boolean,
            Self::String { .. } => BaseType::String,
        }
    }

    pub fn has_start(&self) -> bool {
        match self {
            Self::Real { start, .. } => start.is_some(),
            Self::Integer { start, .. } => start.is_some(),
            Self::Boolean { start } => start.is_some(),
            Self::String { start } => start.is_some(),
        }
    }

    /// The unit of a Real variable, if declared.
    pub fn unit(&self) -> Option<&str> {
        match self {
            Self::Real { unit, .. } => unit.as_deref(),
            _ => None,
        }
    }
}

/// One `ScalarVariable`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    /// As written in the XML; `None` means the standard's default, see [`ScalarVariable::effective_initial`].
    pub initial: Option<Initial>,
    pub kind: VariableKind,
}

impl ScalarVariable {
    /// The `initial` the standard implies when the attribute is absent (FMI 2.0, table in §2.2.7):
    /// parameters are exact, calculated parameters, outputs and locals calculated; inputs and the
    /// independent variable have none.
    pub fn effective_initial(&self) -> Option<Initial> {
        if let Some(i) = self.initial {
            return Some(i);
        }
        match (self.causality, self.variability) {
            (Causality::Input | Causality::Independent, _) => None,
            (_, Variability::Constant) | (Causality::Parameter, _) => Some(Initial::Exact),
            _ => Some(Initial::Calculated),
        }
    }

    /// Whether `fmi2Set{Real,…}` may set this variable in the given phase (FMI 2.0 §4.2.4 state machine,
    /// Co-Simulation): in Instantiated anything non-constant with a start value; in InitializationMode
    /// non-constant variables with initial = exact, and inputs; after initialization only inputs and tunable
    /// parameters.
    pub fn settable_in(&self, phase: SetPhase) -> bool {
        if self.variability == Variability::Constant {
            return false;
        }
        match phase {
            SetPhase::Instantiated => self.kind.has_start() || self.causality == Causality::Input,
            SetPhase::InitializationMode => {
                self.causality == Causality::Input || self.effective_initial() == Some(Initial::Exact)
            }
            SetPhase::StepComplete => {
                self.causality == Causality::Input
                    || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
            }
        }
    }
}

/// The phases in which setting variables is allowed at all, for [`ScalarVariable::settable_in`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SetPhase {
    Instantiated,
    InitializationMode,
    StepComplete,
}

/// The `<CoSimulation>` element's attributes.
#[derive(Debug, Clone, PartialEq)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

impl CoSimulation {
    /// The capabilities every FMU of this project declares (docs/design.md §4).
    pub fn ours(model_identifier: &str) -> Self {
        Self {
            model_identifier: model_identifier.to_owned(),
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        }
    }
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// One `<Unknown>` of the ModelStructure: a 1-based index into the variable list, and its dependencies
/// (`None`: the attribute is absent, meaning it may depend on every known).
#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    pub index: usize,
    pub dependencies: Option<Vec<usize>>,
}

/// `<ModelStructure>` (Co-Simulation: no derivatives).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

impl ModelStructure {
    /// The structure the standard requires for a variable list: every output in Outputs; in
    /// InitialUnknowns every output with initial approx or calculated and every calculated parameter
    /// (FMI 2.0 §2.2.8). Dependencies are left unspecified, which claims dependence on all knowns and is
    /// always correct.
    pub fn derive(variables: &[ScalarVariable]) -> Self {
        let mut s = Self::default();
        for (i, v) in variables.iter().enumerate() {
            let index = i + 1;
            if v.causality == Causality::Output {
                s.outputs.push(Unknown { index, dependencies: None });
            }
            let calculated = matches!(v.effective_initial(), Some(Initial::Approx | Initial::Calculated));
            if (v.causality == Causality::Output && calculated) || v.causality == Causality::CalculatedParameter {
                s.initial_unknowns.push(Unknown { index, dependencies: None });
            }
        }
        s
    }
}

/// A whole model description.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub generation_tool: Option<String>,
    pub variable_naming_convention: Option<String>,
    pub co_simulation: Option<CoSimulation>,
    /// Names of the units used by Real variables (written as `<UnitDefinitions>`).
    pub units: Vec<String>,
    /// `(name, description)` of each `<Category>` of `<LogCategories>`.
    pub log_categories: Vec<(String, Option<String>)>,
    pub default_experiment: Option<DefaultExperiment>,
    pub variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
}

impl ModelDescription {
    /// The variable with this name, if any.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The model identifier of the Co-Simulation interface.
    pub fn model_identifier(&self) -> Option<&str> {
        self.co_simulation.as_ref().map(|c| c.model_identifier.as_str())
    }
}

/// The log categories our exporter declares and uses (the standard's names, FMI 2.0 §2.2.4).
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    ("logEvents", "Lifecycle and step events of the instance (debug)"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logAll", "Every message of the FMU"),
];
