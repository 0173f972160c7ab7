//! Lesson 6 — a cube map captured at a point: the dynamic reflection of the 2014 report.
//!
//! `cargo run --release -p framework --example 06_cube_map_capture -- --out cross.png`
//!
//! New here: [`CubeCapture`]. Six 90° cameras at one point, one per face (`PosX` …
//! `NegZ`, OpenGL's orientation: see [`framework::CubeFace`]), each render the scene
//! with lesson 4's deferred pipeline; each composite is written straight into its face
//! of a [`framework::CubeMap`] — a render target with a cube face attached, the
//! framebuffer code the report had to write by hand. The output lays the faces out as
//! a cross: +Y on top; −X, +Z, +X, −Z across; −Y below.

mod common;

use clap::Parser;
use common::little_scene::LittleScene;
use common::{exit_on_error, Args};
use framework::render::CubeCapture;
use framework::{DeferredRenderer, Renderer, TextureFormat};
use glam::Vec3;

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

fn run(args: Args) -> framework::Result<()> {
    let (out, context) = common::start(&args)?;
    let gl = context.gl();
    let mut scene = LittleScene::new(gl, 1.0)?;
    scene.update(0.5);
    let mut renderer = Renderer::new(&context)?;
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir())?;
    // Faces a quarter of the output's height: the cross is 4 faces wide, 3 high.
    let face = (args.height / 3).clamp(8, 1024);
    let capture = CubeCapture::new(gl, face, TextureFormat::Rgba16F)?;
    let centre = Vec3::new(0.3, 1.0, 0.8);
    capture.capture(
        &mut deferred,
        &mut renderer,
        &scene.world,
        centre,
        0.05,
        50.0,
        &[],
    )?;
    let cross = capture.cross_image(&mut deferred, &mut renderer)?;
    out.write_png(&cross)?;
    println!(
        "{}: wrote {} ({face}² faces)",
        context.backend().name(),
        out.path().display()
    );
    Ok(())
}
