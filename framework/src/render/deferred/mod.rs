//! Deferred shading, RenderChimp's final-assignment pipeline made reusable.
//!
//! 1. **G-buffer pass**: every geometry node with a `"gbuffer"` program writes
//!    albedo + specular (RGBA8), normal + emissive (RGBA16F) and depth (DEPTH32F,
//!    sampleable).
//! 2. **Composite**: ambient (sky-coloured, by normal) + point lights + emissive, with
//!    the sky where nothing was drawn, into an RGBA16F HDR target — the frame's own HDR
//!    target (which shares the G-buffer's depth, so forward passes can depth-test
//!    against the scene) or any other target of the same size, e.g. one face of a cube
//!    map. Each point light is bounded by the pixel rectangle of its sphere on screen;
//!    the composite is drawn by screen tiles (`light_batches.rs`), each with the lights
//!    that reach it, so a pixel reads the G-buffer once for all of its shading (a light
//!    pass into an accumulation target, which the composite read, cost llvmpipe a
//!    sixth of the frame without bubbles: docs/notebook.md). Lights whose sphere is outside every
//!    view are skipped.
//!    With [`DeferredRenderer::set_image_lighting`] (a scene with models) the G-buffer
//!    has a third target, and its metallic-roughness surfaces are lit by GGX and by the
//!    environment's prefiltered specular and diffuse light (`super::image_lighting`),
//!    each kind of surface by its own program where the G-buffer's stencil marks it.
//! 3. **Tone map** ([`DeferredRenderer::tonemap`]): exposure, ACES fit, sRGB encoding.
//!
//! It renders from any [`CameraView`] into a target of any size; per-size targets are
//! made on first use and kept. [`DeferredRenderer::render_scene_layered`] renders up to
//! six views at once (a whole cube map in one pass per stage) into layered targets; each
//! stage's shaders are the same files compiled with `LAYERED` (`shaders/framework/common/views.glsl`).

mod kept_stages;
mod sky;

pub use super::frame_targets::FrameTargets;
use super::light_batches;
use super::light_culling::visible_lights;
pub use super::light_culling::VisibleLight;
use super::{CameraView, ClearAction, Draw, LayeredViews, PassTarget, Renderer, Views};
use crate::resources::{
    Attachment, Blend, CubeMap, DepthFunc, Pipeline, RenderState, RenderTarget, ShaderProgram,
    Stencil, Texture, UniformValue, Uniforms, MAX_VIEWS,
};
use crate::scene::{NodeId, World};
use crate::{Gl, Result};
use glam::{Vec2, Vec3, Vec4};
pub use kept_stages::LayeredStages;
pub use sky::Sky;
use std::cell::{OnceCell, RefCell};
use std::collections::HashMap;
use std::rc::Rc;

/// What the last [`DeferredRenderer::render_scene`] calls did, summed since the last
/// reset.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DeferredStats {
    /// Scenes rendered (each is one G-buffer + composite sequence).
    pub scenes: u32,
    /// Lights drawn (a light a view it reaches).
    pub lights_drawn: u32,
    /// Lights skipped because their sphere is outside the view.
    pub lights_culled: u32,
    /// Views re-lit on their kept G-buffer (no G-buffer pass for them):
    /// [`DeferredRenderer::render_layered_stages`].
    pub relit: u32,
    /// Views only re-composited on their kept G-buffer (their lights unchanged: what is
    /// drawn after the composite changed).
    pub recomposited: u32,
}

/// Where [`DeferredRenderer::render_view`] puts the tone-mapped image.
#[derive(Clone, Copy)]
pub enum Destination<'a> {
    /// The default framebuffer (the window).
    Screen,
    /// A render target (8-bit colour).
    Target(&'a RenderTarget),
}

/// Which composite a draw needs: (a probe's lookup maps, only adding lights beyond a
/// draw's [`light_batches::MAX_LIGHTS`], an environment map, the surfaces it shades,
/// the pixels it draws), each a constant of its program.
type CompositeVariant = (bool, bool, bool, Surfaces, Part);

/// Which pixels a composite program shades. Where the target shares the G-buffer's
/// depth, the depth test tells the background from what was drawn before any shading,
/// so the sky and the surfaces are drawn apart, each by a program without the other's
/// branch (llvmpipe runs both sides of a branch for every pixel).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Part {
    /// Every pixel, the sky or a surface told apart by the depth it reads.
    Whole,
    /// The background alone (the depth test passes where nothing was drawn).
    Sky,
    /// What was drawn alone.
    Surfaces,
}

