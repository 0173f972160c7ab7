//! What the three examples share: the command line and the demo scene with a camera.
#![allow(dead_code)]

use framework::demo_env::DemoEnvironment;
use framework::{BackendChoice, Camera, Gl, NodeId, Result, World};
use glam::Vec3;
use std::path::PathBuf;

/// Flags of the headless examples.
#[derive(clap::Parser, Debug)]
pub struct Args {
    /// GL backend: egl, osmesa or auto (EGL, then OSMesa).
    #[arg(long, default_value = "auto")]
    pub backend: BackendChoice,
    /// Image width in pixels.
    #[arg(long, default_value_t = 640)]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 360)]
    pub height: u32,
    /// Cube-map face size (cube_capture only).
    #[arg(long, default_value_t = 128)]
    pub size: u32,
    /// Output PNG.
    #[arg(long, default_value = "out.png")]
    pub out: PathBuf,
}

/// The demo environment with a camera looking into the courtyard.
pub struct DemoScene {
    pub world: World,
    pub environment: DemoEnvironment,
    pub camera: NodeId,
}

impl DemoScene {
    pub fn new(gl: &Gl, aspect: f32) -> Result<Self> {
        let mut world = World::new();
        let root = world.root();
        let environment = DemoEnvironment::build(gl, &mut world, root, &framework::shader_dir())?;
        let camera = world.add_camera("camera", root, Camera::perspective(60f32.to_radians(), aspect, 0.1, 100.0));
        world
            .transform_mut(camera)
            .set_translation(Vec3::new(0.0, 2.4, 8.5))
            .look_at(Vec3::new(0.0, 1.4, 0.0), Vec3::Y);
        Ok(DemoScene { world, environment, camera })
    }
}

/// Prints `error: …` and exits with status 2 on failure.
pub fn exit_on_error(result: Result<()>) {
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
