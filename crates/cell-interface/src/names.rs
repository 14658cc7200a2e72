//! The names of the FMUs' variables (docs/design.md §4) that more than one crate relies on: the plant's
//! inputs and outputs, the controller's logged outputs, and the parameters the master sets or reads.
//! The master connects an output to the input of the same name, so these strings are the interface a
//! third-party controller implements.
//!
//! Array variables are 1-based in their names (`cutter.tau[1..7]`, `link[1..130].x`), as FMI tools
//! write them; the functions here take the 0-based Rust index and add one.

use std::fmt::Display;

/// The model identifier of the plant FMU, and the master's name for its instance (`plant.knife.x`).
pub const PLANT: &str = "plant";
/// The model identifier of the controller FMU, and the master's name for its instance.
pub const CONTROLLER: &str = "controller";

/// Joints per robot arm (KUKA LWR4+).
pub const JOINTS: usize = 7;

/// The two arms of the cell: the cutting robot at the world origin, the pulling robot at [0, 0.4, 0].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Robot {
    Cutter,
    Puller,
}

impl Robot {
    pub const ALL: [Robot; 2] = [Robot::Cutter, Robot::Puller];

    /// The prefix of the robot's variables.
    pub const fn name(self) -> &'static str {
        match self {
            Robot::Cutter => "cutter",
            Robot::Puller => "puller",
        }
    }
}

/// A per-joint quantity of an arm and its unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Joint {
    /// Joint position `q` (rad), a plant output.
    Q,
    /// Joint velocity `q̇` (rad/s), a plant output.
    Qd,
    /// Joint torque `τ` (N·m), the controller's output and the plant's input.
    Tau,
    /// Initial joint position (rad), a plant parameter.
    Q0,
}

impl Joint {
    const fn field(self) -> &'static str {
        match self {
            Joint::Q => "q",
            Joint::Qd => "qd",
            Joint::Tau => "tau",
            Joint::Q0 => "q0",
        }
    }

    /// The unit of the quantity, as the model descriptions write it.
    pub const fn unit(self) -> &'static str {
        match self {
            Joint::Q | Joint::Q0 => "rad",
            Joint::Qd => "rad/s",
            Joint::Tau => "N.m",
        }
    }
}

/// `cutter.q[i+1]`, `puller.tau[i+1]`, …: quantity `j` of joint `i` (0-based) of `robot`.
pub fn joint(robot: Robot, j: Joint, i: usize) -> String {
    indexed(&format!("{}.{}", robot.name(), j.field()), i + 1)
}

/// The pattern of every joint's quantity `j` of `robot` (`puller.q[*]`), for `--record`.
pub fn every_joint(robot: Robot, j: Joint) -> String {
    indexed(&format!("{}.{}", robot.name(), j.field()), "*")
}

/// The components of the pulling robot's force sensor, in the order of `puller.wrench[1..6]`.
pub const WRENCH_COMPONENTS: [&str; 6] = ["fx", "fy", "fz", "mx", "my", "mz"];

/// `puller.wrench[i+1]`: component `i` (0-based, [`WRENCH_COMPONENTS`]) of the wrench the puller exerts
/// on the meat, world axes, moment about the tool point.
pub fn wrench(i: usize) -> String {
    indexed(WRENCH, i + 1)
}

/// The pattern of every wrench component (`puller.wrench[*]`).
pub fn every_wrench() -> String {
    indexed(WRENCH, "*")
}

/// The unit of wrench component `i` (0-based): N for the forces, N·m for the moments.
pub const fn wrench_unit(i: usize) -> &'static str {
    if i < 3 {
        "N"
    } else {
        "N.m"
    }
}

const WRENCH: &str = "puller.wrench";

/// The Cartesian axes, in the order of the `.x`, `.y`, `.z` variables.
pub const AXES: [&str; 3] = ["x", "y", "z"];

/// `link[k+1].x` … `.z`: coordinate `axis` (0-based, [`AXES`]) of the midpoint of link `k` (0-based,
/// [`crate::grid`] order), m.
pub fn link_coord(k: usize, axis: usize) -> String {
    link(k + 1, AXES.get(axis).copied().unwrap_or("?"))
}

/// `link[k+1].intact`: whether link `k` (0-based) is intact (Boolean).
pub fn link_intact(k: usize) -> String {
    link(k + 1, INTACT)
}

/// The pattern of one field of every link (`link[*].x`, `link[*].intact`): `field` is one of [`AXES`] or
/// `"intact"`.
pub fn every_link(field: &str) -> String {
    link("*", field)
}

/// The field of `link[k].intact`.
pub const INTACT: &str = "intact";

/// The prefix of the plant's ground-truth link outputs: `truth.link[k].x/y/z/intact` are the cell's own
/// midpoints and flags at the communication point, apart from the camera (not held, delayed or noisy),
/// for judging a run (docs/design.md §2.8, §6); a controller reads `link[k].*`.
pub const TRUTH: &str = "truth";

/// `truth.link[k+1].x` … `.z`: the true midpoint of link `k` (0-based), coordinate `axis`, m.
pub fn truth_link_coord(k: usize, axis: usize) -> String {
    format!("{TRUTH}.{}", link_coord(k, axis))
}

/// `truth.link[k+1].intact`: whether link `k` (0-based) is intact now (Boolean).
pub fn truth_link_intact(k: usize) -> String {
    format!("{TRUTH}.{}", link_intact(k))
}

/// The pattern of one field of every true link (`truth.link[*].x`); `field` as for [`every_link`].
pub fn every_truth_link(field: &str) -> String {
    format!("{TRUTH}.{}", every_link(field))
}

fn link(k: impl Display, field: &str) -> String {
    format!("{}.{field}", indexed("link", k))
}

