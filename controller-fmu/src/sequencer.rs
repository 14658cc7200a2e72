//! The passage sequencer (Table II, docs/design.md §3): per passage, approach above the start extremity turning
//! the knife to the curve's heading there, descend to the passage depth, cut along the guide curve to the
//! far extremity, rise above the meat, return home. It owns the desired knife trajectory; the guide curve
//! is handed in at the start of each passage (Experiment 1 keeps it for the whole passage; Experiment 2
//! adds the filtered Δy during the cut, eqs. 18–19).

use crate::trajectory::{CutTrajectory, Desired, Move, Quadratic};
use serde::{Deserialize, Serialize};

/// The phase of the sequence; its number is the `phase` output.
pub use cell_interface::Phase;

/// The geometry and timing of the sequence (all SI).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SequenceConfig {
    /// Cutting depths of the passages, Table II (m).
    pub depths: Vec<f64>,
    /// How many passages run: the first ones of `depths` (all of them if more).
    pub passages: usize,
    /// Block extremities along x (m); the cut runs from `x_start − margin` to `x_end + margin`.
    pub x_start: f64,
    pub x_end: f64,
    pub margin: f64,
    /// Height of the approach, rise and return moves (m).
    pub z_safe: f64,
    /// Home tool position (m), heading 0.
    pub home: [f64; 3],
    /// Durations (s).
    pub t_move: f64,
    pub t_descend: f64,
    pub t_cut: f64,
    pub t_rise: f64,
    pub t_return: f64,
}

impl Default for SequenceConfig {
    fn default() -> Self {
        Self {
            depths: cell_interface::passages::DEPTHS.to_vec(),
            passages: cell_interface::passages::DEPTHS.len(),
            x_start: 0.38,
            x_end: 0.62,
            margin: 0.02,
            z_safe: 0.45,
            home: [0.36, 0.21, 0.45],
            t_move: 1.5,
            t_descend: 1.0,
            t_cut: 4.0,
            t_rise: 1.0,
            t_return: 1.5,
        }
    }
}

impl SequenceConfig {
    /// The depth of passage `passage` (0-based), if it runs (m).
    fn depth(&self, passage: usize) -> Option<f64> {
        self.depths.get(passage).copied().filter(|_| passage < self.passages)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
enum Segment {
    Move(Move),
    Cut(CutTrajectory),
}

/// The sequencer's state: passage (0-based), phase, the start time and segment of the phase.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sequencer {
    pub passage: usize,
    pub phase: Phase,
    start: f64,
    segment: Segment,
    /// The curve of the current passage (fitted at its start).
    pub curve: Option<Quadratic>,
    /// Δy frozen at the end of the cut, carried by the rise so that it starts where the cut ended.
    dy_end: f64,
}

/// Something worth logging.
#[derive(Clone, Debug, PartialEq)]
pub enum SequencerEvent {
    PassageStarted { passage: usize, curve: Quadratic },
    NoGuide { passage: usize },
    PhaseChanged(Phase),
}

fn rest(p: [f64; 3], theta: f64) -> Move {
    Move { from: p, from_theta: theta, to: p, to_theta: theta, duration: 0.0 }
}

impl Sequencer {
    /// Starts at rest at the measured tool position `p` and heading `theta`, in Hold (the first call to
    /// [`Sequencer::step`] starts passage 1 if a guide line is available).
    pub fn new(t: f64, p: [f64; 3], theta: f64) -> Self {
        Self {
            passage: 0,
            phase: Phase::Hold,
            start: t,
            segment: Segment::Move(rest(p, theta)),
            curve: None,
            dy_end: 0.0,
        }
    }

    fn duration(&self, cfg: &SequenceConfig) -> f64 {
        match self.phase {
            Phase::Hold | Phase::Done => f64::INFINITY,
            Phase::Approach => cfg.t_move,
            Phase::Descend => cfg.t_descend,
            Phase::Cut => cfg.t_cut,
            Phase::Rise => cfg.t_rise,
            Phase::Return => cfg.t_return,
        }
    }

    fn end_state(&self, dy: f64) -> Desired {
        match &self.segment {
            Segment::Move(m) => m.at(m.duration),
            Segment::Cut(c) => {
                let mut d = c.at(c.duration);
                d.p[1] += dy;
                d
            }
        }
    }

