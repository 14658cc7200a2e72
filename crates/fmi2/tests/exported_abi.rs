//! The exported C ABI (`export_fmu!`, on the small oscillator FMU of `tests/oscillator-fmu`) called
//! directly from Rust, as a host would, including the calls a careless host makes: every one must
//! return a status (or NULL), never crash. (The log messages these produce are checked by
//! tests/python/test_oscillator_abi.py, which can give the FMU a variadic C logger; stable Rust cannot
//! define one, so these tests pass no logger, which the exporter allows.)

use fmi2::sys::{fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status};
use oscillator::__fmi2_exports::*;
use std::ffi::{c_int, CString};
use std::ptr::{null, null_mut};

const OK: c_int = fmi2Status::fmi2OK as c_int;
const ERROR: c_int = fmi2Status::fmi2Error as c_int;

const X: u32 = 7;
const F: u32 = 8 - 2; // `F` is value reference 6
const K: u32 = 1;

/// m, k, c, x0, v0: the parameters of the oscillator, value references 0 to 4.
const PARAMS: [u32; 5] = [0, 1, 2, 3, 4];

/// x(t) of the free damped oscillator `m ẍ + c ẋ + k x = 0` (underdamped), from [m, k, c, x0, v0].
fn free_response([m, k, c, x0, v0]: [f64; 5], t: f64) -> f64 {
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    (-zeta * w * t).exp() * (x0 * (wd * t).cos() + (v0 + zeta * w * x0) / wd * (wd * t).sin())
}

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

fn guid() -> CString {
    CString::new(oscillator::model_description().unwrap().guid()).unwrap()
}

fn instantiate(cb: &fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new("rust-abi").unwrap();
    unsafe { fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), null(), cb, 0, 0) }
}

fn initialized(cb: &fmi2CallbackFunctions) -> fmi2Component {
    let c = instantiate(cb);
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
    }
    c
}

#[test]
fn illegal_call_sequences_return_error() {
    let cb = callbacks();
    let c = instantiate(&cb);
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), ERROR, "doStep before initialization");
        assert_eq!(fmi2ExitInitializationMode(c), ERROR, "exit before enter");
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &X, 1, &mut x), ERROR, "get in Instantiated");
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), ERROR, "setup in InitializationMode");
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(fmi2EnterInitializationMode(c), ERROR, "enter twice");
        assert_eq!(fmi2Terminate(c), OK);
        assert_eq!(fmi2SetReal(c, &F, 1, &1.0), ERROR, "set after terminate");
        assert_eq!(fmi2Terminate(c), ERROR, "terminate twice");
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), ERROR, "doStep after terminate");
        assert_eq!(fmi2GetReal(c, &X, 1, &mut x), OK, "get after terminate is allowed");
        fmi2FreeInstance(c);
    }
}

#[test]
fn bad_arguments_return_error_and_change_nothing() {
    let cb = callbacks();
    let c = initialized(&cb);
    unsafe {
        assert_eq!(fmi2GetReal(c, null(), 3, null_mut()), ERROR);
        assert_eq!(fmi2SetReal(c, &F, 1, null()), ERROR);
        assert_eq!(fmi2GetReal(null_mut(), &X, 1, null_mut()), ERROR);
        assert_eq!(fmi2DoStep(c, 0.0, f64::NAN, 1), ERROR);
        assert_eq!(fmi2DoStep(c, 0.0, -0.1, 1), ERROR);
        assert_eq!(fmi2DoStep(c, f64::NAN, 0.1, 1), ERROR);
        // more internal steps than the oscillator takes in one call: refused at once, not walked through
        let started = std::time::Instant::now();
        assert_eq!(fmi2DoStep(c, 0.0, 1e300, 1), ERROR);
        assert!(started.elapsed().as_secs_f64() < 1.0, "a refusal does no work");
        let unknown = 4242u32;
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &unknown, 1, &mut x), ERROR);
        assert_eq!(fmi2SetReal(c, &K, 1, &10.0), ERROR, "fixed parameter after initialization");
        // none of the refusals touched the instance: it steps from t = 0 as the closed form says
        let mut p = [0.0; 5];
        assert_eq!(fmi2GetReal(c, PARAMS.as_ptr(), PARAMS.len(), p.as_mut_ptr()), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.25, 1), OK);
        assert_eq!(fmi2GetReal(c, &X, 1, &mut x), OK);
        let exact = free_response(p, 0.25);
        assert!((x - exact).abs() < 1e-8 && (x - p[3]).abs() > 1e-3, "x(0.25) = {x}, closed form {exact}");
        fmi2FreeInstance(c);
    }
}

