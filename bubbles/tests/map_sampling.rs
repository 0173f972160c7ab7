//! The bubbles' maps sampled through their faces as 2D arrays (`sampling = "faces"`, the
//! adaptive preset's) against the same maps sampled as cube maps: the seamless filter the
//! shader does across a face's edge (`shaders/framework/common/cube_faces.glsl`) keeps
//! the image within a few levels of GL's. Without it every edge of a coarse mip level is
//! a seam: on these frames 1013 pixels differ by more than 2 levels, 108 by more than 8,
//! up to 27 (the shader's filter within a face, measured).

use bubbles::cli::scene;
use bubbles::reflections::settings::{MapSampling, ReflectionSettings};
use bubbles::render::app::BubblesApp;
use integration_tests::{context, differing_pixels, BACKENDS};

/// The default scene's adaptive frames at 320×180 (t = 4 s, after 11 frames of
/// history, so maps are stale and the corrections look them up), sampled `how`.
fn frames(ctx: &integration_tests::TestContext, how: MapSampling) -> Vec<image::RgbaImage> {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height, s.render.cube_size) = (320, 180, 128);
    s.reflections = ReflectionSettings {
        sampling: how,
        ..ReflectionSettings::preset("adaptive", 128).unwrap()
    };
    let mut app = BubblesApp::new(ctx, s).unwrap();
    let mut out = Vec::new();
    for k in 0..12 {
        app.set_time(4.0 + k as f64 / 60.0);
        let image = app.render_image().unwrap();
        assert_eq!(app.bubble_program().1.faces, how == MapSampling::Faces);
        if k >= 10 {
            out.push(image);
        }
    }
    out
}

#[test]
fn maps_sampled_through_their_faces_look_as_cube_maps_do() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let cube = frames(&ctx, MapSampling::Cube);
        let faces = frames(&ctx, MapSampling::Faces);
        for (k, (a, b)) in cube.iter().zip(&faces).enumerate() {
            let (over_2, worst) = differing_pixels(a, b, 2);
            let (over_8, _) = differing_pixels(a, b, 8);
            println!(
                "map sampling {backend:?} frame {k}: faces against cube, {over_2} of {} pixels \
                 differ by more than 2 levels, {over_8} by more than 8, at most {worst}",
                a.width() * a.height()
            );
            // Measured: 84 over 2 levels, 2 over 8, at most 11 (the level of detail is the
            // shader's rule here, llvmpipe's inside its cube path).
            assert!(
                over_8 <= 5,
                "{backend:?} frame {k}: {over_8} pixels over 8 levels"
            );
            assert!(
                over_2 <= 300,
                "{backend:?} frame {k}: {over_2} pixels over 2 levels"
            );
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
