//! Lesson 1 — a triangle: a context, a mesh in a vertex array, a shader program, a
//! render target, one draw.
//!
//! `cargo run --release -p framework --example 01_triangle -- --out triangle.png`
//!
//! New here: [`HeadlessContext`] (a GL context with no window), [`Mesh`] →
//! [`VertexArray`] (attributes `Vertex`, `Normal`, `Texcoord` at locations 0, 1, 2),
//! [`ShaderProgram::load`] (`shaders/examples/flat.vs` + `.fs`), [`RenderTarget`] (a
//! framebuffer with a texture to draw into), and [`Renderer`], which draws a geometry
//! node of a [`World`] seen from a camera view.

mod common;

use clap::Parser;
use common::{exit_on_error, Args};
use framework::resources::Mesh;
use framework::{
    CameraView, Geometry, RenderTarget, Renderer, ShaderProgram, TextureFormat, VertexArray, World,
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
        indices: vec![0, 1, 2],
    };
    let triangle = Rc::new(VertexArray::from_mesh(gl, &mesh)?);
    let program = Rc::new(ShaderProgram::load(
        gl,
        &framework::shader_dir(),
        "examples/flat",
        "",
    )?);

    // The scene graph holds what is drawn: one geometry node, drawn in the pass "flat".
    let mut world = World::new();
    let root = world.root();
    let node = world.add_geometry("triangle", root, Geometry::new(triangle, "flat", program));

    // Draw into an 8-bit RGBA target: bind, clear, draw, read back.
    let target = RenderTarget::with_textures(
        gl,
        "image",
        args.width,
        args.height,
        &[TextureFormat::Rgba8],
        None,
    )?;
    let mut renderer = Renderer::new(&context)?;
    renderer.set_render_target(&target);
    renderer.clear(Some(Vec4::new(0.08, 0.08, 0.1, 1.0)), false);
    // The shader ignores the camera; any view will do.
    let view = CameraView::look_at(Vec3::Z, Vec3::ZERO, Vec3::Y, 1.0, args.aspect(), 0.1, 10.0);
    renderer.render(&world, &view, node, "flat");
    common::finish(&out, &target, &context)
}
