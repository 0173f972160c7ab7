//! Opens a real window, renders the demo scene (at a fixed time) for a few frames into
//! the window's back buffer, reads the last frame back and writes it as a PNG. The
//! window test runs it under Xvfb.
//!
//! `window_probe WIDTH HEIGHT FRAMES OUT.png`

use courtyard::CourtyardScene;
use framework::render::Destination;
use framework::window::{self, read_screen, Control, Input, WindowApp, WindowOptions};
use framework::{CameraView, DeferredRenderer, GlContext, Renderer, Result};

struct Probe {
    scene: CourtyardScene,
    renderer: Renderer,
    deferred: DeferredRenderer,
    size: (u32, u32),
    rendered: u32,
}

impl WindowApp for Probe {
    type Config = ();
    type Output = (image::RgbaImage, u32, String);

    fn init(context: &GlContext, size: (u32, u32), _config: ()) -> Result<Self> {
        let mut scene = CourtyardScene::new(context.gl(), size.0 as f32 / size.1 as f32)?;
        scene.environment.update(&mut scene.world, 2.5);
        Ok(Probe {
            scene,
            renderer: Renderer::new(context)?,
            deferred: DeferredRenderer::new(context.gl(), &framework::shader_dir())?,
            size,
            rendered: 0,
        })
    }

    fn resize(&mut self, _context: &GlContext, size: (u32, u32)) {
        self.size = size;
    }

    fn update(&mut self, _context: &GlContext, _input: &Input, _dt: f32) -> Control {
        Control::Continue
    }

    fn render(&mut self, _context: &GlContext, size: (u32, u32)) -> Result<()> {
        let view = CameraView::from_camera(&self.scene.world, self.scene.camera).expect("camera");
        let world = &self.scene.world;
        self.deferred
            .render_view(&mut self.renderer, world, &view, size, Destination::Screen)?;
        self.rendered += 1;
        Ok(())
    }

    fn finish(self, context: &GlContext) -> Self::Output {
        // The back buffer still holds the last rendered frame (it was swapped, and with
        // llvmpipe under Xvfb the swap copies, so the back buffer keeps its content);
        // render once more to be sure of what is read.
        let mut me = self;
        let (size, frames) = (me.size, me.rendered);
        let _ = me.render(context, size);
        (
            read_screen(context, size.0, size.1),
            frames,
            context.caps().renderer.clone(),
        )
    }
}

fn main() {
    env_logger::init();
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 5 {
        eprintln!("usage: window_probe WIDTH HEIGHT FRAMES OUT.png");
        std::process::exit(2);
    }
    let parse = |s: &str| {
        s.parse::<u32>().unwrap_or_else(|_| {
            eprintln!("error: '{s}' is not a number");
            std::process::exit(2)
        })
    };
    let options = WindowOptions {
        title: "window probe".into(),
        size: (parse(&args[1]), parse(&args[2])),
        vsync: false,
        max_frames: Some(parse(&args[3]) as u64),
        ..Default::default()
    };
    match window::run::<Probe>(options, ()) {
        Ok((image, frames, renderer)) => {
            framework::image_io::save_png(std::path::Path::new(&args[4]), &image)
                .expect("write PNG");
            println!("rendered {frames} frames on {renderer}");
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    }
}
