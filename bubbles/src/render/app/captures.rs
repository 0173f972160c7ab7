//! The reflections' side of a frame: which probes are captured and how (policy, then
//! sizes and first fills), capturing a probe, and pointing each bubble at a map.

use super::*;
use crate::reflections::capture_cost::{capture_ms, main_view_ms};
use crate::reflections::invalidation::ChangeKind;
use crate::render::tessellation::projected_radius;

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
pub(super) struct ProbePlan {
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

impl BubblesApp {
    /// Whether nothing the reflections show changes over time: a still courtyard,
    /// bubbles that neither float nor (when they reflect each other) wobble.
    pub(super) fn scene_is_static(&self) -> bool {
        let courtyard_moves = self.scene.courtyard && self.scene.animated;
        let bubbles_move = self.scene.bubbles.iter().any(|b| {
            b.drift != Vec3::ZERO
                || (self.scene.render.reflect_bubbles
                    && b.wobble_amplitude > 0.0
                    && b.wobble_speed > 0.0)
        });
        !courtyard_moves && !bubbles_move
    }

    /// The environment map, when a reflection could show nothing else: an HDR
    /// panorama, no courtyard, no model, and no other bubble to reflect.
    pub(super) fn environment_only_map(&self) -> Option<Rc<framework::CubeMap>> {
        let alone = self.bubbles.list.len() <= 1 || !self.scene.render.reflect_bubbles;
        let nothing_else = !self.scene.courtyard && self.scene.models.is_empty();
        match &self.gpu.deferred.environment {
            Some(map) if nothing_else && alone => Some(map.clone()),
            _ => None,
        }
    }

    /// Compares the world with the last frame's and invalidates the faces that see a
    /// change (`invalidation.rs`). Bubbles are changed every frame (their noise drifts)
    /// when they reflect each other, and are in no capture otherwise; they are drawn
    /// after the composite, so their changes leave a kept G-buffer and its lighting
    /// valid.
    pub(super) fn invalidate_faces(&mut self) {
        let bubble_nodes: Vec<NodeId> = self.bubbles.list.iter().map(|b| b.node).collect();
        let reflect_bubbles = self.scene.render.reflect_bubbles;
        let always = if reflect_bubbles {
            &bubble_nodes[..]
        } else {
            &[]
        };
        let mut changes =
            self.reflections
                .changes
                .changes(&self.stage.world, self.stage.eye, always);
        let bubbles: std::collections::HashSet<NodeId> = bubble_nodes.iter().copied().collect();
        if reflect_bubbles {
            for c in changes.iter_mut().filter(|c| bubbles.contains(&c.node)) {
                c.kind = ChangeKind::Forward;
            }
        } else {
            changes.retain(|c| !bubbles.contains(&c.node));
        }
        let far = self.scene.camera.far;
        for p in 0..self.reflections.probes.len() {
            let at = self.probe_center(p);
            let probe = &mut self.reflections.probes[p];
            if changes.len() > MAX_TRACKED_CHANGES {
                // Testing each face against this many is slower than capturing.
                probe.invalidate_all();
            } else {
                probe.invalidate(&changes, self.stage.eye, at, far);
            }
        }
    }

    /// The centre of probe `p`'s bubbles, in the world (relative to the eye).
    pub(super) fn probe_center(&self, p: usize) -> Vec3 {
        let nodes = &self.reflections.probes[p].member_nodes;
        nodes
            .iter()
            .map(|&n| self.stage.world.world_position(n))
            .sum::<Vec3>()
            / nodes.len() as f32
    }

    /// Each bubble's (in view, radius on screen in pixels).
    pub(super) fn screen_sizes(&self, view: &CameraView) -> Vec<(bool, f32)> {
        let frustum = view.frustum();
        let (fov, _) = self
            .stage
            .world
            .camera(self.stage.camera)
            .map_or((1.0, 0.0), |c| match c.projection {
                framework::Projection::Perspective { fov_y, .. } => (fov_y, 0.0),
                _ => (1.0, 0.0),
            });
        let focal = self.images.size.1 as f32 / 2.0 / (fov / 2.0).tan();
        self.bubbles
            .list
            .iter()
            .map(|b| {
                let c = self.stage.world.world_position(b.node);
                let r = b.bound_radius();
                let radius_px = projected_radius(focal, r, c.length());
                (frustum.intersects_sphere(c, r), radius_px)
            })
            .collect()
    }

