//! The bubbles program: a world with the courtyard and the bubbles, and one frame as
//! DESIGN.md draws it —
//!
//! 1. place everything for the frame's time;
//! 2. capture each bubble's cube map at its centre with the deferred pipeline, leaving
//!    the bubble itself out (the report's scheme), other bubbles drawn into it after
//!    each face's composite; skipped in modes that do not sample reflections;
//! 3. render the main view: G-buffer, lights, composite into HDR;
//! 4. draw the bubbles forward, far to near, each as back faces then front faces;
//! 5. tone map into the window or an image.
//!
//! The window demo and the headless renderer call the same [`BubblesApp::render`].

use crate::bubble::Bubble;
use crate::look::Look;
use crate::mode::RenderMode;
use crate::noise::NoiseVariant;
use crate::ordering::back_to_front;
use crate::scene::Scene;
use crate::{gradient, Error};
use framework::demo_env::DemoEnvironment;
use framework::render::{CubeCapture, Cull};
use framework::scene::Light;
use framework::{
    shapes, Camera, CameraView, DeferredRenderer, Geometry, GlContext, NodeId, RenderState,
    RenderTarget, Renderer, ShaderProgram, Texture, TextureFormat, VertexArray, World,
};
use glam::{DVec3, Vec3, Vec4};
use std::path::{Path, PathBuf};
use std::rc::Rc;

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
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameStats {
    /// Cube-map faces rendered.
    pub cube_faces: u32,
    /// Bubble draw calls (main view and reflections).
    pub bubble_draws: u32,
    /// All draw calls.
    pub draw_calls: u32,
}

/// The bubbles program's state and GL resources.
pub struct BubblesApp {
    /// The scene as loaded (size, camera, bubbles…).
    pub scene: Scene,
    world: World,
    environment: Option<DemoEnvironment>,
    /// The group the courtyard hangs from, placed relative to the eye.
    environment_root: NodeId,
    /// Extra lights and their absolute positions.
    lights: Vec<(NodeId, DVec3)>,
    camera: NodeId,
    /// The eye, absolute, in f64. The GPU only ever sees positions relative to it
    /// (camera-relative rendering), so the image does not depend on where in the world
    /// the scene is.
    eye: DVec3,
    bubbles: Vec<Bubble>,
    renderer: Renderer,
    deferred: DeferredRenderer,
    program: Rc<ShaderProgram>,
    gradient: Rc<Texture>,
    shader_dir: PathBuf,
    noise: NoiseVariant,
    mode: RenderMode,
    /// How bubbles are drawn.
    pub sidedness: Sidedness,
    look: Look,
    time: f64,
    size: (u32, u32),
    image: Option<RenderTarget>,
    stats: FrameStats,
    /// Whether every cube map holds a capture (until then, reflections of bubbles would
    /// show empty cube maps).
    reflections_ready: bool,
}

/// The gradient texture shipped in `assets/`.
pub fn gradient_path() -> PathBuf {
    framework::asset_dir().join("thin_film_gradient.png")
}

/// Loads the gradient PNG as an sRGB texture; a missing, corrupt or wrongly sized file is
/// an error naming it.
pub fn load_gradient(gl: &framework::Gl, path: &Path) -> Result<Texture, Error> {
    let texture = Texture::from_png(gl, path, true)?;
    if (texture.width(), texture.height()) != (gradient::WIDTH, gradient::HEIGHT) {
        return Err(Error::Input(format!(
            "{}: the gradient must be {}x{} pixels, not {}x{} (make it with `bubbles gradient`)",
            path.display(),
            gradient::WIDTH,
            gradient::HEIGHT,
            texture.width(),
            texture.height()
        )));
    }
    Ok(texture)
}

fn bubble_defines(noise: NoiseVariant) -> String {
    format!(
        "#define SNOISE_VARIANT {}\n#define FILM_MAX_NM {:.1}\n#define FILM_TEXELS {:.1}\n",
        noise.define(),
        gradient::MAX_THICKNESS_NM,
        gradient::WIDTH as f64
    )
}

