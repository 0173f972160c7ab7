//! `bubbles bench`: frame time against image error for every reflection knob.
//!
//! Each bench scene (the seeded one, the busy one, or a `--scene` file) is rendered for
//! F frames by each configuration. Warm-up frames come first and are not timed
//! (llvmpipe compiles shaders on first use; the first captures fill the maps). Frame
//! time is wall time with `glFinish`.
//!
//! Error: each frame against the same frame of `reference` (the report's scheme at 512²
//! faces with the finest sphere mesh): mean and 99th-percentile ꟻLIP and PSNR over the
//! whole image, and mean and p99 ꟻLIP over the **bubbles' pixels** — those where the
//! reference frame differs from the same frame without bubbles (the `tonemap backdrop`
//! pass, tone mapped before the bubbles are drawn), by at least one 8-bit level — each
//! averaged over the frames. The whole-image figure dilutes the bubbles' error by the
//! pixels that never change; the bubble figure is what is judged.
//!
//! Time: the **floor** is the `no-bubbles` row — the same scene, size and frames with
//! its bubbles removed: what the frame costs without the thing the program is about, a
//! floor no setting can move. Every row's `x no-bubbles` is its time over that row's of
//! the same scene and run. All rows run `repeats` times, each time in a rotated order,
//! so drift and background load favour no position; a row's time is the median over all
//! its timed frames, its spread the range of its per-repeat medians relative to that
//! median. The reference runs once (its frames are what every row is scored against;
//! it is timed from that run, and is not a row anyone would choose for speed).

mod configs;
mod measure;
pub mod plot;
mod report;
mod scoring;
mod suite;

pub use configs::{bench_scene, configs, DEFAULT_ROWS, ROWS};
pub use measure::{pass_breakdown, run_config, Keep, Measured};
pub use report::{describe_targets, pareto_front, write_outputs, Targets};
pub use scoring::{bubble_masks, score, Reference};
pub use suite::{run_suite, ALWAYS_RUN};

use crate::cli::scene;
use crate::reflections::settings::ReflectionSettings;
use crate::Error;
use framework::GlContext;

/// What to run.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// Number of bubbles.
    pub bubbles: usize,
    /// Timed frames per configuration.
    pub frames: u32,
    /// Untimed warm-up frames per configuration (at most [`NO_HISTORY_WARMUP`] for
    /// one without history, `Config::has_history`).
    pub warmup: u32,
    /// Image size.
    pub width: u32,
    /// Image size.
    pub height: u32,
    /// Face size of the `reference` configuration.
    pub reference_face: u32,
    /// Face size of the `seed` configuration (the report's scheme as shipped).
    pub seed_face: u32,
    /// The GPU memory budget of every configuration, bytes.
    pub memory_budget: u64,
    /// How many times every row runs, each time in a rotated order.
    pub repeats: u32,
}

/// The three files a run writes, checked before it starts.
pub struct Outputs {
    /// `results.csv`.
    pub csv: framework::output_file::OutputFile,
    /// `report.md`.
    pub report: framework::output_file::OutputFile,
    /// `pareto.png`.
    pub plot: framework::output_file::OutputFile,
}

/// One point of the scaling curve.
#[derive(Clone, Copy, Debug)]
pub struct ScalingPoint {
    /// Bubbles in the scene.
    pub bubbles: usize,
    /// Median frame time.
    pub median_ms: f64,
    /// Cube faces captured per frame.
    pub faces: f64,
    /// The process's peak resident memory during this run (`VmHWM`, reset before it).
    pub peak_rss: u64,
    /// The app's GPU memory estimate for its first frame.
    pub estimate: u64,
}

/// The warm-up of a configuration that captures every face every frame: its frames
/// depend on the time alone, after the first frames' captures of the other bubbles.
pub const NO_HISTORY_WARMUP: u32 = 4;

impl BenchOptions {
    /// The warm-up frames of `config`: all of `warmup` where its frames depend on
    /// earlier captures, else at most [`NO_HISTORY_WARMUP`] (a steady-state run of 120
    /// warm-up frames would otherwise spend 20 minutes on the reference alone).
    pub fn warmup_for(&self, config: &Config) -> u32 {
        if config.has_history() {
            self.warmup
        } else {
            self.warmup.min(NO_HISTORY_WARMUP)
        }
    }

