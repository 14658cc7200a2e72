//! Shared helpers of the integration tests: a seeded generator of in-range robot states.
#![allow(dead_code)]

use lwr::{Model, Vector7};

/// SplitMix64, so that every test run sees the same inputs.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [−frac·half_i, +frac·half_i] per component.
    pub fn uniform(&mut self, half: &Vector7, frac: f64) -> Vector7 {
        Vector7::from_fn(|i, _| (2.0 * self.next_f64() - 1.0) * frac * half[i])
    }
    /// (q, q̇, q̈) within 80 % of the position limits, 50 % of the velocity limits, ±5 rad/s².
    pub fn state(&mut self, model: &Model) -> (Vector7, Vector7, Vector7) {
        let l = model.limits();
        (self.uniform(&l.q_max, 0.8), self.uniform(&l.qd_max, 0.5), self.uniform(&Vector7::repeat(5.0), 1.0))
    }
}

pub fn models() -> [(&'static str, Model); 2] {
    [("cutter", Model::lwr4_cutter()), ("puller", Model::lwr4_puller())]
}