/// Finite parameters whose energy overflows (x0 = -1e300) fail initialization with fmi2Error, so that the
/// energy output is never reported as inf by an instance that is not in the Error state.
#[test]
fn an_overflowing_energy_fails_initialization() {
    let cb = callbacks();
    let c = instantiate(&cb);
    unsafe {
        assert_eq!(fmi2SetReal(c, &PARAMS[3], 1, &-1e300), OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), ERROR);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), ERROR, "the instance is in the Error state");
        fmi2FreeInstance(c);
    }
}

#[test]
fn instantiate_refuses_bad_arguments_with_null() {
    let cb = callbacks();
    let name = CString::new("x").unwrap();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    unsafe {
        assert!(fmi2Instantiate(name.as_ptr(), 1, wrong.as_ptr(), null(), &cb, 0, 0).is_null(), "wrong GUID");
        assert!(fmi2Instantiate(name.as_ptr(), 1, null(), null(), &cb, 0, 0).is_null(), "NULL GUID");
        assert!(fmi2Instantiate(name.as_ptr(), 0, guid().as_ptr(), null(), &cb, 0, 0).is_null(), "Model Exchange");
        assert!(fmi2Instantiate(null(), 1, guid().as_ptr(), null(), &cb, 0, 0).is_null(), "NULL name");
        assert!(fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), null(), null(), 0, 0).is_null(), "NULL callbacks");
    }
}

#[test]
fn instances_share_nothing() {
    let cb = callbacks();
    let (a, b) = (initialized(&cb), initialized(&cb));
    unsafe {
        assert_eq!(fmi2SetReal(b, &F, 1, &100.0), OK);
        for n in 0..10 {
            assert_eq!(fmi2DoStep(a, n as f64 * 0.1, 0.1, 1), OK);
            assert_eq!(fmi2DoStep(b, n as f64 * 0.1, 0.1, 1), OK);
        }
        let (mut xa, mut xb) = (0.0, 0.0);
        fmi2GetReal(a, &X, 1, &mut xa);
        fmi2GetReal(b, &X, 1, &mut xb);
        assert!((xa - xb).abs() > 0.1, "xa = {xa}, xb = {xb}");
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

#[test]
fn fmu_state_round_trip_continues_bit_identically() {
    let cb = callbacks();
    let c = initialized(&cb);
    let run = |from: f64| -> Vec<u64> {
        (0..20)
            .map(|n| unsafe {
                assert_eq!(fmi2DoStep(c, from + n as f64 * 0.01, 0.01, 0), OK);
                let mut x = 0.0;
                fmi2GetReal(c, &X, 1, &mut x);
                x.to_bits()
            })
            .collect()
    };
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.3, 0), OK);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut bytes = vec![0 as std::ffi::c_char; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size), OK);
        let first = run(0.3);
        assert_eq!(fmi2SetFMUstate(c, s), OK);
        assert_eq!(run(0.3), first);
        // deserialize in a second, fresh instance: it continues exactly as the first
        let d = initialized(&cb);
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(d, bytes.as_ptr(), size, &mut s2), OK);
        assert_eq!(fmi2SetFMUstate(d, s2), OK);
        let mut x = 0.0;
        for n in 0..20 {
            assert_eq!(fmi2DoStep(d, 0.3 + n as f64 * 0.01, 0.01, 0), OK);
        }
        fmi2GetReal(d, &X, 1, &mut x);
        assert_eq!(x.to_bits(), *first.last().unwrap());
        // a truncated copy is refused
        let mut s3: fmi2FMUstate = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(d, bytes.as_ptr(), size - 3, &mut s3), ERROR);
        assert!(s3.is_null());
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(fmi2FreeFMUstate(d, &mut s2), OK);
        fmi2FreeInstance(c);
        fmi2FreeInstance(d);
    }
}

#[test]
fn the_guid_is_the_one_written_in_the_description() {
    let desc = oscillator::model_description().unwrap();
    assert!(desc.xml_text().contains(&format!("guid=\"{}\"", desc.guid())));
    let parsed = fmi2::model_description::read::parse(desc.xml_text()).unwrap();
    assert_eq!(parsed, desc.md, "the XML reads back to the description it was written from");
}
