//! The replay's scene, from a run's recorded rows and the plant's modal file: per frame (25 per simulated
//! second) both arms' link poses by `lwr`'s forward kinematics (docs/design.md §2.1), the meat's modal
//! coordinates, the links' midpoints and flags, the knife, the controller's target and guide line, the pulling
//! force; and what does not move: the arms' solids, the table, the meat's surface meshes (`surface`).

use super::columns::Columns;
use super::surface::Surface;
use crate::error::Result;
use cell_interface::names::{self, Joint, Muscle, Robot, CONTROLLER, PLANT};
use lwr::{Model, Vector3, Vector7, NJ};
use meat::modal_file::{ModalData, MuscleData};
use nalgebra::{Rotation3, UnitQuaternion};

/// Frames per simulated second (issue 18).
pub const FPS: f64 = 25.0;

/// A rigid placement: translation (m) and unit quaternion `[x, y, z, w]`, world frame (z up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub translation: [f64; 3],
    pub rotation: [f64; 4],
}

/// A box on a body: a unit cube placed by `pose` and scaled by `size` (m), in the body's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solid {
    pub pose: Pose,
    pub size: [f64; 3],
    /// Linear RGB.
    pub color: [f64; 3],
}

/// One arm: its bodies (MDH frames 1..7, each with its solids) and their poses at every frame.
#[derive(Clone, Debug)]
pub struct Arm {
    pub robot: Robot,
    /// The solids of body `b` (frame b + 1), in its frame.
    pub solids: Vec<Vec<Solid>>,
    /// `poses[frame][b]`.
    pub poses: Vec<[Pose; NJ]>,
    /// The tool point at every frame (m).
    pub tool: Vec<[f64; 3]>,
}

/// The replay's whole scene.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Simulated time of each frame (s).
    pub times: Vec<f64>,
    pub arms: [Arm; 2],
    /// Static solids in the world: the table and the arms' pedestals.
    pub fixed: Vec<Solid>,
    /// Muscles A and B.
    pub surfaces: [Surface; 2],
    /// `q[muscle][frame · n_modes + i]`: the recorded modal coordinates (kg^½·m).
    pub q: [Vec<f64>; 2],
    /// Rest midpoint of each link (m).
    pub link_rest: Vec<[f64; 3]>,
    /// `link_midpoints[frame · links + k]` (m).
    pub link_midpoints: Vec<[f64; 3]>,
    /// `intact[frame · links + k]`.
    pub intact: Vec<bool>,
    pub knife: Vec<[f64; 3]>,
    pub target: Vec<[f64; 3]>,
    /// Guide line y = a2 x² + a1 x + a0: `[a0, a1, a2]`.
    pub guide: Vec<[f64; 3]>,
    /// The force the puller exerts on the meat (N, world).
    pub force: Vec<[f64; 3]>,
    pub passage: Vec<i32>,
    pub phase: Vec<i32>,
    pub links_intact: Vec<i32>,
}

impl Scene {
    /// The frames of the recorded rows (read at [`FPS`]) with the modal file's surfaces.
    pub fn build(rows: &Columns, modes: &ModalData) -> Result<Scene> {
        let counts = [modes.a.n_modes(), modes.b.n_modes()];
        let frames = rows.frames();
        let pick = |name: &str| rows.column(name).map(<[f64]>::to_vec);
        let triple = |n: [&str; 3], inst: &str| -> Result<Vec<[f64; 3]>> {
            let c: Vec<Vec<f64>> = n.iter().map(|n| pick(&format!("{inst}.{n}"))).collect::<Result<_>>()?;
            Ok((0..frames).map(|f| [c[0][f], c[1][f], c[2][f]]).collect())
        };
        let ints = |name: String| -> Result<Vec<i32>> { Ok(pick(&name)?.iter().map(|v| *v as i32).collect()) };
        let mut q = [Vec::new(), Vec::new()];
        for (m, (muscle, n)) in Muscle::ALL.into_iter().zip(counts).enumerate() {
            let cols: Vec<Vec<f64>> = (0..n)
                .map(|i| pick(&format!("{PLANT}.{}", names::modal_coordinate(muscle, i))))
                .collect::<Result<_>>()?;
            q[m] = (0..frames).flat_map(|f| cols.iter().map(move |c| c[f])).collect();
        }
        let links = modes.links.len();
        let flags: Vec<Vec<f64>> =
            (0..links).map(|k| pick(&format!("{PLANT}.{}", names::truth_link_intact(k)))).collect::<Result<_>>()?;
        let intact = (0..frames).flat_map(|f| flags.iter().map(move |c| c[f] != 0.0)).collect();
        let wrench = [0, 1, 2].map(names::wrench);
        let wrench = [0, 1, 2].map(|i| wrench[i].as_str());
        let (link_rest, link_midpoints) = midpoints(modes, &q, frames)?;
        Ok(Scene {
            times: pick("time")?,
            arms: [arm(Robot::Cutter, rows)?, arm(Robot::Puller, rows)?],
            fixed: fixed_solids(&modes.a, &modes.b),
            surfaces: [Surface::new(&modes.a), Surface::new(&modes.b)],
            q,
            link_rest,
            link_midpoints,
            intact,
            knife: triple(names::KNIFE, PLANT)?,
            target: triple(names::TARGET, CONTROLLER)?,
            guide: triple(names::GUIDE, CONTROLLER)?,
            force: triple(wrench, PLANT)?,
            passage: ints(format!("{CONTROLLER}.{}", names::PASSAGE))?,
            phase: ints(format!("{CONTROLLER}.{}", names::PHASE))?,
            links_intact: ints(format!("{PLANT}.{}", names::LINKS_INTACT))?,
        })
    }

