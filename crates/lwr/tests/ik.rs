//! Damped-least-squares inverse kinematics.

use crate::common;

use common::Rng;
use lwr::{ik, kinematics, Data, IkError, Model, Placement, Robot, Vector3, Vector7};

#[test]
fn ik_reaches_poses_around_the_initial_configurations() {
    let mut rng = Rng(31);
    for robot in Robot::ALL {
        let model = Model::lwr4_robot(robot);
        let mut data = Data::new(&model);
        let q_init = robot.initial_configuration();
        let home = *kinematics::forward(&model, &mut data, &q_init);
        for _ in 0..20 {
            // Targets within ±5 cm and ±0.2 rad of the home pose (the cutting workspace scale).
            let dp = Vector3::from_fn(|_, _| 0.1 * (rng.next_f64() - 0.5));
            let dr = Vector3::from_fn(|_, _| 0.4 * (rng.next_f64() - 0.5));
            let target = Placement::new(lwr::math::exp3(&dr) * home.rotation, home.translation + dp);
            let sol = ik::solve(&model, &mut data, &target, &q_init, &ik::IkOptions::default())
                .unwrap_or_else(|e| panic!("{robot:?}: {e}"));
            let got = *kinematics::forward(&model, &mut data, &sol.q);
            assert!((got.translation - target.translation).amax() < 1e-9);
            assert!((got.rotation - target.rotation).amax() < 1e-9);
            let l = model.limits();
            assert!((0..7).all(|k| sol.q[k] >= l.q_min[k] && sol.q[k] <= l.q_max[k]));
        }
    }
}

#[test]
fn ik_recovers_the_json_initial_configuration_pose() {
    let p = lwr::Params::lwr4();
    let model = Model::lwr4_cutter();
    let mut data = Data::new(&model);
    let ic = &p.initial_configurations.cutter;
    let r = ic.tool_rotation;
    let target = Placement::new(
        lwr::Matrix3::new(r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]),
        Vector3::from(ic.tool_point),
    );
    let guess = Robot::Cutter.initial_configuration() + Vector7::repeat(0.05);
    let sol = ik::solve(&model, &mut data, &target, &guess, &ik::IkOptions::default()).unwrap();
    assert!(sol.position_error < 1e-10 && sol.orientation_error < 1e-10);
}

#[test]
fn ik_reports_unreachable_targets_as_errors() {
    let model = Model::lwr4_cutter();
    let mut data = Data::new(&model);
    let far = Placement::from_translation(Vector3::new(3.0, 0.0, 0.3));
    let opts = ik::IkOptions { max_iterations: 50, ..Default::default() };
    match ik::solve(&model, &mut data, &far, &Robot::Cutter.initial_configuration(), &opts) {
        Err(IkError::NoConvergence { position_error, .. }) => assert!(position_error > 1.0),
        other => panic!("expected NoConvergence, got {other:?}"),
    }
    let nan = Placement::from_translation(Vector3::new(f64::NAN, 0.0, 0.0));
    assert_eq!(ik::solve(&model, &mut data, &nan, &Vector7::zeros(), &opts), Err(IkError::NotFinite));
}
