//! `bubbles bench`: frame time against image error for every reflection knob.
//!
//! A deterministic animated scene (seeded bubble layout, the moving courtyard) is
//! rendered for F frames by each configuration. Warm-up frames come first and are not
//! timed (llvmpipe compiles shaders on first use; the first captures fill the maps).
//! Frame time is wall time with `glFinish`. Each frame is compared with the same frame
//! of the `reference` configuration (the report's scheme at 512² faces): mean and 99th
//! percentile ꟻLIP and PSNR, averaged over the frames.

mod configs;
pub mod plot;
mod report;
mod suite;

pub use configs::{bench_scene, configs};
pub use report::{pareto_front, write_outputs, Targets};
pub use suite::run_suite;

use crate::app::{BubblesApp, Output};
use crate::reflections::ReflectionSettings;
use crate::scene;
use crate::Error;
use framework::metrics::image_error;
use framework::GlContext;
use std::time::Instant;

/// What to run.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// Number of bubbles.
    pub bubbles: usize,
    /// Timed frames per configuration.
    pub frames: u32,
    /// Untimed warm-up frames per configuration.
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

impl BenchOptions {
    /// The full benchmark: 16 bubbles, 640×360, 120 frames.
    pub fn full() -> Self {
        BenchOptions {
            bubbles: 16,
            frames: 120,
            warmup: 4,
            width: 640,
            height: 360,
            reference_face: 512,
            seed_face: 128,
            memory_budget: scene::limits::DEFAULT_MEMORY_BUDGET,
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
        }
    }
}

/// One configuration: a name and its reflection settings.
#[derive(Clone, Debug)]
pub struct Config {
    /// The row name.
    pub name: String,
    /// How reflections are captured.
    pub reflections: ReflectionSettings,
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
    /// Frame-plan passes run per frame, mean.
    pub passes_run: f64,
    /// Frame-plan passes skipped per frame, mean.
    pub passes_skipped: f64,
}

/// The CSV header of `results.csv`.
pub const CSV_HEADER: &str = "config,frame_ms_median,frame_ms_p90,flip_mean,flip_p99,psnr_db,cube_faces_per_frame,passes_run,passes_skipped";

impl Row {
    /// The row as CSV.
    pub fn csv(&self) -> String {
        format!(
            "{},{:.3},{:.3},{:.5},{:.5},{:.2},{:.2},{:.2},{:.2}",
            self.config,
            self.frame_ms_median,
            self.frame_ms_p90,
            self.flip_mean,
            self.flip_p99,
            self.psnr_db,
            self.cube_faces_per_frame,
            self.passes_run,
            self.passes_skipped
        )
    }
}

fn percentile(sorted: &[f64], q: f64) -> f64 {
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i]
}

/// Renders the frames of one configuration; returns the images and the row's timing
/// and counts (errors filled in later).
pub fn run_config(
    context: &GlContext,
    o: &BenchOptions,
    config: &Config,
    mut tick: impl FnMut(),
) -> Result<(Vec<image::RgbaImage>, Row), Error> {
    let mut scene = bench_scene(o.bubbles, o.width, o.height)?;
    scene.reflections = config.reflections;
    scene.render.memory_budget = o.memory_budget;
    let mut app = BubblesApp::new(context, scene)?;
    let t0 = 2.0;
    for k in 0..o.warmup {
        app.set_time(t0 - (o.warmup - k) as f64 / 60.0);
        app.render(Output::Image)?;
        app.finish();
        tick();
    }
    let (mut times, mut images) = (Vec::new(), Vec::new());
    let (mut faces, mut run, mut skipped) = (0u64, 0u64, 0u64);
    for k in 0..o.frames {
        app.set_time(t0 + k as f64 / 60.0);
        let start = Instant::now();
        app.render(Output::Image)?;
        app.finish();
        times.push(start.elapsed().as_secs_f64() * 1000.0);
        let s = app.stats();
        (faces, run, skipped) = (
            faces + s.cube_faces as u64,
            run + s.passes_run as u64,
            skipped + s.passes_skipped as u64,
        );
        images.push(app.read_image()?);
        tick();
    }
    times.sort_by(f64::total_cmp);
    let n = o.frames as f64;
    Ok((
        images,
        Row {
            config: config.name.clone(),
            frame_ms_median: percentile(&times, 0.5),
            frame_ms_p90: percentile(&times, 0.9),
            flip_mean: 0.0,
            flip_p99: 0.0,
            psnr_db: 0.0,
            cube_faces_per_frame: faces as f64 / n,
            passes_run: run as f64 / n,
            passes_skipped: skipped as f64 / n,
        },
    ))
}

