//! A fuzzer for the exporter's FMI 2.0 Co-Simulation state machine (issue 15): random sequences of FMI calls,
//! valid and invalid, in every state, through the C ABI of three exported FMUs — the oscillator in-process
//! (`oscillator::__fmi2_exports`), the plant and the controller from their packed FMUs in `target/fmu`.
//!
//! The plant and the controller are loaded with `libloading`, not linked: the exported functions are
//! `#[no_mangle]`, so two FMU crates linked into one test binary would define the same symbols, and a call
//! through either crate's path would reach whichever definition the linker kept. The packed FMUs are built
//! by `FMU_PROFILE=dev cargo run -p xtask -- pack` (scripts/test.sh does it); without them those two tests
//! say so and pass, unless `REQUIRE_ALL` is set.
//!
//! The test keeps its own model of the state machine (FMI 2.0 §4.2.4, the table of the functions allowed in
//! each state) and checks after every call: the process survives and no panic was caught at the boundary
//! (the exporter logs one as "internal error (panic)"), a call illegal in the state returns fmi2Error, a
//! legal call returns what the arguments ask for and moves the model's state as documented, a refusal names
//! the state the model is in, and getters return finite Reals while the instance is not in Error.
//!
//! The default run makes about 10⁵ calls (a fixed seed, so it is the same run every time). A longer run:
//! `FUZZ_CALLS=10000000 cargo test -p fmi2 --test fuzz_state_machine -- --nocapture` (`FUZZ_SEED=<u64>` for
//! another sequence); every run prints its calls per second and a count of calls per function and state.

mod common;

use fmi2::import::Fmu;
use fmi2::model_description::VariableKind;
use fmi2::model_description::{BaseType, Causality, Initial, ModelDescription, ScalarVariable, Variability};
use fmi2::sys::*;
use libloading::Library;
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};
use std::cell::{Cell, RefCell};
use std::collections::{BTreeMap, HashMap};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::time::Instant;

macro_rules! api {
    ($($field:ident: $ty:ident = $name:ident,)*) => {
        /// The C entry points of one FMU binary.
        #[derive(Clone, Copy)]
        struct Api {
            $($field: $ty,)*
        }

        impl Api {
            /// The oscillator linked into this test.
            fn oscillator() -> Self {
                use oscillator::__fmi2_exports as x;
                Self { $($field: x::$name,)* }
            }

            /// The same functions of a loaded FMU binary.
            ///
            /// # Safety
            /// `lib` is an FMI 2.0 binary (each symbol has the standard's signature); the pointers are used
            /// only while it stays loaded.
            unsafe fn load(lib: &Library) -> Result<Self, String> {
                Ok(Self {
                    $($field: *unsafe { lib.get::<$ty>(concat!(stringify!($name), "\0").as_bytes()) }
                        .map_err(|e| format!("{}: {e}", stringify!($name)))?,)*
                })
            }
        }
    };
}

api! {
    types_platform: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform,
    version: fmi2GetVersionTYPE = fmi2GetVersion,
    set_debug_logging: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging,
    instantiate: fmi2InstantiateTYPE = fmi2Instantiate,
    free_instance: fmi2FreeInstanceTYPE = fmi2FreeInstance,
    setup_experiment: fmi2SetupExperimentTYPE = fmi2SetupExperiment,
    enter_init: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode,
    exit_init: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode,
    terminate: fmi2TerminateTYPE = fmi2Terminate,
    reset: fmi2ResetTYPE = fmi2Reset,
    get_real: fmi2GetRealTYPE = fmi2GetReal,
    get_integer: fmi2GetIntegerTYPE = fmi2GetInteger,
    get_boolean: fmi2GetBooleanTYPE = fmi2GetBoolean,
    get_string: fmi2GetStringTYPE = fmi2GetString,
    set_real: fmi2SetRealTYPE = fmi2SetReal,
    set_integer: fmi2SetIntegerTYPE = fmi2SetInteger,
    set_boolean: fmi2SetBooleanTYPE = fmi2SetBoolean,
    set_string: fmi2SetStringTYPE = fmi2SetString,
    get_state: fmi2GetFMUstateTYPE = fmi2GetFMUstate,
    set_state: fmi2SetFMUstateTYPE = fmi2SetFMUstate,
    free_state: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate,
    state_size: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize,
    serialize: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate,
    deserialize: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate,
    directional: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative,
    input_derivatives: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives,
    output_derivatives: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives,
    do_step: fmi2DoStepTYPE = fmi2DoStep,
    cancel_step: fmi2CancelStepTYPE = fmi2CancelStep,
    get_status: fmi2GetStatusTYPE = fmi2GetStatus,
    get_real_status: fmi2GetRealStatusTYPE = fmi2GetRealStatus,
    get_integer_status: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus,
    get_boolean_status: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus,
    get_string_status: fmi2GetStringStatusTYPE = fmi2GetStringStatus,
}

// ---------------------------------------------------------------------------------------------------------
// Logging: the importer's variadic C logger (src/import/logger.c) formats each message and forwards it to
// the function named in the environment's header (`struct fmi2rs_env`: a magic number, then that function).

extern "C" {
    fn fmi2rs_logger(
        env: fmi2ComponentEnvironment,
        name: fmi2String,
        status: c_int,
        cat: fmi2String,
        msg: fmi2String,
        ...
    );
}

/// `FMI2RS_ENV_MAGIC` of logger.c.
const ENV_MAGIC: u64 = 0x0066_6d69_3272_7321;

#[repr(C)]
struct LogEnv {
    magic: u64,
    forward: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    messages: RefCell<Vec<String>>,
}

/// # Safety
/// `env` is a live [`LogEnv`]; `message` is NULL or NUL-terminated (logger.c's contract).
unsafe extern "C" fn forward(env: *mut c_void, _: *const c_char, _: c_int, _: *const c_char, message: *const c_char) {
    // SAFETY: per the contract; the FMU calls back on the thread that called it, inside that call.
    let env = unsafe { &*(env as *const LogEnv) };
    let text = if message.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()
    };
    env.messages.borrow_mut().push(text);
}

thread_local! {
    /// Panics on this thread (the oscillator's and the exporter's, linked in; the packed FMUs carry their
    /// own std, whose panics are seen through the log only).
    static PANICS: Cell<u64> = const { Cell::new(0) };
}

fn count_panics() {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.with(|p| p.set(p.get() + 1));
            previous(info)
        }));
    });
}

// ---------------------------------------------------------------------------------------------------------
// The FMUs under test.

struct Target {
    name: &'static str,
    api: Api,
    md: ModelDescription,
    guid: CString,
    /// The `file://` URI of the extracted resources, for an FMU that needs them.
    resources: Option<CString>,
    /// The communication step of the default experiment; valid steps are small multiples of it.
    step: f64,
    by_vr: HashMap<u32, ScalarVariable>,
    _lib: Option<Library>,
    _fmu: Option<Fmu>,
}

impl Target {
    fn new(name: &'static str, api: Api, md: ModelDescription, resources: Option<CString>) -> Self {
        let step = md.default_experiment.as_ref().and_then(|d| d.step_size).unwrap_or(1e-3);
        let by_vr = md.variables.iter().map(|v| (v.value_reference, v.clone())).collect();
        let guid = CString::new(md.guid.clone()).expect("a GUID without NUL");
        Self { name, api, md, guid, resources, step, by_vr, _lib: None, _fmu: None }
    }

    fn oscillator() -> Self {
        let md = oscillator::model_description().expect("the oscillator's description").md.clone();
        Self::new("oscillator", Api::oscillator(), md, None)
    }

