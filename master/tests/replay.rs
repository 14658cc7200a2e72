//! The replay (docs/replay.md) of a short run of experiment 1 on the packed FMUs of target/fmu: its scene carries
//! the plant's own numbers (the knife tip by `lwr`'s forward kinematics equals the plant's `knife.*` output, the
//! glTF's animated morph weights are the recorded modal coordinates), and a results directory recorded without
//! what a replay needs gets an error that names it. The Khronos validator and the browser check the files
//! (tests/python/test_replay.py).

mod common;

use cell_interface::names::{self, Muscle, PLANT};
use common::packed;
use master::args::{RunArgs, SystemArgs};
use master::replay::{self, columns::Columns, scene::Scene, scene::FPS};
use meat::modal_file::ModalData;
use std::path::{Path, PathBuf};

fn modal_file() -> PathBuf {
    xtask::plant_resources().expect("the modal file").join(names::MODAL_FILE)
}

/// Two seconds of experiment 1 with `--replay`, recording only `opening` besides what the replay adds.
fn short_run(out: &Path) {
    let system =
        SystemArgs { plant: Some(packed("plant")), controller: Some(packed("controller")), ..Default::default() };
    let mut args = RunArgs::new(system, out.to_owned());
    args.experiment = Some("exp1".into());
    args.stop = Some(2.0);
    args.record_every = 10;
    args.record = vec![format!("{PLANT}.{}", names::OPENING)];
    args.no_plots = true;
    args.replay = true;
    master::run::run(&args).expect("the run");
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
