//! GPU resources over the app's life: frames that create, resize and drop probes leave
//! no GL object behind, and the memory budget holds probes back instead of allocating
//! past it. Both backends.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::{FaceSize, ReflectionSettings};
use bubbles::render::app::BubblesApp;
use bubbles::render::memory::MemoryEstimate;
use glam::DVec3;
use integration_tests::{context, live_objects, BACKENDS};

/// The default scene, small, every map captured every frame with its face size from
/// the bubble's size on screen: moving the camera grows and shrinks the cube maps.
fn adaptive_scene() -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (160, 90);
    s.reflections = ReflectionSettings {
        faces: FaceSize::ByScreen { max: 128 },
        ..ReflectionSettings::preset("every-frame", 128).unwrap()
    };
    s
}

/// Renders from far, from close to the first bubble (its probe grows) and far again
/// after a resize (it shrinks); returns the probe sizes seen.
fn fly_through(app: &mut BubblesApp) -> Vec<Vec<u32>> {
    // The first bubble's rest centre (it drifts by a few tenths).
    let c = adaptive_scene().bubbles[0].center.as_dvec3();
    let mut sizes = Vec::new();
    for (eye, size) in [
        (c + DVec3::new(0.0, 0.0, 30.0), (160, 90)),
        (c + DVec3::new(0.0, 0.0, 1.6), (160, 90)),
        (c + DVec3::new(0.0, 0.0, 1.6), (320, 180)),
        (c + DVec3::new(0.0, 0.0, 60.0), (96, 54)),
    ] {
        app.resize(size.0, size.1);
        app.set_camera(eye, c);
        // Time moves on, so the moving courtyard makes captures due (a still scene
        // captures nothing new, and probes only change size when they capture).
        for _ in 0..3 {
            app.set_time(app.time() + 1.0 / 60.0);
            app.render_image().unwrap();
        }
        sizes.push(app.probe_sizes());
    }
    sizes
}

#[test]
fn app_frames_that_create_resize_and_drop_probes_leak_no_gl_object() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let before = live_objects(&ctx);
        let (sizes, during) = {
            let mut app = BubblesApp::new(&ctx, adaptive_scene()).unwrap();
            let sizes = fly_through(&mut app);
            (sizes, live_objects(&ctx))
        };
        let after = live_objects(&ctx);
        println!("resources {backend:?}: probe sizes {sizes:?}; live objects before {before:?}, with the app {during:?}, after {after:?}");
        assert!(
            sizes[1][0] > sizes[0][0] && sizes[3][0] < sizes[2][0],
            "the first probe grew close up and shrank far away: {sizes:?}"
        );
        assert!(during.textures > before.textures && during.vertex_arrays > before.vertex_arrays);
        assert_eq!(
            after, before,
            "{backend:?}: GL objects left after the app was dropped"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn the_memory_budget_holds_probes_back_instead_of_allocating_past_it() {
    let ctx = context(BACKENDS[0]);
    let mut s = adaptive_scene();
    let layered = s.reflections.capture == framework::render::CaptureMode::Layered;
    let first = MemoryEstimate::first_frame(&s, s.bubbles.len(), layered).total();
    // Room for the first frame and a little more, not for 128² maps.
    s.render.memory_budget = first + (256 << 10);
    let mut app = BubblesApp::new(&ctx, s).unwrap();
    let sizes = fly_through(&mut app);
    let largest = sizes.iter().flatten().max().copied().unwrap();
    println!(
        "resources: budget {} KiB over the first frame's {} KiB: largest probe {largest}²",
        (first + (256 << 10)) >> 10,
        first >> 10
    );
    assert!(largest <= 32, "a probe grew past the budget: {sizes:?}");

    // A budget below the first frame is refused before anything is made.
    let mut s = adaptive_scene();
    s.render.memory_budget = first - 1;
    let e = BubblesApp::new(&ctx, s).err().expect("refused").to_string();
    assert!(
        e.contains("memory budget") && e.contains("--memory-budget"),
        "{e}"
    );
}