    /// The time of the first timed frame, seconds: 2 s, or later where the warm-up
    /// would start before time 0. The same for every configuration, so the timed frames
    /// of every row show the same instants.
    pub fn first_timed_frame(&self) -> f64 {
        (self.warmup as f64 / 60.0).max(2.0)
    }

    /// The full benchmark: the steady state of 16 bubbles at 640×360 — 116 warm-up
    /// frames (maps as old as they get), then 12 timed, every row twice.
    pub fn full() -> Self {
        BenchOptions {
            bubbles: 16,
            frames: 12,
            warmup: 116,
            width: 640,
            height: 360,
            reference_face: 512,
            seed_face: 128,
            memory_budget: scene::limits::DEFAULT_MEMORY_BUDGET,
            repeats: 2,
        }
    }

    /// A smoke test small enough for the test command.
    pub fn quick() -> Self {
        BenchOptions {
            bubbles: 4,
            frames: 6,
            warmup: 2,
            width: 160,
            height: 90,
            reference_face: 128,
            seed_face: 64,
            memory_budget: scene::limits::DEFAULT_MEMORY_BUDGET,
            repeats: 2,
        }
    }
}

/// One configuration: a name and its reflection settings.
#[derive(Clone, Debug)]
pub struct Config {
    /// The row name.
    pub name: String,
    /// The question the row answers (`configs::ROWS`).
    pub question: &'static str,
    /// How reflections are captured.
    pub reflections: ReflectionSettings,
    /// The render mode (the reference's, `final`, except in cost rows).
    pub mode: crate::render::mode::RenderMode,
    /// The output's anti-aliasing (none, as the reference, except in cost rows).
    pub antialias: framework::render::Antialias,
    /// Whether the scene keeps its bubbles (`no-bubbles`: the floor, without them).
    pub bubbles: bool,
}

/// A scene the benchmark renders.
#[derive(Clone, Debug)]
pub struct BenchScene {
    /// Its name in the `scene` column.
    pub name: String,
    /// The scene; its size is replaced by the options'.
    pub scene: scene::Scene,
}

impl Config {
    /// A row of the reference's look (`final`, no anti-aliasing) with `reflections`.
    pub fn new(name: impl Into<String>, reflections: ReflectionSettings) -> Config {
        Config {
            name: name.into(),
            question: "",
            reflections,
            mode: crate::render::mode::RenderMode::Final,
            antialias: framework::render::Antialias::None,
            bubbles: true,
        }
    }

    /// Whether the row draws the reference's look, so that its error columns measure
    /// error (cost rows that change the look are timed, and their error is the look's).
    pub fn scored(&self) -> bool {
        self.mode == crate::render::mode::RenderMode::Final
            && self.antialias == framework::render::Antialias::None
            && self.bubbles
    }

    /// Whether a frame of it depends on earlier frames' captures: false where there
    /// are no bubbles, and where every face of every map is captured every frame (the
    /// reference, `seed` and its variants), whose frames need no more warm-up than the
    /// first captures.
    pub fn has_history(&self) -> bool {
        use crate::reflections::settings::Schedule;
        self.bubbles
            && !matches!(
                self.reflections.schedule,
                Schedule::Fixed {
                    interval: 0 | 1,
                    budget_faces: 0
                }
            )
    }
}

/// One result row (the columns of `results.csv`).
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Configuration name.
    pub config: String,
    /// Median frame time, ms.
    pub frame_ms_median: f64,
    /// 90th percentile frame time, ms.
    pub frame_ms_p90: f64,
    /// Mean ꟻLIP against the reference, averaged over frames.
    pub flip_mean: f64,
    /// 99th-percentile ꟻLIP, averaged over frames.
    pub flip_p99: f64,
    /// PSNR against the reference, dB, averaged over frames (capped at 100).
    pub psnr_db: f64,
    /// Cube faces rendered per frame, mean.
    pub cube_faces_per_frame: f64,
    /// Frame-graph passes run per frame, mean.
    pub passes_run: f64,
    /// Frame-graph passes skipped per frame, mean.
    pub passes_skipped: f64,
    /// The bench scene.
    pub scene: String,
    /// Mean ꟻLIP over the bubbles' pixels, averaged over frames.
    pub flip_bubbles_mean: f64,
    /// 99th-percentile ꟻLIP over the bubbles' pixels, averaged over frames.
    pub flip_bubbles_p99: f64,
    /// The median frame time of the same scene's `no-bubbles` row (the floor).
    pub no_bubbles_ms_median: f64,
    /// The range of the per-repeat median frame times over the median.
    pub frame_ms_spread: f64,
}