/// Fills in a row's errors against the reference frames.
pub fn score(row: &mut Row, images: &[image::RgbaImage], reference: &[image::RgbaImage]) {
    let (mut mean, mut p99, mut psnr) = (0.0, 0.0, 0.0);
    for (a, b) in reference.iter().zip(images) {
        let e = image_error(a, b);
        mean += e.flip_mean as f64;
        p99 += e.flip_p99 as f64;
        psnr += e.psnr_db.min(100.0);
    }
    let n = images.len().max(1) as f64;
    (row.flip_mean, row.flip_p99, row.psnr_db) = (mean / n, p99 / n, psnr / n);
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
        let adaptive = Config {
            name: format!("adaptive N={n}"),
            reflections: ReflectionSettings::preset("adaptive", o.seed_face).expect("preset"),
        };
        reset_peak_rss();
        let mut scene = bench_scene(n, o.width, o.height)?;
        scene.reflections = adaptive.reflections;
        let groups = crate::reflections::share_groups(
            &scene.bubbles.iter().map(|b| b.center).collect::<Vec<_>>(),
            scene.reflections.share_distance,
        );
        let layered = scene.reflections.capture == framework::render::CaptureMode::Layered;
        let estimate =
            crate::memory::MemoryEstimate::first_frame(&scene, groups.len(), layered).total();
        let (_, row) = run_config(context, &opts, &adaptive, || {})?;
        out.push(ScalingPoint {
            bubbles: n,
            median_ms: row.frame_ms_median,
            faces: row.cube_faces_per_frame,
            peak_rss: peak_rss(),
            estimate,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use framework::render::CaptureMode;

    fn row(name: &str, ms: f64, flip: f64) -> Row {
        Row {
            config: name.into(),
            frame_ms_median: ms,
            frame_ms_p90: ms,
            flip_mean: flip,
            flip_p99: flip,
            psnr_db: 40.0,
            cube_faces_per_frame: 0.0,
            passes_run: 0.0,
            passes_skipped: 0.0,
        }
    }

    #[test]
    fn targets_are_judged_only_with_their_anchors() {
        let full = [
            row("seed", 700.0, 0.003),
            row("no-reflections", 50.0, 0.03),
            row("fast", 60.0, 0.01),
        ];
        let text = Targets::of(&full).describe();
        assert!(text.contains("`fast`: 60.00 ms, 11.7x faster"), "{text}");
        assert!(
            text.contains("target 5x: met") && text.contains("1.5x: met"),
            "{text}"
        );
        let partial = Targets::of(&full[1..]).describe();
        assert!(
            partial.contains("left one out") && !partial.contains("NaN"),
            "{partial}"
        );
    }

    #[test]
    fn pareto_front_keeps_the_undominated() {
        let rows = [
            row("a", 10.0, 0.0),
            row("b", 5.0, 0.01),
            row("c", 6.0, 0.02),
            row("d", 1.0, 0.1),
        ];
        assert_eq!(pareto_front(&rows), vec![0, 1, 3]);
    }

    #[test]
    fn configs_have_unique_names_and_the_three_anchors() {
        let c = configs(&BenchOptions::full());
        let names: std::collections::HashSet<_> = c.iter().map(|c| c.name.clone()).collect();
        assert_eq!(names.len(), c.len());
        for anchor in ["reference", "seed", "no-reflections"] {
            assert!(names.contains(anchor));
        }
        // Only the `-layered` rows change the capture; each has its six-pass twin.
        for config in &c {
            let layered = config.reflections.capture == CaptureMode::Layered;
            assert_eq!(
                layered,
                config.name.ends_with("-layered"),
                "{}",
                config.name
            );
            if let Some(twin) = config.name.strip_suffix("-layered") {
                let six = c.iter().find(|t| t.name == twin).expect("a twin");
                assert_eq!(
                    ReflectionSettings {
                        capture: CaptureMode::SixPasses,
                        ..config.reflections
                    },
                    six.reflections
                );
            }
        }
        assert_eq!(
            CSV_HEADER.split(',').count(),
            row("x", 1.0, 0.0).csv().split(',').count()
        );
    }

    #[test]
    fn the_scene_is_deterministic() {
        let a = bench_scene(16, 64, 36).unwrap();
        let b = bench_scene(16, 64, 36).unwrap();
        assert_eq!(a.bubbles, b.bubbles);
        assert_eq!(a.bubbles.len(), 16);
    }
}
