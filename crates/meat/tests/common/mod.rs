//! Shared helpers of the integration tests and benches: the coarse reduction, seeded random meat states.
#![allow(dead_code)]

use meat::mesh::Resolution;
use meat::model::MeatModel;
use meat::pipeline::{ReduceParams, Reduction};
use meat::reduction::MuscleModes;
use meat::state::MeatState;

/// The reduction of a coarse mesh (6 × 3 × 5, fast in the dev profile) with 20 modes per muscle and
/// B's grasp corrections: the reduction, A's modes, B's modes.
pub fn coarse_reduction() -> (Reduction, MuscleModes, MuscleModes) {
    let params =
        ReduceParams { resolution: Resolution { nx: 6, ny: 3, nz: 5 }, modes_a: 20, modes_b: 20, ..Default::default() };
    let red = Reduction::new(params).expect("reduce");
    let (ma, mb) = red.modes(red.params.modes_a, red.params.modes_b, true).expect("modes");
    (red, ma, mb)
}

/// A state with modal coordinates of order 1e-3 and velocities of order 1e-2 drawn from a xorshift
/// generator seeded by `seed`; `cut_fraction` of the links (in expectation) cut.
pub fn seeded_state(model: &MeatModel, seed: u64, cut_fraction: f64) -> MeatState {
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
    if cut_fraction > 0.0 {
        s.intact.iter_mut().for_each(|b| *b = rnd() + 0.5 >= cut_fraction);
    }
    s
}
