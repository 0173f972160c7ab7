//! Lesson 7 — a window: the course's program shape (`init`, `update`, `render`) and a
//! fly camera.
//!
//! `cargo run --release -p framework --example 07_window` (WASD + Q/E fly, drag with a
//! mouse button to look, Shift runs, Esc quits).
//!
//! New here: [`WindowApp`], which [`window::run`] drives: `init` once the context exists,
//! `resize`, `update` with the frame's input and time step, `render` into the window.
//! `--headless-out F.png` draws the same first frame through the same `draw` into an
//! offscreen target instead (how the tests check this lesson without a display).

mod common;

use clap::Parser;
use common::little_scene::LittleScene;
use framework::fly_camera::FlyCamera;
use framework::render::Destination;
use framework::window::{self, read_screen, Control, Input, WindowApp, WindowOptions};
use framework::{
    output_file::OutputFile, CameraView, DeferredRenderer, GlContext, Renderer, Result,
};
use std::path::PathBuf;

struct Lesson {
    scene: LittleScene,
    fly: FlyCamera,
    renderer: Renderer,
    deferred: DeferredRenderer,
    time: f64,
    screenshot: Option<OutputFile>,
    /// The box stops turning (so a window frame equals the headless one).
    still: bool,
    /// The size of the last frame drawn.
    size: (u32, u32),
}

impl Lesson {
    fn draw(&mut self, size: (u32, u32), to: Destination) -> Result<()> {
        let view = CameraView::from_camera(&self.scene.world, self.scene.camera).expect("camera");
        self.deferred
            .render_view(&mut self.renderer, &self.scene.world, &view, size, to)
    }
}

impl WindowApp for Lesson {
    type Config = (Option<OutputFile>, bool);
    type Output = ();

    fn init(context: &GlContext, size: (u32, u32), config: Self::Config) -> Result<Self> {
        let (screenshot, still) = config;
        let aspect = size.0.max(1) as f32 / size.1.max(1) as f32;
        let scene = LittleScene::new(context.gl(), aspect)?;
        let fly = FlyCamera::new(&scene.world, scene.camera);
        let (renderer, deferred) = (
            Renderer::new(context)?,
            DeferredRenderer::new(context.gl(), &framework::shader_dir())?,
        );
        let mut lesson = Lesson {
            scene,
            fly,
            renderer,
            deferred,
            time: 1.0,
            screenshot,
            still,
            size,
        };
        lesson.scene.update(lesson.time);
        Ok(lesson)
    }

    fn resize(&mut self, _context: &GlContext, size: (u32, u32)) {
        if let Some(camera) = self.scene.world.camera_mut(self.scene.camera) {
            camera.set_aspect(size.0 as f32 / size.1 as f32);
        }
        self.deferred.retain_frames(&[size]);
    }

    fn update(&mut self, _context: &GlContext, input: &Input, dt: f32) -> Control {
        if !self.still {
            self.time += dt as f64;
        }
        self.fly.update(&mut self.scene.world, &input.fly(), dt);
        self.scene.update(self.time);
        Control::Continue
    }

    fn render(&mut self, _context: &GlContext, size: (u32, u32)) -> Result<()> {
        self.size = size;
        self.draw(size, Destination::Screen)
    }

    /// With `--screenshot`: the last frame, drawn once more and read back (as `bubbles
    /// --screenshot` does).
    fn finish(mut self, context: &GlContext) {
        let Some(out) = self.screenshot.take() else {
            return;
        };
        let size = self.size;
        let drawn = size.0 > 0 && size.1 > 0 && self.draw(size, Destination::Screen).is_ok();
        if let Err(e) = drawn
            .then(|| out.write_png(&read_screen(context, size.0, size.1)))
            .transpose()
        {
            eprintln!("error: {e}");
        }
    }
}

/// The little scene in a window, or drawn once offscreen.
#[derive(Parser)]
#[command(name = "07_window")]
struct Args {
    /// Window (and headless image) width.
    #[arg(long, default_value_t = 960, value_parser = clap::value_parser!(u32).range(1..=4096))]
    width: u32,
    /// Window (and headless image) height.
    #[arg(long, default_value_t = 540, value_parser = clap::value_parser!(u32).range(1..=4096))]
    height: u32,
    /// Close the window after this many frames (default: when closed).
    #[arg(long)]
    exit_after: Option<u64>,
    /// Write the last frame the window shows to this PNG when it closes.
    #[arg(long)]
    screenshot: Option<PathBuf>,
    /// The box stands still (the window's first frame then equals --headless-out's).
    #[arg(long)]
    still: bool,
    /// No window: draw the first frame offscreen into this PNG.
    #[arg(long)]
    headless_out: Option<PathBuf>,
    /// GL backend for --headless-out: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    backend: framework::BackendChoice,
}

fn run(args: Args) -> Result<()> {
    let size = (args.width, args.height);
    if let Some(path) = &args.headless_out {
        let out = OutputFile::check(path)?;
        let context = framework::HeadlessContext::new(args.backend)?;
        let mut lesson = Lesson::init(&context, size, (None, true))?;
        let target = common::image_target(context.gl(), size, false)?;
        lesson.draw(size, Destination::Target(&target))?;
        return common::finish(&out, &target, &context);
    }
    let screenshot = args
        .screenshot
        .as_deref()
        .map(OutputFile::check)
        .transpose()?;
    let options = WindowOptions {
        title: "framework lesson 7: a window".into(),
        size,
        max_frames: args.exit_after,
        ..Default::default()
    };
    window::run::<Lesson>(options, (screenshot, args.still))
}

fn main() {
    env_logger::init();
    common::exit_on_error(run(Args::parse()));
}
