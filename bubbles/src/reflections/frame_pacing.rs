//! Holding the window's frame rate: what the adaptive captures may spend so that a
//! frame stays within a target frame time.
//!
//! The adaptive schedule spends a share of the main view on captures
//! (`budget_share`: the error-over-time knob, `schedule.rs`), whatever that makes the
//! frame cost. A viewer wants a frame rate instead, as real-time engines slice their
//! reflection probes over frames to hold one. The pacer learns how the cost model's
//! estimate of a frame (`capture_cost.rs`, fitted on one machine on one day) maps to
//! the wall time the window measures — the ratio of the two, smoothed over frames, so
//! that a faster or slower machine, or a busy one, moves it — and caps the captures at
//! what the target leaves after the main view. The cap never goes below
//! [`MIN_BUDGET_SHARE`] of the main view, so reflections keep up on a machine whose
//! main view alone misses the target, and never lifts the schedule's own share: a
//! frame that has time to spare spends no more than the headless frame would.
//! Headless renders are not paced: a scene renders the same image every time.

/// The least share of the main view the captures keep under a frame-time target: the
/// bench's `adaptive-budget-0.2` row (`docs/reflections.md`, *The window's least share*).
pub const MIN_BUDGET_SHARE: f32 = 0.2;

/// How much of each new frame's ratio the smoothed one takes (an exponential average
/// over about ten frames: a frame's wall time on llvmpipe scatters by a third).
const SMOOTHING: f32 = 0.1;

/// The range the measured-to-estimated ratio is kept in: a frame spent in a resize, a
/// first fill or a stall says nothing about the next.
const RATIO_RANGE: (f32, f32) = (0.05, 20.0);

/// A target frame time and what the frames so far say of the cost model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FramePacer {
    target_ms: f32,
    /// Wall ms per estimated ms, smoothed (`None` until a frame was measured).
    ratio: Option<f32>,
}

impl FramePacer {
    /// A pacer holding frames to `fps` frames a second (positive).
    pub fn new(fps: f32) -> Self {
        FramePacer {
            target_ms: 1e3 / fps.max(1e-3),
            ratio: None,
        }
    }

    /// The same, holding frames to `fps` instead, with what it learnt of the machine.
    pub fn retargeted(self, fps: f32) -> Self {
        FramePacer {
            ratio: self.ratio,
            ..FramePacer::new(fps)
        }
    }

    /// The target frame time, ms.
    pub fn target_ms(&self) -> f32 {
        self.target_ms
    }

    /// Takes a frame's measured wall time and the cost model's estimate of the same
    /// frame (main view plus captures), both ms. A frame the model did not estimate
    /// (no adaptive schedule ran) is skipped.
    pub fn frame_done(&mut self, measured_ms: f32, estimated_ms: f32) {
        if !(measured_ms.is_finite() && estimated_ms.is_finite())
            || measured_ms <= 0.0
            || estimated_ms <= 0.0
        {
            return;
        }
        let ratio = (measured_ms / estimated_ms).clamp(RATIO_RANGE.0, RATIO_RANGE.1);
        self.ratio = Some(match self.ratio {
            Some(r) => r + SMOOTHING * (ratio - r),
            None => ratio,
        });
    }

    /// What the captures may cost the next frame, in the cost model's ms, given its
    /// estimate of that frame's main view: the target's time left after it, but at
    /// least [`MIN_BUDGET_SHARE`] of it. Unlimited until a frame was measured.
    pub fn capture_cap_ms(&self, main_view_ms: f32) -> f32 {
        let Some(ratio) = self.ratio else {
            return f32::INFINITY;
        };
        let left = self.target_ms / ratio - main_view_ms;
        left.max(MIN_BUDGET_SHARE * main_view_ms).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Frames of a machine whose wall time is `speed` times the model's, paced to
    /// `fps`, with a main view the model puts at `main_ms` and captures that spend
    /// what they are allowed: the last frame's wall time.
    fn settle(fps: f32, speed: f32, main_ms: f32, share: f32) -> f32 {
        let mut pacer = FramePacer::new(fps);
        let mut wall = 0.0;
        for _ in 0..200 {
            let captures = pacer.capture_cap_ms(main_ms).min(share * main_ms);
            wall = speed * (main_ms + captures);
            pacer.frame_done(wall, main_ms + captures);
        }
        wall
    }

    #[test]
    fn a_frame_with_time_to_spare_spends_the_schedules_share_and_no_more() {
        // A fast machine: the main view 2 ms, the target 33 ms: the share binds.
        let wall = settle(30.0, 1.0, 2.0, 0.6);
        assert!((wall - 3.2).abs() < 1e-3, "{wall}");
    }

    #[test]
    fn a_slow_frame_is_held_at_the_target_by_its_captures() {
        // The model says 30 ms of main view, the machine runs 1.2 times slower: 36 ms,
        // and 14 ms left of 50 for captures (the share would spend 21.6).
        let wall = settle(20.0, 1.2, 30.0, 0.6);
        assert!((wall - 50.0).abs() < 0.5, "{wall}");
    }

    #[test]
    fn a_main_view_over_the_target_keeps_the_least_share() {
        let wall = settle(60.0, 1.5, 30.0, 0.6);
        let least = 1.5 * 30.0 * (1.0 + MIN_BUDGET_SHARE);
        assert!((wall - least).abs() < 1e-3, "{wall}");
    }

    #[test]
    fn nothing_is_capped_before_a_frame_is_measured_and_nonsense_is_ignored() {
        let mut pacer = FramePacer::new(30.0);
        assert_eq!(pacer.capture_cap_ms(20.0), f32::INFINITY);
        for (measured, estimated) in [
            (f32::NAN, 10.0),
            (10.0, 0.0),
            (-1.0, 5.0),
            (10.0, f32::INFINITY),
        ] {
            pacer.frame_done(measured, estimated);
        }
        assert_eq!(pacer.capture_cap_ms(20.0), f32::INFINITY);
        // One absurd frame (a stall of a minute) is clamped, not believed.
        pacer.frame_done(60_000.0, 10.0);
        let cap = pacer.capture_cap_ms(20.0);
        assert!(cap.is_finite() && cap >= MIN_BUDGET_SHARE * 20.0, "{cap}");
    }
}