/// The kinds of surface a composite program shades.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Surfaces {
    /// The framework's (and the sky): the only kind in a world without models.
    Framework,
    /// Both, told apart per pixel (a target without the stencil that marks them).
    Both,
    /// Metallic-roughness surfaces alone (drawn where the stencil marks them).
    MetallicRoughness,
}

/// The stencil mark of metallic-roughness surfaces in the G-buffer (the framework's
/// are 0, `RenderState::default`): the models' pipelines draw with
/// `Stencil::Mark(METALLIC_ROUGHNESS_MARK)`.
pub const METALLIC_ROUGHNESS_MARK: u8 = 1;

/// The deferred pipeline's programs, targets and lighting parameters.
pub struct DeferredRenderer {
    gl: Gl,
    /// The composite's variants, each built on first use: with or without a probe's
    /// lookup maps (`LOOKUP_MAPS`: [`super::LookupMaps`]), adding lights only, an
    /// environment map and metallic-roughness surfaces.
    composites: RefCell<HashMap<CompositeVariant, Rc<Pipeline>>>,
    /// Set for a world with metallic-roughness surfaces (its models): the G-buffer's
    /// third target and the light they get from the environment.
    image_lighting: Option<Rc<super::image_lighting::ImageLighting>>,
    /// Mip levels of a probe's maps, all of them in a draw a level.
    cube_downsample: OnceCell<super::CubeDownsample>,
    /// Where the programs built on first use come from.
    shader_dir: crate::SourceDir,
    tonemap: Rc<Pipeline>,
    frames: HashMap<(u32, u32), Rc<FrameTargets>>,
    layered_frames: HashMap<(u32, u32), Rc<FrameTargets>>,
    targets_created: u32,
    /// The sky, also the colour of the ambient light.
    pub sky: Sky,
    /// Scale of the sky-coloured ambient term.
    pub ambient: f32,
    /// Exposure applied before tone mapping.
    pub exposure: f32,
    /// An environment cube map that replaces the procedural sky (`environment.rs`).
    pub environment: Option<Rc<CubeMap>>,
    stats: DeferredStats,
}

impl DeferredRenderer {
    /// Loads the pipeline's programs from `shader_dir`.
    pub fn new(gl: &Gl, shader_dir: &crate::SourceDir) -> Result<Self> {
        let fullscreen =
            |name: &str| ShaderProgram::load_fullscreen(gl, shader_dir, name, "").map(Rc::new);
        let tonemap = Pipeline::new(
            fullscreen("framework/tonemap")?,
            RenderState::fullscreen(),
            "",
        );
        Ok(DeferredRenderer {
            gl: gl.clone(),
            composites: RefCell::new(HashMap::new()),
            image_lighting: None,
            cube_downsample: OnceCell::new(),
            shader_dir: shader_dir.clone(),
            tonemap,
            frames: HashMap::new(),
            layered_frames: HashMap::new(),
            targets_created: 0,
            sky: Sky::default(),
            ambient: 0.35,
            exposure: 1.0,
            environment: None,
            stats: DeferredStats::default(),
        })
    }

    /// The pass that rebuilds the mip levels of a probe's cube maps at once, built on
    /// first use (a frame that captures no mipmapped map never compiles it).
    pub fn cube_downsample(&self) -> Result<&super::CubeDownsample> {
        if let Some(d) = self.cube_downsample.get() {
            return Ok(d);
        }
        let built = super::CubeDownsample::new(&self.gl, &self.shader_dir)?;
        Ok(self.cube_downsample.get_or_init(|| built))
    }

