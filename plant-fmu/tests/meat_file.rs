//! The plant's `meat_file` parameter (issue 16 item 3) through the packed FMU: another meat's modal file sets
//! everything that follows from the meat (the FMU computes exactly what a cell built from that file computes),
//! and a missing or damaged file fails fmi2ExitInitializationMode naming the file and the fault, after which
//! fmi2Reset and the default meat, or a good file, initialize.

use crate::common;

use cell_interface::names::{self, Joint, Robot, MEAT_FILE};
use fmi2::import::{Fmu, ImportError, Instance};
use meat::material::Material;
use meat::mesh::Resolution;
use meat::modal_file::{ModalData, StoredParams};
use meat::pipeline::{ReduceParams, Reduction};
use plant::cell::{Cell, CellParams};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// A coarse meat (6 × 3 × 5 elements, 20 modes per muscle and B's grasp corrections) with `params`' other
/// fields, written to `dir/name`.
fn coarse_meat(dir: &Path, name: &str, params: ReduceParams) -> PathBuf {
    let params = ReduceParams { resolution: Resolution { nx: 6, ny: 3, nz: 5 }, modes_a: 20, modes_b: 20, ..params };
    let (modes_a, modes_b) = (params.modes_a, params.modes_b);
    let red = Reduction::new(params).expect("reduce");
    let (ma, mb) = red.modes(modes_a, modes_b, true).expect("modes");
    let path = dir.join(name);
    red.modal_data(&ma, &mb).write(&path).expect("write the modal file");
    path
}

/// A coarse meat twice as dense as the default, written to `dir`.
fn other_meat(dir: &Path) -> PathBuf {
    let dense = Material { density: 2100.0, ..Material::default() };
    coarse_meat(dir, "dense.modes", ReduceParams { material_a: dense, material_b: dense, ..Default::default() })
}

struct Plant {
    inst: Instance,
    log: common::Messages,
    vr: HashMap<String, u32>,
}

impl Plant {
    fn instantiated(fmu: &Fmu) -> Plant {
        let (inst, log, vr) = common::instantiate_logged(fmu);
        Plant { inst, log, vr }
    }

    /// Sets `meat_file` (None: left at its start value), reads an output in Initialization Mode, and initializes.
    fn init(&mut self, meat_file: Option<&str>) -> Result<(), ImportError> {
        self.inst.setup_experiment(None, 0.0, None)?;
        if let Some(f) = meat_file {
            self.inst.set_string(&[self.vr[MEAT_FILE]], &[f])?;
        }
        self.inst.enter_initialization_mode()?;
        // Outputs may be read in Initialization Mode: a bad file is refused at its end, not by a getter.
        let mut knife = [f64::NAN];
        self.inst.get_real(&[self.vr[names::KNIFE[0]]], &mut knife).expect("a getter in Initialization Mode");
        assert!(knife[0].is_finite());
        self.inst.exit_initialization_mode()
    }

    /// The outputs that follow from the meat: both arms' q, the force sensor, every true midpoint, and the
    /// camera's held midpoints.
    fn outputs(&mut self) -> Vec<u64> {
        let mut list: Vec<String> =
            Robot::ALL.iter().flat_map(|r| (0..7).map(|i| names::joint(*r, Joint::Q, i))).collect();
        list.extend((0..6).map(names::wrench));
        list.extend((0..130).flat_map(|k| (0..3).map(move |c| names::truth_link_coord(k, c))));
        list.extend((0..130).flat_map(|k| (0..3).map(move |c| names::link_coord(k, c))));
        let vrs: Vec<u32> = list.iter().map(|n| self.vr[n]).collect();
        let mut out = vec![f64::NAN; vrs.len()];
        self.inst.get_real(&vrs, &mut out).expect("outputs");
        out.iter().map(|x| x.to_bits()).collect()
    }

    fn steps(&mut self, n: usize) {
        for i in 0..n {
            self.inst.do_step(i as f64 * 1e-3, 1e-3, true).expect("a step");
        }
    }

    fn log(&self) -> String {
        self.log.lock().expect("log").join("\n")
    }
}

/// The same outputs from a cell built from `data` with `params` (camera: the frame at t = 0, the only one
/// before 40 ms).
fn cell_outputs(data: ModalData, params: CellParams, steps: usize) -> Vec<u64> {
    let mut cell = Cell::new(data, params).expect("the cell builds");
    let frame = cell.link_midpoints();
    for _ in 0..steps {
        cell.advance(1e-3).expect("a step");
    }
    let s = cell.state();
    let mut out: Vec<f64> = s.cutter.q.iter().chain(s.puller.q.iter()).copied().collect();
    out.extend(cell.sensor_wrench());
    out.extend(cell.link_midpoints().as_flattened());
    out.extend(frame.as_flattened());
    out.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn another_meat_file_sets_everything_that_follows_from_the_meat() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = other_meat(dir.path());
    let data = ModalData::read(&path).expect("the file reads");
    let default = common::modal_data();
    assert!((data.b.mass / default.b.mass - 2.0).abs() < 0.02, "B: {} kg vs {} kg", data.b.mass, default.b.mass);

    let fmu = Fmu::load(common::plant_fmu()).expect("the FMU loads");
    let mut dense = Plant::instantiated(&fmu);
    dense.init(Some(path.to_str().expect("a UTF-8 path"))).unwrap_or_else(|e| panic!("{e}: {}", dense.log()));
    let mut shipped = Plant::instantiated(&fmu);
    shipped.init(None).expect("the default initializes");
    // At rest: the initial midpoints and camera frame of the loaded meat; after 30 ms under zero torques
    // (the arms fall, the grasp spring drags B): its masses, modes and grasp rest offset.
    assert_eq!(dense.outputs(), cell_outputs(data.clone(), CellParams::default(), 0), "at t = 0");
    dense.steps(30);
    shipped.steps(30);
    assert_eq!(dense.outputs(), cell_outputs(data, CellParams::default(), 30), "at t = 30 ms");
    assert_eq!(shipped.outputs(), cell_outputs(default, CellParams::default(), 30), "the default meat");
    assert_ne!(dense.outputs(), shipped.outputs());
}