    /// A packed FMU of target/fmu, or None (with the reason printed) when it is missing and not required.
    fn packed(id: &'static str, needs_resources: bool) -> Option<Self> {
        let path = common::packed(id)?;
        let fmu = Fmu::load(&path).expect("the packed FMU loads");
        let so = fmu.directory().join("binaries").join(fmi2::import::PLATFORM).join(format!("{id}.so"));
        // SAFETY: the FMU's own binary, which Fmu::load has opened and checked already.
        let lib = unsafe { Library::new(&so) }.expect("the binary opens");
        // SAFETY: an FMI 2.0 binary; `lib` lives in the Target as long as the table.
        let api = unsafe { Api::load(&lib) }.expect("every FMI function");
        let resources = needs_resources.then(|| CString::new(fmu.resource_uri()).expect("an ASCII URI"));
        let mut t = Self::new(id, api, fmu.model_description().clone(), resources);
        t._lib = Some(lib);
        t._fmu = Some(fmu);
        Some(t)
    }

    /// The variables of one base type.
    fn of(&self, ty: BaseType) -> Vec<&ScalarVariable> {
        self.md.variables.iter().filter(|v| v.kind.base_type() == ty).collect()
    }
}

// ---------------------------------------------------------------------------------------------------------
// The model of the state machine.

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum St {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}
use St::*;

/// The FMI functions, for the table of allowed states and the coverage count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum F {
    GetTypesPlatform,
    GetVersion,
    Instantiate,
    FreeInstance,
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get(BaseTypeKey),
    Set(BaseTypeKey),
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum BaseTypeKey {
    Real,
    Integer,
    Boolean,
    String,
}

impl BaseTypeKey {
    fn base(self) -> BaseType {
        match self {
            Self::Real => BaseType::Real,
            Self::Integer => BaseType::Integer,
            Self::Boolean => BaseType::Boolean,
            Self::String => BaseType::String,
        }
    }
}

/// Whether FMI 2.0 CS allows `f` in state `s` (§4.2.4, the table after the state machine; steps are
/// synchronous here, so StepInProgress and StepCanceled never occur). Written from the standard, not from
/// the exporter's masks.
fn allowed(f: F, s: St) -> bool {
    let any = s != Fatal;
    match f {
        // (the standard allows nothing after fmi2Fatal; freeing the instance is what a host can still do)
        F::GetTypesPlatform | F::GetVersion | F::Instantiate | F::FreeInstance => true,
        F::SetDebugLogging | F::Reset => any,
        F::GetFMUstate | F::SetFMUstate | F::FreeFMUstate => any,
        F::SerializedFMUstateSize | F::SerializeFMUstate | F::DeSerializeFMUstate => any,
        F::SetupExperiment | F::EnterInitializationMode => s == Instantiated,
        F::ExitInitializationMode => s == InitializationMode,
        F::Terminate => matches!(s, StepComplete | StepFailed),
        F::Get(_) | F::GetDirectionalDerivative => {
            matches!(s, InitializationMode | StepComplete | StepFailed | Terminated | Error)
        }
        F::Set(_) | F::SetRealInputDerivatives => matches!(s, Instantiated | InitializationMode | StepComplete),
        F::GetRealOutputDerivatives => matches!(s, StepComplete | StepFailed | Terminated | Error),
        F::DoStep => s == StepComplete,
        F::CancelStep => false,
        F::GetStatus | F::GetRealStatus | F::GetIntegerStatus | F::GetBooleanStatus | F::GetStringStatus => {
            matches!(s, StepComplete | StepFailed | Terminated)
        }
    }
}

/// Whether FMI 2.0 CS lets `fmi2Set…` set `v` in state `s` (§4.2.4: before initialization variables with
/// initial exact or approx and inputs; during it those with initial exact and inputs; after it inputs and
/// tunable parameters).
fn settable(v: &ScalarVariable, s: St) -> bool {
    if v.variability == Variability::Constant {
        return false;
    }
    let input = v.causality == Causality::Input;
    match s {
        Instantiated => input || matches!(v.effective_initial(), Some(Initial::Exact | Initial::Approx)),
        InitializationMode => input || v.effective_initial() == Some(Initial::Exact),
        StepComplete => input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable),
        _ => false,
    }
}

/// What the instance holds besides its state: FMI time and the experiment's end, saved in FMU states too.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Clock {
    st: St,
    time: f64,
    stop: Option<f64>,
    last_successful: f64,
}

const FRESH: Clock = Clock { st: Instantiated, time: 0.0, stop: None, last_successful: 0.0 };

/// The exporter's rounding tolerance for communication points (a refusal below it would be a false alarm).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

const OK: c_int = fmi2Status::fmi2OK as c_int;
const WARNING: c_int = fmi2Status::fmi2Warning as c_int;
const DISCARD: c_int = fmi2Status::fmi2Discard as c_int;
const ERROR: c_int = fmi2Status::fmi2Error as c_int;
const FATAL: c_int = fmi2Status::fmi2Fatal as c_int;

// ---------------------------------------------------------------------------------------------------------
// The calls, as data proptest generates and shrinks. Indices pick among what exists when the call is made
// (variables, live FMU states, saved bytes), so one sequence means something for every FMU.

#[derive(Debug, Clone)]
enum Text {
    Good,
    Null,
    Empty,
    Wrong,
}

#[derive(Debug, Clone)]
struct InstantiateArgs {
    name: Text,
    fmu_type: c_int,
    guid: Text,
    resources: Text,
    no_callbacks: bool,
    visible: bool,
    logging_on: bool,
}

/// A value reference: of the call's base type, of any variable, or none of the model's.
#[derive(Debug, Clone)]
enum Pick {
    Own(u16),
    Any(u16),
    Unknown(u32),
}

#[derive(Debug, Clone)]
struct Refs {
    picks: Vec<Pick>,
    null_vr: bool,
    null_values: bool,
}

/// A Real to set, relative to the variable's start value and bounds.
#[derive(Debug, Clone, Copy)]
enum RealArg {
    Start,
    Scaled(f64),
    Min,
    Max,
    Value(f64),
}

#[derive(Debug, Clone)]
enum Values {
    Real(Vec<RealArg>),
    Integer(Vec<i32>),
    Boolean(Vec<c_int>),
    /// `None` is a NULL string.
    String(Vec<Option<String>>),
}

#[derive(Debug, Clone, Copy)]
enum TimeArg {
    Now,
    Off(f64),
    Value(f64),
}

#[derive(Debug, Clone, Copy)]
enum StepArg {
    /// k communication steps of the default experiment.
    Steps(u8),
    Value(f64),
    /// To just past the stop time.
    PastStop,
}

/// An FMU state pointer: NULL, a live state (by index), a freed one, or an address the exporter never gave.
#[derive(Debug, Clone, Copy)]
enum Ref {
    Null,
    Live(u8),
    Freed(u8),
    Foreign,
}

/// Serialized bytes to deserialize: saved ones as they were or corrupted, or others.
#[derive(Debug, Clone)]
enum Bytes {
    Saved(u8),
    Flip(u8, u32, u8),
    Truncate(u8, u32),
    Extend(u8, Vec<u8>),
    Garbage(Vec<u8>),
    /// NULL with a non-zero size.
    Null(u16),
}

#[derive(Debug, Clone, Copy)]
enum Buffer {
    Exact,
    Short,
    Long,
    Null,
}

