//! Example meats unlike the default (examples/meats/, docs/results.md "Other meats"), on a coarse mesh so that
//! the suite can reduce them, through the experiments. The tilted valley (another curvature, tilt, lean and
//! twist) is the paper's point: experiment 2's online update (eqs. 18–19) cuts two layers per passage and every
//! link, and its knife follows the valley closer than experiment 1's, which follows the curve fitted at each
//! passage's start while the valley leans away from it as the knife goes down. The irregular
//! valley (a height map) is where the update must know where the camera sees the guide line (docs/design.md
//! §3.9). On the packed FMUs of target/fmu (scripts/test.sh packs them before `cargo test`).

use crate::common;

use cell_interface::names::{CONTROLLER, DEPTHS, PLANT};
use common::packed;
use meat::description::MeatDescription;
use meat::mesh::Resolution;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The example meat `examples/meats/<name>.toml` on a 12 × 3 × 10 mesh (the link grid's resolution in x and
/// z), 30 modes per muscle, reduced into `dir`.
fn coarse(name: &str, dir: &Path) -> PathBuf {
    let toml = xtask::workspace_root().join(format!("examples/meats/{name}.toml"));
    let mut d = MeatDescription::read(&toml).expect("the example meat reads");
    d.mesh = Resolution { nx: 12, ny: 3, nz: 10 };
    (d.modes.a, d.modes.b) = (30, 30);
    let path = dir.join(format!("{name}.modes"));
    d.reduce().expect("the example meat reduces").write(&path).expect("write the modal file");
    path
}

/// `experiment` on the meat of `modes` into `out`, which must run to its end; the scenario's summary.
fn scenario(experiment: &str, modes: &Path, out: &Path) -> Value {
    scenario_with(experiment, modes, &[], out)
}

/// The same with `--set` values `set`.
fn scenario_with(experiment: &str, modes: &Path, set: &[String], out: &Path) -> Value {
    let status = Command::new(env!("CARGO_BIN_EXE_master"))
        .arg("run")
        .arg("--plant")
        .arg(packed("plant"))
        .arg("--controller")
        .arg(packed("controller"))
        .args([
            "--experiment",
            experiment,
            "--record-every",
            "10",
            "--record",
            "plant.links_intact",
            "--no-plots",
            "-q",
        ])
        .arg("--set")
        .arg(format!("{PLANT}.meat_file={}", modes.display()))
        .args(set.iter().flat_map(|s| ["--set", s]))
        .arg("--out")
        .arg(out)
        .status()
        .expect("the master runs");
    assert!(status.success(), "{experiment}: {status}");
    let text = std::fs::read_to_string(out.join("summary.json")).expect("summary.json");
    let summary: Value = serde_json::from_str(&text).expect("json");
    summary["scenario"].clone()
}

/// Links intact after each passage, from a scenario's summary.
fn links_after_passages(summary: &Value) -> Vec<f64> {
    let after = summary["links_intact_after_passage"].as_array().expect("per passage");
    after.iter().map(|v| v.as_f64().expect("a count")).collect()
}

/// Knife–guide line distance RMS over the cuts (mm), from a scenario's summary.
fn knife_to_guide_rms(summary: &Value) -> f64 {
    summary["cut"]["distance_to_guide_line"]["rms_mm"].as_f64().expect("an RMS")
}

#[test]
fn on_a_valley_unlike_the_default_the_online_update_cuts_every_layer_and_follows_it_closer() {
    let dir = tempfile::tempdir().expect("tempdir");
    let modes = coarse("tilted-valley", dir.path());
    let exp2 = scenario("exp2", &modes, &dir.path().join("exp2"));
    let after = links_after_passages(&exp2);
    assert_eq!(after, [104.0, 78.0, 52.0, 26.0, 0.0], "exp2: two layers (26 links) per passage, all in the end");
    let exp1 = scenario("exp1", &modes, &dir.path().join("exp1"));
    let (rms1, rms2) = (knife_to_guide_rms(&exp1), knife_to_guide_rms(&exp2));
    assert!(rms2 < 0.6 * rms1, "exp2's knife must follow the valley closer: RMS {rms2} mm against exp1's {rms1} mm");
}

/// In the irregular valley's last passage the knife, past the last columns it cut, was far from the four
/// columns left behind it, whose fit, extrapolated to the knife, lay 12 cm off the meat: following it, the
/// local update drove the cutter into its stretched-elbow singularity, and the run failed (docs/results.md
/// "Other meats"). Where the camera sees no guide line near the knife, Δy holds: the run ends, every passage
/// cuts, and the controller says so (the warning, `plan_feasible` false in the summary).
#[test]
fn on_the_irregular_valley_the_online_update_holds_where_the_camera_sees_no_guide_line() {
    let dir = tempfile::tempdir().expect("tempdir");
    let modes = coarse("irregular-valley", dir.path());
    let out = dir.path().join("exp2");
    let summary = scenario("exp2", &modes, &out);
    let after = links_after_passages(&summary);
    assert_eq!(after.len(), 5, "{after:?}");
    assert!(after.windows(2).all(|w| w[1] < w[0]) && after[0] < 130.0, "every passage cuts links: {after:?}");
    assert_eq!(summary["plan_feasible"], Value::Bool(false), "{summary}");
    let log = std::fs::read_to_string(out.join("fmu.log")).expect("fmu.log");
    let held: Vec<&str> = log.lines().filter(|l| l.contains("the local update holds")).collect();
    assert!(held.len() == 1 && held[0].contains("passage 5"), "{log}");
}

/// A block 20 % longer and deeper (examples/meats/long-deep.toml), with the controller's cut geometry set to it
/// as the example says: both experiments cut two layers per passage, and the metrics measure the knife against
/// the meat's own layers (12 mm apart, the bottom at 0.256 m), not the default block's (10 mm, 0.275 m), on
/// which exp2's knife–surface distance grew with depth (RMS 2.0, 2.8, 3.5, 3.9 mm in passages 1–4).
#[test]
fn on_a_longer_deeper_block_the_metrics_follow_the_meats_link_grid() {
    let dir = tempfile::tempdir().expect("tempdir");
    let modes = coarse("long-deep", dir.path());
    let depths = [0.346, 0.322, 0.298, 0.274, 0.25];
    let mut set: Vec<String> = ["block.x_start=0.356", "block.x_end=0.644", "approach_margin=0.024"]
        .iter()
        .map(|s| format!("{CONTROLLER}.{s}"))
        .collect();
    set.extend(depths.iter().zip(DEPTHS).map(|(d, name)| format!("{CONTROLLER}.{name}={d}")));
    let mut passages = Vec::new();
    for experiment in ["exp1", "exp2"] {
        let summary = scenario_with(experiment, &modes, &set, &dir.path().join(experiment));
        assert_eq!(links_after_passages(&summary), [104.0, 78.0, 52.0, 26.0, 0.0], "{experiment}");
        assert_eq!(summary["plan_feasible"], Value::Bool(true), "{experiment}");
        passages = summary["passages"].as_array().expect("passages").clone();
    }
    for p in &passages[..4] {
        let rms = p["distance_to_surface_at_knife_depth"]["rms_mm"].as_f64().expect("an RMS");
        assert!(rms < 2.0, "exp2, passage {}: knife–surface RMS {rms} mm", p["passage"]);
    }
}
