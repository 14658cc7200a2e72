//! The controller FMU's parameters through FMI (the packed target/fmu/controller.fmu, driven by the
//! workspace's importer), as its model description declares them: a fixed parameter is accepted before
//! initialization and refused after it with a message naming it, leaving its value and the instance
//! stepping; a tunable one is accepted after it and shows in the outputs of the next step. The list is
//! the model description's, so a parameter added later is covered.

use fmi2::import::{Fmu, ImportError, Instance, LogRecord};
use fmi2::model_description::{Causality, ScalarVariable, Variability, VariableKind};
use std::sync::{Arc, Mutex, OnceLock};

/// The packed controller FMU, built (in `FMU_PROFILE`'s profile) and packed unless the archive already
/// holds this library: other tests may be reading it.
fn controller_fmu() -> std::path::PathBuf {
    static PATH: OnceLock<std::path::PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        let f = xtask::find("controller").expect("registered");
        xtask::build(&[f]).expect("the controller builds");
        xtask::pack_if_stale(f).expect("the controller packs").0
    })
    .clone()
}

/// A parameter's value, whatever its type.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

fn start(v: &ScalarVariable) -> Value {
    match &v.kind {
        VariableKind::Real { start: Some(s), .. } => Value::Real(*s),
        VariableKind::Integer { start: Some(s), .. } => Value::Integer(*s),
        VariableKind::Boolean { start: Some(s) } => Value::Boolean(*s),
        other => panic!("{}: a parameter with a start value of a supported type, not {other:?}", v.name),
    }
}

/// Another valid value near `value`: a small relative change, one less (or more, from 1), the negation.
fn changed(value: Value) -> Value {
    match value {
        Value::Real(x) => Value::Real(x + 1e-3 * x.abs().max(1.0)),
        Value::Integer(n) => Value::Integer(if n > 1 { n - 1 } else { n + 1 }),
        Value::Boolean(b) => Value::Boolean(!b),
    }
}

fn set(inst: &mut Instance, v: &ScalarVariable, value: Value) -> Result<(), ImportError> {
    let vr = [v.value_reference];
    match value {
        Value::Real(x) => inst.set_real(&vr, &[x]),
        Value::Integer(n) => inst.set_integer(&vr, &[n]),
        Value::Boolean(b) => inst.set_boolean(&vr, &[b]),
    }
}

fn get(inst: &mut Instance, v: &ScalarVariable) -> Value {
    let vr = [v.value_reference];
    let read = match start(v) {
        Value::Real(_) => {
            let mut x = [0.0];
            inst.get_real(&vr, &mut x).map(|_| Value::Real(x[0]))
        }
        Value::Integer(_) => {
            let mut n = [0];
            inst.get_integer(&vr, &mut n).map(|_| Value::Integer(n[0]))
        }
        Value::Boolean(_) => {
            let mut b = [false];
            inst.get_boolean(&vr, &mut b).map(|_| Value::Boolean(b[0]))
        }
    };
    read.unwrap_or_else(|e| panic!("{} reads: {e}", v.name))
}

/// An instance in initialization mode with every parameter set to [`changed`] of its start value, and its log.
fn initialized(fmu: &Fmu, params: &[ScalarVariable]) -> (Instance, Arc<Mutex<Vec<String>>>) {
    let log = Arc::new(Mutex::new(vec![]));
    let sink = log.clone();
    let mut inst = fmu
        .instantiate("controller", false, true, move |r: LogRecord| sink.lock().expect("log").push(r.message))
        .expect("instantiates");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    for v in params {
        set(&mut inst, v, changed(start(v)))
            .unwrap_or_else(|e| panic!("{} refused before initialization: {e}", v.name));
    }
    inst.enter_initialization_mode().expect("init");
    for v in params {
        assert_eq!(get(&mut inst, v), changed(start(v)), "{}: the value set before initialization", v.name);
    }
    inst.exit_initialization_mode().expect("exit init");
    (inst, log)
}

/// Every Real output after a step of 1 ms from `t` (s).
fn outputs_after_step(fmu: &Fmu, inst: &mut Instance, t: f64) -> Vec<f64> {
    inst.do_step(t, 1e-3, true).expect("steps");
    let vrs: Vec<u32> = fmu
        .model_description()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, VariableKind::Real { .. }))
        .map(|v| v.value_reference)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut out).expect("outputs");
    out
}

#[test]
fn parameters_are_refused_or_accepted_after_initialization_as_declared() {
    let fmu = Fmu::load(controller_fmu()).expect("the FMU loads");
    let params: Vec<ScalarVariable> =
        fmu.model_description().variables.iter().filter(|v| v.causality == Causality::Parameter).cloned().collect();
    assert!(params.len() >= 38, "{} parameters", params.len());
    let (mut inst, log) = initialized(&fmu, &params);
    let mut t = 0.0;
    for v in &params {
        let before = get(&mut inst, v);
        match v.variability {
            Variability::Fixed => {
                assert!(set(&mut inst, v, start(v)).is_err(), "{} accepted after initialization", v.name);
                let last = log.lock().expect("log").last().cloned().unwrap_or_default();
                assert!(
                    last.contains(&format!("`{}`", v.name)) && last.contains("cannot be set"),
                    "{}: {last}",
                    v.name
                );
                assert_eq!(get(&mut inst, v), before, "{}: a refused value leaves the parameter", v.name);
            }
            Variability::Tunable => {
                // the same instance without the change, one step further
                let (mut twin, _) = initialized(&fmu, &params);
                for step in 0..(t / 1e-3_f64).round() as usize {
                    twin.do_step(step as f64 * 1e-3, 1e-3, true).expect("the twin steps");
                }
                let new = changed(before);
                set(&mut inst, v, new).unwrap_or_else(|e| panic!("{} refused after initialization: {e}", v.name));
                assert_eq!(get(&mut inst, v), new, "{}", v.name);
                let (a, b) = (outputs_after_step(&fmu, &mut inst, t), outputs_after_step(&fmu, &mut twin, t));
                assert_ne!(a, b, "{}: the change does not show in the outputs", v.name);
                t += 1e-3;
                continue;
            }
            other => panic!("{}: a parameter is fixed or tunable, not {other:?}", v.name),
        }
        let out = outputs_after_step(&fmu, &mut inst, t);
        assert!(out.iter().all(|x| x.is_finite()), "{}: after the refusal the instance steps", v.name);
        t += 1e-3;
    }
}
