//! The export side: what a model implements to become an FMI 2.0 Co-Simulation FMU.
//!
//! A model crate (a `cdylib`) implements [`FmuModel`] in plain safe Rust — its variable table, get/set by
//! value reference, initialization, `do_step` and a state snapshot — and calls [`export_fmu!`] once. The
//! macro emits every FMI 2.0 CS function with its exact C name; behind them, this module owns everything the
//! standard demands of an FMU: the instance state machine ([`instance`]), `catch_unwind` and NULL checks at
//! every entry point ([`entry`]), value-reference and causality checks, the logger ([`logger`]), FMU state
//! snapshots and their versioned serialization ([`snapshot`]), and `fmuResourceLocation` parsing
//! ([`resource`]).

pub mod entry;
pub mod instance;
pub mod logger;
pub mod resource;
pub mod shared;
pub mod snapshot;
pub mod variables;

use crate::model_description::{
    BaseType, CoSimulation, DefaultExperiment, ModelDescription, ModelStructure, ScalarVariable, SetPhase, VariableKind,
};
use crate::sys::fmi2Status;
use std::collections::HashMap;
use std::ffi::CString;
use std::path::PathBuf;

pub use logger::Log;
pub use shared::Shared;
pub use variables::VariableTable;

/// Static facts about a model, written into its modelDescription.xml.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    /// `modelIdentifier`: the binary's file name (`binaries/linux64/<id>.so`) and the FMU's name.
    pub model_identifier: &'static str,
    pub model_name: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    /// Whether `fmi2Instantiate` must be given a usable `fmuResourceLocation`.
    pub needs_resources: bool,
    pub default_experiment: Option<DefaultExperiment>,
}

#[cfg(test)]
impl ModelInfo {
    /// The info of a test model: an identifier and nothing else.
    pub(crate) fn bare(id: &'static str) -> Self {
        Self {
            model_identifier: id,
            model_name: id,
            description: "",
            author: "",
            version: "",
            needs_resources: false,
            default_experiment: None,
        }
    }
}

/// What the model gets to know about its instance when it is created (and re-created by `fmi2Reset`).
#[derive(Debug, Clone)]
pub struct Context {
    pub instance_name: String,
    /// The decoded `fmuResourceLocation`, if one was given.
    pub resource_dir: Option<PathBuf>,
    pub visible: bool,
}

impl Context {
    /// The resource directory, or an error that says the FMU needs one.
    pub fn require_resources(&self) -> Result<&std::path::Path, String> {
        self.resource_dir.as_deref().ok_or_else(|| {
            "fmuResourceLocation is missing: this FMU needs its resources/ folder (pass a file:// URI)".to_owned()
        })
    }
}

/// A failure the model reports from a lifecycle call or a step. `Discard` is only meaningful from
/// `do_step` (the step was not taken; the master may retry with a smaller step or stop).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError {
    pub status: fmi2Status,
    pub message: String,
}

impl ModelError {
    pub fn error(message: impl Into<String>) -> Self {
        Self { status: fmi2Status::fmi2Error, message: message.into() }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Self { status: fmi2Status::fmi2Discard, message: message.into() }
    }
    pub fn fatal(message: impl Into<String>) -> Self {
        Self { status: fmi2Status::fmi2Fatal, message: message.into() }
    }
}

impl From<String> for ModelError {
    fn from(message: String) -> Self {
        Self::error(message)
    }
}

