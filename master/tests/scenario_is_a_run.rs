//! The scenario's experiments are the run a user gets (issue 16, docs/design.md §5.6): an experiment of the
//! no-argument run writes the same `results.csv`, byte for byte, as `master run --experiment expN` with the
//! plant's default parameters and the same `--record`. Passage 1 only (10 s), on the packed FMUs of
//! target/fmu (scripts/test.sh packs them before `cargo test`).

use crate::common;

use cell_interface::names::{CONTROLLER, PASSAGES};
use common::packed;
use master::scenario::{record, run_experiment, Scenario, Sequence, STOP_MARGIN};
use std::path::Path;
use std::process::Command;

/// `master run` as a user types it, with the scenario's recording and one passage.
fn hand_run(plant: &Path, controller: &Path, experiment: &str, stop: f64, out: &Path) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_master"));
    cmd.arg("run").arg("--plant").arg(plant).arg("--controller").arg(controller);
    cmd.args(["--experiment", experiment, "--stop", &stop.to_string(), "--step", "0.001", "--record-every", "10"]);
    cmd.args(["--set", &format!("{CONTROLLER}.{PASSAGES}=1"), "--no-plots", "-q", "--out"]).arg(out);
    for pattern in record() {
        cmd.args(["--record", &pattern]);
    }
    let status = cmd.status().expect("the master runs");
    assert!(status.success(), "master run {experiment}: {status}");
}

#[test]
fn each_experiment_writes_the_results_of_a_hand_run_with_default_parameters() {
    let (plant, controller) = (packed("plant"), packed("controller"));
    let mut seq = Sequence::read(&controller).expect("the controller's sequence");
    seq.passages = 1;
    let stop = seq.duration() + STOP_MARGIN;
    for experiment in ["exp1", "exp2"] {
        let dir = tempfile::tempdir().expect("tempdir");
        let mut s = Scenario::new(plant.clone(), controller.clone(), experiment, dir.path().join("scenario"));
        s.passages = Some(1);
        let o = run_experiment(&s).expect("the scenario runs");
        assert!((o.metrics.final_time - stop).abs() < 1e-9);
        hand_run(&plant, &controller, experiment, stop, &dir.path().join("hand"));
        let read = |sub: &str| std::fs::read(dir.path().join(sub).join("results.csv")).expect("results.csv");
        let (scenario, hand) = (read("scenario"), read("hand"));
        assert!(scenario.len() > 1_000_000, "{experiment}: {} bytes", scenario.len());
        assert!(scenario == hand, "{experiment}: the scenario's results.csv differs from the hand run's");
    }
}
