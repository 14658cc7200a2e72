//! The bodies of the exported FMI 2.0 functions, generic over the model. The [`export_fmu!`] macro emits
//! one-line `extern "C"` shims with the standard's names that call these.
//!
//! Every function: checks the instance pointer and the array pointers, checks the state machine, and runs
//! the work inside `catch_unwind`, so a panic in a model becomes fmi2Error with a log message instead of
//! unwinding into (and aborting) the host.
//!
//! [`export_fmu!`]: crate::export_fmu

use super::instance::{mask, Instance};
use super::logger::Logger;
use super::resource::parse_file_uri;
use super::{Context, Described, FmuModel};
use crate::sys::fmi2Status::{self, *};
use crate::sys::*;
use std::any::Any;
use std::ffi::{c_char, c_int, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

/// Builds the description of `M` (called once per process by the macro's `model_description()`).
pub fn describe<M: FmuModel>() -> Result<Described, String> {
    match catch_unwind(Described::new::<M>) {
        Ok(r) => r,
        Err(p) => Err(format!("building the model description panicked: {}", panic_message(&*p))),
    }
}

fn panic_message(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_owned()
    }
}

const ERR: c_int = fmi2Error as c_int;

/// A slice from a C array, or None for a NULL pointer with a non-zero length.
///
/// # Safety
/// A non-NULL `p` must point to `n` valid, initialized `T`s that outlive `'a`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-NULL and within isize; validity and length are the caller's contract.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// As [`slice`], for writable memory.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: as above.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string as UTF-8, or None for NULL or invalid UTF-8.
///
/// # Safety
/// A non-NULL `p` must point to a NUL-terminated string.
unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// Runs `f` on the instance behind `c` if the state machine allows `function` now.
///
/// # Safety
/// `c` must be NULL or a pointer returned by this library's `fmi2Instantiate` for model `M`, not yet freed.
pub unsafe fn with_instance<M: FmuModel>(
    c: fmi2Component,
    function: &str,
    allowed: u32,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> c_int {
    if c.is_null() {
        return ERR;
    }
    let ptr = c as *mut Instance<M>;
    // SAFETY: per the contract, `ptr` is a live instance, and FMI forbids concurrent calls on one instance.
    let inst = unsafe { &mut *ptr };
    if !inst.allowed(function, allowed) {
        return ERR;
    }
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => s as c_int,
        Err(p) => {
            // SAFETY: the closure that borrowed the instance has been consumed.
            let inst = unsafe { &mut *ptr };
            inst.poison_after_panic(function, &panic_message(&*p));
            ERR
        }
    }
}