fn indexed(array: &str, i: impl Display) -> String {
    format!("{array}[{i}]")
}

/// The knife tip (the cutter's tool point), world frame (m): `knife.x`, `knife.y`, `knife.z`.
pub const KNIFE: [&str; 3] = ["knife.x", "knife.y", "knife.z"];
/// Number of intact links (Integer).
pub const LINKS_INTACT: &str = "links_intact";
/// Mean layer opening (m).
pub const OPENING: &str = "opening";
/// The meat's mechanical energy (J).
pub const MEAT_ENERGY: &str = "meat.energy";

/// The two muscles of the meat (docs/design.md §2.2): A on the cutter's side, clamped on its outer face; B on
/// the table, held by the puller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Muscle {
    A,
    B,
}

impl Muscle {
    pub const ALL: [Muscle; 2] = [Muscle::A, Muscle::B];

    /// The muscle's letter, as its variables write it.
    pub const fn name(self) -> &'static str {
        match self {
            Muscle::A => "A",
            Muscle::B => "B",
        }
    }
}

/// `meat.A.q[i+1]`: modal coordinate `i` (0-based) of `muscle` (kg^½·m, mass-normalized modes): the
/// deformation a tool rebuilds as rest + Σ shape·q from the modal file (docs/replay.md).
pub fn modal_coordinate(muscle: Muscle, i: usize) -> String {
    indexed(&modal_array(muscle), i + 1)
}

/// The pattern of every modal coordinate of `muscle` (`meat.A.q[*]`).
pub fn every_modal_coordinate(muscle: Muscle) -> String {
    indexed(&modal_array(muscle), "*")
}

fn modal_array(muscle: Muscle) -> String {
    format!("meat.{}.q", muscle.name())
}

/// The meat's modal file in the plant FMU's `resources/` (docs/design.md §2.3; its layout in docs/replay.md).
pub const MODAL_FILE: &str = "meat.modes";

/// The desired knife tip of the controller (m): `target.x`, `target.y`, `target.z`.
pub const TARGET: [&str; 3] = ["target.x", "target.y", "target.z"];
/// Coefficients a0, a1, a2 of the controller's latest guide line y = a2 x² + a1 x + a0 (eq. 7).
pub const GUIDE: [&str; 3] = ["guide.a0", "guide.a1", "guide.a2"];
/// The filtered local update Δy of eqs. (18)–(19) (m).
pub const GUIDE_DY: &str = "guide.dy";
/// The current passage, 1-based (Integer).
pub const PASSAGE: &str = "passage";
/// The current phase, [`crate::Phase::number`] (Integer).
pub const PHASE: &str = "phase";
/// Controller output: false from the first passage whose plan failed a feasibility check, or whose cut went
/// where the camera sees no guide line near the knife (Boolean).
pub const PLAN_FEASIBLE: &str = "plan_feasible";

/// Controller parameter: experiment 2 (online local update, eqs. 18–19) when true.
pub const LOCAL_UPDATE: &str = "local_update";
/// Controller parameter: the number of passages to run.
pub const PASSAGES: &str = "passages";
/// Controller parameters: the durations of a passage's phases (s), in the order approach move,
/// descend, cut, rise, return.
pub const DURATIONS: [&str; 5] =
    ["duration.move", "duration.descend", "duration.cut", "duration.rise", "duration.return"];
/// Controller parameters `depth[1..5]`: the knife-tip height of each passage (m), Table II.
pub const DEPTHS: [&str; 5] = ["depth[1]", "depth[2]", "depth[3]", "depth[4]", "depth[5]"];
/// Plant parameter: the simulated camera's frame period (s).
pub const CAMERA_PERIOD: &str = "camera_period";
/// Plant parameter: σ of the camera's Gaussian noise on each link-midpoint coordinate (m).
pub const CAMERA_NOISE: &str = "camera_noise";
/// Plant Integer parameter: the seed of the camera's noise and dropped frames.
pub const CAMERA_SEED: &str = "camera_seed";
/// Plant parameter: the camera's latency (s), a multiple of its frame period.
pub const CAMERA_LATENCY: &str = "camera_latency";
/// Plant parameter: the probability that a camera frame is dropped (the previous one is held).
pub const CAMERA_DROPOUT: &str = "camera_dropout";
/// Plant String parameter: the meat's modal file, an absolute path or a name under the FMU's `resources/`
/// (empty: the meat the FMU ships).
pub const MEAT_FILE: &str = "meat_file";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_one_based_and_patterns_cover_them() {
        assert_eq!(joint(Robot::Cutter, Joint::Tau, 0), "cutter.tau[1]");
        assert_eq!(joint(Robot::Puller, Joint::Qd, 6), "puller.qd[7]");
        assert_eq!(every_joint(Robot::Puller, Joint::Q), "puller.q[*]");
        assert_eq!(wrench(1), "puller.wrench[2]");
        assert_eq!(link_coord(129, 2), "link[130].z");
        assert_eq!(link_intact(0), "link[1].intact");
        assert_eq!(every_link(INTACT), "link[*].intact");
        assert_eq!(modal_coordinate(Muscle::B, 62), "meat.B.q[63]");
        assert_eq!(every_modal_coordinate(Muscle::A), "meat.A.q[*]");
        assert_eq!(truth_link_coord(129, 1), "truth.link[130].y");
        assert_eq!(truth_link_intact(0), "truth.link[1].intact");
        assert_eq!(every_truth_link("x"), "truth.link[*].x");
        assert_eq!(DEPTHS.len(), crate::passages::PASSAGES);
        for (i, d) in DEPTHS.iter().enumerate() {
            assert_eq!(*d, indexed("depth", i + 1));
        }
    }
}
