//! The adaptive schedule keeps to its capture budget, on both backends.
//!
//! The schedule picks faces by what it predicts their captures will draw; the frame
//! then counts what they did draw (`FrameStats::capture_ms_estimated`, the same cost
//! model over the real counts). A probe's first capture draws no other bubble (none has
//! a map yet), and predicting later captures from that count made them look cheap: with
//! 5000 bubbles the frames spent ten times their budget. So each capture counts the
//! other bubbles all six faces see, drawn or not, two draws each (back and front). After the first frame, which
//! fills every map, the captures a frame made must cost no more than its budget
//! (`budget_share` of the main view's estimate, `FrameStats::main_view_ms_estimated`)
//! within a stated tolerance — or be a single probe, which may go over (none waits for
//! ever).

use bubbles::cli::scene;
use bubbles::reflections::frame_pacing::MIN_BUDGET_SHARE;
use bubbles::reflections::settings::{ReflectionSettings, Schedule, ADAPTIVE_ERROR_BUDGET};
use bubbles::render::app::BubblesApp;
use glam::Vec3;
use integration_tests::{context, BACKENDS};

/// How far over its budget a frame's captures may come: the prediction is the probe's
/// count at its last capture, and the bubbles have moved since (measured: 1.16× at
/// worst).
const TOLERANCE: f32 = 1.3;

const BUBBLES: usize = 64;

/// The default scene at 192×108 with `BUBBLES` small bubbles, each its own probe, and
/// the adaptive schedule at `share` of the main view.
fn grid_scene(share: f32) -> scene::Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (192, 108);
    s.reflections = ReflectionSettings {
        schedule: Schedule::Adaptive {
            error_budget: ADAPTIVE_ERROR_BUDGET,
            budget_share: share,
        },
        ..ReflectionSettings::preset("adaptive", 32).unwrap()
    };
    s.render.reflect_bubbles = true;
    // 64 small bubbles on a grid inside the courtyard, each with its own probe: most
    // of what a face draws is other bubbles.
    let template = s.bubbles[0];
    s.bubbles = (0..BUBBLES)
        .map(|i| {
            let mut b = template;
            let (x, z) = ((i % 8) as f32, (i / 8) as f32);
            b.center = Vec3::new(x * 0.8 - 2.8, 0.8 + 0.3 * (i % 3) as f32, z * 0.75 - 2.6);
            b.radius = 0.18;
            b.seed = i as u32;
            b
        })
        .collect();
    s
}

#[test]
fn adaptive_captures_stay_within_their_budget_once_the_maps_are_filled() {
    for backend in BACKENDS {
        let ctx = context(backend);
        // A budget for several probes a frame, so that a frame that takes too many can
        // be told from one that takes a single probe over it.
        let share = 1.5;
        let mut app = BubblesApp::new(&ctx, grid_scene(share)).unwrap();
        let (mut faces, mut worst, mut several) = (0, 0.0f32, 0);
        for k in 0..8 {
            app.set_time(3.0 + k as f64 / 60.0);
            app.render_image().unwrap();
            let st = app.stats();
            if k == 0 {
                assert_eq!(
                    st.cube_faces as usize,
                    BUBBLES * 6,
                    "{backend:?}: the first frame fills every map"
                );
                continue;
            }
            let budget = share * st.main_view_ms_estimated;
            let ratio = st.capture_ms_estimated / budget;
            println!(
                "capture budget {backend:?} frame {k}: {} faces, {:.1} ms of captures by the \
                 model over their draws, budget {budget:.1} ms ({ratio:.2}×)",
                st.cube_faces, st.capture_ms_estimated
            );
            assert!(
                ratio <= TOLERANCE || st.cube_faces <= 6,
                "{backend:?} frame {k}: captures {:.1} ms against a budget of {budget:.1} ms",
                st.capture_ms_estimated
            );
            faces += st.cube_faces;
            if st.cube_faces > 6 {
                several += 1;
                worst = worst.max(ratio);
            }
        }
        assert!(
            several >= 4,
            "{backend:?}: only {several} of 7 frames captured more than one probe's faces"
        );
        println!(
            "capture budget {backend:?}: {faces} faces in 7 frames, worst {worst:.2}× the budget \
             over the {several} frames of more than six faces"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn a_frame_target_the_frames_miss_holds_the_captures_to_their_least_share() {
    for backend in BACKENDS {
        let ctx = context(backend);
        // The same scene and share as above; the window asks for 1000 frames a second
        // and measures a second a frame: the target leaves nothing, and the captures
        // keep their least share of the main view.
        let mut app = BubblesApp::new(&ctx, grid_scene(1.5)).unwrap();
        app.pace_frames(Some(1000.0));
        let mut faces = 0;
        for k in 0..8 {
            app.set_time(3.0 + k as f64 / 60.0);
            app.render_image().unwrap();
            app.frame_measured(1000.0);
            let st = app.stats();
            if k == 0 {
                continue; // the first fill, and nothing measured before it
            }
            let least = MIN_BUDGET_SHARE * st.main_view_ms_estimated;
            let cap = st.capture_cap_ms.expect("a paced frame reports its cap");
            println!(
                "paced capture budget {backend:?} frame {k}: {} faces, {:.1} ms of captures \
                 by the model, capped at {cap:.1} ms ({least:.1} the least share)",
                st.cube_faces, st.capture_ms_estimated
            );
            assert!(
                (cap - least).abs() <= 1e-3 * least,
                "{backend:?} frame {k}: {cap} vs {least}"
            );
            assert!(
                st.capture_ms_estimated <= TOLERANCE * cap || st.cube_faces <= 6,
                "{backend:?} frame {k}: captures {:.1} ms against a cap of {cap:.1} ms",
                st.capture_ms_estimated
            );
            faces += st.cube_faces;
        }
        // The share alone (1.5 of the main view) took several probes a frame above;
        // held to the least share, the seven frames take fewer than two probes each.
        assert!(
            faces > 0 && faces < 7 * 12,
            "{backend:?}: {faces} faces in 7 frames"
        );
        // Without a target the cap is gone.
        app.pace_frames(None);
        app.render_image().unwrap();
        assert_eq!(app.stats().capture_cap_ms, None, "{backend:?}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