/// `fmi2Instantiate`.
///
/// # Safety
/// Every pointer must be NULL or valid as the standard describes.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: FmuModel>(
    described: Result<Arc<Described>, String>,
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-NULL, and the host keeps the callback struct valid during the call.
    let cb = unsafe { *functions };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NUL-terminated strings or NULL, per the standard.
        let name = unsafe { c_str(instance_name) }.unwrap_or("");
        let logger =
            Logger::new(cb.logger, cb.componentEnvironment, if name.is_empty() { "?" } else { name }, logging_on != 0);
        let fail = |msg: String| {
            logger.status(fmi2Error, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return fail("instanceName is NULL, empty or not UTF-8".to_owned());
        }
        if fmu_type != fmi2Type::fmi2CoSimulation as c_int {
            return fail(format!("fmuType {fmu_type} requested; this FMU supports Co-Simulation (1) only"));
        }
        let desc = match described {
            Ok(d) => d,
            Err(e) => return fail(format!("the model description is invalid: {e}")),
        };
        // SAFETY: as above.
        match unsafe { c_str(guid) } {
            Some(g) if g == desc.guid() => {}
            Some(g) => return fail(format!("GUID {g} does not match this FMU's {}", desc.guid())),
            None => return fail("fmuGUID is NULL or not UTF-8".to_owned()),
        }
        // SAFETY: as above.
        let resource_dir = match unsafe { c_str(resource_location) } {
            None | Some("") => None,
            Some(uri) => match parse_file_uri(uri) {
                Ok(p) => Some(p),
                Err(e) if desc.needs_resources => return fail(e),
                Err(e) => {
                    logger.status(fmi2Warning, &format!("fmi2Instantiate: ignoring fmuResourceLocation: {e}"));
                    None
                }
            },
        };
        if desc.needs_resources && resource_dir.is_none() {
            return fail(
                "fmuResourceLocation is missing: this FMU needs its resources/ folder (pass a file:// URI)".to_owned(),
            );
        }
        let ctx = Context { instance_name: name.to_owned(), resource_dir, visible: visible != 0 };
        match M::instantiate(&ctx) {
            Ok(model) => Box::into_raw(Box::new(Instance::new(desc, logger, ctx, model))) as fmi2Component,
            Err(e) => fail(format!("the model cannot be created: {e}")),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: created by Box::into_raw in `instantiate`; the host gives it back exactly once.
    let inst = unsafe { Box::from_raw(c as *mut Instance<M>) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(inst)));
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// As [`with_instance`]; `categories` holds `n` C strings.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2SetDebugLogging", mask::SET_DEBUG_LOGGING, |inst| {
            let Some(cats) = slice(categories, n) else {
                return inst.error("fmi2SetDebugLogging: categories is NULL");
            };
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                match c_str(p) {
                    Some(s) => names.push(s.to_owned()),
                    None => return inst.error("fmi2SetDebugLogging: a category is NULL or not UTF-8"),
                }
            }
            inst.set_debug_logging(on != 0, &names)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn setup_experiment<M: FmuModel>(
    c: fmi2Component,
    tol_defined: fmi2Boolean,
    tol: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", mask::SETUP_EXPERIMENT, |inst| {
            inst.setup_experiment((tol_defined != 0).then_some(tol), start, (stop_defined != 0).then_some(stop))
        })
    }
}

/// # Safety
/// As [`with_instance`].
pub unsafe fn enter_initialization_mode<M: FmuModel>(c: fmi2Component) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2EnterInitializationMode", mask::ENTER_INITIALIZATION_MODE, |i| {
            i.enter_initialization_mode()
        })
    }
}

/// # Safety
/// As [`with_instance`].
pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi2Component) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2ExitInitializationMode", mask::EXIT_INITIALIZATION_MODE, |i| {
            i.exit_initialization_mode()
        })
    }
}

/// # Safety
/// As [`with_instance`].
pub unsafe fn terminate<M: FmuModel>(c: fmi2Component) -> c_int {
    unsafe { with_instance::<M>(c, "fmi2Terminate", mask::TERMINATE, |i| i.terminate()) }
}

/// # Safety
/// As [`with_instance`].
pub unsafe fn reset<M: FmuModel>(c: fmi2Component) -> c_int {
    unsafe { with_instance::<M>(c, "fmi2Reset", mask::RESET, |i| i.reset()) }
}

/// Shared body of the getters: checks both arrays, then hands slices to `f`.
///
/// # Safety
/// As [`with_instance`]; `vr` and `value` hold `n` elements.
unsafe fn get<M: FmuModel, T>(
    c: fmi2Component,
    function: &'static str,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    f: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> fmi2Status,
) -> c_int {
    unsafe {
        with_instance::<M>(c, function, mask::GET, |inst| match (slice(vr, n), slice_mut(value, n)) {
            (Some(v), Some(out)) => f(inst, v, out),
            _ => inst.error(&format!("{function}: vr or value is NULL with nvr = {n}")),
        })
    }
}

/// # Safety
/// As [`get`].
unsafe fn set<M: FmuModel, T>(
    c: fmi2Component,
    function: &'static str,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    f: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> fmi2Status,
) -> c_int {
    unsafe {
        with_instance::<M>(c, function, mask::SET, |inst| match (slice(vr, n), slice(value, n)) {
            (Some(v), Some(vals)) => f(inst, v, vals),
            _ => inst.error(&format!("{function}: vr or value is NULL with nvr = {n}")),
        })
    }
}

/// # Safety
/// As [`get`].
pub unsafe fn get_real<M: FmuModel>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *mut f64) -> c_int {
    unsafe { get::<M, f64>(c, "fmi2GetReal", vr, n, v, |i, vr, out| i.get_real(vr, out)) }
}