/// A meat whose description gives other link properties (`[links]` stiffness 800 N/m, damping 5 N·s/m) has
/// them in the plant unless the parameter is set (plant-fmu/src/params.rs): left at its start value, or set to
/// it as tools that write every start value back do, the file's; set to another value, that one. The value
/// in force reads back, and the run is that of a cell built with it.
#[test]
fn a_meats_link_properties_hold_unless_the_parameter_is_set_to_another_value() {
    let dir = tempfile::tempdir().expect("tempdir");
    let stored = StoredParams { link_stiffness: 800.0, link_damping: 5.0, ..StoredParams::default() };
    let path = coarse_meat(dir.path(), "links.modes", ReduceParams { stored, ..Default::default() });
    let data = ModalData::read(&path).expect("the file reads");
    let fmu = Fmu::load(common::plant_fmu()).expect("the FMU loads");
    let start = CellParams::default();
    let with_links = |k: f64| CellParams { link_stiffness: k, link_damping: 5.0, ..start.clone() };
    let (k, c) = ("link_stiffness", "link_damping");
    for (set, in_force) in [(None, 800.0), (Some(start.link_stiffness), 800.0), (Some(600.0), 600.0)] {
        let mut p = Plant::instantiated(&fmu);
        if let Some(v) = set {
            p.inst.set_real(&[p.vr[k]], &[v]).expect("set before initialization");
        }
        p.init(Some(path.to_str().expect("a UTF-8 path"))).unwrap_or_else(|e| panic!("{e}: {}", p.log()));
        let mut read = [f64::NAN; 2];
        p.inst.get_real(&[p.vr[k], p.vr[c]], &mut read).expect("the parameters read back");
        assert_eq!(read, [in_force, 5.0], "{k} set to {set:?}");
        p.steps(30);
        assert_eq!(p.outputs(), cell_outputs(data.clone(), with_links(in_force), 30), "{k} set to {set:?}");
    }
    // the link properties show in those 30 ms
    assert_ne!(cell_outputs(data.clone(), with_links(800.0), 30), cell_outputs(data, start, 30));
}

/// The damaged files: what is written (None: nothing), what the log must say.
fn damaged(good: &[u8]) -> Vec<(&'static str, Option<Vec<u8>>, String)> {
    let mut flipped = good.to_vec();
    flipped[good.len() / 3] ^= 0x08;
    let mut old = good.to_vec();
    old[8..12].copy_from_slice(&1u32.to_le_bytes());
    let half = good.len() / 2;
    vec![
        ("missing", None, "No such file".into()),
        (
            "truncated",
            Some(good[..half].to_vec()),
            format!("truncated: {half} bytes, its header declares {}", good.len()),
        ),
        ("one bit flipped", Some(flipped), "corrupt (checksum 0x".into()),
        ("version 1", Some(old), "format version 1, this reader reads version 2".into()),
    ]
}

#[test]
fn a_bad_meat_file_fails_initialization_with_the_reason_and_reset_recovers() {
    let fmu = Fmu::load(common::plant_fmu()).expect("the FMU loads");
    let shipped = fmu.directory().join("resources").join(plant::fmu::MODAL_FILE);
    let good = std::fs::read(&shipped).expect("the shipped modal file");
    let dir = tempfile::tempdir().expect("tempdir");
    let mut reference = Plant::instantiated(&fmu);
    reference.init(None).expect("the default initializes");
    reference.steps(5);
    let expected = reference.outputs();

    for (what, bytes, fault) in damaged(&good) {
        let file = dir.path().join(format!("{}.modes", what.replace(' ', "_")));
        if let Some(b) = bytes {
            std::fs::write(&file, b).expect("write");
        }
        let mut p = Plant::instantiated(&fmu);
        let r = p.init(Some(file.to_str().expect("a UTF-8 path")));
        assert!(r.is_err(), "{what}: initialized");
        let log = p.log();
        assert!(log.contains(&file.display().to_string()), "{what}: the log does not name the file: {log}");
        assert!(log.contains(&fault), "{what}: the log does not say `{fault}`: {log}");
        assert!(log.contains(MEAT_FILE), "{what}: the log does not name the parameter: {log}");
        // fmi2Reset: the default meat (start value) initializes, and so does a good file by name.
        p.inst.reset().expect("reset");
        p.init(None).unwrap_or_else(|e| panic!("{what}: after reset: {e}: {}", p.log()));
        p.steps(5);
        assert_eq!(p.outputs(), expected, "{what}: the default meat after reset");
        p.inst.reset().expect("reset");
        p.init(Some(plant::fmu::MODAL_FILE)).unwrap_or_else(|e| panic!("{what}: the shipped file by name: {e}"));
        p.steps(5);
        assert_eq!(p.outputs(), expected, "{what}: the shipped file by name under resources/");
    }
}