/// The CSV header of `results.csv`: the first nine columns as before, then the scene,
/// the bubble-pixel errors, the floor (the `no-bubbles` row's time) and the spread.
pub const CSV_HEADER: &str = "config,frame_ms_median,frame_ms_p90,flip_mean,flip_p99,psnr_db,cube_faces_per_frame,passes_run,passes_skipped,scene,flip_bubbles_mean,flip_bubbles_p99,no_bubbles_ms_median,frame_ms_spread";

impl Row {
    /// The spread as a percentage, `-` where one repeat was timed.
    pub fn spread_text(&self) -> String {
        if self.frame_ms_spread.is_finite() {
            format!("{:.0} %", 100.0 * self.frame_ms_spread)
        } else {
            "-".into()
        }
    }

    /// The row as CSV.
    pub fn csv(&self) -> String {
        format!(
            "{},{:.3},{:.3},{:.5},{:.5},{:.2},{:.2},{:.2},{:.2},{},{:.5},{:.5},{:.3},{:.3}",
            self.config,
            self.frame_ms_median,
            self.frame_ms_p90,
            self.flip_mean,
            self.flip_p99,
            self.psnr_db,
            self.cube_faces_per_frame,
            self.passes_run,
            self.passes_skipped,
            self.scene,
            self.flip_bubbles_mean,
            self.flip_bubbles_p99,
            self.no_bubbles_ms_median,
            self.frame_ms_spread
        )
    }
}

pub(crate) fn percentile(sorted: &[f64], q: f64) -> f64 {
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i]
}

/// The process's peak resident set (`VmHWM`), bytes; 0 where `/proc` lacks it.
pub fn peak_rss() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        })
        .map_or(0, |kib| kib * 1024)
}

/// Resets the peak resident set to the current one (Linux: `clear_refs` 5), so the next
/// [`peak_rss`] measures one run.
pub fn reset_peak_rss() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// Median frame time of the adaptive policy for each bubble count (the scaling curve).
pub fn scaling(
    context: &GlContext,
    o: &BenchOptions,
    counts: &[usize],
    frames: u32,
) -> Result<Vec<ScalingPoint>, Error> {
    let mut out = Vec::new();
    for &n in counts {
        let opts = BenchOptions {
            bubbles: n,
            frames,
            ..o.clone()
        };
        let adaptive = Config::new(
            format!("adaptive N={n}"),
            ReflectionSettings::preset("adaptive", o.seed_face).expect("preset"),
        );
        reset_peak_rss();
        let mut scene = bench_scene(n)?;
        (scene.render.width, scene.render.height) = (o.width, o.height);
        scene.reflections = adaptive.reflections;
        let groups = crate::reflections::settings::share_groups(
            &scene.bubbles.iter().map(|b| b.center).collect::<Vec<_>>(),
            scene.reflections.share_distance,
        );
        let layered = scene.reflections.capture == framework::render::CaptureMode::Layered;
        let estimate =
            crate::render::memory::MemoryEstimate::first_frame(&scene, groups.len(), layered)
                .total();
        let bench = BenchScene {
            name: "seeded".into(),
            scene,
        };
        let mut m = run_config(context, &opts, &bench, &adaptive, Keep::Times, || {})?;
        m.times.sort_by(f64::total_cmp);
        out.push(ScalingPoint {
            bubbles: n,
            median_ms: percentile(&m.times, 0.5),
            faces: m.counts.0,
            peak_rss: peak_rss(),
            estimate,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests;
