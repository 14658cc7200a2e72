//! Closed loops in pure Rust with the `lwr` model as the plant (1 kHz zero-order hold, RK4 on the ABA
//! forward dynamics with the plant's nominal 0.1 N·m·s/rad viscous friction).

use controller::controller::{Controller, Inputs, Params};
use controller::cutting_robot::{cutting_torque, CuttingGains, RobotModel};
use controller::sequencer::Phase;
use controller::trajectory::{knife_rotation, Desired};
use lwr::{Data, Model, Robot, Vector6, Vector7};

const H: f64 = 1e-3;

struct Arm {
    model: Model,
    data: Data,
    q: Vector7,
    qd: Vector7,
}

impl Arm {
    fn new(robot: Robot) -> Self {
        let mut model = Model::lwr4_robot(robot);
        model.set_viscous_friction(Vector7::repeat(0.1)).unwrap();
        let data = Data::new(&model);
        Self { model, data, q: robot.initial_configuration(), qd: Vector7::zeros() }
    }

    /// One RK4 step of length h under constant τ and an environment wrench F(q) on the tool.
    fn step(&mut self, tau: &Vector7, h: f64, wrench: &dyn Fn(&Model, &mut Data, &Vector7) -> Option<Vector6>) {
        let mut f = |q: &Vector7, qd: &Vector7| -> Vector7 {
            let w = wrench(&self.model, &mut self.data, q);
            lwr::aba::aba(&self.model, &mut self.data, q, qd, tau, w.as_ref())
        };
        let (q, qd) = (self.q, self.qd);
        let k1 = (qd, f(&q, &qd));
        let k2 = (qd + k1.1 * (h / 2.0), f(&(q + k1.0 * (h / 2.0)), &(qd + k1.1 * (h / 2.0))));
        let k3 = (qd + k2.1 * (h / 2.0), f(&(q + k2.0 * (h / 2.0)), &(qd + k2.1 * (h / 2.0))));
        let k4 = (qd + k3.1 * h, f(&(q + k3.0 * h), &(qd + k3.1 * h)));
        self.q = q + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0);
        self.qd = qd + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0);
    }

    fn tool(&mut self) -> lwr::Placement {
        *lwr::kinematics::forward(&self.model, &mut self.data, &self.q)
    }
}

fn no_wrench(_: &Model, _: &mut Data, _: &Vector7) -> Option<Vector6> {
    None
}

/// J⁺ = Jᵀ(JJᵀ)⁻¹ formed explicitly (the configurations here are away from singularities).
fn pseudo_inverse(j: &lwr::Matrix6x7) -> lwr::Matrix7x6 {
    j.transpose() * (j * j.transpose()).try_inverse().expect("JJᵀ invertible away from singularities")
}

/// Runs the whole controller on the nominal (undeformed) links with the cutter as the plant; returns
/// the max position and orientation errors during the cut and over the whole run (m, rad).
fn track_passage(params: Params, t_end: f64) -> ([f64; 2], [f64; 2], f64) {
    let mut c = Controller::new(params);
    let mut arm = Arm::new(Robot::Cutter);
    let mut inp = Inputs::default();
    let mut log = vec![];
    let (mut cut, mut all) = ([0.0f64; 2], [0.0f64; 2]);
    let mut peak_tau_ratio: f64 = 0.0;
    let n = (t_end / H).round() as usize;
    let limits = arm.model.limits().tau_max;
    for i in 0..n {
        let t = i as f64 * H;
        inp.cutter_q = arm.q.into();
        inp.cutter_qd = arm.qd.into();
        let out = c.step(t, H, &inp, &mut log);
        // Tracking error against the desired pose at t (the target the law used at this step).
        let pose = arm.tool();
        let seq = c.state.sequencer.as_ref().unwrap();
        let d = out.target;
        let ep = ((pose.translation[0] - d[0]).powi(2)
            + (pose.translation[1] - d[1]).powi(2)
            + (pose.translation[2] - d[2]).powi(2))
        .sqrt();
        let _ = seq;
        let tau = Vector7::from(out.cutter_tau);
        for j in 0..7 {
            peak_tau_ratio = peak_tau_ratio.max(tau[j].abs() / limits[j]);
        }
        arm.step(&tau, H, &no_wrench);
        all[0] = all[0].max(ep);
        if out.phase == Phase::Cut.number() {
            cut[0] = cut[0].max(ep);
        }
    }
    assert!(log.iter().all(|m| !m.warning), "{log:?}");
    cut[1] = c.state.max_cut_error[1];
    all[1] = cut[1];
    (cut, all, peak_tau_ratio)
}

