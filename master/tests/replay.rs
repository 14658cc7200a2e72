//! The replay (docs/replay.md) of a short run of experiment 1 on the packed FMUs of target/fmu: its scene carries
//! the plant's own numbers (the knife tip by `lwr`'s forward kinematics equals the plant's `knife.*` output, the
//! glTF's animated morph weights are the recorded modal coordinates), and a results directory recorded without
//! what a replay needs gets an error that names it; `master replay DIR` writes the same files later from the
//! directory alone. The Khronos validator, the browser and Blender check the files (tests/python/test_replay.py).

use crate::common;

use cell_interface::names::{self, Muscle, PLANT};
use common::packed;
use master::args::{RunArgs, SystemArgs};
use master::replay::{self, columns::Columns, scene::Scene, scene::FPS};
use meat::modal_file::ModalData;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn modal_file() -> PathBuf {
    xtask::plant_resources().expect("the modal file").join(names::MODAL_FILE)
}

/// Two seconds of experiment 1 with `--replay`, recording only `opening` besides what the replay adds.
fn short_run(out: &Path) {
    master::run::run(&short_run_args(out, &[])).expect("the run");
}

fn short_run_args(out: &Path, set: &[String]) -> RunArgs {
    let system = SystemArgs {
        plant: Some(packed("plant")),
        controller: Some(packed("controller")),
        set: set.to_vec(),
        ..Default::default()
    };
    let mut args = RunArgs::new(system, out.to_owned());
    args.experiment = Some("exp1".into());
    args.stop = Some(2.0);
    args.record_every = 10;
    args.record = vec![format!("{PLANT}.{}", names::OPENING)];
    args.no_plots = true;
    args.replay = true;
    args
}

#[test]
fn the_scene_carries_the_plants_knife_and_modal_coordinates() {
    let out = tempfile::tempdir().expect("tempdir");
    short_run(out.path());
    let modes = ModalData::read(&modal_file()).expect("the modal file");
    let rows = Columns::read(&out.path().join("results.csv"), FPS, replay::record()).expect("the rows");
    let scene = Scene::build(&rows, &modes).expect("the scene");
    assert_eq!(scene.frames(), 51, "25 frames per second over 2 s, both ends");
    let knife: Vec<&[f64]> =
        names::KNIFE.iter().map(|n| rows.column(&format!("{PLANT}.{n}")).expect("knife")).collect();
    let mut moved = 0.0f64;
    for f in 0..scene.frames() {
        assert!((scene.times[f] - f as f64 / 25.0).abs() < 1e-9, "frame {f} at its time");
        for (tool, knife) in scene.arms[0].tool[f].iter().zip(&knife) {
            // the plant's knife is its tool point by the same forward kinematics
            assert!((tool - knife[f]).abs() < 1e-12, "frame {f}");
        }
        let d: f64 = (0..3).map(|c| (scene.arms[0].tool[f][c] - scene.arms[0].tool[0][c]).powi(2)).sum();
        moved = moved.max(d.sqrt());
    }
    assert!(moved > 0.005, "the knife moved {moved} m");
    let qa = rows.column(&names_q_a5()).expect("q_A,5");
    let csv = std::fs::read_to_string(out.path().join("results.csv")).expect("results.csv");
    let rows_every_10_ms: Vec<&str> = csv.lines().skip(1).collect();
    let col = csv.lines().next().and_then(|h| h.split(',').position(|n| n == names_q_a5())).expect("q_A,5");
    for f in 0..scene.frames() {
        // rows every 10 ms: the frame at f/25 s is row 4 f
        let row: Vec<&str> = rows_every_10_ms[4 * f].split(',').collect();
        assert_eq!(scene.q_at(0, f)[4], qa[f]);
        assert_eq!(qa[f], row[col].parse::<f64>().expect("a number"), "frame {f}");
    }

    let glb = std::fs::read(out.path().join("replay.glb")).expect("replay.glb");
    let json_len = u32::from_le_bytes(glb[12..16].try_into().expect("4 bytes")) as usize;
    let doc: gltf_json::Root = serde_json::from_slice(&glb[20..20 + json_len]).expect("the glTF JSON");
    let targets: Vec<usize> = doc.meshes.iter().filter_map(|m| Some(m.primitives[0].targets.as_ref()?.len())).collect();
    assert_eq!(targets, [modes.a.n_modes(), modes.b.n_modes()], "one morph target per mode of each muscle");
    let page = std::fs::read_to_string(out.path().join("replay.html")).expect("replay.html");
    assert!(!page.contains("{{") && page.contains("The MIT License"), "filled, with three.js's licence");
}

