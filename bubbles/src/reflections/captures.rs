//! The reflections' side of a frame: which probes are captured and how (the schedule,
//! then sizes and first fills), capturing a probe, pointing each bubble at a map, and
//! the meshes that draw bubbles into the faces. The rest of the app lends what a frame
//! needs ([`Surroundings`]).

use super::capture_cost::{capture_ms, main_view_ms};
use super::invalidation::ChangeKind;
use super::lamp_history::LampHistory;
use super::probe::Probe;
use super::schedule::{due_faces, ProbeView};
use super::settings::MAX_CORRECTED_LAMPS;
use super::state::{LevelMesh, Reflections};
use crate::cli::scene::Scene;
use crate::render::app::draw::{
    draw_bubbles_except, drawn_in_face, new_capture, set_lookup_maps, BubbleDraw, CapturedFace,
    FaceDetail, WobbledFaces, NO_FACES,
};
use crate::render::app::parts::{BubbleSet, Gpu, Stage};
use crate::render::app::{face_mesh_pipelines, wobble_uniforms, FrameStats};
use crate::render::memory::{self, MemoryEstimate};
use crate::render::tessellation::{lod_for_radius, projected_radius, Tessellations};
use crate::Error;
use framework::render::{CaptureMode, Refresh, Views};
use framework::{CubeFace, NodeId, Renderer, VertexArray};
use glam::Vec3;
use std::rc::Rc;

/// What the reflections need of the rest of the app in a frame: the scene's settings,
/// the world, the GPU, the bubbles, the frame's size and its counts.
pub(crate) struct Surroundings<'a> {
    pub scene: &'a Scene,
    pub stage: &'a mut Stage,
    pub gpu: &'a mut Gpu,
    pub bubbles: &'a BubbleSet,
    pub size: (u32, u32),
    pub stats: &'a mut FrameStats,
}

