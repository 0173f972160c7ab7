//! Running the benchmark: for each scene, every configuration and its floor, `repeats`
//! times in rotated order, scored against the reference; then (optionally) the scaling
//! curve and the per-pass breakdown; then the three output files.

use super::{
    bubble_masks, describe_targets, pass_breakdown, percentile, run_config, scaling, score,
    write_outputs, BenchOptions, BenchScene, Config, Keep, Outputs, Reference, Row,
};
use crate::render::memory::human;
use crate::Error;
use framework::GlContext;

/// The rows every run has, whatever `--configs` keeps: the error's zero and the time's
/// floor.
pub const ALWAYS_RUN: [&str; 2] = ["reference", "no-bubbles"];

/// One row being measured: its configuration, and its times from each timed repeat.
struct Job {
    config: Config,
    row: Option<Row>,
    times: Vec<Vec<f64>>,
}

impl Job {
    /// The reference runs once: its frames score every row, and its time is nobody's
    /// choice.
    fn runs_in(&self, repeat: u32) -> bool {
        repeat == 0 || self.config.name != "reference"
    }
}

/// Runs `configs` (the reference first) on every scene, the scaling runs when
/// `with_scaling`, writes `outputs`, and prints what it runs, each scene's table and the
/// verdicts; returns the rows.
pub fn run_suite(
    context: &GlContext,
    o: &BenchOptions,
    scenes: &[BenchScene],
    configs: &[Config],
    with_scaling: bool,
    outputs: &Outputs,
) -> Result<Vec<Row>, Error> {
    let frames: u64 = configs
        .iter()
        .map(|c| {
            let runs = if c.name == "reference" { 1 } else { o.repeats };
            (o.frames + o.warmup_for(c)) as u64 * runs as u64
        })
        .sum();
    println!("{}", header(o, scenes, configs));
    let bar = indicatif::ProgressBar::new(scenes.len() as u64 * frames);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames, {eta} left  {msg}")
            .expect("a valid template"),
    );
    let mut rows = Vec::new();
    let mut notes = String::new();
    for bench in scenes {
        let (scene_rows, coverage) = run_scene(context, o, bench, configs, &bar)?;
        bar.suspend(|| print!("{}", terminal_table(bench, coverage, &scene_rows)));
        notes.push_str(&format!(
            "Scene `{}`: {} bubbles; the bubbles cover {:.1} % of the image (mean over the reference's frames).\n\n",
            bench.name,
            bench.scene.bubbles.len(),
            100.0 * coverage
        ));
        rows.extend(scene_rows);
        bar.set_message(format!("{} · the per-pass breakdown", bench.name));
        notes.push_str(&breakdown(context, o, bench, configs)?);
    }
    bar.finish_and_clear();
    if with_scaling {
        notes.push_str(&scaling_report(context, o)?);
    }
    write_outputs(outputs, &rows, o, context, &notes)?;
    println!("{}\n", describe_targets(&rows));
    Ok(rows)
}

/// What the run will do, in a line or two.
fn header(o: &BenchOptions, scenes: &[BenchScene], configs: &[Config]) -> String {
    let names: Vec<&str> = scenes.iter().map(|s| s.name.as_str()).collect();
    format!(
        "bubbles bench: {} rows on {} ({}), {}x{}; {} warm-up frames ({} for rows without \
         history), then {} timed; {} repeats in rotated order.\n\
         Error: mean and p99 FLIP over the bubbles' pixels against `reference`. \
         Time: median ms, and its ratio to `no-bubbles` (the same frames without bubbles).",
        configs.len(),
        if names.len() == 1 {
            "one scene"
        } else {
            "the scenes"
        },
        names.join(", "),
        o.width,
        o.height,
        o.warmup,
        o.warmup.min(super::NO_HISTORY_WARMUP),
        o.frames,
        o.repeats
    )
}

