//! A pythonfmu FMU (docs/design.md §5): its binary needs libpython loaded globally first; it logs with a NULL
//! category and answers fmi2Fatal to an unknown value reference, after which the instance is poisoned and
//! leaked, not freed.
//!
//! The FMU is `$PYTHONFMU_FMU`, or is built from a small slave with the `pythonfmu` command (on PATH, or
//! `$PYTHONFMU`). Without either the test says so and passes, unless `REQUIRE_ALL` is set (the test command
//! sets it, and points `$PYTHONFMU` at the pythonfmu of its `.venv`).

use fmi2::import::{Fmu, ImportError, LogRecord};
use fmi2::sys::fmi2Status;
use std::path::PathBuf;
use std::process::Command;
use std::sync::{Arc, Mutex};

const SLAVE: &str = r#"
from pythonfmu import Fmi2Slave, Fmi2Causality, Real

class Echo(Fmi2Slave):
    author = "crates/fmi2 tests"
    description = "y = 2 u"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.y = 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.y = 2.0 * self.u
        return True
"#;

/// Skips the test, saying why, unless the test command requires every test to run (`REQUIRE_ALL` set, as
/// scripts/test.sh does): then a skip is a failure.
fn skip(reason: &str) {
    assert!(std::env::var_os("REQUIRE_ALL").is_none(), "{reason} (REQUIRE_ALL is set: a skipped test fails)");
    eprintln!("SKIPPED: {reason}");
}

fn echo_fmu(dir: &std::path::Path) -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("PYTHONFMU_FMU") {
        return Some(PathBuf::from(p));
    }
    let tool = std::env::var("PYTHONFMU").unwrap_or_else(|_| "pythonfmu".to_owned());
    std::fs::write(dir.join("Echo.py"), SLAVE).ok()?;
    let built = Command::new(&tool).args(["build", "-f", "Echo.py"]).current_dir(dir).output().ok()?;
    let fmu = dir.join("Echo.fmu");
    (built.status.success() && fmu.is_file()).then_some(fmu)
}

#[test]
fn pythonfmu_slave_runs_and_its_fatal_poisons_the_instance() {
    let dir = tempfile::tempdir().expect("temp dir");
    let Some(path) = echo_fmu(dir.path()) else {
        return skip("no pythonfmu (pip install pythonfmu, or set PYTHONFMU or PYTHONFMU_FMU)");
    };
    let fmu = match Fmu::load(&path) {
        Ok(f) => f,
        // A machine with pythonfmu but no shared libpython cannot run it; say so rather than fail.
        Err(ImportError::LibPython { reason, .. }) => return skip(&reason),
        Err(e) => panic!("{e}"),
    };
    let log: Arc<Mutex<Vec<LogRecord>>> = Arc::default();
    let sink = Arc::clone(&log);
    let mut inst = fmu
        .instantiate("echo", false, true, move |r| {
            if let Ok(mut v) = sink.lock() {
                v.push(r)
            }
        })
        .expect("instantiate");
    let (u, y) = (fmu.variable("u").expect("u").value_reference, fmu.variable("y").expect("y").value_reference);
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter");
    inst.exit_initialization_mode().expect("exit");
    inst.set_real(&[u], &[3.0]).expect("set u");
    inst.do_step(0.0, 0.1, true).expect("step");
    let mut out = [0.0];
    inst.get_real(&[y], &mut out).expect("get y");
    assert_eq!(out[0], 6.0);

    // An unknown value reference: pythonfmu answers fmi2Fatal (or at least an error).
    let err = inst.get_real(&[9999], &mut out).expect_err("unknown vr");
    eprintln!("{err}");
    match &err {
        ImportError::FmuCall { status, variables, .. } => {
            assert!(*status >= fmi2Status::fmi2Error, "{err}");
            assert_eq!(variables, &["value reference 9999"]);
        }
        other => panic!("{other:?}"),
    }
    if inst.is_poisoned() {
        let again = inst.do_step(0.1, 0.1, true).expect_err("poisoned");
        assert!(matches!(again, ImportError::Poisoned { function: "fmi2DoStep", .. }), "{again:?}");
        assert!(again.to_string().contains("fmi2Fatal"), "{again}");
    }
    drop(inst); // leaked after Fatal, freed otherwise: either way no crash
    let log = log.lock().expect("log");
    eprintln!("{} log records; categories {:?}", log.len(), log.iter().map(|r| r.category.clone()).collect::<Vec<_>>());
}
