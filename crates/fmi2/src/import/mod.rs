//! Importing a foreign FMI 2.0 Co-Simulation FMU: [`Fmu::load`] unzips it into a directory it owns, reads
//! `modelDescription.xml`, opens `binaries/linux64/<modelIdentifier>.so` and resolves every function;
//! [`Fmu::instantiate`] gives an [`Instance`], a safe typed wrapper that checks every status and frees
//! itself on drop.
//!
//! Statuses map as the standard means them: fmi2OK and fmi2Warning are success (the FMU has logged what it
//! warns about); fmi2Discard, fmi2Error, fmi2Fatal and fmi2Pending are [`ImportError::FmuCall`], except
//! that `fmi2DoStep`'s fmi2Discard is an outcome ([`StepOutcome::Discarded`]) a master handles. After
//! fmi2Fatal the instance is poisoned: no function may be called again, `fmi2FreeInstance` included, so it
//! is leaked (with its library) rather than freed.

mod archive;
mod error;
mod functions;
pub mod libpython;
mod logger;
pub mod names;

pub use error::{ImportError, InstanceLabel};
pub use logger::{LogRecord, LogSink};

use crate::model_description::{self, BaseType, ModelDescription, ScalarVariable};
use crate::sys::{self, fmi2Boolean, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status, fmi2StatusKind};
use functions::Functions;
use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};
use logger::LoggerEnv;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::fmt::{self, Write as _};
use std::os::unix::ffi::OsStrExt;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// The platform directory under `binaries/` whose libraries this build can load.
pub const PLATFORM: &str = "linux64";

/// A loaded FMU: the extracted archive, its model description and its opened binary. Cheap to clone (the
/// clones share one library); instances keep what they need alive, so an `Fmu` may be dropped before them.
#[derive(Clone)]
pub struct Fmu {
    inner: Arc<Loaded>,
}

/// What an `Fmu` and its instances share. Field order is drop order: the library is unloaded before the
/// directory holding it is removed.
struct Loaded {
    functions: Functions,
    _library: Library,
    directory: tempfile::TempDir,
    path: PathBuf,
    model_description: ModelDescription,
    guid: CString,
    resource_uri: CString,
}

impl fmt::Debug for Fmu {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.inner.path)
            .field("model", &self.inner.model_description.model_name)
            .field("directory", &self.inner.directory.path())
            .finish_non_exhaustive()
    }
}

impl Fmu {
    /// Loads the `.fmu` at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<Fmu, ImportError> {
        let path = path.as_ref().to_owned();
        let directory = tempfile::Builder::new().prefix("fmi2-import-").tempdir().map_err(|e| {
            ImportError::Extract { path: path.clone(), reason: format!("creating a temporary directory: {e}") }
        })?;
        archive::extract(&path, directory.path())?;

        let md_path = directory.path().join("modelDescription.xml");
        if !md_path.is_file() {
            return Err(ImportError::MissingModelDescription { path });
        }
        let xml = std::fs::read(&md_path).map_err(|e| ImportError::Extract {
            path: path.clone(),
            reason: format!("reading modelDescription.xml: {e}"),
        })?;
        let model_description = parse_model_description(&path, &xml)?;
        let model = model_description.model_name.clone();
        if !model_description.fmi_version.starts_with("2.") {
            return Err(ImportError::UnsupportedVersion { path, model, version: model_description.fmi_version });
        }
        let Some(identifier) = model_description.model_identifier().map(str::to_owned) else {
            return Err(ImportError::NotCoSimulation { path, model });
        };

