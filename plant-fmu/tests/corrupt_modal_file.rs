//! A missing, empty, truncated, bit-flipped, foreign or old-version `resources/meat.modes` through the
//! FMI entry points (issue 15): fmi2Instantiate returns NULL and logs a message that names the file and
//! the fault, the host goes on, and the same FMU with the good file back instantiates and steps.

use crate::common;

use fmi2::import::{Fmu, ImportError, Instance, LogRecord};
use fmi2::model_description::{BaseType, Causality};
use std::sync::{Arc, Mutex};

/// fmi2Instantiate of the plant, and the messages it logged.
fn instantiate(fmu: &Fmu) -> (Result<Instance, ImportError>, String) {
    let log = Arc::new(Mutex::new(vec![]));
    let sink = log.clone();
    let inst = fmu.instantiate("plant", false, true, move |r: LogRecord| sink.lock().expect("log").push(r.message));
    let messages = log.lock().expect("log").join("\n");
    (inst, messages)
}

/// The damaged files (None: no file), each with what the log must say about it.
fn damaged(good: &[u8]) -> Vec<(&'static str, Option<Vec<u8>>, String)> {
    let mut flipped = good.to_vec();
    flipped[good.len() / 3] ^= 0x08;
    let mut old = good.to_vec();
    old[8..12].copy_from_slice(&1u32.to_le_bytes());
    let (len, half) = (good.len(), good.len() / 2);
    vec![
        ("missing", None, "No such file".into()),
        ("empty", Some(vec![]), "empty file".into()),
        ("cut inside the header", Some(good[..10].to_vec()), "truncated inside its header: 10 bytes".into()),
        ("truncated", Some(good[..half].to_vec()), format!("truncated: {half} bytes, its header declares {len}")),
        ("one bit flipped", Some(flipped), "corrupt (checksum 0x".into()),
        ("version 1", Some(old), "format version 1, this reader reads version 2 (written by an older reducer".into()),
        ("another kind of file", Some(b"PK\x03\x04 an archive".to_vec()), "not a meat modal file".into()),
    ]
}

#[test]
fn a_damaged_modal_file_fails_fmi2instantiate_naming_the_file_and_the_fault() {
    let fmu = Fmu::load(common::plant_fmu()).expect("the FMU loads");
    let file = fmu.directory().join("resources").join(plant::fmu::MODAL_FILE);
    let good = std::fs::read(&file).expect("the packed modal file");
    for (what, bytes, fault) in damaged(&good) {
        match bytes {
            Some(b) => std::fs::write(&file, b).expect("write"),
            None => std::fs::remove_file(&file).expect("remove"),
        }
        let (inst, log) = instantiate(&fmu);
        assert!(matches!(inst, Err(ImportError::InstantiateFailed { .. })), "{what}: not refused");
        assert!(log.contains(&file.display().to_string()), "{what}: the log does not name the file: {log}");
        assert!(log.contains(&fault), "{what}: the log does not say `{fault}`: {log}");
        assert!(log.contains("cargo run --release -p meat --bin reduce"), "{what}: no remedy: {log}");
    }

    std::fs::write(&file, &good).expect("restore");
    let (inst, log) = instantiate(&fmu);
    let mut inst = inst.unwrap_or_else(|e| panic!("the good file instantiates: {e}: {log}"));
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("init");
    inst.exit_initialization_mode().expect("exit init");
    for n in 0..20 {
        inst.do_step(n as f64 * 1e-3, 1e-3, true).expect("a step");
    }
    let outputs: Vec<u32> = fmu
        .model_description()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind.base_type() == BaseType::Real)
        .map(|v| v.value_reference)
        .collect();
    let mut values = vec![f64::NAN; outputs.len()];
    inst.get_real(&outputs, &mut values).expect("outputs");
    assert!(outputs.len() > 100 && values.iter().all(|v| v.is_finite()), "{values:?}");
}
