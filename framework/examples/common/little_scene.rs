//! The scene of lessons 04–07: a checkered floor, a box, a ball and a cone, two coloured
//! point lights and a camera. Geometry carries the `gbuffer` pipeline for the deferred
//! renderer's G-buffer pass (`shaders/framework/gbuffer.vs/.fs`); its uniforms are the material.

use framework::scene::Light;
use framework::shapes;
use framework::{
    Camera, Geometry, Gl, NodeId, Pipeline, RenderState, Result, ShaderProgram, VertexArray, World,
};
use glam::Vec3;
use std::rc::Rc;

/// The world, its camera and the node that spins.
pub struct LittleScene {
    pub world: World,
    pub camera: NodeId,
    pub spinner: NodeId,
}

impl LittleScene {
    pub fn new(gl: &Gl, aspect: f32) -> Result<Self> {
        let mut world = World::new();
        let root = world.root();
        let gbuffer = Rc::new(ShaderProgram::load(
            gl,
            &framework::shader_dir(),
            "framework/gbuffer",
            "",
        )?);
        let gbuffer = Pipeline::new(gbuffer, RenderState::default(), "");
        let mesh = |m: framework::resources::Mesh| VertexArray::from_mesh(gl, &m).map(Rc::new);
        // One material: albedo, specular, and a pattern (0 plain, 1 checker).
        let material = |va: Rc<VertexArray>, albedo: Vec3, pattern: i32, radius: f32| {
            let mut g = Geometry::new(va, "gbuffer", gbuffer.clone()).with_bound_radius(radius);
            g.uniforms
                .set("Albedo", albedo)
                .set("Albedo2", albedo * 0.35)
                .set("Specular", 0.4f32)
                .set("Emissive", 0.0f32)
                .set("Pattern", pattern)
                .set("PatternScale", 1.0f32);
            g
        };
        let floor = material(
            mesh(shapes::plane(12.0, 12.0, 1.0))?,
            Vec3::new(0.8, 0.8, 0.75),
            1,
            9.0,
        );
        world.add_geometry("floor", root, floor);
        let cube = material(
            mesh(shapes::cuboid(Vec3::ONE))?,
            Vec3::new(0.8, 0.2, 0.1),
            0,
            0.9,
        );
        let spinner = world.add_geometry("box", root, cube);
        world
            .transform_mut(spinner)
            .set_translation(Vec3::new(-1.6, 0.5, 0.0));
        let ball = material(
            mesh(shapes::sphere(0.7, 32, 16))?,
            Vec3::new(0.2, 0.5, 0.9),
            0,
            0.7,
        );
        let id = world.add_geometry("ball", root, ball);
        world
            .transform_mut(id)
            .set_translation(Vec3::new(0.4, 0.7, -0.6));
        let cone = material(
            mesh(shapes::cone(0.6, 1.4, 24))?,
            Vec3::new(0.9, 0.8, 0.2),
            0,
            1.0,
        );
        let id = world.add_geometry("cone", root, cone);
        world
            .transform_mut(id)
            .set_translation(Vec3::new(2.0, 0.0, 0.4));
        for (name, at, color) in [
            (
                "warm light",
                Vec3::new(-2.2, 1.2, 1.6),
                Vec3::new(1.0, 0.6, 0.3),
            ),
            (
                "cold light",
                Vec3::new(2.2, 1.0, -0.8),
                Vec3::new(0.3, 0.5, 1.0),
            ),
        ] {
            let light = Light {
                color,
                intensity: 14.0,
                radius: 6.0,
            };
            let id = world.add_light(name, root, light);
            world.transform_mut(id).set_translation(at);
        }
        let lens = Camera::perspective(55f32.to_radians(), aspect, 0.1, 50.0);
        let camera = world.add_camera("camera", root, lens);
        world
            .transform_mut(camera)
            .set_translation(Vec3::new(0.0, 2.2, 5.5))
            .look_at(Vec3::new(0.0, 0.5, 0.0), Vec3::Y);
        Ok(LittleScene {
            world,
            camera,
            spinner,
        })
    }

    /// Turns the box to its angle at `time` seconds.
    pub fn update(&mut self, time: f64) {
        let angle = (time * 0.8).rem_euclid(std::f64::consts::TAU) as f32;
        self.world
            .transform_mut(self.spinner)
            .set_rotation(glam::Quat::from_rotation_y(angle));
    }
}
