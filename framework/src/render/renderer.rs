//! The renderer: a small, fixed vocabulary for drawing (sokol's, reduced).
//!
//! ```text
//! begin_pass(target, clear)      bind a target, set the viewport, clear or keep it
//!   apply_pipeline(&pipeline)    the program and its render state
//!   apply_uniforms(&uniforms)    values for the draws that follow (after the node's own)
//!   draw(Draw::node(..) | Draw::fullscreen() | Draw::vertices(..))
//! end_pass()
//! ```
//!
//! A draw is seen from one view or from a layered set of views (one instanced draw into
//! the layers of a cube map, through the program's layered variant). Everything else —
//! the deferred stages, cube captures, the bubbles — is written with these five calls;
//! [`Renderer::draw_scene_pass`] is the loop "each node with a pipeline for this pass:
//! apply it, draw the node" that RenderChimp called `render(world)`.

use super::{CameraView, ClearAction, Draw, LayeredViews, PassTarget, Views};
use crate::resources::TextureUnits;
use crate::resources::{
    AutoValue, Pipeline, RenderState, ShaderProgram, Stencil, Uniforms, VertexArray,
};
use crate::scene::{Frustum, NodeId, World};
use crate::{Error, Gl, GlContext, Result};
use glam::Mat4;
use glow::HasContext;
use std::rc::Rc;

/// The layered variants' `int Layers[MAX_VIEWS]`: each view's target layer
/// (`shaders/framework/common/views_vertex.glsl`).
const LAYERS_UNIFORM: &str = "Layers";

/// Counts since the last [`Renderer::reset_stats`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DrawStats {
    /// Passes begun.
    pub passes: u32,
    /// Draw calls issued.
    pub draw_calls: u32,
    /// Views drawn into: a draw counts once per view it reaches, so one layered draw
    /// seen by four faces counts four, as four six-pass draws would — a measure of
    /// work that does not depend on the capture mode.
    pub view_draws: u32,
    /// Geometry skipped by frustum culling.
    pub culled: u32,
}

/// Issues draws. One per context; holds no scene data.
pub struct Renderer {
    gl: Gl,
    /// The GL state last set, to change only what differs.
    applied_state: Option<RenderState>,
    pipeline: Option<Rc<Pipeline>>,
    uniforms: Uniforms,
    in_pass: bool,
    /// The open pass's framebuffer (`None`: the window's).
    target: Option<glow::Framebuffer>,
    /// The region the passes begun from now on draw and clear, `[x, y, width, height]`
    /// (the scissor test; `None`: the whole target).
    clip: Option<[i32; 4]>,
    size: (u32, u32),
    /// A VAO with no attributes, for [`Draw::Vertices`] (a core profile needs some VAO
    /// bound to draw).
    empty_vao: glow::VertexArray,
    stats: DrawStats,
    /// The frustum of the last view drawn from, keyed by its view-projection matrix, so
    /// culling does not rebuild it for every node.
    frustum: Option<(Mat4, Frustum)>,
}

impl Renderer {
    /// A renderer for `context`.
    pub fn new(context: &GlContext) -> Result<Self> {
        let gl = context.gl().clone();
        let empty_vao = unsafe { gl.create_vertex_array().map_err(Error::Gl)? };
        Ok(Renderer {
            gl,
            applied_state: None,
            pipeline: None,
            uniforms: Uniforms::new(),
            in_pass: false,
            target: None,
            clip: None,
            size: (0, 0),
            empty_vao,
            stats: DrawStats::default(),
            frustum: None,
        })
    }

    /// The GL function table.
    pub fn gl(&self) -> &Gl {
        &self.gl
    }

