//! The simulated camera (paper §II-D, docs/design.md §2.8 "vision primitives"): every link's midpoint and
//! intact flag, as frames taken at `start + k·period` and held in between, published `latency` later, with
//! Gaussian noise on the midpoints and dropped frames.
//!
//! Why frames: a camera-based reconstruction delivers the primitives at its frame rate, and the
//! controller samples them at its own `vision_period` (docs/design.md §3, default 0.04 s) anyway. The 130
//! midpoints (six modal dot products each) are the plant's most expensive output, so they are taken
//! once per frame rather than at every communication step. With the defaults (both periods 0.04 s,
//! both from t = 0) the controller sees exactly the values per-step outputs would give it.
//! `period = 0` gives per-communication-point primitives, computed when first read.
//!
//! A frame is taken at the first communication point at or after its time (with a tolerance of
//! 1e-6 period for the round-off of `t0 + n·h`); the frame index, the frames not yet published and the
//! held frame are part of the FMU state.
//!
//! The imperfections ([`Vision`]) act on the published frame k: it is the newest frame taken at or before
//! frame time k − latency/period (before start + latency: the frame at start, the cell at rest), dropped
//! with probability `dropout` (the previous published frame is held; frame 0 is always published), else
//! with independent N(0, σ²) noise on every midpoint coordinate; the intact flags are not noisy. The random
//! numbers of frame k come from their own ChaCha8 stream (`camera_seed`, stream k), so they depend on the
//! seed and the frame index only: not on when or whether the frames are read.

use crate::cell::Cell;
use rand_chacha::rand_core::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Tolerance (in periods) for a communication point to count as a frame time, and for a latency to be a
/// multiple of the period.
const FRAME_TOLERANCE: f64 = 1e-6;

/// The camera's imperfections (docs/design.md §2.8); the defaults are a perfect camera.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Vision {
    /// σ of the Gaussian noise on each midpoint coordinate (m).
    pub noise: f64,
    /// Seed of the noise and of the dropped frames.
    pub seed: i32,
    /// Time from taking a frame to publishing it (s), a multiple of the frame period.
    pub latency: f64,
    /// Probability that a frame is dropped (the previous one is held).
    pub dropout: f64,
}

/// One frame: what the camera sees, or the cell's truth at a frame time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    /// Link midpoints (m, world), link order, docs/design.md §2.4.
    pub midpoints: Vec<[f64; 3]>,
    /// Link intact flags, link order, docs/design.md §2.4.
    pub intact: Vec<bool>,
}

impl Frame {
    fn of(cell: &Cell) -> Frame {
        Frame { midpoints: cell.link_midpoints(), intact: cell.state().meat.intact.clone() }
    }
}

/// The camera's schedule, the frames taken and not yet published, and the held (published) frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// Frame period (s); 0: every communication point.
    period: f64,
    /// Time of frame 0 (s): the experiment's start time.
    start: f64,
    vision: Vision,
    /// The latency in frames.
    delay: u64,
    /// Index of the frame published last (period 0: of the communication point).
    index: u64,
    /// Index of the next frame to take.
    next: u64,
    /// Frames taken and their indices, oldest first: the newest one at or before `index − delay` and those
    /// after it.
    taken: VecDeque<(u64, Frame)>,
    /// The published frame is out of date (period 0: the state moved since it was taken).
    stale: bool,
    frame: Frame,
}

impl Camera {
    /// A camera with the given period (s, ≥ 0) and imperfections whose first frame is taken from `cell` at
    /// `start`. The latency is rounded to whole frames: [`check`] refuses one that is not a multiple.
    pub fn new(period: f64, start: f64, vision: &Vision, cell: &Cell) -> Self {
        let delay = if period > 0.0 { (vision.latency / period).round().clamp(0.0, u32::MAX as f64) as u64 } else { 0 };
        let empty = Frame { midpoints: Vec::new(), intact: Vec::new() };
        let mut c = Self {
            period,
            start,
            vision: vision.clone(),
            delay,
            index: 0,
            next: 1,
            taken: VecDeque::new(),
            stale: false,
            frame: empty,
        };
        c.take(0, cell);
        c
    }

    /// Period 0 without dropped frames: a frame is taken only when read (its noise depends on its index only).
    fn lazy(&self) -> bool {
        self.period == 0.0 && self.vision.dropout == 0.0
    }