#[derive(Debug, Clone)]
enum Call {
    Platform,
    Instantiate(InstantiateArgs),
    Free,
    /// Any function with a NULL instance (`fmi2FreeInstance(NULL)` included).
    NullInstance(u8),
    DebugLogging {
        on: bool,
        categories: Option<Vec<Text>>,
    },
    Setup {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    Enter,
    Exit,
    Terminate,
    Reset,
    Get(BaseTypeKey, Refs),
    Set(Refs, Values),
    DoStep(TimeArg, StepArg),
    CancelStep,
    Status {
        function: u8,
        kind: c_int,
        null: bool,
    },
    GetState {
        slot_null: bool,
        into: Ref,
    },
    SetState(Ref),
    FreeState {
        slot_null: bool,
        which: Ref,
    },
    StateSize {
        which: Ref,
        null: bool,
    },
    Serialize(Ref, Buffer),
    Deserialize {
        bytes: Bytes,
        slot_null: bool,
        into: Ref,
    },
    Derivatives(u8),
}

fn text() -> impl Strategy<Value = Text> {
    prop_oneof![12 => Just(Text::Good), 1 => Just(Text::Null), 1 => Just(Text::Empty), 1 => Just(Text::Wrong)]
}

fn instantiate_args() -> impl Strategy<Value = InstantiateArgs> {
    let fmu_type = prop_oneof![12 => Just(1), 1 => Just(0), 1 => any::<c_int>()];
    (text(), fmu_type, text(), text(), prop::bool::weighted(0.05), any::<bool>(), any::<bool>()).prop_map(
        |(name, fmu_type, guid, resources, no_callbacks, visible, logging_on)| InstantiateArgs {
            name,
            fmu_type,
            guid,
            resources,
            no_callbacks,
            visible,
            logging_on,
        },
    )
}

fn refs() -> impl Strategy<Value = Refs> {
    let pick = prop_oneof![
        8 => any::<u16>().prop_map(Pick::Own),
        1 => any::<u16>().prop_map(Pick::Any),
        1 => any::<u32>().prop_map(Pick::Unknown),
    ];
    (vec(pick, 0..=5), prop::bool::weighted(0.03), prop::bool::weighted(0.03))
        .prop_map(|(picks, null_vr, null_values)| Refs { picks, null_vr, null_values })
}

/// Odd numbers: NaN, ±∞, huge, tiny, negative, and any bit pattern.
fn odd_real() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e300),
        Just(-1e300),
        Just(f64::MIN_POSITIVE),
        Just(-1.0),
        Just(0.0),
        any::<u64>().prop_map(f64::from_bits),
    ]
}

fn real_arg() -> impl Strategy<Value = RealArg> {
    prop_oneof![
        6 => Just(RealArg::Start),
        6 => (0.5..1.5f64).prop_map(RealArg::Scaled),
        1 => Just(RealArg::Min),
        1 => Just(RealArg::Max),
        2 => odd_real().prop_map(RealArg::Value),
    ]
}

fn values() -> impl Strategy<Value = Values> {
    let boolean = prop_oneof![4 => 0..=1, 1 => any::<c_int>()];
    let letters = vec(prop_oneof![b'a'..=b'z', Just(b'%'), Just(b' ')], 0..8);
    let string = prop_oneof![8 => letters.prop_map(|b| String::from_utf8(b).ok()), 1 => Just(None)];
    prop_oneof![
        8 => vec(real_arg(), 5).prop_map(Values::Real),
        1 => vec(prop_oneof![4 => -2..=2, 1 => any::<i32>()], 5).prop_map(Values::Integer),
        1 => vec(boolean, 5).prop_map(Values::Boolean),
        1 => vec(string, 5).prop_map(Values::String),
    ]
}

fn state_ref() -> impl Strategy<Value = Ref> {
    prop_oneof![
        1 => Just(Ref::Null),
        8 => any::<u8>().prop_map(Ref::Live),
        1 => any::<u8>().prop_map(Ref::Freed),
        1 => Just(Ref::Foreign),
    ]
}

fn bytes() -> impl Strategy<Value = Bytes> {
    prop_oneof![
        4 => any::<u8>().prop_map(Bytes::Saved),
        4 => (any::<u8>(), any::<u32>(), 0..8u8).prop_map(|(i, at, bit)| Bytes::Flip(i, at, bit)),
        2 => (any::<u8>(), any::<u32>()).prop_map(|(i, n)| Bytes::Truncate(i, n)),
        1 => (any::<u8>(), vec(any::<u8>(), 1..8)).prop_map(|(i, b)| Bytes::Extend(i, b)),
        1 => vec(any::<u8>(), 0..64).prop_map(Bytes::Garbage),
        1 => (1..u16::MAX).prop_map(Bytes::Null),
    ]
}

fn time_arg() -> impl Strategy<Value = TimeArg> {
    prop_oneof![
        12 => Just(TimeArg::Now),
        1 => prop_oneof![Just(1e-3), Just(-1e-3), Just(1.0), Just(1e-12)].prop_map(TimeArg::Off),
        1 => odd_real().prop_map(TimeArg::Value),
    ]
}

fn step_arg() -> impl Strategy<Value = StepArg> {
    prop_oneof![
        12 => (1..=3u8).prop_map(StepArg::Steps),
        2 => odd_real().prop_map(StepArg::Value),
        1 => Just(StepArg::PastStop),
    ]
}

fn setup() -> impl Strategy<Value = Call> {
    let tolerance = prop_oneof![Just(None), Just(Some(1e-6)), odd_real().prop_map(Some)];
    let start = prop_oneof![6 => Just(0.0), 1 => Just(0.5), 1 => odd_real()];
    let stop =
        prop_oneof![4 => Just(None), 2 => Just(Some(1.0)), 1 => Just(Some(0.05)), 1 => odd_real().prop_map(Some)];
    (tolerance, start, stop).prop_map(|(tolerance, start, stop)| Call::Setup { tolerance, start, stop })
}

fn base_type() -> impl Strategy<Value = BaseTypeKey> {
    prop_oneof![
        8 => Just(BaseTypeKey::Real),
        1 => Just(BaseTypeKey::Integer),
        1 => Just(BaseTypeKey::Boolean),
        1 => Just(BaseTypeKey::String),
    ]
}

fn call() -> impl Strategy<Value = Call> {
    let categories = prop_oneof![2 => Just(None), 1 => vec(text(), 0..3).prop_map(Some)];
    prop_oneof![
        1 => Just(Call::Platform),
        1 => instantiate_args().prop_map(Call::Instantiate),
        1 => Just(Call::Free),
        1 => any::<u8>().prop_map(Call::NullInstance),
        1 => (any::<bool>(), categories).prop_map(|(on, categories)| Call::DebugLogging { on, categories }),
        4 => setup(),
        10 => Just(Call::Enter),
        10 => Just(Call::Exit),
        1 => Just(Call::Terminate),
        1 => Just(Call::Reset),
        16 => (base_type(), refs()).prop_map(|(t, r)| Call::Get(t, r)),
        8 => (refs(), values()).prop_map(|(r, v)| Call::Set(r, v)),
        20 => (time_arg(), step_arg()).prop_map(|(t, h)| Call::DoStep(t, h)),
        1 => Just(Call::CancelStep),
        3 => (0..5u8, prop_oneof![Just(2), Just(3), any::<c_int>()], prop::bool::weighted(0.1))
            .prop_map(|(function, kind, null)| Call::Status { function, kind, null }),
        4 => (prop::bool::weighted(0.05), prop_oneof![3 => Just(Ref::Null), 1 => state_ref()])
            .prop_map(|(slot_null, into)| Call::GetState { slot_null, into }),
        3 => state_ref().prop_map(Call::SetState),
        2 => (prop::bool::weighted(0.05), state_ref()).prop_map(|(slot_null, which)| Call::FreeState { slot_null, which }),
        2 => (state_ref(), prop::bool::weighted(0.1)).prop_map(|(which, null)| Call::StateSize { which, null }),
        3 => (state_ref(), prop_oneof![8 => Just(Buffer::Exact), 1 => Just(Buffer::Short), 1 => Just(Buffer::Long), 1 => Just(Buffer::Null)])
            .prop_map(|(r, b)| Call::Serialize(r, b)),
        4 => (bytes(), prop::bool::weighted(0.05), prop_oneof![4 => Just(Ref::Null), 1 => state_ref()])
            .prop_map(|(bytes, slot_null, into)| Call::Deserialize { bytes, slot_null, into }),
        1 => (0..3u8).prop_map(Call::Derivatives),
    ]
}

