//! Renders the demo environment with deferred shading into a PNG.
//!
//! `cargo run --release -p framework --example deferred_scene -- --backend egl --out a.png`

mod common;

use clap::Parser;
use common::{exit_on_error, Args};
use framework::demo_env::DemoScene;
use framework::render::Destination;
use framework::{
    output_file::OutputFile, CameraView, DeferredRenderer, HeadlessContext, RenderTarget, Renderer,
    TextureFormat,
};

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

fn run(args: Args) -> framework::Result<()> {
    let out = OutputFile::check(&args.out)?;
    // init
    let context = HeadlessContext::new(args.backend)?;
    let gl = context.gl();
    let scene = DemoScene::new(gl, args.width as f32 / args.height as f32)?;
    let mut renderer = Renderer::new(&context)?;
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir())?;
    let output = RenderTarget::with_textures(
        gl,
        "output",
        args.width,
        args.height,
        &[TextureFormat::Rgba8],
        None,
    )?;

    // render: G-buffer, lights, composite into the HDR target, then tone map.
    let view = CameraView::from_camera(&scene.world, scene.camera).expect("a camera node");
    let size = (args.width, args.height);
    deferred.render_view(
        &mut renderer,
        &scene.world,
        &view,
        size,
        Destination::Target(&output),
    )?;
    out.write_png(&output.read_rgba8(0)?)?;
    println!(
        "{} ({}): wrote {}",
        context.backend().name(),
        context.caps().renderer,
        args.out.display()
    );
    Ok(())
}
