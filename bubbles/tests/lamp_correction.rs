//! Lamp correction (`[reflections.corrections] lamps`): a map captured before a lamp
//! moved is corrected, where the bubble samples it, by the lamp's change since — its
//! surface (kept in lookup maps at capture) lit with the lamp of now minus the lamp of
//! then. Measured against a fresh capture with the lamp where it is now, with and
//! without the correction, on both backends; a fresh map is the map itself, bit for bit.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::{ReflectionSettings, Surface};
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use framework::scene::Light;
use framework::HeadlessContext;
use glam::Vec3;
use integration_tests::{context, stale_and_corrected, BACKENDS};

/// The largest bubble, still, in the still courtyard, its map captured once (`off`) or
/// every frame, shown as the reflection alone (figure 5's mode).
fn still(capture_once: bool, lamp_correction: bool) -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (192, 108);
    s.render.mode = RenderMode::Cubemap;
    s.animated = false;
    s.bubbles.truncate(1);
    s.bubbles[0].drift = Vec3::ZERO;
    let policy = if capture_once { "off" } else { "every-frame" };
    s.reflections = ReflectionSettings::preset(policy, 64).unwrap();
    // The report's mesh in both, so that captured once and every frame differ in
    // staleness alone (`off`'s own surface is the exact one).
    s.reflections.surface = Surface::Mesh;
    s.reflections.corrections.lamps = lamp_correction;
    s
}

/// A warm lamp of range 4, 1.2 above the floor (as high as the courtyard's lowest),
/// `offset` from the bubble (x, z).
fn place_lamp(app: &mut BubblesApp, lamp: framework::NodeId, offset: Vec3) {
    let world = app.world_mut();
    let centre = world.world_position(world.find("bubble 0").unwrap());
    let floor = world.world_position(world.find("floor").expect("the courtyard's floor"));
    let at = Vec3::new(centre.x + offset.x, floor.y + 1.2, centre.z + offset.z);
    world.transform_mut(lamp).set_translation(at);
}

/// The frame with the lamp at `now`, its map captured with the lamp at `captured_at`
/// (`None`: fresh, captured this frame).
fn frame(
    ctx: &HeadlessContext,
    captured_at: Option<Vec3>,
    correct: bool,
    now: Vec3,
) -> image::RgbaImage {
    frame_and_corrected(ctx, captured_at, correct, now).0
}

/// The same, with the number of bubbles the frame drew with the lamp correction.
fn frame_and_corrected(
    ctx: &HeadlessContext,
    captured_at: Option<Vec3>,
    correct: bool,
    now: Vec3,
) -> (image::RgbaImage, u32) {
    let mut app = BubblesApp::new(ctx, still(captured_at.is_some(), correct)).unwrap();
    app.set_time(3.0);
    let root = app.world_mut().root();
    let light = Light {
        color: Vec3::new(1.0, 0.75, 0.45),
        intensity: 8.0,
        radius: 4.0,
    };
    let lamp = app.world_mut().add_light("test lamp", root, light);
    if let Some(then) = captured_at {
        place_lamp(&mut app, lamp, then);
        app.render_image().unwrap();
    }
    place_lamp(&mut app, lamp, now);
    let image = app.render_image().unwrap();
    let faces = app.stats().cube_faces;
    match captured_at {
        Some(_) => assert_eq!(faces, 0, "a stale map stays stale"),
        None => assert!(faces >= 6, "a fresh map is captured: {faces} faces"),
    }
    (image, app.stats().lamp_corrected_bubbles)
}

/// Pixels where `a` and `b` differ by more than a level, and their mean difference
/// there (levels, over RGB): the error where the lamp's change shows, not diluted.
fn changed(a: &image::RgbaImage, b: &image::RgbaImage) -> (usize, f64) {
    let mut n = 0;
    let mut sum = 0.0;
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d: Vec<f64> = (0..3).map(|c| (p[c] as f64 - q[c] as f64).abs()).collect();
        if d.iter().any(|&d| d > 1.0) {
            n += 1;
            sum += d.iter().sum::<f64>() / 3.0;
        }
    }
    (n, if n > 0 { sum / n as f64 } else { 0.0 })
}

