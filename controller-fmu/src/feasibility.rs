//! What the controller can do with the meat it sees (docs/design.md §3.9). The sequence's geometry (the
//! passage depths, the x range of the cut, the approach height) comes from parameters whose defaults are the
//! paper's cell; a meat that differs from it may need other values. At the start of each passage the plan is
//! checked against the cutting robot's reach and against the links the camera sees, so that a meat beyond
//! what the parameters assume is reported (logger and the `plan_feasible` output) rather than cut blindly.

use crate::cutting_robot::RobotModel;
use crate::sequencer::SequenceConfig;
use crate::trajectory::{knife_rotation, Quadratic};
use crate::vision::LinkObservation;
use lwr::ik::{self, IkOptions};
use lwr::{Placement, Vector3, Vector7};

/// Points of the cut checked for reach, evenly spaced in x from its start to its end.
const REACH_SAMPLES: usize = 9;

/// Position error (m) above which a point of the cut counts as out of reach: a tenth of the cut tolerance of
/// the paper's links is far below what the IK reaches where a solution exists.
const REACH_TOLERANCE: f64 = 1e-4;

/// Clearance (m) the approach height must keep above the highest intact link the camera sees.
const SAFE_CLEARANCE: f64 = 0.02;

/// A check the plan of one passage failed.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanProblem {
    /// No joint configuration within the joint limits puts the knife at this point of the cut (m) with its
    /// cutting orientation (eqs. 12–14); `error` is the closest the IK came (m).
    Unreachable { x: f64, error: f64 },
    /// An intact link the camera sees lies outside the cut's x range (m), so the passage cannot cut it.
    LinksOutsideCut { x: f64, from: f64, to: f64 },
    /// The approach, rise and return height (m) is not above the highest intact link seen (m) by the clearance.
    ApproachTooLow { z_safe: f64, z_top: f64 },
    /// No intact link the camera sees lies above the passage depth (m): the passage cuts nothing.
    CutsNoLink { depth: f64 },
}

impl std::fmt::Display for PlanProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlanProblem::Unreachable { x, error } => {
                write!(f, "the cut is out of the cutting robot's reach at x = {x:.3} m (closest {:.1} mm)", error * 1e3)
            }
            PlanProblem::LinksOutsideCut { x, from, to } => write!(
                f,
                "an intact link at x = {x:.3} m lies outside the cut's x range [{from:.3}, {to:.3}] m \
                 (block.x_start, block.x_end, approach_margin)"
            ),
            PlanProblem::ApproachTooLow { z_safe, z_top } => write!(
                f,
                "safe_height {z_safe:.3} m is not {SAFE_CLEARANCE} m above the highest intact link ({z_top:.3} m)"
            ),
            PlanProblem::CutsNoLink { depth } => {
                write!(f, "no intact link the camera sees lies above the passage depth {depth:.3} m")
            }
        }
    }
}

/// The checks of one passage: the cut along `curve` at `depth` (m) from `cfg`'s x range, planned from the
/// cutter at `q`, against the intact `links` the camera sees. Empty when the plan is feasible.
pub fn check_passage(
    robot: &mut RobotModel,
    q: &[f64; 7],
    curve: &Quadratic,
    depth: f64,
    cfg: &SequenceConfig,
    links: &[LinkObservation],
) -> Vec<PlanProblem> {
    let (from, to) = (cfg.x_start - cfg.margin, cfg.x_end + cfg.margin);
    let mut problems: Vec<PlanProblem> = unreachable_point(robot, q, curve, depth, from, to).into_iter().collect();
    let seen: Vec<[f64; 3]> =
        links.iter().filter(|l| l.intact && l.p.iter().all(|c| c.is_finite())).map(|l| l.p).collect();
    if let Some(p) = seen.iter().find(|p| p[0] < from || p[0] > to) {
        problems.push(PlanProblem::LinksOutsideCut { x: p[0], from, to });
    }
    if let Some(z_top) = seen.iter().map(|p| p[2]).reduce(f64::max) {
        if cfg.z_safe < z_top + SAFE_CLEARANCE {
            problems.push(PlanProblem::ApproachTooLow { z_safe: cfg.z_safe, z_top });
        }
        if z_top < depth {
            problems.push(PlanProblem::CutsNoLink { depth });
        }
    }
    problems
}

