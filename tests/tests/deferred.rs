//! The deferred pipeline on both backends: it matches a forward-shaded reference of the
//! same scene, matches its golden images, gives the same image on EGL and OSMesa, adds
//! the lights beyond one draw's by more draws, raises no GL error through a full frame
//! and leaks no GL object.

use courtyard::CourtyardScene;
use framework::render::{CaptureAt, ClearAction, CubeCapture, Destination, Draw, Views};
use framework::scene::Light;
use framework::{
    shapes, BackendChoice, CameraView, DeferredRenderer, Geometry, GlContext, Pipeline,
    RenderState, RenderTarget, Renderer, ShaderProgram, TextureFormat, Uniforms, VertexArray,
    World,
};
use glam::{Vec3, Vec4};
use integration_tests::{
    backend_name, check_golden, context, image_error, live_objects, repo_root, Tolerance, BACKENDS,
    SAME_RENDERER,
};
use std::rc::Rc;

const W: u32 = 192;
const H: u32 = 108;

/// Renders the demo scene at time `t` and returns the tone-mapped image.
fn demo_image(ctx: &GlContext, t: f64) -> image::RgbaImage {
    let gl = ctx.gl();
    let mut scene = CourtyardScene::new(gl, W as f32 / H as f32).unwrap();
    scene.environment.update(&mut scene.world, t);
    let mut r = Renderer::new(ctx).unwrap();
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir()).unwrap();
    let view = CameraView::from_camera(&scene.world, scene.camera).unwrap();
    let out = RenderTarget::with_textures(gl, "out", W, H, &[TextureFormat::Rgba8], None).unwrap();
    deferred
        .render_view(
            &mut r,
            &scene.world,
            &view,
            (W, H),
            Destination::Target(&out),
        )
        .unwrap();
    out.read_rgba8(0).unwrap()
}

#[test]
fn demo_scene_matches_golden_on_both_backends() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let image = demo_image(&ctx, 2.5);
        check_golden(
            "deferred_scene",
            backend_name(backend),
            &image,
            SAME_RENDERER,
        );
    }
}

#[test]
fn egl_and_osmesa_give_the_same_image() {
    let a = demo_image(&context(BackendChoice::Egl), 4.0);
    let b = demo_image(&context(BackendChoice::Osmesa), 4.0);
    let e = image_error(&a, &b);
    eprintln!("egl vs osmesa: {e:?}");
    assert!(e.flip_mean <= 0.001 && e.flip_p99 <= 0.01, "{e:?}");
}

#[test]
fn cube_cross_matches_golden_on_both_backends() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let scene = CourtyardScene::new(gl, 1.0).unwrap();
        let mut r = Renderer::new(&ctx).unwrap();
        let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir()).unwrap();
        let capture = CubeCapture::new(gl, 48, TextureFormat::Rgba16F).unwrap();
        capture
            .capture(
                &mut deferred,
                &mut r,
                &scene.world,
                CaptureAt {
                    centre: Vec3::new(0.0, 1.6, 0.0),
                    near: 0.05,
                    far: 100.0,
                    exclude: &[],
                },
            )
            .unwrap();
        let cross = capture.cross_image(&mut deferred, &mut r).unwrap();
        check_golden("cube_cross", backend_name(backend), &cross, SAME_RENDERER);
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// Into its own HDR target, which shares the G-buffer's depth, the composite draws the
/// sky and the surfaces apart, each where the depth test lets it; into a target of the
/// caller's without that depth, one program tells them apart per pixel. Both must give
/// the same image bit for bit, under the procedural sky and under a map: a pixel left
/// out or drawn twice by a wrong depth test would differ.
#[test]
fn the_sky_and_the_surfaces_drawn_apart_give_the_whole_composite_bit_for_bit() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let mut scene = CourtyardScene::new(gl, W as f32 / H as f32).unwrap();
        scene.environment.update(&mut scene.world, 2.5);
        let mut r = Renderer::new(&ctx).unwrap();
        let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir()).unwrap();
        let view = CameraView::from_camera(&scene.world, scene.camera).unwrap();
        // A map of the courtyard itself stands in for a panorama.
        let map = CubeCapture::new(gl, 16, TextureFormat::Rgba16F).unwrap();
        let at = CaptureAt {
            centre: Vec3::new(0.0, 1.6, 0.0),
            near: 0.05,
            far: 100.0,
            exclude: &[],
        };
        map.capture(&mut deferred, &mut r, &scene.world, at)
            .unwrap();
        for sky in ["procedural", "map"] {
            if sky == "map" {
                deferred.environment = Some(map.cube_map().clone());
            }
            let frame = deferred
                .render_scene(&mut r, &scene.world, &view, &[], None, (W, H))
                .unwrap();
            let apart = frame.hdr().read_rgba_f32(0).unwrap();
            let own = RenderTarget::with_textures(gl, "own", W, H, &[TextureFormat::Rgba16F], None)
                .unwrap();
            deferred
                .render_scene(&mut r, &scene.world, &view, &[], Some(&own), (W, H))
                .unwrap();
            let whole = own.read_rgba_f32(0).unwrap();
            let differ = apart
                .chunks(4)
                .zip(whole.chunks(4))
                .filter(|(a, b)| {
                    a.iter()
                        .zip(b.iter())
                        .any(|(x, y)| x.to_bits() != y.to_bits())
                })
                .count();
            eprintln!(
                "{backend:?}, {sky} sky: {differ} of {} pixels differ",
                W * H
            );
            assert_eq!(differ, 0, "{backend:?}, {sky} sky");
            // Both parts are in the picture: the courtyard's walls, and the sky above.
            let depth = read_depth(gl, frame.gbuffer());
            let background = depth.iter().filter(|&&d| d <= 0.0).count();
            assert!(
                background > 0 && background < depth.len(),
                "{backend:?}: {background} of {} pixels are the sky",
                depth.len()
            );
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// The depth buffer of `target`, bottom row first.
fn read_depth(gl: &framework::Gl, target: &RenderTarget) -> Vec<f32> {
    use glow::HasContext;
    let (w, h) = (target.width(), target.height());
    let mut depth = vec![0f32; (w * h) as usize];
    // SAFETY: f32 has no invalid bit patterns; the buffer holds w × h floats.
    let bytes =
        unsafe { std::slice::from_raw_parts_mut(depth.as_mut_ptr().cast::<u8>(), depth.len() * 4) };
    unsafe {
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(target.raw()));
        gl.read_pixels(
            0,
            0,
            w as i32,
            h as i32,
            glow::DEPTH_COMPONENT,
            glow::FLOAT,
            glow::PixelPackData::Slice(Some(bytes)),
        );
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
    }
    depth
}