/// Loads the bubble program for a noise variant, with its render state and look.
pub fn load_bubble_program(
    gl: &framework::Gl,
    dir: &Path,
    noise: NoiseVariant,
    look: &Look,
) -> Result<ShaderProgram, Error> {
    let program = ShaderProgram::load(gl, dir, "bubble", &bubble_defines(noise))?;
    program.set_render_state(RenderState::translucent(Cull::None));
    look.apply(&program);
    Ok(program)
}

impl BubblesApp {
    /// Builds the world of `scene` on `context`.
    pub fn new(context: &GlContext, scene: Scene) -> Result<Self, Error> {
        Self::with_shader_dir(context, scene, framework::shader_dir())
    }

    /// Like [`BubblesApp::new`], loading (and reloading) shaders from `shader_dir`.
    pub fn with_shader_dir(
        context: &GlContext,
        scene: Scene,
        shader_dir: PathBuf,
    ) -> Result<Self, Error> {
        let gl = context.gl();
        let max = context.caps().max_texture_size;
        let (w, h) = (scene.render.width, scene.render.height);
        if w > max || h > max {
            return Err(Error::Input(format!(
                "{}: render size {w}x{h} exceeds GL_MAX_TEXTURE_SIZE {max}",
                scene.file.display()
            )));
        }
        if scene.render.cube_size > context.caps().max_cube_map_size {
            return Err(Error::Input(format!(
                "{}: cube_size {} exceeds GL_MAX_CUBE_MAP_TEXTURE_SIZE {}",
                scene.file.display(),
                scene.render.cube_size,
                context.caps().max_cube_map_size
            )));
        }
        let mut world = World::new();
        let root = world.root();
        let offset = DVec3::from_array(scene.render.world_offset);
        let environment_root = world.add_group("courtyard origin", root);
        let environment = if scene.courtyard {
            Some(DemoEnvironment::build(
                gl,
                &mut world,
                environment_root,
                &shader_dir,
            )?)
        } else {
            None
        };
        let mut lights = Vec::new();
        for (i, l) in scene.lights.iter().enumerate() {
            let light = Light {
                color: l.color,
                intensity: l.intensity,
                radius: l.radius,
            };
            let id = world.add_light(&format!("scene light {i}"), root, light);
            lights.push((id, offset + l.position.as_dvec3()));
        }
        let c = scene.camera;
        let camera =
            Camera::perspective(c.fov_y_deg.to_radians(), w as f32 / h as f32, c.near, c.far);
        let camera = world.add_camera("camera", root, camera);
        let up = if (c.target - c.position).normalize().y.abs() > 0.999 {
            Vec3::Z
        } else {
            Vec3::Y
        };
        // The camera node stays at the origin; the eye lives in f64 (`eye`).
        world
            .transform_mut(camera)
            .look_at(c.target - c.position, up);
        let eye = offset + c.position.as_dvec3();

        let look = Look::default();
        let noise = scene.render.noise;
        let program = Rc::new(load_bubble_program(gl, &shader_dir, noise, &look)?);
        let gradient = Rc::new(load_gradient(gl, &gradient_path())?);
        program.set_uniform("Gradient", gradient.clone());
        let sphere = Rc::new(VertexArray::from_mesh(gl, &shapes::sphere(1.0, 48, 24))?);

        let mut renderer = Renderer::new(context)?;
        let mut deferred = DeferredRenderer::new(gl, &shader_dir)?;
        deferred.exposure = scene.render.exposure;
        let s = scene.render.cube_size;
        let face_depth = deferred
            .frame(s, s)?
            .gbuffer()
            .depth()
            .expect("G-buffer has depth")
            .clone();
        let mut bubbles = Vec::new();
        for (i, settings) in scene.bubbles.iter().enumerate() {
            let capture =
                CubeCapture::with_depth(gl, s, TextureFormat::Rgba16F, face_depth.clone())?;
            capture.clear(&mut renderer, Vec4::ZERO);
            let mut g =
                Geometry::new(sphere.clone(), BUBBLE_PASS, program.clone()).with_bound_radius(1.5);
            g.uniforms
                .set("Reflection", capture.cube_map().clone())
                .set("WobbleAmplitude", settings.wobble_amplitude)
                .set("WobbleFrequency", settings.wobble_frequency)
                .set("NoiseWeight", settings.noise_weight);
            let node = world.add_geometry(&format!("bubble {i}"), root, g);
            world
                .transform_mut(node)
                .set_scale(Vec3::splat(settings.radius));
            bubbles.push(Bubble::new(*settings, node, Some(capture)));
        }
        let mut app = BubblesApp {
            mode: scene.render.mode,
            time: scene.render.time,
            size: (w, h),
            scene,
            world,
            environment,
            environment_root,
            lights,
            camera,
            eye,
            bubbles,
            renderer,
            deferred,
            program,
            gradient,
            shader_dir,
            noise,
            sidedness: Sidedness::TwoPass,
            look,
            image: None,
            stats: FrameStats::default(),
            reflections_ready: false,
        };
        app.set_mode(app.mode);
        app.set_time(app.time);
        Ok(app)
    }