    pub fn frames(&self) -> usize {
        self.times.len()
    }

    /// The modal coordinates of `muscle` at `frame`.
    pub fn q_at(&self, muscle: usize, frame: usize) -> &[f64] {
        let n = self.surfaces[muscle].n_modes;
        &self.q[muscle][frame * n..(frame + 1) * n]
    }
}

/// Points (m, world).
type Points = Vec<[f64; 3]>;

/// Each link's rest midpoint and its midpoint at every frame, by the plant's own midpoint map.
fn midpoints(modes: &ModalData, q: &[Vec<f64>; 2], frames: usize) -> Result<(Points, Points)> {
    let model = meat::MeatModel::new(modes.clone())
        .map_err(|e| crate::Error::config(format!("the plant's modal file: {e}")))?;
    let mut state = meat::MeatState::new(&model);
    let rest = meat::link_midpoints(&model, &state);
    let (na, nb) = (model.n_a, model.n_b);
    let mut all = Vec::with_capacity(frames * rest.len());
    for f in 0..frames {
        state.q[..na].copy_from_slice(&q[0][f * na..(f + 1) * na]);
        state.q[na..].copy_from_slice(&q[1][f * nb..(f + 1) * nb]);
        all.extend(meat::link_midpoints(&model, &state));
    }
    Ok((rest, all))
}

/// `robot`'s body poses at every frame from its recorded joint angles.
fn arm(robot: Robot, rows: &Columns) -> Result<Arm> {
    let cols: Vec<&[f64]> = (0..NJ)
        .map(|i| rows.column(&format!("{PLANT}.{}", names::joint(robot, Joint::Q, i))))
        .collect::<Result<_>>()?;
    let model = Model::lwr4_robot(match robot {
        Robot::Cutter => lwr::Robot::Cutter,
        Robot::Puller => lwr::Robot::Puller,
    });
    let mut data = lwr::Data::new(&model);
    let (mut poses, mut tool) = (Vec::with_capacity(rows.frames()), Vec::with_capacity(rows.frames()));
    for f in 0..rows.frames() {
        let q = Vector7::from_fn(|i, _| cols.get(i).and_then(|c| c.get(f)).copied().unwrap_or(f64::NAN));
        let t = lwr::kinematics::forward(&model, &mut data, &q).translation;
        poses.push(std::array::from_fn(|b| pose(&data.frames[b + 1].rotation, &data.frames[b + 1].translation)));
        tool.push([t.x, t.y, t.z]);
    }
    Ok(Arm { robot, solids: arm_solids(robot, &model), poses, tool })
}

fn pose(r: &lwr::Matrix3, t: &Vector3) -> Pose {
    let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
    Pose { translation: [t.x, t.y, t.z], rotation: [q.i, q.j, q.k, q.w] }
}

