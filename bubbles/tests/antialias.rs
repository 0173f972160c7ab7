//! FXAA against a 4×4 supersampled render of the same frame, on both backends. On the
//! edge pixels (where the supersampled block spans at least 32 levels of luma) FXAA
//! must bring the image at least 20 % closer to the supersampled one in mean absolute
//! difference (8-bit levels); off the edges it must leave it almost untouched. ꟻLIP over
//! the same edge pixels is printed too: it does not improve (README, "Anti-aliasing").

use bubbles::cli::scene;
use bubbles::render::app::BubblesApp;
use framework::metrics::{downsample, edge_mask, masked_error, masked_mean_abs};
use framework::render::Antialias;
use integration_tests::{context, output_dir, BACKENDS};

const W: u32 = 320;
const H: u32 = 180;
const FACTOR: u32 = 4;

#[test]
fn fxaa_brings_edges_closer_to_a_supersampled_render() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let render = |size: (u32, u32), antialias: Antialias| {
            let mut s = scene::load_default().unwrap();
            (s.render.width, s.render.height, s.render.cube_size) = (size.0, size.1, 32);
            s.render.antialias = Some(antialias);
            let mut app = BubblesApp::new(&ctx, s).unwrap();
            app.simulate(1, 3.0).unwrap()
        };
        let aliased = render((W, H), Antialias::None);
        let fxaa = render((W, H), Antialias::Fxaa);
        let supersampled = render((W * FACTOR, H * FACTOR), Antialias::None);
        let reference = downsample(&supersampled, FACTOR);
        for (name, image) in [
            ("aliased", &aliased),
            ("fxaa", &fxaa),
            ("ssaa4x4", &reference),
        ] {
            image
                .save(output_dir().join(format!("antialias_{backend:?}_{name}.png")))
                .unwrap();
        }
        let edges = edge_mask(&supersampled, FACTOR, 32);
        let flat: Vec<bool> = edges.iter().map(|e| !e).collect();
        let before = masked_error(&reference, &aliased, &edges);
        let after = masked_error(&reference, &fxaa, &edges);
        let (abs_before, abs_after) = (
            masked_mean_abs(&reference, &aliased, &edges),
            masked_mean_abs(&reference, &fxaa, &edges),
        );
        let untouched = masked_mean_abs(&aliased, &fxaa, &flat);
        eprintln!(
            "{backend:?}: {} edge pixels of {}; against 4x4 SSAA on edges: aliased {abs_before:.2} levels, \
             FLIP mean {:.4} p99 {:.3}; FXAA {abs_after:.2} levels, FLIP mean {:.4} p99 {:.3}; \
             FXAA vs aliased off the edges: {untouched:.3} levels",
            before.pixels,
            edges.len(),
            before.flip_mean,
            before.flip_p99,
            after.flip_mean,
            after.flip_p99,
        );
        assert!(before.pixels > 1000, "{backend:?}: the frame has edges");
        assert!(
            abs_after < 0.8 * abs_before,
            "{backend:?}: FXAA {abs_after} levels against aliased {abs_before}"
        );
        assert!(
            untouched < 1.0,
            "{backend:?}: FXAA changed flat areas by {untouched} levels"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