/// A model that can be exported as an FMI 2.0 Co-Simulation FMU.
///
/// The exporter has already checked every call against the standard before it reaches these methods: the
/// value reference exists and has this base type, the variable may be set in the current state, the
/// instance is in a state where the call is legal. Methods therefore only do the model's own work and
/// report model-level failures (a non-finite input, a diverging step) as `Err`.
pub trait FmuModel: Sized + 'static {
    /// Everything `fmi2GetFMUstate` must capture to resume bit-identically. Constant data (meshes, mode
    /// shapes) need not be in it. Small models simply use `Self` (with `Clone`).
    type State: Clone + serde::Serialize + serde::de::DeserializeOwned;

    fn info() -> ModelInfo;

    /// The variable table. Value references are those assigned by the [`VariableTable`] builder.
    fn variables() -> Vec<ScalarVariable>;

    /// Creates a model with every variable at its start value.
    fn instantiate(ctx: &Context) -> Result<Self, String>;

    fn setup_experiment(&mut self, _start_time: f64, _stop_time: Option<f64>, _tolerance: Option<f64>) {}
    fn enter_initialization_mode(&mut self, _log: &Log) -> Result<(), ModelError> {
        Ok(())
    }
    /// Parameters are final from here on: build derived data, compute the initial outputs.
    fn exit_initialization_mode(&mut self, _log: &Log) -> Result<(), ModelError> {
        Ok(())
    }
    /// Refuses a communication step size the model cannot take in bounded time (e.g. more internal steps
    /// than it documents), with the reason. Called before [`FmuModel::do_step`]; a refusal is fmi2Error
    /// with the instance left as it was, like any refused argument.
    fn check_step(&self, _h: f64) -> Result<(), String> {
        Ok(())
    }
    /// Advances from `t` to `t + h`.
    fn do_step(&mut self, t: f64, h: f64, log: &Log) -> Result<(), ModelError>;
    fn terminate(&mut self, _log: &Log) -> Result<(), ModelError> {
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        Err(format!("no Integer variable with value reference {vr}"))
    }
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), String> {
        Err(format!("no Integer variable with value reference {vr}"))
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        Err(format!("no Boolean variable with value reference {vr}"))
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), String> {
        Err(format!("no Boolean variable with value reference {vr}"))
    }
    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        Err(format!("no String variable with value reference {vr}"))
    }
    fn set_string(&mut self, vr: u32, _value: &str) -> Result<(), String> {
        Err(format!("no String variable with value reference {vr}"))
    }

    /// Several Reals in one call: `out[i]` is the value of `vrs[i]` (every reference already checked
    /// to be a Real of this model, `out.len() == vrs.len()`). The default asks [`Self::get_real`] for
    /// each; a model that is read many outputs every step may override it to do its per-call work once. On
    /// failure: the index of the reference and why (the values before it are written).
    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), (usize, String)> {
        batch(vrs, out, |vr| self.get_real(vr))
    }
    /// Several Booleans in one call; see [`Self::get_reals`].
    fn get_booleans(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), (usize, String)> {
        batch(vrs, out, |vr| self.get_boolean(vr))
    }

    fn save_state(&self) -> Self::State;
    fn restore_state(&mut self, state: &Self::State);
}

/// `out[i] = get(vrs[i])` until the first failure, reported with its index.
pub fn batch<T>(
    vrs: &[u32],
    out: &mut [T],
    mut get: impl FnMut(u32) -> Result<T, String>,
) -> Result<(), (usize, String)> {
    for (i, (vr, o)) in vrs.iter().zip(out.iter_mut()).enumerate() {
        *o = get(*vr).map_err(|e| (i, e))?;
    }
    Ok(())
}

/// A model's description, generated once per process from its variable table: the data, the XML text, the
/// GUID and the value-reference index the entry points check against.
#[derive(Debug)]
pub struct Described {
    pub md: ModelDescription,
    pub xml: CString,
    pub needs_resources: bool,
    /// Value reference → [`Slot`]: a dense table when the references are dense (as [`VariableTable`]
    /// assigns them), so the per-value check of every get/set is one array access.
    by_vr: VrIndex,
}

/// What the entry points check per value, packed small: the variable's index, base type, the phases in
/// which it may be set (bit per [`SetPhase`]) and whether it declares a `min` or `max` (only then do the
/// setters read the variable itself).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Slot {
    pub index: u32,
    pub base: BaseType,
    settable: u8,
    bounded: bool,
}

impl Slot {
    #[inline]
    pub fn settable_in(self, phase: SetPhase) -> bool {
        self.settable & phase_bit(phase) != 0
    }
}

