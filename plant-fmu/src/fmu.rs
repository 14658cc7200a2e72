//! FMI glue only: the variable table (docs/design.md §4 names, 1-based arrays) mapped onto the
//! [`crate::cell`] model, and the [`FmuModel`] implementation.
//!
//! Outputs are read from the state at the communication point; `meat.energy` and `opening` are computed
//! on their first read after a step or a state restore. The vision outputs
//! (`link[k].*`) come from the [`Camera`]'s held frame; the ground truth (`truth.link[k].*`, docs/design.md
//! §2.8) from the cell at the communication point, computed on its first read.

use crate::camera::{self, Camera, Vision};
use crate::cell::{seven, Cell, CellParams, CellState, CutMode};
use crate::params::with_meat_defaults;
use cell_interface::grid;
use cell_interface::names::{self, Joint, Robot};
use fmi2::export::variables::RealParam;
use fmi2::export::{Context, FmuModel, Log, ModelError, ModelInfo, Shared, VariableTable};
use fmi2::model_description::{DefaultExperiment, ScalarVariable};
use meat::modal_file::ModalData;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// File name of the modal data in the FMU's `resources/` (written by `meat`'s `reduce`).
pub const MODAL_FILE: &str = names::MODAL_FILE;
/// Number of aponeurosis links the variable table exposes (the cell's grid, 13 × 10).
pub const LINKS: usize = grid::LINKS;
/// Modal coordinates the variable table exposes per muscle, A then B: the shipped meat's 60 modes and B's
/// 60 + 3 grasp corrections (docs/design.md §2.3). A `meat_file` with fewer reads NaN beyond its count.
pub const MODES: [usize; 2] = [60, 63];

const REAL_PARAMS: &[RealParam<CellParams>] = fmi2::real_params![CellParams;
    "joint_friction", "N.m.s/rad", "Viscous friction of every joint of both robots", |p| p.joint_friction;
    "link_stiffness", "N/m", "Stiffness k of each aponeurosis link, same in x, y and z", |p| p.link_stiffness;
    "link_damping", "N.s/m", "Damping c of each aponeurosis link, same in x, y and z", |p| p.link_damping;
    "grasp_stiffness", "N/m", "Translational stiffness of the 6-D grasp spring between the puller's tool point and B's grasp patch", |p| p.grasp_stiffness;
    "grasp_rot_stiffness", "N.m/rad", "Rotational stiffness of the grasp spring", |p| p.grasp_rot_stiffness;
    "grasp_damping", "N.s/m", "Translational damping of the grasp spring", |p| p.grasp_damping;
    "grasp_rot_damping", "N.m.s/rad", "Rotational damping of the grasp spring", |p| p.grasp_rot_damping;
    "table_friction", "1", "Coulomb friction coefficient between muscle B and the table (regularized)", |p| p.table_friction;
    "table_friction_velocity", "m/s", "Regularization velocity of the table friction, f = -mu N v/sqrt(|v|^2 + v_reg^2)", |p| p.friction_velocity;
    "modal_damping", "1", "Modal damping ratio zeta of the meat's elastic and correction modes", |p| p.modal_damping;
    "cut_tolerance", "m", "Cut tolerance d: distance in the xy plane between the knife tip and a link that cuts it", |p| p.cut_tolerance;
    "internal_step", "s", "Fixed internal integration step (semi-implicit Euler); the last sub-step of a communication step is shortened", |p| p.internal_step;
    "knife_drag", "N.s", "Impulse on the knife tip per link cut, opposite to its motion (0: the knife is not slowed)", |p| p.knife_drag;
    names::CAMERA_PERIOD, "s", "Frame period of the simulated camera: link[k].x/y/z/intact are taken at start + k*period and held (0: at every communication point)", |p| p.camera_period;
];

const VISION_PARAMS: &[RealParam<Vision>] = fmi2::real_params![Vision;
    names::CAMERA_NOISE, "m", "Standard deviation of the camera's Gaussian noise on each link[k].x/y/z (seeded by camera_seed; the intact flags are exact)", |v| v.noise;
    names::CAMERA_LATENCY, "s", "Camera latency: a frame taken at t is published at t + latency; a multiple of camera_period (0 with camera_period = 0)", |v| v.latency;
    names::CAMERA_DROPOUT, "1", "Probability that a camera frame is dropped, the previous one held (frame 0 is always published)", |v| v.dropout;
];

/// What a value reference points at.
#[derive(Clone, Copy, Debug)]
enum Slot {
    CutterQ0(usize),
    PullerQ0(usize),
    Param(usize),
    VisionParam(usize),
    CameraSeed,
    CutTest,
    MeatFile,
    CutterTau(usize),
    PullerTau(usize),
    CutterQ(usize),
    CutterQd(usize),
    PullerQ(usize),
    PullerQd(usize),
    Wrench(usize),
    LinkCoord(usize, usize),
    LinkIntact(usize),
    TruthCoord(usize, usize),
    TruthIntact(usize),
    Knife(usize),
    LinksIntact,
    Opening,
    Energy,
    /// Modal coordinate i of muscle A (false) or B (true).
    ModalQ(bool, usize),
}