    /// The composite for a draw with (or without) a probe's `lookup_maps`, only adding
    /// lights (`lights_only`) and an environment map, built on first use. Each choice
    /// is a constant of its program: a frame under a procedural sky pays nothing for a
    /// map's lookups (llvmpipe runs both sides of a branch on a uniform).
    fn composite(
        &self,
        lookup_maps: bool,
        lights_only: bool,
        surfaces: Surfaces,
        part: Part,
    ) -> Result<Rc<Pipeline>> {
        let key = (
            lookup_maps,
            lights_only,
            self.environment.is_some(),
            surfaces,
            part,
        );
        if let Some(p) = self.composites.borrow().get(&key) {
            return Ok(p.clone());
        }
        let defines = format!(
            "{}{}{}{}#define MAX_LIGHTS {}\n#define SKY_FROM_MAP {}\n",
            if lookup_maps {
                "#define LOOKUP_MAPS\n"
            } else {
                ""
            },
            if lights_only {
                "#define LIGHTS_ONLY\n"
            } else {
                ""
            },
            match surfaces {
                Surfaces::Framework => "",
                Surfaces::Both => "#define PBR_SURFACES\n",
                Surfaces::MetallicRoughness => "#define PBR_SURFACES\n#define PBR_ONLY\n",
            },
            match part {
                Part::Whole => "",
                Part::Sky => "#define SKY_ONLY\n",
                Part::Surfaces => "#define SURFACES_ONLY\n",
            },
            light_batches::MAX_LIGHTS,
            key.2 as i32
        );
        let program = ShaderProgram::load_over(
            &self.gl,
            &self.shader_dir,
            "framework/screen_rect.vs",
            "framework/deferred_composite",
            &defines,
        )?;
        let label = match (lookup_maps, part) {
            (true, Part::Sky) => "lookup maps, sky",
            (true, _) => "lookup maps",
            (false, Part::Sky) => "sky",
            (false, _) => "",
        };
        let blend = if lights_only {
            Blend::Additive
        } else {
            Blend::None
        };
        let mut state =
            RenderState::fullscreen()
                .with_blend(blend)
                .with_stencil(match (surfaces, part) {
                    (_, Part::Sky) | (Surfaces::Both, _) => Stencil::Off,
                    (Surfaces::Framework, _) if self.image_lighting.is_none() => Stencil::Off,
                    (Surfaces::Framework, _) => Stencil::Only(0),
                    (Surfaces::MetallicRoughness, _) => Stencil::Only(METALLIC_ROUGHNESS_MARK),
                });
        // The rectangles lie at the clear depth (`screen_rect.vs`).
        state.depth_func = match part {
            Part::Whole => state.depth_func,
            Part::Sky => DepthFunc::NearerOrEqual,
            Part::Surfaces => DepthFunc::Farther,
        };
        state.depth_test = part != Part::Whole;
        let built = Pipeline::new(Rc::new(program), state, label);
        self.composites.borrow_mut().insert(key, built.clone());
        Ok(built)
    }

    /// The GL function table.
    pub fn gl(&self) -> &Gl {
        &self.gl
    }

    /// Lights metallic-roughness surfaces (the G-buffer programs built with
    /// `PBR_MATERIAL`: the models') by `lighting`, and gives every G-buffer the third
    /// target they write; `None` leaves a world without them as it was, target for
    /// target and bit for bit. Drops the targets made so far (the kept ones of
    /// [`DeferredRenderer::kept_layered_frame`] are the caller's to make again).
    pub fn set_image_lighting(
        &mut self,
        lighting: Option<Rc<super::image_lighting::ImageLighting>>,
    ) {
        self.image_lighting = lighting;
        self.frames.clear();
        self.layered_frames.clear();
        self.composites.borrow_mut().clear();
    }

    /// The targets for a resolution, made on first use.
    pub fn frame(&mut self, width: u32, height: u32) -> Result<Rc<FrameTargets>> {
        if let Some(f) = self.frames.get(&(width, height)) {
            return Ok(f.clone());
        }
        let material = self.image_lighting.is_some();
        let f = Rc::new(FrameTargets::new(&self.gl, width, height, None, material)?);
        self.targets_created += 1;
        self.frames.insert((width, height), f.clone());
        Ok(f)
    }

    /// The layered targets ([`MAX_VIEWS`] layers) for a resolution, made on first use.
    pub fn layered_frame(&mut self, width: u32, height: u32) -> Result<Rc<FrameTargets>> {
        if let Some(f) = self.layered_frames.get(&(width, height)) {
            return Ok(f.clone());
        }
        let layers = Some(MAX_VIEWS as u32);
        let material = self.image_lighting.is_some();
        let f = Rc::new(FrameTargets::new(
            &self.gl, width, height, layers, material,
        )?);
        self.targets_created += 1;
        self.layered_frames.insert((width, height), f.clone());
        Ok(f)
    }

