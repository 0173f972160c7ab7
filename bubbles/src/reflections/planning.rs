//! Which probes a frame captures and how: the schedule's answer, then each probe's
//! face size fitted to its bubbles, every face of an empty map, and a first fill without
//! bubbles where a capture would show a bubble whose map is missing.

use super::capture_cost::{main_view_ms, MainViewLoad};
use super::captures::{lights_reaching, Surroundings};
use super::schedule::{due_faces, FrameBudget, ProbeView};
use super::state::Reflections;
use crate::render::app::draw::set_lookup_maps;
use crate::Error;
use framework::CubeFace;
use glam::Vec3;
use std::rc::Rc;

/// What this frame does with one probe, decided before the frame graph is declared.
#[derive(Clone, Debug, Default)]
pub(crate) struct ProbePlan {
    /// Whether any of its bubbles is in view in a mode that samples reflections: the
    /// main view's bubbles read its map.
    pub needed: bool,
    /// The faces to capture (empty: its map is up to date).
    pub faces: Vec<CubeFace>,
    /// Whether its empty map is first filled without bubbles (see `plan_reflections`).
    pub first_fill: bool,
}

impl ProbePlan {
    /// Nothing to do.
    fn idle() -> Self {
        ProbePlan {
            needed: false,
            faces: Vec::new(),
            first_fill: false,
        }
    }
}

impl Reflections {
    /// Whether nothing the reflections show changes over time: a still courtyard,
    /// bubbles that neither float nor (when they reflect each other) wobble.
    pub(super) fn scene_is_static(ctx: &Surroundings) -> bool {
        let courtyard_moves = ctx.scene.courtyard && ctx.scene.animated;
        let bubbles_move = ctx.scene.bubbles.iter().any(|b| {
            b.drift != Vec3::ZERO
                || (ctx.scene.render.reflect_bubbles
                    && b.wobble_amplitude > 0.0
                    && b.wobble_speed > 0.0)
        });
        !courtyard_moves && !bubbles_move
    }

    /// The environment map, when a reflection could show nothing else: an HDR
    /// panorama, no courtyard, no model, and no other bubble to reflect.
    pub(super) fn environment_only_map(
        &self,
        ctx: &Surroundings,
    ) -> Option<Rc<framework::CubeMap>> {
        let alone = ctx.bubbles.list.len() <= 1 || !ctx.scene.render.reflect_bubbles;
        let nothing_else = !ctx.scene.courtyard && ctx.scene.models.is_empty();
        match &ctx.gpu.deferred.environment {
            Some(map) if nothing_else && alone => Some(map.clone()),
            _ => None,
        }
    }

    /// For each probe, how many other bubbles its capture would draw now: those with a
    /// map to show (as of the last frame), less its own; none when captures leave the
    /// bubbles out.
    pub(super) fn drawable_bubbles(&self, ctx: &Surroundings) -> Vec<usize> {
        if !ctx.scene.render.reflect_bubbles {
            return vec![0; self.probes.len()];
        }
        let ready = |i: &usize| self.map_ready.get(*i).copied().unwrap_or(false);
        let all = (0..ctx.bubbles.list.len()).filter(ready).count();
        self.probes
            .iter()
            .map(|probe| all - probe.members.iter().filter(|i| ready(i)).count())
            .collect()
    }