// ---------------------------------------------------------------------------------------------------------
// Running a sequence against one FMU, the model alongside.

/// Calls made, by function and the model's state before the call (None: no instance).
#[derive(Default)]
struct Stats {
    calls: u64,
    by: BTreeMap<(F, Option<St>), u64>,
    /// Legal calls the model failed (fmi2Error or fmi2Discard from a step, initialization or termination).
    model_failures: u64,
    /// Steps refused by the model's own bound on a step's work (fmi2Error, the instance unchanged).
    refused_steps: u64,
    /// Steps completed (fmi2OK or fmi2Warning).
    steps: u64,
}

/// A live FMU state: its address and the clock it saved.
struct Live {
    ptr: usize,
    clock: Clock,
}

/// The most serialized states a sequence keeps (the plant's are large).
const SAVED: usize = 4;

/// No single call may take longer than this (issue 15: every entry point returns in bounded time).
const SLOW_CALL_S: f64 = 5.0;

struct Runner<'t> {
    t: &'t Target,
    stats: &'t RefCell<Stats>,
    env: Box<LogEnv>,
    callbacks: Box<fmi2CallbackFunctions>,
    c: fmi2Component,
    clock: Clock,
    live: Vec<Live>,
    freed: Vec<usize>,
    saved: Vec<(Vec<u8>, Clock)>,
    /// An address no FMU state of this instance has (never dereferenced: the exporter looks states up by
    /// address among the ones it gave out).
    foreign: Box<u64>,
}

type Outcome = Result<(), TestCaseError>;

impl Drop for Runner<'_> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: a live instance of this FMU, freed once.
            unsafe { (self.t.api.free_instance)(self.c) };
        }
    }
}

impl<'t> Runner<'t> {
    fn new(t: &'t Target, stats: &'t RefCell<Stats>) -> Self {
        let env = Box::new(LogEnv { magic: ENV_MAGIC, forward, messages: RefCell::new(Vec::new()) });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi2rs_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*env as *const LogEnv as *mut c_void,
        });
        Self {
            t,
            stats,
            env,
            callbacks,
            c: null_mut(),
            clock: FRESH,
            live: Vec::new(),
            freed: Vec::new(),
            saved: Vec::new(),
            foreign: Box::new(0),
        }
    }

    fn state(&self) -> Option<St> {
        (!self.c.is_null()).then_some(self.clock.st)
    }

    fn fail(&self, what: String) -> TestCaseError {
        let log = self.env.messages.borrow();
        TestCaseError::fail(format!("{}: {what} (state {:?}; log of the call: {log:?})", self.t.name, self.state()))
    }

    /// Makes one call and checks what holds for every call: it returns in bounded time, with a status of
    /// the standard; no panic was caught inside; a call the state forbids is refused with fmi2Error, naming
    /// the state the model is in; a call it allows is not refused as illegal. Returns whether it was legal.
    fn call(&mut self, f: F, run: impl FnOnce(&Api, fmi2Component) -> c_int) -> Result<(bool, c_int), TestCaseError> {
        let st = self.state();
        let legal = st.is_none_or(|s| allowed(f, s));
        self.env.messages.borrow_mut().clear();
        let panics = PANICS.with(Cell::get);
        let started = Instant::now();
        let status = run(&self.t.api, self.c);
        let took = started.elapsed().as_secs_f64();
        {
            let mut stats = self.stats.borrow_mut();
            stats.calls += 1;
            *stats.by.entry((f, st)).or_default() += 1;
        }
        if took > SLOW_CALL_S {
            return Err(self.fail(format!("{f:?} took {took:.1} s")));
        }
        if PANICS.with(Cell::get) != panics {
            return Err(self.fail(format!("{f:?} panicked")));
        }
        if !(OK..=FATAL).contains(&status) {
            return Err(self.fail(format!("{f:?} returned status {status}")));
        }
        if !legal && status != ERROR {
            return Err(self.fail(format!("{f:?} is illegal here but returned {status}")));
        }
        let log = self.env.messages.borrow().clone();
        for m in &log {
            if m.contains("internal error (panic)") {
                return Err(self.fail(format!("{f:?}: a panic was caught at the boundary")));
            }
            if let Some((_, named)) = m.split_once("illegal call sequence: not allowed in state ") {
                if legal || st.is_some_and(|s| format!("{s:?}") != named) {
                    return Err(self.fail(format!("{f:?}: the FMU's state is not the model's")));
                }
            }
        }
        Ok((legal, status))
    }

    /// Checks a legal call's status against what the arguments ask for.
    fn expect(&self, f: F, legal: bool, status: c_int, ok: bool) -> Outcome {
        if legal && (status == OK) != ok && !(ok && status == WARNING) {
            let want = if ok { "fmi2OK" } else { "fmi2Error" };
            return Err(self.fail(format!("{f:?} returned {status}, the arguments ask for {want}")));
        }
        Ok(())
    }

    fn run(&mut self, call: &Call) -> Outcome {
        match call {
            Call::Platform => self.platform(),
            Call::Instantiate(args) => self.instantiate(args),
            Call::Free => self.free(),
            Call::NullInstance(k) => self.null_instance(*k),
            _ => {
                if self.c.is_null() {
                    self.instantiate(&GOOD)?;
                }
                self.with_instance(call)
            }
        }
    }

    fn with_instance(&mut self, call: &Call) -> Outcome {
        match call {
            Call::DebugLogging { on, categories } => self.debug_logging(*on, categories.as_deref()),
            Call::Setup { tolerance, start, stop } => self.setup(*tolerance, *start, *stop),
            Call::Enter => self.transition(F::EnterInitializationMode, InitializationMode),
            Call::Exit => self.transition(F::ExitInitializationMode, StepComplete),
            Call::Terminate => self.transition(F::Terminate, Terminated),
            Call::Reset => self.transition(F::Reset, Instantiated),
            Call::Get(ty, refs) => self.get(*ty, refs),
            Call::Set(refs, values) => self.set(refs, values),
            Call::DoStep(t, h) => self.do_step(*t, *h),
            Call::CancelStep => {
                let (legal, s) = self.call(F::CancelStep, |a, c| unsafe { (a.cancel_step)(c) })?;
                self.expect(F::CancelStep, legal, s, false)
            }
            Call::Status { function, kind, null } => self.status(*function, *kind, *null),
            Call::GetState { slot_null, into } => self.get_state(*slot_null, *into),
            Call::SetState(r) => self.set_state(*r),
            Call::FreeState { slot_null, which } => self.free_state(*slot_null, *which),
            Call::StateSize { which, null } => self.state_size(*which, *null).map(|_| ()),
            Call::Serialize(r, b) => self.serialize(*r, *b),
            Call::Deserialize { bytes, slot_null, into } => self.deserialize(bytes, *slot_null, *into),
            Call::Derivatives(k) => self.derivatives(*k),
            Call::Platform | Call::Instantiate(_) | Call::Free | Call::NullInstance(_) => unreachable!(),
        }
    }
}

const GOOD: InstantiateArgs = InstantiateArgs {
    name: Text::Good,
    fmu_type: 1,
    guid: Text::Good,
    resources: Text::Good,
    no_callbacks: false,
    visible: false,
    logging_on: false,
};

/// A C string for a text argument; `None` for NULL.
fn c_text(t: &Text, good: &CStr, wrong: &str) -> Option<CString> {
    match t {
        Text::Good => Some(good.to_owned()),
        Text::Null => None,
        Text::Empty => Some(CString::default()),
        Text::Wrong => CString::new(wrong).ok(),
    }
}

