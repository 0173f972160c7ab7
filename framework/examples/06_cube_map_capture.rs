//! Lesson 6 — a cube map captured at a point: the dynamic reflection of the 2014 report.
//!
//! `cargo run --release -p framework --example 06_cube_map_capture -- --out cross.png`
//!
//! New here: a [`CubeMap`] rendered into face by face. Six 90° cameras at one point, one
//! per face (`PosX` … `NegZ`, OpenGL's orientation: see [`CubeFace`]), each render the
//! scene with lesson 4's deferred pipeline, the composite written straight into its face
//! — a render target with a cube face attached ([`Attachment::CubeFace`]), the
//! framebuffer code the report had to write by hand. Then the shortcut,
//! [`CubeCapture::capture`], which does the same in one call (and keeps the per-face
//! targets; it can also capture in one layered pass, re-light or keep the surface its
//! lamps lit: `framework/src/render/cube_capture/`). The output lays the faces out as a
//! cross — +Y on top; −X, +Z, +X, −Z across; −Y below — in the middle of the image.

mod common;

use clap::Parser;
use common::little_scene::LittleScene;
use common::{exit_on_error, Args};
use framework::render::{CaptureAt, CubeCapture};
use framework::resources::{DepthAttachment, RenderTargetDesc};
use framework::{
    Attachment, CameraView, CubeFace, CubeMap, DeferredRenderer, RenderTarget, Renderer,
    TextureFormat,
};
use glam::Vec3;
use std::rc::Rc;

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

fn run(args: Args) -> framework::Result<()> {
    let (out, context) = common::start(&args)?;
    let gl = context.gl();
    let mut scene = LittleScene::new(gl, 1.0)?;
    scene.update(0.5);
    let mut renderer = Renderer::new(&context)?;
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir())?;
    // The largest faces whose cross (4 faces wide, 3 high) fits the image.
    let face = (args.width / 4).min(args.height / 3).clamp(1, 1024);
    let (centre, near, far) = (Vec3::new(0.3, 1.0, 0.8), 0.05, 50.0);

    // By hand: a cube map, and for each face a target with that face attached.
    let cube = Rc::new(CubeMap::empty(gl, face, TextureFormat::Rgba16F)?);
    let mut faces = Vec::new();
    for f in CubeFace::ALL {
        let target = RenderTarget::new(
            gl,
            RenderTargetDesc {
                name: format!("face {}", f.label()),
                colors: vec![Attachment::CubeFace(cube.clone(), f)],
                depth: DepthAttachment::None,
            },
        )?;
        let view = CameraView::cube_face(centre, f, near, far);
        deferred.render_scene(
            &mut renderer,
            &scene.world,
            &view,
            &[],
            Some(&target),
            (0, 0),
        )?;
        faces.push(target);
    }

    // The shortcut.
    let capture = CubeCapture::new(gl, face, TextureFormat::Rgba16F)?;
    let at = CaptureAt {
        centre,
        near,
        far,
        exclude: &[],
    };
    capture.capture(&mut deferred, &mut renderer, &scene.world, at)?;
    let mut same = true;
    for (f, by_hand) in CubeFace::ALL.into_iter().zip(&faces) {
        same &= by_hand.read_rgba_f32(0)? == capture.face_target(f).read_rgba_f32(0)?;
    }

    let cross = capture.cross_image(&mut deferred, &mut renderer)?;
    let mut image =
        image::RgbaImage::from_pixel(args.width, args.height, image::Rgba([0, 0, 0, 255]));
    let (x, y) = (
        (args.width - cross.width()) / 2,
        (args.height - cross.height()) / 2,
    );
    image::imageops::replace(&mut image, &cross, x as i64, y as i64);
    out.write_png(&image)?;
    println!(
        "{}: wrote {} ({face}² faces); CubeCapture gives the same faces: {same}",
        context.backend().name(),
        out.path().display()
    );
    Ok(())
}
