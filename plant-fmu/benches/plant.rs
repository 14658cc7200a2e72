//! Cost of the plant per 1 ms communication step (one internal step of 1 ms) with the default
//! sizes (docs/design.md §2.3) (130 links, 60 + 63 modes, 28 friction points), and its split: robots (grasp kinematics
//! and two ABAs), meat (modal accelerations with links, friction and grasp), cutting (the swept
//! test, knife above and inside the block), and the vision outputs (130 midpoints, once per
//! communication step when read). States are seeded: a 30 N pull held for 0.2 s.

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion};
use lwr::{Data, Vector6, Vector7};
use meat::modal_file::ModalData;
use plant::cell::{Cell, CellParams};
use std::time::Duration;

fn loaded_cell() -> Cell {
    let dir = xtask::plant_resources().expect("modal file");
    let data = ModalData::read(&dir.join(plant::fmu::MODAL_FILE)).expect("reads");
    let mut c = Cell::new(data, CellParams::default()).expect("cell");
    let mp = c.puller_model().clone();
    let mc = c.cutter_model().clone();
    let mut d = Data::new(&mp);
    let h = Vector6::new(0.0, 30.0, 0.0, 0.0, 0.0, 0.0);
    for _ in 0..200 {
        let q = c.state().puller.q;
        let g = lwr::rnea::gravity(&mp, &mut d, &q);
        let a = *lwr::crba::mass_matrix(&mp, &mut d, &q);
        let j = *lwr::jacobian::tool_jacobian(&mp, &mut d, &q);
        c.puller_tau = g + j.transpose() * h - a * c.state().puller.qd * 20.0;
        c.cutter_tau = lwr::rnea::gravity(&mc, &mut d, &c.state().cutter.q);
        c.advance(1e-3).expect("finite");
    }
    c
}

fn bench(cr: &mut Criterion) {
    let cell = loaded_cell();
    cr.bench_function("plant/comm_step_1ms", |b| {
        b.iter_batched_ref(|| cell.clone(), |c| c.advance(black_box(1e-3)), BatchSize::LargeInput)
    });
    let mut c = cell.clone();
    cr.bench_function("plant/comm_step_1ms_in_place", |b| b.iter(|| c.advance(black_box(1e-3))));
    // split of one internal step
    // both arms' kinematics and the grasp spring at a state (what every internal step ends with)
    let mut c = cell.clone();
    let s = cell.state().clone();
    cr.bench_function("split/robots_kinematics_and_grasp_spring", |b| b.iter(|| c.set_state(black_box(&s))));
    let (mc, mp) = (cell.cutter_model().clone(), cell.puller_model().clone());
    let (mut dc, mut dp) = (Data::new(&mc), Data::new(&mp));
    let w = c.grasp_forces();
    cr.bench_function("split/robots_two_aba", |b| {
        b.iter(|| {
            let a = lwr::aba::aba(&mp, &mut dp, &s.puller.q, &s.puller.qd, &Vector7::zeros(), Some(&w.on_tool));
            let b2 = lwr::aba::aba(&mc, &mut dc, &s.cutter.q, &s.cutter.qd, &Vector7::zeros(), None);
            black_box((a, b2))
        })
    });
    cr.bench_function("split/robots_cutter_fk_for_knife", |b| {
        b.iter(|| black_box(*lwr::kinematics::forward(&mc, &mut dc, &s.cutter.q)))
    });
    let m = cell.meat().clone();
    let mut ws = meat::MeatWorkspace::new(&m);
    cr.bench_function("split/meat_modal_accelerations", |b| {
        b.iter(|| black_box(meat::modal_accelerations(&m, &s.meat, &w.on_meat, &mut ws)[0]))
    });
    cr.bench_function("split/meat_implicit_velocity_increment", |b| {
        b.iter(|| black_box(meat::implicit_velocity_increment(&m, &s.meat, &w.on_meat, 1e-3, &mut ws)[0]))
    });
    cr.bench_function("split/meat_grasp_patch_motion", |b| b.iter(|| black_box(meat::grasp_patch_motion(&m, &s.meat))));
    let params = meat::CutParams::default();
    cr.bench_function("split/cutting_knife_above_meat", |b| {
        b.iter_batched_ref(
            || s.meat.clone(),
            |st| meat::cut(&m, st, [0.36, 0.21, 0.45], [0.3601, 0.21, 0.45], &params),
            BatchSize::SmallInput,
        )
    });
    cr.bench_function("split/cutting_knife_in_block", |b| {
        b.iter_batched_ref(
            || s.meat.clone(),
            |st| meat::cut(&m, st, [0.45, 0.2, 0.35], [0.4501, 0.2, 0.35], &params),
            BatchSize::SmallInput,
        )
    });
    cr.bench_function("vision/link_midpoints_per_comm_step", |b| b.iter(|| black_box(cell.link_midpoints())));
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2)).sample_size(30);
    targets = bench
}
criterion_main!(benches);