/// # Safety
/// As [`get`].
pub unsafe fn get_integer<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *mut fmi2Integer,
) -> c_int {
    unsafe { get::<M, fmi2Integer>(c, "fmi2GetInteger", vr, n, v, |i, vr, out| i.get_integer(vr, out)) }
}

/// # Safety
/// As [`get`].
pub unsafe fn get_boolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *mut fmi2Boolean,
) -> c_int {
    unsafe { get::<M, fmi2Boolean>(c, "fmi2GetBoolean", vr, n, v, |i, vr, out| i.get_boolean_c(vr, out)) }
}

/// # Safety
/// As [`get`].
pub unsafe fn get_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *mut fmi2String,
) -> c_int {
    unsafe {
        get::<M, fmi2String>(c, "fmi2GetString", vr, n, v, |i, vr, out| match i.get_string(vr) {
            Ok(strings) => {
                for (o, s) in out.iter_mut().zip(strings) {
                    *o = s.as_ptr();
                }
                fmi2OK
            }
            Err(s) => s,
        })
    }
}

/// # Safety
/// As [`set`].
pub unsafe fn set_real<M: FmuModel>(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, v: *const f64) -> c_int {
    unsafe { set::<M, f64>(c, "fmi2SetReal", vr, n, v, |i, vr, vals| i.set_real(vr, vals)) }
}

/// # Safety
/// As [`set`].
pub unsafe fn set_integer<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *const fmi2Integer,
) -> c_int {
    unsafe { set::<M, fmi2Integer>(c, "fmi2SetInteger", vr, n, v, |i, vr, vals| i.set_integer(vr, vals)) }
}

/// # Safety
/// As [`set`].
pub unsafe fn set_boolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *const fmi2Boolean,
) -> c_int {
    unsafe { set::<M, fmi2Boolean>(c, "fmi2SetBoolean", vr, n, v, |i, vr, vals| i.set_boolean_c(vr, vals)) }
}

/// # Safety
/// As [`set`]; each string is NULL or NUL-terminated.
pub unsafe fn set_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    v: *const fmi2String,
) -> c_int {
    unsafe {
        set::<M, fmi2String>(c, "fmi2SetString", vr, n, v, |i, vr, vals| {
            let mut owned = Vec::with_capacity(vals.len());
            for &p in vals {
                match c_str(p) {
                    Some(s) => owned.push(s.to_owned()),
                    None => return i.error("fmi2SetString: a value is NULL or not UTF-8"),
                }
            }
            i.set_string(vr, &owned)
        })
    }
}

/// # Safety
/// As [`with_instance`]; `state` is a valid pointer to an FMU state slot.
pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2GetFMUstate", mask::FMU_STATE, |i| {
            if state.is_null() {
                return i.error("fmi2GetFMUstate: FMUstate is NULL");
            }
            match i.get_fmu_state(*state as usize) {
                Ok(key) => {
                    *state = key as fmi2FMUstate;
                    fmi2OK
                }
                Err(s) => s,
            }
        })
    }
}

/// # Safety
/// As [`with_instance`].
pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate) -> c_int {
    unsafe { with_instance::<M>(c, "fmi2SetFMUstate", mask::FMU_STATE, |i| i.set_fmu_state(state as usize)) }
}

/// # Safety
/// As [`get_fmu_state`].
pub unsafe fn free_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2FreeFMUstate", mask::FMU_STATE, |i| {
            if state.is_null() || (*state).is_null() {
                return fmi2OK; // freeing nothing is a no-op, as free(NULL)
            }
            let s = i.free_fmu_state(*state as usize);
            if s == fmi2OK {
                *state = std::ptr::null_mut();
            }
            s
        })
    }
}

/// # Safety
/// As [`with_instance`]; `size` is a valid pointer.
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2SerializedFMUstateSize", mask::FMU_STATE, |i| {
            if size.is_null() {
                return i.error("fmi2SerializedFMUstateSize: size is NULL");
            }
            match i.serialize_fmu_state(state as usize) {
                Ok(bytes) => {
                    *size = bytes.len();
                    fmi2OK
                }
                Err(s) => s,
            }
        })
    }
}