    /// The render mode.
    pub fn mode(&self) -> RenderMode {
        self.mode
    }

    /// Switches the render mode.
    pub fn set_mode(&mut self, mode: RenderMode) {
        self.mode = mode;
        self.program.set_uniform("Mode", mode.shader_value());
    }

    /// Reloads the bubble program from its files (RenderChimp's `/shader_recompile`).
    /// On an error the last good program stays in use and the error is returned.
    pub fn reload_shaders(&mut self) -> Result<(), Error> {
        let gl = self.renderer.gl().clone();
        let fresh = Rc::new(load_bubble_program(
            &gl,
            &self.shader_dir,
            self.noise,
            &self.look,
        )?);
        fresh.set_uniform("Mode", self.mode.shader_value());
        fresh.set_uniform("Gradient", self.gradient.clone());
        for b in &self.bubbles {
            if let Some(g) = self.world.geometry_mut(b.node) {
                g.programs.insert(BUBBLE_PASS.into(), fresh.clone());
            }
        }
        self.program = fresh;
        Ok(())
    }

    /// The simulated time, seconds.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The eye's absolute position.
    pub fn eye(&self) -> DVec3 {
        self.eye
    }

    /// Puts the eye at `eye` looking at `target` (absolute positions) and re-places the
    /// scene around it.
    pub fn set_camera(&mut self, eye: DVec3, target: DVec3) {
        self.eye = eye;
        let forward = (target - eye).as_vec3();
        let up = if forward.normalize_or_zero().y.abs() > 0.999 {
            Vec3::Z
        } else {
            Vec3::Y
        };
        self.world
            .transform_mut(self.camera)
            .set_translation(Vec3::ZERO)
            .look_at(forward, up);
        self.set_time(self.time);
    }