    /// Starts a pass: binds `target`, sets the viewport to its size and applies `clear`.
    ///
    /// # Panics
    /// If a pass is already open (passes do not nest).
    pub fn begin_pass<'t>(&mut self, target: impl Into<PassTarget<'t>>, clear: ClearAction) {
        assert!(!self.in_pass, "begin_pass inside a pass: end_pass first");
        self.in_pass = true;
        self.stats.passes += 1;
        let (fbo, (width, height)) = match target.into() {
            PassTarget::Screen(w, h) => (None, (w, h)),
            PassTarget::Target(t) => (Some(t.raw()), (t.width(), t.height())),
        };
        self.size = (width, height);
        self.target = fbo;
        let gl = &self.gl;
        unsafe {
            gl.bind_framebuffer(glow::FRAMEBUFFER, fbo);
            gl.viewport(0, 0, width as i32, height as i32);
            let mut mask = 0;
            if let Some(c) = clear.color {
                gl.color_mask(true, true, true, true);
                gl.clear_color(c.x, c.y, c.z, c.w);
                mask |= glow::COLOR_BUFFER_BIT;
            }
            if clear.depth {
                // Clearing depth obeys the depth mask; the stencil (where the depth has
                // one: its marks, `Stencil`) the stencil write mask, which only
                // `Stencil::Only` leaves at 0, so a state with it is no longer the one set.
                gl.depth_mask(true);
                gl.stencil_mask(0xff);
                self.applied_state = self
                    .applied_state
                    .map(|s| RenderState {
                        depth_write: true,
                        ..s
                    })
                    .filter(|s| !matches!(s.stencil, Stencil::Only(_)));
                gl.clear_depth_f32(crate::depth::CLEAR_DEPTH);
                gl.clear_stencil(0);
                mask |= glow::DEPTH_BUFFER_BIT | glow::STENCIL_BUFFER_BIT;
            }
            match self.clip {
                Some([x, y, w, h]) => {
                    gl.enable(glow::SCISSOR_TEST);
                    gl.scissor(x, y, w, h);
                }
                None => gl.disable(glow::SCISSOR_TEST),
            }
            if mask != 0 {
                gl.clear(mask);
            }
        }
    }

    /// Limits the passes begun from now on to `region` (`x, y, width, height` in pixels
    /// from the bottom left; the scissor test: draws, clears and copies outside it leave
    /// the target as it was), or lets them cover their whole target again (`None`). For
    /// a frame part of which is hidden (the window's panel): what nobody sees is not
    /// shaded.
    pub fn clip_passes(&mut self, region: Option<(u32, u32, u32, u32)>) {
        let int = |v: u32| v.min(i32::MAX as u32) as i32;
        self.clip = region.map(|(x, y, w, h)| [int(x), int(y), int(w), int(h)]);
    }

    /// Copies `source`'s first colour attachment, texel for texel, into the open pass's
    /// target (a framebuffer blit: no program, blending or colour mask applies; the
    /// pass's clip does).
    ///
    /// # Panics
    /// Outside a pass, or if `source` is not the open target's size.
    pub fn copy_colour_from(&mut self, source: &crate::RenderTarget) {
        self.blit_from(source, "copy_colour_from", glow::COLOR_BUFFER_BIT);
    }

    /// Copies `source`'s depth into the open pass's target, which must have the same
    /// size and depth format: a snapshot that a later pass samples while the original
    /// stays attached to its target for the depth test. (Sampling the attached texture
    /// itself, with depth writes off, cost the bubbles' pass on llvmpipe more than twice
    /// what the copy and the test of the copy do: docs/notebook.md, "twelfth pass".)
    ///
    /// # Panics
    /// Outside a pass, or when the sizes differ.
    pub fn copy_depth_from(&mut self, source: &crate::RenderTarget) {
        self.blit_from(source, "copy_depth_from", glow::DEPTH_BUFFER_BIT);
    }

    /// Blits the buffers of `mask` from `source` (colour: its first attachment) into the
    /// open pass's target, the same size.
    fn blit_from(&mut self, source: &crate::RenderTarget, caller: &str, mask: u32) {
        assert!(self.in_pass, "{caller} outside a pass");
        let (w, h) = self.size;
        assert_eq!(
            (source.width(), source.height()),
            (w, h),
            "{caller}: '{}' is not the target's size",
            source.name()
        );
        let gl = &self.gl;
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(source.raw()));
            if mask == glow::COLOR_BUFFER_BIT {
                gl.read_buffer(glow::COLOR_ATTACHMENT0);
            }
            let (w, h) = (w as i32, h as i32);
            gl.blit_framebuffer(0, 0, w, h, 0, 0, w, h, mask, glow::NEAREST);
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, self.target);
        }
    }

    /// Ends the pass begun last.
    ///
    /// # Panics
    /// If no pass is open.
    pub fn end_pass(&mut self) {
        assert!(self.in_pass, "end_pass without begin_pass");
        self.in_pass = false;
        self.pipeline = None;
        if self.clip.is_some() {
            // Nothing between passes (a blit, a mipmap) is clipped.
            unsafe { self.gl.disable(glow::SCISSOR_TEST) }
        }
    }

    /// Someone else drew with the context (the window's panel): the state this renderer
    /// last applied is unknown, so the next pipeline sets all of it again, and the
    /// scissor test is off (a pass sets it again: `clip_passes`).
    pub fn forget_state(&mut self) {
        self.applied_state = None;
        unsafe { self.gl.disable(glow::SCISSOR_TEST) }
    }

    /// Waits until GL has finished everything issued so far (for timing a piece of
    /// work alone: a software rasteriser runs binned work only when something forces it).
    pub fn finish(&self) {
        unsafe { self.gl.finish() }
    }

    /// The size of the open pass's target.
    pub fn target_size(&self) -> (u32, u32) {
        self.size
    }

    /// Makes `pipeline` the one the next draws use, sets its render state, and forgets
    /// the uniforms applied with the previous pipeline.
    pub fn apply_pipeline(&mut self, pipeline: &Rc<Pipeline>) {
        assert!(self.in_pass, "apply_pipeline outside a pass");
        self.applied_state = Some(super::gl_state::apply(
            &self.gl,
            self.applied_state,
            pipeline.state(),
        ));
        self.pipeline = Some(pipeline.clone());
        self.uniforms = Uniforms::new();
    }

    /// Values for the draws that follow with the current pipeline, uploaded after the
    /// program's defaults and the node's own uniforms (so they win).
    pub fn apply_uniforms(&mut self, uniforms: &Uniforms) {
        self.uniforms = uniforms.clone();
    }

    /// Draws with the current pipeline. Returns whether anything was drawn (a hidden
    /// node, or one no view sees, is not). Errors only when the program's layered
    /// variant fails to build.
    ///
    /// # Panics
    /// Outside a pass, or with no pipeline applied.
    pub fn draw(&mut self, what: Draw) -> Result<bool> {
        assert!(self.in_pass, "draw outside a pass");
        let program = self
            .pipeline
            .as_ref()
            .expect("draw before apply_pipeline")
            .program()
            .clone();
        match what {
            Draw::Node {
                world,
                id,
                views,
                mesh,
            } => self.draw_node(world, id, views, mesh, &program),
            Draw::Vertices { count, views } => {
                self.draw_vertices(count, views, &program)?;
                Ok(true)
            }
        }
    }

    /// Every visible geometry node with a pipeline for `pass`, except those in
    /// `exclude`, drawn with that pipeline from `views` (culled per view).
    pub fn draw_scene_pass(
        &mut self,
        world: &World,
        views: Views,
        pass: &str,
        exclude: &[NodeId],
    ) -> Result<()> {
        for (id, geometry) in world.geometries() {
            let Some(pipeline) = geometry.pipeline(pass) else {
                continue;
            };
            if exclude.contains(&id) {
                continue;
            }
            self.apply_pipeline(pipeline);
            self.draw(Draw::node(world, id, views))?;
        }
        Ok(())
    }

    /// Runs `program`'s vertex stage once over every vertex of `source` (as points, no
    /// rasterisation) with the program's defaults and then `uniforms`, and writes its
    /// transform-feedback outputs into `into`'s vertex buffer, vertex for vertex: work
    /// done per vertex once, to draw `into` many times after. The program is one made by
    /// `ShaderProgram::load_feedback` whose outputs fill `into`'s layout. Outside a pass.
    ///
    /// # Panics
    /// Inside a pass.
    pub fn transform_vertices(
        &mut self,
        program: &ShaderProgram,
        uniforms: &Uniforms,
        source: &VertexArray,
        into: &VertexArray,
    ) -> Result<()> {
        assert!(!self.in_pass, "transform_vertices inside a pass");
        if into.vertex_count() != source.vertex_count() {
            return Err(Error::Invalid {
                what: "transform feedback".into(),
                reason: format!(
                    "{} source vertices into a buffer of {}",
                    source.vertex_count(),
                    into.vertex_count()
                ),
            });
        }
        let gl = &self.gl;
        unsafe {
            gl.use_program(Some(program.raw()));
            let mut units = TextureUnits::default();
            program.upload(Some(uniforms), &mut units);
            program.park_samplers_without_texture(&units);
            gl.enable(glow::RASTERIZER_DISCARD);
            gl.bind_buffer_base(
                glow::TRANSFORM_FEEDBACK_BUFFER,
                0,
                Some(into.vertex_buffer()),
            );
            gl.begin_transform_feedback(glow::POINTS);
            gl.bind_vertex_array(Some(source.raw()));
            gl.draw_arrays(glow::POINTS, 0, source.vertex_count() as i32);
            gl.end_transform_feedback();
            gl.bind_buffer_base(glow::TRANSFORM_FEEDBACK_BUFFER, 0, None);
            gl.disable(glow::RASTERIZER_DISCARD);
        }
        self.stats.draw_calls += 1;
        self.stats.view_draws += 1;
        Ok(())
    }

    /// Counts since the last reset.
    pub fn stats(&self) -> DrawStats {
        self.stats
    }

    /// Zeroes the counts.
    pub fn reset_stats(&mut self) {
        self.stats = DrawStats::default();
    }

    /// The node's world matrix and world-space bounding sphere (`None` when unbounded).
    fn placed_bound(world: &World, id: NodeId) -> (Mat4, Option<(glam::Vec3, f32)>) {
        let model = world.world_matrix(id);
        let bound = world.geometry(id).and_then(|g| g.world_bound(&model));
        (model, bound)
    }

    fn draw_node(
        &mut self,
        world: &World,
        id: NodeId,
        views: Views,
        mesh: Option<&VertexArray>,
        program: &ShaderProgram,
    ) -> Result<bool> {
        let Some(geometry) = world.geometry(id) else {
            return Ok(false);
        };
        let mesh = mesh.unwrap_or(&*geometry.vertex_array);
        if !world.is_visible(id) {
            return Ok(false);
        }
        let (model, bound) = Self::placed_bound(world, id);
        // The program's variant for this node's options (a program without options
        // draws itself): the frame's uniforms win over the node's, as they do on upload.
        let variant = program.variant_for(&[&self.uniforms, &geometry.uniforms])?;
        let program = variant.as_deref().unwrap_or(program);
        match views {
            Views::One(view) => {
                if let Some((centre, radius)) = bound {
                    if !self.frustum_of(view).intersects_sphere(centre, radius) {
                        self.stats.culled += 1;
                        return Ok(false);
                    }
                }
                self.use_program(program, Some(&geometry.uniforms));
                self.set_automatic(program, model, view);
                mesh.draw(1);
                self.stats.view_draws += 1;
            }
            Views::Layered(all) => {
                let seen;
                let layered = match bound {
                    Some((centre, radius)) => {
                        seen = all.seeing_sphere(centre, radius);
                        &seen
                    }
                    None => all,
                };
                if layered.is_empty() {
                    self.stats.culled += 1;
                    return Ok(false);
                }
                let variant = program.layered()?;
                self.use_program(&variant, Some(&geometry.uniforms));
                self.set_automatic_layered(&variant, model, layered);
                mesh.draw(layered.len() as u32);
                self.stats.view_draws += layered.len() as u32;
            }
        }
        self.stats.draw_calls += 1;
        Ok(true)
    }

    fn draw_vertices(
        &mut self,
        count: i32,
        views: Option<Views>,
        program: &ShaderProgram,
    ) -> Result<()> {
        let instances = match views {
            Some(Views::Layered(layered)) => {
                if layered.is_empty() {
                    return Ok(());
                }
                let variant = program.layered()?;
                self.use_program(&variant, None);
                self.set_automatic_layered(&variant, Mat4::IDENTITY, layered);
                layered.len()
            }
            Some(Views::One(view)) => {
                self.use_program(program, None);
                self.set_automatic(program, Mat4::IDENTITY, view);
                1
            }
            None => {
                self.use_program(program, None);
                1
            }
        };
        self.stats.view_draws += instances as u32;
        unsafe {
            self.gl.bind_vertex_array(Some(self.empty_vao));
            if instances > 1 {
                self.gl
                    .draw_arrays_instanced(glow::TRIANGLES, 0, count, instances as i32);
            } else {
                self.gl.draw_arrays(glow::TRIANGLES, 0, count);
            }
        }
        self.stats.draw_calls += 1;
        Ok(())
    }

    fn frustum_of(&mut self, view: &CameraView) -> Frustum {
        let vp = view.view_projection();
        match self.frustum {
            Some((m, f)) if m == vp => f,
            _ => {
                let f = Frustum::from_matrix(vp);
                self.frustum = Some((vp, f));
                f
            }
        }
    }

    /// Binds `program` and uploads its defaults, then `own` (a node's uniforms), then
    /// the applied uniforms; textures take units in that order.
    fn use_program(&self, program: &ShaderProgram, own: Option<&Uniforms>) {
        unsafe { self.gl.use_program(Some(program.raw())) }
        let mut units = TextureUnits::default();
        match own {
            Some(own) => {
                program.upload(Some(own), &mut units);
                program.upload_only(&self.uniforms, &mut units);
            }
            None => program.upload(Some(&self.uniforms), &mut units),
        }
        program.park_samplers_without_texture(&units);
    }

    fn set_automatic(&self, program: &ShaderProgram, model: Mat4, view: &CameraView) {
        let at = view.auto_inputs(model);
        for (auto, location, _) in program.automatic() {
            unsafe {
                match auto.value(&at) {
                    AutoValue::Mat4(m) => self.gl.uniform_matrix_4_f32_slice(
                        Some(location),
                        false,
                        &m.to_cols_array(),
                    ),
                    AutoValue::Vec3(v) => {
                        self.gl.uniform_3_f32_slice(Some(location), &v.to_array())
                    }
                }
            }
        }
    }

    /// Sets the automatic uniforms of a layered variant: each is an array with one
    /// element per view, and `Layers` holds each view's target layer.
    fn set_automatic_layered(&self, program: &ShaderProgram, model: Mat4, views: &LayeredViews) {
        let mut flat: Vec<f32> = Vec::with_capacity(16 * views.len());
        for &(auto, location, length) in program.automatic() {
            // A per-view array gets one value per view; a plain uniform (one that does
            // not depend on the view, such as `World`) gets the first view's.
            flat.clear();
            let mut matrix = false;
            for view in views.views().iter().take(length) {
                match auto.value(&view.auto_inputs(model)) {
                    AutoValue::Mat4(m) => {
                        matrix = true;
                        flat.extend_from_slice(&m.to_cols_array());
                    }
                    AutoValue::Vec3(v) => flat.extend_from_slice(&v.to_array()),
                }
            }
            unsafe {
                if matrix {
                    self.gl
                        .uniform_matrix_4_f32_slice(Some(&location), false, &flat)
                } else {
                    self.gl.uniform_3_f32_slice(Some(&location), &flat)
                }
            }
        }
        if let Some(location) = program.location(LAYERS_UNIFORM) {
            unsafe { self.gl.uniform_1_i32_slice(Some(&location), views.layers()) }
        }
    }
}

impl Drop for Renderer {
    fn drop(&mut self) {
        unsafe {
            // A deleted program stays alive while it is current: release it.
            self.gl.use_program(None);
            self.gl.delete_vertex_array(self.empty_vao)
        }
    }
}