        let relative = format!("binaries/{PLATFORM}/{identifier}.so");
        let binary = directory.path().join(&relative);
        if !binary.is_file() {
            let platforms = std::fs::read_dir(directory.path().join("binaries"))
                .map(|dir| {
                    dir.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).collect::<Vec<_>>()
                })
                .unwrap_or_default();
            return Err(ImportError::MissingBinary { path, model, expected: relative, platforms });
        }
        let bytes = std::fs::read(&binary).map_err(|e| ImportError::LoadLibrary {
            path: path.clone(),
            model: model.clone(),
            binary: relative.clone(),
            reason: e.to_string(),
        })?;
        if libpython::needs_libpython(&bytes) {
            libpython::ensure_loaded().map_err(|reason| ImportError::LibPython {
                path: path.clone(),
                model: model.clone(),
                reason,
            })?;
        }
        drop(bytes);
        // RTLD_NOW: an unresolvable symbol is an error here rather than a crash in the middle of a step.
        // SAFETY: opening the library runs its initializers; that is what importing an FMU means, and the
        // user chose to trust this file. RTLD_LOCAL keeps its symbols from clashing with other FMUs'.
        let library =
            unsafe { Library::open(Some(&binary), RTLD_NOW | RTLD_LOCAL) }.map_err(|e| ImportError::LoadLibrary {
                path: path.clone(),
                model: model.clone(),
                binary: relative,
                reason: e.to_string(),
            })?;
        // SAFETY: the library claims to be an FMI 2.0 CS binary (its modelDescription says so), so its
        // standard symbols have the standard's types; `Loaded` keeps the library alive with the pointers.
        let functions = unsafe { Functions::load(&library) }.map_err(|missing| ImportError::MissingSymbols {
            path: path.clone(),
            model: model.clone(),
            missing,
        })?;

        let resources = directory.path().join("resources");
        let resources = resources.canonicalize().unwrap_or(resources);
        let resource_uri = CString::new(file_uri(&resources)).map_err(|_| ImportError::Extract {
            path: path.clone(),
            reason: "the resources path contains a NUL byte".into(),
        })?;
        let guid = CString::new(model_description.guid.clone()).map_err(|_| ImportError::ModelDescription {
            path: path.clone(),
            source: model_description::read::ReadError::InvalidAttribute {
                context: "<fmiModelDescription>".into(),
                attribute: "guid",
                value: model_description.guid.clone(),
                expected: "a string without NUL",
            },
        })?;
        Ok(Fmu {
            inner: Arc::new(Loaded {
                functions,
                _library: library,
                directory,
                path,
                model_description,
                guid,
                resource_uri,
            }),
        })
    }

    /// The parsed `modelDescription.xml`.
    pub fn model_description(&self) -> &ModelDescription {
        &self.inner.model_description
    }

    /// The `.fmu` file this was loaded from.
    pub fn path(&self) -> &Path {
        &self.inner.path
    }

    /// The directory the archive was extracted into (removed when the last user of this FMU is dropped).
    pub fn directory(&self) -> &Path {
        self.inner.directory.path()
    }

    /// The `fmuResourceLocation` given to `fmi2Instantiate`: the `file://` URI of the extracted `resources/`.
    pub fn resource_uri(&self) -> &str {
        // The URI is ASCII by construction (file_uri percent-encodes everything else).
        self.inner.resource_uri.to_str().unwrap_or_default()
    }

    /// The variable with this name, or [`ImportError::UnknownVariable`] with the nearest name as suggestion.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, ImportError> {
        let md = &self.inner.model_description;
        md.variable(name).ok_or_else(|| ImportError::UnknownVariable {
            fmu: md.model_name.clone(),
            name: name.to_owned(),
            suggestion: names::suggest(name, md.variables.iter().map(|v| v.name.as_str())),
        })
    }

    /// What the binary's `fmi2GetVersion` answers (should be "2.0").
    pub fn version(&self) -> String {
        // SAFETY: a resolved FMI function taking no argument; the library is loaded while self lives.
        let p = unsafe { (self.inner.functions.get_version)() };
        // SAFETY: the standard says it returns a static NUL-terminated string; NULL is handled.
        unsafe { c_text(p) }
    }

    /// What the binary's `fmi2GetTypesPlatform` answers (should be "default").
    pub fn types_platform(&self) -> String {
        // SAFETY: as in `version`.
        let p = unsafe { (self.inner.functions.get_types_platform)() };
        // SAFETY: as in `version`.
        unsafe { c_text(p) }
    }

    /// Creates a Co-Simulation instance (`fmi2Instantiate`). `sink` receives the instance's log messages,
    /// on the thread that called into the FMU.
    pub fn instantiate(
        &self,
        name: &str,
        visible: bool,
        logging_on: bool,
        sink: impl Fn(LogRecord) + Send + 'static,
    ) -> Result<Instance, ImportError> {
        let label = InstanceLabel { model: self.inner.model_description.model_name.clone(), instance: name.to_owned() };
        let Ok(c_name) = CString::new(name) else {
            return Err(ImportError::InvalidArgument {
                fmu: label,
                function: "fmi2Instantiate",
                reason: "the instance name contains a NUL byte".into(),
            });
        };
        // Both boxes are handed to the FMU as raw pointers and reclaimed after fmi2FreeInstance (Drop).
        let env = Box::into_raw(LoggerEnv::new(name, Box::new(sink)));
        let callbacks = Box::into_raw(Box::new(fmi2CallbackFunctions {
            logger: Some(logger::fmi2rs_logger),
            allocateMemory: Some(logger::fmi2rs_calloc),
            freeMemory: Some(logger::fmi2rs_free),
            stepFinished: None,
            componentEnvironment: env.cast::<c_void>(),
        }));
        // SAFETY: every string is NUL-terminated and outlives the instance (the instance keeps c_name, the
        // Arc keeps guid and the URI); `callbacks` and its environment stay valid until after
        // fmi2FreeInstance, as FMI 2.0 requires of the callback struct.
        let component = unsafe {
            (self.inner.functions.instantiate)(
                c_name.as_ptr(),
                sys::fmi2Type::fmi2CoSimulation as c_int,
                self.inner.guid.as_ptr(),
                self.inner.resource_uri.as_ptr(),
                callbacks,
                fmi2Boolean::from(visible),
                fmi2Boolean::from(logging_on),
            )
        };
        if component.is_null() {
            // SAFETY: the FMU failed to instantiate, so it holds no reference to the boxes: reclaim them.
            unsafe {
                drop(Box::from_raw(callbacks));
                drop(Box::from_raw(env));
            }
            return Err(ImportError::InstantiateFailed { fmu: label });
        }
        static NEXT_ID: AtomicU64 = AtomicU64::new(1);
        Ok(Instance {
            fmu: Arc::clone(&self.inner),
            component,
            label,
            phase: Phase::Instantiated,
            time: None,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
            states: Vec::new(),
            next_state: 0,
            booleans: Vec::new(),
            env,
            callbacks,
            _name: c_name,
        })
    }
}