    /// Places the environment and the bubbles for `time` seconds, relative to the eye.
    /// A camera node moved since the last call (the fly camera) moves the eye: its
    /// offset is folded into the f64 eye and the node returns to the origin.
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
        let moved = self.world.node(self.camera).transform().translation;
        if moved != Vec3::ZERO {
            self.eye += moved.as_dvec3();
            self.world
                .transform_mut(self.camera)
                .set_translation(Vec3::ZERO);
        }
        let offset = DVec3::from_array(self.scene.render.world_offset);
        let relative = |absolute: DVec3| (absolute - self.eye).as_vec3();
        self.world
            .transform_mut(self.environment_root)
            .set_translation(relative(offset));
        for &(id, at) in &self.lights {
            self.world.transform_mut(id).set_translation(relative(at));
        }
        if let Some(env) = self.environment.as_mut() {
            let t = if self.scene.animated { time } else { 0.0 };
            env.update(&mut self.world, t);
        }
        for b in &self.bubbles {
            let center = relative(offset + b.center(time).as_dvec3());
            let (phase, offset) = (b.wobble_phase(time), b.noise_offset(time));
            self.world.transform_mut(b.node).set_translation(center);
            if let Some(g) = self.world.geometry_mut(b.node) {
                g.uniforms
                    .set("WobblePhase", phase)
                    .set("NoiseOffset", offset);
            }
        }
    }

    /// The world.
    pub fn world_ref(&self) -> &World {
        &self.world
    }

    /// The world (to move the camera, say).
    pub fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    /// The camera node.
    pub fn camera(&self) -> NodeId {
        self.camera
    }

    /// The bubbles.
    pub fn bubbles(&self) -> &[Bubble] {
        &self.bubbles
    }

    /// The output size changed (window resize).
    pub fn resize(&mut self, width: u32, height: u32) {
        self.size = (width, height);
        if let Some(c) = self.world.camera_mut(self.camera) {
            c.set_aspect(width as f32 / height as f32);
        }
        let s = self.scene.render.cube_size;
        // Keep the cube-face targets: the captures share their depth.
        self.deferred.retain_frames(&[(width, height), (s, s)]);
        self.image = None;
    }

    /// What the last frame did.
    pub fn stats(&self) -> FrameStats {
        self.stats
    }

    /// Renders one frame at the current time into `output`.
    pub fn render(&mut self, output: Output) -> Result<(), Error> {
        self.renderer.reset_stats();
        let mut stats = FrameStats::default();
        if self.mode.samples_reflections() {
            self.capture_reflections(&mut stats)?;
        }
        let view = CameraView::from_camera(&self.world, self.camera).expect("camera node");
        let frame = self.deferred.render_scene(
            &mut self.renderer,
            &self.world,
            &view,
            &[],
            None,
            self.size,
        )?;
        self.renderer.set_render_target(frame.hdr());
        stats.bubble_draws += draw_bubbles(
            &mut self.renderer,
            &self.world,
            &self.bubbles,
            &view,
            None,
            self.time,
            self.sidedness,
        );
        match output {
            Output::Screen(w, h) => self.renderer.set_screen(w, h),
            Output::Image => {
                if self.image.is_none() {
                    let (w, h) = self.size;
                    let gl = self.renderer.gl().clone();
                    self.image = Some(RenderTarget::with_textures(
                        &gl,
                        "bubbles output",
                        w,
                        h,
                        &[TextureFormat::Rgba8],
                        None,
                    )?);
                }
                self.renderer
                    .set_render_target(self.image.as_ref().expect("made above"));
            }
        }
        self.deferred.tonemap(
            &mut self.renderer,
            frame.hdr().color_texture(0).expect("hdr colour"),
        );
        stats.draw_calls = self.renderer.stats().draw_calls;
        self.stats = stats;
        Ok(())
    }

    fn capture_reflections(&mut self, stats: &mut FrameStats) -> Result<(), Error> {
        if !self.reflections_ready && self.scene.render.reflect_bubbles {
            // Bootstrap: fill every cube map once without bubbles, so the first frame's
            // captures see the other bubbles with real reflections, not empty ones.
            self.capture_all(stats, false)?;
        }
        self.capture_all(stats, self.scene.render.reflect_bubbles)?;
        self.reflections_ready = true;
        Ok(())
    }

    fn capture_all(&mut self, stats: &mut FrameStats, reflect_bubbles: bool) -> Result<(), Error> {
        let far = self.scene.camera.far;
        for (i, b) in self.bubbles.iter().enumerate() {
            let Some(capture) = &b.capture else { continue };
            let eye = self.world.world_position(b.node);
            let mut draws = 0;
            let (world, bubbles, time, sidedness) =
                (&self.world, &self.bubbles, self.time, self.sidedness);
            capture.capture_faces(
                &mut self.deferred,
                &mut self.renderer,
                world,
                eye,
                0.02,
                far,
                &[b.node],
                &framework::CubeFace::ALL,
                &mut |r, view| {
                    if reflect_bubbles {
                        draws += draw_bubbles(r, world, bubbles, view, Some(i), time, sidedness);
                    }
                },
            )?;
            stats.cube_faces += 6;
            stats.bubble_draws += draws;
        }
        Ok(())
    }

    /// The last frame's HDR colour (RGBA `f32`, bottom row first), for checks.
    pub fn hdr_pixels(&mut self) -> Result<Vec<f32>, Error> {
        let (w, h) = self.size;
        Ok(self.deferred.frame(w, h)?.hdr().read_rgba_f32(0)?)
    }

    /// Every face of every bubble's cube map (RGBA `f32`), for checks.
    pub fn cube_pixels(&self) -> Result<Vec<f32>, Error> {
        let mut all = Vec::new();
        for capture in self.bubbles.iter().filter_map(|b| b.capture.as_ref()) {
            for face in framework::CubeFace::ALL {
                all.extend(capture.face_target(face).read_rgba_f32(0)?);
            }
        }
        Ok(all)
    }

    /// How many bubbles touch the camera's view frustum.
    pub fn bubbles_in_view(&self) -> usize {
        let view = CameraView::from_camera(&self.world, self.camera).expect("camera node");
        let frustum = view.frustum();
        self.bubbles
            .iter()
            .filter(|b| {
                frustum.intersects_sphere(self.world.world_position(b.node), b.bound_radius())
            })
            .count()
    }

    /// Targets the deferred pipeline has made so far (one set per resolution).
    pub fn targets_created(&self) -> u32 {
        self.deferred.targets_created()
    }

    /// Renders into the image target and reads it back (top row first).
    pub fn render_image(&mut self) -> Result<image::RgbaImage, Error> {
        self.render(Output::Image)?;
        Ok(self.image.as_ref().expect("rendered").read_rgba8(0)?)
    }

    /// Simulates `frames` frames 1/60 s apart ending at `end_time` and returns the last.
    pub fn simulate(&mut self, frames: u32, end_time: f64) -> Result<image::RgbaImage, Error> {
        let frames = frames.max(1);
        for k in 0..frames - 1 {
            self.set_time(end_time - (frames - 1 - k) as f64 / 60.0);
            self.render(Output::Image)?;
        }
        self.set_time(end_time);
        self.render_image()
    }
}

/// Draws the bubbles seen from `view`, far to near, leaving out `skip`. Returns the draw
/// calls made.
fn draw_bubbles(
    r: &mut Renderer,
    world: &World,
    bubbles: &[Bubble],
    view: &CameraView,
    skip: Option<usize>,
    time: f64,
    sidedness: Sidedness,
) -> u32 {
    let _ = time;
    let spheres: Vec<(Vec3, f32)> = bubbles
        .iter()
        .map(|b| (world.world_position(b.node), b.bound_radius()))
        .collect();
    let mut draws = 0;
    for i in back_to_front(view.position, &spheres) {
        if Some(i) == skip {
            continue;
        }
        let node = bubbles[i].node;
        let Some(program) = world
            .geometry(node)
            .and_then(|g| g.program(BUBBLE_PASS))
            .cloned()
        else {
            continue;
        };
        let passes: &[Cull] = match sidedness {
            Sidedness::SinglePass => &[Cull::None],
            Sidedness::TwoPass => &[Cull::Front, Cull::Back],
        };
        for &cull in passes {
            if r.render_node_with(
                world,
                view,
                node,
                &program,
                RenderState::translucent(cull),
                None,
            ) {
                draws += 1;
            }
        }
    }
    draws
}