#[derive(Debug)]
enum VrIndex {
    Dense(Vec<Option<Slot>>),
    Sparse(HashMap<u32, Slot>),
}

#[inline]
fn phase_bit(phase: SetPhase) -> u8 {
    match phase {
        SetPhase::Instantiated => 1,
        SetPhase::InitializationMode => 2,
        SetPhase::StepComplete => 4,
    }
}

/// The namespace of the name-based (v5) UUIDs we use as GUIDs.
const GUID_NAMESPACE: uuid::Uuid = uuid::Uuid::from_u128(0x6d65_6174_2d63_656c_6c2d_666d_6932_7273);

impl Described {
    /// Builds the description of `M`, checking the table for what the standard requires.
    pub fn new<M: FmuModel>() -> Result<Self, String> {
        let info = M::info();
        let variables = M::variables();
        variables::check(&variables)?;
        let mut units: Vec<String> = variables.iter().filter_map(|v| v.kind.unit().map(str::to_owned)).collect();
        units.sort();
        units.dedup();
        let mut md = ModelDescription {
            fmi_version: "2.0".to_owned(),
            model_name: info.model_name.to_owned(),
            guid: String::new(),
            description: Some(info.description.to_owned()).filter(|s| !s.is_empty()),
            author: Some(info.author.to_owned()).filter(|s| !s.is_empty()),
            version: Some(info.version.to_owned()).filter(|s| !s.is_empty()),
            generation_tool: Some(format!("fmi2 (Rust) {}", env!("CARGO_PKG_VERSION"))),
            variable_naming_convention: Some("structured".to_owned()),
            co_simulation: Some(CoSimulation::ours(info.model_identifier)),
            units,
            log_categories: crate::model_description::LOG_CATEGORIES
                .iter()
                .map(|(n, d)| ((*n).to_owned(), Some((*d).to_owned())))
                .collect(),
            default_experiment: info.default_experiment.clone(),
            model_structure: ModelStructure::derive(&variables),
            variables,
        };
        // The GUID is a name-based UUID of the description written with an empty GUID: any change to the
        // variables or capabilities changes it, and the same table always gives the same GUID.
        let content = crate::model_description::write::to_xml(&md);
        md.guid = format!("{{{}}}", uuid::Uuid::new_v5(&GUID_NAMESPACE, content.as_bytes()));
        let xml = CString::new(crate::model_description::write::to_xml(&md))
            .map_err(|_| "model description contains a NUL character".to_owned())?;
        let phases = [SetPhase::Instantiated, SetPhase::InitializationMode, SetPhase::StepComplete];
        let slot = |i: usize, v: &ScalarVariable| Slot {
            index: i as u32,
            base: v.kind.base_type(),
            settable: phases.iter().filter(|p| v.settable_in(**p)).map(|p| phase_bit(*p)).sum(),
            bounded: match &v.kind {
                VariableKind::Real { min, max, .. } => min.is_some() || max.is_some(),
                VariableKind::Integer { min, max, .. } => min.is_some() || max.is_some(),
                _ => false,
            },
        };
        let max_vr = md.variables.iter().map(|v| v.value_reference as usize).max().unwrap_or(0);
        let by_vr = if max_vr < 4 * md.variables.len() + 1024 {
            let mut dense = vec![None; max_vr + 1];
            for (i, v) in md.variables.iter().enumerate() {
                dense[v.value_reference as usize] = Some(slot(i, v));
            }
            VrIndex::Dense(dense)
        } else {
            VrIndex::Sparse(md.variables.iter().enumerate().map(|(i, v)| (v.value_reference, slot(i, v))).collect())
        };
        Ok(Self { md, xml, needs_resources: info.needs_resources, by_vr })
    }

    /// The variable with this value reference.
    pub fn variable(&self, vr: u32) -> Option<&ScalarVariable> {
        self.slot(vr).and_then(|s| self.md.variables.get(s.index as usize))
    }