/// A floor and a box, one point light, the sky: drawn deferred and forward.
#[test]
fn deferred_matches_a_forward_reference() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let shaders = framework::shader_dir();
        let gbuffer = Rc::new(ShaderProgram::load(gl, &shaders, "framework/gbuffer", "").unwrap());
        let t = repo_root().join("tests/shaders");
        let forward = Rc::new(
            ShaderProgram::from_files(
                gl,
                "forward",
                &repo_root().join("shaders/framework/gbuffer.vs"),
                &t.join("forward_reference.fs"),
                "",
            )
            .unwrap(),
        );
        let sky = ShaderProgram::from_files(
            gl,
            "sky",
            &repo_root()
                .join("shaders")
                .join(framework::resources::FULLSCREEN_VS),
            &t.join("sky_reference.fs"),
            "",
        )
        .unwrap();
        let sky = Pipeline::new(Rc::new(sky), RenderState::fullscreen(), "");
        let gbuffer_pipeline = Pipeline::new(gbuffer.clone(), RenderState::default(), "");
        let forward_pipeline = Pipeline::new(forward.clone(), RenderState::default(), "");

        let (world, lamp, light) = reference_world(gl, &gbuffer_pipeline, &forward_pipeline);
        let view = reference_view();

        let mut r = Renderer::new(&ctx).unwrap();
        let mut deferred = DeferredRenderer::new(gl, &shaders).unwrap();
        let frame = deferred
            .render_scene(&mut r, &world, &view, &[], None, (W, H))
            .unwrap();
        let out =
            RenderTarget::with_textures(gl, "out", W, H, &[TextureFormat::Rgba8], None).unwrap();
        r.begin_pass(&out, ClearAction::LOAD);
        deferred
            .tonemap(&mut r, frame.hdr().color_texture(0).unwrap())
            .unwrap();
        r.end_pass();
        let deferred_image = out.read_rgba8(0).unwrap();

        let hdr = RenderTarget::with_textures(
            gl,
            "forward hdr",
            W,
            H,
            &[TextureFormat::Rgba16F],
            Some(TextureFormat::Depth24),
        )
        .unwrap();
        r.begin_pass(&hdr, ClearAction::color_and_depth(Vec4::ZERO));
        let mut u = Uniforms::new();
        deferred.sky_uniforms(&mut u);
        r.apply_pipeline(&sky);
        r.apply_uniforms(&u);
        r.draw(Draw::vertices(3, Views::One(&view))).unwrap();
        deferred.sky_uniforms(&mut u);
        u.set("AmbientScale", deferred.ambient)
            .set("LightPosition", world.world_position(lamp))
            .set("LightColor", light.color * light.intensity)
            .set("LightRadius", light.radius);
        for (name, value) in u.iter() {
            forward.set_uniform(name, value.clone());
        }
        r.draw_scene_pass(&world, Views::One(&view), "forward", &[])
            .unwrap();
        r.end_pass();
        r.begin_pass(&out, ClearAction::LOAD);
        deferred
            .tonemap(&mut r, hdr.color_texture(0).unwrap())
            .unwrap();
        r.end_pass();
        let forward_image = out.read_rgba8(0).unwrap();
        let e = image_error(&forward_image, &deferred_image);
        eprintln!("{backend:?} deferred vs forward: {e:?}");
        deferred_image
            .save(integration_tests::output_dir().join("deferred_vs_forward_deferred.png"))
            .unwrap();
        forward_image
            .save(integration_tests::output_dir().join("deferred_vs_forward_forward.png"))
            .unwrap();
        // The G-buffer stores albedo in 8 bits, so the two differ by rounding only: at
        // most 2 levels in any channel (FLIP sees such ±1 steps in smooth gradients).
        let gate = Tolerance {
            mean: 0.02,
            p99: 0.06,
            max_levels: 2,
            over_4_levels: 0,
        };
        assert!(
            e.flip_mean <= gate.mean && e.flip_p99 <= gate.p99 && e.max_diff <= 2,
            "{backend:?}: {e:?}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn a_full_frame_raises_no_gl_error_and_leaks_nothing() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let before = live_objects(&ctx);
        {
            let gl = ctx.gl();
            let mut scene = CourtyardScene::new(gl, 1.5).unwrap();
            let mut r = Renderer::new(&ctx).unwrap();
            let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir()).unwrap();
            let capture = CubeCapture::new(gl, 32, TextureFormat::Rgba16F).unwrap();
            let out = RenderTarget::with_textures(gl, "out", 96, 64, &[TextureFormat::Rgba8], None)
                .unwrap();
            for frame in 0..3 {
                scene
                    .environment
                    .update(&mut scene.world, frame as f64 / 60.0);
                capture
                    .capture(
                        &mut deferred,
                        &mut r,
                        &scene.world,
                        CaptureAt {
                            centre: Vec3::new(0.0, 1.5, 0.0),
                            near: 0.05,
                            far: 60.0,
                            exclude: &[],
                        },
                    )
                    .unwrap();
                let view = CameraView::from_camera(&scene.world, scene.camera).unwrap();
                let f = deferred
                    .render_scene(&mut r, &scene.world, &view, &[], None, (96, 64))
                    .unwrap();
                r.begin_pass(&out, ClearAction::LOAD);
                deferred
                    .tonemap(&mut r, f.hdr().color_texture(0).unwrap())
                    .unwrap();
                r.end_pass();
                out.read_rgba8(0).unwrap();
            }
            assert!(deferred.stats().lights_drawn > 0);
            let during = live_objects(&ctx);
            // Every kind but shaders (deleted once linked) was made.
            assert!(
                during.textures > before.textures
                    && during.framebuffers > before.framebuffers
                    && during.buffers > before.buffers
                    && during.programs > before.programs
                    && during.vertex_arrays > before.vertex_arrays,
                "{backend:?}: objects were made: {during:?}"
            );
        }
        assert_eq!(
            ctx.gl_error_count(),
            0,
            "{backend:?}: GL errors in a full frame"
        );
        let after = live_objects(&ctx);
        assert_eq!(after, before, "{backend:?}: GL objects left after drop");
    }
}