fn ptr(s: &Option<CString>) -> *const c_char {
    s.as_ref().map_or(null(), |s| s.as_ptr())
}

/// The instance-less calls and the instance's life.
impl Runner<'_> {
    fn platform(&mut self) -> Outcome {
        // SAFETY: both return static strings.
        let (platform, version) =
            unsafe { (CStr::from_ptr((self.t.api.types_platform)()), CStr::from_ptr((self.t.api.version)())) };
        let mut stats = self.stats.borrow_mut();
        *stats.by.entry((F::GetTypesPlatform, None)).or_default() += 1;
        *stats.by.entry((F::GetVersion, None)).or_default() += 1;
        stats.calls += 2;
        drop(stats);
        if platform != c"default" || version != c"2.0" {
            return Err(self.fail(format!("platform {platform:?}, version {version:?}")));
        }
        Ok(())
    }

    fn instantiate(&mut self, a: &InstantiateArgs) -> Outcome {
        self.free()?;
        let name = c_text(&a.name, c"fuzz", "a name with % and spaces");
        let guid = c_text(&a.guid, &self.t.guid, "{00000000-0000-0000-0000-000000000000}");
        let good_resources = self.t.resources.clone().unwrap_or_default();
        let resources = c_text(&a.resources, &good_resources, "file:///nonexistent/fuzz/resources");
        let callbacks: *const fmi2CallbackFunctions = if a.no_callbacks { null() } else { &*self.callbacks };
        let resources_ok = self.t.resources.is_none() || matches!(a.resources, Text::Good);
        let ok = matches!(a.name, Text::Good | Text::Wrong)
            && a.fmu_type == 1
            && matches!(a.guid, Text::Good)
            && !a.no_callbacks
            && resources_ok;
        let mut c = null_mut();
        let f = |api: &Api, _| {
            // SAFETY: NULL or NUL-terminated strings and a callback struct that outlives the instance.
            c = unsafe {
                (api.instantiate)(
                    ptr(&name),
                    a.fmu_type,
                    ptr(&guid),
                    ptr(&resources),
                    callbacks,
                    a.visible.into(),
                    a.logging_on.into(),
                )
            };
            if c.is_null() {
                ERROR
            } else {
                OK
            }
        };
        let (_, status) = self.call(F::Instantiate, f)?;
        if (status == OK) != ok {
            // SAFETY: an instance created just now.
            unsafe { (!c.is_null()).then(|| (self.t.api.free_instance)(c)) };
            return Err(self.fail(format!("fmi2Instantiate with {a:?} returned {c:?}")));
        }
        self.c = c;
        self.clock = FRESH;
        Ok(())
    }

    fn free(&mut self) -> Outcome {
        if self.c.is_null() {
            return Ok(());
        }
        self.call(F::FreeInstance, |api, c| {
            // SAFETY: the live instance, given back once.
            unsafe { (api.free_instance)(c) };
            OK
        })?;
        self.c = null_mut();
        self.live.clear();
        self.freed.clear();
        Ok(())
    }

    /// Functions called with a NULL instance: each refuses with fmi2Error (`fmi2FreeInstance` does nothing).
    fn null_instance(&mut self, k: u8) -> Outcome {
        let (c, mut x, mut s) = (null_mut(), 0.0, null_mut());
        let vr = 0u32;
        let status = match k % 8 {
            0 => unsafe { (self.t.api.do_step)(c, 0.0, self.t.step, 1) },
            1 => unsafe { (self.t.api.get_real)(c, &vr, 1, &mut x) },
            2 => unsafe { (self.t.api.enter_init)(c) },
            3 => unsafe { (self.t.api.set_state)(c, s) },
            4 => unsafe { (self.t.api.get_state)(c, &mut s) },
            5 => unsafe { (self.t.api.reset)(c) },
            6 => unsafe { (self.t.api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0) },
            _ => {
                unsafe { (self.t.api.free_instance)(c) };
                ERROR
            }
        };
        self.stats.borrow_mut().calls += 1;
        if status != ERROR || !s.is_null() {
            return Err(self.fail(format!("call {k} with a NULL instance returned {status}")));
        }
        Ok(())
    }

    fn debug_logging(&mut self, on: bool, categories: Option<&[Text]>) -> Outcome {
        let known = &self.t.md.log_categories;
        let names: Vec<Option<CString>> = categories
            .unwrap_or_default()
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let good = CString::new(known[i % known.len()].0.clone()).expect("a category name");
                c_text(t, &good, "logNoSuchCategory")
            })
            .collect();
        let ptrs: Vec<*const c_char> = names.iter().map(ptr).collect();
        let ok = categories.unwrap_or_default().iter().all(|t| matches!(t, Text::Good));
        let (legal, s) = self.call(F::SetDebugLogging, |a, c| unsafe {
            (a.set_debug_logging)(c, on.into(), ptrs.len(), if ptrs.is_empty() { null() } else { ptrs.as_ptr() })
        })?;
        self.expect(F::SetDebugLogging, legal, s, ok)
    }

    fn setup(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Outcome {
        let (legal, s) = self.call(F::SetupExperiment, |a, c| unsafe {
            (a.setup_experiment)(
                c,
                tolerance.is_some().into(),
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some().into(),
                stop.unwrap_or(0.0),
            )
        })?;
        let ok = start.is_finite() && stop.is_none_or(|s| s >= start);
        self.expect(F::SetupExperiment, legal, s, ok)?;
        if legal && s == OK {
            self.clock = Clock { st: Instantiated, time: start, stop, last_successful: start };
        }
        Ok(())
    }

    /// Enter, exit, terminate, reset: a success moves to `to`; fmi2Error or fmi2Fatal is the model's failure
    /// and moves to Error or Fatal (these calls have no argument to refuse).
    fn transition(&mut self, f: F, to: St) -> Outcome {
        let (legal, s) = self.call(f, |a, c| unsafe {
            match f {
                F::EnterInitializationMode => (a.enter_init)(c),
                F::ExitInitializationMode => (a.exit_init)(c),
                F::Terminate => (a.terminate)(c),
                _ => (a.reset)(c),
            }
        })?;
        if !legal {
            return Ok(());
        }
        match s {
            OK | WARNING if f == F::Reset => self.clock = FRESH,
            OK | WARNING => self.clock.st = to,
            ERROR => {
                self.stats.borrow_mut().model_failures += 1;
                self.clock.st = Error;
            }
            FATAL => self.clock.st = Fatal,
            _ => return Err(self.fail(format!("{f:?} returned {s}"))),
        }
        Ok(())
    }
}

