//! Deferred shading, RenderChimp's final-assignment pipeline made reusable.
//!
//! 1. **G-buffer pass**: every geometry node with a `"gbuffer"` program writes
//!    albedo + specular (RGBA8), normal + emissive (RGBA16F) and depth (DEPTH32F,
//!    sampleable).
//! 2. **Light pass**: one full-screen triangle per point light, scissored to the
//!    light's screen rectangle, added into an RGBA16F accumulation target. Lights whose
//!    sphere is outside the frustum are skipped; no lights, no pass.
//! 3. **Composite**: ambient (sky-coloured, by normal) + lights + emissive, with the
//!    sky where nothing was drawn, into an RGBA16F HDR target — the frame's own HDR
//!    target (which shares the G-buffer's depth, so forward passes can depth-test
//!    against the scene) or any other target of the same size, e.g. one face of a cube
//!    map.
//! 4. **Tone map** ([`DeferredRenderer::tonemap`]): exposure, ACES fit, sRGB encoding.
//!
//! It renders from any [`CameraView`] into a target of any size; per-size targets are
//! made on first use and kept.

use super::{Blend, CameraView, RenderState, Renderer};
use crate::resources::{
    Attachment, DepthAttachment, RenderTarget, RenderTargetDesc, ShaderProgram, Texture,
    TextureFormat, Uniforms,
};
use crate::scene::{Light, NodeId, World};
use crate::{Gl, Result};
use glam::{Vec2, Vec3, Vec4};
use std::cell::OnceCell;
use std::collections::HashMap;
use std::path::Path;
use std::rc::Rc;

/// The procedural sky: a gradient from ground to horizon to zenith, and a sun.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sky {
    /// Linear radiance straight up.
    pub zenith: Vec3,
    /// At the horizon.
    pub horizon: Vec3,
    /// Below the horizon.
    pub ground: Vec3,
    /// Unit direction toward the sun.
    pub sun_direction: Vec3,
    /// The sun disc's radiance.
    pub sun_color: Vec3,
}

impl Default for Sky {
    fn default() -> Self {
        Sky {
            zenith: Vec3::new(0.18, 0.35, 0.85),
            horizon: Vec3::new(0.75, 0.82, 0.95),
            ground: Vec3::new(0.22, 0.2, 0.18),
            sun_direction: Vec3::new(0.4, 0.6, -0.7).normalize(),
            sun_color: Vec3::new(40.0, 36.0, 30.0),
        }
    }
}

/// What the last [`DeferredRenderer::render_scene`] calls did, summed since the last
/// reset.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DeferredStats {
    /// Scenes rendered (each is one G-buffer + light + composite sequence).
    pub scenes: u32,
    /// Light passes run (a scene with no visible lights runs none).
    pub light_passes: u32,
    /// Scenes whose light pass was skipped because no light touches the view.
    pub light_passes_skipped: u32,
    /// Lights drawn.
    pub lights_drawn: u32,
    /// Lights skipped because their sphere is outside the view.
    pub lights_culled: u32,
}

/// Where [`DeferredRenderer::render_view`] puts the tone-mapped image.
#[derive(Clone, Copy)]
pub enum Destination<'a> {
    /// The default framebuffer (the window).
    Screen,
    /// A render target (8-bit colour).
    Target(&'a RenderTarget),
}

/// A light that touches the view: the light, its position and its scissor rectangle.
type VisibleLight = (Light, Vec3, (i32, i32, i32, i32));

/// The targets of one resolution. The G-buffer always exists; the light accumulation
/// and HDR targets are made on first use, so a resolution used only for cube faces
/// (composited straight into the face) never allocates an HDR target, and a scene
/// without lights never allocates a light target.
pub struct FrameTargets {
    gl: Gl,
    size: (u32, u32),
    gbuffer: RenderTarget,
    light: OnceCell<RenderTarget>,
    hdr: OnceCell<RenderTarget>,
}

impl FrameTargets {
    fn new(gl: &Gl, width: u32, height: u32) -> Result<Self> {
        let gbuffer = RenderTarget::with_textures(
            gl,
            &format!("gbuffer {width}x{height}"),
            width,
            height,
            &[TextureFormat::Rgba8, TextureFormat::Rgba16F],
            Some(TextureFormat::Depth32F),
        )?;
        Ok(FrameTargets {
            gl: gl.clone(),
            size: (width, height),
            gbuffer,
            light: OnceCell::new(),
            hdr: OnceCell::new(),
        })
    }

