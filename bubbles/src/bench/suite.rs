//! Running the benchmark: for each scene, every configuration and its floor, `repeats`
//! times in rotated order, scored against the reference; then (optionally) the scaling
//! curve and the per-pass breakdown; then the three output files.

use super::{
    bubble_masks, pass_breakdown, percentile, run_config, scaling, score, write_outputs,
    BenchOptions, BenchScene, Config, Keep, Outputs, Reference, Row,
};
use crate::render::memory::human;
use crate::Error;
use framework::GlContext;

/// One row being measured: its configuration, and the times of the row and its floor
/// from each repeat.
struct Job {
    config: Config,
    row: Option<Row>,
    times: Vec<Vec<f64>>,
    floor_times: Vec<Vec<f64>>,
}

/// Runs `configs` (the reference first) on every scene, the scaling runs when
/// `with_scaling`, writes `outputs` and prints each row; returns the rows.
pub fn run_suite(
    context: &GlContext,
    o: &BenchOptions,
    scenes: &[BenchScene],
    configs: &[Config],
    with_scaling: bool,
    outputs: &Outputs,
) -> Result<Vec<Row>, Error> {
    let runs_per_repeat = 2 * configs.len() as u64 * (o.frames + o.warmup) as u64;
    let total = scenes.len() as u64 * o.repeats as u64 * runs_per_repeat;
    let bar = indicatif::ProgressBar::new(total);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames  {msg}")
            .expect("a valid template"),
    );
    let mut rows = Vec::new();
    let mut notes = String::new();
    for bench in scenes {
        let (scene_rows, coverage) = run_scene(context, o, bench, configs, &bar)?;
        notes.push_str(&format!(
            "Scene `{}`: {} bubbles; the bubbles cover {:.1} % of the image (mean over the reference's frames).\n\n",
            bench.name,
            bench.scene.bubbles.len(),
            100.0 * coverage
        ));
        rows.extend(scene_rows);
        notes.push_str(&breakdown(context, o, bench, configs)?);
    }
    bar.finish_and_clear();
    if with_scaling {
        notes.push_str(&scaling_report(context, o)?);
    }
    write_outputs(outputs, &rows, o, context, &notes)?;
    for r in &rows {
        println!("{}", r.csv());
    }
    print!("{notes}");
    Ok(rows)
}

/// Every configuration of one scene. Repeat 0 runs the reference first (its frames
/// score the others) and keeps each row's frames and backdrops to score it — work the
/// other repeats do not do, so with more than one repeat its times are not kept; every
/// repeat runs each configuration and then its floor, starting at a different place in
/// the list.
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
            floor_times: Vec::new(),
        })
        .collect();
    let reference_at = jobs
        .iter()
        .position(|j| j.config.name == "reference")
        .ok_or_else(|| Error::Input("bench: the configurations lack `reference`".into()))?;
    let mut reference = None;
    let n = jobs.len();
    for repeat in 0..o.repeats as usize {
        let start = if repeat == 0 {
            reference_at
        } else {
            reference_at + repeat * n / o.repeats as usize
        };
        for k in 0..n {
            let job = &mut jobs[(start + k) % n];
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
            let timed = repeat > 0 || o.repeats == 1;
            let m = run_config(context, o, bench, &job.config, keep, || bar.inc(1))?;
            if repeat == 0 {
                if job.config.name == "reference" {
                    reference = Some(Reference::of(&m));
                }
                let mut row = Row {
                    config: job.config.name.clone(),
                    frame_ms_median: 0.0,
                    frame_ms_p90: 0.0,
                    flip_mean: 0.0,
                    flip_p99: 0.0,
                    psnr_db: 0.0,
                    cube_faces_per_frame: m.counts.0,
                    passes_run: m.counts.1,
                    passes_skipped: m.counts.2,
                    scene: bench.name.clone(),
                    flip_bubbles_mean: 0.0,
                    flip_bubbles_p99: 0.0,
                    floor_ms_median: 0.0,
                    frame_ms_spread: 0.0,
                };
                let reference = reference.as_ref().expect("the reference runs first");
                if job.config.scored() {
                    score(&mut row, &m.images, &bubble_masks(&m), reference)?;
                } else {
                    // A cost row draws another look: its difference from the reference
                    // is not error, and is not reported as such.
                    row.flip_mean = f64::NAN;
                    row.flip_p99 = f64::NAN;
                    row.psnr_db = f64::NAN;
                    row.flip_bubbles_mean = f64::NAN;
                    row.flip_bubbles_p99 = f64::NAN;
                }
                job.row = Some(row);
            }
            let floor = run_config(context, o, bench, &job.config.floor(), Keep::Times, || {
                bar.inc(1)
            })?;
            if timed {
                job.times.push(m.times);
                job.floor_times.push(floor.times);
            }
        }
    }
    let coverage = reference.as_ref().map_or(0.0, Reference::coverage);
    let rows = jobs
        .into_iter()
        .map(|job| {
            let mut row = job.row.expect("scored in repeat 0");
            let (median, p90, spread) = summarise(&job.times);
            (row.frame_ms_median, row.frame_ms_p90, row.frame_ms_spread) = (median, p90, spread);
            row.floor_ms_median = summarise(&job.floor_times).0;
            row
        })
        .collect();
    Ok((rows, coverage))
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
        "### Where the time goes, scene `{}` (GPU ms per frame by pass, GL timer queries)\n\n| pass |",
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
/// medians over the median.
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
    (median, percentile(&all, 0.9), (hi - lo) / median)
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
