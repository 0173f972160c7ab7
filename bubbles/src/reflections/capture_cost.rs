//! What capturing a cube face costs, and what the main view costs, as the adaptive
//! schedule estimates them.
//!
//! The schedule spends a per-frame budget — a share of the main view's cost — on the
//! faces that cut the most error per unit of cost (`schedule.rs`), so it needs both
//! costs before anything is drawn. Timing each capture and feeding the time back would
//! make the set of faces depend on the machine's load, and two runs of the same scene
//! would differ; a model over counts keeps every frame reproducible (the bench's twin
//! rows and the re-light test compare images bit for bit). The counts are the views
//! drawn into (`DrawStats::view_draws`: a node, light or bubble drawn into one face
//! counts one, the same in six-pass and layered capture), texels and pixels.
//!
//! The unit is a millisecond of llvmpipe on this project's 2-core machine. The
//! captures' constants are least-squares fits to one profiling run of the adaptive
//! preset as it is now, with the other bubbles drawn into faces as wobbled meshes
//! (`face_bubbles_as_mesh`): each stage of each capture bracketed by `glFinish`; the
//! seeded bench scene, the busy one and the `default` and `esplanade` scenes at
//! 320×180 and 160×90, 64 frames each; 582 captures. Per scene the fit lands within
//! 25 % of the measured total (0.77–1.24×). The main view's are from an earlier run of
//! the same kind (407 captures and their frames). `bubbles bench` prints the estimate
//! next to the GL-timer-query measurement in its per-pass breakdown, so each run
//! checks them. On a desktop GPU every figure is some hundred times smaller; the
//! schedule uses only their ratios.
//!
//! The first fit, with the bubbles drawn into faces as the main view draws them (the
//! exact surface), had 3.2 ms a capture, 0.057 a view and 0.00074 a texel: a capture
//! cost about twice what it does now, and the difference was the bubbles' shading
//! (`shaders/bubbles/common/bubble_variant.glsl`).
//!
//! Checked against whole frames' wall time since (docs/notebook.md, *Fast again, second
//! pass*; `render --stats` prints these estimates and the counts beside the frame time),
//! the constants are off: the main view is estimated at 1.7–2.7 times its cost and the
//! captures at 0.3–0.8 of theirs, most of all where faces draw many other bubbles. The
//! schedule's choices only use the ratios, but the share it is given is therefore not a
//! share of time; a refit that counts bubble views apart is the open work.

/// The fixed part of one probe's capture (its passes' set-up, the mip levels), shared
/// by the faces captured with it.
pub const CAPTURE_MS: f32 = 1.17 * CAPTURE_SCALE;
/// One view drawn into a face.
pub const VIEW_DRAW_MS: f32 = 0.032 * CAPTURE_SCALE;
/// One texel of a face through the passes.
pub const TEXEL_MS: f32 = 0.00038 * CAPTURE_SCALE;
/// The profiled fit against the bench's GL timer queries for the captures of its
/// frames. The first profiling run's fit was 1.3–1.4× under them (24.4 against 18.6 ms a
/// frame seeded, 26.5 against 18.8 busy), and the constants were scaled up by as much
/// (1.35). Then a capture's mip levels — 30 to 72 blits and draws into small targets,
/// each a pass on llvmpipe — became one layered draw a level (`CubeDownsample`), and
/// the same frames' captures measured 0.73× / 0.58× the estimate (13.6 against 18.5 ms
/// seeded, 8.6 against 15.0 busy; 40 warm-up frames, 6 timed): the scale is 1.35 times
/// their summed ratio, 0.66.
const CAPTURE_SCALE: f32 = 0.9;
/// One view drawn into the main view (larger than a face's: a draw there covers more).
pub const MAIN_VIEW_DRAW_MS: f32 = 0.27;
/// One pixel of the main view through the passes.
pub const PIXEL_MS: f32 = 0.00036;
/// One pixel more for each bubble layer over it (the ray cast and the film).
pub const BUBBLE_PIXEL_MS: f32 = 0.002;

/// The estimated cost of capturing `faces` faces of one probe, `size`² texels each,
/// with `view_draws` views drawn into each.
pub fn capture_ms(size: u32, view_draws: f32, faces: usize) -> f32 {
    let texels = (size as f32).powi(2);
    CAPTURE_MS + faces as f32 * (VIEW_DRAW_MS * view_draws + TEXEL_MS * texels)
}

/// The estimated cost of the main view: `view_draws` views drawn into a frame of
/// `pixels`, of which the bubbles cover the fraction `bubble_coverage` (summed over
/// bubbles, so overlaps count twice as they are drawn twice).
pub fn main_view_ms(pixels: u32, view_draws: u32, bubble_coverage: f32) -> f32 {
    let pixels = pixels as f32;
    MAIN_VIEW_DRAW_MS * view_draws as f32
        + PIXEL_MS * pixels
        + BUBBLE_PIXEL_MS * pixels * bubble_coverage.clamp(0.0, 4.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_grows_with_its_counts_and_fits_the_profiled_captures() {
        let ms = capture_ms;
        assert!(ms(16, 20.0, 6) < ms(32, 20.0, 6) && ms(32, 20.0, 6) < ms(64, 20.0, 6));
        assert!(ms(32, 10.0, 6) < ms(32, 40.0, 6));
        assert!(ms(32, 20.0, 1) < ms(32, 20.0, 2) && ms(32, 20.0, 2) < 2.0 * ms(32, 20.0, 1));
        // A full capture in the profile, six 32² faces with 81 views drawn: 5.9 ms
        // median, 4.6–7.3 between the quartiles (42 captures), in the profile's scale.
        let six = capture_ms(32, 81.0 / 6.0, 6) / CAPTURE_SCALE;
        assert!((4.6..7.3).contains(&six), "{six}");
        // The seeded scene's main view: 49 views, 320×180, bubbles over 15 %: 62 ms.
        let main = main_view_ms(320 * 180, 49, 0.154);
        assert!((45.0..75.0).contains(&main), "{main}");
        assert!(
            main_view_ms(320 * 180, 49, 0.3) > main,
            "bubbles cost pixels"
        );
    }
}