    fn light(&self) -> Result<&RenderTarget> {
        if let Some(t) = self.light.get() {
            return Ok(t);
        }
        let (w, h) = self.size;
        let t = RenderTarget::with_textures(
            &self.gl,
            &format!("light accumulation {w}x{h}"),
            w,
            h,
            &[TextureFormat::Rgba16F],
            None,
        )?;
        Ok(self.light.get_or_init(|| t))
    }

    fn ensure_hdr(&self) -> Result<&RenderTarget> {
        if let Some(t) = self.hdr.get() {
            return Ok(t);
        }
        let (w, h) = self.size;
        let colour = Rc::new(Texture::empty(&self.gl, w, h, TextureFormat::Rgba16F)?);
        let t = RenderTarget::new(
            &self.gl,
            RenderTargetDesc {
                name: format!("hdr {w}x{h}"),
                colors: vec![Attachment::Texture(colour)],
                depth: DepthAttachment::Shared(
                    self.gbuffer.depth().expect("made with depth").clone(),
                ),
            },
        )?;
        Ok(self.hdr.get_or_init(|| t))
    }

    /// The HDR colour target (its depth is the G-buffer's). Exists once a scene was
    /// rendered into it (`render_scene` with no `out`).
    ///
    /// # Panics
    /// If no scene was rendered into this frame's own HDR target yet.
    pub fn hdr(&self) -> &RenderTarget {
        self.hdr
            .get()
            .expect("render_scene(…, None, …) makes the HDR target first")
    }
    /// The G-buffer (albedo+specular, normal+emissive, depth).
    pub fn gbuffer(&self) -> &RenderTarget {
        &self.gbuffer
    }
    /// The G-buffer's depth texture.
    pub fn depth(&self) -> Rc<Texture> {
        self.gbuffer
            .depth_texture()
            .expect("made with depth")
            .clone()
    }
    /// How many render targets this resolution has allocated (1 to 3).
    pub fn allocated(&self) -> usize {
        1 + self.light.get().is_some() as usize + self.hdr.get().is_some() as usize
    }
}

/// The deferred pipeline's programs, targets and lighting parameters.
pub struct DeferredRenderer {
    gl: Gl,
    light: ShaderProgram,
    composite: ShaderProgram,
    tonemap: ShaderProgram,
    frames: HashMap<(u32, u32), Rc<FrameTargets>>,
    targets_created: u32,
    /// The sky, also the colour of the ambient light.
    pub sky: Sky,
    /// Scale of the sky-coloured ambient term.
    pub ambient: f32,
    /// Exposure applied before tone mapping.
    pub exposure: f32,
    stats: DeferredStats,
}

impl DeferredRenderer {
    /// Loads the pipeline's programs from `shader_dir`.
    pub fn new(gl: &Gl, shader_dir: &Path) -> Result<Self> {
        let light = ShaderProgram::load(gl, shader_dir, "deferred_light", "")?;
        light.set_render_state(RenderState::fullscreen().with_blend(Blend::Additive));
        let composite = ShaderProgram::load(gl, shader_dir, "deferred_composite", "")?;
        composite.set_render_state(RenderState::fullscreen());
        let tonemap = ShaderProgram::load(gl, shader_dir, "tonemap", "")?;
        tonemap.set_render_state(RenderState::fullscreen());
        Ok(DeferredRenderer {
            gl: gl.clone(),
            light,
            composite,
            tonemap,
            frames: HashMap::new(),
            targets_created: 0,
            sky: Sky::default(),
            ambient: 0.35,
            exposure: 1.0,
            stats: DeferredStats::default(),
        })
    }

    /// The targets for a resolution, made on first use.
    pub fn frame(&mut self, width: u32, height: u32) -> Result<Rc<FrameTargets>> {
        if let Some(f) = self.frames.get(&(width, height)) {
            return Ok(f.clone());
        }
        let f = Rc::new(FrameTargets::new(&self.gl, width, height)?);
        self.targets_created += 1;
        self.frames.insert((width, height), f.clone());
        Ok(f)
    }

    /// Drops the targets of every resolution but `keep` (after a window resize).
    pub fn retain_frames(&mut self, keep: &[(u32, u32)]) {
        self.frames.retain(|size, _| keep.contains(size));
    }

    /// How many sets of targets were made (one per resolution first used; a resolution
    /// dropped by `retain_frames` and used again counts again).
    pub fn targets_created(&self) -> u32 {
        self.targets_created
    }

