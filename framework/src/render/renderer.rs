//! The renderer: binds targets, applies render state, sets automatic uniforms and draws
//! geometry nodes. RenderChimp's `Renderer::setRenderTarget`, `render(geometry)` and
//! `render(geometries, program)`, without its global state.

use super::auto_uniforms::AutoValue;
use super::{Blend, CameraView, Cull, DepthFunc, LayeredViews, RenderState, Views};
use crate::resources::{RenderTarget, ShaderProgram, Uniforms};
use crate::scene::{Frustum, NodeId, World};
use crate::{Error, Gl, GlContext, Result};
use glam::{Mat4, Vec4};
use glow::HasContext;

/// The layered variants' `int Layers[MAX_VIEWS]`: each view's target layer
/// (`shaders/common/views_vertex.glsl`).
const LAYERS_UNIFORM: &str = "Layers";

/// Counts since the last [`Renderer::reset_stats`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DrawStats {
    /// Draw calls issued.
    pub draw_calls: u32,
    /// Geometry skipped by frustum culling.
    pub culled: u32,
}

/// Issues draws. One per context; holds no scene data.
pub struct Renderer {
    gl: Gl,
    applied: Option<RenderState>,
    size: (u32, u32),
    /// A VAO with no attributes, for full-screen triangles made from `gl_VertexID`
    /// (a core profile needs some VAO bound to draw).
    empty_vao: glow::VertexArray,
    stats: DrawStats,
    /// The frustum of the last view drawn from, keyed by its view-projection matrix, so
    /// culling does not rebuild it for every node.
    frustum: Option<(glam::Mat4, Frustum)>,
}