fn parse_model_description(path: &Path, xml: &[u8]) -> Result<ModelDescription, ImportError> {
    let text = std::str::from_utf8(xml).map_err(|e| ImportError::Extract {
        path: path.to_owned(),
        reason: format!("modelDescription.xml is not UTF-8: {e}"),
    })?;
    model_description::read::parse(text).map_err(|source| {
        // An FMI 1.0 or 3.0 file fails the 2.0 reader for lack of 2.0's attributes; say what it is instead.
        let version = roxmltree::Document::parse(text)
            .ok()
            .and_then(|d| d.root_element().attribute("fmiVersion").map(str::to_owned));
        match version {
            Some(version) if !version.starts_with("2.") => {
                ImportError::UnsupportedVersion { path: path.to_owned(), model: String::from("?"), version }
            }
            _ => ImportError::ModelDescription { path: path.to_owned(), source },
        }
    })
}

/// The `file://` URI of an absolute path, percent-encoding every byte but RFC 3986's unreserved ones and `/`.
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for &b in path.as_os_str().as_bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~' | b'/') {
            uri.push(char::from(b));
        } else {
            let _ = write!(uri, "%{b:02X}");
        }
    }
    uri
}

/// Copies a C string from the FMU; NULL reads as empty.
///
/// # Safety
/// `p` is NULL or NUL-terminated and valid for the duration of the call.
unsafe fn c_text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: per this function's contract.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Where an instance is in the FMI 2.0 Co-Simulation state machine, as far as the importer needs to know
/// (what to call on drop, whether it may call at all).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    InitializationMode,
    /// After `fmi2ExitInitializationMode`: stepping (stepComplete, stepFailed, …).
    Initialized,
    Terminated,
    /// The FMU answered fmi2Error: only reset, free, FMU-state and get calls are meaningful.
    Error,
    /// The FMU answered fmi2Fatal: nothing may be called.
    Fatal,
}

