//! The bubbles rendered on llvmpipe, on both backends: golden images of the six render
//! modes (the report's figures 3–7 and the physical film), EGL against OSMesa, the within-bubble ordering
//! defect of the report and its fix, and which passes each mode runs.

use bubbles::cli::scene::{self, Scene};
use bubbles::render::app::{BubblesApp, Sidedness};
use bubbles::render::mode::RenderMode;
use glam::Vec3;
use integration_tests::{
    backend_name, check_golden, context, image_error, output_dir, BACKENDS, SAME_RENDERER,
};

fn small_scene() -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height, s.render.cube_size) = (192, 108, 32);
    s
}

#[test]
fn six_modes_match_their_golden_images_on_both_backends() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, small_scene()).unwrap();
        let mut images = Vec::new();
        for mode in RenderMode::ALL {
            app.set_mode(mode).unwrap();
            let image = app.render_image().unwrap();
            check_golden(
                &format!("bubbles_{}", mode.name()),
                backend_name(backend),
                &image,
                SAME_RENDERER,
            );
            images.push(image);
        }
        // The six figures are clearly different from each other.
        for i in 0..images.len() {
            for j in i + 1..images.len() {
                let e = image_error(&images[i], &images[j]);
                assert!(
                    e.flip_mean > 0.01,
                    "{:?} and {:?} look alike: {e:?}",
                    RenderMode::ALL[i],
                    RenderMode::ALL[j]
                );
            }
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn egl_and_osmesa_render_the_same_bubbles() {
    let mut images = Vec::new();
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, small_scene()).unwrap();
        images.push(app.simulate(3, 2.0).unwrap());
    }
    let e = image_error(&images[0], &images[1]);
    eprintln!("egl vs osmesa: {e:?}");
    assert!(e.max_diff <= 1 && e.flip_mean < 0.001, "{e:?}");
}

/// A lone bubble seen from below: its sphere mesh runs from the south pole up, so drawn
/// in one pass the far (upper) half comes last and covers the near half — the report's
/// section 4 defect. Seen from above the mesh order happens to be right, so there one
/// pass and two agree: the difference is draw order alone, which two passes fix.
#[test]
fn two_passes_fix_the_far_side_drawn_over_the_near_side() {
    let ctx = context(BACKENDS[0]);
    let mut s = small_scene();
    s.courtyard = false;
    // Noise colour differs between the two halves, so drawing the far half last shows.
    s.render.mode = RenderMode::Noise;
    s.bubbles.truncate(1);
    s.bubbles[0].center = Vec3::ZERO;
    s.bubbles[0].drift = Vec3::ZERO;
    s.bubbles[0].wobble_amplitude = 0.0; // a round sphere: front and back split by rings
    let mut app = BubblesApp::new(&ctx, s).unwrap();
    let mut shot = |eye: Vec3, sidedness: Sidedness| {
        app.set_camera(eye.as_dvec3(), glam::DVec3::ZERO);
        app.set_sidedness(sidedness);
        app.render_image().unwrap()
    };
    let below = Vec3::new(0.0, -3.0, 0.0);
    let above = Vec3::new(0.0, 3.0, 0.0);
    let below_one = shot(below, Sidedness::SinglePass);
    let below_two = shot(below, Sidedness::TwoPass);
    let above_one = shot(above, Sidedness::SinglePass);
    let above_two = shot(above, Sidedness::TwoPass);
    below_one
        .save(output_dir().join("ordering_below_single_pass.png"))
        .unwrap();
    below_two
        .save(output_dir().join("ordering_below_two_pass.png"))
        .unwrap();
    let defect = image_error(&below_two, &below_one);
    let same = image_error(&above_two, &above_one);
    eprintln!("from below, one pass vs two: {defect:?}; from above: {same:?}");
    assert!(
        defect.flip_mean > 0.02 && defect.max_diff > 20,
        "the defect shows: {defect:?}"
    );
    assert!(
        same.max_diff <= 1,
        "with the right mesh order one pass equals two: {same:?}"
    );
}

#[test]
fn reflections_are_captured_only_when_a_mode_samples_them() {
    let ctx = context(BACKENDS[0]);
    let scene = small_scene();
    let n = scene.bubbles.len() as u32;
    let mut app = BubblesApp::new(&ctx, scene).unwrap();
    app.set_mode(RenderMode::Radial).unwrap();
    app.render_image().unwrap();
    assert_eq!(app.stats().cube_faces, 0, "radial samples no reflection");
    app.set_mode(RenderMode::Noise).unwrap();
    app.render_image().unwrap();
    assert_eq!(app.stats().cube_faces, 0, "noise samples no reflection");
    app.set_mode(RenderMode::Final).unwrap();
    app.render_image().unwrap();
    assert_eq!(
        app.stats().cube_faces,
        2 * 6 * n,
        "first capture: a bootstrap round, then one with the bubbles"
    );
    app.render_image().unwrap();
    assert_eq!(
        app.stats().cube_faces,
        0,
        "the same time again: every face is up to date"
    );
    app.set_time(app.time() + 1.0 / 60.0);
    app.render_image().unwrap();
    assert_eq!(
        app.stats().cube_faces,
        6 * n,
        "then six faces per bubble per frame (the report's scheme)"
    );
    assert!(
        app.stats().bubble_draws >= 2 * n * n,
        "bubbles in each other's reflections and the view, two draws each"
    );
}

