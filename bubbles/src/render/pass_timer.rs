//! The time of each frame-graph pass: what a frame's time goes to, by two clocks.
//!
//! Each pass is bracketed by `glFinish`, and timed both by the wall clock from the
//! finish before it to the finish after it, and by a GL timer query (`GL_TIME_ELAPSED`,
//! core since GL 3.3) begun and ended inside the same bracket. The finishes make either
//! clock the pass's own: llvmpipe rasterises a pass's draws when something forces it,
//! and without them the G-buffer's work was counted in the composite's. Passes do not
//! nest, so neither do the brackets. Times are summed by kind: the probe number is dropped, so
//! `capture probe 3` counts as `capture probe`.
//!
//! Why two clocks. On a GPU the timer query is the pass's own GPU time, and the wall
//! time adds the CPU's submission and the finish's round trip. On llvmpipe, whose
//! rasteriser runs on the CPU and whose `glFinish` returns when it is done, the wall
//! time is what the pass cost — the command stream's processing (vertex shading and
//! binning run on the calling thread) included, where its timer queries can miss most
//! of a pass: the seeded bench scene's bubble pass (`off`, 640×360) read 29.7 ms by the
//! timer and 32.1 by the wall clock, and with its cube-map lookup taken out 1.6 ms by
//! the timer and 27.2 by the wall clock (docs/notebook.md, "tenth pass"). So the wall
//! time is the one printed first and the one the panel and the bench use; the timer is
//! kept beside it, for a GPU.
//!
//! The finishes serialise the frame, so a timed frame is a little slower than an untimed
//! one; the bench times frames in runs without this timer.

use crate::render::app::BubblesApp;
use framework::render::PassObserver;
use framework::Gl;
use glow::HasContext;
use std::time::Instant;

/// One kind of pass's time: in one frame, or its mean over frames.
#[derive(Clone, Debug, PartialEq)]
pub struct PassTime {
    /// The kind (`capture probe`, `bubbles`, …).
    pub kind: String,
    /// Milliseconds by the wall clock between the `glFinish`es around the pass.
    pub wall_ms: f64,
    /// Milliseconds by the GL timer query (0 for a pass whose query could not be made).
    pub timer_ms: f64,
}

/// A pass timed in this frame: its name, when it began, its query.
struct Running {
    name: String,
    began: Instant,
    wall_ms: Option<f64>,
    query: Option<glow::Query>,
}

/// Times passes; sums them by kind over the frames it saw.
pub struct PassTimer {
    gl: Gl,
    running: Vec<Running>,
    totals: Vec<PassTime>,
    /// The last frame's times by kind.
    last: Vec<PassTime>,
    frames: u32,
}

/// Adds `ms` of `kind` to `times` (a new entry at the end for a kind not seen yet).
fn add(times: &mut Vec<PassTime>, kind: &str, wall_ms: f64, timer_ms: f64) {
    match times.iter_mut().find(|t| t.kind == kind) {
        Some(t) => {
            t.wall_ms += wall_ms;
            t.timer_ms += timer_ms;
        }
        None => times.push(PassTime {
            kind: kind.to_string(),
            wall_ms,
            timer_ms,
        }),
    }
}

/// `capture probe 3` → `capture probe`.
pub fn pass_kind(name: &str) -> String {
    name.trim_end_matches(|c: char| c.is_ascii_digit())
        .trim_end()
        .to_string()
}

impl PassTimer {
    /// A timer on `gl`'s context.
    pub fn new(gl: &Gl) -> Self {
        PassTimer {
            gl: gl.clone(),
            running: Vec::new(),
            totals: Vec::new(),
            last: Vec::new(),
            frames: 0,
        }
    }

    /// Waits for the frame's queries and adds their times to the totals.
    pub fn end_frame(&mut self) {
        self.last.clear();
        for pass in self.running.drain(..) {
            let timer_ms = pass.query.map_or(0.0, |query| unsafe {
                let ns = self.gl.get_query_parameter_u64(query, glow::QUERY_RESULT);
                self.gl.delete_query(query);
                ns as f64 / 1e6
            });
            // A pass whose `after` never came (it failed) is left out.
            let Some(wall_ms) = pass.wall_ms else {
                continue;
            };
            let kind = pass_kind(&pass.name);
            add(&mut self.last, &kind, wall_ms, timer_ms);
            add(&mut self.totals, &kind, wall_ms, timer_ms);
        }
        self.frames += 1;
    }

    /// The last frame's times by pass kind, in the order they ran.
    pub fn last_frame(&self) -> &[PassTime] {
        &self.last
    }

    /// Mean times per frame of each pass kind, in the order first seen.
    pub fn per_frame(&self) -> Vec<PassTime> {
        let n = self.frames.max(1) as f64;
        self.totals
            .iter()
            .map(|t| PassTime {
                kind: t.kind.clone(),
                wall_ms: t.wall_ms / n,
                timer_ms: t.timer_ms / n,
            })
            .collect()
    }
}

impl PassObserver<BubblesApp> for PassTimer {
    fn before(&mut self, _: &mut BubblesApp, name: &str) {
        unsafe {
            // Finish what earlier passes queued, so this pass is timed alone.
            self.gl.finish();
            // A query that cannot be made leaves the timer's column at 0 rather than
            // failing the pass.
            let query = self.gl.create_query().ok();
            if let Some(query) = query {
                self.gl.begin_query(glow::TIME_ELAPSED, query);
            }
            self.running.push(Running {
                name: name.to_string(),
                began: Instant::now(),
                wall_ms: None,
                query,
            });
        }
    }

    fn after(&mut self, _: &mut BubblesApp, name: &str) {
        let Some(pass) = self.running.last_mut().filter(|p| p.name == name) else {
            return;
        };
        unsafe {
            // Make the driver do this pass's binned work inside its own bracket.
            self.gl.finish();
            pass.wall_ms = Some(pass.began.elapsed().as_secs_f64() * 1e3);
            if pass.query.is_some() {
                self.gl.end_query(glow::TIME_ELAPSED);
            }
        }
    }
}

impl Drop for PassTimer {
    fn drop(&mut self) {
        for pass in self.running.drain(..) {
            if let Some(query) = pass.query {
                unsafe { self.gl.delete_query(query) }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::pass_kind;

    #[test]
    fn kinds_drop_the_probe_number() {
        assert_eq!(pass_kind("capture probe 12"), "capture probe");
        assert_eq!(pass_kind("gbuffer"), "gbuffer");
        assert_eq!(pass_kind("first fill probe 0"), "first fill probe");
    }
}