    /// Layered targets ([`MAX_VIEWS`] layers) of their own for the caller to keep, not
    /// shared with other renders of that size: [`DeferredRenderer::render_layered_stages`]
    /// then finds each layer's G-buffer as the last render left it.
    pub fn kept_layered_frame(&mut self, width: u32, height: u32) -> Result<FrameTargets> {
        self.targets_created += 1;
        let material = self.image_lighting.is_some();
        FrameTargets::new(&self.gl, width, height, Some(MAX_VIEWS as u32), material)
    }

    /// Drops the targets of every resolution but `keep` (after a window resize).
    pub fn retain_frames(&mut self, keep: &[(u32, u32)]) {
        self.frames.retain(|size, _| keep.contains(size));
        self.layered_frames.retain(|size, _| keep.contains(size));
    }

    /// How many sets of targets were made (one per resolution first used; a resolution
    /// dropped by `retain_frames` and used again counts again).
    pub fn targets_created(&self) -> u32 {
        self.targets_created
    }

    /// Render targets allocated across all resolutions (G-buffers, light and HDR).
    pub fn allocated_targets(&self) -> usize {
        self.frames
            .values()
            .chain(self.layered_frames.values())
            .map(|f| f.allocated())
            .sum()
    }

    /// How many resolutions have targets.
    pub fn frame_count(&self) -> usize {
        self.frames.len() + self.layered_frames.len()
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
        let out = match out {
            Some(t) => t,
            None => frame.ensure_hdr()?,
        };
        self.render_into(r, world, Views::One(view), exclude, &frame, out)?;
        Ok(frame)
    }

    /// Renders the lit scene seen from every view of `views` in one pass per stage — one
    /// instanced G-buffer draw per node, one light draw per light, one composite — into
    /// the layers of `out`, a layered HDR target (e.g. a whole cube map) whose depth is
    /// [`DeferredRenderer::layered_frame`]'s of its size, so that layered forward passes
    /// can depth-test after it. Gives the same image as [`DeferredRenderer::render_scene`]
    /// for each view into its own target. Needs `GL_ARB_shader_viewport_layer_array`.
    pub fn render_scene_layered(
        &mut self,
        r: &mut Renderer,
        world: &World,
        views: &LayeredViews,
        exclude: &[NodeId],
        out: &RenderTarget,
    ) -> Result<Rc<FrameTargets>> {
        let frame = self.layered_frame(out.width(), out.height())?;
        self.render_into(r, world, Views::Layered(views), exclude, &frame, out)?;
        Ok(frame)
    }

    /// G-buffer, lights and composite for `views` with `frame`'s targets, into `out`.
    fn render_into(
        &mut self,
        r: &mut Renderer,
        world: &World,
        views: Views,
        exclude: &[NodeId],
        frame: &FrameTargets,
        out: &RenderTarget,
    ) -> Result<()> {
        self.gbuffer_pass(r, world, views, exclude, frame)?;
        let lights = self.visible_lights(world, views, frame.size);
        self.composite_pass(r, views, frame, &lights, out)
    }

    /// Stage 1: every geometry node with a `"gbuffer"` pipeline but those in `exclude`,
    /// seen from `views`, into `frame`'s G-buffer (cleared first).
    pub fn gbuffer_pass(
        &mut self,
        r: &mut Renderer,
        world: &World,
        views: Views,
        exclude: &[NodeId],
        frame: &FrameTargets,
    ) -> Result<()> {
        self.stats.scenes += views.len() as u32;
        FrameTargets::begin_cleared(r, &frame.gbuffer, &frame.gbuffer_layers, views, true)?;
        r.draw_scene_pass(world, views, "gbuffer", exclude)?;
        r.end_pass();
        Ok(())
    }

    /// Stage 2: ambient + `lights` (from [`DeferredRenderer::visible_lights`]) +
    /// emissive, with the sky where nothing was drawn, into `out`: by tiles of one view,
    /// each with the lights that reach it, or over every whole view of a layered draw
    /// ([`super::light_batches`]).
    pub fn composite_pass(
        &mut self,
        r: &mut Renderer,
        views: Views,
        frame: &FrameTargets,
        lights: &[VisibleLight],
        out: &RenderTarget,
    ) -> Result<()> {
        self.composite_with(r, views, frame, lights, out, false)
    }

