//! What capturing a cube face costs, and what the main view costs, as the adaptive
//! schedule estimates them.
//!
//! The schedule spends a per-frame budget — a share of the main view's cost — on the
//! faces that cut the most error per unit of cost (`schedule.rs`), so it needs both
//! costs before anything is drawn. Timing each capture and feeding the time back would
//! make the set of faces depend on the machine's load, and two runs of the same scene
//! would differ; a model over counts keeps every frame reproducible (the bench's twin
//! rows and the re-light test compare images bit for bit).
//!
//! The unit is a millisecond of llvmpipe on this project's 2-core machine, by the wall
//! clock. The constants are a non-negative least-squares fit to 1 306 captures, each
//! bracketed by `glFinish` (`bubbles render --capture-log`, `capture_timing.rs`), and
//! the frames they ran in: the bench's seeded and busy scenes at 640×360 and 320×180
//! and the default scene at 640×360 (physical, FXAA) and 320×180, all under the
//! adaptive preset, 30 frames each. Per scene the fit lands within 20 % of the
//! measured captures (0.87–1.22×) and main view (0.81–1.09×); the commands and the
//! fitting script are in docs/reflections.md, *The cost model*.
//!
//! What the fit found: a capture costs its texels and the other bubbles drawn into it
//! (each a wobbled mesh with the film's shading, about a third of a millisecond), not
//! the scene's nodes (their draws are cheap next to their texels' deferred passes; the
//! fit gave them nothing). The model it replaced counted every view alike and was
//! fitted to GL timer queries: it put the main view at 1.7–2.7 times its cost and the
//! captures at 0.3–0.8 of theirs, so a `budget_share` of 0.35 let captures take 0.8–1.4
//! of the main view. On a desktop GPU every figure is some hundred times smaller; the
//! schedule uses only their ratios.
//!
//! Not in the model: a frame that captures every probe (no budget) pays up to 1.4× the
//! sum of its captures' estimates — sixteen probes' layered G-buffers do not stay in
//! the CPU's caches — but such a frame has no budget to keep.

/// The fixed part of one probe's capture (its passes' set-up, the mip levels), shared
/// by the faces captured with it.
pub const CAPTURE_MS: f32 = 0.41;
/// One other bubble drawn into a face.
pub const BUBBLE_VIEW_MS: f32 = 0.31;
/// One texel of a face through the passes.
pub const TEXEL_MS: f32 = 0.000245;
/// One view drawn into the main view.
pub const MAIN_VIEW_DRAW_MS: f32 = 0.24;
/// One pixel of the main view through the passes (G-buffer, lights, composite, tone
/// map).
pub const PIXEL_MS: f32 = 0.000127;
/// One pixel more for each bubble layer over it (the ray cast and the film).
pub const BUBBLE_PIXEL_MS: f32 = 0.00102;

/// The estimated cost of capturing `faces` faces of one probe, `size`² texels each,
/// with `bubble_views` other bubbles drawn into each.
pub fn capture_ms(size: u32, bubble_views: f32, faces: usize) -> f32 {
    let texels = (size as f32).powi(2);
    CAPTURE_MS + faces as f32 * (BUBBLE_VIEW_MS * bubble_views + TEXEL_MS * texels)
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
    fn the_model_grows_with_its_counts_and_fits_the_timed_frames() {
        let ms = capture_ms;
        assert!(ms(16, 2.0, 6) < ms(32, 2.0, 6) && ms(32, 2.0, 6) < ms(64, 2.0, 6));
        assert!(ms(32, 1.0, 6) < ms(32, 4.0, 6));
        assert!(ms(32, 2.0, 1) < ms(32, 2.0, 2) && ms(32, 2.0, 2) < 2.0 * ms(32, 2.0, 1));
        // The fit's data, a frame (the mean of 28 after the first two): the seeded scene
        // at 640×360 measured 95.9 ms of captures — 1.7 probes at 128², 1.5 at 64² and
        // 0.5 at 32², 4.9 faces each, drawing 8.3 other bubbles a face — and a main view
        // of 99.5 ms: 65 views, bubbles over 24.5 %.
        let main = main_view_ms(640 * 360, 65, 0.245);
        assert!((80.0..120.0).contains(&main), "{main}");
        let probe = |size, share| share * capture_ms(size, 8.3, 5);
        let captures = probe(128, 1.7) + probe(64, 1.5) + probe(32, 0.5);
        assert!((75.0..115.0).contains(&captures), "{captures}");
        // The default scene at 640×360: 68.5 ms for 35 views, bubbles over 11 %.
        let main = main_view_ms(640 * 360, 35, 0.11);
        assert!((55.0..80.0).contains(&main), "{main}");
        assert!(
            main_view_ms(320 * 180, 49, 0.3) > main_view_ms(320 * 180, 49, 0.15),
            "bubbles cost pixels"
        );
    }
}