/// What a `fmi2DoStep` achieved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepOutcome {
    /// fmi2OK or fmi2Warning: the step reached `t + h`.
    Completed,
    /// fmi2Discard: the FMU could not complete the step; `fmi2GetRealStatus(fmi2LastSuccessfulTime)`
    /// ([`Instance::get_real_status`]) tells how far it got.
    Discarded,
}

/// A handle to an FMU state saved by [`Instance::get_fmu_state`] or [`Instance::deserialize_fmu_state`].
/// It belongs to that instance, which frees it with [`Instance::free_fmu_state`] or, at the latest, when the
/// instance is dropped.
#[derive(Debug, PartialEq, Eq)]
pub struct FmuState {
    instance: u64,
    id: u64,
}

/// One FMU instance (`fmi2Component`). Calls take `&mut self`: an instance is used by one thread at a time.
pub struct Instance {
    fmu: Arc<Loaded>,
    component: fmi2Component,
    label: InstanceLabel,
    phase: Phase,
    /// The current communication point, once the experiment is set up (for error messages).
    time: Option<f64>,
    /// Unique in the process, to tie FMU states to their instance.
    id: u64,
    /// The FMU states not freed yet, by handle id.
    states: Vec<(u64, fmi2FMUstate)>,
    next_state: u64,
    /// Scratch buffer for Boolean values (`fmi2Boolean` is an int, ours are `bool`).
    booleans: Vec<fmi2Boolean>,
    /// The logger's environment and the callback struct: owned here, freed after fmi2FreeInstance.
    env: *mut LoggerEnv,
    callbacks: *mut fmi2CallbackFunctions,
    /// The instance name as given to the FMU, kept for FMUs that keep the pointer.
    _name: CString,
}

// SAFETY: the raw pointers are owned by the instance (env, callbacks) or are the FMU's handles for it
// (component, states). FMI 2.0 lets an instance be called from any thread as long as calls do not overlap;
// `&mut self` on every call ensures that, and `Instance` is deliberately not `Sync`. The log sink is `Send`.
unsafe impl Send for Instance {}

impl fmt::Debug for Instance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Instance")
            .field("label", &self.label)
            .field("phase", &self.phase)
            .field("time", &self.time)
            .finish_non_exhaustive()
    }
}

impl Instance {
    /// The model and instance name, as errors show them.
    pub fn label(&self) -> &InstanceLabel {
        &self.label
    }

    /// The model description of the FMU this instance belongs to.
    pub fn model_description(&self) -> &ModelDescription {
        &self.fmu.model_description
    }

    /// The current communication point: the start time after `setup_experiment`, then `t + h` after each
    /// completed step.
    pub fn time(&self) -> Option<f64> {
        self.time
    }

    /// Whether an earlier call returned fmi2Fatal (then every call fails with [`ImportError::Poisoned`]).
    pub fn is_poisoned(&self) -> bool {
        self.phase == Phase::Fatal
    }

    #[inline]
    fn guard(&self, function: &'static str) -> Result<(), ImportError> {
        if self.phase == Phase::Fatal {
            return Err(ImportError::Poisoned { fmu: self.label.clone(), function });
        }
        Ok(())
    }

    #[inline]
    fn same_len(&self, function: &'static str, vrs: usize, values: usize) -> Result<(), ImportError> {
        if vrs != values {
            return Err(self.invalid(function, format!("{vrs} value references but {values} values")));
        }
        Ok(())
    }

    #[cold]
    fn invalid(&self, function: &'static str, reason: String) -> ImportError {
        ImportError::InvalidArgument { fmu: self.label.clone(), function, reason }
    }