    /// [`DeferredRenderer::composite_pass`]; with `lookup_maps`, also into the lookup
    /// maps attached to `out` after its HDR colour.
    pub(super) fn composite_with(
        &mut self,
        r: &mut Renderer,
        views: Views,
        frame: &FrameTargets,
        lights: &[VisibleLight],
        out: &RenderTarget,
        lookup_maps: bool,
    ) -> Result<()> {
        let size = frame.size;
        let batches = match views {
            Views::One(_) => light_batches::tiled(lights, size),
            Views::Layered(layered) => light_batches::layered(lights, layered.len(), size),
        };
        self.stats.lights_drawn += lights.iter().map(|l| l.rects.len() as u32).sum::<u32>();
        let u = self.gbuffer_uniforms(frame, size);
        // Each kind of surface by its own program where the stencil marks it (llvmpipe
        // runs both sides of a branch, so one program for both costs both everywhere);
        // on a target without the marks, one program tells them apart per pixel.
        let passes: &[Surfaces] = match &self.image_lighting {
            None => &[Surfaces::Framework],
            Some(_) if out.has_stencil() => &[Surfaces::Framework, Surfaces::MetallicRoughness],
            Some(_) => &[Surfaces::Both],
        };
        let rect_value = |&(_, (x, y, w, h)): &(usize, light_batches::Rect)| {
            Vec4::new(x as f32, y as f32, w as f32, h as f32)
        };
        // The sky apart, where the depth test can see the G-buffer's depth.
        let apart = out.depth().is_some_and(|d| d.same_image(frame.depth()));
        r.begin_pass(out, ClearAction::LOAD);
        let surfaces_part = if apart {
            self.composite_sky(r, views, size, lookup_maps)?;
            Part::Surfaces
        } else {
            Part::Whole
        };
        for &surfaces in passes {
            let mut u = u.clone();
            if surfaces != Surfaces::MetallicRoughness {
                u.set("AmbientScale", self.ambient);
                self.sky_uniforms_for(&mut u, surfaces_part);
            }
            if let (true, Some(lighting)) = (surfaces != Surfaces::Framework, &self.image_lighting)
            {
                Self::material_uniform(frame, &mut u);
                lighting.set_uniforms(&mut u);
            }
            // The composite's draws first, then those that add the lights beyond one draw
            // over the pixels the composite wrote.
            for adds in [false, true] {
                let mut todo = batches.iter().filter(|b| b.adds == adds).peekable();
                if todo.peek().is_none() {
                    continue;
                }
                let pipeline = self.composite(lookup_maps, adds, surfaces, surfaces_part)?;
                r.apply_pipeline(&pipeline);
                for batch in todo {
                    let of = |f: &dyn Fn(&VisibleLight) -> Vec3| -> Vec<Vec3> {
                        batch.lights.iter().map(|&i| f(&lights[i])).collect()
                    };
                    u.set("LightCount", batch.lights.len() as i32);
                    if !batch.lights.is_empty() {
                        let radii: Vec<f32> = batch
                            .lights
                            .iter()
                            .map(|&i| lights[i].light.radius)
                            .collect();
                        u.set("LightPosition", of(&|l| l.position))
                            .set("LightColor", of(&|l| l.light.color * l.light.intensity))
                            .set("LightRadius", radii);
                    }
                    match views {
                        Views::One(_) => {
                            u.set("ScreenRect", rect_value(&batch.rects[0]));
                            r.apply_uniforms(&u);
                            r.draw(Draw::vertices(6, views))?;
                        }
                        Views::Layered(layered) => {
                            let touched =
                                layered.filter(|i| batch.rects.iter().any(|&(v, _)| v == i));
                            // One instance a touched view, in order: the rectangles are so.
                            let rects: Vec<Vec4> = batch.rects.iter().map(rect_value).collect();
                            u.set("ScreenRect", UniformValue::Vec4Array(rects));
                            r.apply_uniforms(&u);
                            r.draw(Draw::vertices(6, Views::Layered(&touched)))?;
                        }
                    }
                }
            }
        }
        r.end_pass();
        Ok(())
    }

