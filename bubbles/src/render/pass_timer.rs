//! The GPU time of each frame-graph pass, from GL timer queries (`GL_TIME_ELAPSED`,
//! core since GL 3.3; llvmpipe implements them): what a frame's time goes to.
//!
//! One query per executed pass, begun before the pass and ended after it (passes do not
//! nest, so neither do the queries), read back once the frame is done. Times are summed
//! by kind: the probe number is dropped, so `capture probe 3` counts as `capture probe`.
//!
//! Each query is bracketed by `glFinish`. llvmpipe bins a pass's draws and rasterises
//! them when something forces it — typically the next pass binding another target or
//! sampling this one's — so without the finish a pass's work was counted in the next
//! pass's query: the first breakdowns had the main view's composite, a full-screen
//! triangle, at 40–56 ms of a 320×180 frame, which was the G-buffer's rasterisation.
//! The finishes serialise the frame, so a timed frame is a little slower than an untimed
//! one; the bench times frames in runs without this timer.

use crate::render::app::BubblesApp;
use framework::render::PassObserver;
use framework::Gl;
use glow::HasContext;

/// Times passes; sums them by kind over the frames it saw.
pub struct PassTimer {
    gl: Gl,
    running: Vec<(String, glow::Query)>,
    totals: Vec<(String, f64)>,
    /// The last frame's times by kind.
    last: Vec<(String, f64)>,
    frames: u32,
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
        for (name, query) in self.running.drain(..) {
            let ns = unsafe {
                let ns = self.gl.get_query_parameter_u64(query, glow::QUERY_RESULT);
                self.gl.delete_query(query);
                ns
            };
            let kind = pass_kind(&name);
            let ms = ns as f64 / 1e6;
            match self.last.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, total)) => *total += ms,
                None => self.last.push((kind.clone(), ms)),
            }
            match self.totals.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, total)) => *total += ms,
                None => self.totals.push((kind, ms)),
            }
        }
        self.frames += 1;
    }

    /// The last frame's milliseconds by pass kind, in the order they ran.
    pub fn last_frame(&self) -> &[(String, f64)] {
        &self.last
    }

    /// Mean milliseconds per frame of each pass kind, in the order first seen.
    pub fn per_frame(&self) -> Vec<(String, f64)> {
        let n = self.frames.max(1) as f64;
        self.totals
            .iter()
            .map(|(k, t)| (k.clone(), t / n))
            .collect()
    }
}

impl PassObserver<BubblesApp> for PassTimer {
    fn before(&mut self, _: &mut BubblesApp, name: &str) {
        unsafe {
            // Finish what earlier passes queued, so this query times this pass alone.
            self.gl.finish();
            // A query that cannot be made leaves the pass untimed rather than failing it.
            if let Ok(query) = self.gl.create_query() {
                self.gl.begin_query(glow::TIME_ELAPSED, query);
                self.running.push((name.to_string(), query));
            }
        }
    }

    fn after(&mut self, _: &mut BubblesApp, name: &str) {
        if self.running.last().is_some_and(|(n, _)| n == name) {
            unsafe {
                // Make the driver do this pass's binned work inside its own query.
                self.gl.finish();
                self.gl.end_query(glow::TIME_ELAPSED)
            }
        }
    }
}

impl Drop for PassTimer {
    fn drop(&mut self) {
        for (_, query) in self.running.drain(..) {
            unsafe { self.gl.delete_query(query) }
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
