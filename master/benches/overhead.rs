//! Per-step overhead of the master with two `wide` FMUs chained both ways (600 Real values exchanged per
//! step, the cell's size): the master's Jacobi and Gauss–Seidel loops against the same calls made directly
//! on the importer. Needs target/fmu/wide.fmu (`cargo run -p xtask -- pack wide`); BENCH_FMU selects
//! another FMU with u[i]/y[i] (e.g. the C FMU of crates/fmi2/benches/c_baseline, `run.sh --pack-c`).
//! The same figures without criterion: `cargo run --release -p master -- bench`.

use criterion::{criterion_group, criterion_main, Criterion};
use master::stepping::Order;
use std::path::PathBuf;
use std::time::{Duration, Instant};

fn wide() -> Option<PathBuf> {
    let p =
        std::env::var_os("BENCH_FMU").map(PathBuf::from).or_else(|| xtask::find("wide").ok().map(xtask::fmu_path))?;
    if p.is_file() {
        Some(p)
    } else {
        eprintln!("{} is missing: run `cargo run -p xtask -- pack wide`; bench skipped", p.display());
        None
    }
}

fn bench(c: &mut Criterion) {
    let Some(path) = wide() else { return };
    let mut g = c.benchmark_group("two_wide_chained");
    for (name, order) in [("master_jacobi", Order::Jacobi), ("master_gauss_seidel", Order::GaussSeidel)] {
        g.bench_function(name, |b| {
            b.iter_custom(|iters| {
                let (_system, mut sim) = master::bench::chained_pair(&path, iters, order).expect("the pair loads");
                let t = Instant::now();
                while !sim.finished() {
                    sim.step().expect("a step");
                }
                t.elapsed()
            })
        });
    }
    g.bench_function("importer_loop", |b| {
        b.iter_custom(|iters| {
            Duration::from_nanos((master::bench::raw_ns_per_step(&path, iters).expect("runs") * iters as f64) as u64)
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
