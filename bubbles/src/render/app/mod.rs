//! The bubbles program: a world with the courtyard and the bubbles, and one frame as
//! `docs/design.md` draws it —
//!
//! 1. place everything for the frame's time;
//! 2. capture each bubble's cube map at its centre with the deferred pipeline, leaving
//!    the bubble itself out (the report's scheme), other bubbles drawn into it after
//!    each face's composite; skipped in modes that do not sample reflections;
//! 3. render the main view: G-buffer, lights, composite into HDR;
//! 4. draw the bubbles forward, far to near, each as back faces then front faces;
//! 5. tone map into the window or an image.
//!
//! Steps 2–5 are the passes of a frame graph (`frame.rs`), which runs only what the
//! output needs. The app is a scene and its parts (`parts.rs`: the stage, the GPU, the
//! bubbles, the images, the frame's log; the reflections are
//! `crate::reflections::state::Reflections`). The files: `mod.rs` holds it and places
//! things in time; `building.rs` builds it; `frame.rs` declares and runs a frame;
//! `draw.rs` draws bubbles; `loading.rs` loads the program, its pipelines and the
//! gradient; `models.rs` the scene's models; `physical.rs` the film's inputs;
//! `inspect.rs` is what callers read back.
//!
//! The window demo and the headless renderer call the same [`BubblesApp::render`].

use crate::cli::scene::Scene;
use crate::reflections::probe::Probe;
use crate::reflections::settings::{share_groups, ReflectionSettings};
use crate::render::bubble::Bubble;
use crate::render::memory::MemoryEstimate;
use crate::render::mode::RenderMode;
use crate::render::ordering::back_to_front;
use crate::render::tessellation::{Tessellations, DEFAULT_LOD};
use crate::Error;
use framework::render::{
    CaptureMode, ClearAction, CubeCapture, Draw, FrameReport, FrameTargets, LookupMaps, PassTarget,
    Views,
};
use framework::scene::Light;
use framework::SourceDir;
use framework::{
    CameraView, CubeFace, DeferredRenderer, Geometry, GlContext, NodeId, RenderTarget, Renderer,
    ShaderProgram, Texture, TextureFormat, VertexArray, World,
};
use glam::{DVec3, Vec3, Vec4};
use std::rc::Rc;

mod building;
pub(crate) mod draw;
mod frame;
mod inspect;
mod live;
mod loading;
mod models;
pub(crate) mod parts;
mod physical;

use crate::reflections::captures::Surroundings;
use crate::reflections::planning::ProbePlan;
use crate::reflections::state::{LevelMesh, Reflections};
use draw::{draw_bubbles, BubbleDraw, Silhouettes};
pub use live::live_change;
pub use loading::{
    film_table_texture, load_bubble_program, load_gradient, load_shipped_gradient,
    load_wobble_program, wobble_uniforms, BubblePipelines, BubbleVariant, DrawnSurface,
};
pub use parts::Region;
use parts::{BubbleSet, FrameLog, Gpu, Images, Stage};
pub use physical::MAX_GLINTS;

/// The render pass bubbles are drawn in (they have no G-buffer program).
pub const BUBBLE_PASS: &str = "bubble";

/// Where a frame goes.
#[derive(Clone, Copy, Debug)]
pub enum Output {
    /// The window's default framebuffer of this size.
    Screen(u32, u32),
    /// The app's own 8-bit image target (read back with [`BubblesApp::read_image`]).
    Image,
}

/// How each bubble is drawn. `TwoPass` is the fix of the report's known defect.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sidedness {
    /// One draw with culling off (the report's way: the far side can cover the near).
    SinglePass,
    /// Back faces first, then front faces (two draws with culling).
    TwoPass,
}