    /// Maps a returned status: OK and Warning pass; anything else is an error, and moves the instance to
    /// Error or Fatal. `vrs` names the variables of a get/set call in the error.
    #[inline]
    fn check(
        &mut self,
        function: &'static str,
        raw: c_int,
        vrs: Option<(&[u32], BaseType)>,
    ) -> Result<fmi2Status, ImportError> {
        match fmi2Status::from_raw(raw) {
            s @ (fmi2Status::fmi2OK | fmi2Status::fmi2Warning) => Ok(s),
            s => Err(self.failed(function, s, vrs)),
        }
    }

    #[cold]
    fn failed(&mut self, function: &'static str, status: fmi2Status, vrs: Option<(&[u32], BaseType)>) -> ImportError {
        match status {
            fmi2Status::fmi2Fatal => self.phase = Phase::Fatal,
            fmi2Status::fmi2Error => self.phase = Phase::Error,
            _ => {}
        }
        // Only on the error path: look up every variable's name (unknown references by number).
        let variables = match vrs {
            Some((vrs, base)) => {
                let md = &self.fmu.model_description;
                vrs.iter()
                    .map(|&vr| {
                        md.variables
                            .iter()
                            .find(|v| v.value_reference == vr && v.kind.base_type() == base)
                            .map_or_else(|| format!("value reference {vr}"), |v| v.name.clone())
                    })
                    .collect()
            }
            None => Vec::new(),
        };
        ImportError::FmuCall { fmu: self.label.clone(), function, status, time: self.time, variables }
    }

