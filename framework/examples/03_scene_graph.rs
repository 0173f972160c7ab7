//! Lesson 3 — the scene graph: groups, children and RenderChimp's transforms.
//!
//! `cargo run --release -p framework --example 03_scene_graph -- --out orrery.png`
//!
//! New here: [`World`] as a tree. A node's world matrix is its parent's times its own
//! local T·R·S ([`framework::Transform`]), so turning a group turns everything under it:
//! a sun turns its group; a planet sits in an orbit group that turns at its own speed;
//! a moon orbits inside the planet's group. `translate` moves in the parent's frame,
//! front is −Z. [`Renderer::draw_scene_pass`] draws every node that has a pipeline for
//! the pass with that pipeline, culled against the view frustum by its bounding sphere.

mod common;

use clap::Parser;
use common::{exit_on_error, Args};
use framework::render::{ClearAction, Views};
use framework::{
    shapes, Geometry, Pipeline, RenderState, Renderer, ShaderProgram, VertexArray, World,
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
    let program = Rc::new(ShaderProgram::load(
        gl,
        &framework::shader_dir(),
        "framework/examples/lit",
        "",
    )?);
    let program = Pipeline::new(program, RenderState::default(), "");
    let ball = Rc::new(VertexArray::from_mesh(gl, &shapes::sphere(1.0, 32, 16))?);
    let body = |albedo: Vec3| {
        let mut g = Geometry::new(ball.clone(), "lit", program.clone()).with_bound_radius(1.0);
        g.uniforms
            .set("Albedo", albedo)
            .set("LightDirection", Vec3::new(-0.5, 0.6, 0.6).normalize());
        g
    };

    let mut world = World::new();
    let root = world.root();
    // The sun, and the orbit groups that carry the planet and its moon.
    let sun = world.add_geometry("sun", root, body(Vec3::new(1.0, 0.75, 0.2)));
    world.transform_mut(sun).set_scale(Vec3::splat(0.8));
    let orbit = world.add_group("planet orbit", root);
    world
        .transform_mut(orbit)
        .set_rotation(Quat::from_rotation_y(0.5));
    let planet_group = world.add_group("planet", orbit);
    world
        .transform_mut(planet_group)
        .translate(Vec3::new(2.2, 0.0, 0.0));
    let planet = world.add_geometry("planet body", planet_group, body(Vec3::new(0.2, 0.45, 0.9)));
    world.transform_mut(planet).set_scale(Vec3::splat(0.35));
    let moon_orbit = world.add_group("moon orbit", planet_group);
    // Tilted, and turned on its own: it composes with the planet's orbit above it.
    world
        .transform_mut(moon_orbit)
        .set_rotation(Quat::from_rotation_z(0.4) * Quat::from_rotation_y(-1.3));
    let moon = world.add_geometry("moon", moon_orbit, body(Vec3::new(0.7, 0.7, 0.7)));
    world
        .transform_mut(moon)
        .translate(Vec3::new(0.75, 0.0, 0.0))
        .set_scale(Vec3::splat(0.15));
    println!(
        "moon at {:.2} in the world (its local offset is (0.75, 0, 0))",
        world.world_position(moon)
    );

    let target = common::image_target(gl, args.size(), true)?;
    let mut renderer = Renderer::new(&context)?;
    let eye = Vec3::new(0.0, 2.2, 5.0);
    let view = common::view_of_origin(eye, 45.0, args.aspect(), 20.0);
    let clear = ClearAction::color_and_depth(Vec4::new(0.02, 0.02, 0.05, 1.0));
    renderer.begin_pass(&target, clear);
    renderer.draw_scene_pass(&world, Views::One(&view), "lit", &[])?;
    renderer.end_pass();
    common::finish(&out, &target, &context)
}