/// Counts of the last frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameStats {
    /// Cube-map faces rendered.
    pub cube_faces: u32,
    /// Of those, faces whose G-buffer was rendered (the rest were re-lit or
    /// re-composited on a kept G-buffer: `[reflections.freshness] relight`).
    pub faces_geometry: u32,
    /// Faces re-lit on their kept G-buffer (the composite only, which lights them).
    pub faces_relit: u32,
    /// Faces only re-composited (their geometry and lights unchanged, bubbles redrawn).
    pub faces_recomposited: u32,
    /// Bubble draw calls (main view and reflections).
    pub bubble_draws: u32,
    /// Bubbles whose maps the main view corrects for the lamps (with the lamp
    /// correction; the others' maps no lamp changed since their capture, and they are
    /// drawn without it).
    pub lamp_corrected_bubbles: u32,
    /// All draw calls.
    pub draw_calls: u32,
    /// Views drawn into (`DrawStats::view_draws`), all of them.
    pub view_draws: u32,
    /// Of those, in the cube-map captures.
    pub capture_view_draws: u32,
    /// Probes captured (each at least one face).
    pub probes_captured: u32,
    /// Texels of the faces captured.
    pub capture_texels: u64,
    /// The captures' cost as `capture_cost.rs` estimates it from their counts, ms.
    pub capture_ms_estimated: f32,
    /// What the window's frame-time target left the captures, ms by the cost model
    /// (`None`: not paced, or the schedule did not run).
    pub capture_cap_ms: Option<f32>,
    /// The main view's estimated cost the adaptive budget was a share of, ms (from
    /// last frame's counts; 0 when the schedule did not run).
    pub main_view_ms_estimated: f32,
    /// The views the main view drew last frame, as the estimate counts them.
    pub main_view_draws: u32,
    /// The bubbles' summed share of the screen the estimate counts.
    pub bubble_coverage: f32,
    /// The lights within reach of the eye the estimate counts.
    pub main_view_lights: u32,
    /// Passes the frame graph ran.
    pub passes_run: u32,
    /// Passes the frame graph skipped (unread or up to date).
    pub passes_skipped: u32,
}

/// The bubbles program: a scene, and the parts that render it.
pub struct BubblesApp {
    /// The scene as loaded, with the settings in effect (what it reports is what runs).
    pub scene: Scene,
    stage: Stage,
    gpu: Gpu,
    bubbles: BubbleSet,
    reflections: Reflections,
    images: Images,
    log: FrameLog,
    /// What the app planned to allocate at start: the frame's targets and the content.
    memory: MemoryEstimate,
}

impl BubblesApp {
    /// The reflections, and what they need of the rest of the app to plan or capture.
    fn surroundings(&mut self) -> (&mut Reflections, Surroundings<'_>) {
        let ctx = Surroundings {
            scene: &self.scene,
            stage: &mut self.stage,
            gpu: &mut self.gpu,
            bubbles: &self.bubbles,
            size: self.images.size,
            stats: &mut self.log.stats,
            timing: self.log.capture_timing.as_mut(),
        };
        (&mut self.reflections, ctx)
    }

    /// Builds the world of `scene` on `context`.
    pub fn new(context: &GlContext, scene: Scene) -> Result<Self, Error> {
        Self::with_shader_dir(context, scene, framework::shader_dir())
    }

