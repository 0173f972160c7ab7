//! Captures a cube map at a point of the demo environment and writes it as a 4:3
//! horizontal cross: row 1 has +Y in column 2; row 2 is −X, +Z, +X, −Z; row 3 has −Y in
//! column 2. Each face is shown in GL's texel layout (its row 0, t = 0, at the top), so
//! neighbouring faces meet along their shared edges.
//!
//! `cargo run --release -p framework --example cube_capture -- --size 128 --out cross.png`

mod common;

use clap::Parser;
use common::{exit_on_error, Args, DemoScene};
use framework::render::CubeCapture;
use framework::{image_io, CubeFace, DeferredRenderer, HeadlessContext, RenderTarget, Renderer, TextureFormat};
use glam::Vec3;

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

/// Where each face goes in the cross, in face-size cells.
fn cell(face: CubeFace) -> (u32, u32) {
    match face {
        CubeFace::PosY => (1, 0),
        CubeFace::NegX => (0, 1),
        CubeFace::PosZ => (1, 1),
        CubeFace::PosX => (2, 1),
        CubeFace::NegZ => (3, 1),
        CubeFace::NegY => (1, 2),
    }
}

fn run(args: Args) -> framework::Result<()> {
    image_io::check_writable(&args.out)?;
    let context = HeadlessContext::new(args.backend)?;
    let gl = context.gl();
    let scene = DemoScene::new(gl, 1.0)?;
    let mut renderer = Renderer::new(&context)?;
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir())?;
    let s = args.size;
    let capture = CubeCapture::new(gl, s, TextureFormat::Rgba16F)?;
    capture.capture(&mut deferred, &mut renderer, &scene.world, Vec3::new(0.0, 1.6, 0.0), 0.05, 100.0, &[])?;

    // Tone map each face into an 8-bit target and paste it into the cross.
    let face_ldr = RenderTarget::with_textures(gl, "face ldr", s, s, &[TextureFormat::Rgba8], None)?;
    let hdr_face = RenderTarget::with_textures(gl, "face hdr", s, s, &[TextureFormat::Rgba16F], None)?;
    let mut cross = image::RgbaImage::from_pixel(4 * s, 3 * s, image::Rgba([0, 0, 0, 255]));
    for face in CubeFace::ALL {
        copy_face(gl, capture.face_target(face), &hdr_face);
        renderer.set_render_target(&face_ldr);
        deferred.tonemap(&mut renderer, hdr_face.color_texture(0).expect("colour"));
        // read_rgba8 returns image order (GL's top row first); flip back so row 0 is t = 0.
        let image = image::imageops::flip_vertical(&face_ldr.read_rgba8(0)?);
        let (cx, cy) = cell(face);
        image::imageops::replace(&mut cross, &image, (cx * s) as i64, (cy * s) as i64);
    }
    image_io::save_png(&args.out, &cross)?;
    println!("{}: wrote {}", context.backend().name(), args.out.display());
    Ok(())
}

/// Copies a cube face into a 2D texture so the tone-map pass can read it.
fn copy_face(gl: &framework::Gl, from: &RenderTarget, to: &RenderTarget) {
    use glow::HasContext;
    let (w, h) = (from.width() as i32, from.height() as i32);
    unsafe {
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(from.raw()));
        gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(to.raw()));
        gl.blit_framebuffer(0, 0, w, h, 0, 0, w, h, glow::COLOR_BUFFER_BIT, glow::NEAREST);
        gl.bind_framebuffer(glow::FRAMEBUFFER, None);
    }
}