/// Maps an array index to its slot.
type SlotOf = fn(usize) -> Slot;

/// The variable table and what each value reference points at.
struct Table {
    variables: Vec<ScalarVariable>,
    /// Indexed by value reference.
    slots: Vec<Slot>,
    /// The camera's link outputs.
    camera: LinkVrs,
    /// The ground-truth link outputs.
    truth: LinkVrs,
}

/// The value references of one set of link outputs in the order of its values (see [`copy_held_run`]):
/// x, y, z of link 1, then of link 2, …; and every link's intact flag.
struct LinkVrs {
    coordinates: Vec<u32>,
    intact: Vec<u32>,
}

/// One set of link outputs: the camera's (`link[k].*`) or the ground truth (`truth.link[k].*`).
struct LinkOutputs {
    coord: fn(usize, usize) -> String,
    intact: fn(usize) -> String,
    coord_slot: fn(usize, usize) -> Slot,
    intact_slot: SlotOf,
    /// How the descriptions begin.
    what: &'static str,
}

const CAMERA_LINKS: LinkOutputs = LinkOutputs {
    coord: names::link_coord,
    intact: names::link_intact,
    coord_slot: Slot::LinkCoord,
    intact_slot: Slot::LinkIntact,
    what: "",
};

const TRUTH_LINKS: LinkOutputs = LinkOutputs {
    coord: names::truth_link_coord,
    intact: names::truth_link_intact,
    coord_slot: Slot::TruthCoord,
    intact_slot: Slot::TruthIntact,
    what: "Ground truth at the communication point (not the camera's: for judging a run, not for control): ",
};

/// The table, shared by the live instances (freed with the last: see [`Shared`]).
fn table() -> Arc<Table> {
    static TABLE: Shared<Table> = Shared::new();
    TABLE.get_or_build(build_table)
}

/// The table in the making: the variables and, in the same order, their slots.
struct TableBuilder {
    t: VariableTable,
    slots: Vec<Slot>,
}

impl TableBuilder {
    /// Records the slot of the variable just added, and returns its value reference.
    fn slot(&mut self, vr: u32, slot: Slot) -> u32 {
        self.slots.push(slot);
        vr
    }

    /// The parameters: both robots' initial joint positions, the cell's Real parameters, the cut test.
    fn parameters(&mut self) {
        let d = CellParams::default();
        let robots =
            [(Robot::Cutter, d.cutter_q0, Slot::CutterQ0 as SlotOf), (Robot::Puller, d.puller_q0, Slot::PullerQ0)];
        for (robot, q0, slot) in robots {
            for (i, q) in q0.iter().enumerate() {
                let description =
                    format!("Initial position of joint {} of the {} robot (at rest)", i + 1, robot.name());
                let vr = self.t.real_parameter(&names::joint(robot, Joint::Q0, i), *q, Joint::Q0.unit(), &description);
                self.slot(vr, slot(i));
            }
        }
        for (i, p) in REAL_PARAMS.iter().enumerate() {
            let vr = self.t.real_parameter(p.name, (p.get)(&d), p.unit, p.description);
            let (min, max) = match p.name {
                "internal_step" => (1e-6, Some(0.01)),
                "table_friction_velocity" => (1e-9, None),
                _ => (0.0, None),
            };
            self.t.with_range(vr, Some(min), max);
            self.slot(vr, Slot::Param(i));
        }
        let v = Vision::default();
        for (i, p) in VISION_PARAMS.iter().enumerate() {
            let vr = self.t.real_parameter(p.name, (p.get)(&v), p.unit, p.description);
            let max = (p.name == names::CAMERA_DROPOUT).then_some(1.0);
            self.t.with_range(vr, Some(0.0), max);
            self.slot(vr, Slot::VisionParam(i));
        }
        let vr = self.t.integer_parameter(
            names::CAMERA_SEED,
            v.seed,
            "Seed of the camera's noise and dropped frames: the same seed gives the same frames on every machine",
        );
        self.slot(vr, Slot::CameraSeed);
        let vr = self.t.integer_parameter("cut_test", 0, "Cut test at every internal step: 0 the knife tip's swept segment (default; no link skipped at any step size), 1 the paper's instantaneous test, eqs. (3)-(6)");
        self.t.with_integer_range(vr, Some(0), Some(1));
        self.slot(vr, Slot::CutTest);
        let vr = self.t.string_parameter(names::MEAT_FILE, "", "The meat's modal file (written by meat's reduce), read at initialization: an absolute path, or a file name under the FMU's resources/; empty: the meat this FMU ships (resources/meat.modes)");
        self.slot(vr, Slot::MeatFile);
    }

    /// The inputs: both robots' joint torques.
    fn inputs(&mut self) {
        for (robot, slot) in [(Robot::Cutter, Slot::CutterTau as SlotOf), (Robot::Puller, Slot::PullerTau)] {
            for i in 0..names::JOINTS {
                let description = format!("Joint torque of joint {} of the {} robot", i + 1, robot.name());
                let vr = self.t.real_input(&names::joint(robot, Joint::Tau, i), 0.0, Joint::Tau.unit(), &description);
                self.slot(vr, slot(i));
            }
        }
    }

