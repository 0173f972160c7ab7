//! The demo environment in a window with the course's fly camera (WASD + Q/E, drag with
//! a mouse button to look, Shift to run, Esc to quit).
//!
//! `cargo run --release -p framework --example window`

use framework::demo_env::DemoScene;
use framework::fly_camera::FlyCamera;
use framework::render::Destination;
use framework::window::{self, Control, Input, WindowApp, WindowOptions};
use framework::{CameraView, DeferredRenderer, GlContext, Renderer, Result};

struct Demo {
    scene: DemoScene,
    fly: FlyCamera,
    renderer: Renderer,
    deferred: DeferredRenderer,
    time: f64,
}

impl WindowApp for Demo {
    type Config = ();
    type Output = ();

    fn init(context: &GlContext, size: (u32, u32), _config: ()) -> Result<Self> {
        let scene = DemoScene::new(context.gl(), size.0.max(1) as f32 / size.1.max(1) as f32)?;
        let fly = FlyCamera::new(&scene.world, scene.camera);
        Ok(Demo {
            scene,
            fly,
            renderer: Renderer::new(context)?,
            deferred: DeferredRenderer::new(context.gl(), &framework::shader_dir())?,
            time: 0.0,
        })
    }

    fn resize(&mut self, _context: &GlContext, size: (u32, u32)) {
        if let Some(camera) = self.scene.world.camera_mut(self.scene.camera) {
            camera.set_aspect(size.0 as f32 / size.1 as f32);
        }
        self.deferred.retain_frames(&[size]);
    }

    fn update(&mut self, _context: &GlContext, input: &Input, dt: f32) -> Control {
        self.time += dt as f64;
        self.fly.update(&mut self.scene.world, &input.fly(), dt);
        self.scene
            .environment
            .update(&mut self.scene.world, self.time);
        Control::Continue
    }

    fn render(&mut self, _context: &GlContext, size: (u32, u32)) -> Result<()> {
        let view = CameraView::from_camera(&self.scene.world, self.scene.camera).expect("camera");
        let world = &self.scene.world;
        self.deferred
            .render_view(&mut self.renderer, world, &view, size, Destination::Screen)?;
        Ok(())
    }

    fn finish(self, _context: &GlContext) {}
}

/// The demo environment in a window: WASD + Q/E fly, drag to look, Shift runs, Esc quits.
#[derive(clap::Parser)]
#[command(name = "window")]
struct Args {
    /// Close the window after this many frames (default: when closed).
    #[arg(long)]
    exit_after: Option<u64>,
}

fn main() {
    env_logger::init();
    let args = <Args as clap::Parser>::parse();
    let options = WindowOptions {
        title: "framework: deferred demo environment".into(),
        max_frames: args.exit_after,
        ..Default::default()
    };
    if let Err(e) = window::run::<Demo>(options, ()) {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