/// # Safety
/// As [`with_instance`]; `out` holds `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2SerializeFMUstate", mask::FMU_STATE, |i| {
            let bytes = match i.serialize_fmu_state(state as usize) {
                Ok(b) => b,
                Err(s) => return s,
            };
            if bytes.len() != size {
                return i.error(&format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes given, the state needs {} (ask fmi2SerializedFMUstateSize)",
                    bytes.len()
                ));
            }
            match slice_mut(out as *mut u8, size) {
                Some(dst) => {
                    dst.copy_from_slice(&bytes);
                    fmi2OK
                }
                None => i.error("fmi2SerializeFMUstate: serializedState is NULL"),
            }
        })
    }
}

/// # Safety
/// As [`with_instance`]; `bytes` holds `size` bytes and `state` is a valid pointer.
pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2DeSerializeFMUstate", mask::FMU_STATE, |i| {
            if state.is_null() {
                return i.error("fmi2DeSerializeFMUstate: FMUstate is NULL");
            }
            let Some(b) = slice(bytes as *const u8, size) else {
                return i.error("fmi2DeSerializeFMUstate: serializedState is NULL");
            };
            match i.deserialize_fmu_state(b, *state as usize) {
                Ok(key) => {
                    *state = key as fmi2FMUstate;
                    fmi2OK
                }
                Err(s) => s,
            }
        })
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn do_step<M: FmuModel>(c: fmi2Component, t: f64, h: f64, _no_set_prior: fmi2Boolean) -> c_int {
    unsafe { with_instance::<M>(c, "fmi2DoStep", mask::DO_STEP, |i| i.do_step(t, h)) }
}

/// The functions for capabilities this FMU declares it does not have: always fmi2Error, with a message.
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn unsupported<M: FmuModel>(
    c: fmi2Component,
    function: &'static str,
    allowed: u32,
    why: &'static str,
) -> c_int {
    unsafe { with_instance::<M>(c, function, allowed, |i| i.error(&format!("{function}: not supported: {why}"))) }
}

/// `fmi2GetStatus` and friends for the integer-, string- and kind-based queries this FMU does not answer.
///
/// # Safety
/// As [`with_instance`].
pub unsafe fn get_status<M: FmuModel>(c: fmi2Component, function: &'static str, kind: c_int) -> c_int {
    unsafe {
        with_instance::<M>(c, function, mask::GET_STATUS, |i| {
            i.error(&format!("{function}: status kind {kind} is not provided (steps are synchronous)"))
        })
    }
}

/// `fmi2GetRealStatus`: answers `fmi2LastSuccessfulTime`.
///
/// # Safety
/// As [`with_instance`]; `value` is a valid pointer.
pub unsafe fn get_real_status<M: FmuModel>(c: fmi2Component, kind: c_int, value: *mut f64) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2GetRealStatus", mask::GET_STATUS, |i| {
            if kind != fmi2StatusKind::fmi2LastSuccessfulTime as c_int {
                return i.error(&format!("fmi2GetRealStatus: status kind {kind} is not fmi2LastSuccessfulTime"));
            }
            if value.is_null() {
                return i.error("fmi2GetRealStatus: value is NULL");
            }
            *value = i.last_successful_time();
            fmi2OK
        })
    }
}

/// `fmi2GetBooleanStatus`: answers `fmi2Terminated` (the model never asks to stop early: false).
///
/// # Safety
/// As [`with_instance`]; `value` is a valid pointer.
pub unsafe fn get_boolean_status<M: FmuModel>(c: fmi2Component, kind: c_int, value: *mut fmi2Boolean) -> c_int {
    unsafe {
        with_instance::<M>(c, "fmi2GetBooleanStatus", mask::GET_STATUS, |i| {
            if kind != fmi2StatusKind::fmi2Terminated as c_int {
                return i.error(&format!("fmi2GetBooleanStatus: status kind {kind} is not fmi2Terminated"));
            }
            if value.is_null() {
                return i.error("fmi2GetBooleanStatus: value is NULL");
            }
            *value = fmi2False;
            fmi2OK
        })
    }
}

