//! The G-buffer's procedural patterns are averaged over each pixel's footprint
//! (`shaders/framework/common/filtered_patterns.glsl`): a checkered floor rendered small matches
//! the same floor rendered 8× larger and box-filtered down, both where its cells are far
//! below a pixel (the horizon) and where they are many pixels wide (at the camera's
//! feet), on both backends. A point-sampled checker fails the far bound several times
//! over; a filter too wide fails the near one.

use framework::render::Destination;
use framework::scene::Light;
use framework::srgb;
use framework::{
    shapes, CameraView, DeferredRenderer, Geometry, GlContext, Pipeline, RenderState, RenderTarget,
    Renderer, ShaderProgram, TextureFormat, VertexArray, World,
};
use glam::Vec3;
use integration_tests::{backend_name, context, BACKENDS};
use std::rc::Rc;

/// The small image; the supersampled one is `SUPERSAMPLE`× larger on each axis.
const W: u32 = 96;
const H: u32 = 54;
const SUPERSAMPLE: u32 = 8;

/// A large checkered floor (cells of 0.5 units, white and dark red) under one light,
/// seen from just above it toward the horizon, at `scale`× the small image's size.
fn floor_image(ctx: &GlContext, scale: u32) -> image::RgbaImage {
    let gl = ctx.gl();
    let shaders = framework::shader_dir();
    let program = Rc::new(ShaderProgram::load(gl, &shaders, "framework/gbuffer", "").unwrap());
    let pipeline = Pipeline::new(program, RenderState::default(), "");
    let mut world = World::new();
    let root = world.root();
    let plane = Rc::new(VertexArray::from_mesh(gl, &shapes::plane(200.0, 200.0, 1.0)).unwrap());
    let mut floor = Geometry::new(plane, "gbuffer", pipeline);
    floor
        .uniforms
        .set("Albedo", Vec3::new(0.85, 0.82, 0.75))
        .set("Albedo2", Vec3::new(0.45, 0.08, 0.06))
        .set("Specular", 0.0f32)
        .set("Emissive", 0.0f32)
        .set("Pattern", 1)
        .set("PatternScale", 2.0f32);
    world.add_geometry("floor", root, floor);
    let lamp = world.add_light(
        "lamp",
        root,
        Light {
            color: Vec3::ONE,
            intensity: 40.0,
            radius: 60.0,
        },
    );
    world
        .transform_mut(lamp)
        .set_translation(Vec3::new(0.0, 6.0, -6.0));
    let (w, h) = (W * scale, H * scale);
    let view = CameraView::look_at(
        Vec3::new(0.0, 0.8, 4.0),
        Vec3::new(0.0, 0.0, -6.0),
        Vec3::Y,
        1.0,
        w as f32 / h as f32,
        0.1,
        300.0,
    );
    let mut r = Renderer::new(ctx).unwrap();
    let mut deferred = DeferredRenderer::new(gl, &shaders).unwrap();
    let out = RenderTarget::with_textures(gl, "out", w, h, &[TextureFormat::Rgba8], None).unwrap();
    deferred
        .render_view(&mut r, &world, &view, (w, h), Destination::Target(&out))
        .unwrap();
    out.read_rgba8(0).unwrap()
}

/// Each `n`×`n` block of `big` averaged in linear light: what the small image's pixels
/// would show with `n`² samples each.
fn box_down(big: &image::RgbaImage, n: u32) -> Vec<[u8; 3]> {
    let (w, h) = (big.width() / n, big.height() / n);
    let mut out = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let mut sum = [0.0f32; 3];
            for dy in 0..n {
                for dx in 0..n {
                    let p = big.get_pixel(x * n + dx, y * n + dy);
                    for c in 0..3 {
                        sum[c] += srgb::decode8(p[c]);
                    }
                }
            }
            out.push(sum.map(|s| srgb::encode8(s / (n * n) as f32)));
        }
    }
    out
}

/// Mean absolute difference, in levels, over the rows `rows` of the small image.
fn mean_levels(small: &image::RgbaImage, reference: &[[u8; 3]], rows: std::ops::Range<u32>) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for y in rows {
        for x in 0..W {
            let p = small.get_pixel(x, y);
            let q = reference[(y * W + x) as usize];
            for c in 0..3 {
                sum += (p[c] as f64 - q[c] as f64).abs();
                n += 1;
            }
        }
    }
    sum / n as f64
}

#[test]
fn checker_floor_matches_a_supersampled_render_far_and_near() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let small = floor_image(&ctx, 1);
        let reference = box_down(&floor_image(&ctx, SUPERSAMPLE), SUPERSAMPLE);
        // The horizon is row 23; rows 24..33 are the floor toward it, where a cell
        // spans a pixel or less, rows 40..54 the floor near the camera, where a cell
        // spans several pixels.
        let (far, near) = (24..33, 40..H);
        let horizon = small.get_pixel(W / 2, 12);
        let floor_near = small.get_pixel(W / 2, H - 1);
        assert!(
            horizon != floor_near,
            "{}: the sky and the floor look the same: the scene did not render",
            backend_name(backend)
        );
        let (e_far, e_near) = (
            mean_levels(&small, &reference, far),
            mean_levels(&small, &reference, near),
        );
        eprintln!(
            "{}: mean difference from the 8x8-supersampled floor: {e_far:.2} levels toward the \
             horizon, {e_near:.2} near the camera",
            backend_name(backend)
        );
        assert!(
            e_far <= FAR_BOUND,
            "{}: far {e_far:.2} > {FAR_BOUND}",
            backend_name(backend)
        );
        assert!(
            e_near <= NEAR_BOUND,
            "{}: near {e_near:.2} > {NEAR_BOUND}",
            backend_name(backend)
        );
    }
}

/// Bounds in 8-bit levels, mean over the rows' pixels and channels. Measured on
/// llvmpipe: 8.4 toward the horizon and 1.3 near the camera; the point-sampled checker
/// this replaced, 43.4 and 8.9. What is left toward the horizon is the filter's
/// subject: the albedo is averaged, then lit and tone mapped, while the reference
/// averages the tone-mapped pixels.
const FAR_BOUND: f64 = 12.0;
const NEAR_BOUND: f64 = 2.5;
