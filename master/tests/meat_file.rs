//! `master run --set plant.meat_file=PATH` (issue 16 item 3): a String start value reaches the plant before
//! initialization. A copy of the shipped meat gives the default run byte for byte; a damaged copy fails the
//! run at initialization with the plant's reason. On the packed plant of target/fmu (scripts/test.sh packs it).

use crate::common;

use cell_interface::names::{MEAT_FILE, PLANT};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn packed_plant() -> PathBuf {
    common::packed(PLANT)
}

/// The plant alone for 50 ms, with `--set` values.
fn run(plant: &Path, out: &Path, set: &[String]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_master"));
    cmd.arg("run").arg(plant).args(["--stop", "0.05", "--step", "0.001", "--no-plots", "-q", "--out"]).arg(out);
    for s in set {
        cmd.args(["--set", s]);
    }
    cmd.output().expect("the master runs")
}

#[test]
fn set_meat_file_reaches_the_plant_and_a_bad_file_fails_the_run_with_the_reason() {
    let plant = packed_plant();
    let fmu = fmi2::import::Fmu::load(&plant).expect("the FMU loads");
    let shipped = std::fs::read(fmu.directory().join("resources").join("meat.modes")).expect("the shipped meat");
    let dir = tempfile::tempdir().expect("tempdir");
    let (copy, damaged) = (dir.path().join("copy.modes"), dir.path().join("damaged.modes"));
    std::fs::write(&copy, &shipped).expect("write");
    let mut flipped = shipped.clone();
    flipped[shipped.len() / 2] ^= 0x01;
    std::fs::write(&damaged, &flipped).expect("write");
    let set = |p: &Path| vec![format!("{PLANT}.{MEAT_FILE}={}", p.display())];

    let default = run(&plant, &dir.path().join("default"), &[]);
    assert!(default.status.success(), "{}", String::from_utf8_lossy(&default.stderr));
    let copied = run(&plant, &dir.path().join("copy"), &set(&copy));
    assert!(copied.status.success(), "{}", String::from_utf8_lossy(&copied.stderr));
    let csv = |sub: &str| std::fs::read(dir.path().join(sub).join("results.csv")).expect("results.csv");
    assert!(csv("default") == csv("copy"), "the shipped meat by path gives another run");

    let bad = run(&plant, &dir.path().join("bad"), &set(&damaged));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(bad.status.code(), Some(1), "{stderr}");
    for says in [MEAT_FILE, &damaged.display().to_string(), "corrupt (checksum 0x", "fmi2ExitInitializationMode"] {
        assert!(stderr.contains(says), "stderr does not say `{says}`: {stderr}");
    }
}
