//! The meshes that draw bubbles into cube faces: each bubble's mesh wobbled once a
//! frame, at the level its size in the faces about to be captured calls for.

use super::captures::Surroundings;
use super::planning::ProbePlan;
use super::state::{LevelMesh, Reflections};
use crate::render::app::draw::drawn_in_face;
use crate::render::app::{wobble_uniforms, BubblePipelines};
use crate::render::tessellation::{lod_for_radius, projected_radius, Tessellations};
use crate::Error;
use framework::VertexArray;
use glam::Vec3;
use std::rc::Rc;

impl Reflections {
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
        let variant = ctx.bubbles.pipelines.variant.pre_wobbled();
        if self.face_bubble.as_ref().map(|p| p.variant) != Some(variant) {
            self.face_bubble = Some(BubblePipelines::new(&ctx.bubbles.program, variant)?);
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