/// The comparison's world: a floor, a box and a sphere drawn by both pipelines, and one
/// lamp (its node and light).
/// The camera both reference-world tests look through.
fn reference_view() -> CameraView {
    CameraView::look_at(
        Vec3::new(0.5, 2.0, 4.5),
        Vec3::new(0.0, 0.4, 0.0),
        Vec3::Y,
        1.0,
        W as f32 / H as f32,
        0.1,
        50.0,
    )
}

fn reference_world(
    gl: &framework::Gl,
    gbuffer_pipeline: &Rc<Pipeline>,
    forward_pipeline: &Rc<Pipeline>,
) -> (World, framework::NodeId, Light) {
    let mut world = World::new();
    let root = world.root();
    let objects = [
        (
            shapes::plane(12.0, 12.0, 1.0),
            Vec3::ZERO,
            Vec3::new(0.7, 0.7, 0.65),
            0.3,
        ),
        (
            shapes::cuboid(Vec3::ONE),
            Vec3::new(0.3, 0.5, -0.5),
            Vec3::new(0.8, 0.2, 0.15),
            0.8,
        ),
        (
            shapes::sphere(0.6, 32, 16),
            Vec3::new(-1.2, 0.6, 0.4),
            Vec3::new(0.2, 0.5, 0.9),
            0.8,
        ),
    ];
    for (i, (mesh, at, albedo, spec)) in objects.into_iter().enumerate() {
        let va = Rc::new(VertexArray::from_mesh(gl, &mesh).unwrap());
        let mut g = Geometry::new(va, "gbuffer", gbuffer_pipeline.clone())
            .with_pipeline("forward", forward_pipeline.clone());
        g.uniforms
            .set("Albedo", albedo)
            .set("Albedo2", albedo)
            .set("Specular", spec)
            .set("Emissive", 0.0f32)
            .set("Pattern", 0)
            .set("PatternScale", 1.0f32);
        let id = world.add_geometry(&format!("object {i}"), root, g);
        world.transform_mut(id).set_translation(at);
    }
    let light = Light {
        color: Vec3::new(1.0, 0.9, 0.7),
        intensity: 12.0,
        radius: 9.0,
    };
    let lamp = world.add_light("lamp", root, light);
    world
        .transform_mut(lamp)
        .set_translation(Vec3::new(1.0, 2.5, 1.5));
    (world, lamp, light)
}