    /// Like [`BubblesApp::new`], loading (and reloading) shaders from `shader_dir`.
    pub fn with_shader_dir(
        context: &GlContext,
        mut scene: Scene,
        shader_dir: SourceDir,
    ) -> Result<Self, Error> {
        let gl = context.gl();
        // Before anything is allocated: the driver's limits, then the memory budget.
        let (mut estimate, panorama) = building::planned_memory(context, &scene)?;
        let mut stage = building::stage(context, &scene, &shader_dir, &mut estimate)?;
        building::fit_settings_to(&mut scene, &stage.world, context.caps());
        let mut gpu = building::gpu(context, &scene, shader_dir, panorama.as_ref())?;
        let mut bubbles = building::bubble_set(gl, &scene, &gpu.shader_dir)?;
        let groups = share_groups(
            &scene.bubbles.iter().map(|b| b.center).collect::<Vec<_>>(),
            scene.reflections.share_distance,
        );
        bubbles.list = building::add_bubbles(&mut stage.world, &scene, &bubbles, &groups);
        let reflections =
            building::reflections(&scene, &mut stage.world, &mut gpu, &bubbles, groups)?;
        let images = Images {
            size: (scene.render.width, scene.render.height),
            image: None,
            wants_backdrop: false,
            backdrop: None,
            tonemapped: None,
            fxaa: None,
            seen: None,
            scene_depth: None,
        };
        let mut app = BubblesApp {
            scene,
            stage,
            gpu,
            bubbles,
            reflections,
            images,
            log: FrameLog::default(),
            memory: estimate,
        };
        app.set_time(app.stage.time);
        Ok(app)
    }

    /// The render mode.
    pub fn mode(&self) -> RenderMode {
        self.bubbles.mode
    }

    /// Switches the render mode: the bubbles draw with the bubble program's variant for
    /// it (compiled on first use; an error keeps the current mode).
    pub fn set_mode(&mut self, mode: RenderMode) -> Result<(), Error> {
        if mode == self.bubbles.mode {
            return Ok(());
        }
        let variant = BubbleVariant::main_view(&self.scene, mode);
        self.install_bubble_program(self.bubbles.program.clone(), variant)?;
        self.bubbles.mode = mode;
        self.scene.render.mode = mode;
        // The captures draw the other bubbles in the mode.
        self.reflections
            .probes
            .iter_mut()
            .for_each(Probe::invalidate_all);
        Ok(())
    }

    /// Reloads the bubble program from its files (RenderChimp's `/shader_recompile`).
    /// On an error the last good program stays in use and the error is returned.
    pub fn reload_shaders(&mut self) -> Result<(), Error> {
        let gl = self.gpu.renderer.gl().clone();
        let fresh = Rc::new(load_bubble_program(
            &gl,
            &self.gpu.shader_dir,
            self.bubbles.noise,
            &self.bubbles.look,
            self.scene.reflections.corrections.lamps,
        )?);
        fresh.set_uniform("Gradient", self.bubbles.gradient.clone());
        fresh.set_uniform("FilmTable", self.bubbles.film_table.clone());
        let wobble = match self.reflections.wobble {
            Some(_) => Some(Rc::new(load_wobble_program(
                &gl,
                &self.gpu.shader_dir,
                self.bubbles.noise,
            )?)),
            None => None,
        };
        // Both variants built before anything is replaced, so that an error in either
        // keeps the last good program.
        let variant = self.bubbles.pipelines.variant;
        if self.scene.reflections.face_bubbles_as_mesh() {
            BubblePipelines::new(&fresh, variant.pre_wobbled())?;
        }
        self.install_bubble_program(fresh, variant)?;
        if wobble.is_some() {
            self.reflections.wobble = wobble;
        }
        self.place_glints();
        self.reflections
            .probes
            .iter_mut()
            .for_each(Probe::invalidate_all);
        Ok(())
    }

    /// Makes `program`'s pipelines for `variant` the bubbles' own (and `program` the
    /// one variants come from).
    fn install_bubble_program(
        &mut self,
        program: Rc<ShaderProgram>,
        variant: BubbleVariant,
    ) -> Result<(), Error> {
        // Both made before either is replaced: an error keeps the last good pair.
        let corrected = self.scene.reflections.corrections.lamps;
        let lamps_unchanged = BubblePipelines::lamps_unchanged(&program, variant, corrected)?;
        self.bubbles.pipelines = BubblePipelines::new(&program, variant)?;
        self.bubbles.lamps_unchanged = lamps_unchanged;
        self.bubbles.program = program;
        // Made again, from this program and variant, when a capture needs it.
        self.reflections.face_bubble = None;
        for b in &self.bubbles.list {
            if let Some(g) = self.stage.world.geometry_mut(b.node) {
                g.pipelines.insert(
                    BUBBLE_PASS.into(),
                    self.bubbles.pipelines.both_sides().clone(),
                );
            }
        }
        Ok(())
    }

