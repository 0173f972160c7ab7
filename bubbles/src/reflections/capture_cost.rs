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
//! clock. The constants are a non-negative least-squares fit to 3 963 captures, each
//! bracketed by `glFinish` (`bubbles render --capture-log`, `capture_timing.rs`), and
//! the 1 140 frames they ran in: the bench's seeded and busy scenes, the default scene
//! (the window's look at 640×360) and the default and seeded scenes with 12 more lamps
//! (16 lights), at 640×360 and 320×180, all under the adaptive preset, 40 frames each,
//! three rounds in alternating order (the machine's speed drifts within an hour). Per
//! scene and size the fit lands within 0.87–1.57× of the measured captures and
//! 0.78–1.19× of the main view; the commands, scenes and the fitting script are in
//! docs/bench/cost-model/ (docs/reflections.md, *The cost model*).
//!
//! What the fit found: a capture costs its texels, more with every light that reaches
//! it (the composite loops over them at every texel), and the other bubbles drawn into
//! it (each a wobbled mesh, both walls in one draw, about 0.45 ms), not the scene's
//! nodes (their draws are cheap next to their texels' deferred passes) nor a fixed part
//! a probe. The main view's pixels cost by the lights too: within the fitted scenes (4
//! to 16 lights) the fit gave a pixel no part without them. On a desktop GPU every
//! figure is some hundred times smaller; the schedule uses only their ratios.
//!
//! Not in the model: how the time of a texel or a pixel falls at smaller sizes (the
//! 320×180 runs' captures are overestimated by up to 1.57×, about as much as the runs
//! of one configuration differ from each other); and a frame that captures every probe
//! (no budget) pays up to 1.4× the sum of its captures' estimates — sixteen probes'
//! layered G-buffers do not stay in the CPU's caches — but such a frame has no budget
//! to keep.

/// The fixed part of one probe's capture (its passes' set-up, the mip levels), shared
/// by the faces captured with it: the fit gave it nothing.
pub const CAPTURE_MS: f32 = 0.0;
/// One other bubble drawn into a face.
pub const BUBBLE_VIEW_MS: f32 = 0.455;
/// One texel of a face through the passes.
pub const TEXEL_MS: f32 = 0.000104;
/// One texel of a face for each light that reaches the probe (the composite's loop).
pub const LIGHT_TEXEL_MS: f32 = 0.00000398;
/// One view drawn into the main view.
pub const MAIN_VIEW_DRAW_MS: f32 = 0.195;
/// One pixel of the main view through the passes (G-buffer, composite, tone map)
/// without lights: the fit gave it nothing beside the lights' term.
pub const PIXEL_MS: f32 = 0.0;
/// One pixel for each light within reach (the composite's loop over a tile's lights).
pub const LIGHT_PIXEL_MS: f32 = 0.00000526;
/// One pixel more for each bubble layer over it (the ray cast and the film).
pub const BUBBLE_PIXEL_MS: f32 = 0.000941;

/// What a probe's capture draws, as the model prices it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CaptureLoad {
    /// Texels on a face's side.
    pub face_size: u32,
    /// Other bubbles drawn into each face (`Probe::predicted_bubble_views_per_face`).
    pub bubble_views_per_face: f32,
    /// Lights that reach the probe (`captures.rs`, `lights_reaching`).
    pub lights: u32,
}

/// The estimated cost of capturing `faces` faces of a probe with `load`.
pub fn capture_ms(load: CaptureLoad, faces: usize) -> f32 {
    let texels = (load.face_size as f32).powi(2);
    let texel_ms = TEXEL_MS + LIGHT_TEXEL_MS * load.lights as f32;
    CAPTURE_MS + faces as f32 * (BUBBLE_VIEW_MS * load.bubble_views_per_face + texel_ms * texels)
}

/// What the main view draws, as the model prices it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MainViewLoad {
    /// The frame's pixels.
    pub pixels: u32,
    /// Views drawn into it.
    pub view_draws: u32,
    /// The fraction of it the bubbles cover (summed over bubbles, so overlaps count
    /// twice as they are drawn twice).
    pub bubble_coverage: f32,
    /// Lights within reach of the eye.
    pub lights: u32,
}

/// The estimated cost of the main view.
pub fn main_view_ms(load: MainViewLoad) -> f32 {
    let pixels = load.pixels as f32;
    MAIN_VIEW_DRAW_MS * load.view_draws as f32
        + (PIXEL_MS + LIGHT_PIXEL_MS * load.lights as f32) * pixels
        + BUBBLE_PIXEL_MS * pixels * load.bubble_coverage.clamp(0.0, 4.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_grows_with_its_counts_and_fits_the_timed_frames() {
        let load = |face_size, bubble_views_per_face, lights| CaptureLoad {
            face_size,
            bubble_views_per_face,
            lights,
        };
        let ms = |size, views, faces| capture_ms(load(size, views, 4), faces);
        assert!(ms(16, 2.0, 6) < ms(32, 2.0, 6) && ms(32, 2.0, 6) < ms(64, 2.0, 6));
        assert!(ms(32, 1.0, 6) < ms(32, 4.0, 6));
        // Faces of one capture share its fixed part (the fit gave it none).
        assert!(ms(32, 2.0, 1) < ms(32, 2.0, 2) && ms(32, 2.0, 2) <= 2.0 * ms(32, 2.0, 1));
        assert!(capture_ms(load(64, 2.0, 4), 6) < capture_ms(load(64, 2.0, 16), 6));
        // The fit's data, a frame (the mean of 114 over three runs, each after its first
        // two frames): the seeded scene at 640×360 measured 71.8 ms of captures — 2.08
        // probes at 128², 1.89 at 64² and 0.53 at 32², 4.7 faces each, drawing 4.19 other
        // bubbles a face, 4 lights — and a main view of 64.6 ms: 64 views, bubbles over
        // 24.4 %; with 16 lights, 83.0 and 91.7 ms (72 views; 2.03, 1.84 and 0.58 probes,
        // 4.73 faces, 4.18 bubbles a face).
        let view = |pixels, view_draws, bubble_coverage, lights| {
            main_view_ms(MainViewLoad {
                pixels,
                view_draws,
                bubble_coverage,
                lights,
            })
        };
        let main = view(640 * 360, 64, 0.244, 4);
        assert!((52.0..78.0).contains(&main), "{main}");
        let main = view(640 * 360, 72, 0.244, 16);
        assert!((73.0..110.0).contains(&main), "{main}");
        // A face at a time, as the model has no fixed part.
        let probe = |size, share: f32, faces: f32, views, lights| {
            share * faces * capture_ms(load(size, views, lights), 1)
        };
        let captures = probe(128, 2.08, 4.7, 4.19, 4)
            + probe(64, 1.89, 4.7, 4.19, 4)
            + probe(32, 0.53, 4.7, 4.19, 4);
        assert!((57.0..86.0).contains(&captures), "{captures}");
        let captures = probe(128, 2.03, 4.73, 4.18, 16)
            + probe(64, 1.84, 4.73, 4.18, 16)
            + probe(32, 0.58, 4.73, 4.18, 16);
        assert!((66.0..100.0).contains(&captures), "{captures}");
        // The default scene at 640×360: 37.3 ms for 35 views, bubbles over 11 %.
        let main = view(640 * 360, 35, 0.111, 4);
        assert!((30.0..45.0).contains(&main), "{main}");
        assert!(
            view(320 * 180, 49, 0.3, 4) > view(320 * 180, 49, 0.15, 4),
            "bubbles cost pixels"
        );
    }
}
