//! Single-pass layered cube capture against six passes, on both backends: every face
//! bit-identical (the same matrices, pixel rectangles and shading reach every face), also
//! when only some faces are captured and the rest must be left alone; fewer draw calls.

use courtyard::Courtyard;
use framework::render::{CaptureMode, CubeCapture, Views};
use framework::{CubeFace, DeferredRenderer, Renderer, TextureFormat, World};
use glam::Vec3;
use integration_tests::{context, BACKENDS};

const SIZE: u32 = 48;

/// Every face of `capture`, RGBA f32.
fn faces(capture: &CubeCapture) -> Vec<Vec<f32>> {
    CubeFace::ALL
        .iter()
        .map(|&f| capture.face_target(f).read_rgba_f32(0).unwrap())
        .collect()
}

#[test]
fn layered_capture_gives_the_six_pass_image() {
    for backend in BACKENDS {
        let ctx = context(backend);
        assert!(
            ctx.caps().viewport_layer_array,
            "{backend:?}: llvmpipe offers GL_ARB_shader_viewport_layer_array"
        );
        let gl = ctx.gl();
        let shaders = framework::shader_dir();
        let mut world = World::new();
        let root = world.root();
        let mut env = Courtyard::build(gl, &mut world, root, &shaders).unwrap();
        env.update(&mut world, 1.3);
        let mut r = Renderer::new(&ctx).unwrap();
        let mut deferred = DeferredRenderer::new(gl, &shaders).unwrap();
        let depth = deferred
            .frame(SIZE, SIZE)
            .unwrap()
            .gbuffer()
            .depth()
            .unwrap()
            .clone();
        // Mipmapped, as the bubbles' maps are: the mip rebuild after each capture must
        // not detach the layered target from the texture.
        let six =
            CubeCapture::mipmapped_with_depth(gl, SIZE, TextureFormat::Rgba16F, depth.clone())
                .unwrap();
        let layered =
            CubeCapture::mipmapped_with_depth(gl, SIZE, TextureFormat::Rgba16F, depth).unwrap();

        // Captures `faces` from `eye` into `capture`; returns (the draw counts, `after` calls
        // with the number of views each saw).
        let mut capture_with = |capture: &CubeCapture, mode, eye: Vec3, faces: &[CubeFace]| {
            r.reset_stats();
            deferred.reset_stats();
            let mut after = Vec::new();
            capture
                .capture_faces(
                    &mut deferred,
                    &mut r,
                    &world,
                    (eye, 0.05, 60.0),
                    &[],
                    faces,
                    mode,
                    &mut |_, views: Views| after.push(views.len()),
                )
                .unwrap();
            assert!(
                deferred.stats().lights_drawn > 0,
                "{backend:?}: the courtyard's lights reach the capture"
            );
            (r.stats(), after)
        };

        let eye = Vec3::new(0.3, 1.6, 0.4);
        let (six_stats, six_after) =
            capture_with(&six, CaptureMode::SixPasses, eye, &CubeFace::ALL);
        let (layered_stats, layered_after) =
            capture_with(&layered, CaptureMode::Layered, eye, &CubeFace::ALL);
        let (six_calls, layered_calls) = (six_stats.draw_calls, layered_stats.draw_calls);
        assert_eq!(six_after, vec![1; 6]);
        assert_eq!(layered_after, vec![6], "one forward pass for all six faces");
        let (a, b) = (faces(&six), faces(&layered));
        for (i, face) in CubeFace::ALL.iter().enumerate() {
            let mean = a[i].iter().sum::<f32>() / a[i].len() as f32;
            let spread = a[i].iter().map(|v| (v - mean).abs()).sum::<f32>() / a[i].len() as f32;
            assert!(
                spread > 0.01,
                "{backend:?} face {}: not a flat image",
                face.label()
            );
            assert!(
                a[i] == b[i],
                "{backend:?} face {}: layered differs from six passes",
                face.label()
            );
        }
        assert!(a[0] != a[1], "{backend:?}: faces show different directions");
        println!(
            "layered capture {backend:?}: all six faces bit-identical; draw calls {six_calls} \
             (six passes) vs {layered_calls} (layered)"
        );
        assert!(
            layered_calls * 2 < six_calls,
            "{layered_calls} vs {six_calls}"
        );
        // The work counted per view (what the adaptive schedule's cost model reads)
        // is the same in both modes: one layered draw seen by k faces counts k.
        assert_eq!(
            six_stats.view_draws, layered_stats.view_draws,
            "{backend:?}: views drawn"
        );
        assert!(six_stats.view_draws >= six_calls, "{six_stats:?}");

        // Three faces from elsewhere: those change identically, the other three keep
        // the first capture (a layered clear must not wipe them).
        let some = [CubeFace::NegY, CubeFace::PosZ, CubeFace::NegZ];
        let moved = Vec3::new(-1.2, 0.9, 1.1);
        capture_with(&six, CaptureMode::SixPasses, moved, &some);
        capture_with(&layered, CaptureMode::Layered, moved, &some);
        let (c, d) = (faces(&six), faces(&layered));
        for (i, face) in CubeFace::ALL.iter().enumerate() {
            assert!(
                c[i] == d[i],
                "{backend:?} face {} after a partial capture",
                face.label()
            );
            let recaptured = some.contains(face);
            assert_eq!(
                c[i] != a[i],
                recaptured,
                "{backend:?} face {}",
                face.label()
            );
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn only_layered_targets_have_layers() {
    let ctx = context(BACKENDS[0]);
    let plain = framework::RenderTarget::with_textures(
        ctx.gl(),
        "plain",
        8,
        8,
        &[TextureFormat::Rgba8],
        None,
    )
    .unwrap();
    let err = plain.layer(0).err().expect("not layered").to_string();
    assert!(
        err.contains("plain") && err.contains("not layered"),
        "{err}"
    );
    let layered = framework::RenderTarget::with_arrays(
        ctx.gl(),
        "layered",
        (8, 8, 6),
        &[TextureFormat::Rgba8],
        Some(TextureFormat::Depth32F),
    )
    .unwrap();
    let one = layered.layer(5).unwrap();
    assert_eq!((one.width(), one.height()), (8, 8));
    assert_eq!(ctx.gl_error_count(), 0);
}
