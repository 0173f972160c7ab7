//! What the numbered examples share: the command line, a headless context, writing the
//! result, and (from lesson 04 on) a small lit scene.
#![allow(dead_code)]

pub mod little_scene;

use framework::{
    output_file::OutputFile, BackendChoice, CameraView, Gl, HeadlessContext, RenderTarget, Result,
    TextureFormat,
};
use glam::Vec3;
use std::path::PathBuf;

/// Flags of the headless examples.
#[derive(clap::Parser, Debug)]
pub struct Args {
    /// GL backend: egl, osmesa or auto (EGL, then OSMesa).
    #[arg(long, default_value = "auto")]
    pub backend: BackendChoice,
    /// Image width in pixels.
    #[arg(long, default_value_t = 640, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 360, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub height: u32,
    /// Output PNG.
    #[arg(long, default_value = "out.png")]
    pub out: PathBuf,
}

impl Args {
    /// (width, height).
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// width / height.
    pub fn aspect(&self) -> f32 {
        self.width as f32 / self.height as f32
    }
}

/// Checks the output path, then starts the headless context: bad input fails before
/// any GL work.
pub fn start(args: &Args) -> Result<(OutputFile, HeadlessContext)> {
    let out = OutputFile::check(&args.out)?;
    Ok((out, HeadlessContext::new(args.backend)?))
}

/// The image lessons draw into (as lessons 1 and 2 make it): RGBA8 of `size`, with a
/// 32-bit float depth buffer when `depth`.
pub fn image_target(gl: &Gl, size: (u32, u32), depth: bool) -> Result<RenderTarget> {
    let depth = depth.then_some(TextureFormat::Depth32F);
    RenderTarget::with_textures(gl, "image", size.0, size.1, &[TextureFormat::Rgba8], depth)
}

/// A camera at `eye` looking at the origin, +Y up (as lesson 2 makes it).
pub fn view_of_origin(eye: Vec3, fov_y_deg: f32, aspect: f32, far: f32) -> CameraView {
    CameraView::look_at(
        eye,
        Vec3::ZERO,
        Vec3::Y,
        fov_y_deg.to_radians(),
        aspect,
        0.1,
        far,
    )
}

/// Reads colour attachment 0 of `target` back and writes it as PNG.
pub fn finish(out: &OutputFile, target: &RenderTarget, context: &HeadlessContext) -> Result<()> {
    out.write_png(&target.read_rgba8(0)?)?;
    println!(
        "{}: wrote {}",
        context.backend().name(),
        out.path().display()
    );
    Ok(())
}

/// Prints `error: …` and exits with status 2 on failure.
pub fn exit_on_error(result: Result<()>) {
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
