//! A meat whose valley differs from the default (examples/meats/tilted-valley.toml: another curvature, tilt,
//! lean and twist; on a coarse mesh so that the suite can reduce it) through both experiments — the paper's
//! point, docs/results.md "Other meats": experiment 2's online update (eqs. 18–19) cuts two layers per passage
//! and every link, where experiment 1, following the curve fitted at each passage's start, misses links.
//! On the packed FMUs of target/fmu (scripts/test.sh packs them before `cargo test`).

mod common;

use cell_interface::names::PLANT;
use common::packed;
use meat::description::MeatDescription;
use meat::mesh::Resolution;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The tilted valley on a 12 × 3 × 10 mesh (the link grid's resolution in x and z), 30 modes per muscle.
fn tilted_valley(dir: &Path) -> PathBuf {
    let toml = xtask::workspace_root().join("examples/meats/tilted-valley.toml");
    let mut d = MeatDescription::read(&toml).expect("the example meat reads");
    d.mesh = Resolution { nx: 12, ny: 3, nz: 10 };
    (d.modes.a, d.modes.b) = (30, 30);
    let path = dir.join("tilted-valley.modes");
    d.reduce().expect("the example meat reduces").write(&path).expect("write the modal file");
    path
}

/// Links intact after each passage of `experiment` on the meat of `modes`.
fn links_after_passages(experiment: &str, modes: &Path, out: &Path) -> Vec<f64> {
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
        .arg("--out")
        .arg(out)
        .status()
        .expect("the master runs");
    assert!(status.success(), "{experiment}: {status}");
    let text = std::fs::read_to_string(out.join("summary.json")).expect("summary.json");
    let summary: Value = serde_json::from_str(&text).expect("json");
    let after = summary["scenario"]["links_intact_after_passage"].as_array().expect("per passage").clone();
    after.iter().map(|v| v.as_f64().expect("a count")).collect()
}

#[test]
fn on_a_valley_unlike_the_default_the_online_update_cuts_every_link_and_the_fitted_curve_does_not() {
    let dir = tempfile::tempdir().expect("tempdir");
    let modes = tilted_valley(dir.path());
    let exp2 = links_after_passages("exp2", &modes, &dir.path().join("exp2"));
    assert_eq!(exp2, [104.0, 78.0, 52.0, 26.0, 0.0], "exp2: two layers (26 links) per passage, all in the end");
    let exp1 = links_after_passages("exp1", &modes, &dir.path().join("exp1"));
    assert!(exp1[0] > exp2[0], "exp1 must miss links in passage 1 on this valley: {exp1:?}");
}
