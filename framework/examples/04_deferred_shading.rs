//! Lesson 4 — deferred shading: the G-buffer, a light pass, the composite, tone mapping.
//!
//! `cargo run --release -p framework --example 04_deferred_shading -- --out deferred.png`
//!
//! New here: [`DeferredRenderer`]. Geometry with a `gbuffer` program writes albedo,
//! specular and normal (and depth) into the G-buffer; each light then draws only the
//! screen rectangle its radius can reach, adding its light; the composite adds ambient
//! sky light and the sky itself into an HDR (RGBA16F) target; the tone map (ACES, then
//! sRGB) turns HDR into the 8-bit image. This is the pipeline of the course's deferred
//! assignment, and what every cube-map face of the bubbles is rendered with.

mod common;

use clap::Parser;
use common::little_scene::LittleScene;
use common::{exit_on_error, Args};
use framework::render::Destination;
use framework::{CameraView, DeferredRenderer, Renderer};

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

fn run(args: Args) -> framework::Result<()> {
    let (out, context) = common::start(&args)?;
    let gl = context.gl();
    let mut scene = LittleScene::new(gl, args.aspect())?;
    scene.update(1.0);
    let mut renderer = Renderer::new(&context)?;
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir())?;
    let target = common::image_target(gl, args.size(), false)?;

    let view = CameraView::from_camera(&scene.world, scene.camera).expect("a camera node");
    let size = (args.width, args.height);
    deferred.render_view(
        &mut renderer,
        &scene.world,
        &view,
        size,
        Destination::Target(&target),
    )?;
    let stats = deferred.stats();
    println!(
        "{} lights drawn, {} culled",
        stats.lights_drawn, stats.lights_culled
    );
    common::finish(&out, &target, &context)
}