/// Above this many changed regions in a frame, faces are invalidated wholesale.
const MAX_TRACKED_CHANGES: usize = 4096;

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
    fn scene_is_static(ctx: &Surroundings) -> bool {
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
    fn environment_only_map(&self, ctx: &Surroundings) -> Option<Rc<framework::CubeMap>> {
        let alone = ctx.bubbles.list.len() <= 1 || !ctx.scene.render.reflect_bubbles;
        let nothing_else = !ctx.scene.courtyard && ctx.scene.models.is_empty();
        match &ctx.gpu.deferred.environment {
            Some(map) if nothing_else && alone => Some(map.clone()),
            _ => None,
        }
    }

    /// Compares the world with the last frame's and invalidates the faces that see a
    /// change (`invalidation.rs`). Bubbles are changed every frame (their noise drifts)
    /// when they reflect each other, and are in no capture otherwise; they are drawn
    /// after the composite, so their changes leave a kept G-buffer and its lighting
    /// valid.
    pub(crate) fn invalidate_faces(&mut self, ctx: &mut Surroundings) {
        let bubble_nodes: Vec<NodeId> = ctx.bubbles.list.iter().map(|b| b.node).collect();
        let reflect_bubbles = ctx.scene.render.reflect_bubbles;
        let always = if reflect_bubbles {
            &bubble_nodes[..]
        } else {
            &[]
        };
        let mut changes = self
            .changes
            .changes(&ctx.stage.world, ctx.stage.eye, always);
        let bubbles: std::collections::HashSet<NodeId> = bubble_nodes.iter().copied().collect();
        if reflect_bubbles {
            for c in changes.iter_mut().filter(|c| bubbles.contains(&c.node)) {
                c.kind = ChangeKind::Forward;
            }
        } else {
            changes.retain(|c| !bubbles.contains(&c.node));
        }
        let far = ctx.scene.camera.far;
        for p in 0..self.probes.len() {
            let at = self.probe_center(ctx, p);
            let probe = &mut self.probes[p];
            if changes.len() > MAX_TRACKED_CHANGES {
                // Testing each face against this many is slower than capturing.
                probe.invalidate_all();
            } else {
                probe.invalidate(&changes, ctx.stage.eye, at, far);
            }
        }
    }

    /// The centre of probe `p`'s bubbles, in the world (relative to the eye).
    pub(crate) fn probe_center(&self, ctx: &Surroundings, p: usize) -> Vec3 {
        let nodes = &self.probes[p].member_nodes;
        nodes
            .iter()
            .map(|&n| ctx.stage.world.world_position(n))
            .sum::<Vec3>()
            / nodes.len() as f32
    }

    /// For each probe, how many other bubbles its capture would draw now: those with a
    /// map to show (as of the last frame), less its own; none when captures leave the
    /// bubbles out.
    fn drawable_bubbles(&self, ctx: &Surroundings) -> Vec<usize> {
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
                    set_lookup_maps(&mut g.uniforms, (&map, None), &NO_FACES, correct_lamps);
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
        let views: Vec<ProbeView> = self
            .probes
            .iter()
            .zip(drawable)
            .map(|(probe, drawable)| (probe, drawable, probe.largest_radius_px(sizes)))
            .map(|(probe, drawable, radius_px)| ProbeView {
                needed: samples && probe.members.iter().any(|&i| sizes[i].0),
                radius_px,
                face_size: ctx.scene.reflections.face_size_for(radius_px),
                view_draws_per_face: probe.predicted_views_per_face(drawable),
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
        let main_ms = main_view_ms(ctx.size.0 * ctx.size.1, self.main_view_draws, covered);
        ctx.stats.main_view_ms_estimated = main_ms;
        let chosen = due_faces(
            &ctx.scene.reflections,
            ctx.stage.frame_index,
            &views,
            main_ms,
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

    /// Points each bubble's `Reflection` at its own probe's map when that is complete,
    /// else at the nearest complete probe's (time slicing: a map being filled is not
    /// shown), and records which bubbles have any complete map.
    pub(crate) fn assign_maps(&mut self, ctx: &mut Surroundings) {
        let centres: Vec<Vec3> = (0..self.probes.len())
            .map(|p| self.probe_center(ctx, p))
            .collect();
        self.map_ready = vec![false; ctx.bubbles.list.len()];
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
            if let Some(g) = ctx.stage.world.geometry_mut(b.node) {
                set_lookup_maps(&mut g.uniforms, (&cube, lookup), &faces, correct_lamps);
                g.uniforms
                    .set("Reflection", cube)
                    .set("ProbeOffset", offsets);
            }
        }
    }

    /// Gives the bubble program the parallax proxy (the courtyard's interior, relative
    /// to the eye, open to the sky above the walls); whether maps are corrected at all.
    fn place_parallax_proxy(&self, ctx: &Surroundings) -> bool {
        let correct = ctx.scene.reflections.corrections.parallax && ctx.scene.courtyard;
        let p = &ctx.bubbles.pipelines.program;
        p.set_uniform("ParallaxCorrection", correct);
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
    fn fit_probe_size(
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
                set_lookup_maps(&mut g.uniforms, maps, &NO_FACES, kind.1);
            }
        }
        self.probes[p].replace_capture(capture);
        Ok(())
    }

    /// Captures `faces` of probe `p` at the centre of its bubbles, leaving them out.
    pub(crate) fn capture_probe(
        &mut self,
        ctx: &mut Surroundings,
        p: usize,
        faces: &[CubeFace],
        reflect_bubbles: bool,
    ) -> Result<(), Error> {
        let far = ctx.scene.camera.far;
        let eye = self.probe_center(ctx, p);
        let probe = &self.probes[p];
        let mut draws = 0;
        // Leave out this probe's bubbles, and bubbles with no complete map to show yet.
        let mut skip: Vec<bool> = (0..ctx.bubbles.list.len())
            .map(|i| !self.map_ready.get(i).copied().unwrap_or(false))
            .collect();
        for &m in &probe.members {
            skip[m] = true;
        }
        let face = FaceDetail {
            size: probe.size(),
            meshes: ctx
                .scene
                .reflections
                .lod_by_screen()
                .then_some(&ctx.bubbles.meshes),
            wobbled: self
                .face_bubble
                .as_ref()
                .map(|(_, pipelines)| WobbledFaces {
                    meshes: &self.face_wobbled,
                    pipelines,
                }),
        };
        let (world, bubbles, skip) = (&ctx.stage.world, &ctx.bubbles.list, &skip);
        let how = BubbleDraw {
            pipelines: &ctx.bubbles.pipelines,
            sidedness: ctx.bubbles.sidedness,
        };
        let before = ctx.gpu.deferred.stats();
        let views_before = ctx.gpu.renderer.stats().view_draws;
        let (mut drawn, mut bubble_views) = (Ok(()), 0);
        let mut after = |r: &mut Renderer, views: Views| {
            if reflect_bubbles && drawn.is_ok() {
                let start = r.stats().view_draws;
                match draw_bubbles_except(r, world, bubbles, views, skip, Some(face), how) {
                    Ok(n) => draws += n,
                    Err(e) => drawn = Err(e),
                }
                bubble_views += r.stats().view_draws - start;
            }
        };
        let drawable = if reflect_bubbles {
            skip.iter().filter(|&&s| !s).count()
        } else {
            0
        };
        let frustum = (eye, 0.02, far);
        let exclude = &probe.member_nodes;
        if probe.capture.is_relightable() {
            // Each face redoes what invalidated it; what it skips is as it was.
            let staged: Vec<(CubeFace, Refresh)> =
                faces.iter().map(|&f| (f, probe.refresh(f))).collect();
            let d = &mut ctx.gpu.deferred;
            let r = &mut ctx.gpu.renderer;
            probe
                .capture
                .capture_stages(d, r, world, frustum, exclude, &staged, &mut after)?;
        } else {
            let mode = ctx.scene.reflections.capture;
            let (d, r) = (&mut ctx.gpu.deferred, &mut ctx.gpu.renderer);
            probe
                .capture
                .capture_faces(d, r, world, frustum, exclude, faces, mode, &mut after)?;
        }
        drawn?;
        let at = ctx.stage.eye + eye.as_dvec3();
        for &face in faces {
            self.probes[p].mark_captured(face, ctx.stage.time, ctx.stage.frame_index, at);
        }
        let views_drawn = ctx.gpu.renderer.stats().view_draws - views_before;
        let per_face = views_drawn as f32 / faces.len().max(1) as f32;
        let scene_views = views_drawn - bubble_views;
        self.probes[p].record_draws(scene_views, bubble_views, faces.len(), drawable);
        let size = self.probes[p].size();
        ctx.stats.capture_ms_estimated += capture_ms(size, per_face, faces.len());
        ctx.stats.capture_view_draws += views_drawn;
        let done = ctx.gpu.deferred.stats();
        ctx.stats.cube_faces += faces.len() as u32;
        ctx.stats.faces_geometry += done.scenes - before.scenes;
        ctx.stats.faces_relit += done.relit - before.relit;
        ctx.stats.faces_recomposited += done.recomposited - before.recomposited;
        ctx.stats.bubble_draws += draws;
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
        let count = lamps.len().min(MAX_CORRECTED_LAMPS);
        history.record(ctx.stage.frame_index, lamps, ctx.stage.eye)?;
        let p = &ctx.bubbles.pipelines.program;
        p.set_uniform("LampHistory", history.texture().clone());
        p.set_uniform("LampCount", count as i32);
        p.set_uniform("LampRowNow", LampHistory::row(ctx.stage.frame_index) as i32);
        Ok(())
    }

    /// Probe `p`'s faces as the lamp correction needs them: where each was captured
    /// (relative to the eye) and its row in the history.
    fn captured_faces(&self, ctx: &Surroundings, p: usize) -> [CapturedFace; 6] {
        let probe = &self.probes[p];
        let frames = probe.capture_frames();
        let eyes = probe.capture_eyes();
        std::array::from_fn(|f| {
            let eye = eyes[f]?;
            let row = frames[f].and_then(|c| LampHistory::row_of_capture(c, ctx.stage.frame_index));
            Some(((eye - ctx.stage.eye).as_vec3(), row))
        })
    }

    /// With `face_bubbles_as_mesh`: wobbles, for this frame, the mesh each bubble is
    /// drawn with into the cube faces about to be captured — one for all of them, at
    /// the level its largest size in any of those faces calls for. The bubbles are
    /// chosen by the rule the draws use (a map to show, `map_ready`, and a texel's span
    /// in the face, `drawn_in_face`), so every bubble a face draws this frame was
    /// wobbled this frame; one that no such face draws keeps last frame's, unused.
    pub(crate) fn wobble_for_faces(
        &mut self,
        ctx: &mut Surroundings,
        plans: &[ProbePlan],
    ) -> Result<(), Error> {
        self.face_wobbled.resize(ctx.bubbles.list.len(), None);
        let as_mesh = ctx.scene.reflections.face_bubbles_as_mesh();
        let Some(program) = self.wobble.clone().filter(|_| as_mesh) else {
            return Ok(());
        };
        if !ctx.scene.render.reflect_bubbles || plans.iter().all(|p| p.faces.is_empty()) {
            return Ok(());
        }
        if self.face_bubble.as_ref().map(|(mode, _)| *mode) != Some(ctx.bubbles.mode) {
            let pipelines = face_mesh_pipelines(&ctx.bubbles.pipelines.program, ctx.bubbles.mode)?;
            self.face_bubble = Some((ctx.bubbles.mode, pipelines));
        }
        // The probes that capture with bubbles this frame: centre, face size, members.
        let capturing: Vec<(Vec3, u32, &[usize])> = (0..plans.len())
            .filter(|&p| !plans[p].faces.is_empty())
            .map(|p| {
                let probe = &self.probes[p];
                (self.probe_center(ctx, p), probe.size(), &probe.members[..])
            })
            .collect();
        let mut levels = Vec::with_capacity(ctx.bubbles.list.len());
        for (i, b) in ctx.bubbles.list.iter().enumerate() {
            // A bubble with no map to show is left out of every capture.
            if !self.map_ready.get(i).copied().unwrap_or(false) {
                levels.push(None);
                continue;
            }
            let (centre, radius) = (ctx.stage.world.world_position(b.node), b.bound_radius());
            let texels = capturing
                .iter()
                .filter(|(_, _, members)| !members.contains(&i))
                .map(|&(eye, size, _)| (size, (centre - eye).length()))
                .filter(|&(size, distance)| drawn_in_face(radius, distance, size))
                .map(|(size, distance)| projected_radius(size as f32 / 2.0, radius, distance))
                .fold(0.0, f32::max);
            levels.push((texels > 0.0).then(|| lod_for_radius(texels)));
        }
        for (i, level) in levels.into_iter().enumerate() {
            let Some(lod) = level else { continue };
            let node = ctx.bubbles.list[i].node;
            let gl = ctx.gpu.renderer.gl();
            let target = wobble_buffer(&ctx.bubbles.meshes, gl, &mut self.face_wobbled[i], lod)?;
            let Some(g) = ctx.stage.world.geometry(node) else {
                continue;
            };
            let uniforms = wobble_uniforms(&g.uniforms);
            let source = ctx.bubbles.meshes.mesh(lod);
            ctx.gpu
                .renderer
                .transform_vertices(&program, &uniforms, source, &target)?;
        }
        Ok(())
    }
}

/// The buffer kept in `slot` for a wobbled copy of level `lod`, made anew when the
/// slot is empty or holds another level.
fn wobble_buffer(
    meshes: &Tessellations,
    gl: &framework::Gl,
    slot: &mut Option<LevelMesh>,
    lod: usize,
) -> Result<Rc<VertexArray>, Error> {
    match slot {
        Some((level, mesh)) if *level == lod => Ok(mesh.clone()),
        _ => {
            let mesh = Rc::new(meshes.wobble_target(gl, lod)?);
            *slot = Some((lod, mesh.clone()));
            Ok(mesh)
        }
    }
}