    /// Render targets allocated across all resolutions (G-buffers, light and HDR).
    pub fn allocated_targets(&self) -> usize {
        self.frames.values().map(|f| f.allocated()).sum()
    }

    /// How many resolutions have targets.
    pub fn frame_count(&self) -> usize {
        self.frames.len()
    }

    /// Counts since the last reset.
    pub fn stats(&self) -> DeferredStats {
        self.stats
    }
    /// Zeroes the counts.
    pub fn reset_stats(&mut self) {
        self.stats = DeferredStats::default();
    }

    /// Renders the lit scene seen from `view`, without the nodes in `exclude`, into
    /// `out` (any target whose first attachment is HDR colour) or, when `out` is `None`,
    /// into the frame's own HDR target of `size`. Returns that frame's targets.
    pub fn render_scene(
        &mut self,
        r: &mut Renderer,
        world: &World,
        view: &CameraView,
        exclude: &[NodeId],
        out: Option<&RenderTarget>,
        size: (u32, u32),
    ) -> Result<Rc<FrameTargets>> {
        let size = out.map_or(size, |t| (t.width(), t.height()));
        let frame = self.frame(size.0, size.1)?;
        self.stats.scenes += 1;

        r.set_render_target(&frame.gbuffer);
        r.clear(Some(Vec4::ZERO), true);
        r.render_pass(world, view, "gbuffer", exclude);

        // Lights that touch the view; none means no light pass and no light target.
        let lights = self.visible_lights(world, view, size);
        let mut u = self.gbuffer_uniforms(&frame, size);
        if lights.is_empty() {
            self.stats.light_passes_skipped += 1;
            u.set("HasLights", 0);
        } else {
            let target = frame.light()?;
            r.set_render_target(target);
            r.clear(Some(Vec4::ZERO), false);
            self.light_pass(r, view, &lights, &frame, size);
            r.set_scissor(None);
            u.set("HasLights", 1);
            u.set(
                "LightAccumulation",
                target.color_texture(0).expect("made").clone(),
            );
        }

        match out {
            Some(t) => r.set_render_target(t),
            None => r.set_render_target(frame.ensure_hdr()?),
        }
        u.set("AmbientScale", self.ambient);
        self.sky_uniforms(&mut u);
        r.draw_fullscreen(&self.composite, &u, Some(view));
        Ok(frame)
    }

    fn gbuffer_uniforms(&self, frame: &FrameTargets, size: (u32, u32)) -> Uniforms {
        let mut u = Uniforms::new();
        u.set(
            "AlbedoSpecular",
            frame.gbuffer.color_texture(0).expect("made").clone(),
        );
        u.set(
            "NormalEmissive",
            frame.gbuffer.color_texture(1).expect("made").clone(),
        );
        u.set("Depth", frame.depth());
        u.set(
            "InvResolution",
            Vec2::new(1.0 / size.0 as f32, 1.0 / size.1 as f32),
        );
        u
    }

    /// Sets the sky's uniforms on `u` (any program that includes `common/sky.glsl`).
    pub fn sky_uniforms(&self, u: &mut Uniforms) {
        u.set("SkyZenith", self.sky.zenith);
        u.set("SkyHorizon", self.sky.horizon);
        u.set("SkyGround", self.sky.ground);
        u.set("SunDirection", self.sky.sun_direction.normalize());
        u.set("SunColor", self.sky.sun_color);
    }

    /// How many lights touch `view` (a scene with none runs no light pass).
    pub fn lights_in_view(&mut self, world: &World, view: &CameraView, size: (u32, u32)) -> usize {
        let culled = self.stats.lights_culled;
        let n = self.visible_lights(world, view, size).len();
        self.stats.lights_culled = culled;
        n
    }

    /// The lights whose sphere touches the view, with their scissor rectangles.
    fn visible_lights(
        &mut self,
        world: &World,
        view: &CameraView,
        size: (u32, u32),
    ) -> Vec<VisibleLight> {
        let frustum = view.frustum();
        let mut visible = Vec::new();
        for (_, light, position) in world.lights() {
            let rect = frustum
                .intersects_sphere(position, light.radius)
                .then(|| scissor_rect(view, position, light.radius, size))
                .flatten();
            match rect {
                Some(rect) => visible.push((*light, position, rect)),
                None => self.stats.lights_culled += 1,
            }
        }
        visible
    }