impl Renderer {
    /// A renderer for `context`.
    pub fn new(context: &GlContext) -> Result<Self> {
        let gl = context.gl().clone();
        let empty_vao = unsafe { gl.create_vertex_array().map_err(Error::Gl)? };
        Ok(Renderer {
            gl,
            applied: None,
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

    /// Binds `target` for drawing and sets the viewport to its size.
    pub fn set_render_target(&mut self, target: &RenderTarget) {
        unsafe {
            self.gl
                .bind_framebuffer(glow::FRAMEBUFFER, Some(target.raw()));
        }
        self.set_viewport(target.width(), target.height());
    }

    /// Binds the default framebuffer (the window) of the given size.
    pub fn set_screen(&mut self, width: u32, height: u32) {
        unsafe {
            self.gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
        self.set_viewport(width, height);
    }

    fn set_viewport(&mut self, width: u32, height: u32) {
        self.size = (width, height);
        unsafe { self.gl.viewport(0, 0, width as i32, height as i32) }
    }

    /// The size of the bound target.
    pub fn target_size(&self) -> (u32, u32) {
        self.size
    }

    /// Clears colour (if given) and depth (if `depth`) of the bound target.
    pub fn clear(&mut self, color: Option<Vec4>, depth: bool) {
        let mut mask = 0;
        unsafe {
            if let Some(c) = color {
                self.gl.color_mask(true, true, true, true);
                self.gl.clear_color(c.x, c.y, c.z, c.w);
                mask |= glow::COLOR_BUFFER_BIT;
            }
            if depth {
                // Clearing depth obeys the depth mask.
                self.gl.depth_mask(true);
                self.applied = self.applied.map(|s| RenderState {
                    depth_write: true,
                    ..s
                });
                self.gl.clear_depth_f32(super::depth::CLEAR_DEPTH);
                mask |= glow::DEPTH_BUFFER_BIT;
            }
            self.set_scissor(None);
            if mask != 0 {
                self.gl.clear(mask);
            }
        }
    }

    /// Restricts drawing to a rectangle `(x, y, w, h)` in pixels, or lifts it.
    pub fn set_scissor(&mut self, rect: Option<(i32, i32, i32, i32)>) {
        unsafe {
            match rect {
                Some((x, y, w, h)) => {
                    self.gl.enable(glow::SCISSOR_TEST);
                    self.gl.scissor(x, y, w, h);
                }
                None => self.gl.disable(glow::SCISSOR_TEST),
            }
        }
    }

    /// Applies a render state, changing only what differs from the last one applied.
    pub fn apply_state(&mut self, s: RenderState) {
        let old = self.applied;
        let changed = |f: fn(&RenderState) -> bool| old.is_none_or(|o| f(&o) != f(&s));
        let gl = &self.gl;
        unsafe {
            if changed(|s| s.depth_test) {
                toggle(gl, glow::DEPTH_TEST, s.depth_test);
            }
            if changed(|s| s.depth_write) {
                gl.depth_mask(s.depth_write);
            }
            if old.is_none_or(|o| o.depth_func != s.depth_func) {
                gl.depth_func(match s.depth_func {
                    DepthFunc::Nearer => glow::GREATER,
                    DepthFunc::NearerOrEqual => glow::GEQUAL,
                    DepthFunc::Always => glow::ALWAYS,
                });
            }
            if old.is_none_or(|o| o.blend != s.blend) {
                match s.blend {
                    Blend::None => gl.disable(glow::BLEND),
                    Blend::Alpha => {
                        gl.enable(glow::BLEND);
                        // Alpha of the destination is kept, so HDR targets stay opaque.
                        gl.blend_func_separate(
                            glow::SRC_ALPHA,
                            glow::ONE_MINUS_SRC_ALPHA,
                            glow::ZERO,
                            glow::ONE,
                        );
                    }
                    Blend::Additive => {
                        gl.enable(glow::BLEND);
                        gl.blend_func(glow::ONE, glow::ONE);
                    }
                    Blend::Premultiplied => {
                        gl.enable(glow::BLEND);
                        gl.blend_func_separate(
                            glow::ONE,
                            glow::ONE_MINUS_SRC_ALPHA,
                            glow::ZERO,
                            glow::ONE,
                        );
                    }
                }
            }
            if old.is_none_or(|o| o.cull != s.cull) {
                match s.cull {
                    Cull::None => gl.disable(glow::CULL_FACE),
                    Cull::Back => {
                        gl.enable(glow::CULL_FACE);
                        gl.cull_face(glow::BACK);
                    }
                    Cull::Front => {
                        gl.enable(glow::CULL_FACE);
                        gl.cull_face(glow::FRONT);
                    }
                }
            }
        }
        self.applied = Some(s);
    }

    /// Draws geometry node `id` with its program for `pass`, seen from `view`.
    /// Returns whether it drew (no program for the pass, hidden, or culled: no draw).
    pub fn render(&mut self, world: &World, view: &CameraView, id: NodeId, pass: &str) -> bool {
        let Some(program) = world.geometry(id).and_then(|g| g.program(pass)).cloned() else {
            return false;
        };
        self.draw_node(world, view, id, &program, None)
    }

    /// Draws each of `ids` with `program` instead of their own (e.g. a depth-only pass).
    pub fn render_with(
        &mut self,
        world: &World,
        view: &CameraView,
        ids: &[NodeId],
        program: &ShaderProgram,
    ) {
        for &id in ids {
            self.draw_node(world, view, id, program, None);
        }
    }

    /// Like [`Renderer::render`] with an explicit program, render state and extra
    /// uniforms applied after the geometry's (used e.g. to draw a bubble twice with
    /// different culling).
    pub fn render_node_with(
        &mut self,
        world: &World,
        view: &CameraView,
        id: NodeId,
        program: &ShaderProgram,
        state: RenderState,
        extra: Option<&Uniforms>,
    ) -> bool {
        // One view never fails (only building a layered variant can).
        self.render_node_in(world, Views::One(view), id, program, state, extra)
            .unwrap_or(false)
    }

    /// [`Renderer::render_node_with`] for one view or a layered set of views (one
    /// instanced draw with the program's layered variant, for the views the node is
    /// visible in). Errors only when the layered variant fails to build.
    pub fn render_node_in(
        &mut self,
        world: &World,
        views: Views,
        id: NodeId,
        program: &ShaderProgram,
        state: RenderState,
        extra: Option<&Uniforms>,
    ) -> Result<bool> {
        let saved = program.render_state();
        program.set_render_state(state);
        let drew = match views {
            Views::One(view) => Ok(self.draw_node(world, view, id, program, extra)),
            Views::Layered(views) => self.draw_node_layered(world, views, id, program, extra),
        };
        program.set_render_state(saved);
        drew
    }

    /// [`Renderer::render_pass`] for one view or a layered set of views.
    pub fn render_pass_in(
        &mut self,
        world: &World,
        views: Views,
        pass: &str,
        exclude: &[NodeId],
    ) -> Result<()> {
        let Views::Layered(layered) = views else {
            self.render_pass(world, views.view(0), pass, exclude);
            return Ok(());
        };
        for id in pass_nodes(world, pass, exclude) {
            let program = world
                .geometry(id)
                .and_then(|g| g.program(pass))
                .cloned()
                .expect("filtered by pass");
            self.draw_node_layered(world, layered, id, &program, None)?;
        }
        Ok(())
    }

    /// Draws every visible geometry node that has a program for `pass`, except those in
    /// `exclude`, culling against the view frustum by each node's bounding sphere.
    pub fn render_pass(
        &mut self,
        world: &World,
        view: &CameraView,
        pass: &str,
        exclude: &[NodeId],
    ) {
        for id in pass_nodes(world, pass, exclude) {
            self.render(world, view, id, pass);
        }
    }

    /// The node's world matrix and world-space bounding sphere (`None` when unbounded).
    fn placed_bound(world: &World, id: NodeId) -> (Mat4, Option<(glam::Vec3, f32)>) {
        let model = world.world_matrix(id);
        let radius = world.geometry(id).map_or(f32::INFINITY, |g| g.bound_radius);
        if !radius.is_finite() {
            return (model, None);
        }
        let scale = model
            .x_axis
            .length()
            .max(model.y_axis.length())
            .max(model.z_axis.length());
        (model, Some((model.w_axis.truncate(), radius * scale)))
    }

    /// One instanced draw of node `id` with `program`'s layered variant, one instance
    /// per view in `views` that sees the node's bounding sphere.
    fn draw_node_layered(
        &mut self,
        world: &World,
        views: &LayeredViews,
        id: NodeId,
        program: &ShaderProgram,
        extra: Option<&Uniforms>,
    ) -> Result<bool> {
        let Some(geometry) = world.geometry(id) else {
            return Ok(false);
        };
        if !world.is_visible(id) {
            return Ok(false);
        }
        let (model, bound) = Self::placed_bound(world, id);
        let seen;
        let views = match bound {
            Some((centre, radius)) => {
                seen = views.seeing_sphere(centre, radius);
                &seen
            }
            None => views,
        };
        if views.is_empty() {
            self.stats.culled += 1;
            return Ok(false);
        }
        let variant = program.layered()?;
        self.apply_state(program.render_state());
        unsafe { self.gl.use_program(Some(variant.raw())) }
        let mut unit = 0;
        variant.upload(Some(&geometry.uniforms), &mut unit);
        if let Some(extra) = extra {
            variant.upload_only(extra, &mut unit);
        }
        self.set_automatic_layered(&variant, model, views);
        geometry.vertex_array.draw(views.len() as u32);
        self.stats.draw_calls += 1;
        Ok(true)
    }

    fn draw_node(
        &mut self,
        world: &World,
        view: &CameraView,
        id: NodeId,
        program: &ShaderProgram,
        extra: Option<&Uniforms>,
    ) -> bool {
        let Some(geometry) = world.geometry(id) else {
            return false;
        };
        if !world.is_visible(id) {
            return false;
        }
        let (model, bound) = Self::placed_bound(world, id);
        if let Some((centre, radius)) = bound {
            if !self.frustum_of(view).intersects_sphere(centre, radius) {
                self.stats.culled += 1;
                return false;
            }
        }
        self.use_program(program);
        let mut unit = 0;
        program.upload(Some(&geometry.uniforms), &mut unit);
        if let Some(extra) = extra {
            program.upload_only(extra, &mut unit);
        }
        self.set_automatic(program, model, view);
        geometry.vertex_array.draw(1);
        self.stats.draw_calls += 1;
        true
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

    fn use_program(&mut self, program: &ShaderProgram) {
        self.apply_state(program.render_state());
        unsafe { self.gl.use_program(Some(program.raw())) }
    }

    fn set_automatic(&self, program: &ShaderProgram, model: glam::Mat4, view: &CameraView) {
        for (auto, location, _) in program.automatic() {
            unsafe {
                match auto.value(model, view) {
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
                match auto.value(model, view) {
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

    /// Draws `vertices` vertices made by `program`'s vertex shader from `gl_VertexID`
    /// (no vertex buffer): a full-screen triangle, a screen rectangle. With layered
    /// `views`, one instance per view through the program's layered variant. `uniforms`
    /// are applied after the program's own; automatic uniforms get the views with an
    /// identity world.
    pub fn draw_procedural(
        &mut self,
        program: &ShaderProgram,
        uniforms: &Uniforms,
        views: Option<Views>,
        vertices: i32,
    ) -> Result<()> {
        let Some(Views::Layered(layered)) = views else {
            self.draw_generated(program, uniforms, views.map(|v| *v.view(0)), vertices);
            return Ok(());
        };
        if layered.is_empty() {
            return Ok(());
        }
        let variant = program.layered()?;
        self.apply_state(program.render_state());
        unsafe { self.gl.use_program(Some(variant.raw())) }
        let mut unit = 0;
        variant.upload(Some(uniforms), &mut unit);
        self.set_automatic_layered(&variant, Mat4::IDENTITY, layered);
        self.draw_empty(vertices, layered.len());
        Ok(())
    }

    fn draw_generated(
        &mut self,
        program: &ShaderProgram,
        uniforms: &Uniforms,
        view: Option<CameraView>,
        vertices: i32,
    ) {
        self.use_program(program);
        let mut unit = 0;
        program.upload(Some(uniforms), &mut unit);
        if let Some(view) = view {
            self.set_automatic(program, glam::Mat4::IDENTITY, &view);
        }
        self.draw_empty(vertices, 1);
    }

    /// Draws `vertices` vertices `instances` times from the attribute-less VAO.
    fn draw_empty(&mut self, vertices: i32, instances: usize) {
        unsafe {
            self.gl.bind_vertex_array(Some(self.empty_vao));
            if instances > 1 {
                self.gl
                    .draw_arrays_instanced(glow::TRIANGLES, 0, vertices, instances as i32);
            } else {
                self.gl.draw_arrays(glow::TRIANGLES, 0, vertices);
            }
        }
        self.stats.draw_calls += 1;
    }

    /// Draws a full-screen triangle with `program` (its vertex shader makes the corners
    /// from `gl_VertexID`; see `shaders/common/fullscreen.glsl`), applying `uniforms`
    /// after the program's own. Automatic uniforms get `view` with an identity world.
    pub fn draw_fullscreen(
        &mut self,
        program: &ShaderProgram,
        uniforms: &Uniforms,
        view: Option<&CameraView>,
    ) {
        self.draw_generated(program, uniforms, view.copied(), 3);
    }

    /// Counts since the last reset.
    pub fn stats(&self) -> DrawStats {
        self.stats
    }

    /// Zeroes the counts.
    pub fn reset_stats(&mut self) {
        self.stats = DrawStats::default();
    }

    /// Forgets the cached render state (after GL state was changed behind our back).
    pub fn invalidate_state(&mut self) {
        self.applied = None;
    }
}

/// The geometry nodes with a program for `pass`, less `exclude`.
fn pass_nodes(world: &World, pass: &str, exclude: &[NodeId]) -> Vec<NodeId> {
    world
        .geometries()
        .filter(|(id, g)| g.program(pass).is_some() && !exclude.contains(id))
        .map(|(id, _)| id)
        .collect()
}

unsafe fn toggle(gl: &glow::Context, cap: u32, on: bool) {
    if on {
        gl.enable(cap)
    } else {
        gl.disable(cap)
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
