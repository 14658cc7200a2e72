//! Controller cost per 1 ms step, split: vision (one camera sample: Delaunay + guide line + fit, done
//! every vision_period = 40 steps), the cutting law (eqs. 15–17), the pulling law (eq. 20), and a whole
//! controller step between camera samples and at one. Finer entries show where each part's time goes:
//! the triangulation alone, the robot model passes (`lwr`: the laws' kinematics pass and their torque
//! as one RNEA; the full `update_all` for comparison), the redundancy resolution, and the inverse arc
//! length of the cut trajectory.
//!
//! Two link sets: the nominal grid (what the plant shows at t = 0: an exactly regular grid, every cell
//! cocircular, which sends the Delaunay predicates to their slow exact path) and a deformed one (a
//! smooth displacement of a few mm, as the meat shows once the puller pulls: the usual case).

use controller::controller::{Controller, Inputs, Params};
use controller::cutting_robot::{cutting_torque, joint_acceleration, CuttingGains, RobotModel};
use controller::pulling_robot::{pulling_torque, PullingGains};
use controller::trajectory::{inverse_arc_length, knife_rotation, CutTrajectory, Quadratic};
use controller::vision::{guide_line, nominal_links, LinkObservation, Surface};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use lwr::{Robot, Vector3, Vector6, Vector7};

/// The nominal grid displaced smoothly by up to ≈ 3 mm in x and ≈ 1 mm in z (the size of the plant's
/// deformation under the 100 N pull), deterministic.
fn deformed_links() -> Vec<LinkObservation> {
    let mut v = nominal_links();
    for l in v.iter_mut() {
        let [x, _, z] = l.p;
        l.p[0] += 0.02 * (x - 0.5) + 0.0004 * (37.0 * z + 11.0 * x).sin();
        l.p[2] += 0.0006 + 0.005 * (z - 0.32) + 0.0002 * (23.0 * x).cos();
    }
    v
}

fn bench(c: &mut Criterion) {
    let links = nominal_links();
    let deformed = deformed_links();
    c.bench_function("vision: camera sample (130 links)", |b| b.iter(|| guide_line(black_box(&links), 10)));
    c.bench_function("vision: camera sample (130 links, deformed)", |b| {
        b.iter(|| guide_line(black_box(&deformed), 10))
    });
    let pts: Vec<[f64; 3]> = deformed.iter().map(|l| l.p).collect();
    c.bench_function("vision: Delaunay of 130 midpoints (deformed)", |b| {
        b.iter(|| Surface::new(black_box(pts.iter().copied())).0.num_points())
    });

    let cut = CutTrajectory::new(Quadratic { a0: 0.42675, a1: -0.8, a2: 0.8 }, 0.36, 0.64, 0.35, 4.0);
    c.bench_function("trajectory: cut sample", |b| b.iter(|| cut.at(black_box(1.7))));
    c.bench_function("trajectory: inverse arc length", |b| {
        b.iter(|| inverse_arc_length(&cut.curve, cut.xa, cut.xb, black_box(0.5 * cut.length)))
    });

    let mut cutter = RobotModel::new(Robot::Cutter, 0.1, 1.0);
    let q = Robot::Cutter.initial_configuration();
    let qd = Vector7::from([0.01, -0.02, 0.03, 0.01, 0.0, -0.01, 0.02]);
    let d = cut.at(1.7);
    let g = CuttingGains::default();
    c.bench_function("control: cutting robot law", |b| {
        b.iter(|| cutting_torque(&mut cutter, black_box(&q), black_box(&qd), &d, &g))
    });
    c.bench_function("control: robot model pass (lwr update_all)", |b| {
        b.iter(|| cutter.update(black_box(&q), black_box(&qd)))
    });
    c.bench_function("control: kinematics pass (lwr update_kinematics)", |b| {
        b.iter(|| cutter.update_kinematics(black_box(&q), black_box(&qd)))
    });
    let w = Vector7::from([0.3, -0.2, 0.1, 0.5, -0.4, 0.2, 0.1]);
    c.bench_function("control: computed torque (RNEA at q̈ = w)", |b| {
        b.iter(|| cutter.computed_torque(black_box(&qd), black_box(&w)))
    });
    cutter.update(&q, &qd);
    let (j, wx) = (cutter.data.jacobian, Vector6::new(0.3, -0.2, 0.1, 0.5, -0.4, 0.2));
    c.bench_function("control: redundancy resolution (J+, null space)", |b| {
        b.iter(|| joint_acceleration(black_box(&j), black_box(&wx), &qd, 10.0))
    });

    let mut puller = RobotModel::new(Robot::Puller, 0.1, 1.0);
    let qp = Robot::Puller.initial_configuration();
    let (p, r) = (Vector3::new(0.5, 0.31, 0.37), knife_rotation(0.0));
    let (hd, h) = (Vector6::new(0.0, 100.0, 0.0, 0.0, 0.0, 0.0), Vector6::new(1.0, 95.0, -2.0, 0.1, 0.0, 0.0));
    let pg = PullingGains::default();
    c.bench_function("control: pulling robot law", |b| {
        b.iter(|| pulling_torque(&mut puller, black_box(&qp), black_box(&qd), &p, &r, &hd, &h, &pg))
    });

    let inp = Inputs::default();
    let mut ctl = Controller::new(Params::default());
    let mut log = vec![];
    ctl.step(0.0, 1e-3, &inp, &mut log);
    // Between samples: t just after the first sample, so the camera is not due (1 ms step).
    let mut k = 1u64;
    c.bench_function("controller step (no camera sample)", |b| {
        b.iter(|| {
            // Stay inside 1..39 ms so no sample is due; the sequencer is in the approach.
            k = k % 39 + 1;
            ctl.compute(black_box(k as f64 * 1e-3), &inp, &mut log)
        })
    });
    let mut n = 1u64;
    let mut ctl2 = Controller::new(Params::default());
    c.bench_function("controller step (with camera sample)", |b| {
        b.iter(|| {
            n += 1;
            ctl2.compute(black_box(n as f64 * 0.04), &inp, &mut log)
        })
    });
    let inp_d = Inputs { links: deformed.clone(), ..Inputs::default() };
    let mut n = 1u64;
    let mut ctl3 = Controller::new(Params::default());
    c.bench_function("controller step (with camera sample, deformed)", |b| {
        b.iter(|| {
            n += 1;
            ctl3.compute(black_box(n as f64 * 0.04), &inp_d, &mut log)
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
