//! The courtyard: content the bubbles demo (and the framework's tests) render, kept out
//! of the framework itself. Made procedurally: a courtyard with coloured walls,
//! pillars, a checkered floor, the sky, moving coloured objects and animated coloured
//! point lights — something worth seeing in a reflection.
//!
//! The courtyard spans x, z ∈ [−10, 10] with the floor at y = 0; the middle
//! (|x|, |z| < 4, y ∈ [0.5, 4]) is kept free for the bubbles.
#![warn(missing_docs)]

use framework::scene::{Camera, Geometry, Light, NodeId, World};
use framework::{shapes, Gl, Pipeline, RenderState, Result, ShaderProgram, SourceDir, VertexArray};
use glam::{Quat, Vec3};
use std::f64::consts::TAU;
use std::rc::Rc;

/// A periodic motion: a circle of `radius` about `center` at `period` seconds a turn.
#[derive(Clone, Copy, Debug)]
struct Orbit {
    center: Vec3,
    radius: f32,
    period: f64,
    phase: f64,
    bob: f32,
}

/// An [`Orbit`] in one line.
fn orbit(center: [f32; 3], radius: f32, period: f64, phase: f64, bob: f32) -> Orbit {
    Orbit {
        center: Vec3::from_array(center),
        radius,
        period,
        phase,
        bob,
    }
}

impl Orbit {
    fn position(&self, time: f64) -> Vec3 {
        // Reduce the phase in f64 so a late time stays exact in f32.
        let turn = (time / self.period + self.phase).rem_euclid(1.0);
        let a = (turn * TAU) as f32;
        self.center
            + Vec3::new(
                a.cos() * self.radius,
                (2.0 * a).sin() * self.bob,
                a.sin() * self.radius,
            )
    }
}

/// More moving things than the courtyard's own: a harder scene whose cost is in the
/// environment (the benchmark's busy scene).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Extras {
    /// Extra objects (boxes, balls and cones in turn) on seeded orbits around the
    /// middle, outside the bubbles' space.
    pub movers: u32,
    /// Extra coloured point lights on seeded orbits.
    pub lamps: u32,
}

/// The most extras of each kind a scene may ask for.
pub const MAX_EXTRAS: u32 = 256;

