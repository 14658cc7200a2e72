//! Criterion benches of the LWR4+ algorithms on seeded random inputs (same ranges as the fixtures:
//! q within 80 % of the position limits, q̇ within 50 % of the velocity limits, q̈ in [−5, 5] rad/s²,
//! τ within 30 % of the torque limits). Compare with `benches/pinocchio_bench.py`.
//!
//! Every bench includes the kinematics it needs, as Pinocchio's calls do (e.g. `crba` computes the
//! joint placements itself).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use lwr::{aba, crba, forward_dynamics, jacobian, jdot, kinematics, rnea, Data, Model, Vector6, Vector7};
use std::time::Duration;

// The same seeded generator as the integration tests, so benches, example and tests draw alike.
#[path = "../tests/common/mod.rs"]
mod common;
use common::Rng;

struct Input {
    q: Vector7,
    qd: Vector7,
    qdd: Vector7,
    tau: Vector7,
}

fn inputs(model: &Model) -> Vec<Input> {
    let mut rng = Rng(20130603);
    let l = model.limits();
    (0..64)
        .map(|_| Input {
            q: rng.uniform(&l.q_max, 0.8),
            qd: rng.uniform(&l.qd_max, 0.5),
            qdd: rng.uniform(&Vector7::repeat(5.0), 1.0),
            tau: rng.uniform(&l.tau_max, 0.3),
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let model = Model::lwr4_cutter();
    let mut data = Data::new(&model);
    let ins = inputs(&model);
    let mut g = c.benchmark_group("lwr");
    let mut k = 0usize;
    let mut next = || {
        k = (k + 1) % 64;
        k
    };
    g.bench_function("fk", |b| {
        b.iter(|| black_box(kinematics::forward(&model, &mut data, &ins[next()].q).translation))
    });
    g.bench_function("fk_jacobian", |b| {
        b.iter(|| black_box(jacobian::tool_jacobian(&model, &mut data, &ins[next()].q)[(0, 0)]))
    });
    g.bench_function("jdot_qd", |b| {
        b.iter(|| {
            let i = &ins[next()];
            black_box(jdot::tool_jdot_qd(&model, &mut data, &i.q, &i.qd))
        })
    });
    g.bench_function("crba", |b| b.iter(|| black_box(crba::mass_matrix(&model, &mut data, &ins[next()].q)[(0, 0)])));
    g.bench_function("rnea", |b| {
        b.iter(|| {
            let i = &ins[next()];
            black_box(rnea::rnea(&model, &mut data, &i.q, &i.qd, &i.qdd, None))
        })
    });
    g.bench_function("nle", |b| {
        b.iter(|| {
            let i = &ins[next()];
            black_box(rnea::nonlinear_effects(&model, &mut data, &i.q, &i.qd))
        })
    });
    g.bench_function("gravity", |b| b.iter(|| black_box(rnea::gravity(&model, &mut data, &ins[next()].q))));
    g.bench_function("aba", |b| {
        b.iter(|| {
            let i = &ins[next()];
            black_box(aba::aba(&model, &mut data, &i.q, &i.qd, &i.tau, None))
        })
    });
    let wrench = Vector6::new(3.0, -2.0, 5.0, 0.1, 0.2, -0.3);
    g.bench_function("aba_wrench", |b| {
        b.iter(|| {
            let i = &ins[next()];
            black_box(aba::aba(&model, &mut data, &i.q, &i.qd, &i.tau, Some(&wrench)))
        })
    });
    g.bench_function("fd_cholesky", |b| {
        b.iter(|| {
            let i = &ins[next()];
            black_box(forward_dynamics::forward_dynamics_cholesky(&model, &mut data, &i.q, &i.qd, &i.tau, None))
        })
    });
    g.bench_function("update_all", |b| {
        b.iter(|| {
            let i = &ins[next()];
            data.update_all(&model, &i.q, &i.qd);
            black_box(data.nonlinear_effects[0])
        })
    });
    // What a computed-torque law needs: the kinematics-only pass, then τ = A w + H as one RNEA at q̈ = w
    // on its frames (compare update_all, which forms A and H).
    g.bench_function("update_kinematics", |b| {
        b.iter(|| {
            let i = &ins[next()];
            data.update_kinematics(&model, &i.q, &i.qd);
            black_box(data.jdot_qd[0])
        })
    });
    g.bench_function("update_kinematics+rnea_from_frames", |b| {
        b.iter(|| {
            let i = &ins[next()];
            data.update_kinematics(&model, &i.q, &i.qd);
            black_box(rnea::rnea_from_frames(&model, &mut data, &i.qd, &i.qdd, None))
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2)).sample_size(40);
    targets = bench
}
criterion_main!(benches);
