//! The last seconds of frame times the panel graphs: each frame's wall time and, while
//! the pass timers run, the sum of its passes' times (wall clock, `pass_timer.rs`).

use std::collections::VecDeque;

/// How far back the graph and its statistics reach, seconds of frames.
pub const SECONDS: f32 = 5.0;

/// One frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Wall time from the frame before, ms.
    pub frame_ms: f32,
    /// Its passes' time, ms, when they were timed.
    pub passes_ms: Option<f32>,
}

/// The frames of the last [`SECONDS`].
#[derive(Clone, Debug, Default)]
pub struct FrameHistory {
    samples: VecDeque<Sample>,
}

/// Median and 95th percentile, ms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The median.
    pub median: f32,
    /// The 95th percentile.
    pub p95: f32,
}

impl Spread {
    fn of(mut values: Vec<f32>) -> Option<Spread> {
        if values.is_empty() {
            return None;
        }
        values.sort_by(f32::total_cmp);
        let at = |q: f32| values[((values.len() - 1) as f32 * q).round() as usize];
        Some(Spread {
            median: at(0.5),
            p95: at(0.95),
        })
    }
}

impl FrameHistory {
    /// Adds a frame, dropping those more than [`SECONDS`] before it.
    pub fn push(&mut self, sample: Sample) {
        if !sample.frame_ms.is_finite() || sample.frame_ms < 0.0 {
            return;
        }
        self.samples.push_back(sample);
        let mut span: f32 = self.samples.iter().map(|s| s.frame_ms).sum();
        while span > SECONDS * 1e3 && self.samples.len() > 1 {
            span -= self.samples.pop_front().map_or(0.0, |s| s.frame_ms);
        }
    }

    /// The frames, oldest first.
    pub fn samples(&self) -> impl Iterator<Item = &Sample> {
        self.samples.iter()
    }

    /// The frame times' median and 95th percentile.
    pub fn frame(&self) -> Option<Spread> {
        Spread::of(self.samples.iter().map(|s| s.frame_ms).collect())
    }

    /// The timed passes' sums: median and 95th percentile, over the frames that were timed.
    pub fn passes(&self) -> Option<Spread> {
        Spread::of(self.samples.iter().filter_map(|s| s.passes_ms).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_keeps_the_last_seconds_and_their_spread() {
        let mut h = FrameHistory::default();
        assert_eq!(h.frame(), None);
        for i in 0..1000 {
            let passes_ms = (i % 2 == 0).then_some(5.0);
            h.push(Sample {
                frame_ms: 10.0 + (i % 20) as f32,
                passes_ms,
            });
        }
        let span: f32 = h.samples().map(|s| s.frame_ms).sum();
        assert!(
            span <= SECONDS * 1e3 && span > SECONDS * 1e3 - 30.0,
            "{span}"
        );
        let f = h.frame().unwrap();
        assert!((19.0..=20.0).contains(&f.median) && f.p95 >= 28.0, "{f:?}");
        assert_eq!(h.passes().unwrap().median, 5.0);
        h.push(Sample {
            frame_ms: f32::NAN,
            passes_ms: None,
        });
        assert!(h.frame().unwrap().median.is_finite());
    }
}
