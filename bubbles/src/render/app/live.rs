//! Settings a running app takes without being built again: what a frame reads as it
//! draws (the exposure, the anti-aliasing, the mode, each bubble's film and wobble
//! depth), and the window's frame-rate target, which holds the captures to the time a
//! frame leaves them. Anything else — the reflections, the bubbles' number or places,
//! the environment — builds the app anew (the window keeps its view and time).

use super::*;
use crate::reflections::frame_pacing::FramePacer;

/// Whether `new` differs from `old` only in what [`BubblesApp::apply_live`] takes.
pub fn live_change(old: &Scene, new: &Scene) -> bool {
    if old.bubbles.len() != new.bubbles.len() {
        return false;
    }
    let mut same = old.clone();
    same.render.exposure = new.render.exposure;
    same.render.antialias = new.render.antialias;
    same.render.mode = new.render.mode;
    same.mode_from_file = new.mode_from_file;
    for (b, n) in same.bubbles.iter_mut().zip(&new.bubbles) {
        b.film = n.film;
        b.wobble_amplitude = n.wobble_amplitude;
    }
    same == *new
}

impl BubblesApp {
    /// Takes `scene` in place when it differs from the running scene only in what a
    /// frame reads as it draws ([`live_change`]): true then, false (nothing changed)
    /// when the app must be built again for it. A mode whose program fails to build
    /// is an error, and the mode stays as it was.
    pub fn apply_live(&mut self, scene: &Scene) -> Result<bool, Error> {
        if !live_change(&self.scene, scene) {
            return Ok(false);
        }
        self.set_mode(scene.render.mode)?;
        self.gpu.deferred.exposure = scene.render.exposure;
        for (b, s) in self.bubbles.list.iter_mut().zip(&scene.bubbles) {
            if b.settings.wobble_amplitude != s.wobble_amplitude {
                if let Some(g) = self.stage.world.geometry_mut(b.node) {
                    g.uniforms.set("WobbleAmplitude", s.wobble_amplitude);
                }
            }
            b.settings.film = s.film;
            b.settings.wobble_amplitude = s.wobble_amplitude;
        }
        self.scene = scene.clone();
        // The per-frame uniforms (films, shapes, glints) from the new settings now, not
        // at the next frame's time.
        self.set_time(self.stage.time);
        Ok(true)
    }

    /// Holds the adaptive captures to `fps` frames a second (`None`: the schedule's
    /// share alone, as headless): the window's frame-time target
    /// (`reflections/frame_pacing.rs`). What it has learnt of this machine is kept
    /// when only the target changes.
    pub fn pace_frames(&mut self, fps: Option<f32>) {
        let kept = self.reflections.pacer;
        self.reflections.pacer =
            fps.map(|fps| kept.map_or(FramePacer::new(fps), |p| p.retargeted(fps)));
    }

    /// Tells the pacer the wall time of the last frame rendered, ms.
    pub fn frame_measured(&mut self, ms: f32) {
        let s = self.log.stats;
        let estimated = s.main_view_ms_estimated + s.capture_ms_estimated;
        if let Some(p) = self.reflections.pacer.as_mut() {
            p.frame_done(ms, estimated);
        }
    }
}
