//! The desktop demo: the scene in a window with the course's fly camera.
//!
//! Keys: WASD + Q/E fly, drag with a mouse button to look, Shift runs; O switches to
//! orbiting the point ahead as a model viewer does (drag orbits, the wheel dollies,
//! a middle-button drag pans) and back; 1–5 switch the report's five render modes
//! (figures 3–7), 6 the physical film (where it starts); F5 writes a screenshot; F6
//! reloads the bubble shader (a broken shader keeps the last good one running and
//! prints the error); F1 shows and hides the panel (`panel/`: timings, settings, Save;
//! Ctrl+S saves); Esc quits. A `.hdr`, `.gltf`, `.glb` or `.obj` dropped onto the
//! window is loaded, and the scene file is read again when it changes on disk; either
//! way a file that fails keeps the scene as it was (`live_scene.rs`), and the error is
//! printed and shown in the panel.

use crate::cli::live_scene::{with_dropped, SceneWatch};
use crate::cli::panel::{Action, Panel, Shown};
use crate::cli::scene::{write, Scene};
use crate::render::app::{BubblesApp, Output};
use crate::render::mode::RenderMode;
use framework::fly_camera::FlyCamera;
use framework::orbit_camera::OrbitCamera;
use framework::output_file::{next_free_numbered, OutputFile};
use framework::window::{read_screen, Control, Input, KeyCode, WindowApp};
use framework::{GlContext, Result, SourceDir};
use std::path::PathBuf;

/// How the demo was started.
pub struct DemoConfig {
    /// The scene.
    pub scene: Scene,
    /// Where F5 screenshots go: `bubbles-screenshot-N.png` with the first N not taken.
    pub screenshot_dir: PathBuf,
    /// Write the last frame here when the window closes (for tests); checked before
    /// the window opens.
    pub final_screenshot: Option<OutputFile>,
    /// Write the last frame the panel was drawn over here when the window closes.
    pub panel_screenshot: Option<OutputFile>,
    /// Whether the panel starts open.
    pub panel_open: bool,
    /// The frame rate the adaptive captures are held to (`None`: their share alone).
    pub target_fps: Option<f32>,
    /// Where the panel's Save writes, until the user types another path.
    pub save_path: PathBuf,
    /// Where the shaders come from (a folder is re-read on F6).
    pub shaders: SourceDir,
    /// Reads the scene file again, through the same resolver and flags as at start.
    pub reload: Box<dyn Fn() -> std::result::Result<Scene, crate::Error>>,
    /// The scene file's time as it was before it was first read (so an edit made
    /// while the window opens is seen), when it is a file on disk.
    pub watch: Option<SceneWatch>,
}

/// How the mouse and keys move the camera.
enum Navigation {
    /// The course's fly camera.
    Fly(FlyCamera),
    /// Around a target ahead.
    Orbit(OrbitCamera),
}

/// The running demo.
pub struct Demo {
    app: BubblesApp,
    navigation: Navigation,
    /// The distance the orbit starts at: the scene camera's to its target, then the
    /// orbit's last.
    orbit_distance: f32,
    config: DemoConfig,
    screenshot_due: bool,
    size: (u32, u32),
    frames: u64,
    /// The scene the app was built from (a drop or a reload changes a copy).
    scene: Scene,
    watch: Option<SceneWatch>,
    panel: Panel,
    /// What the panel asked for last frame, done in the next `update` (which has the
    /// context a rebuild needs).
    actions: Vec<Action>,
    /// The fly camera's speed, kept when the app is built again.
    fly_speed: f32,
    /// The last frame with the panel, when a `panel_screenshot` is wanted.
    panel_frame: Option<image::RgbaImage>,
    /// When the last frame began (the panel graphs the wall time between frames; the
    /// loop's `dt` is clamped for the simulation's sake).
    frame_start: Option<std::time::Instant>,
}

/// Writes the screen to `path`; `new_only` refuses to replace a file that is there
/// (F5 screenshots never overwrite one another, even one made meanwhile).
fn save_screenshot(context: &GlContext, size: (u32, u32), path: &std::path::Path, new_only: bool) {
    let image = read_screen(context, size.0, size.1);
    let written = OutputFile::check(path).and_then(|out| {
        let staged = out.stage_png(&image)?;
        if new_only {
            staged.commit_new()
        } else {
            staged.commit()
        }
    });
    match written {
        Ok(()) => println!("wrote {}", path.display()),
        Err(e) => eprintln!("error: {e}"),
    }
}