    /// The per-value facts of `vr`, if it is a variable of this model. For the dense references a
    /// [`VariableTable`] assigns it is one array access instead of a hash lookup, which saves most of the
    /// cost of the setters' per-value checks and of the getters' first check of a list.
    #[inline]
    pub fn slot(&self, vr: u32) -> Option<Slot> {
        match &self.by_vr {
            VrIndex::Dense(d) => d.get(vr as usize).copied().flatten(),
            VrIndex::Sparse(m) => m.get(&vr).copied(),
        }
    }

    pub fn guid(&self) -> &str {
        &self.md.guid
    }

    /// The XML text, as written into the FMU and into `modelDescription/<id>.xml`.
    pub fn xml_text(&self) -> &str {
        self.xml.to_str().unwrap_or("")
    }
}

/// Exports every FMI 2.0 Co-Simulation function for the model type `$model`, which implements
/// [`FmuModel`]. Call it once, at the root of a `cdylib` crate. It also defines
/// `pub fn model_description() -> Result<Arc<Described>, String>` in the calling crate, so that the
/// crate's tests can compare the generated XML with the checked-in copy.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        /// The generated description of this FMU, shared by the live instances ([`Shared`](
        /// $crate::export::Shared): freed with the last one).
        pub fn model_description(
        ) -> ::std::result::Result<::std::sync::Arc<$crate::export::Described>, ::std::string::String> {
            static DESCRIBED: $crate::export::Shared<$crate::export::Described> = $crate::export::Shared::new();
            DESCRIBED.get_or_try_build($crate::export::entry::describe::<$model>)
        }
        $crate::__export_fmu_functions!($model, model_description);
    };
}

/// Compares the generated model description with its checked-in copy (`modelDescription/<id>.xml`) and
/// says how to regenerate it when they differ. FMU crates call this from a test, so a change to a variable
/// table that is not reflected in the checked-in file fails CI.
pub fn check_checked_in(desc: &Described, path: &std::path::Path) -> Result<(), String> {
    let id = desc.md.model_identifier().unwrap_or("?");
    let regen = format!("regenerate it with `cargo run -p xtask -- descriptions {id}` and commit the result");
    check_generated_file(path, desc.xml_text(), "model description", &regen)
}