    /// The sky over the background of the views in the open pass, whose depth is the
    /// G-buffer's (the composite's [`Part::Sky`]; the surfaces follow apart).
    fn composite_sky(
        &mut self,
        r: &mut Renderer,
        views: Views,
        size: (u32, u32),
        lookup_maps: bool,
    ) -> Result<()> {
        let mut u = Uniforms::new();
        u.set(
            "InvResolution",
            Vec2::new(1.0 / size.0 as f32, 1.0 / size.1 as f32),
        );
        self.sky_uniforms_for(&mut u, Part::Sky);
        let whole = Vec4::new(0.0, 0.0, size.0 as f32, size.1 as f32);
        let rect = match views {
            Views::One(_) => UniformValue::Vec4(whole),
            Views::Layered(layered) => UniformValue::Vec4Array(vec![whole; layered.len()]),
        };
        u.set("ScreenRect", rect);
        let pipeline = self.composite(lookup_maps, false, Surfaces::Framework, Part::Sky)?;
        r.apply_pipeline(&pipeline);
        r.apply_uniforms(&u);
        r.draw(Draw::vertices(6, views))?;
        Ok(())
    }

    /// The G-buffer's third target, which programs shading metallic-roughness surfaces
    /// read besides the first two.
    fn material_uniform(frame: &FrameTargets, u: &mut Uniforms) {
        if let Some(material) = frame.gbuffer.colors().get(2) {
            u.set(
                "Material",
                material.sampled().expect("a texture or an array"),
            );
        }
    }

    fn gbuffer_uniforms(&self, frame: &FrameTargets, size: (u32, u32)) -> Uniforms {
        let colors = frame.gbuffer.colors();
        let sampled = |a: &Attachment| a.sampled().expect("a texture or an array");
        let mut u = Uniforms::new();
        u.set("AlbedoSpecular", sampled(&colors[0]));
        u.set("NormalEmissive", sampled(&colors[1]));
        u.set("Depth", sampled(frame.depth()));
        u.set(
            "InvResolution",
            Vec2::new(1.0 / size.0 as f32, 1.0 / size.1 as f32),
        );
        u
    }

    /// Sets the sky's uniforms on `u` (any program that includes
    /// `shaders/framework/common/sky.glsl` with `SKY_FROM_MAP` defined as whether
    /// [`DeferredRenderer::environment`] is set: the choice is the program's).
    pub fn sky_uniforms(&self, u: &mut Uniforms) {
        self.sky_uniforms_for(u, Part::Whole);
    }

    /// The sky's uniforms a composite program drawing `part` reads: the sky's radiance
    /// for the background, its ambient light for the surfaces.
    fn sky_uniforms_for(&self, u: &mut Uniforms, part: Part) {
        let (radiance, ambient) = (part != Part::Surfaces, part != Part::Sky);
        match &self.environment {
            Some(map) => {
                u.set("SkyMap", map.clone());
                if ambient {
                    // The 4×4 mip: each texel averages about 22° of sky.
                    let lod = (map.size() as f32).log2() - 2.0;
                    u.set("SkyAmbientLod", lod.max(0.0));
                }
            }
            None => {
                u.set("SkyZenith", self.sky.zenith)
                    .set("SkyHorizon", self.sky.horizon)
                    .set("SkyGround", self.sky.ground);
                if radiance {
                    u.set("SunDirection", self.sky.sun_direction.normalize())
                        .set("SunColor", self.sky.sun_color);
                }
            }
        }
    }

    /// The lights whose sphere touches at least one of the views (of pixel size `size`),
    /// each with the views it touches and its pixel rectangle in each: what
    /// [`DeferredRenderer::composite_pass`] shades.
    pub fn visible_lights(
        &mut self,
        world: &World,
        views: Views,
        size: (u32, u32),
    ) -> Vec<VisibleLight> {
        let (visible, culled) = visible_lights(world, views, size);
        self.stats.lights_culled += culled;
        visible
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
        let target = match destination {
            Destination::Screen => PassTarget::Screen(size.0, size.1),
            Destination::Target(t) => PassTarget::Target(t),
        };
        r.begin_pass(target, ClearAction::LOAD);
        self.tonemap(r, frame.hdr().color_texture(0).expect("hdr colour"))?;
        r.end_pass();
        Ok(())
    }

    /// Tone maps `hdr` into the open pass's target (exposure, ACES fit, sRGB encode).
    pub fn tonemap(&mut self, r: &mut Renderer, hdr: &Rc<Texture>) -> Result<()> {
        let mut u = Uniforms::new();
        u.set("Hdr", hdr.clone());
        u.set("Exposure", self.exposure);
        r.apply_pipeline(&self.tonemap);
        r.apply_uniforms(&u);
        r.draw(Draw::fullscreen())?;
        Ok(())
    }
}
