//! Pointing each bubble at a map: its own probe's when complete, else the nearest
//! complete one's (corrected for the parallax between them), with the lamp correction's
//! record of each face; and a probe's map re-made at a new size.

use super::captures::Surroundings;
use super::lamp_history::FaceLamps;
use super::probe::Probe;
use super::state::Reflections;
use crate::render::app::draw::{new_capture, set_lookup_maps, CapturedFaces};
use crate::render::memory::{self, MemoryEstimate};
use crate::Error;
use framework::render::CaptureMode;
use glam::Vec3;

/// The height of the parallax proxy's missing lid: far enough that the correction of a
/// ray into the sky vanishes.
const PROXY_SKY: f32 = 1e6;

/// The offset of a bubble at `here` from the centre its map was captured at (both in
/// the frame's coordinates), zero below rounding so that a fresh map is sampled
/// exactly as without correction.
fn probe_offset(here: Vec3, captured: Vec3) -> Vec3 {
    let offset = here - captured;
    if offset.length() <= 1e-6 * (1.0 + here.length()) {
        Vec3::ZERO
    } else {
        offset
    }
}

impl Reflections {
    /// Points each bubble's `Reflection` at its own probe's map when that is complete,
    /// else at the nearest complete probe's (time slicing: a map being filled is not
    /// shown), and records which bubbles have any complete map.
    pub(crate) fn assign_maps(&mut self, ctx: &mut Surroundings) {
        let centres: Vec<Vec3> = (0..self.probes.len())
            .map(|p| self.probe_center(ctx, p))
            .collect();
        self.map_ready = vec![false; ctx.bubbles.list.len()];
        self.lamps_changed = vec![false; ctx.bubbles.list.len()];
        let correct = self.place_parallax_proxy(ctx);
        let correct_lamps = ctx.scene.reflections.corrections.lamps;
        for (i, b) in ctx.bubbles.list.iter().enumerate() {
            let source = if self.probes[b.probe].complete() {
                Some(b.probe)
            } else {
                let here = ctx.stage.world.world_position(b.node);
                (0..self.probes.len())
                    .filter(|&q| self.probes[q].complete())
                    .min_by(|&a, &c| {
                        (centres[a] - here)
                            .length_squared()
                            .total_cmp(&(centres[c] - here).length_squared())
                    })
            };
            let Some(q) = source else { continue };
            self.map_ready[i] = true;
            let cube = self.probes[q].capture.cube_map().clone();
            let faces = self.captured_faces(ctx, q);
            let here = ctx.stage.world.world_position(b.node);
            let offsets: Vec<Vec3> = self.probes[q]
                .capture_eyes()
                .iter()
                .map(|eye| match eye {
                    Some(at) if correct => probe_offset(here, (*at - ctx.stage.eye).as_vec3()),
                    _ => Vec3::ZERO,
                })
                .collect();
            let lookup = self.probes[q].capture.lookup_maps();
            self.lamps_changed[i] = lookup.is_some() && self.lamps_changed_since(ctx, q);
            if let Some(g) = ctx.stage.world.geometry_mut(b.node) {
                set_lookup_maps(&mut g.uniforms, (&cube, lookup), Some(faces), correct_lamps);
                g.uniforms
                    .set("Reflection", cube)
                    .set("ProbeOffset", offsets);
            }
        }
        ctx.stats.lamp_corrected_bubbles = self.lamps_changed.iter().filter(|&&c| c).count() as u32;
    }

    /// Gives the bubble program the parallax proxy (the courtyard's interior, relative
    /// to the eye, open to the sky above the walls); whether maps are corrected at all
    /// (the bubbles' program variant, `BubbleVariant::main_view`).
    pub(super) fn place_parallax_proxy(&self, ctx: &Surroundings) -> bool {
        let correct = ctx.bubbles.pipelines.variant.parallax;
        let p = &ctx.bubbles.program;
        if correct {
            let origin = ctx.stage.world.world_position(ctx.stage.environment_root);
            let (low, high) = courtyard::INTERIOR;
            // Above the walls is the sky, at infinity: the box has no lid.
            let high = Vec3::new(high.x, PROXY_SKY, high.z);
            p.set_uniform("ParallaxBoxMin", origin + low);
            p.set_uniform("ParallaxBoxMax", origin + high);
        }
        correct
    }