/// Variables: getters and setters.
impl Runner<'_> {
    /// The value references of `refs` for base type `ty`, and whether each is a variable of that type.
    fn resolve(&self, ty: BaseType, refs: &Refs) -> Vec<(u32, Option<&ScalarVariable>)> {
        let own = self.t.of(ty);
        let all = &self.t.md.variables;
        refs.picks
            .iter()
            .map(|p| match p {
                Pick::Own(i) if !own.is_empty() => own[*i as usize % own.len()].value_reference,
                Pick::Any(i) => all[*i as usize % all.len()].value_reference,
                Pick::Own(i) => u32::MAX - u32::from(*i),
                Pick::Unknown(vr) => *vr,
            })
            .map(|vr| (vr, self.t.by_vr.get(&vr).filter(|v| v.kind.base_type() == ty)))
            .collect()
    }

    fn get(&mut self, ty: BaseTypeKey, refs: &Refs) -> Outcome {
        let vrs = self.resolve(ty.base(), refs);
        let n = vrs.len();
        let ok = n == 0 || (!refs.null_vr && !refs.null_values && vrs.iter().all(|(_, v)| v.is_some()));
        let vr: Vec<u32> = vrs.iter().map(|(vr, _)| *vr).collect();
        let vp = if refs.null_vr { null() } else { vr.as_ptr() };
        let (mut reals, mut ints, mut strings) = (vec![f64::NAN; n], vec![-7; n], vec![null::<c_char>(); n]);
        let (legal, s) = self.call(F::Get(ty), |a, c| unsafe {
            let out = |p: *mut c_void| if refs.null_values { null_mut() } else { p };
            match ty {
                BaseTypeKey::Real => (a.get_real)(c, vp, n, out(reals.as_mut_ptr().cast()).cast()),
                BaseTypeKey::Integer => (a.get_integer)(c, vp, n, out(ints.as_mut_ptr().cast()).cast()),
                BaseTypeKey::Boolean => (a.get_boolean)(c, vp, n, out(ints.as_mut_ptr().cast()).cast()),
                BaseTypeKey::String => (a.get_string)(c, vp, n, out(strings.as_mut_ptr().cast()).cast()),
            }
        })?;
        // In Error a model may fail to answer; elsewhere every known variable has a value.
        if self.clock.st != Error || !ok {
            self.expect(F::Get(ty), legal, s, ok)?;
        }
        if !(legal && s == OK && self.clock.st != Error) {
            return Ok(());
        }
        match ty {
            BaseTypeKey::Real if !reals.iter().all(|x| x.is_finite()) => {
                return Err(self.fail(format!("fmi2GetReal {vr:?} gave {reals:?}")));
            }
            BaseTypeKey::Boolean if !ints.iter().all(|b| *b == 0 || *b == 1) => {
                return Err(self.fail(format!("fmi2GetBoolean {vr:?} gave {ints:?}")));
            }
            // SAFETY: fmi2GetString's pointers stay valid until the next call on the instance.
            BaseTypeKey::String
                if !strings.iter().all(|p| !p.is_null() && unsafe { CStr::from_ptr(*p) }.to_str().is_ok()) =>
            {
                return Err(self.fail(format!("fmi2GetString {vr:?} gave a NULL or non-UTF-8 string")));
            }
            _ => {}
        }
        Ok(())
    }

    fn set(&mut self, refs: &Refs, values: &Values) -> Outcome {
        let ty = match values {
            Values::Real(_) => BaseTypeKey::Real,
            Values::Integer(_) => BaseTypeKey::Integer,
            Values::Boolean(_) => BaseTypeKey::Boolean,
            Values::String(_) => BaseTypeKey::String,
        };
        let vrs = self.resolve(ty.base(), refs);
        let n = vrs.len();
        let st = self.clock.st;
        let reals: Vec<f64> = match values {
            Values::Real(r) => vrs.iter().zip(r).map(|((_, v), a)| real_value(*v, *a)).collect(),
            _ => Vec::new(),
        };
        let strings: Vec<Option<CString>> = match values {
            Values::String(s) => s.iter().map(|s| s.as_ref().and_then(|s| CString::new(s.as_str()).ok())).collect(),
            _ => Vec::new(),
        };
        // Refused for sure: a wrong or unknown reference, one the state does not let be set, NaN or a value
        // outside the declared bounds, a NULL string. Otherwise a model may still refuse a value it cannot
        // take (a non-finite one, say), but never a finite Real within the bounds.
        let mut refused = (refs.null_vr || refs.null_values) && n > 0;
        let mut plain = true;
        for (i, (_, v)) in vrs.iter().enumerate() {
            let Some(v) = v else {
                refused = true;
                continue;
            };
            refused |= !settable(v, st);
            match (values, &v.kind) {
                (Values::Real(_), VariableKind::Real { min, max, .. }) => {
                    let x = reals[i];
                    refused |= x.is_nan() || min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m);
                    plain &= x.is_finite();
                }
                (Values::Integer(x), VariableKind::Integer { min, max, .. }) => {
                    refused |= min.is_some_and(|m| x[i] < m) || max.is_some_and(|m| x[i] > m);
                }
                (Values::String(_), _) => refused |= strings[i].is_none(),
                _ => {}
            }
        }
        let vr: Vec<u32> = vrs.iter().map(|(vr, _)| *vr).collect();
        let vp = if refs.null_vr { null() } else { vr.as_ptr() };
        let string_ptrs: Vec<*const c_char> = strings.iter().map(ptr).collect();
        let (legal, s) = self.call(F::Set(ty), |a, c| unsafe {
            let p = |p: *const c_void| if refs.null_values { null() } else { p };
            match values {
                Values::Real(_) => (a.set_real)(c, vp, n, p(reals.as_ptr().cast()).cast()),
                Values::Integer(x) => (a.set_integer)(c, vp, n, p(x.as_ptr().cast()).cast()),
                Values::Boolean(x) => (a.set_boolean)(c, vp, n, p(x.as_ptr().cast()).cast()),
                Values::String(_) => (a.set_string)(c, vp, n, p(string_ptrs.as_ptr().cast()).cast()),
            }
        })?;
        if refused || plain {
            self.expect(F::Set(ty), legal, s, !refused)?;
        } else if legal && !(s == OK || s == ERROR) {
            return Err(self.fail(format!("fmi2Set{ty:?} returned {s}")));
        }
        Ok(())
    }
}

/// The Real a [`RealArg`] means for variable `v`.
fn real_value(v: Option<&ScalarVariable>, a: RealArg) -> f64 {
    let (start, min, max) = match v.map(|v| &v.kind) {
        Some(VariableKind::Real { start, min, max, .. }) => (start.unwrap_or(0.0), *min, *max),
        _ => (0.0, None, None),
    };
    match a {
        RealArg::Start => start,
        RealArg::Scaled(k) => start * k,
        RealArg::Min => min.unwrap_or(-1e300),
        RealArg::Max => max.unwrap_or(1e300),
        RealArg::Value(x) => x,
    }
}