    /// The output's anti-aliasing (the scene's, `none` when it leaves it open).
    pub fn antialias(&self) -> framework::render::Antialias {
        self.scene.render.antialias.unwrap_or_default()
    }

    /// Sets the output's anti-aliasing.
    pub fn set_antialias(&mut self, antialias: framework::render::Antialias) {
        self.scene.render.antialias = Some(antialias);
    }

    /// The simulated time, seconds.
    pub fn time(&self) -> f64 {
        self.stage.time
    }

    /// The eye's absolute position.
    pub fn eye(&self) -> DVec3 {
        self.stage.eye
    }

    /// Puts the eye at `eye` looking at `target` (absolute positions) and re-places the
    /// scene around it.
    pub fn set_camera(&mut self, eye: DVec3, target: DVec3) {
        self.stage.eye = eye;
        let forward = (target - eye).as_vec3();
        let up = if forward.normalize_or_zero().y.abs() > 0.999 {
            Vec3::Z
        } else {
            Vec3::Y
        };
        self.stage
            .world
            .transform_mut(self.stage.camera)
            .set_translation(Vec3::ZERO)
            .look_at(forward, up);
        self.set_time(self.stage.time);
    }

    /// Places the environment and the bubbles for `time` seconds, relative to the eye.
    /// A camera node moved since the last call (the fly camera) moves the eye: its
    /// offset is folded into the f64 eye and the node returns to the origin.
    pub fn set_time(&mut self, time: f64) {
        self.stage.time = time;
        let moved = self
            .stage
            .world
            .node(self.stage.camera)
            .transform()
            .translation;
        if moved != Vec3::ZERO {
            self.stage.eye += moved.as_dvec3();
            self.stage
                .world
                .transform_mut(self.stage.camera)
                .set_translation(Vec3::ZERO);
        }
        let offset = DVec3::from_array(self.scene.render.world_offset);
        let relative = |absolute: DVec3| (absolute - self.stage.eye).as_vec3();
        self.stage
            .world
            .transform_mut(self.stage.environment_root)
            .set_translation(relative(offset));
        for &(id, at) in &self.stage.lights {
            self.stage
                .world
                .transform_mut(id)
                .set_translation(relative(at));
        }
        if let Some(env) = self.stage.environment.as_mut() {
            let t = if self.scene.animated { time } else { 0.0 };
            env.update(&mut self.stage.world, t);
        }
        for b in &self.bubbles.list {
            let center = relative(offset + b.center(time).as_dvec3());
            let (phase, offset) = (b.wobble_phase(time), b.noise_offset(time));
            self.stage
                .world
                .transform_mut(b.node)
                .set_translation(center);
            if let Some(g) = self.stage.world.geometry_mut(b.node) {
                g.uniforms
                    .set("WobblePhase", phase)
                    .set("NoiseOffset", offset);
            }
        }
        self.place_films(time);
        self.place_glints();
    }

    /// The output size changed (window resize).
    pub fn resize(&mut self, width: u32, height: u32) {
        self.images.size = (width, height);
        if let Some(c) = self.stage.world.camera_mut(self.stage.camera) {
            c.set_aspect(width as f32 / height as f32);
        }
        // Keep the cube-face targets: the captures share their depth.
        let mut keep: Vec<(u32, u32)> = self
            .reflections
            .probes
            .iter()
            .map(|p| (p.size(), p.size()))
            .collect();
        keep.push((width, height));
        self.gpu.deferred.retain_frames(&keep);
        // Both re-made at the new size by the next frame.
        self.images.image = None;
        self.images.backdrop = None;
        self.images.tonemapped = None;
        self.images.scene_depth = None;
    }
}