/// One scene's rows as an aligned table for the terminal, fastest first.
fn terminal_table(bench: &BenchScene, coverage: f64, rows: &[Row]) -> String {
    let mut sorted: Vec<&Row> = rows.iter().collect();
    sorted.sort_by(|a, b| a.frame_ms_median.total_cmp(&b.frame_ms_median));
    let number = |v: f64, digits: usize| {
        if v.is_finite() {
            format!("{v:.digits$}")
        } else {
            "-".into()
        }
    };
    let mut t = format!(
        "\nscene {} ({} bubbles over {:.1} % of the pixels)\n{:<28} {:>9} {:>12} {:>12} {:>11} {:>12} {:>8}\n",
        bench.name,
        bench.scene.bubbles.len(),
        100.0 * coverage,
        "row",
        "ms",
        "x no-bubbles",
        "bubble mean",
        "bubble p99",
        "faces/frame",
        "spread"
    );
    for r in sorted {
        let marker = if r.config == super::report::DEFAULT_ROW {
            "*"
        } else {
            " "
        };
        t.push_str(&format!(
            "{marker}{:<27} {:>9} {:>12} {:>12} {:>11} {:>12} {:>8}\n",
            r.config,
            number(r.frame_ms_median, 1),
            number(r.frame_ms_median / r.no_bubbles_ms_median, 2),
            number(r.flip_bubbles_mean, 4),
            number(r.flip_bubbles_p99, 3),
            number(r.cube_faces_per_frame, 1),
            r.spread_text()
        ));
    }
    t.push_str("(* the default; - not scored: another look, or no bubbles)\n");
    t
}

/// Every configuration of one scene. Repeat 0 runs the reference first (its frames
/// score the others) and keeps each row's frames and backdrops to score it — work the
/// other repeats do not do, so with more than one repeat its times are not kept, but
/// for the reference, which runs in repeat 0 alone. Every repeat starts at a different
/// place in the list.
fn run_scene(
    context: &GlContext,
    o: &BenchOptions,
    bench: &BenchScene,
    configs: &[Config],
    bar: &indicatif::ProgressBar,
) -> Result<(Vec<Row>, f64), Error> {
    let mut jobs: Vec<Job> = configs
        .iter()
        .map(|c| Job {
            config: c.clone(),
            row: None,
            times: Vec::new(),
        })
        .collect();
    let reference_at = jobs
        .iter()
        .position(|j| j.config.name == "reference")
        .ok_or_else(|| Error::Input("bench: the configurations lack `reference`".into()))?;
    let mut reference = None;
    let n = jobs.len();
    for repeat in 0..o.repeats {
        let start = reference_at + repeat as usize * n / o.repeats as usize;
        for k in 0..n {
            let job = &mut jobs[(start + k) % n];
            if !job.runs_in(repeat) {
                continue;
            }
            bar.set_message(format!(
                "{} · {} · repeat {}",
                bench.name,
                job.config.name,
                repeat + 1
            ));
            let keep = match (repeat, job.config.scored()) {
                (0, true) => Keep::ImagesAndBackdrops,
                (0, false) => Keep::Images,
                _ => Keep::Times,
            };
            let m = run_config(context, o, bench, &job.config, keep, || bar.inc(1))?;
            if repeat == 0 {
                if job.config.name == "reference" {
                    reference = Some(Reference::of(&m));
                }
                let reference = reference.as_ref().expect("the reference runs first");
                job.row = Some(scored_row(bench, &job.config, &m, reference)?);
            }
            if repeat > 0 || o.repeats == 1 || !job.runs_in(1) {
                job.times.push(m.times);
            }
        }
    }
    let coverage = reference.as_ref().map_or(0.0, Reference::coverage);
    let floor = jobs
        .iter()
        .find(|j| j.config.name == "no-bubbles")
        .map_or(f64::NAN, |j| summarise(&j.times).0);
    let rows = jobs
        .into_iter()
        .map(|job| {
            let mut row = job.row.expect("scored in repeat 0");
            let (median, p90, spread) = summarise(&job.times);
            (row.frame_ms_median, row.frame_ms_p90, row.frame_ms_spread) = (median, p90, spread);
            row.no_bubbles_ms_median = floor;
            row
        })
        .collect();
    Ok((rows, coverage))
}

/// The row of `config`'s first run `m`, its error scored against `reference` (a row of
/// another look, or without bubbles, has no error: its difference is not one).
fn scored_row(
    bench: &BenchScene,
    config: &Config,
    m: &super::Measured,
    reference: &Reference,
) -> Result<Row, Error> {
    let mut row = Row {
        config: config.name.clone(),
        frame_ms_median: 0.0,
        frame_ms_p90: 0.0,
        flip_mean: f64::NAN,
        flip_p99: f64::NAN,
        psnr_db: f64::NAN,
        cube_faces_per_frame: m.counts.0,
        passes_run: m.counts.1,
        passes_skipped: m.counts.2,
        scene: bench.name.clone(),
        flip_bubbles_mean: f64::NAN,
        flip_bubbles_p99: f64::NAN,
        no_bubbles_ms_median: f64::NAN,
        frame_ms_spread: 0.0,
    };
    if config.scored() {
        score(&mut row, &m.images, &bubble_masks(m), reference)?;
    }
    Ok(row)
}

