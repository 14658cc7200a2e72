//! Per-step cost of the meat: modal accelerations (links + modal update + friction + grasp),
//! for several link and mode counts, on seeded states. The default-size model is built from a
//! fast synthetic reduction of the coarse mesh with the default 60 + 63 mode counts where the mesh
//! allows; cost depends on the mode and link counts, not on the mesh.

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion};
use meat::cutting::{cut, CutParams};
use meat::dynamics::{integrate_verlet, modal_accelerations};
use meat::geometry::BlockGeometry;
use meat::mesh::Resolution;
use meat::model::MeatModel;
use meat::pipeline::{ReduceParams, Reduction};
use meat::state::{MeatState, MeatWorkspace};

fn seeded_state(model: &MeatModel, seed: u64) -> MeatState {
    let mut s = MeatState::new(model);
    let mut x = seed;
    let mut rnd = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x as f64 / u64::MAX as f64) - 0.5
    };
    s.q.iter_mut().for_each(|q| *q = 1e-3 * rnd());
    s.v.iter_mut().for_each(|v| *v = 1e-2 * rnd());
    s
}

fn bench(c: &mut Criterion) {
    let params = ReduceParams { resolution: Resolution { nx: 12, ny: 3, nz: 10 }, ..Default::default() };
    let red = Reduction::new(params).expect("reduce");
    for (na, nb) in [(30, 30), (60, 60), (120, 120)] {
        let (ma, mb) = red.modes(na, nb, true).expect("modes");
        let model = MeatModel::new(red.modal_data(&ma, &mb)).expect("model");
        for n_intact in [130usize, 65, 26] {
            let mut ws = MeatWorkspace::new(&model);
            let mut s = seeded_state(&model, 7);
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
        if na == 60 {
            let s = seeded_state(&model, 11);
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
                b.iter_batched_ref(|| pulled.clone(), |st| cut(&model, st, k0, k1, &CutParams::default()), BatchSize::SmallInput)
            });
            let mut s2 = s.clone();
            c.bench_function("link_matrix_rebuild/60+63modes/130links", |b| {
                b.iter(|| {
                    s2.intact[0] = !s2.intact[0];
                    meat::dynamics::update_link_matrix(&model, &s2.intact, &mut ws);
                })
            });
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
