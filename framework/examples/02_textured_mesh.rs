//! Lesson 2 — a textured mesh: a texture made from pixels, a mesh from the shape
//! library, a camera, automatic uniforms and a depth buffer.
//!
//! `cargo run --release -p framework --example 02_textured_mesh -- --out box.png`
//!
//! New here: [`Texture::with_data`] (and `from_png` for files), `framework::shapes`,
//! a [`CameraView`] whose matrices reach the shader as the automatic uniforms
//! `WorldViewProjection` and `WorldInverseTranspose`, uniforms set on the geometry
//! (`Image`, `LightDirection`), and a depth attachment so near faces hide far ones.

mod common;

use clap::Parser;
use common::{exit_on_error, Args};
use framework::render::{ClearAction, Draw, Views};
use framework::resources::Filter;
use framework::{
    shapes, CameraView, Geometry, Pipeline, RenderState, RenderTarget, Renderer, ShaderProgram,
    Texture, TextureFormat, VertexArray, World,
};
use glam::{Quat, Vec3, Vec4};
use std::rc::Rc;

/// A 4×4 checker in two colours, 32 pixels a square.
fn checker() -> Vec<u8> {
    let mut pixels = Vec::new();
    for y in 0..128u32 {
        for x in 0..128u32 {
            let dark = ((x / 32) + (y / 32)) % 2 == 0;
            pixels.extend_from_slice(if dark {
                &[40, 90, 160, 255]
            } else {
                &[240, 200, 80, 255]
            });
        }
    }
    pixels
}

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

fn run(args: Args) -> framework::Result<()> {
    let (out, context) = common::start(&args)?;
    let gl = context.gl();
    let image = Rc::new(Texture::with_data(
        gl,
        128,
        128,
        TextureFormat::Rgba8,
        Some(&checker()),
    )?);
    image.set_filter(Filter::Nearest);

    let program = Rc::new(ShaderProgram::load(
        gl,
        &framework::shader_dir(),
        "framework/examples/textured",
        "",
    )?);
    let cube = Rc::new(VertexArray::from_mesh(gl, &shapes::cuboid(Vec3::ONE))?);
    let pipeline = Pipeline::new(program, RenderState::default(), "");
    let mut geometry = Geometry::new(cube, "textured", pipeline.clone());
    geometry
        .uniforms
        .set("Image", image)
        .set("LightDirection", Vec3::new(0.4, 0.8, 0.45).normalize());

    let mut world = World::new();
    let root = world.root();
    let node = world.add_geometry("box", root, geometry);
    // Turned so three faces show.
    world
        .transform_mut(node)
        .set_rotation(Quat::from_euler(glam::EulerRot::YXZ, 0.6, 0.45, 0.0));

    let depth = Some(TextureFormat::Depth32F);
    let target = RenderTarget::with_textures(
        gl,
        "image",
        args.width,
        args.height,
        &[TextureFormat::Rgba8],
        depth,
    )?;
    let mut renderer = Renderer::new(&context)?;
    let eye = Vec3::new(0.0, 0.4, 2.6);
    let view = CameraView::look_at(
        eye,
        Vec3::ZERO,
        Vec3::Y,
        45f32.to_radians(),
        args.aspect(),
        0.1,
        10.0,
    );
    // Clear depth too: the far plane everywhere, so the box's nearest faces win.
    let clear = ClearAction::color_and_depth(Vec4::new(0.08, 0.08, 0.1, 1.0));
    renderer.begin_pass(&target, clear);
    renderer.apply_pipeline(&pipeline);
    renderer.draw(Draw::node(&world, node, Views::One(&view)))?;
    renderer.end_pass();
    common::finish(&out, &target, &context)
}
