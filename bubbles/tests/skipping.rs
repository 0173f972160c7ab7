//! "Skip what a scene doesn't need": the frame graph's counts for each case.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::{FaceSize, ReflectionSettings};
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use framework::render::SkipReason;
use glam::Vec3;
use integration_tests::{context, image_error, BACKENDS};

fn scene() -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height, s.render.cube_size) = (128, 72, 16);
    s.reflections = ReflectionSettings {
        faces: FaceSize::Fixed(16),
        ..Default::default()
    };
    s
}

fn next_frame(app: &mut BubblesApp) {
    app.set_time(app.time() + 1.0 / 60.0);
    app.render_image().unwrap();
}

#[test]
fn modes_without_reflections_capture_nothing() {
    let ctx = context(BACKENDS[0]);
    for mode in [RenderMode::Radial, RenderMode::Noise] {
        let mut s = scene();
        s.render.mode = mode;
        let n = s.bubbles.len();
        let mut app = BubblesApp::new(&ctx, s).unwrap();
        next_frame(&mut app);
        let plan = app.frame_report();
        println!(
            "skip {mode}: {} passes run, {} skipped, {} cube faces",
            plan.ran.len(),
            plan.skipped.len(),
            app.stats().cube_faces
        );
        assert_eq!(app.stats().cube_faces, 0);
        assert_eq!(
            plan.skipped_for(SkipReason::Unread),
            n,
            "every capture unread"
        );
    }
}

#[test]
fn off_screen_bubbles_are_not_captured() {
    let ctx = context(BACKENDS[0]);
    let mut s = scene();
    // Two bubbles behind the camera (which is at z = 6.8 looking toward −z).
    s.bubbles[0].center = Vec3::new(0.0, 1.8, 12.0);
    s.bubbles[1].center = Vec3::new(1.0, 1.5, 14.0);
    let n = s.bubbles.len() as u32;
    let mut app = BubblesApp::new(&ctx, s).unwrap();
    app.render_image().unwrap();
    next_frame(&mut app);
    let plan = app.frame_report();
    println!(
        "skip off-screen: {} cube faces for {} bubbles in view, {} captures unread",
        app.stats().cube_faces,
        app.bubbles_in_view(),
        plan.skipped_for(SkipReason::Unread)
    );
    assert_eq!(app.bubbles_in_view() as u32, n - 2);
    assert_eq!(app.stats().cube_faces, 6 * (n - 2));
    assert_eq!(plan.skipped_for(SkipReason::Unread), 2);
    assert!(!plan.ran("capture probe 0") && !plan.ran("capture probe 1"));
}

#[test]
fn a_static_scene_captures_once() {
    let ctx = context(BACKENDS[0]);
    let mut s = scene();
    s.animated = false;
    for b in &mut s.bubbles {
        b.drift = Vec3::ZERO;
    }
    s.render.reflect_bubbles = false;
    let n = s.bubbles.len() as u32;
    let mut app = BubblesApp::new(&ctx, s).unwrap();
    let first = app.render_image().unwrap();
    assert_eq!(app.stats().cube_faces, 6 * n);
    for _ in 0..3 {
        next_frame(&mut app);
        assert_eq!(
            app.stats().cube_faces,
            0,
            "nothing a bubble sees has changed"
        );
        assert_eq!(
            app.frame_report().skipped_for(SkipReason::UpToDate),
            n as usize
        );
    }
    println!(
        "skip static: {} cube faces on the first frame, 0 on the next three",
        6 * n
    );
    // The bubbles still wobble; their reflections stay valid, and the image stays close.
    let later = app.render_image().unwrap();
    assert!(image_error(&first, &later).flip_mean < 0.05);
}

#[test]
fn no_lights_composite_unlit_with_no_target_of_their_own() {
    let ctx = context(BACKENDS[0]);
    let mut s = scene();
    s.courtyard = false; // the courtyard brings the lamps
    s.lights.clear();
    let mut app = BubblesApp::new(&ctx, s).unwrap();
    app.render_image().unwrap();
    let plan = app.frame_report();
    println!(
        "skip no lights: composite run = {}, render targets allocated = {}",
        plan.ran("composite"),
        app.allocated_targets()
    );
    // The lights are shaded in the composite (no pass or target of their own): the main
    // view's G-buffer and HDR target, and the cube faces' G-buffer.
    assert!(plan.ran("composite") && !plan.ran("lights"));
    assert_eq!(app.allocated_targets(), 3);
}

#[test]
fn cube_face_sizes_allocate_no_hdr_target() {
    let ctx = context(BACKENDS[0]);
    let mut app = BubblesApp::new(&ctx, scene()).unwrap();
    app.render_image().unwrap();
    // Main view: G-buffer and HDR. Faces (16²): the G-buffer only (the composite writes
    // the face).
    println!(
        "skip face targets: {} render targets allocated",
        app.allocated_targets()
    );
    assert_eq!(app.allocated_targets(), 3);
}

#[test]
fn shared_maps_capture_fewer_faces() {
    let ctx = context(BACKENDS[0]);
    let mut s = scene();
    s.reflections.share_distance = 2.5;
    let n = s.bubbles.len();
    let mut app = BubblesApp::new(&ctx, s).unwrap();
    app.render_image().unwrap();
    next_frame(&mut app);
    let probes = app.probe_count();
    println!(
        "skip sharing within 2.5: {n} bubbles, {probes} cube maps, {} faces per frame",
        app.stats().cube_faces
    );
    assert!(probes < n && probes >= 1);
    assert_eq!(app.stats().cube_faces as usize, 6 * probes);
}