    /// The robots' outputs: joint positions and velocities, the force sensor, the knife tip.
    fn robot_outputs(&mut self) {
        let arrays: [(Robot, Joint, &str, SlotOf); 4] = [
            (Robot::Cutter, Joint::Q, "Cutting robot joint position", Slot::CutterQ),
            (Robot::Cutter, Joint::Qd, "Cutting robot joint velocity", Slot::CutterQd),
            (Robot::Puller, Joint::Q, "Pulling robot joint position", Slot::PullerQ),
            (Robot::Puller, Joint::Qd, "Pulling robot joint velocity", Slot::PullerQd),
        ];
        for (robot, j, desc, slot) in arrays {
            for i in 0..names::JOINTS {
                let vr = self.t.real_output(&names::joint(robot, j, i), j.unit(), &format!("{desc}, joint {}", i + 1));
                self.slot(vr, slot(i));
            }
        }
        for (i, w) in names::WRENCH_COMPONENTS.iter().enumerate() {
            let description =
                format!("Force sensor: {w} the puller exerts on the meat (world axes, moment about the tool point)");
            let vr = self.t.real_output(&names::wrench(i), names::wrench_unit(i), &description);
            self.slot(vr, Slot::Wrench(i));
        }
    }

    /// The link primitives (docs/design.md §2.4, §2.8) of the camera or of the ground truth.
    fn links(&mut self, o: &LinkOutputs) -> LinkVrs {
        let mut vrs = LinkVrs { coordinates: vec![], intact: vec![] };
        for k in 0..LINKS {
            for (c, axis) in names::AXES.iter().enumerate() {
                let description = format!(
                    "{}Midpoint of aponeurosis link {} (world {axis}); links column-major from low x, top layer first",
                    o.what,
                    k + 1
                );
                let vr = self.t.real_output(&(o.coord)(k, c), "m", &description);
                vrs.coordinates.push(self.slot(vr, (o.coord_slot)(k, c)));
            }
            let description = format!("{}Whether aponeurosis link {} is intact (not cut)", o.what, k + 1);
            let vr = self.t.boolean_output(&(o.intact)(k), &description);
            vrs.intact.push(self.slot(vr, (o.intact_slot)(k)));
        }
        vrs
    }

    /// The cell's outputs: the knife tip, the links intact, the layer opening, the meat's energy.
    fn cell_outputs(&mut self) {
        for (i, (name, axis)) in names::KNIFE.iter().zip(names::AXES).enumerate() {
            let vr = self.t.real_output(name, "m", &format!("Knife tip (the cutter's tool point), world {axis}"));
            self.slot(vr, Slot::Knife(i));
        }
        let vr = self.t.integer_output(names::LINKS_INTACT, "Number of intact aponeurosis links");
        self.slot(vr, Slot::LinksIntact);
        let opening = "Mean layer opening: mean over intact links of the y widening of the aponeurosis layer";
        let vr = self.t.real_output(names::OPENING, "m", opening);
        self.slot(vr, Slot::Opening);
        let energy = "Meat mechanical energy: modal kinetic + strain + link springs";
        let vr = self.t.real_output(names::MEAT_ENERGY, "J", energy);
        self.slot(vr, Slot::Energy);
    }
}

impl TableBuilder {
    /// The meat's modal coordinates `meat.A.q[i]`, `meat.B.q[i]`: with the modal file in `resources/` they
    /// give the deformed surface (docs/replay.md).
    fn modal_coordinates(&mut self) {
        for (muscle, n) in names::Muscle::ALL.into_iter().zip(MODES) {
            for i in 0..n {
                let description = format!(
                    "Modal coordinate {} of muscle {} (mass-normalized mode; displacement = shape * q, shapes in resources/{MODAL_FILE})",
                    i + 1,
                    muscle.name()
                );
                let vr = self.t.real_output(&names::modal_coordinate(muscle, i), "kg^0.5.m", &description);
                self.slot(vr, Slot::ModalQ(muscle == names::Muscle::B, i));
            }
        }
    }
}

fn build_table() -> Table {
    let mut b = TableBuilder { t: VariableTable::new(), slots: vec![] };
    b.parameters();
    b.inputs();
    b.robot_outputs();
    let camera = b.links(&CAMERA_LINKS);
    b.cell_outputs();
    let truth = b.links(&TRUTH_LINKS);
    b.modal_coordinates();
    debug_assert_eq!(b.t.len(), b.slots.len());
    Table { variables: b.t.build(), slots: b.slots, camera, truth }
}

/// The outputs computed from the state, each on its first read at this communication point.
#[derive(Clone, Debug, Default)]
struct Outputs {
    opening: Option<f64>,
    energy: Option<f64>,
    /// The true link midpoints (m, world), link order.
    truth: Option<Vec<[f64; 3]>>,
}

/// The FMU instance.
pub struct PlantFmu {
    table: Arc<Table>,
    /// The FMU's `resources/` directory.
    resources: PathBuf,
    /// The `meat_file` parameter.
    meat_file: String,
    /// The `meat_file` that `data` was read from.
    loaded: String,
    /// A `meat_file` that could not be read, and why (reported at initialization).
    unreadable: Option<(String, String)>,
    data: ModalData,
    params: CellParams,
    /// The camera's imperfections (parameters).
    vision: Vision,
    cell: Cell,
    /// A parameter changed since the cell was built (rebuilt before the next read, and at initialization).
    needs_rebuild: bool,
    outputs: Outputs,
    /// Start time of the experiment (s): the camera's frame 0.
    start_time: f64,
    camera: Camera,
}

