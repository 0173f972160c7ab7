//! Lesson 5 — render to texture: one render's output is the next one's input.
//!
//! `cargo run --release -p framework --example 05_render_to_texture -- --out tv.png`
//!
//! New here: a [`RenderTarget`]'s colour attachment is a [`framework::Texture`] like any
//! other. The little scene of lesson 4 is rendered into an offscreen target; that
//! texture is then set as the `Image` uniform of a screen in a second scene, drawn with
//! lesson 2's textured program. (The 2014 report's cube maps are this idea six times
//! over: lesson 6.)

mod common;

use clap::Parser;
use common::little_scene::LittleScene;
use common::{exit_on_error, Args};
use framework::render::{ClearAction, Destination, Draw, Views};
use framework::{
    shapes, CameraView, DeferredRenderer, Geometry, Pipeline, RenderState, RenderTarget, Renderer,
    ShaderProgram, TextureFormat, VertexArray, World,
};
use glam::{Quat, Vec3, Vec4};
use std::rc::Rc;

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

fn run(args: Args) -> framework::Result<()> {
    let (out, context) = common::start(&args)?;
    let gl = context.gl();
    let mut renderer = Renderer::new(&context)?;

    // Pass 1: the little scene into a 16:9 offscreen texture.
    let mut scene = LittleScene::new(gl, 16.0 / 9.0)?;
    scene.update(2.0);
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir())?;
    let screen =
        RenderTarget::with_textures(gl, "tv picture", 320, 180, &[TextureFormat::Rgba8], None)?;
    let view = CameraView::from_camera(&scene.world, scene.camera).expect("a camera node");
    deferred.render_view(
        &mut renderer,
        &scene.world,
        &view,
        (320, 180),
        Destination::Target(&screen),
    )?;
    let picture = screen
        .color_texture(0)
        .expect("a colour attachment")
        .clone();

    // Pass 2: a television whose screen shows that texture.
    let program = Rc::new(ShaderProgram::load(
        gl,
        &framework::shader_dir(),
        "framework/examples/textured",
        "",
    )?);
    let panel = Rc::new(VertexArray::from_mesh(
        gl,
        &shapes::cuboid(Vec3::new(1.6, 0.9, 0.05)),
    )?);
    let pipeline = Pipeline::new(program, RenderState::default(), "");
    let mut tv = Geometry::new(panel, "textured", pipeline.clone());
    tv.uniforms
        .set("Image", picture)
        .set("LightDirection", Vec3::new(0.0, 0.3, 1.0).normalize());
    let mut world = World::new();
    let root = world.root();
    let node = world.add_geometry("tv", root, tv);
    world
        .transform_mut(node)
        .set_rotation(Quat::from_rotation_y(-0.35));

    let target = common::image_target(gl, args.size(), true)?;
    let eye = Vec3::new(0.0, 0.1, 1.9);
    let view = common::view_of_origin(eye, 50.0, args.aspect(), 10.0);
    let clear = ClearAction::color_and_depth(Vec4::new(0.15, 0.13, 0.12, 1.0));
    renderer.begin_pass(&target, clear);
    renderer.apply_pipeline(&pipeline);
    renderer.draw(Draw::node(&world, node, Views::One(&view)))?;
    renderer.end_pass();
    common::finish(&out, &target, &context)
}
