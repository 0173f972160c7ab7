//! Capturing a probe's faces, and the world's changes that make faces out of date. The
//! rest of the app lends what a frame needs ([`Surroundings`]); what is planned is in
//! `planning.rs`, how bubbles are pointed at maps in `maps.rs`, the meshes that draw
//! bubbles into faces in `face_meshes.rs`.

use super::capture_cost::{capture_ms, CaptureLoad};
use super::capture_timing::CaptureTiming;
use super::invalidation::ChangeKind;
use super::settings::Schedule;
use super::state::Reflections;
use crate::cli::scene::Scene;
use crate::render::app::draw::{
    draw_bubbles_except, drawn_in_face, BubbleDraw, FaceDetail, WobbledFaces,
};
use crate::render::app::parts::{BubbleSet, Gpu, Stage};
use crate::render::app::{FrameStats, Sidedness};
use crate::Error;
use framework::render::{LayeredViews, Refresh, Views};
use framework::{CubeFace, NodeId, Renderer};
use glam::Vec3;

/// What the reflections need of the rest of the app in a frame: the scene's settings,
/// the world, the GPU, the bubbles, the frame's size and its counts.
pub(crate) struct Surroundings<'a> {
    pub scene: &'a Scene,
    pub stage: &'a mut Stage,
    pub gpu: &'a mut Gpu,
    pub bubbles: &'a BubbleSet,
    pub size: (u32, u32),
    pub stats: &'a mut FrameStats,
    /// Where each capture's wall time goes, when timed (`capture_timing.rs`).
    pub timing: Option<&'a mut Vec<CaptureTiming>>,
}

/// The views of other bubbles that the six faces of a probe of `size`² faces with
/// bubbles `members`, at `eye`, see — drawn or not (a bubble without a map yet is left
/// out of a capture, but will be in the next) — and how many other bubbles there are:
/// what the cost model predicts the next capture's bubble views from. All six, whichever
/// were captured: a face that looks away from the others would make the next capture of
/// all six look free. A bubble near the probe spans two or three faces, so a face count
/// is no fixed share of the bubbles.
fn bubble_views_seen(
    ctx: &Surroundings,
    eye: glam::Vec3,
    size: u32,
    members: &[usize],
) -> (u32, usize) {
    if !ctx.scene.render.reflect_bubbles {
        return (0, 0);
    }
    let views = LayeredViews::cube(eye, &CubeFace::ALL, 0.02, ctx.scene.camera.far);
    // As its wobbled mesh a bubble is one draw of both walls; otherwise its back faces,
    // then its front faces: two views a face.
    let draws = if ctx.scene.reflections.face_bubbles_as_mesh() {
        1
    } else {
        match ctx.bubbles.sidedness {
            Sidedness::TwoPass => 2,
            Sidedness::SinglePass => 1,
        }
    };
    let mut seen = 0;
    let mut others = 0;
    for (i, b) in ctx.bubbles.list.iter().enumerate() {
        if members.contains(&i) {
            continue;
        }
        others += 1;
        let (centre, radius) = (ctx.stage.world.world_position(b.node), b.bound_radius());
        if drawn_in_face(radius, (centre - eye).length(), size) {
            seen += draws * views.count_seeing_sphere(centre, radius) as u32;
        }
    }
    (seen, others)
}

/// The lights whose range comes within a capture's far plane of `at`: the lights a
/// probe there shades, each at every texel it reaches (the cost model's lights).
pub(crate) fn lights_reaching(ctx: &Surroundings, at: Vec3) -> u32 {
    let far = ctx.scene.camera.far;
    let world = &ctx.stage.world;
    world
        .lights()
        .filter(|(_, light, position)| (*position - at).length() < far + light.radius)
        .count() as u32
}

/// Above this many changed regions in a frame, faces are invalidated wholesale.
const MAX_TRACKED_CHANGES: usize = 4096;

impl Reflections {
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
            wobbled: self.face_bubble.as_ref().map(|pipelines| WobbledFaces {
                meshes: &self.face_wobbled,
                pipelines,
            }),
        };
        let (world, bubbles, skip) = (&ctx.stage.world, &ctx.bubbles.list, &skip);
        let how = BubbleDraw {
            pipelines: &ctx.bubbles.pipelines,
            sidedness: ctx.bubbles.sidedness,
            lamps: None,
            silhouettes: None,
        };
        let started = ctx.timing.is_some().then(|| {
            ctx.gpu.renderer.finish();
            std::time::Instant::now()
        });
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
        let scene_views = views_drawn - bubble_views;
        // Only the adaptive schedule prices captures before it makes them.
        if matches!(ctx.scene.reflections.schedule, Schedule::Adaptive { .. }) {
            let probe = &self.probes[p];
            let (seen, others) = bubble_views_seen(ctx, eye, probe.size(), &probe.members);
            self.probes[p].record_draws(seen, 6, others);
        }
        let size = self.probes[p].size();
        let lights = lights_reaching(ctx, eye);
        let load = CaptureLoad {
            face_size: size,
            bubble_views_per_face: bubble_views as f32 / faces.len().max(1) as f32,
            lights,
        };
        ctx.stats.capture_ms_estimated += capture_ms(load, faces.len());
        ctx.stats.capture_view_draws += views_drawn;
        ctx.stats.probes_captured += 1;
        ctx.stats.capture_texels += faces.len() as u64 * (size as u64).pow(2);
        let done = ctx.gpu.deferred.stats();
        ctx.stats.cube_faces += faces.len() as u32;
        ctx.stats.faces_geometry += done.scenes - before.scenes;
        ctx.stats.faces_relit += done.relit - before.relit;
        ctx.stats.faces_recomposited += done.recomposited - before.recomposited;
        ctx.stats.bubble_draws += draws;
        if let (Some(timing), Some(started)) = (ctx.timing.as_deref_mut(), started) {
            ctx.gpu.renderer.finish();
            timing.push(CaptureTiming {
                face_size: size,
                faces: faces.len() as u32,
                scene_views,
                bubble_views,
                lights,
                full: done.scenes - before.scenes,
                relit: done.relit - before.relit,
                recomposited: done.recomposited - before.recomposited,
                ms: started.elapsed().as_secs_f64() * 1e3,
            });
        }
        Ok(())
    }
}