/// The FMU state snapshot: parameters, inputs and everything that evolves.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot {
    params: CellParams,
    meat_file: String,
    vision: Vision,
    #[serde(with = "seven")]
    cutter_tau: lwr::Vector7,
    #[serde(with = "seven")]
    puller_tau: lwr::Vector7,
    state: CellState,
    camera: Camera,
    /// `K_L` and the implicit operators, downdated at cuts (see `Cell::link_operators`).
    link_operators: meat::LinkOperators,
}

/// Copies `held` into `out` as far as `vrs` asks for its values in their order (`order` holds their value
/// references); returns how many. A master reads every link's coordinates and flags after every step, in the
/// table's order: this saves the per-value lookup and dispatch for the bulk of the values it reads.
fn copy_held_run<T: Copy>(vrs: &[u32], order: &[u32], held: &[T], out: &mut [T]) -> usize {
    let m = vrs.len().min(order.len()).min(held.len()).min(out.len());
    // Usually the whole request is the run: one slice comparison; else as far as it follows `order`.
    let n = if vrs[..m] == order[..m] { m } else { vrs.iter().zip(order).take_while(|(a, b)| a == b).count() };
    out[..n].copy_from_slice(&held[..n]);
    n
}

/// Reads and checks a modal file; the message names the file and the fault.
fn read_modal_file(path: &Path) -> Result<ModalData, String> {
    let data = ModalData::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if data.links.len() != LINKS {
        return Err(format!("{}: {} links, but this FMU's variables expose {LINKS}", path.display(), data.links.len()));
    }
    Ok(data)
}

/// The modal file the FMU ships in its resources directory.
fn load_shipped(resources: &Path) -> Result<ModalData, String> {
    read_modal_file(&resources.join(MODAL_FILE)).map_err(|e| {
        format!("{e} (the plant needs the meat modal file written by `cargo run --release -p meat --bin reduce`; `cargo run -p xtask -- pack plant` generates and ships it)")
    })
}

/// The modal file `meat_file` names (empty: the shipped one): an absolute path, or a name under `resources`.
fn load_meat(resources: &Path, meat_file: &str) -> Result<ModalData, String> {
    if meat_file.is_empty() {
        return load_shipped(resources);
    }
    let path = Path::new(meat_file);
    let path = if path.is_absolute() { path.to_owned() } else { resources.join(path) };
    read_modal_file(&path).map_err(|e| {
        format!(
            "{} = {meat_file:?}: {e} (write a meat's modal file with `cargo run --release -p meat --bin reduce`)",
            names::MEAT_FILE
        )
    })
}

/// From a slot of the held camera frame or of the ground truth: its values and their value references from
/// that slot on.
type HeldRun<T> = for<'a> fn(&'a mut PlantFmu, Slot) -> Option<(&'a [T], &'a [u32])>;

impl PlantFmu {
    fn slot(&self, vr: u32) -> Result<Slot, String> {
        self.table.slots.get(vr as usize).copied().ok_or_else(|| format!("no variable with value reference {vr}"))
    }