impl Demo {
    /// The eye in the scene file's coordinates (without its world offset) and the way
    /// it looks.
    fn view(&self) -> (glam::Vec3, glam::Vec3) {
        let front = self
            .app
            .world_ref()
            .node(self.app.camera())
            .transform()
            .front();
        let offset = glam::DVec3::from_array(self.scene.render.world_offset);
        ((self.app.eye() - offset).as_vec3(), front)
    }

    /// Says what failed, on the terminal and in the panel.
    fn report_error(&mut self, message: String) {
        eprintln!("error: {message}");
        self.panel.error = Some(message);
    }

    /// The app built anew from `scene`, keeping the view, the time, the mode and the
    /// camera's kind; when that fails, the app as it was and the error reported.
    fn rebuild(&mut self, context: &GlContext, mut scene: Scene, what: &str) {
        let front = self.view().1;
        let mode = self.app.mode();
        (scene.render.width, scene.render.height) = (self.size.0.max(1), self.size.1.max(1));
        let built =
            BubblesApp::with_shader_dir(context, scene.clone(), self.config.shaders.clone())
                .and_then(|mut app| {
                    app.set_camera(self.app.eye(), self.app.eye() + front.as_dvec3());
                    app.set_time(self.app.time());
                    app.set_mode(mode)?;
                    Ok(app)
                });
        match built {
            Ok(mut app) => {
                app.pace_frames(self.config.target_fps);
                self.app = app;
                self.scene = scene;
                let (world, node) = (self.app.world_ref(), self.app.camera());
                self.navigation = match &self.navigation {
                    Navigation::Fly(_) => Navigation::Fly(self.fly_camera(world, node)),
                    Navigation::Orbit(o) => {
                        Navigation::Orbit(OrbitCamera::new(world, node, o.distance))
                    }
                };
                println!("loaded {what}");
                self.panel.status = Some(format!("loaded {what}"));
            }
            Err(e) => self.report_error(format!("{e} (keeping the scene as it was)")),
        }
    }

    fn fly_camera(&self, world: &framework::World, node: framework::NodeId) -> FlyCamera {
        let mut fly = FlyCamera::new(world, node);
        fly.speed = self.fly_speed;
        fly
    }

    /// The scene as it runs now — the window's size, the view, the time, the mode — as
    /// `render --scene` would need it to draw this frame.
    fn running_scene(&self) -> Scene {
        let mut s = self.app.scene.clone();
        let (eye, front) = self.view();
        let distance = match &self.navigation {
            Navigation::Orbit(o) => o.distance,
            Navigation::Fly(_) => self.orbit_distance,
        };
        s.camera.position = eye;
        s.camera.target = eye + front * distance.max(0.1);
        (s.render.width, s.render.height) = (self.size.0.max(1), self.size.1.max(1));
        s.render.time = self.app.time();
        s.render.frames = 1;
        s.render.mode = self.app.mode();
        s.render.antialias = Some(self.app.antialias());
        s
    }

    /// Writes the running scene to `path`, and the frame it shows (without the panel)
    /// beside it as a PNG of the same name: both whole, or neither.
    fn save(&mut self, path: &std::path::Path) {
        let folder = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let text = write::to_toml(&self.running_scene(), &folder);
        // The whole frame, the part under the panel too (the next frame's render sets
        // what is seen again).
        self.app.shade_only(None);
        let frame = self
            .app
            .render(Output::Image)
            .and_then(|()| self.app.read_image());
        let written = match frame {
            Ok(image) => (|| {
                let scene_file = OutputFile::check(path)?;
                let picture = OutputFile::check(&path.with_extension("png"))?;
                framework::output_file::check_distinct(&[&scene_file, &picture])?;
                let staged = vec![
                    scene_file.stage(text.as_bytes())?,
                    picture.stage_png(&image)?,
                ];
                framework::output_file::commit_all(staged)
            })()
            .map_err(|e| e.to_string()),
            Err(e) => Err(e.to_string()),
        };
        match written {
            Ok(()) => {
                println!("saved {}", path.display());
                self.panel.status = Some(format!("saved {}", path.display()));
                self.panel.error = None;
            }
            Err(e) => self.report_error(e.to_string()),
        }
    }

