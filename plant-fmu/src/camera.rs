//! The simulated camera (paper §II-D, docs/design.md §2 "vision primitives"): every link's midpoint and
//! intact flag, as frames taken at `start + k·period` and held in between.
//!
//! Why frames: a camera-based reconstruction delivers the primitives at its frame rate, and the
//! controller samples them at its own `vision_period` (docs/design.md §3, default 0.04 s) anyway. The 130
//! midpoints (six modal dot products each) are the plant's most expensive output, so they are taken
//! once per frame rather than at every communication step. With the defaults (both periods 0.04 s,
//! both from t = 0) the controller sees exactly the values per-step outputs would give it.
//! `period = 0` gives per-communication-point primitives, computed when first read.
//!
//! A frame is taken at the first communication point at or after its time (with a tolerance of
//! 1e-6 period for the round-off of `t0 + n·h`); the frame index and the held frame are part of
//! the FMU state.

use crate::cell::Cell;

/// Tolerance (in periods) for a communication point to count as a frame time.
const FRAME_TOLERANCE: f64 = 1e-6;

/// One held frame.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Frame {
    /// Link midpoints (m, world), link order, docs/design.md §2.4.
    pub midpoints: Vec<[f64; 3]>,
    /// Link intact flags, link order, docs/design.md §2.4.
    pub intact: Vec<bool>,
}

/// The camera's schedule and its held frame.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Camera {
    /// Frame period (s); 0: every communication point.
    period: f64,
    /// Time of frame 0 (s): the experiment's start time.
    start: f64,
    /// Index of the next frame to take.
    next: u64,
    /// The frame is out of date (period 0: the state moved since it was taken).
    stale: bool,
    frame: Frame,
}

impl Camera {
    /// A camera with the given period (s, ≥ 0) whose first frame is taken from `cell` at `start`.
    pub fn new(period: f64, start: f64, cell: &Cell) -> Self {
        let mut c =
            Self { period, start, next: 0, stale: true, frame: Frame { midpoints: Vec::new(), intact: Vec::new() } };
        c.capture(cell);
        c.next = 1;
        c
    }

    fn capture(&mut self, cell: &Cell) {
        self.frame.midpoints = cell.link_midpoints();
        self.frame.intact.clone_from(&cell.state().meat.intact);
        self.stale = false;
    }

    /// The cell has reached communication point `t` (s): takes the frame if one is due.
    pub fn after_step(&mut self, t: f64, cell: &Cell) {
        if self.period == 0.0 {
            self.stale = true;
            return;
        }
        let due = self.start + self.next as f64 * self.period;
        if t >= due - FRAME_TOLERANCE * self.period {
            self.capture(cell);
            // the next frame after t (a long communication step may skip frames, as a real one would)
            self.next = ((t - self.start) / self.period + FRAME_TOLERANCE).floor() as u64 + 1;
        }
    }

    /// After an FMU state restore: with period 0 the frame follows the restored state.
    pub fn restored(&mut self) {
        self.stale = self.period == 0.0;
    }

    /// The held frame (period 0: taken from `cell` now if the state moved since the last one).
    pub fn frame(&mut self, cell: &Cell) -> &Frame {
        if self.stale {
            self.capture(cell);
        }
        &self.frame
    }
}
