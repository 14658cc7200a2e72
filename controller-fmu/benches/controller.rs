//! Controller cost per 1 ms step, split: vision (one camera sample: Delaunay + guide line + fit, done
//! every vision_period = 40 steps), the cutting law (eqs. 15–17), the pulling law (eq. 20), and a whole
//! controller step between camera samples and at one.

use controller::controller::{Controller, Inputs, Params};
use controller::cutting_robot::{cutting_torque, CuttingGains, RobotModel};
use controller::pulling_robot::{pulling_torque, PullingGains};
use controller::trajectory::{knife_rotation, CutTrajectory, Quadratic};
use controller::vision::{guide_line, nominal_links};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use lwr::{Robot, Vector3, Vector6, Vector7};

fn bench(c: &mut Criterion) {
    let links = nominal_links();
    c.bench_function("vision: camera sample (130 links)", |b| b.iter(|| guide_line(black_box(&links), 10)));

    let cut = CutTrajectory::new(Quadratic { a0: 0.42675, a1: -0.8, a2: 0.8 }, 0.36, 0.64, 0.35, 4.0);
    c.bench_function("trajectory: cut sample", |b| b.iter(|| cut.at(black_box(1.7))));

    let mut cutter = RobotModel::new(Robot::Cutter, 0.1, 1.0);
    let q = Robot::Cutter.initial_configuration();
    let qd = Vector7::from([0.01, -0.02, 0.03, 0.01, 0.0, -0.01, 0.02]);
    let d = cut.at(1.7);
    let g = CuttingGains::default();
    c.bench_function("control: cutting robot law", |b| b.iter(|| cutting_torque(&mut cutter, black_box(&q), black_box(&qd), &d, &g)));

    let mut puller = RobotModel::new(Robot::Puller, 0.1, 1.0);
    let qp = Robot::Puller.initial_configuration();
    let (p, r) = (Vector3::new(0.5, 0.31, 0.37), knife_rotation(0.0));
    let (hd, h) = (Vector6::new(0.0, 100.0, 0.0, 0.0, 0.0, 0.0), Vector6::new(1.0, 95.0, -2.0, 0.1, 0.0, 0.0));
    let pg = PullingGains::default();
    c.bench_function("control: pulling robot law", |b| b.iter(|| pulling_torque(&mut puller, black_box(&qp), black_box(&qd), &p, &r, &hd, &h, &pg)));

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
}

criterion_group!(benches, bench);
criterion_main!(benches);