/// Compares a checked-in generated file with what its generator produces now: on a difference, the
/// error names the file, the first differing line on both sides and `regen` (how to regenerate it).
/// `what` names the content ("model description", "system description").
pub fn check_generated_file(path: &std::path::Path, generated: &str, what: &str, regen: &str) -> Result<(), String> {
    let on_disk = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}; {regen}", path.display()))?;
    if on_disk == generated {
        return Ok(());
    }
    let first = on_disk
        .lines()
        .zip(generated.lines())
        .position(|(a, b)| a != b)
        .unwrap_or_else(|| on_disk.lines().count().min(generated.lines().count()));
    Err(format!(
        "{} is stale: it differs from the generated {what} from line {}:\n  checked in: {}\n  generated:  {}\n{regen}",
        path.display(),
        first + 1,
        on_disk.lines().nth(first).unwrap_or("<end of file>"),
        generated.lines().nth(first).unwrap_or("<end of file>"),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_description::{Causality, Initial, Variability, VariableKind};

    /// A toy model whose variable table the test chooses.
    struct Toy;
    thread_local! {
        static TABLE: std::cell::RefCell<Vec<ScalarVariable>> = const { std::cell::RefCell::new(Vec::new()) };
    }
    impl FmuModel for Toy {
        type State = ();
        fn info() -> ModelInfo {
            ModelInfo::bare("toy")
        }
        fn variables() -> Vec<ScalarVariable> {
            TABLE.with(|t| t.borrow().clone())
        }
        fn instantiate(_: &Context) -> Result<Self, String> {
            Ok(Toy)
        }
        fn do_step(&mut self, _: f64, _: f64, _: &Log) -> Result<(), ModelError> {
            Ok(())
        }
        fn get_real(&mut self, _: u32) -> Result<f64, String> {
            Ok(0.0)
        }
        fn set_real(&mut self, _: u32, _: f64) -> Result<(), String> {
            Ok(())
        }
        fn save_state(&self) {}
        fn restore_state(&mut self, _: &()) {}
    }

    fn describe(build: impl FnOnce(&mut VariableTable)) -> Result<Described, String> {
        let mut t = VariableTable::new();
        build(&mut t);
        TABLE.with(|cell| *cell.borrow_mut() = t.build());
        Described::new::<Toy>()
    }

    #[test]
    fn guid_is_stable_and_changes_with_the_content() {
        let a = describe(|t| {
            t.real_input("u", 0.0, "N", "");
        })
        .unwrap();
        let again = describe(|t| {
            t.real_input("u", 0.0, "N", "");
        })
        .unwrap();
        let other_unit = describe(|t| {
            t.real_input("u", 0.0, "N.m", "");
        })
        .unwrap();
        assert_eq!(a.guid(), again.guid());
        assert_ne!(a.guid(), other_unit.guid());
        assert!(a.xml_text().contains(a.guid()));
    }

    #[test]
    fn model_structure_lists_outputs_and_initial_unknowns() {
        let d = describe(|t| {
            t.real_parameter("p", 1.0, "", "");
            t.real_input("u", 0.0, "", "");
            t.real_output("y", "", "");
            t.push(
                "c",
                Causality::CalculatedParameter,
                Variability::Fixed,
                None,
                VariableKind::Real { start: None, unit: None, min: None, max: None },
                "",
            );
            t.push(
                "y_exact",
                Causality::Output,
                Variability::Discrete,
                Some(Initial::Exact),
                VariableKind::Integer { start: Some(1), min: None, max: None },
                "",
            );
        })
        .unwrap();
        let idx = |l: &[crate::model_description::Unknown]| l.iter().map(|u| u.index).collect::<Vec<_>>();
        assert_eq!(idx(&d.md.model_structure.outputs), vec![3, 5]);
        // an output with initial = exact is known at start, so it is not an initial unknown
        assert_eq!(idx(&d.md.model_structure.initial_unknowns), vec![3, 4]);
        assert_eq!(d.md.units, Vec::<String>::new());
    }

    #[test]
    fn invalid_tables_are_refused_naming_the_variable() {
        let dup = describe(|t| {
            t.real_output("y", "", "");
            t.real_output("y", "", "");
        });
        assert!(dup.unwrap_err().contains("`y` is used twice"));
        let input_without_start = describe(|t| {
            t.push(
                "u",
                Causality::Input,
                Variability::Continuous,
                None,
                VariableKind::Real { start: None, unit: None, min: None, max: None },
                "",
            );
        });
        assert!(input_without_start.unwrap_err().contains("`u`"));
        let calculated_with_start = describe(|t| {
            t.push(
                "y",
                Causality::Output,
                Variability::Continuous,
                None,
                VariableKind::Real { start: Some(1.0), unit: None, min: None, max: None },
                "",
            );
        });
        assert!(calculated_with_start.unwrap_err().contains("calculated"));
        let start_out_of_range = describe(|t| {
            let vr = t.real_parameter("p", -1.0, "", "");
            t.with_range(vr, Some(0.0), None);
        });
        assert!(start_out_of_range.unwrap_err().contains("outside"));
    }

    #[test]
    fn settable_rules_follow_the_standard() {
        use crate::model_description::SetPhase::*;
        let d = describe(|t| {
            t.real_parameter("fixed", 1.0, "", "");
            t.real_tunable("tunable", 1.0, "", "");
            t.real_input("u", 0.0, "", "");
            t.real_output("y", "", "");
        })
        .unwrap();
        let can = |name: &str, phase| d.md.variable(name).unwrap().settable_in(phase);
        assert!(can("fixed", Instantiated) && can("fixed", InitializationMode) && !can("fixed", StepComplete));
        assert!(can("tunable", StepComplete));
        assert!(can("u", Instantiated) && can("u", InitializationMode) && can("u", StepComplete));
        assert!(!can("y", Instantiated) && !can("y", InitializationMode) && !can("y", StepComplete));
    }
}
