//! The progress bar: simulated time and real-time factor. Hidden when stdout is not a terminal, when
//! `CI=true`, or with `--quiet`; redrawn at most ten times a second, so it costs nothing per step.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

pub struct Progress {
    pub bar: ProgressBar,
    started: Instant,
    last: Instant,
    start: f64,
    stop: f64,
}

/// Whether a bar should be drawn at all.
pub fn wanted(quiet: bool) -> bool {
    !quiet && std::io::stdout().is_terminal() && std::env::var("CI").map_or(true, |v| v != "true")
}

impl Progress {
    pub fn new(steps: u64, start: f64, stop: f64, show: bool) -> Progress {
        let bar = if show { ProgressBar::new(steps) } else { ProgressBar::hidden() };
        let style = ProgressStyle::with_template("{bar:32} {pos}/{len} steps  {msg}  [{elapsed_precise} / eta {eta}]")
            .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style);
        let now = Instant::now();
        Progress { bar, started: now, last: now, start, stop }
    }

    /// Called after each step; cheap unless a redraw is due.
    #[inline]
    pub fn update(&mut self, n: u64, t: f64) {
        if !n.is_multiple_of(64) {
            return;
        }
        let now = Instant::now();
        if now.duration_since(self.last) < Duration::from_millis(100) {
            return;
        }
        self.last = now;
        self.bar.set_position(n);
        let wall = now.duration_since(self.started).as_secs_f64();
        let rtf = if wall > 0.0 { (t - self.start) / wall } else { 0.0 };
        self.bar.set_message(format!("t = {t:.3} / {:.3} s  RTF {rtf:.2}", self.stop));
    }

    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