    /// Takes frame `k` from the cell and publishes the one due at `k`.
    fn take(&mut self, k: u64, cell: &Cell) {
        self.taken.push_back((k, Frame::of(cell)));
        let due = k.saturating_sub(self.delay);
        while self.taken.get(1).is_some_and(|(i, _)| *i <= due) {
            self.taken.pop_front();
        }
        self.index = k;
        self.stale = false;
        self.publish(k);
    }

    /// Publishes the oldest frame held back as frame `k`, unless `k` is dropped; adds the noise.
    fn publish(&mut self, k: u64) {
        let Some((_, source)) = self.taken.front() else { return };
        let v = &self.vision;
        let mut rng = ChaCha8Rng::seed_from_u64(u64::from(v.seed as u32));
        rng.set_stream(k);
        if k > 0 && v.dropout > 0.0 && uniform(&mut rng) < v.dropout {
            return;
        }
        self.frame.clone_from(source);
        if v.noise > 0.0 {
            let coordinates = self.frame.midpoints.as_flattened_mut();
            for pair in coordinates.chunks_mut(2) {
                let z = standard_normal_pair(&mut rng);
                pair.iter_mut().zip(z).for_each(|(x, z)| *x += v.noise * z);
            }
        }
    }

    /// The cell has reached communication point `t` (s): takes the frame if one is due.
    pub fn after_step(&mut self, t: f64, cell: &Cell) {
        if self.period == 0.0 {
            self.index += 1;
            if self.lazy() {
                self.stale = true;
            } else {
                self.take(self.index, cell);
            }
            return;
        }
        let due = self.start + self.next as f64 * self.period;
        if t >= due - FRAME_TOLERANCE * self.period {
            // the frame of the latest frame time reached (a long communication step may skip frames, as a
            // real one would)
            let k = ((t - self.start) / self.period + FRAME_TOLERANCE).floor() as u64;
            self.take(k, cell);
            self.next = k + 1;
        }
    }

    /// After an FMU state restore: a lazy camera's frame follows the restored state.
    pub fn restored(&mut self) {
        self.stale = self.lazy();
    }

    /// The published frame (lazy: taken from `cell` now if the state moved since the last one).
    pub fn frame(&mut self, cell: &Cell) -> &Frame {
        if self.stale {
            self.take(self.index, cell);
        }
        &self.frame
    }
}

/// Checks the imperfections against the period; the message names the parameters.
pub fn check(period: f64, v: &Vision) -> Result<(), String> {
    use cell_interface::names::{CAMERA_DROPOUT, CAMERA_LATENCY, CAMERA_NOISE, CAMERA_PERIOD};
    if !(v.noise >= 0.0 && v.noise.is_finite()) {
        return Err(format!("{CAMERA_NOISE} = {} m must be finite and >= 0", v.noise));
    }
    if !(0.0..=1.0).contains(&v.dropout) {
        return Err(format!("{CAMERA_DROPOUT} = {} must be a probability, in [0, 1]", v.dropout));
    }
    if !(v.latency >= 0.0 && v.latency.is_finite()) {
        return Err(format!("{CAMERA_LATENCY} = {} s must be finite and >= 0", v.latency));
    }
    if period == 0.0 {
        return match v.latency {
            0.0 => Ok(()),
            l => Err(format!("{CAMERA_LATENCY} = {l} s: with {CAMERA_PERIOD} = 0 (a frame at every communication point) the latency must be 0")),
        };
    }
    let frames = (v.latency / period).round();
    if (v.latency / period - frames).abs() > FRAME_TOLERANCE || frames > u32::MAX as f64 {
        return Err(format!(
            "{CAMERA_LATENCY} = {} s is not a multiple of {CAMERA_PERIOD} = {period} s (a frame is published a whole number of frames after it is taken)",
            v.latency
        ));
    }
    Ok(())
}

/// A uniform number in [0, 1): the top 53 bits of the next word, exactly (as `rand`'s `StandardUniform`).
fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// Two independent N(0, 1) numbers (Box–Muller) from two uniforms of `rng`, with libm's ln, sin and cos so that
/// a seed gives the same bits on every platform.
fn standard_normal_pair(rng: &mut ChaCha8Rng) -> [f64; 2] {
    // u1 in (0, 1], so the logarithm is finite
    let u1 = 1.0 - uniform(rng);
    let u2 = uniform(rng);
    let r = libm::sqrt(-2.0 * libm::log(u1));
    let (s, c) = libm::sincos(std::f64::consts::TAU * u2);
    [r * c, r * s]
}