/// A well-mixed hash in 0..1, to place extras deterministically.
fn unit(i: u32, k: u64) -> f32 {
    let mut x =
        (i as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ k.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x ^= x >> 31;
    x = x.wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^= x >> 29;
    (x >> 40) as f32 / (1u64 << 24) as f32
}

/// The walled interior of the courtyard, in its own coordinates: the floor at y = 0 up
/// to the walls' tops, between the walls' inner faces (centred at ±10, 0.5 thick). A
/// reflection proxy for parallax correction (bubbles' `parallax_correction`).
pub const INTERIOR: (Vec3, Vec3) = (Vec3::new(-9.75, 0.0, -9.75), Vec3::new(9.75, 4.0, 9.75));

/// Handles to the demo environment's animated nodes.
pub struct Courtyard {
    /// The root group of the environment.
    pub root: NodeId,
    movers: Vec<Mover>,
    lights: Vec<(NodeId, Orbit)>,
}

fn colored(
    mesh: &Rc<VertexArray>,
    program: &Rc<Pipeline>,
    albedo: Vec3,
    specular: f32,
    radius: f32,
) -> Geometry {
    let mut g = Geometry::new(mesh.clone(), "gbuffer", program.clone()).with_bound_radius(radius);
    g.uniforms
        .set("Albedo", albedo)
        .set("Albedo2", albedo)
        .set("Specular", specular)
        .set("Emissive", 0.0f32)
        .set("Pattern", 0)
        .set("PatternScale", 1.0f32);
    g
}

impl Courtyard {
    /// Builds the environment under `parent`, loading `gbuffer.vs/.fs` from `shader_dir`.
    /// With `animated` false, [`Courtyard::update`] still places everything but
    /// the scene is the same at every time.
    pub fn build(
        gl: &Gl,
        world: &mut World,
        parent: NodeId,
        shader_dir: &SourceDir,
    ) -> Result<Self> {
        Self::build_with(gl, world, parent, shader_dir, Extras::default())
    }

    /// [`Courtyard::build`] with `extras` moving objects and lamps besides its own.
    pub fn build_with(
        gl: &Gl,
        world: &mut World,
        parent: NodeId,
        shader_dir: &SourceDir,
        extras: Extras,
    ) -> Result<Self> {
        let program = Rc::new(ShaderProgram::load(
            gl,
            shader_dir,
            "framework/gbuffer",
            "",
        )?);
        let program = Pipeline::new(program, RenderState::default(), "");
        let meshes = Meshes {
            cube: Rc::new(VertexArray::from_mesh(gl, &shapes::cuboid(Vec3::ONE))?),
            ball: Rc::new(VertexArray::from_mesh(gl, &shapes::sphere(1.0, 24, 12))?),
            pillar: Rc::new(VertexArray::from_mesh(gl, &shapes::cylinder(0.5, 4.5, 20))?),
            cone: Rc::new(VertexArray::from_mesh(gl, &shapes::cone(0.7, 1.6, 20))?),
            floor: Rc::new(VertexArray::from_mesh(gl, &shapes::plane(20.0, 20.0, 1.0))?),
        };
        let root = world.add_group("environment", parent);
        add_still_parts(world, root, &meshes, &program);
        let movers = add_movers(world, root, &meshes, &program, extras);
        let lights = add_lamps(world, root, &meshes, &program, extras);
        let mut env = Courtyard {
            root,
            movers,
            lights,
        };
        env.update(world, 0.0);
        Ok(env)
    }

    /// Places every moving object and light for `time` seconds.
    pub fn update(&mut self, world: &mut World, time: f64) {
        for (id, orbit, spin) in &self.movers {
            let p = orbit.position(time);
            // `spin` is in degrees per second; reduce whole turns in f64.
            let angle = ((time * spin / 360.0).rem_euclid(1.0) * TAU) as f32;
            world
                .transform_mut(*id)
                .set_translation(p)
                .set_rotation(Quat::from_rotation_y(angle));
        }
        for (id, orbit) in &self.lights {
            world
                .transform_mut(*id)
                .set_translation(orbit.position(time));
        }
    }

    /// The light nodes.
    pub fn lights(&self) -> impl Iterator<Item = NodeId> + '_ {
        self.lights.iter().map(|(id, _)| *id)
    }
}

/// The courtyard's meshes, each shared by the nodes that draw it.
struct Meshes {
    cube: Rc<VertexArray>,
    ball: Rc<VertexArray>,
    pillar: Rc<VertexArray>,
    cone: Rc<VertexArray>,
    floor: Rc<VertexArray>,
}

/// A moving node: its orbit, and its spin in degrees per second.
type Mover = (NodeId, Orbit, f64);