/// Emits the `extern "C"` functions; used by [`export_fmu!`](crate::export_fmu).
#[doc(hidden)]
#[macro_export]
macro_rules! __export_fmu_functions {
    ($m:ty, $describe:ident) => {
        /// The exported FMI 2.0 functions (public so that the crate's own tests can call the C ABI directly).
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod __fmi2_exports {
            use super::*;
            use ::std::ffi::{c_char, c_int};
            use $crate::export::entry as e;
            use $crate::export::instance::mask;
            use $crate::sys::*;
            type M = $m;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                TYPES_PLATFORM.as_ptr()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                VERSION.as_ptr()
            }
            /// Not an FMI function: the generated modelDescription.xml, read by the packer. The text must
            /// outlive the call, so this one copy is kept for the process (only the packer calls it).
            #[no_mangle]
            pub extern "C" fn fmi2rsModelDescription() -> *const c_char {
                static PINNED: ::std::sync::OnceLock<Option<::std::sync::Arc<$crate::export::Described>>> =
                    ::std::sync::OnceLock::new();
                match PINNED.get_or_init(|| $describe().ok()) {
                    Some(d) => d.xml.as_ptr(),
                    None => ::std::ptr::null(),
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> c_int {
                unsafe { e::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: c_int,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { e::instantiate::<M>($describe(), name, ty, guid, res, f, visible, logging_on) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { e::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                td: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                sd: fmi2Boolean,
                stop: fmi2Real,
            ) -> c_int {
                unsafe { e::setup_experiment::<M>(c, td, tol, start, sd, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> c_int {
                unsafe { e::enter_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> c_int {
                unsafe { e::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> c_int {
                unsafe { e::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> c_int {
                unsafe { e::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> c_int {
                unsafe { e::get_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> c_int {
                unsafe { e::get_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> c_int {
                unsafe { e::get_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> c_int {
                unsafe { e::get_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> c_int {
                unsafe { e::set_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> c_int {
                unsafe { e::set_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> c_int {
                unsafe { e::set_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> c_int {
                unsafe { e::set_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> c_int {
                unsafe { e::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> c_int {
                unsafe { e::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> c_int {
                unsafe { e::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> c_int {
                unsafe { e::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                b: *mut fmi2Byte,
                size: usize,
            ) -> c_int {
                unsafe { e::serialize_fmu_state::<M>(c, s, b, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                b: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> c_int {
                unsafe { e::deserialize_fmu_state::<M>(c, b, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _k: *const fmi2ValueReference,
                _nk: usize,
                _dk: *const fmi2Real,
                _du: *mut fmi2Real,
            ) -> c_int {
                unsafe {
                    e::unsupported::<M>(
                        c,
                        "fmi2GetDirectionalDerivative",
                        mask::DIRECTIONAL_DERIVATIVE,
                        "providesDirectionalDerivative is false",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> c_int {
                unsafe {
                    e::unsupported::<M>(
                        c,
                        "fmi2SetRealInputDerivatives",
                        mask::INPUT_DERIVATIVES,
                        "canInterpolateInputs is false",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> c_int {
                unsafe {
                    e::unsupported::<M>(
                        c,
                        "fmi2GetRealOutputDerivatives",
                        mask::OUTPUT_DERIVATIVES,
                        "maxOutputDerivativeOrder is 0",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> c_int {
                unsafe { e::do_step::<M>(c, t, h, no_prior) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> c_int {
                unsafe {
                    e::unsupported::<M>(
                        c,
                        "fmi2CancelStep",
                        mask::CANCEL_STEP,
                        "steps are synchronous (canRunAsynchronuously is false)",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, k: c_int, _v: *mut c_int) -> c_int {
                unsafe { e::get_status::<M>(c, "fmi2GetStatus", k) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, k: c_int, v: *mut fmi2Real) -> c_int {
                unsafe { e::get_real_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, k: c_int, _v: *mut fmi2Integer) -> c_int {
                unsafe { e::get_status::<M>(c, "fmi2GetIntegerStatus", k) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, k: c_int, v: *mut fmi2Boolean) -> c_int {
                unsafe { e::get_boolean_status::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, k: c_int, _v: *mut fmi2String) -> c_int {
                unsafe { e::get_status::<M>(c, "fmi2GetStringStatus", k) }
            }
        }
    };
}
