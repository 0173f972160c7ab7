//! Lesson 4 — deferred shading: the G-buffer, the composite that lights it, tone mapping.
//!
//! `cargo run --release -p framework --example 04_deferred_shading -- --out deferred.png`
//!
//! New here: [`DeferredRenderer`], stage by stage. Geometry with a `gbuffer` pipeline
//! writes albedo, specular and normal (and depth) into the G-buffer; each light then
//! draws only the screen rectangle its radius can reach, adding its light into an
//! accumulation target; the composite adds ambient sky light, the lights and the sky
//! itself into an HDR (RGBA16F) target; the tone map (ACES, then sRGB) turns HDR into the
//! 8-bit image. This is the pipeline of the course's deferred assignment, and what every
//! cube-map face of the bubbles is rendered with. Then the shortcut,
//! [`DeferredRenderer::render_view`], which runs the same four stages in one call.

mod common;

use clap::Parser;
use common::little_scene::LittleScene;
use common::{exit_on_error, Args};
use framework::render::{ClearAction, Destination, Views};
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
    let views = Views::One(&view);

    // The three stages. `frame` holds the G-buffer and the HDR target of this size, made
    // on first use and kept. The composite shades each screen tile with the lights that
    // reach it (their spheres' rectangles on screen), reading the G-buffer once.
    let frame = deferred.frame(args.width, args.height)?;
    deferred.gbuffer_pass(&mut renderer, &scene.world, views, &[], &frame)?;
    let lights = deferred.visible_lights(&scene.world, views, args.size());
    let hdr = frame.ensure_hdr()?;
    deferred.composite_pass(&mut renderer, views, &frame, &lights, hdr)?;
    renderer.begin_pass(&target, ClearAction::LOAD);
    deferred.tonemap(&mut renderer, hdr.color_texture(0).expect("an HDR colour"))?;
    renderer.end_pass();
    let by_stages = target.read_rgba8(0)?;

    // The shortcut: the same stages in one call, the same image.
    let shortcut = common::image_target(gl, args.size(), false)?;
    let size = args.size();
    let to = Destination::Target(&shortcut);
    deferred.render_view(&mut renderer, &scene.world, &view, size, to)?;
    let same = shortcut.read_rgba8(0)? == by_stages;
    let stats = deferred.stats();
    println!(
        "{} lights drawn, {} culled; render_view gives the same image: {same}",
        stats.lights_drawn / 2,
        stats.lights_culled / 2
    );
    common::finish(&out, &target, &context)
}