    /// `out[i]` = `value(vrs[i])`, with the rebuild check once per call. A slot that starts a run of the held
    /// frame's values (`held` gives them and their references from that slot on) is served by [`copy_held_run`].
    /// Errors are those of value by value, at the same index.
    fn batch<T: Copy>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
        value: fn(&mut Self, u32, Slot) -> Result<T, String>,
        held: HeldRun<T>,
    ) -> Result<(), (usize, String)> {
        self.ensure_built().map_err(|e| (0, e))?;
        let mut i = 0;
        while let (Some(rest), Some(dst)) = (vrs.get(i..), out.get_mut(i..)) {
            let Some(&vr) = rest.first() else { break };
            let slot = self.slot(vr).map_err(|e| (i, e))?;
            let copied = held(self, slot).map_or(0, |(values, order)| copy_held_run(rest, order, values, dst));
            if copied > 0 {
                i += copied;
                continue;
            }
            if let Some(o) = dst.first_mut() {
                *o = value(self, vr, slot).map_err(|e| (i, e))?;
            }
            i += 1;
        }
        Ok(())
    }

    /// The true link midpoints at the communication point (computed on the first read).
    fn truth<'a>(held: &'a mut Option<Vec<[f64; 3]>>, cell: &Cell) -> &'a [[f64; 3]] {
        held.get_or_insert_with(|| cell.link_midpoints())
    }

    /// The link coordinates (camera or truth) from the one of `slot` on, and their value references.
    fn held_coordinates(&mut self, slot: Slot) -> Option<(&[f64], &[u32])> {
        let t = &*self.table;
        let (values, vrs, first) = match slot {
            Slot::LinkCoord(k, c) => (self.camera.frame(&self.cell).midpoints.as_flattened(), &t.camera, 3 * k + c),
            Slot::TruthCoord(k, c) => {
                (Self::truth(&mut self.outputs.truth, &self.cell).as_flattened(), &t.truth, 3 * k + c)
            }
            _ => return None,
        };
        Some((values.get(first..)?, vrs.coordinates.get(first..)?))
    }

    /// The link intact flags (camera or truth) from the one of `slot` on, and their value references.
    fn held_flags(&mut self, slot: Slot) -> Option<(&[bool], &[u32])> {
        let t = &*self.table;
        let (values, vrs, k) = match slot {
            Slot::LinkIntact(k) => (&self.camera.frame(&self.cell).intact, &t.camera, k),
            Slot::TruthIntact(k) => (&self.cell.state().meat.intact, &t.truth, k),
            _ => return None,
        };
        Some((values.get(k..)?, vrs.intact.get(k..)?))
    }

    /// The value of one Real (the cell is built).
    fn real(&mut self, vr: u32, slot: Slot) -> Result<f64, String> {
        let s: &CellState = self.cell.state();
        Ok(match slot {
            Slot::CutterQ0(i) => self.params.cutter_q0[i],
            Slot::PullerQ0(i) => self.params.puller_q0[i],
            // The value in force: for a parameter the meat sets, the meat's unless set (crate::params).
            Slot::Param(i) => (REAL_PARAMS[i].get)(self.cell.params()),
            Slot::VisionParam(i) => (VISION_PARAMS[i].get)(&self.vision),
            Slot::CutterTau(i) => self.cell.cutter_tau[i],
            Slot::PullerTau(i) => self.cell.puller_tau[i],
            Slot::CutterQ(i) => s.cutter.q[i],
            Slot::CutterQd(i) => s.cutter.qd[i],
            Slot::PullerQ(i) => s.puller.q[i],
            Slot::PullerQd(i) => s.puller.qd[i],
            Slot::Wrench(i) => self.cell.sensor_wrench()[i],
            Slot::Knife(i) => self.cell.knife()[i],
            Slot::LinkCoord(k, c) => self.camera.frame(&self.cell).midpoints.get(k).map_or(f64::NAN, |p| p[c]),
            Slot::TruthCoord(k, c) => {
                Self::truth(&mut self.outputs.truth, &self.cell).get(k).map_or(f64::NAN, |p| p[c])
            }
            Slot::Opening => *self.outputs.opening.get_or_insert_with(|| self.cell.opening()),
            Slot::Energy => *self.outputs.energy.get_or_insert_with(|| self.cell.meat_energy()),
            Slot::ModalQ(b, i) => self.modal_coordinate(b, i),
            _ => return Err(format!("{vr} is not a Real")),
        })
    }

    /// Modal coordinate `i` of muscle A or B (`b`) in the stacked `q = [q_A; q_B]`; NaN past the meat's count.
    fn modal_coordinate(&self, b: bool, i: usize) -> f64 {
        let n_a = self.cell.meat().n_a;
        let (count, at) = if b { (self.cell.meat().n_b, n_a + i) } else { (n_a, i) };
        (i < count).then(|| self.cell.state().meat.q.get(at).copied()).flatten().unwrap_or(f64::NAN)
    }

    /// The value of one Boolean (the cell is built).
    fn boolean(&mut self, vr: u32, slot: Slot) -> Result<bool, String> {
        match slot {
            Slot::LinkIntact(k) => Ok(self.camera.frame(&self.cell).intact.get(k).copied().unwrap_or(false)),
            Slot::TruthIntact(k) => Ok(self.cell.state().meat.intact.get(k).copied().unwrap_or(false)),
            _ => Err(format!("{vr} is not a Boolean")),
        }
    }

    fn stale(&mut self) {
        self.outputs = Outputs::default();
    }

    /// Reads the modal file `meat_file` names if it is not the one read, once per name.
    fn read_meat(&mut self) -> Result<(), String> {
        if self.loaded == self.meat_file {
            return Ok(());
        }
        if let Some((file, e)) = &self.unreadable {
            if *file == self.meat_file {
                return Err(e.clone());
            }
        }
        match load_meat(&self.resources, &self.meat_file) {
            Ok(data) => {
                self.data = data;
                self.loaded.clone_from(&self.meat_file);
                Ok(())
            }
            Err(e) => {
                self.unreadable = Some((self.meat_file.clone(), e.clone()));
                Err(e)
            }
        }
    }

    /// Rebuilds the cell from the parameters (before initialization, or on a restore with other parameters),
    /// with the meat `meat_file` names if it can be read. What initialization refuses ([`Self::initialize`]:
    /// an unreadable meat, a latency that is not a multiple of the period) does not fail a getter before it:
    /// the last meat read stands in, and the latency is rounded.
    fn rebuild(&mut self) -> Result<(), String> {
        let _ = self.read_meat();
        let (tc, tp) = (self.cell.cutter_tau, self.cell.puller_tau);
        self.cell = Cell::new(self.data.clone(), with_meat_defaults(&self.params, &self.data.params))?;
        self.cell.cutter_tau = tc;
        self.cell.puller_tau = tp;
        self.needs_rebuild = false;
        self.camera = Camera::new(self.params.camera_period, self.start_time, &self.vision, &self.cell);
        self.stale();
        Ok(())
    }

    /// The parameters are final (docs/design.md §4.2): reads the meat, checks the camera, builds the cell.
    fn initialize(&mut self) -> Result<(), String> {
        self.read_meat()?;
        camera::check(self.params.camera_period, &self.vision)?;
        self.rebuild()
    }

    fn ensure_built(&mut self) -> Result<(), String> {
        if self.needs_rebuild {
            self.rebuild()?;
        }
        Ok(())
    }
}