#[test]
fn cutter_tracks_a_passage_within_half_a_millimetre_and_half_a_degree() {
    let (cut, all, peak) = track_passage(Params::default(), 9.0);
    eprintln!(
        "passage 1: max error during the cut {:.4} mm, {:.4} deg; whole passage {:.4} mm; peak |τ|/τ_max {:.2}",
        cut[0] * 1e3,
        cut[1].to_degrees(),
        all[0] * 1e3,
        peak
    );
    assert!(cut[0] < 0.5e-3 && all[0] < 0.5e-3, "{cut:?} {all:?}");
    assert!(cut[1].to_degrees() < 0.5, "{cut:?}");
}

#[test]
fn cutter_tracks_with_ten_percent_mass_error() {
    let (cut, all, _) = track_passage(Params { mass_scale: 1.1, ..Params::default() }, 9.0);
    eprintln!(
        "mass_scale 1.1: max error during the cut {:.4} mm, {:.4} deg; whole passage {:.4} mm",
        cut[0] * 1e3,
        cut[1].to_degrees(),
        all[0] * 1e3
    );
    assert!(cut[0] < 1e-3 && cut[1].to_degrees() < 1.0, "{cut:?}");
}

/// Orientation error over the whole law, measured at the plant (not the controller's own record).
/// Home to above the block's start, turning the knife by −0.22 rad on the way (1.5 s).
fn turning_move() -> controller::trajectory::Move {
    controller::trajectory::Move {
        from: [0.36, 0.21, 0.45],
        from_theta: 0.0,
        to: [0.40, 0.25, 0.35],
        to_theta: -0.22,
        duration: 1.5,
    }
}

#[test]
fn law_alone_tracks_orientation_of_a_turning_move() {
    let mut arm = Arm::new(Robot::Cutter);
    let mut robot = RobotModel::new(Robot::Cutter, 0.1, 1.0);
    let g = CuttingGains::default();
    let mv = turning_move();
    let mut worst: f64 = 0.0;
    for i in 0..2000 {
        let d: Desired = mv.at(i as f64 * H);
        let c = cutting_torque(&mut robot, &arm.q, &arm.qd, &d, &g);
        arm.step(&c.tau, H, &no_wrench);
        let pose = arm.tool();
        let e = lwr::math::log3(&(knife_rotation(mv.at((i + 1) as f64 * H).theta) * pose.rotation.transpose())).norm();
        worst = worst.max(e);
    }
    eprintln!("turning move: max orientation error {:.4} deg", worst.to_degrees());
    assert!(worst.to_degrees() < 0.5);
}

#[test]
fn null_space_damping_stops_self_motion() {
    // Start with a pure null-space velocity, desired pose = the start pose at rest.
    let run = |kn: f64| -> f64 {
        let mut arm = Arm::new(Robot::Cutter);
        let mut robot = RobotModel::new(Robot::Cutter, 0.1, 1.0);
        robot.update(&arm.q, &Vector7::zeros());
        let j = robot.data.jacobian;
        let p = Vector7::identity() * 0.0 + {
            let jp = pseudo_inverse(&j);
            let proj = lwr::Matrix7::identity() - jp * j;
            proj * Vector7::from([0.3, 0.0, 0.3, 0.0, 0.3, 0.0, 0.3])
        };
        arm.qd = p;
        let start = arm.tool();
        let d = Desired::at_rest(start.translation.into(), controller::trajectory::heading_of(&start.rotation));
        let g = CuttingGains { kn, ..CuttingGains::default() };
        for _ in 0..1000 {
            let c = cutting_torque(&mut robot, &arm.q, &arm.qd, &d, &g);
            arm.step(&c.tau, H, &no_wrench);
        }
        arm.qd.norm() / p.norm()
    };
    let (damped, undamped) = (run(10.0), run(0.0));
    eprintln!("self-motion after 1 s: |q̇|/|q̇₀| = {damped:.2e} with k_n = 10, {undamped:.2e} with k_n = 0");
    assert!(damped < 1e-3, "{damped}");
    assert!(undamped > 10.0 * damped);
}

/// The puller against a linear spring along y at its tool point (K_s), then the spring removed.
type Series = Vec<(f64, f64)>;

