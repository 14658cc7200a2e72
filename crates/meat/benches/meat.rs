//! Per-step cost of the meat: modal accelerations (links + modal update + friction + grasp),
//! for several link and mode counts, on seeded states; the cut check (seeded state, and B pulled
//! by 100 N for 0.5 s); the rebuild of the link matrix after a cut. The models come from a fast
//! synthetic reduction of a coarser mesh (12 × 3 × 10, so 21 friction points instead of the
//! default mesh's 28) with the default 60 + 63 mode counts where the mesh allows; cost depends on
//! the mode, link and friction point counts, not on the mesh.
//!
//! Run: `cargo bench -p meat --bench meat -- --warm-up-time 0.5 --measurement-time 2`.
//!
//! # Scaling (µs per `modal_accelerations`)
//! AMD EPYC (Zen 1, 2.0 GHz, 2 shared vCPUs, load ≈ 3.5), x86-64 baseline build (SSE2, no FMA),
//! ± 10 % run to run under that load.
//!
//! | modes A + B (n) | 130 links | 65 links | 26 links | links only, no friction |
//! |-----------------|-----------|----------|----------|------------------------|
//! | 30 + 33 (63)    | 1.70      | 1.71     | 1.75     | 0.99                   |
//! | 60 + 63 (123)   | 4.65      | 4.4–5.5  | 4.36     | 3.43                   |
//! | 120 + 123 (243) | 21.4–25.8 | 21.4     | 21.7     | 17.6                   |
//!
//! The link count does not matter: K_L is a dense n × n matrix whatever the number of intact
//! links (its rank drops, not its size). The cost is `n²` multiply-adds for the link product plus
//! `4 P n_B` for the friction (P points, velocities out and forces back) and `6 n_B` for the grasp:
//! 20.4 k multiply-adds at the default size here (22.2 k with the default mesh's 28 points), run
//! at ≈ 4.4 per ns, about two per cycle. 243 modes run slower per multiply-add: the 470 kB
//! matrix no longer fits the 512 kB L2 with everything else.

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion};
use meat::cutting::{cut, CutParams};
use meat::dynamics::{integrate_verlet, modal_accelerations};
use meat::geometry::BlockGeometry;
use meat::mesh::Resolution;
use meat::model::MeatModel;
use meat::pipeline::{ReduceParams, Reduction};
use meat::state::{MeatState, MeatWorkspace};

#[path = "../tests/common/mod.rs"]
mod common;
use common::seeded_state;