    /// Asks the schedule which faces are due, then gets each probe that will be
    /// captured ready: its face size fitted to its bubbles on screen, every face when
    /// its map is empty (when unlimited, or when nothing can lend a map), and a first
    /// fill without bubbles when every capture shows bubbles and its map is empty — so
    /// that no capture shows a bubble whose map is missing.
    pub(crate) fn plan(
        &mut self,
        ctx: &mut Surroundings,
        sizes: &[(bool, f32)],
    ) -> Result<Vec<ProbePlan>, Error> {
        let correct_lamps = ctx.scene.reflections.corrections.lamps;
        if let Some(map) = self.environment_only_map(ctx) {
            // Every reflection would be the environment alone, which is at infinity:
            // one map serves every point, so nothing is captured.
            for b in &ctx.bubbles.list {
                if let Some(g) = ctx.stage.world.geometry_mut(b.node) {
                    g.uniforms.set("Reflection", map.clone());
                    // No lookup maps: the sky's map holds everything.
                    set_lookup_maps(&mut g.uniforms, (&map, None), None, correct_lamps);
                }
            }
            self.map_ready = vec![true; ctx.bubbles.list.len()];
            return Ok(self.probes.iter().map(|_| ProbePlan::idle()).collect());
        }
        let samples = ctx.bubbles.mode.samples_reflections();
        let scene_static = Self::scene_is_static(ctx);
        let invalidation = ctx.scene.reflections.invalidates();
        let screen_area = (ctx.size.0 * ctx.size.1) as f32;
        let drawable = self.drawable_bubbles(ctx);
        let lights: Vec<u32> = (0..self.probes.len())
            .map(|p| lights_reaching(ctx, self.probe_center(ctx, p)))
            .collect();
        let views: Vec<ProbeView> = self
            .probes
            .iter()
            .zip(drawable)
            .zip(lights)
            .map(|((probe, drawable), lights)| {
                (probe, drawable, lights, probe.largest_radius_px(sizes))
            })
            .map(|(probe, drawable, lights, radius_px)| ProbeView {
                needed: samples && probe.members.iter().any(|&i| sizes[i].0),
                radius_px,
                face_size: ctx.scene.reflections.face_size_for(radius_px),
                bubble_views_per_face: probe.predicted_bubble_views_per_face(drawable),
                lights,
                coverage: probe
                    .members
                    .iter()
                    .map(|&i| std::f32::consts::PI * sizes[i].1.min(1e4).powi(2) / screen_area)
                    .sum::<f32>()
                    .min(1.0),
                age: CubeFace::ALL.map(|f| probe.age(f, ctx.stage.frame_index)),
                current: CubeFace::ALL.map(|f| {
                    if invalidation {
                        probe.face_valid(f)
                    } else {
                        probe.face_current(f, ctx.stage.time, scene_static)
                    }
                }),
            })
            .collect();
        let covered: f32 = views.iter().map(|v| v.coverage).sum();
        // The eye is the origin (camera-relative rendering).
        let main_lights = lights_reaching(ctx, Vec3::ZERO);
        let main = MainViewLoad {
            pixels: ctx.size.0 * ctx.size.1,
            view_draws: self.main_view_draws,
            bubble_coverage: covered,
            lights: main_lights,
        };
        let main_ms = main_view_ms(main);
        ctx.stats.main_view_ms_estimated = main_ms;
        ctx.stats.main_view_draws = self.main_view_draws;
        ctx.stats.bubble_coverage = covered;
        ctx.stats.main_view_lights = main_lights;
        // In the window, what its frame-time target leaves the captures.
        let cap_ms = self.pacer.map(|p| p.capture_cap_ms(main_ms));
        ctx.stats.capture_cap_ms = cap_ms;
        let budget = FrameBudget {
            main_view_ms: main_ms,
            cap_ms: cap_ms.unwrap_or(f32::INFINITY),
        };
        let chosen = due_faces(
            &ctx.scene.reflections,
            ctx.stage.frame_index,
            &views,
            budget,
        );
        let mut plans: Vec<ProbePlan> = views
            .iter()
            .enumerate()
            .map(|(p, v)| ProbePlan {
                needed: v.needed,
                faces: chosen
                    .iter()
                    .filter(|c| c.probe == p)
                    .map(|c| CubeFace::ALL[c.face])
                    .collect(),
                first_fill: false,
            })
            .collect();
        let settings = ctx.scene.reflections;
        for (p, plan) in plans.iter_mut().enumerate() {
            if !plan.needed || plan.faces.is_empty() {
                continue;
            }
            let radius_px = self.probes[p].largest_radius_px(sizes);
            self.fit_probe_size(ctx, p, settings.face_size_for(radius_px))?;
            if self.probes[p].has_empty_faces()
                && (!settings.limits_faces() || self.probes.iter().all(|q| !q.complete()))
            {
                plan.faces = CubeFace::ALL.to_vec();
            }
        }
        self.assign_maps(ctx);
        for (p, plan) in plans.iter_mut().enumerate() {
            plan.first_fill = plan.needed
                && !plan.faces.is_empty()
                && !settings.limits_faces()
                && ctx.scene.render.reflect_bubbles
                && self.probes[p].has_empty_faces();
        }
        Ok(plans)
    }
}