impl FmuModel for PlantFmu {
    type State = Snapshot;

    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "plant",
            model_name: "plant",
            description: "Plant of the meat-cutting cell (Long, Khalil & Martinet, ICAR 2013): two KUKA LWR4+ driven by joint torques, a modal two-muscle meat with 130 aponeurosis links, grasp spring, force sensor, knife cutting, vision primitives",
            author: "meat-cutting-cell developers",
            version: env!("CARGO_PKG_VERSION"),
            needs_resources: true,
            default_experiment: Some(DefaultExperiment { start_time: Some(0.0), stop_time: Some(1.0), tolerance: None, step_size: Some(1e-3) }),
        }
    }

    fn variables() -> Vec<ScalarVariable> {
        table().variables.clone()
    }

    fn instantiate(ctx: &Context) -> Result<Self, String> {
        let resources = ctx.require_resources()?.to_owned();
        let data = load_shipped(&resources)?;
        let params = CellParams::default();
        let cell = Cell::new(data.clone(), params.clone())?;
        let vision = Vision::default();
        let camera = Camera::new(params.camera_period, 0.0, &vision, &cell);
        Ok(Self {
            table: table(),
            resources,
            meat_file: String::new(),
            loaded: String::new(),
            unreadable: None,
            data,
            params,
            vision,
            cell,
            needs_rebuild: false,
            outputs: Outputs::default(),
            start_time: 0.0,
            camera,
        })
    }

    fn setup_experiment(&mut self, start_time: f64, _stop_time: Option<f64>, _tolerance: Option<f64>) {
        self.start_time = start_time;
        self.needs_rebuild = true;
    }

    fn exit_initialization_mode(&mut self, _log: &Log) -> Result<(), ModelError> {
        // The cell starts at rest at q₀ with every link intact.
        self.initialize().map_err(ModelError::error)
    }

    fn check_step(&self, h: f64) -> Result<(), String> {
        self.cell.internal_steps(h).map(|_| ()).map_err(|e| e.message)
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &Log) -> Result<(), ModelError> {
        self.stale();
        self.cell.advance(h).map_err(|e| ModelError::error(e.message))?;
        self.camera.after_step(t + h, &self.cell);
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        self.ensure_built()?;
        self.real(vr, self.slot(vr)?)
    }

    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), (usize, String)> {
        self.batch(vrs, out, Self::real, Self::held_coordinates)
    }

    fn get_booleans(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), (usize, String)> {
        self.batch(vrs, out, Self::boolean, Self::held_flags)
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let slot = self.slot(vr)?;
        if !value.is_finite() {
            let name = self.table.variables.get(vr as usize).map_or("?", |v| v.name.as_str());
            return Err(format!("{name} must be finite, got {value}"));
        }
        match slot {
            Slot::CutterQ0(i) => self.params.cutter_q0[i] = value,
            Slot::PullerQ0(i) => self.params.puller_q0[i] = value,
            Slot::Param(i) => (REAL_PARAMS[i].set)(&mut self.params, value),
            Slot::VisionParam(i) => (VISION_PARAMS[i].set)(&mut self.vision, value),
            Slot::CutterTau(i) => {
                self.cell.cutter_tau[i] = value;
                return Ok(());
            }
            Slot::PullerTau(i) => {
                self.cell.puller_tau[i] = value;
                return Ok(());
            }
            _ => return Err(format!("{vr} is not a settable Real")),
        }
        // A parameter changed (before initialization): the initial outputs will follow it.
        self.needs_rebuild = true;
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        self.ensure_built()?;
        match self.slot(vr)? {
            Slot::CutTest => Ok(match self.params.cut_test {
                CutMode::Swept => 0,
                CutMode::Instantaneous => 1,
            }),
            Slot::CameraSeed => Ok(self.vision.seed),
            Slot::LinksIntact => Ok(self.cell.links_intact() as i32),
            _ => Err(format!("{vr} is not an Integer")),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        match self.slot(vr)? {
            Slot::CutTest => {
                self.params.cut_test = match value {
                    0 => CutMode::Swept,
                    1 => CutMode::Instantaneous,
                    v => return Err(format!("cut_test = {v}: 0 (swept) or 1 (instantaneous)")),
                };
                self.needs_rebuild = true;
                Ok(())
            }
            Slot::CameraSeed => {
                self.vision.seed = value;
                self.needs_rebuild = true;
                Ok(())
            }
            _ => Err(format!("{vr} is not a settable Integer")),
        }
    }

    fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
        self.ensure_built()?;
        self.boolean(vr, self.slot(vr)?)
    }

    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        match self.slot(vr)? {
            Slot::MeatFile => Ok(self.meat_file.clone()),
            _ => Err(format!("{vr} is not a String")),
        }
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        match self.slot(vr)? {
            Slot::MeatFile => {
                value.clone_into(&mut self.meat_file);
                self.needs_rebuild = true;
                Ok(())
            }
            _ => Err(format!("{vr} is not a settable String")),
        }
    }

    fn save_state(&self) -> Snapshot {
        Snapshot {
            params: self.params.clone(),
            meat_file: self.meat_file.clone(),
            vision: self.vision.clone(),
            cutter_tau: self.cell.cutter_tau,
            puller_tau: self.cell.puller_tau,
            state: self.cell.state().clone(),
            camera: self.camera.clone(),
            link_operators: self.cell.link_operators(),
        }
    }

    fn restore_state(&mut self, snap: &Snapshot) {
        if snap.params != self.params
            || snap.meat_file != self.meat_file
            || snap.vision != self.vision
            || self.needs_rebuild
        {
            self.params = snap.params.clone();
            self.meat_file.clone_from(&snap.meat_file);
            self.vision = snap.vision.clone();
            // The parameters and the meat file were valid when the snapshot was taken (a failure keeps the
            // old cell, and the state sizes check below refuses another meat's state).
            let _ = self.rebuild();
        }
        // The sizes are those of this model's modal file (the exporter checked the snapshot's GUID); a
        // snapshot with others is corrupt, and its state is not taken.
        let (now, saved) = (&self.cell.state().meat, &snap.state.meat);
        if (saved.q.len(), saved.v.len(), saved.intact.len()) == (now.q.len(), now.v.len(), now.intact.len()) {
            self.cell.set_state(&snap.state);
        }
        // Of this model unless corrupt; if refused, the next step rebuilds them from the restored flags:
        // the same physics to round-off.
        let _ = self.cell.restore_link_operators(&snap.link_operators);
        self.cell.cutter_tau = snap.cutter_tau;
        self.cell.puller_tau = snap.puller_tau;
        self.camera = snap.camera.clone();
        self.camera.restored();
        self.stale();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2::model_description::BaseType;

    /// A plant at rest, then stepped (torques zero: the arms fall, the meat moves) so that the held frame
    /// differs from the initial one; `period` is the camera's.
    fn moved_plant(period: f64) -> PlantFmu {
        // One generation of the modal file for the tests of this binary (they run in parallel).
        static DIR: std::sync::Mutex<Option<std::path::PathBuf>> = std::sync::Mutex::new(None);
        let dir = DIR
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .get_or_insert_with(|| xtask::plant_resources().expect("the modal file can be generated"))
            .clone();
        let ctx = Context { instance_name: "test".to_owned(), resource_dir: Some(dir), visible: false };
        let mut p = PlantFmu::instantiate(&ctx).expect("the plant instantiates");
        p.params.camera_period = period;
        p.setup_experiment(0.0, None, None);
        p.rebuild().expect("valid parameters");
        let h = 1e-3;
        let logger = fmi2::export::logger::Logger::new(None, std::ptr::null_mut(), "test", false);
        for n in 0..25 {
            p.do_step(n as f64 * h, h, &Log::new(&logger)).expect("a step");
        }
        p
    }

    fn vrs_of(ty: BaseType) -> Vec<u32> {
        table().variables.iter().filter(|v| v.kind.base_type() == ty).map(|v| v.value_reference).collect()
    }

    fn vr(name: &str) -> u32 {
        table().variables.iter().find(|v| v.name == name).map(|v| v.value_reference).expect("a variable")
    }

    #[test]
    fn held_value_references_are_those_of_the_table() {
        let t = table();
        for k in 0..LINKS {
            for (c, axis) in ["x", "y", "z"].iter().enumerate() {
                assert_eq!(t.camera.coordinates[3 * k + c], vr(&format!("link[{}].{axis}", k + 1)));
                assert_eq!(t.truth.coordinates[3 * k + c], vr(&format!("truth.link[{}].{axis}", k + 1)));
            }
            assert_eq!(t.camera.intact[k], vr(&format!("link[{}].intact", k + 1)));
            assert_eq!(t.truth.intact[k], vr(&format!("truth.link[{}].intact", k + 1)));
        }
        let held = [1.0, 2.0, 3.0, 4.0];
        let mut out = [0.0; 4];
        assert_eq!(copy_held_run(&[7, 8, 5, 10], &[7, 8, 9, 10], &held, &mut out), 2);
        assert_eq!(out, [1.0, 2.0, 0.0, 0.0]);
        assert_eq!(copy_held_run(&[7, 8, 9, 10, 11], &[7, 8, 9, 10], &held, &mut out), 4);
        assert_eq!(copy_held_run(&[8], &[7, 8], &held, &mut out), 0);
    }

    /// The batch getters (runs served from the held frame or the truth) give exactly the values of one get
    /// per reference, for the whole table, for runs that start and end inside a link or at its boundaries,
    /// for references out of order and repeated, and with per-point frames (period 0).
    #[test]
    fn batch_gets_equal_one_get_per_reference() {
        for (period, set) in [(0.01, ""), (0.0, ""), (0.01, "truth.")] {
            let mut p = moved_plant(period);
            let reals = vrs_of(BaseType::Real);
            let v = |name: &str| vr(&format!("{set}{name}"));
            let (x1, z1, y2, x130, z130) =
                (v("link[1].x"), v("link[1].z"), v("link[2].y"), v("link[130].x"), v("link[130].z"));
            let coords: Vec<u32> = (0..LINKS as u32).flat_map(|k| [0, 1, 2].map(|c| x1 + 4 * k + c)).collect();
            let lists: Vec<Vec<u32>> = vec![
                reals.clone(),
                coords.clone(),
                coords[1..].to_vec(),
                coords[2..7].to_vec(),
                coords[..coords.len() - 1].to_vec(),
                vec![z1, y2, x130, z130, x1],
                vec![y2, y2, x1 + 1, x1 + 2],
                coords.iter().rev().copied().collect(),
                [
                    vec![vr("cutter.q[1]"), vr("puller.wrench[6]")],
                    coords[..5].to_vec(),
                    vec![vr("knife.y"), vr("meat.energy")],
                ]
                .concat(),
            ];
            for list in &lists {
                let mut batch = vec![f64::NAN; list.len()];
                p.get_reals(list, &mut batch).expect("valid references");
                let single: Vec<f64> = list.iter().map(|&v| p.get_real(v).expect("a Real")).collect();
                assert_eq!(
                    batch.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    single.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    "{list:?}"
                );
            }
            let frame =
                if set.is_empty() { p.camera.frame(&p.cell).midpoints.clone() } else { p.cell.link_midpoints() };
            let mut all = vec![0.0; coords.len()];
            p.get_reals(&coords, &mut all).expect("valid");
            assert_eq!(all, frame.as_flattened(), "every coordinate of the held frame or the truth, in order");
            assert!(frame.iter().any(|m| m[1] != 0.0));

            let intact: Vec<u32> = (0..LINKS as u32).map(|k| x1 + 3 + 4 * k).collect();
            for list in [
                intact.clone(),
                intact[1..].to_vec(),
                intact[..3].to_vec(),
                vec![intact[5], intact[4], intact[6]],
                vrs_of(BaseType::Boolean),
            ] {
                let mut batch = vec![false; list.len()];
                p.get_booleans(&list, &mut batch).expect("valid references");
                let single: Vec<bool> = list.iter().map(|&v| p.get_boolean(v).expect("a Boolean")).collect();
                assert_eq!(batch, single, "{list:?}");
            }
        }
    }

    /// The ground truth is the cell at the communication point: between the camera's frames it differs from
    /// the held frame; at a frame time, and with per-point frames (period 0), the two are the same bits.
    #[test]
    fn the_truth_is_the_cell_now_and_the_camera_holds_its_frame() {
        let coords = |p: &mut PlantFmu, set: &str| -> Vec<u64> {
            let list: Vec<u32> =
                (0..LINKS).flat_map(|k| names::AXES.map(|a| vr(&format!("{set}link[{}].{a}", k + 1)))).collect();
            let mut out = vec![0.0; list.len()];
            p.get_reals(&list, &mut out).expect("valid references");
            out.iter().map(|x| x.to_bits()).collect()
        };
        // 25 steps of 1 ms: frames at 0, 10, 20 ms with a 10 ms camera; the held one is 5 ms old.
        let mut p = moved_plant(0.01);
        assert_ne!(coords(&mut p, ""), coords(&mut p, "truth."));
        let mut p = moved_plant(0.025);
        assert_eq!(coords(&mut p, ""), coords(&mut p, "truth."));
        let mut p = moved_plant(0.0);
        assert_eq!(coords(&mut p, ""), coords(&mut p, "truth."));
    }

    /// A reference that breaks a run is reported at its index with the message of one get, and the
    /// values before it are written.
    #[test]
    fn a_bad_reference_inside_a_run_is_reported_at_its_index() {
        let mut p = moved_plant(0.01);
        let x1 = vr("link[1].x");
        for (bad, message) in [
            (x1 + 3, format!("{} is not a Real", x1 + 3)),
            (100_000, "no variable with value reference 100000".to_owned()),
        ] {
            let list = [x1, x1 + 1, x1 + 2, bad, x1 + 4];
            let mut out = [f64::NAN; 5];
            assert_eq!(p.get_reals(&list, &mut out), Err((3, message)));
            let single: Vec<f64> = list[..3].iter().map(|&v| p.get_real(v).expect("a Real")).collect();
            assert_eq!(&out[..3], &single[..]);
            assert!(out[3].is_nan() && out[4].is_nan(), "nothing written from the bad reference on");
        }
        let list = [x1 + 3, x1 + 7, x1 + 4, x1 + 11];
        let mut out = [true; 4];
        assert_eq!(p.get_booleans(&list, &mut out), Err((2, format!("{} is not a Boolean", x1 + 4))));
    }

    /// `cut_test` declares the two values it takes, so that a host knows them and the exporter refuses others.
    #[test]
    fn cut_test_declares_its_range() {
        let t = table();
        let v = t.variables.iter().find(|v| v.name == "cut_test").expect("cut_test");
        assert_eq!(
            v.kind,
            fmi2::model_description::VariableKind::Integer { start: Some(0), min: Some(0), max: Some(1) }
        );
    }
}