    /// Re-creates probe `p`'s cube map when the wanted face size is at least twice
    /// larger or smaller than the current one (the factor keeps it from flip-flopping).
    pub(super) fn fit_probe_size(
        &mut self,
        ctx: &mut Surroundings,
        p: usize,
        wanted: u32,
    ) -> Result<(), Error> {
        let current = self.probes[p].size();
        if wanted == current || (wanted < current * 2 && wanted * 2 > current) {
            return Ok(());
        }
        if wanted > current {
            let mut sizes: Vec<u32> = self.probes.iter().map(Probe::size).collect();
            sizes[p] = wanted;
            let layered = ctx.scene.reflections.capture == CaptureMode::Layered;
            let need = MemoryEstimate::with_probes(ctx.scene, &sizes, layered).total();
            if need > ctx.scene.render.memory_budget {
                if !self.warned_budget {
                    self.warned_budget = true;
                    log::warn!(
                        "{}: reflections stay smaller than wanted: growing probe {p} to {wanted}² \
                         would need {} of GPU memory, over the {} budget (--memory-budget)",
                        ctx.scene.file.display(),
                        memory::human(need),
                        memory::human(ctx.scene.render.memory_budget)
                    );
                }
                return Ok(());
            }
        }
        let settings = &ctx.scene.reflections;
        let kind = (settings.relights(), settings.corrections.lamps);
        let capture = new_capture(&mut ctx.gpu.deferred, &mut ctx.gpu.renderer, wanted, kind)?;
        for &node in &self.probes[p].member_nodes {
            if let Some(g) = ctx.stage.world.geometry_mut(node) {
                g.uniforms.set("Reflection", capture.cube_map().clone());
                let maps = (capture.cube_map(), capture.lookup_maps());
                set_lookup_maps(&mut g.uniforms, maps, None, kind.1);
            }
        }
        self.probes[p].replace_capture(capture);
        Ok(())
    }

    /// With the lamp correction: records this frame's lamps and gives the bubble
    /// program the table, this frame's row and the number of lamps (the app checked at
    /// start-up that they fit).
    pub(crate) fn record_lamps(&mut self, ctx: &Surroundings) -> Result<(), Error> {
        let Some(history) = self.lamp_history.as_mut() else {
            return Ok(());
        };
        let lamps: Vec<crate::reflections::lamp_history::LampState> = ctx
            .stage
            .world
            .lights()
            .map(|(_, l, at)| {
                (
                    ctx.stage.eye + at.as_dvec3(),
                    l.color * l.intensity,
                    l.radius,
                )
            })
            .collect();
        let frame = ctx.stage.frame_index;
        history.record(frame, lamps);
        let p = &ctx.bubbles.program;
        p.set_uniform("LampNow", history.now(frame, ctx.stage.eye));
        p.set_uniform("LampCount", history.count(frame) as i32);
        Ok(())
    }

    /// Whether a lamp changed since some face of probe `p` was captured (one the
    /// correction still corrects).
    fn lamps_changed_since(&self, ctx: &Surroundings, p: usize) -> bool {
        let Some(history) = self.lamp_history.as_ref() else {
            return false;
        };
        let now = ctx.stage.frame_index;
        self.probes[p]
            .capture_frames()
            .iter()
            .flatten()
            .any(|&captured| history.changed_since(captured, now))
    }

    /// Probe `p`'s faces as the lamp correction needs them: where each was captured
    /// (relative to the eye), whether it is corrected and the lamps of its capture.
    pub(super) fn captured_faces(&self, ctx: &Surroundings, p: usize) -> CapturedFaces {
        let probe = &self.probes[p];
        let eyes = probe
            .capture_eyes()
            .map(|e| e.map_or(Vec3::ZERO, |e| (e - ctx.stage.eye).as_vec3()));
        let lamps = match &self.lamp_history {
            Some(h) => h.faces(probe.capture_frames(), ctx.stage.frame_index, ctx.stage.eye),
            None => FaceLamps::none(),
        };
        CapturedFaces { eyes, lamps }
    }
}