    /// `fmi2SetDebugLogging`: switches the FMU's logging on or off for the given categories (all if empty).
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Result<(), ImportError> {
        const F: &str = "fmi2SetDebugLogging";
        self.guard(F)?;
        let owned = categories
            .iter()
            .map(|c| CString::new(*c))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| self.invalid(F, "a category contains a NUL byte".into()))?;
        let pointers: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: component is live (not freed, not Fatal); the array holds `len` valid C strings that
        // outlive the call.
        let raw = unsafe {
            (self.fmu.functions.set_debug_logging)(
                self.component,
                fmi2Boolean::from(logging_on),
                pointers.len(),
                pointers.as_ptr(),
            )
        };
        self.check(F, raw, None).map(drop)
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), ImportError> {
        const F: &str = "fmi2SetupExperiment";
        self.guard(F)?;
        // SAFETY: component is live; plain values only.
        let raw = unsafe {
            (self.fmu.functions.setup_experiment)(
                self.component,
                fmi2Boolean::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time,
                fmi2Boolean::from(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check(F, raw, None)?;
        self.time = Some(start_time);
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), ImportError> {
        const F: &str = "fmi2EnterInitializationMode";
        self.guard(F)?;
        // SAFETY: component is live.
        let raw = unsafe { (self.fmu.functions.enter_initialization_mode)(self.component) };
        self.check(F, raw, None)?;
        self.phase = Phase::InitializationMode;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), ImportError> {
        const F: &str = "fmi2ExitInitializationMode";
        self.guard(F)?;
        // SAFETY: component is live.
        let raw = unsafe { (self.fmu.functions.exit_initialization_mode)(self.component) };
        self.check(F, raw, None)?;
        self.phase = Phase::Initialized;
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), ImportError> {
        const F: &str = "fmi2Terminate";
        self.guard(F)?;
        // SAFETY: component is live.
        let raw = unsafe { (self.fmu.functions.terminate)(self.component) };
        self.check(F, raw, None)?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the state right after instantiation.
    pub fn reset(&mut self) -> Result<(), ImportError> {
        const F: &str = "fmi2Reset";
        self.guard(F)?;
        // SAFETY: component is live.
        let raw = unsafe { (self.fmu.functions.reset)(self.component) };
        self.check(F, raw, None)?;
        self.phase = Phase::Instantiated;
        self.time = None;
        Ok(())
    }

    /// `fmi2GetReal`: `values[i]` receives the variable with value reference `vrs[i]`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), ImportError> {
        const F: &str = "fmi2GetReal";
        self.guard(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        // SAFETY: component is live; both arrays hold vrs.len() elements; the FMU writes only `values`.
        let raw =
            unsafe { (self.fmu.functions.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check(F, raw, Some((vrs, BaseType::Real))).map(drop)
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), ImportError> {
        const F: &str = "fmi2SetReal";
        self.guard(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        // SAFETY: component is live; both arrays hold vrs.len() elements and are only read.
        let raw = unsafe { (self.fmu.functions.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(F, raw, Some((vrs, BaseType::Real))).map(drop)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), ImportError> {
        const F: &str = "fmi2GetInteger";
        self.guard(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        // SAFETY: as in get_real; fmi2Integer is i32.
        let raw =
            unsafe { (self.fmu.functions.get_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check(F, raw, Some((vrs, BaseType::Integer))).map(drop)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), ImportError> {
        const F: &str = "fmi2SetInteger";
        self.guard(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        // SAFETY: as in set_real; fmi2Integer is i32.
        let raw = unsafe { (self.fmu.functions.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(F, raw, Some((vrs, BaseType::Integer))).map(drop)
    }

    /// `fmi2GetBoolean` (any non-zero `fmi2Boolean` reads as true).
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), ImportError> {
        const F: &str = "fmi2GetBoolean";
        self.guard(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        let mut buffer = std::mem::take(&mut self.booleans);
        buffer.clear();
        buffer.resize(vrs.len(), sys::fmi2False);
        // SAFETY: as in get_real, with the scratch buffer of vrs.len() fmi2Booleans.
        let raw =
            unsafe { (self.fmu.functions.get_boolean)(self.component, vrs.as_ptr(), vrs.len(), buffer.as_mut_ptr()) };
        let result = self.check(F, raw, Some((vrs, BaseType::Boolean)));
        if result.is_ok() {
            for (v, b) in values.iter_mut().zip(&buffer) {
                *v = *b != sys::fmi2False;
            }
        }
        self.booleans = buffer;
        result.map(drop)
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), ImportError> {
        const F: &str = "fmi2SetBoolean";
        self.guard(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        let mut buffer = std::mem::take(&mut self.booleans);
        buffer.clear();
        buffer.extend(values.iter().map(|&b| fmi2Boolean::from(b)));
        // SAFETY: as in set_real, with the scratch buffer of vrs.len() fmi2Booleans.
        let raw = unsafe { (self.fmu.functions.set_boolean)(self.component, vrs.as_ptr(), vrs.len(), buffer.as_ptr()) };
        self.booleans = buffer;
        self.check(F, raw, Some((vrs, BaseType::Boolean))).map(drop)
    }

    /// `fmi2GetString`: the strings are copied at once (the FMU's pointers are valid only until its next call);
    /// NULL reads as empty, invalid UTF-8 is replaced.
    pub fn get_string(&mut self, vrs: &[u32], values: &mut [String]) -> Result<(), ImportError> {
        const F: &str = "fmi2GetString";
        self.guard(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        let mut pointers: Vec<sys::fmi2String> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: as in get_real, with an array of vrs.len() string pointers.
        let raw =
            unsafe { (self.fmu.functions.get_string)(self.component, vrs.as_ptr(), vrs.len(), pointers.as_mut_ptr()) };
        self.check(F, raw, Some((vrs, BaseType::String)))?;
        for (v, &p) in values.iter_mut().zip(&pointers) {
            // SAFETY: the FMU returned NULL or NUL-terminated strings valid until its next call; we copy now.
            *v = unsafe { c_text(p) };
        }
        Ok(())
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), ImportError> {
        const F: &str = "fmi2SetString";
        self.guard(F)?;
        self.same_len(F, vrs.len(), values.len())?;
        let owned = values
            .iter()
            .map(|s| CString::new(*s))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| self.invalid(F, "a value contains a NUL byte".into()))?;
        let pointers: Vec<sys::fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: as in set_real, with vrs.len() C strings that outlive the call (the FMU copies them).
        let raw =
            unsafe { (self.fmu.functions.set_string)(self.component, vrs.as_ptr(), vrs.len(), pointers.as_ptr()) };
        self.check(F, raw, Some((vrs, BaseType::String))).map(drop)
    }

    /// `fmi2DoStep` from communication point `t` over `h`. fmi2Discard is [`StepOutcome::Discarded`]; Error,
    /// Fatal and Pending (this importer never asks for asynchronous steps) are errors.
    pub fn do_step(&mut self, t: f64, h: f64, no_set_fmu_state_prior: bool) -> Result<StepOutcome, ImportError> {
        const F: &str = "fmi2DoStep";
        self.guard(F)?;
        // SAFETY: component is live; plain values only.
        let raw =
            unsafe { (self.fmu.functions.do_step)(self.component, t, h, fmi2Boolean::from(no_set_fmu_state_prior)) };
        match fmi2Status::from_raw(raw) {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => {
                self.time = Some(t + h);
                Ok(StepOutcome::Completed)
            }
            fmi2Status::fmi2Discard => Ok(StepOutcome::Discarded),
            s => {
                self.time = Some(t);
                Err(self.failed(F, s, None))
            }
        }
    }

    /// `fmi2GetRealStatus`, e.g. with `fmi2LastSuccessfulTime` after a discarded step.
    pub fn get_real_status(&mut self, kind: fmi2StatusKind) -> Result<f64, ImportError> {
        const F: &str = "fmi2GetRealStatus";
        self.guard(F)?;
        let mut value = 0.0;
        // SAFETY: component is live; the FMU writes one f64.
        let raw = unsafe { (self.fmu.functions.get_real_status)(self.component, kind as c_int, &mut value) };
        self.check(F, raw, None)?;
        Ok(value)
    }

    /// `fmi2GetBooleanStatus`, e.g. with `fmi2Terminated` (the FMU wants the simulation to end).
    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind) -> Result<bool, ImportError> {
        const F: &str = "fmi2GetBooleanStatus";
        self.guard(F)?;
        let mut value = sys::fmi2False;
        // SAFETY: component is live; the FMU writes one fmi2Boolean.
        let raw = unsafe { (self.fmu.functions.get_boolean_status)(self.component, kind as c_int, &mut value) };
        self.check(F, raw, None)?;
        Ok(value != sys::fmi2False)
    }

    fn state_pointer(&self, function: &'static str, state: &FmuState) -> Result<fmi2FMUstate, ImportError> {
        if state.instance != self.id {
            return Err(self.invalid(function, "the FMU state belongs to another instance".into()));
        }
        self.states
            .iter()
            .find(|(id, _)| *id == state.id)
            .map(|(_, p)| *p)
            .ok_or_else(|| self.invalid(function, "the FMU state was freed".into()))
    }

    fn new_state(&mut self, pointer: fmi2FMUstate) -> FmuState {
        self.next_state += 1;
        self.states.push((self.next_state, pointer));
        FmuState { instance: self.id, id: self.next_state }
    }

    /// `fmi2GetFMUstate` into a new state.
    pub fn get_fmu_state(&mut self) -> Result<FmuState, ImportError> {
        const F: &str = "fmi2GetFMUstate";
        self.guard(F)?;
        let mut pointer: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: component is live; a NULL state asks the FMU to allocate a new one.
        let raw = unsafe { (self.fmu.functions.get_fmu_state)(self.component, &mut pointer) };
        self.check(F, raw, None)?;
        Ok(self.new_state(pointer))
    }

    /// `fmi2GetFMUstate` into an existing state, overwriting it (no allocation in the FMU, usually).
    pub fn update_fmu_state(&mut self, state: &FmuState) -> Result<(), ImportError> {
        const F: &str = "fmi2GetFMUstate";
        self.guard(F)?;
        let mut pointer = self.state_pointer(F, state)?;
        // SAFETY: component is live; pointer is a state this FMU gave this instance and not freed.
        let raw = unsafe { (self.fmu.functions.get_fmu_state)(self.component, &mut pointer) };
        // The FMU may have reallocated it.
        if let Some(entry) = self.states.iter_mut().find(|(id, _)| *id == state.id) {
            entry.1 = pointer;
        }
        self.check(F, raw, None).map(drop)
    }

    /// `fmi2SetFMUstate`: restores a saved state.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<(), ImportError> {
        const F: &str = "fmi2SetFMUstate";
        self.guard(F)?;
        let pointer = self.state_pointer(F, state)?;
        // SAFETY: component is live; pointer is a live state of this instance.
        let raw = unsafe { (self.fmu.functions.set_fmu_state)(self.component, pointer) };
        self.check(F, raw, None)?;
        if self.phase == Phase::Error {
            // Restoring a state is one of the ways out of the error state (FMI 2.0 §2.1.3).
            self.phase = Phase::Initialized;
        }
        Ok(())
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_fmu_state(&mut self, state: FmuState) -> Result<(), ImportError> {
        const F: &str = "fmi2FreeFMUstate";
        self.guard(F)?;
        let mut pointer = self.state_pointer(F, &state)?;
        self.states.retain(|(id, _)| *id != state.id);
        // SAFETY: component is live; pointer is a live state of this instance, forgotten by us above.
        let raw = unsafe { (self.fmu.functions.free_fmu_state)(self.component, &mut pointer) };
        self.check(F, raw, None).map(drop)
    }

    /// `fmi2SerializedFMUstateSize` then `fmi2SerializeFMUstate`.
    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>, ImportError> {
        const F: &str = "fmi2SerializeFMUstate";
        self.guard(F)?;
        let pointer = self.state_pointer(F, state)?;
        let mut size = 0usize;
        // SAFETY: component is live; pointer is a live state of this instance; the FMU writes one usize.
        let raw = unsafe { (self.fmu.functions.serialized_fmu_state_size)(self.component, pointer, &mut size) };
        self.check("fmi2SerializedFMUstateSize", raw, None)?;
        let mut bytes = Vec::new();
        bytes.try_reserve_exact(size).map_err(|_| {
            self.invalid(F, format!("the FMU reports a serialized state of {size} bytes, which cannot be allocated"))
        })?;
        bytes.resize(size, 0);
        // SAFETY: as above; the buffer holds exactly `size` bytes for the FMU to write.
        let raw = unsafe {
            (self.fmu.functions.serialize_fmu_state)(
                self.component,
                pointer,
                bytes.as_mut_ptr().cast::<sys::fmi2Byte>(),
                size,
            )
        };
        self.check(F, raw, None)?;
        Ok(bytes)
    }

    /// `fmi2DeSerializeFMUstate` into a new state.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, ImportError> {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.guard(F)?;
        let mut pointer: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: component is live; the FMU reads bytes.len() bytes and allocates a new state.
        let raw = unsafe {
            (self.fmu.functions.deserialize_fmu_state)(
                self.component,
                bytes.as_ptr().cast::<sys::fmi2Byte>(),
                bytes.len(),
                &mut pointer,
            )
        };
        self.check(F, raw, None)?;
        Ok(self.new_state(pointer))
    }
}

impl Drop for Instance {
    /// Terminates a stepping instance, frees its FMU states and the instance. After fmi2Fatal nothing may be
    /// called: the instance, its callbacks and its library are leaked instead.
    fn drop(&mut self) {
        let f = self.fmu.functions;
        if self.phase == Phase::Fatal {
            std::mem::forget(Arc::clone(&self.fmu));
            return;
        }
        if self.phase == Phase::Initialized {
            // SAFETY: component is live; the status is irrelevant as the instance goes away.
            let _ = unsafe { (f.terminate)(self.component) };
        }
        for (_, mut pointer) in std::mem::take(&mut self.states) {
            // SAFETY: component is live; each pointer is a live state of this instance, freed once.
            let _ = unsafe { (f.free_fmu_state)(self.component, &mut pointer) };
        }
        // SAFETY: component is live and freed exactly once, here; no call follows.
        unsafe { (f.free_instance)(self.component) };
        // SAFETY: both boxes came from Box::into_raw in `instantiate` and the FMU, now freed, no longer
        // uses them.
        unsafe {
            drop(Box::from_raw(self.callbacks));
            drop(Box::from_raw(self.env));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_are_percent_encoded() {
        assert_eq!(file_uri(Path::new("/tmp/fmi2-import-abc/resources")), "file:///tmp/fmi2-import-abc/resources");
        assert_eq!(file_uri(Path::new("/home/a b/ü#%/r")), "file:///home/a%20b/%C3%BC%23%25/r");
    }
}
