//! Parallax correction (`[reflections.corrections] parallax`): a bubble that moved since
//! its map was captured looks the map up through the courtyard's box, and so shows
//! nearly what a fresh capture at its new place shows. Measured against that fresh
//! capture, with and without the correction, on both backends.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::{ReflectionSettings, Surface};
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use framework::HeadlessContext;
use glam::Vec3;
use integration_tests::{context, image_error, stale_and_corrected, BACKENDS};

/// One bubble drifting widely in the still courtyard, the map captured once (`off`)
/// or every frame, shown as the reflection alone (figure 5's mode).
fn drifting(capture_once: bool, parallax_correction: bool) -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (192, 108);
    s.render.mode = RenderMode::Cubemap;
    s.animated = false;
    s.bubbles.truncate(1);
    s.bubbles[0].drift = Vec3::new(1.2, 0.6, 1.2);
    let policy = if capture_once { "off" } else { "every-frame" };
    s.reflections = ReflectionSettings::preset(policy, 64).unwrap();
    // The report's mesh in both, so that captured once and every frame differ in
    // staleness alone (`off`'s own surface is the exact one).
    s.reflections.surface = Surface::Mesh;
    s.reflections.corrections.parallax = parallax_correction;
    s
}

/// The bubble's centre at `time`.
fn centre(app: &mut BubblesApp, time: f64) -> Vec3 {
    app.set_time(time);
    let world = app.world_ref();
    world.world_position(world.find("bubble 0").unwrap())
}

/// The frame at `time`, with the map captured at `captured_at` (`None`: fresh).
fn frame(
    ctx: &HeadlessContext,
    captured_at: Option<f64>,
    correct: bool,
    time: f64,
) -> image::RgbaImage {
    let mut app = BubblesApp::new(ctx, drifting(captured_at.is_some(), correct)).unwrap();
    if let Some(t0) = captured_at {
        app.set_time(t0);
        app.render_image().unwrap();
    }
    app.set_time(time);
    let image = app.render_image().unwrap();
    assert_eq!(
        app.stats().cube_faces,
        if captured_at.is_some() { 0 } else { 12 }
    );
    image
}

#[test]
fn a_moved_bubbles_stale_map_is_nearer_a_fresh_one_when_corrected() {
    for backend in BACKENDS {
        let ctx = context(backend);
        // Two times at which the bubble is far apart.
        let mut app = BubblesApp::new(&ctx, drifting(true, true)).unwrap();
        let t0 = 3.0;
        let c0 = centre(&mut app, t0);
        let (t1, moved) = (1..40)
            .map(|k| 3.0 + k as f64 * 0.1)
            .map(|t| (t, (centre(&mut app, t) - c0).length()))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        drop(app);
        assert!(moved > 0.5, "the bubble should move: {moved}");
        let fresh = frame(&ctx, None, false, t1);
        assert!(
            fresh == frame(&ctx, None, true, t1),
            "a fresh map is not corrected"
        );
        let stale = frame(&ctx, Some(t0), false, t1);
        let corrected = frame(&ctx, Some(t0), true, t1);
        let (before, after) = stale_and_corrected("parallax", backend, &fresh, &stale, &corrected);
        println!(
            "parallax {backend:?}: the bubble moved {moved:.2} units between t = {t0} and \
             {t1:.1}; against a fresh map, FLIP mean {:.4} stale, {:.4} corrected \
             (p99 {:.3} → {:.3})",
            before.flip_mean, after.flip_mean, before.flip_p99, after.flip_p99
        );
        assert!(
            after.flip_mean < 0.7 * before.flip_mean,
            "{backend:?}: the correction should bring the stale map nearer the fresh one: \
             {before:?} → {after:?}"
        );
        // A few frames of staleness, the adaptive policy's usual: small offsets, where a
        // lookup direction that is not unit length once picked wrong mip levels.
        let t_short = t0 + 16.0 / 60.0;
        let fresh = frame(&ctx, None, false, t_short);
        let stale = image_error(&fresh, &frame(&ctx, Some(t0), false, t_short));
        let corrected = image_error(&fresh, &frame(&ctx, Some(t0), true, t_short));
        println!(
            "parallax {backend:?}, 16 frames stale: FLIP mean {:.5} stale, {:.5} corrected",
            stale.flip_mean, corrected.flip_mean
        );
        assert!(
            corrected.flip_mean < stale.flip_mean,
            "{backend:?}: {stale:?} → {corrected:?}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