    fn start_passage(&mut self, t: f64, from: Desired, curve: Quadratic, cfg: &SequenceConfig) {
        let xa = cfg.x_start - cfg.margin;
        self.curve = Some(curve);
        self.phase = Phase::Approach;
        self.start = t;
        self.segment = Segment::Move(Move {
            from: from.p,
            from_theta: from.theta,
            to: [xa, curve.y(xa), cfg.z_safe],
            to_theta: curve.slope(xa).atan(),
            duration: cfg.t_move,
        });
    }

    /// The desired knife state at time `t`, advancing through phases as their durations elapse.
    /// `guide` is the latest camera guide line (used when a passage starts); `dy` the filtered local
    /// update (added during the cut; 0 in Experiment 1).
    pub fn step(
        &mut self,
        t: f64,
        guide: Option<Quadratic>,
        dy: f64,
        cfg: &SequenceConfig,
        events: &mut Vec<SequencerEvent>,
    ) -> Desired {
        // A bounded number of transitions per call (a very long communication step may pass several).
        for _ in 0..64 {
            let end = self.start + self.duration(cfg);
            let depth = cfg.depth(self.passage);
            if self.phase == Phase::Hold {
                match (guide, depth) {
                    (Some(c), Some(_)) => {
                        let from = self.end_state(0.0);
                        self.start_passage(t, from, c, cfg);
                        events.push(SequencerEvent::PassageStarted { passage: self.passage + 1, curve: c });
                        continue;
                    }
                    _ => break,
                }
            }
            if !(t + 1e-9 >= end) {
                break;
            }
            let from = self.end_state(if self.phase == Phase::Cut { dy } else { self.dy_end });
            let (curve, z) = match (self.curve, depth) {
                (Some(c), Some(z)) => (c, z),
                _ => {
                    self.phase = Phase::Done;
                    break;
                }
            };
            let (xa, xb) = (cfg.x_start - cfg.margin, cfg.x_end + cfg.margin);
            let mv = |to: [f64; 3], to_theta: f64, duration: f64| {
                Segment::Move(Move { from: from.p, from_theta: from.theta, to, to_theta, duration })
            };
            let (phase, segment) = match self.phase {
                Phase::Approach => (Phase::Descend, mv([from.p[0], from.p[1], z], from.theta, cfg.t_descend)),
                Phase::Descend => (Phase::Cut, Segment::Cut(CutTrajectory::new(curve, xa, xb, z, cfg.t_cut))),
                Phase::Cut => {
                    self.dy_end = dy;
                    (Phase::Rise, mv([from.p[0], from.p[1], cfg.z_safe], from.theta, cfg.t_rise))
                }
                Phase::Rise => (Phase::Return, mv(cfg.home, 0.0, cfg.t_return)),
                Phase::Return => {
                    self.passage += 1;
                    self.dy_end = 0.0;
                    self.start = end;
                    self.segment = Segment::Move(rest(from.p, from.theta));
                    if cfg.depth(self.passage).is_none() {
                        self.phase = Phase::Done;
                        events.push(SequencerEvent::PhaseChanged(Phase::Done));
                        break;
                    }
                    match guide {
                        Some(c) => {
                            self.start_passage(end, from, c, cfg);
                            events.push(SequencerEvent::PassageStarted { passage: self.passage + 1, curve: c });
                        }
                        None => {
                            // Retract: rise to the safe height where we are and wait for a guide line.
                            self.phase = Phase::Hold;
                            self.segment = Segment::Move(Move {
                                from: from.p,
                                from_theta: from.theta,
                                to: [from.p[0], from.p[1], from.p[2].max(cfg.z_safe)],
                                to_theta: from.theta,
                                duration: cfg.t_rise,
                            });
                            events.push(SequencerEvent::NoGuide { passage: self.passage + 1 });
                        }
                    }
                    continue;
                }
                Phase::Hold | Phase::Done => break,
            };
            self.phase = phase;
            self.start = end;
            self.segment = segment;
            events.push(SequencerEvent::PhaseChanged(phase));
        }
        let tau = (t - self.start).max(0.0);
        match &self.segment {
            // Moves carry the cut's final Δy in their start point, so the rise starts where the cut ended.
            Segment::Move(m) => m.at(tau),
            Segment::Cut(c) => {
                let mut d = c.at(tau);
                d.p[1] += dy;
                d
            }
        }
    }

    /// The 1-based passage, as the `passage` output publishes it: 0 while waiting for the first guide
    /// line, the number of passages + 1 when done.
    pub fn passage_number(&self) -> i32 {
        let started = !(self.phase == Phase::Hold && self.curve.is_none());
        self.passage as i32 + i32::from(started)
    }