/// Steps and status queries.
impl Runner<'_> {
    fn do_step(&mut self, t: TimeArg, h: StepArg) -> Outcome {
        let Clock { time, stop, .. } = self.clock;
        let t = match t {
            TimeArg::Now => time,
            TimeArg::Off(d) => time + d,
            TimeArg::Value(x) => x,
        };
        let h = match (h, stop) {
            (StepArg::Steps(_), _) | (StepArg::PastStop, None) => f64::from(k_or_1(h)) * self.t.step,
            (StepArg::Value(x), _) => x,
            (StepArg::PastStop, Some(stop)) => stop - t + self.t.step,
        };
        let (legal, s) = self.call(F::DoStep, |a, c| unsafe { (a.do_step)(c, t, h, 1) })?;
        if !legal {
            return Ok(());
        }
        // Refused for sure, the instance unchanged: a step that does not start at the instance's time, a
        // step size that is not positive and finite, a step past the stop time.
        let starts_now = t.is_finite() && close(t, time);
        let within_stop = stop.is_none_or(|stop| t + h <= stop || close(t + h, stop));
        let refused = !(starts_now && h > 0.0 && h.is_finite() && within_stop);
        if refused {
            return self.expect(F::DoStep, legal, s, false);
        }
        match s {
            OK | WARNING => {
                self.stats.borrow_mut().steps += 1;
                self.clock.time = t + h;
                self.clock.last_successful = t + h;
            }
            DISCARD => {
                self.stats.borrow_mut().model_failures += 1;
                self.clock.st = StepFailed;
            }
            // Refused by the model's bound on a step's work (the instance unchanged) or failed in the model
            // (Error): which one, fmi2GetRealStatus tells, allowed before and not after.
            ERROR => self.after_failed_step()?,
            FATAL => self.clock.st = Fatal,
            _ => return Err(self.fail(format!("fmi2DoStep returned {s}"))),
        }
        Ok(())
    }

    fn after_failed_step(&mut self) -> Outcome {
        let mut time = f64::NAN;
        let kind = fmi2StatusKind::fmi2LastSuccessfulTime as c_int;
        self.env.messages.borrow_mut().clear();
        // SAFETY: a live instance and a valid pointer.
        let s = unsafe { (self.t.api.get_real_status)(self.c, kind, &mut time) };
        self.stats.borrow_mut().calls += 1;
        if s == OK {
            self.stats.borrow_mut().refused_steps += 1;
            if time != self.clock.last_successful {
                return Err(self.fail(format!("a refused step moved the last successful time to {time}")));
            }
            return Ok(());
        }
        let in_error = self.env.messages.borrow().iter().any(|m| m.ends_with("not allowed in state Error"));
        if s != ERROR || !in_error {
            return Err(self.fail(format!("after a failed step fmi2GetRealStatus returned {s}")));
        }
        self.stats.borrow_mut().model_failures += 1;
        self.clock.st = Error;
        Ok(())
    }

    fn status(&mut self, function: u8, kind: c_int, null: bool) -> Outcome {
        let (mut int, mut real, mut string) = (-7, f64::NAN, std::ptr::null::<c_char>());
        let f = [F::GetStatus, F::GetRealStatus, F::GetIntegerStatus, F::GetBooleanStatus, F::GetStringStatus]
            [usize::from(function) % 5];
        let (legal, s) = self.call(f, |a, c| unsafe {
            let n = |p: *mut c_void| if null { null_mut() } else { p };
            match f {
                F::GetStatus => (a.get_status)(c, kind, n((&mut int as *mut c_int).cast()).cast()),
                F::GetRealStatus => (a.get_real_status)(c, kind, n((&mut real as *mut f64).cast()).cast()),
                F::GetIntegerStatus => (a.get_integer_status)(c, kind, n((&mut int as *mut c_int).cast()).cast()),
                F::GetBooleanStatus => (a.get_boolean_status)(c, kind, n((&mut int as *mut c_int).cast()).cast()),
                _ => (a.get_string_status)(c, kind, n((&mut string as *mut fmi2String).cast()).cast()),
            }
        })?;
        // Asynchronous steps are not offered, so the last successful time and the terminated flag are all a
        // status query answers (the standard lets the others be fmi2Discard; here they are fmi2Error).
        let answers = !null
            && ((f == F::GetRealStatus && kind == fmi2StatusKind::fmi2LastSuccessfulTime as c_int)
                || (f == F::GetBooleanStatus && kind == fmi2StatusKind::fmi2Terminated as c_int));
        if !answers && legal && s == DISCARD {
            return Ok(());
        }
        self.expect(f, legal, s, answers)?;
        if legal && answers && f == F::GetRealStatus && real != self.clock.last_successful {
            return Err(self.fail(format!("last successful time {real}, the model's {}", self.clock.last_successful)));
        }
        if legal && answers && f == F::GetBooleanStatus && !(int == 0 || int == 1) {
            return Err(self.fail(format!("fmi2Terminated is {int}")));
        }
        Ok(())
    }

    /// The unsupported derivative functions: fmi2Error in every state, whatever the arguments.
    fn derivatives(&mut self, k: u8) -> Outcome {
        let (vr, order, mut out) = ([0u32], [1], [0.0]);
        let f =
            [F::GetDirectionalDerivative, F::SetRealInputDerivatives, F::GetRealOutputDerivatives][usize::from(k) % 3];
        let (legal, s) = self.call(f, |a, c| unsafe {
            match f {
                F::GetDirectionalDerivative => {
                    (a.directional)(c, vr.as_ptr(), 1, vr.as_ptr(), 1, out.as_ptr(), out.as_mut_ptr())
                }
                F::SetRealInputDerivatives => (a.input_derivatives)(c, vr.as_ptr(), 1, order.as_ptr(), out.as_ptr()),
                _ => (a.output_derivatives)(c, vr.as_ptr(), 1, order.as_ptr(), out.as_mut_ptr()),
            }
        })?;
        self.expect(f, legal, s, false)
    }
}

fn k_or_1(h: StepArg) -> u8 {
    match h {
        StepArg::Steps(k) => k,
        _ => 1,
    }
}