fn bench(c: &mut Criterion) {
    let params = ReduceParams { resolution: Resolution { nx: 12, ny: 3, nz: 10 }, ..Default::default() };
    let red = Reduction::new(params).expect("reduce");
    for (na, nb) in [(30, 30), (60, 60), (120, 120)] {
        let (ma, mb) = red.modes(na, nb, true).expect("modes");
        let model = MeatModel::new(red.modal_data(&ma, &mb)).expect("model");
        for n_intact in [130usize, 65, 26] {
            let mut ws = MeatWorkspace::new(&model);
            let mut s = seeded_state(&model, 7, 0.0);
            for (l, b) in s.intact.iter_mut().enumerate() {
                *b = l % 10 >= 10 - n_intact / 13;
            }
            let w = [0.0, 100.0, 0.0, 0.1, 0.0, 0.0];
            c.bench_function(&format!("accelerations/{}+{}modes/{}links", model.n_a, model.n_b, n_intact), |b| {
                b.iter(|| {
                    let a = modal_accelerations(&model, black_box(&s), black_box(&w), &mut ws);
                    black_box(a[0])
                })
            });
        }
        {
            // the link product alone (friction off): splits the cost for the scaling table
            let mut m0 = model.clone();
            m0.params.friction = 0.0;
            let mut ws = MeatWorkspace::new(&m0);
            let s = seeded_state(&m0, 7, 0.0);
            let w = [0.0, 100.0, 0.0, 0.1, 0.0, 0.0];
            c.bench_function(&format!("accelerations/{}+{}modes/130links/no-friction", m0.n_a, m0.n_b), |b| {
                b.iter(|| {
                    let a = modal_accelerations(&m0, black_box(&s), black_box(&w), &mut ws);
                    black_box(a[0])
                })
            });
        }
        if na == 60 {
            let s = seeded_state(&model, 11, 0.0);
            c.bench_function("cut_check/60+63modes/130links", |b| {
                // `_ref`: the state is cloned and dropped outside the timing, as in the plant
                b.iter_batched_ref(
                    || s.clone(),
                    |st| cut(&model, st, [0.45, 0.22, 0.351], [0.4501, 0.2201, 0.351], &CutParams::default()),
                    BatchSize::SmallInput,
                )
            });
            // a realistic state: B pulled by 100 N for 0.5 s (grasp ≈ 12 mm, B's rigid modes
            // large), knife on the guide line between the two top layers
            let mut ws = MeatWorkspace::new(&model);
            let mut pulled = MeatState::new(&model);
            for _ in 0..2000 {
                integrate_verlet(&model, &mut pulled, &[0.0, 100.0, 0.0, 0.0, 0.0, 0.0], 2.5e-4, &mut ws);
            }
            let ys = |x: f64, z: f64| BlockGeometry::default().surface.y(x, z);
            let (k0, k1) = ([0.46, ys(0.46, 0.357), 0.357], [0.4601, ys(0.4601, 0.357), 0.357]);
            c.bench_function("cut_check/60+63modes/130links/pulled", |b| {
                b.iter_batched_ref(
                    || pulled.clone(),
                    |st| cut(&model, st, k0, k1, &CutParams::default()),
                    BatchSize::SmallInput,
                )
            });
            // nine links flipped at once, more than are ever downdated: K_L rebuilt from scratch
            let mut s2 = s.clone();
            c.bench_function("link_matrix_rebuild/60+63modes/130links", |b| {
                b.iter(|| {
                    s2.intact[..9].iter_mut().for_each(|f| *f = !*f);
                    meat::dynamics::update_link_matrix(&model, &s2.intact, &mut ws);
                })
            });
            let w = [0.0, 100.0, 0.0, 0.1, 0.0, 0.0];
            c.bench_function("implicit_velocity_increment/60+63modes/130links", |b| {
                b.iter(|| black_box(meat::implicit_velocity_increment(&model, black_box(&s), &w, 1e-3, &mut ws)[0]))
            });
            // a cut event as the plant meets it: one more link cut, K_L and the cached operator
            // downdated, then the step's increment; after the last link the flags are reset
            // (rebuild) outside the timing
            let mut all = s.clone();
            all.intact.iter_mut().for_each(|f| *f = true);
            c.bench_function("cut_event/60+63modes/130links", |b| {
                b.iter_custom(|iters| {
                    let mut st = all.clone();
                    let mut total = std::time::Duration::ZERO;
                    let mut l = 0;
                    for _ in 0..iters {
                        if l + 1 == st.intact.len() {
                            st = all.clone();
                            l = 0;
                        }
                        if l == 0 {
                            meat::implicit_velocity_increment(&model, &st, &w, 1e-3, &mut ws);
                        }
                        st.intact[l] = false;
                        l += 1;
                        let t = std::time::Instant::now();
                        black_box(meat::implicit_velocity_increment(&model, &st, &w, 1e-3, &mut ws)[0]);
                        total += t.elapsed();
                    }
                    total
                })
            });
            // links restored (a reset or an FMU state of fewer cuts): both matrices rebuilt
            let mut s3 = s.clone();
            c.bench_function("cut_event_rebuild/60+63modes/130links", |b| {
                b.iter(|| {
                    s3.intact[..9].iter_mut().for_each(|f| *f = !*f);
                    black_box(meat::implicit_velocity_increment(&model, &s3, &w, 1e-3, &mut ws)[0])
                })
            });
        }
    }
}

/// The single-precision scatter alone, `y += Σ_r a_r row_r` with rows of 123 (the modes), by the number of
/// rows: 32 rows (15 kB, in L1) to 500 (240 kB, in L2). The per-step products are ≈ 43.5 k multiply-adds;
/// this rate bounds their cost (docs/results.md, "Speed"). Throughput is reported in multiply-adds.
fn kernel_rate(c: &mut Criterion) {
    let n = 123;
    let mut g = c.benchmark_group("scatter_f32");
    for rows in [32usize, 123, 246, 500] {
        let m: Vec<f32> = (0..rows * n).map(|i| (i as f32 * 0.37).sin()).collect();
        let a: Vec<f32> = (0..rows).map(|i| (i as f32 * 0.11).cos()).collect();
        let mut y = vec![0.0f64; n];
        g.throughput(criterion::Throughput::Elements((rows * n) as u64));
        g.bench_function(format!("{rows}x{n}"), |b| {
            b.iter(|| meat::kernels::scatter_f32(black_box(&m), black_box(&a), &mut y))
        });
    }
    g.finish();
}

criterion_group!(benches, bench, kernel_rate);
criterion_main!(benches);
