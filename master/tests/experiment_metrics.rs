//! `master run --experiment expN` judges its run as the no-argument run does (docs/design.md §5.6): its
//! summary.json carries the scenario's metrics under `"scenario"`, with the `--set` overrides applied (a study
//! point is one such run), and a run that fails still writes its summary with the status and the error.
//! Passage 1 only, on the packed FMUs of target/fmu (scripts/test.sh packs them before `cargo test`).

use crate::common;

use cell_interface::names::{CONTROLLER, PASSAGES, PLANT};
use common::packed;
use master::scenario::{run_experiment, Scenario};
use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// `master run --experiment …` with one passage and `extra` settings; its exit status and summary.json.
fn hand_run(experiment: &str, extra: &[String], out: &Path) -> (bool, Value) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_master"));
    cmd.arg("run").arg("--plant").arg(packed("plant")).arg("--controller").arg(packed("controller"));
    cmd.args(["--experiment", experiment, "--record-every", "10", "--no-plots", "-q", "--out"]).arg(out);
    cmd.args(["--set", &format!("{CONTROLLER}.{PASSAGES}=1")]);
    for s in extra {
        cmd.args(["--set", s]);
    }
    let status = cmd.status().expect("the master runs");
    let text = std::fs::read_to_string(out.join("summary.json")).expect("summary.json is written");
    (status.success(), serde_json::from_str(&text).expect("summary.json is JSON"))
}

/// The metrics that depend neither on the wall clock nor on where the files went.
fn judged(scenario: &Value) -> Value {
    let mut m = scenario.clone();
    for key in ["wall_time_s", "real_time_factor", "figures", "csv_bytes"] {
        m.as_object_mut().expect("the scenario's summary").remove(key);
    }
    m
}

#[test]
fn a_hand_run_of_an_experiment_carries_the_scenarios_metrics_with_its_overrides() {
    let dir = tempfile::tempdir().expect("tempdir");
    let stiffer = format!("{PLANT}.link_stiffness=600");
    let mut s = Scenario::new(packed("plant"), packed("controller"), "exp2", dir.path().join("scenario"));
    s.passages = Some(1);
    s.set = vec![stiffer.clone()];
    let reference = serde_json::to_value(&run_experiment(&s).expect("the scenario runs").summary).expect("json");
    let (ok, summary) = hand_run("exp2", &[stiffer], &dir.path().join("hand"));
    assert!(ok, "{summary}");
    assert_eq!(summary["status"], "completed");
    let scenario = &summary["scenario"];
    assert_eq!(scenario["experiment"], "exp2");
    assert_eq!(scenario["sequence"]["passages"], 1, "the --set of passages is the sequence's");
    assert_eq!(judged(scenario), judged(&reference), "the same metrics as the scenario's run of the point");
    assert_eq!(scenario["plan_feasible"], true, "the paper's plan fits the paper's meat");
    assert_eq!(scenario["figures"], serde_json::json!([]), "--no-plots: no figures");
    // the override is applied: a default-stiffness run of the same passage opens the layer differently
    let (_, default) = hand_run("exp2", &[], &dir.path().join("default"));
    let opening = |v: &Value| v["scenario"]["final_opening_mm"].as_f64().expect("opening");
    assert_ne!(opening(&summary), opening(&default));
}

#[test]
fn a_plan_the_controller_finds_infeasible_is_in_the_summary() {
    let dir = tempfile::tempdir().expect("tempdir");
    // an approach height that does not clear the top links: the controller warns and goes on
    let (ok, summary) = hand_run("exp1", &[format!("{CONTROLLER}.safe_height=0.37")], dir.path());
    assert!(ok, "{summary}");
    assert_eq!(summary["status"], "completed");
    assert_eq!(summary["scenario"]["plan_feasible"], false);
}

#[test]
fn a_failing_experiment_run_writes_its_status_and_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    // the plant refuses an internal step outside its declared range at initialization
    let (ok, summary) = hand_run("exp1", &[format!("{PLANT}.internal_step=1")], dir.path());
    assert!(!ok);
    assert_eq!(summary["status"], "failed");
    let error = summary["error"].as_str().expect("an error message");
    assert!(error.contains("internal_step"), "{error}");
    // the FMU's own words on why, after the master's on what
    assert!(error.contains("the FMU logged") && error.contains("is outside"), "{error}");
    assert!(summary.get("scenario").is_none(), "no metrics for a run that did not happen");
}