    /// Does what the panel asked for last frame.
    fn act(&mut self, context: &GlContext) {
        for action in std::mem::take(&mut self.actions) {
            match action {
                Action::Apply(scene) => match self.app.apply_live(&scene) {
                    Ok(true) => self.scene = *scene,
                    Ok(false) => self.rebuild(context, *scene, "the panel's settings"),
                    Err(e) => self.report_error(e.to_string()),
                },
                Action::CameraSpeed(v) => {
                    self.fly_speed = v;
                    if let Navigation::Fly(fly) = &mut self.navigation {
                        fly.speed = v;
                    }
                }
                Action::TimePasses(on) => match on {
                    true => self.app.time_passes(),
                    false => self.app.stop_timing_passes(),
                },
                Action::TargetFps(fps) => {
                    self.config.target_fps = fps;
                    self.app.pace_frames(fps);
                }
                Action::Save(path) => self.save(&path),
            }
        }
    }
}

/// What a demo run did, printed when the window closes.
#[derive(Clone, Copy, Debug)]
pub struct DemoReport {
    /// Frames rendered.
    pub frames: u64,
    /// Sets of render targets made (one per resolution).
    pub targets_created: u32,
    /// GL errors seen.
    pub gl_errors: u32,
}

impl WindowApp for Demo {
    type Config = DemoConfig;
    type Output = DemoReport;

    fn init(context: &GlContext, size: (u32, u32), mut config: DemoConfig) -> Result<Self> {
        let mut scene = config.scene.clone();
        (scene.render.width, scene.render.height) = (size.0.max(1), size.1.max(1));
        let mut app =
            BubblesApp::with_shader_dir(context, scene, config.shaders.clone()).map_err(|e| {
                framework::Error::Invalid {
                    what: "bubbles".into(),
                    reason: e.to_string(),
                }
            })?;
        app.pace_frames(config.target_fps);
        let fly = FlyCamera::new(app.world_ref(), app.camera());
        let c = config.scene.camera;
        println!("bubbles: F1 panel, WASD/QE fly, drag to look, O orbit (drag, wheel, middle-drag) or fly, 1-5 report modes, 6 physical, F5 screenshot, F6 reload shaders, Esc quits");
        let panel = Panel::new(config.panel_open, config.save_path.clone());
        Ok(Demo {
            panel,
            actions: Vec::new(),
            fly_speed: fly.speed,
            panel_frame: None,
            frame_start: None,
            app,
            navigation: Navigation::Fly(fly),
            orbit_distance: (c.target - c.position).length(),
            screenshot_due: false,
            size,
            frames: 0,
            watch: config.watch.take(),
            scene: config.scene.clone(),
            config,
        })
    }

    fn resize(&mut self, _context: &GlContext, size: (u32, u32)) {
        self.size = size;
        self.app.resize(size.0, size.1);
    }