/// The rows whose time the report breaks down by pass.
const BROKEN_DOWN: [&str; 3] = ["seed", super::report::DEFAULT_ROW, "no-reflections"];

/// A Markdown table: GPU ms per frame of each kind of pass, for the rows of
/// [`BROKEN_DOWN`] that ran.
fn breakdown(
    context: &GlContext,
    o: &BenchOptions,
    bench: &BenchScene,
    configs: &[Config],
) -> Result<String, Error> {
    let chosen: Vec<&Config> = BROKEN_DOWN
        .iter()
        .filter_map(|name| configs.iter().find(|c| c.name == *name))
        .collect();
    if chosen.is_empty() {
        return Ok(String::new());
    }
    let mut columns = Vec::new();
    for config in &chosen {
        columns.push(pass_breakdown(context, o, bench, config)?);
    }
    let mut kinds: Vec<String> = Vec::new();
    for column in &columns {
        for (kind, _) in column {
            if !kinds.contains(kind) {
                kinds.push(kind.clone());
            }
        }
    }
    let mut md = format!(
        "### Where the time goes, scene `{}` (ms per frame by pass, wall clock between glFinishes)\n\n| pass |",
        bench.name
    );
    for config in &chosen {
        md.push_str(&format!(" {} |", config.name));
    }
    md.push_str(&format!("\n|---|{}\n", "---|".repeat(chosen.len())));
    let mut totals = vec![0.0; chosen.len()];
    for kind in &kinds {
        md.push_str(&format!("| {kind} |"));
        for (i, column) in columns.iter().enumerate() {
            let ms = column
                .iter()
                .find(|(k, _)| k == kind)
                .map_or(0.0, |(_, ms)| *ms);
            if !kind.ends_with("(estimated)") {
                totals[i] += ms;
            }
            md.push_str(&format!(" {ms:.2} |"));
        }
        md.push('\n');
    }
    md.push_str("| **all passes** |");
    for t in totals {
        md.push_str(&format!(" **{t:.2}** |"));
    }
    md.push_str(
        "\n\nRows marked *(estimated)* are the adaptive schedule's cost model \
         (`capture_cost.rs`), from the same frames' counts, next to the measured passes: \
         `capture probe` against its estimate, the other passes' sum against the main view's; \
         not in the total.\n\n",
    );
    Ok(md)
}

/// Median and p90 over all frames of all repeats, and the range of the per-repeat
/// medians over the median (NaN from one timed repeat: no spread to see).
fn summarise(repeats: &[Vec<f64>]) -> (f64, f64, f64) {
    let mut all: Vec<f64> = repeats.iter().flatten().copied().collect();
    all.sort_by(f64::total_cmp);
    let medians: Vec<f64> = repeats
        .iter()
        .map(|r| {
            let mut r = r.clone();
            r.sort_by(f64::total_cmp);
            percentile(&r, 0.5)
        })
        .collect();
    let median = percentile(&all, 0.5);
    let lo = medians.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = medians.iter().copied().fold(0.0, f64::max);
    let spread = if repeats.len() > 1 {
        (hi - lo) / median
    } else {
        f64::NAN
    };
    (median, percentile(&all, 0.9), spread)
}

/// The adaptive policy at 4, 16, 64 and 256 bubbles, then 5000: frame time, faces, the
/// GPU memory estimate and the process's peak RSS, as a Markdown section.
fn scaling_report(context: &GlContext, o: &BenchOptions) -> Result<String, Error> {
    let mut extra = String::from(
        "## Scaling of the adaptive policy\n\n| bubbles | median ms | faces/frame | GPU memory estimate, first frame | peak RSS of the process |\n|---|---|---|---|---|\n",
    );
    for p in scaling(context, o, &[4, 16, 64, 256], o.frames.min(30))? {
        extra.push_str(&format!(
            "| {} | {:.2} | {:.1} | {} | {} |\n",
            p.bubbles,
            p.median_ms,
            p.faces,
            human(p.estimate),
            human(p.peak_rss)
        ));
    }
    let start = std::time::Instant::now();
    let big = scaling(context, o, &[5000], 2)?;
    extra.push_str(&format!(
        "\n5000 bubbles (adaptive): {:.0} ms median frame over 2 frames; {:.1} s in all including the setup and the first captures; peak RSS of the process {}; GPU memory estimate {}.\n",
        big[0].median_ms,
        start.elapsed().as_secs_f64(),
        human(big[0].peak_rss),
        human(big[0].estimate),
    ));
    Ok(extra)
}