    /// Whether the knife is cutting (the phase in which Δy applies).
    pub fn is_cutting(&self) -> bool {
        self.phase == Phase::Cut
    }

    /// The current cut trajectory's curve value y^d(x) (for Δy, eq. 19), if cutting.
    pub fn cut_curve(&self) -> Option<Quadratic> {
        match (&self.segment, self.phase) {
            (Segment::Cut(c), Phase::Cut) => Some(c.curve),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: Quadratic = Quadratic { a0: 0.42 + 0.15 * 0.045, a1: -0.8, a2: 0.8 };

    fn run(cfg: &SequenceConfig, guide: Option<Quadratic>, h: f64, t_end: f64) -> Vec<(f64, Desired, Phase, usize)> {
        let mut s = Sequencer::new(0.0, [0.36, 0.21, 0.45], 0.0);
        let mut ev = vec![];
        let n = (t_end / h).round() as usize;
        (0..=n)
            .map(|i| {
                let t = i as f64 * h;
                let d = s.step(t, guide, 0.0, cfg, &mut ev);
                (t, d, s.phase, s.passage)
            })
            .collect()
    }

    #[test]
    fn five_passages_take_45_s_and_the_trajectory_is_continuous() {
        let cfg = SequenceConfig::default();
        let out = run(&cfg, Some(C), 1e-3, 46.0);
        // Phase at known times of passage 1 and the end.
        let at = |t: f64| out[(t / 1e-3).round() as usize];
        assert_eq!(at(0.5).2, Phase::Approach);
        assert_eq!(at(2.0).2, Phase::Descend);
        assert_eq!(at(3.0).2, Phase::Cut);
        assert_eq!(at(7.0).2, Phase::Rise);
        assert_eq!(at(8.0).2, Phase::Return);
        assert_eq!((at(9.2).2, at(9.2).3), (Phase::Approach, 1));
        assert_eq!(at(45.5).2, Phase::Done);
        // Depth of each cut.
        for p in 0..5 {
            let d = at(9.0 * p as f64 + 4.5).1;
            assert!((d.p[2] - cfg.depths[p]).abs() < 1e-12);
            assert!((d.p[1] - C.y(d.p[0])).abs() < 1e-12);
        }
        // Continuity: no jump of position or heading between 1 ms samples larger than v_max·h.
        for w in out.windows(2) {
            let (a, b) = (&w[0].1, &w[1].1);
            let dp = ((0..3).map(|i| (a.p[i] - b.p[i]).powi(2)).sum::<f64>()).sqrt();
            assert!(dp < 1e-3 && (a.theta - b.theta).abs() < 1e-3, "jump at {}", w[1].0);
        }
        // The approach ends at the curve's heading at the start extremity (no orientation step at the cut).
        let d = at(2.5).1;
        assert!((d.theta - C.slope(0.36).atan()).abs() < 1e-12);
    }

    #[test]
    fn fewer_passages_end_after_the_last_one_that_runs() {
        let cfg = SequenceConfig { passages: 2, ..Default::default() };
        let out = run(&cfg, Some(C), 1e-3, 19.0);
        let at = |t: f64| out[(t / 1e-3).round() as usize];
        assert_eq!((at(17.5).2, at(17.5).3), (Phase::Return, 1));
        assert_eq!(at(18.5).2, Phase::Done);
    }

    #[test]
    fn without_a_guide_it_holds_and_starts_when_one_arrives() {
        let cfg = SequenceConfig::default();
        let mut s = Sequencer::new(0.0, [0.36, 0.21, 0.45], 0.0);
        let mut ev = vec![];
        let d = s.step(0.5, None, 0.0, &cfg, &mut ev);
        assert_eq!(s.phase, Phase::Hold);
        assert_eq!(d.p, [0.36, 0.21, 0.45]);
        s.step(1.0, Some(C), 0.0, &cfg, &mut ev);
        assert_eq!(s.phase, Phase::Approach);
        assert!(matches!(ev[0], SequencerEvent::PassageStarted { passage: 1, .. }));
    }

    #[test]
    fn a_long_step_passes_several_phases() {
        let cfg = SequenceConfig::default();
        let out = run(&cfg, Some(C), 2.5, 50.0);
        assert_eq!(out.last().map(|o| o.2), Some(Phase::Done));
    }
}