    fn update(&mut self, context: &GlContext, input: &Input, dt: f32) -> Control {
        let now = std::time::Instant::now();
        if let Some(start) = self.frame_start.replace(now) {
            let ms = (now - start).as_secs_f32() * 1e3;
            self.panel.frame_done(ms, &self.app.last_pass_times());
            self.app.frame_measured(ms);
        }
        self.act(context);
        for path in &input.dropped {
            let (eye, front) = self.view();
            match with_dropped(&self.scene, path, eye, front) {
                Ok(scene) => self.rebuild(context, scene, &path.display().to_string()),
                Err(e) => self.report_error(format!("{e} (nothing changed)")),
            }
        }
        if let Some(path) = self.watch.as_mut().and_then(|w| w.changed()) {
            let what = format!("{} (changed on disk)", path.display());
            match (self.config.reload)() {
                Ok(scene) => self.rebuild(context, scene, &what),
                Err(e) => self.report_error(format!("{e} (keeping the last good scene)")),
            }
        }
        if input.was_pressed(KeyCode::F1) {
            self.panel.open = !self.panel.open;
            println!("panel {}", if self.panel.open { "open" } else { "closed" });
        }
        let keys = [
            KeyCode::Digit1,
            KeyCode::Digit2,
            KeyCode::Digit3,
            KeyCode::Digit4,
            KeyCode::Digit5,
            KeyCode::Digit6,
        ];
        for (key, mode) in keys.into_iter().zip(RenderMode::ALL) {
            if input.was_pressed(key) {
                match self.app.set_mode(mode) {
                    Ok(()) => println!("mode: {mode} (figure {})", mode.figure()),
                    Err(e) => eprintln!("error: {e} (keeping mode {})", self.app.mode()),
                }
            }
        }
        if input.was_pressed(KeyCode::F5) {
            self.screenshot_due = true;
        }
        if input.was_pressed(KeyCode::F6) {
            match self.app.reload_shaders() {
                Ok(()) if matches!(self.config.shaders, SourceDir::Embedded(_)) => println!(
                    "shaders reloaded from the copy in the binary: to edit them live, start with \
                     --shader-dir shaders (or FRAMEWORK_SHADERS=shaders)"
                ),
                Ok(()) => println!("shaders reloaded"),
                Err(e) => eprintln!("error: {e} (keeping the last good shader)"),
            }
        }
        if input.was_pressed(KeyCode::KeyO) {
            let (world, node) = (self.app.world_ref(), self.app.camera());
            self.navigation = match &self.navigation {
                Navigation::Fly(_) => {
                    println!(
                        "camera: orbit (drag orbits, the wheel dollies, middle-drag pans; O flies)"
                    );
                    Navigation::Orbit(OrbitCamera::new(world, node, self.orbit_distance))
                }
                Navigation::Orbit(orbit) => {
                    self.orbit_distance = orbit.distance;
                    println!("camera: fly (WASD/QE, drag to look; O orbits)");
                    Navigation::Fly(self.fly_camera(world, node))
                }
            };
        }
        match &mut self.navigation {
            Navigation::Fly(fly) => fly.update(self.app.world_mut(), &input.fly(), dt),
            Navigation::Orbit(orbit) => orbit.update(self.app.world_mut(), &input.orbit()),
        }
        let t = self.app.time() + dt as f64;
        self.app.set_time(t);
        Control::Continue
    }

    fn render(&mut self, context: &GlContext, size: (u32, u32)) -> Result<()> {
        // What the panel covers is not shaded, but for a screenshot (F5), which is the
        // whole frame without the panel.
        let seen = self
            .panel
            .leaves_visible(size)
            .filter(|_| !self.screenshot_due);
        self.app.shade_only(seen);
        self.app
            .render(Output::Screen(size.0, size.1))
            .map_err(|e| framework::Error::Invalid {
                what: "frame".into(),
                reason: e.to_string(),
            })?;
        self.frames += 1;
        if self.screenshot_due {
            self.screenshot_due = false;
            let path = next_free_numbered(&self.config.screenshot_dir, "bubbles-screenshot", "png");
            save_screenshot(context, size, &path, true);
        }
        Ok(())
    }

    fn panel_open(&self) -> bool {
        self.panel.open
    }

    fn panel(&mut self, ui: &mut framework::window::egui::Ui) {
        let passes = self.app.last_pass_times();
        let shown = Shown {
            scene: &self.app.scene,
            stats: self.app.stats(),
            passes: &passes,
            memory_estimate: self.app.memory_estimate().total(),
            camera_speed: self.fly_speed,
            target_fps: self.config.target_fps,
        };
        let actions = self.panel.show(ui, &shown);
        self.actions.extend(actions);
    }

    fn presented(&mut self, context: &GlContext, size: (u32, u32), panel_drawn: bool) {
        if panel_drawn {
            self.app.forget_gl_state();
            if self.config.panel_screenshot.is_some() {
                self.panel_frame = Some(read_screen(context, size.0, size.1));
            }
        }
    }

    fn finish(mut self, context: &GlContext) -> DemoReport {
        if let (Some(out), Some(image)) = (self.config.panel_screenshot.take(), &self.panel_frame) {
            match out.write_png(image) {
                Ok(()) => println!("wrote {}", out.path().display()),
                Err(e) => eprintln!("error: {e}"),
            }
        }
        if let Some(out) = self.config.final_screenshot.take() {
            let size = self.size;
            self.app.shade_only(None);
            if size.0 > 0 && size.1 > 0 && self.app.render(Output::Screen(size.0, size.1)).is_ok() {
                save_screenshot(context, size, out.path(), false);
            }
        }
        DemoReport {
            frames: self.frames,
            targets_created: self.app.targets_created(),
            gl_errors: context.gl_error_count(),
        }
    }
}
