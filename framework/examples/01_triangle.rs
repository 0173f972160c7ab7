//! Lesson 1 — a triangle: a context, a mesh in a vertex array, a pipeline, a render
//! target, one pass with one draw.
//!
//! `cargo run --release -p framework --example 01_triangle -- --out triangle.png`
//!
//! New here: [`HeadlessContext`] (a GL context with no window), [`Mesh`] →
//! [`VertexArray`] (attributes `Vertex`, `Normal`, `Texcoord` at locations 0, 1, 2),
//! [`ShaderProgram::load`] (`shaders/framework/examples/flat.vs` + `.fs`), a [`Pipeline`] (the
//! program plus how it draws: depth, blending, culling; fixed once built),
//! [`RenderTarget`] (a framebuffer with a texture to draw into), and the [`Renderer`]'s
//! whole vocabulary: `begin_pass` (target + clear), `apply_pipeline`, `draw`,
//! `end_pass`.

mod common;

use clap::Parser;
use common::{exit_on_error, Args};
use framework::render::{ClearAction, Draw, Views};
use framework::resources::Mesh;
use framework::{
    CameraView, Geometry, Pipeline, RenderState, RenderTarget, Renderer, ShaderProgram,
    TextureFormat, VertexArray, World,
};
use glam::{Vec2, Vec3, Vec4};
use std::rc::Rc;

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

fn run(args: Args) -> framework::Result<()> {
    let (out, context) = common::start(&args)?;
    let gl = context.gl();

    // Three corners in clip space (x, y in −1..1), a colour each in the Normal slot.
    let mesh = Mesh {
        positions: vec![
            Vec3::new(-0.8, -0.7, 0.5),
            Vec3::new(0.8, -0.7, 0.5),
            Vec3::new(0.0, 0.8, 0.5),
        ],
        normals: vec![Vec3::X, Vec3::Y, Vec3::Z],
        texcoords: vec![Vec2::ZERO; 3],
        tangents: Vec::new(), // none: nothing here is normal-mapped
        indices: vec![0, 1, 2],
    };
    let triangle = Rc::new(VertexArray::from_mesh(gl, &mesh)?);
    let program = Rc::new(ShaderProgram::load(
        gl,
        &framework::shader_dir(),
        "framework/examples/flat",
        "",
    )?);
    // The default state: depth test and write, no blending, back faces culled.
    let pipeline = Pipeline::new(program, RenderState::default(), "");

    // The scene graph holds what is drawn: one geometry node, drawn in the pass "flat".
    let mut world = World::new();
    let root = world.root();
    let geometry = Geometry::new(triangle, "flat", pipeline.clone());
    let node = world.add_geometry("triangle", root, geometry);

    // One pass into an 8-bit RGBA target: clear, apply the pipeline, draw, read back.
    let target = RenderTarget::with_textures(
        gl,
        "image",
        args.width,
        args.height,
        &[TextureFormat::Rgba8],
        None,
    )?;
    let mut renderer = Renderer::new(&context)?;
    // The shader ignores the camera; any view will do.
    let view = CameraView::look_at(Vec3::Z, Vec3::ZERO, Vec3::Y, 1.0, args.aspect(), 0.1, 10.0);
    renderer.begin_pass(&target, ClearAction::color(Vec4::new(0.08, 0.08, 0.1, 1.0)));
    renderer.apply_pipeline(&pipeline);
    renderer.draw(Draw::node(&world, node, Views::One(&view)))?;
    renderer.end_pass();
    common::finish(&out, &target, &context)
}
