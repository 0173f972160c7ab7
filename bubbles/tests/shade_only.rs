//! The window's panel covers part of the frame, and the app shades only the rest
//! (`BubblesApp::shade_only`): what is seen must be what the whole frame shows there,
//! bit for bit — FXAA included, which reads pixels around the seen region — and what is
//! not seen must not have been drawn.

use bubbles::cli::scene;
use bubbles::render::app::BubblesApp;
use framework::render::{Antialias, FXAA_REACH};
use integration_tests::{context, BACKENDS};

const W: u32 = 320;
const H: u32 = 180;
/// The seen part: the window right of a panel this wide.
const COVERED: u32 = 150;

#[test]
fn what_is_seen_is_what_the_whole_frame_shows_and_the_rest_is_not_drawn() {
    for backend in BACKENDS {
        let ctx = context(backend);
        for antialias in [Antialias::Fxaa, Antialias::None] {
            let render = |seen: Option<(u32, u32, u32, u32)>| {
                let mut s = scene::load_default().unwrap();
                (s.render.width, s.render.height, s.render.cube_size) = (W, H, 32);
                s.render.antialias = Some(antialias);
                let mut app = BubblesApp::new(&ctx, s).unwrap();
                app.shade_only(seen);
                app.simulate(2, 3.0).unwrap()
            };
            let whole = render(None);
            let part = render(Some((COVERED, 0, W - COVERED, H)));
            let mut seen_differ = 0;
            let (mut hidden, mut hidden_differ) = (0, 0);
            for (x, y, p) in part.enumerate_pixels() {
                let same = p == whole.get_pixel(x, y);
                if x >= COVERED {
                    seen_differ += usize::from(!same);
                } else if x + FXAA_REACH < COVERED {
                    hidden += 1;
                    hidden_differ += usize::from(!same);
                }
            }
            assert_eq!(
                seen_differ, 0,
                "{backend:?}, {antialias}: {seen_differ} seen pixels differ from the whole frame's"
            );
            // The target starts empty: a pixel the frame drew there would be the scene's.
            assert!(
                hidden_differ * 10 >= hidden * 9,
                "{backend:?}, {antialias}: only {hidden_differ} of {hidden} covered pixels were left undrawn"
            );
            assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
        }
    }
}
