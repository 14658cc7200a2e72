//! Load-robust timing of the LWR4+ algorithms, with the same method as `benches/pinocchio_bench.cpp`
//! (64 seeded inputs cycled, best of 300 repeats of 4000 calls), for the side-by-side table.
//!
//! `cargo run --release -p lwr --example timing` prints every algorithm as JSON;
//! `… --example timing -- ALGO COUNT` only runs ALGO COUNT times (for instruction counting with
//! `valgrind --tool=callgrind`; see `benches/compare.sh`).

use lwr::{aba, crba, forward_dynamics, jacobian, jdot, kinematics, rnea, Data, Model, Vector7};
use std::hint::black_box;
use std::time::Instant;

// The same seeded generator as the integration tests, so benches, example and tests draw alike.
#[path = "../tests/common/mod.rs"]
mod common;
use common::Rng;

const ALGOS: [&str; 11] =
    ["fk", "fk_jacobian", "jdot_qd", "crba", "rnea", "nle", "gravity", "aba", "fd_cholesky", "update_all", "empty"];

fn main() {
    let model = Model::lwr4_cutter();
    let mut data = Data::new(&model);
    let mut rng = Rng(20130603);
    let l = *model.limits();
    let ins: Vec<[Vector7; 4]> = (0..64)
        .map(|_| {
            [
                rng.uniform(&l.q_max, 0.8),
                rng.uniform(&l.qd_max, 0.5),
                rng.uniform(&Vector7::repeat(5.0), 1.0),
                rng.uniform(&l.tau_max, 0.3),
            ]
        })
        .collect();
    let mut run = |algo: &str, n: usize| {
        for k in 0..n {
            let [q, qd, qdd, tau] = &ins[k & 63];
            match algo {
                "fk" => {
                    black_box(kinematics::forward(&model, &mut data, q));
                }
                "fk_jacobian" => {
                    black_box(jacobian::tool_jacobian(&model, &mut data, q));
                }
                "jdot_qd" => {
                    black_box(jdot::tool_jdot_qd(&model, &mut data, q, qd));
                }
                "crba" => {
                    black_box(crba::mass_matrix(&model, &mut data, q));
                }
                "rnea" => {
                    black_box(rnea::rnea(&model, &mut data, q, qd, qdd, None));
                }
                "nle" => {
                    black_box(rnea::nonlinear_effects(&model, &mut data, q, qd));
                }
                "gravity" => {
                    black_box(rnea::gravity(&model, &mut data, q));
                }
                "aba" => {
                    black_box(aba::aba(&model, &mut data, q, qd, tau, None));
                }
                "fd_cholesky" => {
                    black_box(forward_dynamics::forward_dynamics_cholesky(&model, &mut data, q, qd, tau, None));
                }
                "update_all" => {
                    data.update_all(&model, q, qd);
                    black_box(&data);
                }
                _ => {
                    black_box(q);
                }
            }
        }
    };
    let args: Vec<String> = std::env::args().collect();
    if let (Some(algo), Some(n)) = (args.get(1), args.get(2).and_then(|s| s.parse().ok())) {
        run(algo, n);
        return;
    }
    println!("{{");
    for (i, algo) in ALGOS.iter().enumerate() {
        let mut best = f64::INFINITY;
        for _ in 0..300 {
            let t0 = Instant::now();
            run(algo, 4000);
            best = best.min(t0.elapsed().as_nanos() as f64 / 4000.0);
        }
        println!(" \"{algo}\": {best:.1}{}", if i + 1 < ALGOS.len() { "," } else { "" });
    }
    println!("}}");
}
