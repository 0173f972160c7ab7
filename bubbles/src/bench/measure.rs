//! Running one configuration of one scene: warm-up frames, then timed frames (wall time
//! with `glFinish`), keeping what the caller asks for; and the per-pass GPU breakdown.

use super::{BenchOptions, BenchScene, Config};
use crate::render::app::{BubblesApp, Output};
use crate::Error;
use framework::GlContext;
use std::time::Instant;

/// What one run of one configuration measured.
pub struct Measured {
    /// Each timed frame (when kept).
    pub images: Vec<image::RgbaImage>,
    /// Each timed frame without its bubbles (reference runs only).
    pub backdrops: Vec<image::RgbaImage>,
    /// Frame times, ms, in frame order.
    pub times: Vec<f64>,
    /// Cube faces, passes run, passes skipped: per-frame means.
    pub counts: (f64, f64, f64),
}

/// What a run keeps besides its times.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Keep {
    /// Times and counts only.
    Times,
    /// The frames too.
    Images,
    /// The frames and their backdrops (the reference).
    ImagesAndBackdrops,
}

/// `scene` as `config` and the options render it: size, reflections, mode,
/// anti-aliasing, memory budget.
fn configured(scene: &BenchScene, o: &BenchOptions, config: &Config) -> crate::cli::scene::Scene {
    let mut s = scene.scene.clone();
    (s.render.width, s.render.height) = (o.width, o.height);
    s.reflections = config.reflections;
    s.render.mode = config.mode;
    s.render.antialias = Some(config.antialias);
    s.render.memory_budget = o.memory_budget;
    if !config.bubbles {
        s.bubbles.clear();
    }
    s
}

/// Renders the frames of one configuration of `scene`.
pub fn run_config(
    context: &GlContext,
    o: &BenchOptions,
    scene: &BenchScene,
    config: &Config,
    keep: Keep,
    mut tick: impl FnMut(),
) -> Result<Measured, Error> {
    let mut app = BubblesApp::new(context, configured(scene, o, config))?;
    if keep == Keep::ImagesAndBackdrops {
        app.keep_backdrop();
    }
    let (t0, warmup) = (o.first_timed_frame(), o.warmup_for(config));
    for k in 0..warmup {
        app.set_time(t0 - (warmup - k) as f64 / 60.0);
        app.render(Output::Image)?;
        app.finish();
        tick();
    }
    let mut m = Measured {
        images: Vec::new(),
        backdrops: Vec::new(),
        times: Vec::new(),
        counts: (0.0, 0.0, 0.0),
    };
    for k in 0..o.frames {
        app.set_time(t0 + k as f64 / 60.0);
        let start = Instant::now();
        app.render(Output::Image)?;
        app.finish();
        m.times.push(start.elapsed().as_secs_f64() * 1000.0);
        let s = app.stats();
        let n = o.frames as f64;
        m.counts.0 += s.cube_faces as f64 / n;
        m.counts.1 += s.passes_run as f64 / n;
        m.counts.2 += s.passes_skipped as f64 / n;
        if keep != Keep::Times {
            m.images.push(app.read_image()?);
        }
        if keep == Keep::ImagesAndBackdrops {
            m.backdrops.push(app.read_backdrop()?);
        }
        tick();
    }
    Ok(m)
}

/// The breakdown's row for the captures' estimated cost.
pub const ESTIMATED_CAPTURES: &str = "capture probe (estimated)";
/// The breakdown's row for the main view's estimated cost.
pub const ESTIMATED_MAIN_VIEW: &str = "main view (estimated)";

/// The time per frame of each kind of pass for one configuration, by the wall clock
/// between `glFinish`es (`pass_timer.rs`: on llvmpipe the GL timer queries are not a
/// pass's cost) over (at most) ten frames after the warm-up; then what the adaptive
/// schedule's cost model (`capture_cost.rs`) estimates from the same frames' counts for
/// the captures and for the main view, per frame, named `… (estimated)`.
pub fn pass_breakdown(
    context: &GlContext,
    o: &BenchOptions,
    scene: &BenchScene,
    config: &Config,
) -> Result<Vec<(String, f64)>, Error> {
    let mut app = BubblesApp::new(context, configured(scene, o, config))?;
    let (t0, warmup) = (o.first_timed_frame(), o.warmup_for(config));
    for k in 0..warmup {
        app.set_time(t0 - (warmup - k) as f64 / 60.0);
        app.render(Output::Image)?;
    }
    app.time_passes();
    let frames = o.frames.min(10);
    let (mut captures, mut main) = (0.0, 0.0);
    for k in 0..frames {
        app.set_time(t0 + k as f64 / 60.0);
        app.render(Output::Image)?;
        captures += app.stats().capture_ms_estimated as f64;
        main += app.stats().main_view_ms_estimated as f64;
    }
    let mut times: Vec<(String, f64)> = app
        .pass_times()
        .into_iter()
        .map(|t| (t.kind, t.wall_ms))
        .collect();
    if main > 0.0 {
        let n = frames.max(1) as f64;
        times.push((ESTIMATED_CAPTURES.into(), captures / n));
        times.push((ESTIMATED_MAIN_VIEW.into(), main / n));
    }
    Ok(times)
}
