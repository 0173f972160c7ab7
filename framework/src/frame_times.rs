//! Frame times as a user sees them: the wall time from the end of one frame to the end
//! of the next, summarised as the median and the 95th percentile (a mean hides the
//! hitches a viewer notices; the median is the typical frame, the p95 its bad ones).
//!
//! The window loop keeps one ([`crate::window::run_timed`]) and shows the recent
//! frames in its title; headless programs push their own frames' times.

use std::fmt;
use std::time::{Duration, Instant};

/// Every frame time of a run, ms, in order.
#[derive(Clone, Debug, Default)]
pub struct FrameTimes {
    ms: Vec<f64>,
    last_end: Option<Instant>,
}

/// A summary of frame times.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameSummary {
    /// The median, ms.
    pub median_ms: f64,
    /// The 95th percentile, ms.
    pub p95_ms: f64,
    /// How many frames it summarises.
    pub frames: usize,
}

impl FrameTimes {
    /// No frames yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// A frame ended now: its time is the interval since the previous end (the first
    /// end only starts the clock, since what comes before it is start-up).
    pub fn frame_ended(&mut self) {
        let now = Instant::now();
        if let Some(last) = self.last_end.replace(now) {
            self.push(now - last);
        }
    }

    /// Frames stopped (a minimised window): the next end starts the clock again, so the
    /// pause is not counted as a frame.
    pub fn pause(&mut self) {
        self.last_end = None;
    }

    /// Adds one frame's time.
    pub fn push(&mut self, time: Duration) {
        self.ms.push(time.as_secs_f64() * 1000.0);
    }

    /// Every frame time so far, ms.
    pub fn all_ms(&self) -> &[f64] {
        &self.ms
    }

    /// The summary of every frame (`None` before the first).
    pub fn summary(&self) -> Option<FrameSummary> {
        FrameSummary::of(&self.ms)
    }

    /// The summary of the last `n` frames.
    pub fn recent(&self, n: usize) -> Option<FrameSummary> {
        FrameSummary::of(&self.ms[self.ms.len().saturating_sub(n)..])
    }
}

impl FrameSummary {
    /// The summary of `ms` (`None` when empty).
    pub fn of(ms: &[f64]) -> Option<FrameSummary> {
        if ms.is_empty() {
            return None;
        }
        let mut sorted = ms.to_vec();
        sorted.sort_by(f64::total_cmp);
        let at = |q: f64| sorted[((sorted.len() - 1) as f64 * q).round() as usize];
        Some(FrameSummary {
            median_ms: at(0.5),
            p95_ms: at(0.95),
            frames: sorted.len(),
        })
    }

    /// Frames per second at the median frame time.
    pub fn fps(&self) -> f64 {
        1000.0 / self.median_ms.max(1e-9)
    }
}

impl fmt::Display for FrameSummary {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(
            f,
            "median {:.1} ms ({:.1} fps), p95 {:.1} ms over {} frames",
            self.median_ms,
            self.fps(),
            self.p95_ms,
            self.frames
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_and_p95_of_known_times() {
        let mut t = FrameTimes::new();
        for ms in 1..=100 {
            t.push(Duration::from_millis(ms));
        }
        let s = t.summary().unwrap();
        assert_eq!(s.frames, 100);
        // Nearest rank on 0..99: index 50 (51 ms) and 94 (95 ms).
        assert!((s.median_ms - 51.0).abs() < 1e-9, "{s}");
        assert!((s.p95_ms - 95.0).abs() < 1e-9, "{s}");
        let recent = t.recent(10).unwrap();
        assert_eq!(recent.frames, 10);
        assert!((recent.median_ms - 96.0).abs() < 1e-9, "{recent}");
        assert!(FrameTimes::new().summary().is_none());
    }

    #[test]
    fn the_first_end_only_starts_the_clock() {
        let mut t = FrameTimes::new();
        t.frame_ended();
        assert!(t.summary().is_none());
        t.frame_ended();
        assert_eq!(t.summary().unwrap().frames, 1);
    }
}
