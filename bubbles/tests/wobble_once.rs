//! The wobble once per bubble per frame (`[reflections] wobble_once`): each bubble's mesh
//! wobbled by transform feedback and drawn from that buffer in the main view and in
//! every cube face, against the report's per-draw wobble, on both backends.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::ReflectionSettings;
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use integration_tests::{context, differing_pixels as differing, BACKENDS};

/// The default scene with the report's scheme: the mesh as the surface, every face of
/// every map every frame.
fn scene(wobble_once: bool, wobble: bool) -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (192, 108);
    s.render.mode = RenderMode::Final;
    s.render.reflect_bubbles = true;
    if !wobble {
        for b in &mut s.bubbles {
            b.wobble_amplitude = 0.0;
        }
    }
    s.reflections = ReflectionSettings {
        face_size: 32,
        wobble_once,
        ..Default::default()
    };
    s
}

/// Three frames ending at t = 3 s; the image, the cube faces and the draw calls made.
fn render(ctx: &framework::HeadlessContext, s: Scene) -> (image::RgbaImage, Vec<f32>, u32) {
    let mut app = BubblesApp::new(ctx, s).unwrap();
    let image = app.simulate(3, 3.0).unwrap();
    (image, app.cube_pixels().unwrap(), app.stats().draw_calls)
}

#[test]
fn wobbling_once_a_frame_gives_the_per_draw_image() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let (per_draw, cube_per_draw, _) = render(&ctx, scene(false, true));
        let (once, cube_once, draws) = render(&ctx, scene(true, true));
        let (still, _, _) = render(&ctx, scene(true, false));
        let pixels = (per_draw.width() * per_draw.height()) as usize;
        let (off, worst) = differing(&per_draw, &once, 1);
        let cube_worst = integration_tests::largest(
            cube_per_draw
                .iter()
                .zip(&cube_once)
                .map(|(a, b)| (a - b).abs() / a.abs().max(1.0)),
        );
        // What the comparison can see: the wobble itself moves many pixels.
        let (wobble_moves, _) = differing(&per_draw, &still, 1);
        println!(
            "wobble once {backend:?}: {off} of {pixels} px more than 1 level off the per-draw \
             wobble (largest {worst}); cube faces within {cube_worst:.2e} (relative); the \
             wobble itself moves {wobble_moves} px; {draws} draw calls"
        );
        assert!(
            wobble_moves > pixels / 50,
            "{backend:?}: the wobble must show ({wobble_moves} px)"
        );
        // The same noise at the same vertices; the only difference is the direction
        // the fragment stage gets, normalize(wobbled) instead of the unit vertex (a
        // rounding apart).
        assert!(
            off <= pixels / 1000 && worst <= 2,
            "{backend:?}: {off} px off (largest {worst})"
        );
        assert!(cube_worst < 2e-3, "{backend:?}: cube faces {cube_worst}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