    /// For each probe, how many other bubbles its capture would draw now: those with a
    /// map to show (as of the last frame), less its own; none when captures leave the
    /// bubbles out.
    fn drawable_bubbles(&self) -> Vec<usize> {
        if !self.scene.render.reflect_bubbles {
            return vec![0; self.reflections.probes.len()];
        }
        let ready = |i: &usize| self.reflections.map_ready.get(*i).copied().unwrap_or(false);
        let all = (0..self.bubbles.list.len()).filter(ready).count();
        self.reflections
            .probes
            .iter()
            .map(|probe| all - probe.members.iter().filter(|i| ready(i)).count())
            .collect()
    }

    /// Asks the schedule which faces are due, then gets each probe that will be
    /// captured ready: its face size fitted to its bubbles on screen, every face when
    /// its map is empty (when unlimited, or when nothing can lend a map), and a first
    /// fill without bubbles when every capture shows bubbles and its map is empty — so
    /// that no capture shows a bubble whose map is missing.
    pub(super) fn plan_reflections(
        &mut self,
        sizes: &[(bool, f32)],
    ) -> Result<Vec<ProbePlan>, Error> {
        let correct_lamps = self.scene.reflections.corrections.lamps;
        if let Some(map) = self.environment_only_map() {
            // Every reflection would be the environment alone, which is at infinity:
            // one map serves every point, so nothing is captured.
            for b in &self.bubbles.list {
                if let Some(g) = self.stage.world.geometry_mut(b.node) {
                    g.uniforms.set("Reflection", map.clone());
                    // No lookup maps: the sky's map holds everything.
                    set_lookup_maps(&mut g.uniforms, (&map, None), &NO_FACES, correct_lamps);
                }
            }
            self.reflections.map_ready = vec![true; self.bubbles.list.len()];
            return Ok(self
                .reflections
                .probes
                .iter()
                .map(|_| ProbePlan::idle())
                .collect());
        }
        let samples = self.bubbles.mode.samples_reflections();
        let scene_static = self.scene_is_static();
        let invalidation = self.scene.reflections.invalidates();
        let screen_area = (self.images.size.0 * self.images.size.1) as f32;
        let drawable = self.drawable_bubbles();
        let views: Vec<ProbeView> = self
            .reflections
            .probes
            .iter()
            .zip(drawable)
            .map(|(probe, drawable)| (probe, drawable, probe.largest_radius_px(sizes)))
            .map(|(probe, drawable, radius_px)| ProbeView {
                needed: samples && probe.members.iter().any(|&i| sizes[i].0),
                radius_px,
                face_size: self.scene.reflections.face_size_for(radius_px),
                view_draws_per_face: probe.predicted_views_per_face(drawable),
                coverage: probe
                    .members
                    .iter()
                    .map(|&i| std::f32::consts::PI * sizes[i].1.min(1e4).powi(2) / screen_area)
                    .sum::<f32>()
                    .min(1.0),
                age: CubeFace::ALL.map(|f| probe.age(f, self.stage.frame_index)),
                current: CubeFace::ALL.map(|f| {
                    if invalidation {
                        probe.face_valid(f)
                    } else {
                        probe.face_current(f, self.stage.time, scene_static)
                    }
                }),
            })
            .collect();
        let covered: f32 = views.iter().map(|v| v.coverage).sum();
        let main_ms = main_view_ms(
            self.images.size.0 * self.images.size.1,
            self.reflections.main_view_draws,
            covered,
        );
        self.log.stats.main_view_ms_estimated = main_ms;
        let chosen = due_faces(
            &self.scene.reflections,
            self.stage.frame_index,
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
        let settings = self.scene.reflections;
        for (p, plan) in plans.iter_mut().enumerate() {
            if !plan.needed || plan.faces.is_empty() {
                continue;
            }
            let radius_px = self.reflections.probes[p].largest_radius_px(sizes);
            self.fit_probe_size(p, settings.face_size_for(radius_px))?;
            if self.reflections.probes[p].has_empty_faces()
                && (!settings.limits_faces()
                    || self.reflections.probes.iter().all(|q| !q.complete()))
            {
                plan.faces = CubeFace::ALL.to_vec();
            }
        }
        self.assign_maps();
        for (p, plan) in plans.iter_mut().enumerate() {
            plan.first_fill = plan.needed
                && !plan.faces.is_empty()
                && !settings.limits_faces()
                && self.scene.render.reflect_bubbles
                && self.reflections.probes[p].has_empty_faces();
        }
        Ok(plans)
    }

    /// Points each bubble's `Reflection` at its own probe's map when that is complete,
    /// else at the nearest complete probe's (time slicing: a map being filled is not
    /// shown), and records which bubbles have any complete map.
    pub(super) fn assign_maps(&mut self) {
        let centres: Vec<Vec3> = (0..self.reflections.probes.len())
            .map(|p| self.probe_center(p))
            .collect();
        self.reflections.map_ready = vec![false; self.bubbles.list.len()];
        let correct = self.place_parallax_proxy();
        let correct_lamps = self.scene.reflections.corrections.lamps;
        for (i, b) in self.bubbles.list.iter().enumerate() {
            let source = if self.reflections.probes[b.probe].complete() {
                Some(b.probe)
            } else {
                let here = self.stage.world.world_position(b.node);
                (0..self.reflections.probes.len())
                    .filter(|&q| self.reflections.probes[q].complete())
                    .min_by(|&a, &c| {
                        (centres[a] - here)
                            .length_squared()
                            .total_cmp(&(centres[c] - here).length_squared())
                    })
            };
            let Some(q) = source else { continue };
            self.reflections.map_ready[i] = true;
            let cube = self.reflections.probes[q].capture.cube_map().clone();
            let faces = self.captured_faces(q);
            let here = self.stage.world.world_position(b.node);
            let offsets: Vec<Vec3> = self.reflections.probes[q]
                .capture_eyes()
                .iter()
                .map(|eye| match eye {
                    Some(at) if correct => probe_offset(here, (*at - self.stage.eye).as_vec3()),
                    _ => Vec3::ZERO,
                })
                .collect();
            let lookup = self.reflections.probes[q].capture.lookup_maps();
            if let Some(g) = self.stage.world.geometry_mut(b.node) {
                set_lookup_maps(&mut g.uniforms, (&cube, lookup), &faces, correct_lamps);
                g.uniforms
                    .set("Reflection", cube)
                    .set("ProbeOffset", offsets);
            }
        }
    }

    /// Gives the bubble program the parallax proxy (the courtyard's interior, relative
    /// to the eye, open to the sky above the walls); whether maps are corrected at all.
    fn place_parallax_proxy(&self) -> bool {
        let correct = self.scene.reflections.corrections.parallax && self.scene.courtyard;
        let p = &self.bubbles.pipelines.program;
        p.set_uniform("ParallaxCorrection", correct);
        if correct {
            let origin = self.stage.world.world_position(self.stage.environment_root);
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
    pub(super) fn fit_probe_size(&mut self, p: usize, wanted: u32) -> Result<(), Error> {
        let current = self.reflections.probes[p].size();
        if wanted == current || (wanted < current * 2 && wanted * 2 > current) {
            return Ok(());
        }
        if wanted > current {
            let mut sizes: Vec<u32> = self.reflections.probes.iter().map(Probe::size).collect();
            sizes[p] = wanted;
            let layered = self.scene.reflections.capture == CaptureMode::Layered;
            let need = MemoryEstimate::with_probes(&self.scene, &sizes, layered).total();
            if need > self.scene.render.memory_budget {
                if !self.reflections.warned_budget {
                    self.reflections.warned_budget = true;
                    log::warn!(
                        "{}: reflections stay smaller than wanted: growing probe {p} to {wanted}² \
                         would need {} of GPU memory, over the {} budget (--memory-budget)",
                        self.scene.file.display(),
                        memory::human(need),
                        memory::human(self.scene.render.memory_budget)
                    );
                }
                return Ok(());
            }
        }
        let settings = &self.scene.reflections;
        let kind = (settings.relights(), settings.corrections.lamps);
        let capture = new_capture(&mut self.gpu.deferred, &mut self.gpu.renderer, wanted, kind)?;
        for &node in &self.reflections.probes[p].member_nodes {
            if let Some(g) = self.stage.world.geometry_mut(node) {
                g.uniforms.set("Reflection", capture.cube_map().clone());
                let maps = (capture.cube_map(), capture.lookup_maps());
                set_lookup_maps(&mut g.uniforms, maps, &NO_FACES, kind.1);
            }
        }
        self.reflections.probes[p].replace_capture(capture);
        Ok(())
    }

    /// Captures `faces` of probe `p` at the centre of its bubbles, leaving them out.
    pub(super) fn capture_probe(
        &mut self,
        p: usize,
        faces: &[CubeFace],
        reflect_bubbles: bool,
    ) -> Result<(), Error> {
        let far = self.scene.camera.far;
        let eye = self.probe_center(p);
        let probe = &self.reflections.probes[p];
        let mut draws = 0;
        // Leave out this probe's bubbles, and bubbles with no complete map to show yet.
        let mut skip: Vec<bool> = (0..self.bubbles.list.len())
            .map(|i| !self.reflections.map_ready.get(i).copied().unwrap_or(false))
            .collect();
        for &m in &probe.members {
            skip[m] = true;
        }
        let face = FaceDetail {
            size: probe.size(),
            meshes: self
                .scene
                .reflections
                .lod_by_screen()
                .then_some(&self.bubbles.meshes),
            wobbled: self
                .reflections
                .face_bubble
                .as_ref()
                .map(|(_, pipelines)| WobbledFaces {
                    meshes: &self.reflections.face_wobbled,
                    pipelines,
                }),
        };
        let (world, bubbles, skip) = (&self.stage.world, &self.bubbles.list, &skip);
        let how = BubbleDraw {
            pipelines: &self.bubbles.pipelines,
            sidedness: self.bubbles.sidedness,
        };
        let before = self.gpu.deferred.stats();
        let views_before = self.gpu.renderer.stats().view_draws;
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
            let d = &mut self.gpu.deferred;
            let r = &mut self.gpu.renderer;
            probe
                .capture
                .capture_stages(d, r, world, frustum, exclude, &staged, &mut after)?;
        } else {
            let mode = self.scene.reflections.capture;
            let (d, r) = (&mut self.gpu.deferred, &mut self.gpu.renderer);
            probe
                .capture
                .capture_faces(d, r, world, frustum, exclude, faces, mode, &mut after)?;
        }
        drawn?;
        let at = self.stage.eye + eye.as_dvec3();
        for &face in faces {
            self.reflections.probes[p].mark_captured(
                face,
                self.stage.time,
                self.stage.frame_index,
                at,
            );
        }
        let views_drawn = self.gpu.renderer.stats().view_draws - views_before;
        let per_face = views_drawn as f32 / faces.len().max(1) as f32;
        let scene_views = views_drawn - bubble_views;
        self.reflections.probes[p].record_draws(scene_views, bubble_views, faces.len(), drawable);
        let size = self.reflections.probes[p].size();
        self.log.stats.capture_ms_estimated += capture_ms(size, per_face, faces.len());
        self.log.stats.capture_view_draws += views_drawn;
        let done = self.gpu.deferred.stats();
        self.log.stats.cube_faces += faces.len() as u32;
        self.log.stats.faces_geometry += done.scenes - before.scenes;
        self.log.stats.faces_relit += done.relit - before.relit;
        self.log.stats.faces_recomposited += done.recomposited - before.recomposited;
        self.log.stats.bubble_draws += draws;
        Ok(())
    }
}

impl BubblesApp {
    /// With the lamp correction: records this frame's lamps and gives the bubble
    /// program the table, this frame's row and the number of lamps (the app checked at
    /// start-up that they fit).
    pub(super) fn record_lamps(&mut self) -> Result<(), Error> {
        let Some(history) = self.reflections.lamp_history.as_mut() else {
            return Ok(());
        };
        let lamps: Vec<crate::reflections::lamp_history::LampState> = self
            .stage
            .world
            .lights()
            .map(|(_, l, at)| {
                (
                    self.stage.eye + at.as_dvec3(),
                    l.color * l.intensity,
                    l.radius,
                )
            })
            .collect();
        let count = lamps.len().min(MAX_CORRECTED_LAMPS);
        history.record(self.stage.frame_index, lamps, self.stage.eye)?;
        let p = &self.bubbles.pipelines.program;
        p.set_uniform("LampHistory", history.texture().clone());
        p.set_uniform("LampCount", count as i32);
        p.set_uniform(
            "LampRowNow",
            LampHistory::row(self.stage.frame_index) as i32,
        );
        Ok(())
    }

    /// Probe `p`'s faces as the lamp correction needs them: where each was captured
    /// (relative to the eye) and its row in the history.
    pub(super) fn captured_faces(&self, p: usize) -> [draw::CapturedFace; 6] {
        let probe = &self.reflections.probes[p];
        let frames = probe.capture_frames();
        let eyes = probe.capture_eyes();
        std::array::from_fn(|f| {
            let eye = eyes[f]?;
            let row =
                frames[f].and_then(|c| LampHistory::row_of_capture(c, self.stage.frame_index));
            Some(((eye - self.stage.eye).as_vec3(), row))
        })
    }
}