    fn light_pass(
        &mut self,
        r: &mut Renderer,
        view: &CameraView,
        lights: &[VisibleLight],
        frame: &FrameTargets,
        size: (u32, u32),
    ) {
        let mut u = self.gbuffer_uniforms(frame, size);
        for &(light, position, rect) in lights {
            r.set_scissor(Some(rect));
            u.set("LightPosition", position);
            u.set("LightColor", light.color * light.intensity);
            u.set("LightRadius", light.radius);
            r.draw_fullscreen(&self.light, &u, Some(view));
            self.stats.lights_drawn += 1;
        }
        self.stats.light_passes += 1;
    }

    /// The whole frame for one view: the lit scene into the frame's HDR target of
    /// `size`, then tone mapped into `destination` (the window, or an 8-bit target).
    pub fn render_view(
        &mut self,
        r: &mut Renderer,
        world: &World,
        view: &CameraView,
        size: (u32, u32),
        destination: Destination,
    ) -> Result<()> {
        let frame = self.render_scene(r, world, view, &[], None, size)?;
        match destination {
            Destination::Screen => r.set_screen(size.0, size.1),
            Destination::Target(t) => r.set_render_target(t),
        }
        self.tonemap(r, frame.hdr().color_texture(0).expect("hdr colour"));
        Ok(())
    }

    /// Tone maps `hdr` into the bound target (exposure, ACES fit, sRGB encode).
    pub fn tonemap(&mut self, r: &mut Renderer, hdr: &Rc<Texture>) {
        let mut u = Uniforms::new();
        u.set("Hdr", hdr.clone());
        u.set("Exposure", self.exposure);
        r.draw_fullscreen(&self.tonemap, &u, None);
    }
}

/// The pixel rectangle `(x, y, w, h)` that bounds a sphere on screen, or `None` when the
/// sphere is entirely behind the eye. A sphere that reaches the near side of the eye
/// gets the whole screen (its projection is unbounded).
pub fn scissor_rect(
    view: &CameraView,
    center: Vec3,
    radius: f32,
    size: (u32, u32),
) -> Option<(i32, i32, i32, i32)> {
    let c = view.view.transform_point3(center);
    if c.z - radius > 0.0 {
        return None;
    }
    let full = Some((0, 0, size.0 as i32, size.1 as i32));
    if c.z + radius > -1e-3 {
        return full;
    }
    let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
    for i in 0..8 {
        let corner = c + Vec3::new(
            if i & 1 == 0 { -radius } else { radius },
            if i & 2 == 0 { -radius } else { radius },
            if i & 4 == 0 { -radius } else { radius },
        );
        let clip = view.projection * corner.extend(1.0);
        let ndc = clip.truncate().truncate() / clip.w;
        lo = lo.min(ndc);
        hi = hi.max(ndc);
    }
    let lo = ((lo.clamp(Vec2::NEG_ONE, Vec2::ONE) + 1.0) * 0.5)
        * Vec2::new(size.0 as f32, size.1 as f32);
    let hi = ((hi.clamp(Vec2::NEG_ONE, Vec2::ONE) + 1.0) * 0.5)
        * Vec2::new(size.0 as f32, size.1 as f32);
    let (x0, y0) = (lo.x.floor() as i32, lo.y.floor() as i32);
    let (x1, y1) = (hi.x.ceil() as i32, hi.y.ceil() as i32);
    if x1 <= x0 || y1 <= y0 {
        return None;
    }
    Some((x0, y0, x1 - x0, y1 - y0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scissor_bounds_the_projected_sphere() {
        let view = CameraView::look_at(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y, 1.2, 1.0, 0.1, 100.0);
        let size = (200, 200);
        let (x, y, w, h) = scissor_rect(&view, Vec3::new(0.0, 0.0, -10.0), 1.0, size).unwrap();
        // A centred sphere gives a centred rectangle that excludes most of the screen.
        assert!((x + w / 2 - 100).abs() <= 1 && (y + h / 2 - 100).abs() <= 1);
        assert!(w < 60 && w > 10, "{w}");
        assert_eq!(
            scissor_rect(&view, Vec3::new(0.0, 0.0, 5.0), 1.0, size),
            None,
            "behind"
        );
        assert_eq!(
            scissor_rect(&view, Vec3::new(0.0, 0.0, -0.5), 1.0, size),
            Some((0, 0, 200, 200)),
            "around the eye"
        );
    }
}