/// The first point of the cut (x from `from` to `to` on `curve` at height `depth`, knife along the curve's
/// tangent) that the IK cannot reach within the joint limits, each point starting from the last solution.
fn unreachable_point(
    robot: &mut RobotModel,
    q: &[f64; 7],
    curve: &Quadratic,
    depth: f64,
    from: f64,
    to: f64,
) -> Option<PlanProblem> {
    let options = IkOptions {
        max_iterations: 100,
        position_tolerance: REACH_TOLERANCE,
        orientation_tolerance: 1e-3,
        ..IkOptions::default()
    };
    let mut q = Vector7::from(*q);
    for i in 0..REACH_SAMPLES {
        let x = from + (to - from) * i as f64 / (REACH_SAMPLES - 1) as f64;
        let target = Placement {
            rotation: knife_rotation(curve.slope(x).atan()),
            translation: Vector3::new(x, curve.y(x), depth),
        };
        match ik::solve(&robot.model, &mut robot.data, &target, &q, &options) {
            Ok(s) => q = s.q,
            Err(lwr::IkError::NoConvergence { position_error, .. }) if position_error <= REACH_TOLERANCE => {}
            Err(lwr::IkError::NoConvergence { position_error, .. }) => {
                return Some(PlanProblem::Unreachable { x, error: position_error })
            }
            Err(_) => return Some(PlanProblem::Unreachable { x, error: f64::INFINITY }),
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vision::nominal_links;
    use lwr::Robot;

    /// The cutter's model, at its initial configuration, and the default surface's guide at the top layer.
    fn setup() -> (RobotModel, [f64; 7], Quadratic) {
        let robot = RobotModel::new(Robot::Cutter, 0.1, 1.0);
        let q = Robot::Cutter.initial_configuration();
        (robot, [q[0], q[1], q[2], q[3], q[4], q[5], q[6]], Quadratic { a0: 0.42 + 0.0045, a1: -0.8, a2: 0.8 })
    }

    #[test]
    fn the_papers_passages_are_feasible() {
        let (mut robot, q, curve) = setup();
        let cfg = SequenceConfig::default();
        for depth in &cfg.depths {
            let problems = check_passage(&mut robot, &q, &curve, *depth, &cfg, &nominal_links());
            assert!(problems.is_empty(), "depth {depth}: {problems:?}");
        }
    }

    #[test]
    fn a_cut_beyond_the_arm_is_unreachable() {
        let (mut robot, q, curve) = setup();
        let cfg = SequenceConfig { x_start: 1.3, x_end: 1.6, ..SequenceConfig::default() };
        let problems = check_passage(&mut robot, &q, &curve, 0.35, &cfg, &[]);
        assert!(
            matches!(problems.first(), Some(PlanProblem::Unreachable { x, error }) if *x > 1.0 && *error > REACH_TOLERANCE),
            "{problems:?}"
        );
    }

    #[test]
    fn a_meat_the_parameters_do_not_fit_is_reported() {
        let (mut robot, q, curve) = setup();
        let cfg = SequenceConfig::default();
        let shifted: Vec<LinkObservation> =
            nominal_links().into_iter().map(|l| LinkObservation { p: [l.p[0] + 0.1, l.p[1], l.p[2]], ..l }).collect();
        let problems = check_passage(&mut robot, &q, &curve, 0.35, &cfg, &shifted);
        assert!(problems.iter().any(|p| matches!(p, PlanProblem::LinksOutsideCut { .. })), "{problems:?}");
        let taller: Vec<LinkObservation> =
            nominal_links().into_iter().map(|l| LinkObservation { p: [l.p[0], l.p[1], l.p[2] + 0.08], ..l }).collect();
        let problems = check_passage(&mut robot, &q, &curve, 0.35, &cfg, &taller);
        assert!(problems.iter().any(|p| matches!(p, PlanProblem::ApproachTooLow { .. })), "{problems:?}");
        let problems = check_passage(&mut robot, &q, &curve, 0.40, &cfg, &nominal_links());
        assert_eq!(problems, [PlanProblem::CutsNoLink { depth: 0.40 }]);
        // the messages name the parameters to change
        assert!(PlanProblem::LinksOutsideCut { x: 0.7, from: 0.36, to: 0.64 }.to_string().contains("block.x_start"));
    }
}