/// The floor, the four walls and the four pillars.
fn add_still_parts(world: &mut World, root: NodeId, meshes: &Meshes, program: &Rc<Pipeline>) {
    let Meshes {
        cube,
        pillar,
        floor,
        ..
    } = meshes;
    let mut f = colored(floor, program, Vec3::new(0.8, 0.74, 0.62), 0.3, 15.0);
    f.uniforms
        .set("Albedo2", Vec3::new(0.45, 0.12, 0.08))
        .set("Pattern", 1)
        .set("PatternScale", 0.5f32);
    world.add_geometry("floor", root, f);

    let walls = [
        (
            "wall north",
            Vec3::new(0.0, 2.0, -10.0),
            Vec3::new(20.0, 4.0, 0.5),
            Vec3::new(0.7, 0.12, 0.1),
        ),
        (
            "wall south",
            Vec3::new(0.0, 2.0, 10.0),
            Vec3::new(20.0, 4.0, 0.5),
            Vec3::new(0.1, 0.25, 0.7),
        ),
        (
            "wall east",
            Vec3::new(10.0, 2.0, 0.0),
            Vec3::new(0.5, 4.0, 20.0),
            Vec3::new(0.12, 0.55, 0.15),
        ),
        (
            "wall west",
            Vec3::new(-10.0, 2.0, 0.0),
            Vec3::new(0.5, 4.0, 20.0),
            Vec3::new(0.8, 0.6, 0.1),
        ),
    ];
    for (name, at, size, albedo) in walls {
        let mut g = colored(cube, program, albedo, 0.2, size.length() / 2.0);
        g.uniforms
            .set("Albedo2", albedo * 0.45 + Vec3::splat(0.05))
            .set("Pattern", 2)
            .set("PatternScale", 1.0f32);
        let id = world.add_geometry(name, root, g);
        world.transform_mut(id).set_translation(at).set_scale(size);
    }
    for (i, (x, z)) in [(-6.0, -6.0), (6.0, -6.0), (6.0, 6.0), (-6.0, 6.0)]
        .into_iter()
        .enumerate()
    {
        let id = world.add_geometry(
            &format!("pillar {i}"),
            root,
            colored(pillar, program, Vec3::splat(0.85), 0.6, 2.5),
        );
        world
            .transform_mut(id)
            .set_translation(Vec3::new(x, 0.0, z));
    }
}

/// The moving objects, and the extra movers the scene asks for.
fn add_movers(
    world: &mut World,
    root: NodeId,
    meshes: &Meshes,
    program: &Rc<Pipeline>,
    extras: Extras,
) -> Vec<Mover> {
    let Meshes {
        cube, ball, cone, ..
    } = meshes;
    // Moving objects: (name, mesh, albedo, scale, orbit, spin in degrees per second).
    let mut movers = Vec::new();
    let objects = [
        (
            "red ball",
            &ball,
            Vec3::new(0.9, 0.1, 0.1),
            0.6,
            orbit([0.0, 1.0, 0.0], 7.5, 17.0, 0.0, 0.4),
            0.0,
        ),
        (
            "teal ball",
            &ball,
            Vec3::new(0.1, 0.7, 0.7),
            0.6,
            orbit([0.0, 2.5, 0.0], 6.0, -23.0, 0.3, 0.8),
            0.0,
        ),
        (
            "spinning box",
            &cube,
            Vec3::new(0.9, 0.9, 0.2),
            1.2,
            orbit([-4.5, 0.6, 5.0], 0.0, 1.0, 0.0, 0.0),
            40.0,
        ),
        (
            "purple cone",
            &cone,
            Vec3::new(0.55, 0.2, 0.8),
            1.0,
            orbit([4.5, 0.0, -4.5], 1.0, 11.0, 0.6, 0.0),
            0.0,
        ),
    ];
    for (name, mesh, albedo, scale, path, spin) in objects {
        let id = world.add_geometry(name, root, colored(mesh, program, albedo, 0.5, 1.7));
        world.transform_mut(id).set_scale(Vec3::splat(scale));
        movers.push((id, path, spin));
    }
    // The extras circle just outside the bubbles' space (|x|, |z| < 4), inside 6.2
    // so a camera at the usual 7 or more units out stays clear of them.
    let shapes = [cube, ball, cone];
    for i in 0..extras.movers.min(MAX_EXTRAS) {
        let albedo = Vec3::new(unit(i, 1), unit(i, 2), unit(i, 3)) * 0.8 + 0.1;
        let path = orbit(
            [0.0, 0.4 + 2.6 * unit(i, 4), 0.0],
            4.8 + 1.4 * unit(i, 5),
            (9.0 + 20.0 * unit(i, 6) as f64) * if i % 2 == 0 { 1.0 } else { -1.0 },
            unit(i, 7) as f64,
            0.5 * unit(i, 8),
        );
        let mesh = shapes[i as usize % 3];
        let g = colored(mesh, program, albedo, 0.5, 1.7);
        let id = world.add_geometry(&format!("extra mover {i}"), root, g);
        world
            .transform_mut(id)
            .set_scale(Vec3::splat(0.25 + 0.3 * unit(i, 9)));
        movers.push((id, path, 30.0 + 90.0 * unit(i, 10) as f64));
    }

    movers
}

