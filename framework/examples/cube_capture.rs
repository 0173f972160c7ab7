//! Captures a cube map at a point of the demo environment and writes it as a 4:3
//! horizontal cross (see `CubeCapture::cross_image` for the layout).
//!
//! `cargo run --release -p framework --example cube_capture -- --size 128 --out cross.png`

mod common;

use clap::Parser;
use common::{exit_on_error, Args};
use framework::demo_env::DemoScene;
use framework::render::CubeCapture;
use framework::{
    output_file::OutputFile, DeferredRenderer, HeadlessContext, Renderer, TextureFormat,
};
use glam::Vec3;

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

fn run(args: Args) -> framework::Result<()> {
    let out = OutputFile::check(&args.out)?;
    let context = HeadlessContext::new(args.backend)?;
    let gl = context.gl();
    let scene = DemoScene::new(gl, 1.0)?;
    let mut renderer = Renderer::new(&context)?;
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir())?;
    let capture = CubeCapture::new(gl, args.size, TextureFormat::Rgba16F)?;
    // Six 90° renders of the lit scene from one point, each into one face.
    capture.capture(
        &mut deferred,
        &mut renderer,
        &scene.world,
        Vec3::new(0.0, 1.6, 0.0),
        0.05,
        100.0,
        &[],
    )?;
    out.write_png(&capture.cross_image(&mut deferred, &mut renderer)?)?;
    println!("{}: wrote {}", context.backend().name(), args.out.display());
    Ok(())
}