#[test]
fn layered_capture_renders_the_same_frames_as_six_passes() {
    use bubbles::reflections::settings::{FaceSize, ReflectionSettings, Schedule};
    use framework::render::CaptureMode;
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut results = Vec::new();
        for capture in CaptureMode::ALL {
            let mut s = small_scene();
            // A face budget, so frames capture whole maps, single faces and partial
            // sets; other bubbles drawn into each reflection (the layered forward pass).
            s.reflections = ReflectionSettings {
                schedule: Schedule::Fixed {
                    interval: 1,
                    budget_faces: 7,
                },
                faces: FaceSize::Fixed(32),
                capture,
                ..Default::default()
            };
            s.render.reflect_bubbles = true;
            let mut app = BubblesApp::new(&ctx, s).unwrap();
            assert_eq!(app.capture_mode(), capture);
            let (mut faces, mut draws) = (0, 0);
            let mut frames = Vec::new();
            for k in 0..4 {
                app.set_time(3.0 + k as f64 / 60.0);
                frames.push(app.render_image().unwrap());
                faces += app.stats().cube_faces;
                draws += app.stats().draw_calls;
            }
            results.push((frames, app.cube_pixels().unwrap(), faces, draws));
        }
        let (six, layered) = (&results[0], &results[1]);
        for (k, (a, b)) in six.0.iter().zip(&layered.0).enumerate() {
            assert!(
                a == b,
                "{backend:?} frame {k}: layered differs from six passes"
            );
        }
        assert!(six.1 == layered.1, "{backend:?}: cube maps differ");
        assert_eq!(six.2, layered.2, "the same faces captured");
        println!(
            "layered bubbles {backend:?}: 4 frames and {} cube faces bit-identical; draw calls {} \
             (six passes) vs {} (layered)",
            six.2, six.3, layered.3
        );
        assert!(layered.3 < six.3);
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn the_bubbles_draw_with_a_program_specialised_for_their_settings() {
    use bubbles::render::app::DrawnSurface;
    let ctx = context(BACKENDS[0]);
    for (preset, surface) in [
        ("every-frame", DrawnSurface::Mesh),
        ("off", DrawnSurface::Exact),
        ("adaptive", DrawnSurface::Exact),
    ] {
        let mut scene = small_scene();
        scene.reflections =
            bubbles::reflections::settings::ReflectionSettings::preset(preset, 32).unwrap();
        let mut app = BubblesApp::new(&ctx, scene).unwrap();
        for mode in RenderMode::ALL {
            app.set_mode(mode).unwrap();
            app.render_image().unwrap();
            let (program, variant) = app.bubble_program();
            assert_eq!((variant.mode, variant.surface), (mode, surface), "{preset}");
            // Its choices are constants: no uniform says them, so no pixel pays for a
            // path they rule out.
            for uniform in ["Mode", "ExactSurface", "ParallaxCorrection"] {
                assert!(!program.has_uniform(uniform), "{preset} {mode}: {uniform}");
            }
            // The physical film's glints are compiled into the physical variant alone.
            assert_eq!(
                program.has_uniform("GlintCount"),
                mode == RenderMode::Physical,
                "{preset} {mode}"
            );
        }
    }
}

/// What the window's panel changes in place — the exposure, a bubble's film and wobble
/// depth — draws what an app built with those settings draws; anything
/// else is refused in place (the panel then builds the app again). In the physical
/// mode, where the film and the shape's waves show.
#[test]
fn settings_taken_in_place_draw_what_a_fresh_app_draws() {
    let ctx = context(BACKENDS[0]);
    let mut start = small_scene();
    start.render.mode = RenderMode::Physical;
    let mut changed = start.clone();
    changed.render.exposure = 1.8;
    changed.bubbles[0].film.top_nm = 420.0;
    changed.bubbles[1].wobble_amplitude = 0.12;
    let mut live = BubblesApp::new(&ctx, start).unwrap();
    let before = live.render_image().unwrap();
    assert!(live.apply_live(&changed).unwrap(), "taken in place");
    // A frame's faces show the other bubbles with their maps of the frame before, which
    // show theirs of the one before that: the third frame has that history on both.
    live.render_image().unwrap();
    let after = live.render_image().unwrap();
    let mut fresh_app = BubblesApp::new(&ctx, changed.clone()).unwrap();
    fresh_app.render_image().unwrap();
    fresh_app.render_image().unwrap();
    let fresh = fresh_app.render_image().unwrap();
    assert!(
        image_error(&before, &after).flip_mean > 0.01,
        "the frame changed"
    );
    // Within a few levels, not bit for bit (measured: 3 levels at most, ꟻLIP mean
    // 3e-4; the exposure alone is exact). Both apps keep the maps of their first frame
    // (the time does not move), so it is not the reflections; what the last levels
    // come from is not traced.
    let e = image_error(&fresh, &after);
    assert!(
        e.max_diff <= 4 && e.flip_mean < 1e-3,
        "in place against fresh: {e:?}"
    );
    let mut moved = changed.clone();
    moved.bubbles[0].radius *= 1.5;
    assert!(
        !live.apply_live(&moved).unwrap(),
        "a new radius builds the app again"
    );
    assert_eq!(live.scene, changed);
}