fn names_q_a5() -> String {
    format!("{PLANT}.{}", names::modal_coordinate(Muscle::A, 4))
}

#[test]
fn a_results_directory_without_the_replay_columns_names_what_to_record() {
    let out = tempfile::tempdir().expect("tempdir");
    std::fs::write(out.path().join("results.csv"), "time,plant.knife.x\n0,0.36\n0.04,0.37\n").expect("csv");
    let e = replay::write(out.path(), &modal_file()).expect_err("no modal coordinates recorded").to_string();
    for needed in ["no column `plant.", "plant.meat.A.q[*]", "plant.cutter.q[*]", "controller.guide.a0", "--replay"] {
        assert!(e.contains(needed), "{needed} in: {e}");
    }
    std::fs::write(out.path().join("results.csv"), "time,plant.knife.x\n").expect("csv");
    let e = replay::write(out.path(), &modal_file()).expect_err("a header only").to_string();
    assert!(e.contains("no rows to replay"), "{e}");
}

fn master_replay(args: &[&std::ffi::OsStr]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_master")).arg("replay").args(args).output().expect("the master runs")
}

#[test]
fn master_replay_writes_from_a_results_directory_what_the_run_wrote_with_its_meat_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let meat = dir.path().join("copy.modes");
    std::fs::copy(modal_file(), &meat).expect("a copy of the shipped meat");
    let out = dir.path().join("run");
    let args = short_run_args(&out, &[format!("{PLANT}.{}={}", names::MEAT_FILE, meat.display())]);
    master::run::run(&args).expect("the run");
    let written = ["replay.glb", "replay.html"].map(|f| std::fs::read(out.join(f)).expect("written by --replay"));
    for f in ["replay.glb", "replay.html"] {
        std::fs::remove_file(out.join(f)).expect("remove");
    }
    let p = master_replay(&[out.as_os_str()]);
    assert!(p.status.success(), "{}", String::from_utf8_lossy(&p.stderr));
    for (f, bytes) in ["replay.glb", "replay.html"].iter().zip(&written) {
        assert!(std::fs::read(out.join(f)).expect("written by master replay") == *bytes, "{f} as --replay wrote it");
    }
    // the run's meat_file setting is read from its summary.json
    std::fs::remove_file(&meat).expect("remove");
    let p = master_replay(&[out.as_os_str()]);
    let e = String::from_utf8_lossy(&p.stderr);
    assert!(!p.status.success() && e.contains(&meat.display().to_string()), "{e}");
}

#[test]
fn master_replay_names_what_to_record_and_the_missing_plant() {
    let out = tempfile::tempdir().expect("tempdir");
    std::fs::write(out.path().join("results.csv"), "time,plant.knife.x\n0,0.36\n0.04,0.37\n").expect("csv");
    let p = master_replay(&[out.path().as_os_str()]);
    let e = String::from_utf8_lossy(&p.stderr);
    assert!(p.status.code() == Some(1) && e.contains("summary.json") && e.contains("--plant"), "{e}");
    let plant = packed("plant");
    let p = master_replay(&[out.path().as_os_str(), "--plant".as_ref(), plant.as_os_str()]);
    let e = String::from_utf8_lossy(&p.stderr);
    for needed in ["no column `plant.", "plant.meat.A.q[*]", "plant.cutter.q[*]", "controller.guide.a0", "--replay"] {
        assert!(p.status.code() == Some(1) && e.contains(needed), "{needed} in: {e}");
    }
}