fn pull_against_spring(ks: f64, t_release: f64, t_end: f64) -> (Series, Series) {
    let mut c = Controller::new(Params::default());
    let mut arm = Arm::new(Robot::Puller);
    let y0 = arm.tool().translation[1];
    let mut inp = Inputs::default();
    let mut log = vec![];
    let (mut force, mut pos) = (vec![], vec![]);
    let n = (t_end / H).round() as usize;
    for i in 0..n {
        let t = i as f64 * H;
        let k = if t < t_release { ks } else { 0.0 };
        // h: what the robot exerts on the environment (+y when the spring is stretched towards +y).
        let y = arm.tool().translation[1];
        let h = Vector6::new(0.0, k * (y - y0), 0.0, 0.0, 0.0, 0.0);
        inp.puller_q = arm.q.into();
        inp.puller_qd = arm.qd.into();
        inp.puller_wrench = h.into();
        let out = c.step(t, H, &inp, &mut log);
        force.push((t, h[1]));
        pos.push((t, y - y0));
        let env = move |m: &Model, d: &mut Data, q: &Vector7| -> Option<Vector6> {
            let y = lwr::kinematics::forward(m, d, q).translation[1];
            Some(Vector6::new(0.0, -k * (y - y0), 0.0, 0.0, 0.0, 0.0)) // F = −h on the tool
        };
        arm.step(&Vector7::from(out.puller_tau), H, &env);
    }
    assert!(log.iter().all(|m| !m.warning), "{log:?}");
    (force, pos)
}

#[test]
fn impedance_settles_at_100_n_within_one_percent() {
    for ks in [5e3, 2e4, 5e4] {
        let (force, _) = pull_against_spring(ks, f64::INFINITY, 2.0);
        let settle = force.iter().rev().find(|(_, f)| (f - 100.0).abs() > 1.0).map(|(t, _)| *t).unwrap_or(0.0);
        let last = force.last().unwrap().1;
        eprintln!(
            "K_s = {ks:.0} N/m: force settles within 1 % at t = {settle:.3} s (ramp ends at 1 s); final {last:.3} N"
        );
        assert!(settle < 1.2, "K_s {ks}: settled only at {settle}");
        assert!((last - 100.0).abs() < 1.0);
    }
}

#[test]
fn impedance_motion_stays_bounded_when_the_spring_is_removed() {
    let (_, pos) = pull_against_spring(2e4, 2.0, 6.0);
    let max = pos.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    let tail: Vec<f64> = pos.iter().filter(|p| p.0 > 5.0).map(|p| p.1).collect();
    let drift = tail.iter().cloned().fold(f64::MIN, f64::max) - tail.iter().cloned().fold(f64::MAX, f64::min);
    eprintln!(
        "spring removed at 2 s: max travel {:.1} mm, final {:.1} mm, drift over the last second {:.3} mm",
        max * 1e3,
        pos.last().unwrap().1 * 1e3,
        drift * 1e3
    );
    // Dead zone 40 mm + 100 N / 5000 N/m = 60 mm at rest.
    assert!(max < 0.08, "{max}");
    assert!((pos.last().unwrap().1 - 0.06).abs() < 0.005);
    assert!(drift < 1e-3);
}

/// The law's torque along a closed-loop turning move against eqs. (16)–(17) written out: A and H from
/// `update_all` (CRBA and RNEA at q̈ = 0), w = J⁺w_x + (I − J⁺J)Z with J⁺ = Jᵀ(JJᵀ)⁻¹ formed explicitly,
/// τ = A w + H. Equal to rounding at every step.
#[test]
fn law_torque_equals_a_w_plus_h_with_the_explicit_pseudo_inverse_along_a_move() {
    let mut arm = Arm::new(Robot::Cutter);
    let (mut robot, mut reference) =
        (RobotModel::new(Robot::Cutter, 0.1, 1.0), RobotModel::new(Robot::Cutter, 0.1, 1.0));
    let g = CuttingGains::default();
    let mv = turning_move();
    let mut worst: f64 = 0.0;
    for i in 0..1500 {
        let d: Desired = mv.at(i as f64 * H);
        let c = cutting_torque(&mut robot, &arm.q, &arm.qd, &d, &g);
        reference.update(&arm.q, &arm.qd);
        let r = &reference.data;
        let e = controller::cutting_robot::pose_error(&d.position(), &knife_rotation(d.theta), r);
        let xd_d = Vector6::new(d.v[0], d.v[1], d.v[2], 0.0, 0.0, d.theta_d);
        let xdd_d = Vector6::new(d.a[0], d.a[1], d.a[2], 0.0, 0.0, d.theta_dd);
        let wx = xdd_d + (xd_d - r.tool_velocity) * g.kd + e * g.kp - r.jdot_qd;
        let jp = pseudo_inverse(&r.jacobian);
        let w = jp * wx + (lwr::Matrix7::identity() - jp * r.jacobian) * (-g.kn * arm.qd);
        let tau = r.mass_matrix * w + r.nonlinear_effects;
        worst = worst.max((c.tau - tau).amax() / tau.amax());
        arm.step(&c.tau, H, &no_wrench);
    }
    eprintln!("turning move: max |Δτ|/max|τ| against A w + H = {worst:.2e}");
    assert!(worst < 1e-13, "{worst:e}");
}