/// The solids of each body, in its frame: a joint cube at its origin and a box to the next frame's origin
/// (constant in this frame under MDH), and to the tool point for body 7 (the knife blade for the cutter).
fn arm_solids(robot: Robot, model: &Model) -> Vec<Vec<Solid>> {
    let mut data = lwr::Data::new(model);
    let tool = lwr::kinematics::forward(model, &mut data, &Vector7::zeros()).translation;
    let orange = [0.8, 0.35, 0.05];
    let grey = [0.6, 0.6, 0.62];
    (0..NJ)
        .map(|b| {
            let f = &data.frames[b + 1];
            let next = if b + 1 < NJ { data.frames[b + 2].translation } else { tool };
            let local = f.rotation.transpose() * (next - f.translation);
            let mut solids = vec![Solid { pose: Pose::IDENTITY, size: [0.09; 3], color: orange }];
            let tool_body = b + 1 == NJ;
            let (width, color) = match (tool_body, robot) {
                (true, Robot::Cutter) => ([0.004, 0.03], grey),
                (true, Robot::Puller) => ([0.05, 0.05], grey),
                _ => ([0.08, 0.08], orange),
            };
            if local.norm() > 1e-3 {
                solids.push(segment(local, width, color));
            }
            solids
        })
        .collect()
}

impl Pose {
    pub const IDENTITY: Pose = Pose { translation: [0.0; 3], rotation: [0.0, 0.0, 0.0, 1.0] };
}

/// A box of cross-section `width` from the origin to `v`.
fn segment(v: Vector3, width: [f64; 2], color: [f64; 3]) -> Solid {
    let q = UnitQuaternion::rotation_between(&Vector3::z(), &v)
        .unwrap_or_else(|| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI));
    let c = v / 2.0;
    Solid {
        pose: Pose { translation: [c.x, c.y, c.z], rotation: [q.i, q.j, q.k, q.w] },
        size: [width[0], width[1], v.norm()],
        color,
    }
}

/// The table under the meat, 8 cm wider than both muscles on each side, its top at the lowest node of
/// muscle B, which rests on it (docs/design.md §2.2); and a pedestal under each arm (flange at z = 0 up to MDH
/// frame 0).
fn fixed_solids(a: &MuscleData, b: &MuscleData) -> Vec<Solid> {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in a.positions.iter().chain(&b.positions) {
        for c in 0..3 {
            lo[c] = lo[c].min(p[c]);
            hi[c] = hi[c].max(p[c]);
        }
    }
    let top = b.positions.iter().map(|p| p[2]).fold(f64::INFINITY, f64::min);
    const MARGIN: f64 = 0.08;
    let table = Solid {
        pose: Pose { translation: [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0, top - 0.01], ..Pose::IDENTITY },
        size: [hi[0] - lo[0] + 2.0 * MARGIN, hi[1] - lo[1] + 2.0 * MARGIN, 0.02],
        color: [0.45, 0.3, 0.18],
    };
    let pedestal = |y: f64| Solid {
        pose: Pose { translation: [0.0, y, 0.155], ..Pose::IDENTITY },
        size: [0.12, 0.12, 0.31],
        color: [0.3, 0.3, 0.32],
    };
    vec![table, pedestal(0.0), pedestal(0.4)]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn muscle(positions: Vec<[f64; 3]>) -> MuscleData {
        MuscleData {
            mass: 1.0,
            omega: vec![],
            kind: vec![],
            modal_mass: vec![],
            zeta: vec![],
            node_ids: (0..positions.len() as u32).collect(),
            positions,
            shapes: vec![],
            quads: vec![],
        }
    }

    #[test]
    fn the_table_lies_under_the_meat_it_is_given() {
        // The default block (docs/design.md §2.2): A over y 0.10..0.237, B over 0.2145..0.34, both from z 0.27.
        let a = muscle(vec![[0.38, 0.10, 0.27], [0.62, 0.237, 0.37]]);
        let b = muscle(vec![[0.38, 0.2145, 0.27], [0.62, 0.34, 0.37]]);
        let t = &fixed_solids(&a, &b)[0];
        let close = |x: [f64; 3], y: [f64; 3]| x.iter().zip(y).all(|(p, q)| (p - q).abs() < 1e-12);
        assert!(close(t.pose.translation, [0.5, 0.22, 0.26]), "{:?}", t.pose.translation);
        assert!(close(t.size, [0.4, 0.4, 0.02]), "{:?}", t.size);
        // A meat 20 % longer and resting 5 cm lower: the table follows it.
        let a = muscle(vec![[0.35, 0.10, 0.22], [0.638, 0.237, 0.34]]);
        let b = muscle(vec![[0.35, 0.2145, 0.22], [0.638, 0.34, 0.34]]);
        let t = &fixed_solids(&a, &b)[0];
        assert!(close(t.pose.translation, [0.494, 0.22, 0.21]), "{:?}", t.pose.translation);
        assert!(close(t.size, [0.448, 0.4, 0.02]), "{:?}", t.size);
    }
}