#[test]
fn a_stale_map_is_corrected_for_a_moved_lamp_and_a_fresh_one_is_not_touched() {
    // The lamp two units east of the bubble when captured, then two units north.
    let (then, now) = (Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -2.0));
    for backend in BACKENDS {
        let ctx = context(backend);
        let fresh = frame(&ctx, None, false, now);
        assert!(
            fresh == frame(&ctx, None, true, now),
            "{backend:?}: a map captured this frame is not corrected"
        );
        let stale = frame(&ctx, Some(then), false, now);
        let corrected = frame(&ctx, Some(then), true, now);
        let (before, after) =
            stale_and_corrected("lamp_correction", backend, &fresh, &stale, &corrected);
        let (moved_px, before_levels) = changed(&fresh, &stale);
        let (left_px, after_levels) = changed(&fresh, &corrected);
        println!(
            "lamp correction {backend:?}: the lamp moved from {then} to {now} (range 4); \
             against a fresh map, {moved_px} px differ stale by {before_levels:.2} levels on \
             average, {left_px} px corrected by {after_levels:.2}; FLIP mean {:.5} stale, \
             {:.5} corrected (p99 {:.3} → {:.3})",
            before.flip_mean, after.flip_mean, before.flip_p99, after.flip_p99
        );
        assert!(
            moved_px > 200,
            "{backend:?}: the lamp's move must show in the stale reflection: {moved_px} px"
        );
        assert!(
            after.flip_mean < 0.6 * before.flip_mean,
            "{backend:?}: the correction should take half the lamp's staleness away: \
             {before:?} → {after:?}"
        );
        assert!(
            (left_px as f64) * after_levels < 0.5 * (moved_px as f64) * before_levels,
            "{backend:?}: summed over the pixels the move changed, most of the difference \
             must go: {moved_px} px × {before_levels:.2} → {left_px} px × {after_levels:.2}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// A map that no lamp changed since its capture is drawn without the correction, which
/// would add nothing there (and costs its lookups and lamp loop at every pixel): the
/// image is the uncorrected program's, bit for bit; a lamp that moved since turns it on.
#[test]
fn a_map_no_lamp_changed_since_is_drawn_without_the_correction() {
    let (then, now) = (Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -2.0));
    for backend in BACKENDS {
        let ctx = context(backend);
        let (moved, corrected) = frame_and_corrected(&ctx, Some(then), true, now);
        assert_eq!(
            corrected, 1,
            "{backend:?}: the lamp moved since the capture"
        );
        let (still, corrected) = frame_and_corrected(&ctx, Some(now), true, now);
        assert_eq!(corrected, 0, "{backend:?}: no lamp moved since the capture");
        assert!(
            still == frame(&ctx, Some(now), false, now),
            "{backend:?}: drawn as without the correction"
        );
        let (fresh, corrected) = frame_and_corrected(&ctx, None, true, now);
        assert_eq!(corrected, 0, "{backend:?}: a map captured this frame");
        assert!(
            moved != still && still == fresh,
            "{backend:?}: a stale map of still lamps is the fresh one"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// A world without a light has nothing for the correction to correct: the app starts
/// without it (no lookup maps in its captures), and says so in the settings it keeps.
#[test]
fn a_world_without_lights_starts_without_the_correction() {
    let mut s = still(true, true);
    s.courtyard = false;
    s.lights.clear();
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, s.clone()).unwrap();
        assert!(
            !app.scene.reflections.corrections.lamps,
            "{backend:?}: no light, no lamp correction"
        );
        let image = app.render_image().unwrap();
        assert!(
            app.stats().cube_faces >= 6,
            "{backend:?}: its map is captured"
        );
        assert_eq!(app.stats().lamp_corrected_bubbles, 0, "{backend:?}");
        assert!(
            image.pixels().any(|p| p[0] != image.get_pixel(0, 0)[0]),
            "{backend:?}: the bubble shows its reflection"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