/// The reference world with its lamp split into `n` lamps in the same place, each with
/// an `n`th of its intensity: the same light, summed by the composite's draws.
fn split_lamp_world(gl: &framework::Gl, n: usize) -> World {
    let shaders = framework::shader_dir();
    let gbuffer = Rc::new(ShaderProgram::load(gl, &shaders, "framework/gbuffer", "").unwrap());
    let pipeline = Pipeline::new(gbuffer, RenderState::default(), "");
    let (mut world, lamp, light) = reference_world(gl, &pipeline, &pipeline);
    let at = world.world_position(lamp);
    world.light_mut(lamp).expect("the lamp").intensity = light.intensity / n as f32;
    for i in 1..n {
        let extra = world.add_light(
            &format!("lamp {i}"),
            world.root(),
            Light {
                intensity: light.intensity / n as f32,
                ..light
            },
        );
        world.transform_mut(extra).set_translation(at);
    }
    world
}

#[test]
fn lights_beyond_one_draw_are_added_by_more_draws_in_a_view_and_in_a_layered_capture() {
    // More lights than one draw shades reach every pixel: the composite takes the first
    // MAX_LIGHTS and further draws add the rest, in one view and in a cube capture's
    // layered draw alike. The split lamp must light as the whole one does, up to the
    // half-float rounding of the HDR target the extra draws add into.
    let many = framework::render::MAX_LIGHTS + 5;
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let shaders = framework::shader_dir();
        let mut r = Renderer::new(&ctx).unwrap();
        let mut deferred = DeferredRenderer::new(gl, &shaders).unwrap();
        let view = reference_view();
        let (mut images, mut draws) = (Vec::new(), Vec::new());
        for n in [1, many] {
            let world = split_lamp_world(gl, n);
            deferred.reset_stats();
            r.reset_stats();
            let frame = deferred
                .render_scene(&mut r, &world, &view, &[], None, (W, H))
                .unwrap();
            assert_eq!(deferred.stats().lights_drawn, n as u32, "{backend:?}");
            draws.push(r.stats().draw_calls);
            let hdr = frame.hdr().read_rgba_f32(0).unwrap();
            let size = 32;
            let capture_depth = deferred
                .frame(size, size)
                .unwrap()
                .gbuffer()
                .depth()
                .unwrap()
                .clone();
            let capture =
                CubeCapture::mipmapped_with_depth(gl, size, TextureFormat::Rgba16F, capture_depth)
                    .unwrap();
            capture
                .capture_faces(
                    &mut deferred,
                    &mut r,
                    &world,
                    (Vec3::new(0.0, 1.0, 1.0), 0.05, 40.0),
                    &[],
                    &framework::CubeFace::ALL,
                    framework::render::CaptureMode::Layered,
                    &mut |_, _| {},
                )
                .unwrap();
            let faces: Vec<Vec<f32>> = framework::CubeFace::ALL
                .iter()
                .map(|&f| capture.face_target(f).read_rgba_f32(0).unwrap())
                .collect();
            images.push((hdr, faces));
        }
        let worst = |a: &[f32], b: &[f32]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs() / x.abs().max(y.abs()).max(1e-3))
                .fold(0.0f32, f32::max)
        };
        let (one, split) = (&images[0], &images[1]);
        let view_error = worst(&one.0, &split.0);
        let face_error = (0..6)
            .map(|f| worst(&one.1[f], &split.1[f]))
            .fold(0.0f32, f32::max);
        println!(
            "{backend:?}: one lamp against {many} lamps of 1/{many} of it: worst relative \
             difference {view_error:.5} in the view, {face_error:.5} in the capture's faces"
        );
        // A half float keeps 11 bits: two roundings of the sum, each within 2^-11.
        assert!(view_error <= 2e-3 && face_error <= 2e-3, "{backend:?}");
        // The extra lights came by draws of their own (the composite's draws and the
        // G-buffer's are the same in both worlds).
        assert!(draws[1] > draws[0], "{backend:?}: draws {draws:?}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