/// FMU states: get, set, free, serialize, deserialize.
impl Runner<'_> {
    /// The pointer a [`Ref`] means now.
    fn pointer(&self, r: Ref) -> usize {
        match r {
            Ref::Null => 0,
            Ref::Live(i) if !self.live.is_empty() => self.live[usize::from(i) % self.live.len()].ptr,
            Ref::Freed(i) if !self.freed.is_empty() => self.freed[usize::from(i) % self.freed.len()],
            Ref::Live(_) | Ref::Freed(_) | Ref::Foreign => &*self.foreign as *const u64 as usize,
        }
    }

    /// The index of the live state at `p` (a freed address may have been given out again).
    fn live_at(&self, p: usize) -> Option<usize> {
        self.live.iter().position(|l| l.ptr == p)
    }

    fn get_state(&mut self, slot_null: bool, into: Ref) -> Outcome {
        let before = self.pointer(into);
        let mut slot = before as fmi2FMUstate;
        let sp: *mut fmi2FMUstate = if slot_null { null_mut() } else { &mut slot };
        let (legal, s) = self.call(F::GetFMUstate, |a, c| unsafe { (a.get_state)(c, sp) })?;
        let known = self.live_at(before);
        // The exporter saves no state in Error (nothing there is worth restoring).
        let ok = !slot_null && (before == 0 || known.is_some()) && self.clock.st != Error;
        self.expect(F::GetFMUstate, legal, s, ok)?;
        if !(legal && ok) {
            return if slot as usize == before {
                Ok(())
            } else {
                Err(self.fail("a refused fmi2GetFMUstate wrote".into()))
            };
        }
        match known {
            Some(i) if slot as usize == before => self.live[i].clock = self.clock,
            None if slot as usize != 0 && self.live_at(slot as usize).is_none() => {
                self.freed.retain(|p| *p != slot as usize);
                self.live.push(Live { ptr: slot as usize, clock: self.clock });
            }
            _ => return Err(self.fail(format!("fmi2GetFMUstate into {before:#x} gave {slot:?}"))),
        }
        Ok(())
    }

    fn set_state(&mut self, r: Ref) -> Outcome {
        let p = self.pointer(r);
        let (legal, s) = self.call(F::SetFMUstate, |a, c| unsafe { (a.set_state)(c, p as fmi2FMUstate) })?;
        let known = self.live_at(p);
        self.expect(F::SetFMUstate, legal, s, known.is_some())?;
        if let (true, Some(i)) = (legal, known) {
            self.clock = self.live[i].clock;
        }
        Ok(())
    }

    fn free_state(&mut self, slot_null: bool, which: Ref) -> Outcome {
        let before = self.pointer(which);
        let mut slot = before as fmi2FMUstate;
        let sp: *mut fmi2FMUstate = if slot_null { null_mut() } else { &mut slot };
        let (legal, s) = self.call(F::FreeFMUstate, |a, c| unsafe { (a.free_state)(c, sp) })?;
        let known = self.live_at(before);
        // Freeing NULL (or through a NULL pointer) does nothing, as free(NULL).
        let ok = slot_null || before == 0 || known.is_some();
        self.expect(F::FreeFMUstate, legal, s, ok)?;
        if let (true, Some(i)) = (legal && !slot_null, known) {
            if !slot.is_null() {
                return Err(self.fail("fmi2FreeFMUstate left the pointer set".into()));
            }
            self.live.swap_remove(i);
            self.freed.push(before);
        }
        Ok(())
    }

    /// `fmi2SerializedFMUstateSize`; the size when the call succeeded.
    fn state_size(&mut self, which: Ref, null: bool) -> Result<Option<usize>, TestCaseError> {
        let p = self.pointer(which);
        let mut size = 0usize;
        let zp: *mut usize = if null { null_mut() } else { &mut size };
        let (legal, s) =
            self.call(F::SerializedFMUstateSize, |a, c| unsafe { (a.state_size)(c, p as fmi2FMUstate, zp) })?;
        let ok = !null && self.live_at(p).is_some();
        self.expect(F::SerializedFMUstateSize, legal, s, ok)?;
        Ok((legal && ok).then_some(size))
    }

    fn serialize(&mut self, r: Ref, buffer: Buffer) -> Outcome {
        let p = self.pointer(r);
        let size = self.state_size(r, false)?.unwrap_or(64);
        let n = match buffer {
            Buffer::Short => size.saturating_sub(1),
            Buffer::Long => size + 1,
            Buffer::Exact | Buffer::Null => size,
        };
        let mut bytes = vec![0u8; n];
        let bp: *mut fmi2Byte = if matches!(buffer, Buffer::Null) { null_mut() } else { bytes.as_mut_ptr().cast() };
        let (legal, s) =
            self.call(F::SerializeFMUstate, |a, c| unsafe { (a.serialize)(c, p as fmi2FMUstate, bp, n) })?;
        let known = self.live_at(p);
        self.expect(F::SerializeFMUstate, legal, s, known.is_some() && matches!(buffer, Buffer::Exact))?;
        if let (true, OK, Some(i)) = (legal, s, known) {
            if self.saved.len() == SAVED {
                self.saved.remove(0);
            }
            self.saved.push((bytes, self.live[i].clock));
        }
        Ok(())
    }

    /// The bytes a [`Bytes`] means now, and the clock they hold if they are saved bytes as they were.
    fn bytes(&self, b: &Bytes) -> (Option<Vec<u8>>, usize, Option<Clock>) {
        let saved = |i: &u8| self.saved.get(usize::from(*i) % self.saved.len().max(1));
        match b {
            Bytes::Saved(i) => match saved(i) {
                Some((b, clock)) => (Some(b.clone()), b.len(), Some(*clock)),
                None => (Some(Vec::new()), 0, None),
            },
            Bytes::Flip(i, at, bit) => {
                let mut b = saved(i).map_or_else(Vec::new, |s| s.0.clone());
                if !b.is_empty() {
                    let k = *at as usize % b.len();
                    b[k] ^= 1 << bit;
                }
                (Some(b.clone()), b.len(), None)
            }
            Bytes::Truncate(i, n) => {
                let mut b = saved(i).map_or_else(Vec::new, |s| s.0.clone());
                b.truncate(*n as usize % b.len().max(1));
                (Some(b.clone()), b.len(), None)
            }
            Bytes::Extend(i, extra) => {
                let mut b = saved(i).map_or_else(Vec::new, |s| s.0.clone());
                b.extend_from_slice(extra);
                (Some(b.clone()), b.len(), None)
            }
            Bytes::Garbage(g) => (Some(g.clone()), g.len(), None),
            Bytes::Null(n) => (None, usize::from(*n), None),
        }
    }

    fn deserialize(&mut self, b: &Bytes, slot_null: bool, into: Ref) -> Outcome {
        let (bytes, n, clock) = self.bytes(b);
        let before = self.pointer(into);
        let mut slot = before as fmi2FMUstate;
        let sp: *mut fmi2FMUstate = if slot_null { null_mut() } else { &mut slot };
        let bp: *const fmi2Byte = bytes.as_ref().map_or(null(), |b| b.as_ptr().cast());
        let (legal, s) = self.call(F::DeSerializeFMUstate, |a, c| unsafe { (a.deserialize)(c, bp, n, sp) })?;
        let known = self.live_at(before);
        let ok = clock.is_some() && !slot_null && (before == 0 || known.is_some());
        if legal && s == OK && clock.is_none() {
            return Err(self.fail(format!("fmi2DeSerializeFMUstate accepted corrupted bytes ({b:?})")));
        }
        self.expect(F::DeSerializeFMUstate, legal, s, ok)?;
        let (true, Some(clock)) = (legal && ok, clock) else { return Ok(()) };
        match known {
            Some(i) if slot as usize == before => self.live[i].clock = clock,
            None if slot as usize != 0 && self.live_at(slot as usize).is_none() => {
                self.freed.retain(|p| *p != slot as usize);
                self.live.push(Live { ptr: slot as usize, clock });
            }
            _ => return Err(self.fail(format!("fmi2DeSerializeFMUstate into {before:#x} gave {slot:?}"))),
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------------------
// The tests.

/// The calls of the default run: at least 10⁵ over the three FMUs.
const DEFAULT_CALLS: u64 = 100_000;

/// `FUZZ_CALLS` (the whole run's calls) or the default.
fn total_calls() -> u64 {
    std::env::var("FUZZ_CALLS").ok().and_then(|v| v.parse().ok()).unwrap_or(DEFAULT_CALLS)
}

/// Runs random sequences of at most `max_len` calls against `t` until about `calls` calls were made, then
/// prints the rate and the coverage.
fn fuzz(t: &Target, calls: u64, max_len: usize) {
    count_panics();
    let seed = std::env::var("FUZZ_SEED").ok().and_then(|v| v.parse::<u64>().ok()).unwrap_or(0x15_f022);
    // Each FMU its own sequences (the same seed would give the plant and the controller the same calls).
    let seed = t.name.bytes().fold(seed, |h, b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3));
    let cases = (calls / (max_len as u64 / 2).max(1)).max(1);
    let config = Config {
        cases: u32::try_from(cases).unwrap_or(u32::MAX),
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(seed),
        max_shrink_time: 60_000,
        ..Config::default()
    };
    let stats = RefCell::new(Stats::default());
    let started = Instant::now();
    let result = TestRunner::new(config).run(&vec(call(), 1..=max_len), |calls| {
        let mut runner = Runner::new(t, &stats);
        for call in &calls {
            runner.run(call)?;
        }
        runner.free()
    });
    let seconds = started.elapsed().as_secs_f64();
    let stats = stats.into_inner();
    report(t.name, &stats, seconds);
    if let Err(e) = result {
        panic!("{}: {e}", t.name);
    }
}

fn report(name: &str, stats: &Stats, seconds: f64) {
    let states = [
        None,
        Some(Instantiated),
        Some(InitializationMode),
        Some(StepComplete),
        Some(StepFailed),
        Some(Terminated),
        Some(Error),
        Some(Fatal),
    ];
    let mut table = format!(
        "{name}: {} calls in {seconds:.1} s ({:.0} calls/s); {} steps completed, {} model failures, {} steps refused by \
         the model's bound\n{:<28}",
        stats.calls,
        stats.calls as f64 / seconds,
        stats.steps,
        stats.model_failures,
        stats.refused_steps,
        "function \\ state"
    );
    for s in ["none", "Inst", "Init", "Compl", "Failed", "Term", "Error", "Fatal"] {
        table += &format!("{s:>7}");
    }
    let functions: std::collections::BTreeSet<F> = stats.by.keys().map(|(f, _)| *f).collect();
    for f in functions {
        table += &format!("\n{:<28}", format!("{f:?}"));
        for s in states {
            table += &format!("{:>7}", stats.by.get(&(f, s)).copied().unwrap_or(0));
        }
    }
    eprintln!("{table}");
}

#[test]
fn the_oscillator_follows_the_state_machine() {
    fuzz(&Target::oscillator(), total_calls() * 6 / 10, 120);
}

#[test]
fn the_plant_follows_the_state_machine() {
    if let Some(t) = Target::packed("plant", true) {
        fuzz(&t, total_calls() * 2 / 10, 120);
    }
}

#[test]
fn the_controller_follows_the_state_machine() {
    if let Some(t) = Target::packed("controller", false) {
        fuzz(&t, total_calls() * 2 / 10, 120);
    }
}