/// The coloured point lights, each carrying a small glowing bulb, and the extra lamps.
fn add_lamps(
    world: &mut World,
    root: NodeId,
    meshes: &Meshes,
    program: &Rc<Pipeline>,
    extras: Extras,
) -> Vec<(NodeId, Orbit)> {
    let ball = &meshes.ball;
    // Coloured point lights, each carrying a small glowing bulb.
    let mut lights = Vec::new();
    let lamps = [
        (
            Vec3::new(1.0, 0.55, 0.25),
            orbit([0.0, 3.2, 0.0], 5.0, 13.0, 0.0, 0.5),
        ),
        (
            Vec3::new(0.3, 0.5, 1.0),
            orbit([0.0, 2.0, 0.0], 8.0, -19.0, 0.25, 0.6),
        ),
        (
            Vec3::new(0.4, 1.0, 0.45),
            orbit([3.0, 1.2, 3.0], 2.5, 7.0, 0.5, 0.3),
        ),
        (
            Vec3::new(1.0, 0.3, 0.7),
            orbit([-3.0, 3.5, -3.0], 3.0, 9.0, 0.75, 0.4),
        ),
    ];
    let extra_lamps = (0..extras.lamps.min(MAX_EXTRAS)).map(|i| {
        let color = Vec3::new(unit(i, 11), unit(i, 12), unit(i, 13)) * 0.8 + 0.2;
        let path = orbit(
            [0.0, 1.0 + 3.0 * unit(i, 14), 0.0],
            2.5 + 3.5 * unit(i, 15),
            (5.0 + 15.0 * unit(i, 16) as f64) * if i % 2 == 0 { -1.0 } else { 1.0 },
            unit(i, 17) as f64,
            0.6 * unit(i, 18),
        );
        (color, path)
    });
    for (i, (color, path)) in lamps.into_iter().chain(extra_lamps).enumerate() {
        let light = Light {
            color,
            intensity: 14.0,
            radius: 11.0,
        };
        let light = world.add_light(&format!("lamp {i}"), root, light);
        let mut bulb = colored(ball, program, color, 0.0, 1.0);
        bulb.uniforms.set("Emissive", 2.5f32);
        let b = world.add_geometry(&format!("lamp {i} bulb"), light, bulb);
        world.transform_mut(b).set_scale(Vec3::splat(0.12));
        lights.push((light, path));
    }
    lights
}

/// The demo environment with a camera looking into the courtyard: what the examples
/// and the framework's tests render.
pub struct CourtyardScene {
    /// The world.
    pub world: World,
    /// Its animated environment.
    pub environment: Courtyard,
    /// The camera node.
    pub camera: NodeId,
}

impl CourtyardScene {
    /// Builds the scene for a view of `aspect` = width / height.
    pub fn new(gl: &Gl, aspect: f32) -> Result<Self> {
        let mut world = World::new();
        let root = world.root();
        let environment = Courtyard::build(gl, &mut world, root, &framework::shader_dir())?;
        let camera = world.add_camera(
            "camera",
            root,
            Camera::perspective(60f32.to_radians(), aspect, 0.1, 100.0),
        );
        world
            .transform_mut(camera)
            .set_translation(Vec3::new(0.0, 2.4, 8.5))
            .look_at(Vec3::new(0.0, 1.4, 0.0), Vec3::Y);
        Ok(CourtyardScene {
            world,
            environment,
            camera,
        })
    }
}
