//! What the benchmark reports: the Pareto front, the targets line, and the three files
//! (results.csv, report.md, pareto.png), staged together and renamed together.

use super::{plot, BenchOptions, Outputs, Row, CSV_HEADER};
use crate::Error;
use framework::GlContext;

/// The rows no other row beats in both frame time and bubble-pixel error (rows of one
/// scene; cost rows, whose error is not scored, take no part).
pub fn pareto_front(rows: &[Row]) -> Vec<usize> {
    (0..rows.len())
        .filter(|&i| rows[i].flip_bubbles_mean.is_finite())
        .filter(|&i| {
            !rows.iter().enumerate().any(|(j, r)| {
                j != i
                    && r.scene == rows[i].scene
                    && r.frame_ms_median <= rows[i].frame_ms_median
                    && r.flip_bubbles_mean <= rows[i].flip_bubbles_mean
                    && (r.frame_ms_median < rows[i].frame_ms_median
                        || r.flip_bubbles_mean < rows[i].flip_bubbles_mean)
            })
        })
        .collect()
}

/// The bubble-pixel error a row must stay within to count as accurate.
pub const MAX_BUBBLE_MEAN: f64 = 0.02;
/// … and its 99th percentile.
pub const MAX_BUBBLE_P99: f64 = 0.2;
/// How much faster than `seed` the fastest accurate row must be.
pub const MIN_SPEEDUP: f64 = 10.0;
/// The most the default's frame may cost over the frame without bubbles.
pub const MAX_DEFAULT_OVER_NO_BUBBLES: f64 = 2.0;
/// The most `no-reflections` (maps captured once) may cost over it.
pub const MAX_NO_REFLECTIONS_OVER_NO_BUBBLES: f64 = 1.3;
/// The row of the demo's default (the `adaptive` preset).
pub const DEFAULT_ROW: &str = "adaptive";

/// What the targets ask, evaluated on one scene's rows.
#[derive(Clone, Debug)]
pub struct Targets {
    /// The scene.
    pub scene: String,
    /// The frame without bubbles, ms (NaN when that row did not run).
    pub no_bubbles_ms: f64,
    /// `seed`'s median frame time (NaN when it did not run).
    pub seed_ms: f64,
    /// The fastest configuration within the bubble-pixel bounds: name, ms.
    pub fastest_within: Option<(String, f64)>,
    /// The default's row: ms, bubble mean, bubble p99.
    pub default: Option<(f64, f64, f64)>,
    /// `no-reflections`' ms.
    pub no_reflections_ms: Option<f64>,
}

impl Targets {
    /// Evaluates the rows of each scene.
    pub fn of(rows: &[Row]) -> Vec<Targets> {
        scenes_of(rows)
            .into_iter()
            .map(|scene| {
                let rows: Vec<&Row> = rows.iter().filter(|r| r.scene == scene).collect();
                let ms_of = |name: &str| {
                    rows.iter()
                        .find(|r| r.config == name)
                        .map(|r| r.frame_ms_median)
                };
                let fastest_within = rows
                    .iter()
                    .filter(|r| is_candidate(r))
                    .min_by(|a, b| a.frame_ms_median.total_cmp(&b.frame_ms_median))
                    .map(|r| (r.config.clone(), r.frame_ms_median));
                let default = rows
                    .iter()
                    .find(|r| r.config == DEFAULT_ROW)
                    .map(|r| (r.frame_ms_median, r.flip_bubbles_mean, r.flip_bubbles_p99));
                Targets {
                    scene: scene.into(),
                    no_bubbles_ms: ms_of("no-bubbles").unwrap_or(f64::NAN),
                    seed_ms: ms_of("seed").unwrap_or(f64::NAN),
                    fastest_within,
                    default,
                    no_reflections_ms: ms_of("no-reflections"),
                }
            })
            .collect()
    }

    /// The lines of the report about the targets.
    pub fn describe(&self) -> String {
        let verdict = |ok: bool| if ok { "met" } else { "missed" };
        let floor = self.no_bubbles_ms;
        let mut text = format!(
            "Scene `{}`: the frame without bubbles {floor:.2} ms.",
            self.scene
        );
        if let Some((t, mean, p99)) = self.default {
            text.push_str(&format!(
                " The default (`{DEFAULT_ROW}`): {t:.2} ms, {:.2}x no-bubbles (target <= \
                 {MAX_DEFAULT_OVER_NO_BUBBLES}x: {}); bubble-pixel mean {mean:.4} (bound \
                 {MAX_BUBBLE_MEAN}: {}), p99 {p99:.3} (bound {MAX_BUBBLE_P99}: {}).",
                t / floor,
                verdict(t / floor <= MAX_DEFAULT_OVER_NO_BUBBLES),
                verdict(mean <= MAX_BUBBLE_MEAN),
                verdict(p99 <= MAX_BUBBLE_P99),
            ));
        }
        if let Some(t) = self.no_reflections_ms {
            text.push_str(&format!(
                " `no-reflections`: {t:.2} ms, {:.2}x no-bubbles (target <= \
                 {MAX_NO_REFLECTIONS_OVER_NO_BUBBLES}x: {}).",
                t / floor,
                verdict(t / floor <= MAX_NO_REFLECTIONS_OVER_NO_BUBBLES)
            ));
        }
        match &self.fastest_within {
            Some((name, t)) if self.seed_ms.is_finite() => text.push_str(&format!(
                " The fastest row within the bubble-pixel bounds: `{name}`, {t:.2} ms, \
                 {:.2}x no-bubbles and {:.1}x faster than `seed` ({:.2} ms; target \
                 {MIN_SPEEDUP}x: {}).",
                t / floor,
                self.seed_ms / t,
                self.seed_ms,
                verdict(self.seed_ms / t >= MIN_SPEEDUP),
            )),
            Some((name, t)) => text.push_str(&format!(
                " The fastest row within the bubble-pixel bounds: `{name}`, {t:.2} ms, \
                 {:.2}x no-bubbles (the speed-up over `seed` needs that row; this run \
                 (--configs) left it out).",
                t / floor
            )),
            None => text.push_str(&format!(
                " No row has bubble-pixel mean FLIP <= {MAX_BUBBLE_MEAN} and p99 <= {MAX_BUBBLE_P99}."
            )),
        }
        if floor.is_nan() {
            text.push_str(" (`no-bubbles` did not run: no ratio to the floor.)");
        }
        text
    }
}

/// Every scene's target lines, the line across scenes, and what the cost rows cost
/// against the default.
pub fn describe_targets(rows: &[Row]) -> String {
    let mut lines: Vec<String> = Targets::of(rows).iter().map(Targets::describe).collect();
    lines.extend(across_scenes(rows));
    lines.extend(look_costs(rows));
    lines.join("\n\n")
}

/// The scenes of a run, in the order of their first rows.
fn scenes_of(rows: &[Row]) -> Vec<&str> {
    let mut scenes: Vec<&str> = Vec::new();
    for r in rows {
        if !scenes.contains(&r.scene.as_str()) {
            scenes.push(&r.scene);
        }
    }
    scenes
}

/// Whether a row can be the targets' answer: within both bubble-pixel bounds, and not
/// one of the anchors (`reference` is the error's zero, `no-reflections` the look without
/// live maps; `no-bubbles` has no error to be within).
fn is_candidate(r: &Row) -> bool {
    r.flip_bubbles_mean <= MAX_BUBBLE_MEAN
        && r.flip_bubbles_p99 <= MAX_BUBBLE_P99
        && !matches!(r.config.as_str(), "reference" | "no-reflections")
}

/// A demo's default is one configuration for every scene, so the per-scene "fastest
/// within the bounds" can name a row that misses the bounds on another scene. This line
/// keeps the configurations within the bounds on every scene of the run and names the
/// fastest of them on each scene (no weighting of one scene's milliseconds against
/// another's). `None` for a run of one scene.
pub fn across_scenes(rows: &[Row]) -> Option<String> {
    let scenes = scenes_of(rows);
    if scenes.len() < 2 {
        return None;
    }
    let find =
        |scene: &str, config: &str| rows.iter().find(|r| r.scene == scene && r.config == config);
    let mut everywhere: Vec<&str> = Vec::new();
    for r in rows {
        let name = r.config.as_str();
        if !everywhere.contains(&name)
            && scenes
                .iter()
                .all(|s| find(s, name).is_some_and(is_candidate))
        {
            everywhere.push(name);
        }
    }
    if everywhere.is_empty() {
        return Some(format!(
            "Across scenes: no configuration is within the bubble-pixel bounds on every scene ({}).",
            scenes.join(", ")
        ));
    }
    let fastest: Vec<String> = scenes
        .iter()
        .map(|s| {
            let best = everywhere
                .iter()
                .filter_map(|c| find(s, c))
                .min_by(|a, b| a.frame_ms_median.total_cmp(&b.frame_ms_median))
                .expect("every listed configuration has a row on every scene");
            format!(
                "on `{s}` `{}` ({:.2} ms)",
                best.config, best.frame_ms_median
            )
        })
        .collect();
    let listed: Vec<String> = everywhere.iter().map(|c| format!("`{c}`")).collect();
    Some(format!(
        "Across scenes (a default is one configuration for all of them): within the bubble-pixel bounds on every scene: {}. The fastest of those {}.",
        listed.join(", "),
        fastest.join(", ")
    ))
}

/// The cost rows against the default row of the same scene, as ratios of one run.
pub fn look_costs(rows: &[Row]) -> Vec<String> {
    let mut out = Vec::new();
    for (suffix, what, bound) in [
        ("-physical", "the physical film", 1.2),
        ("-fxaa", "FXAA", 1.15),
    ] {
        for r in rows
            .iter()
            .filter(|r| r.config == format!("{DEFAULT_ROW}{suffix}"))
        {
            let Some(base) = rows
                .iter()
                .find(|b| b.scene == r.scene && b.config == DEFAULT_ROW)
            else {
                continue;
            };
            let ratio = r.frame_ms_median / base.frame_ms_median;
            out.push(format!(
                "Scene {}: {what} costs {ratio:.2}x the default's frame ({:.2} ms against {:.2} ms; bound {bound}x: {}).",
                r.scene,
                r.frame_ms_median,
                base.frame_ms_median,
                if ratio <= bound { "met" } else { "missed" }
            ));
        }
    }
    out
}

/// Writes `results.csv`, `report.md` and `pareto.png` into `dir`.
pub fn write_outputs(
    outputs: &Outputs,
    rows: &[Row],
    o: &BenchOptions,
    context: &GlContext,
    extra: &str,
) -> Result<(), Error> {
    let mut csv = String::from(CSV_HEADER);
    csv.push('\n');
    for r in rows {
        csv.push_str(&r.csv());
        csv.push('\n');
    }
    let csv = outputs.csv.stage(csv.as_bytes())?;

    let caps = context.caps();
    let front = pareto_front(rows);
    let mut md = String::new();
    md.push_str("# Bubbles benchmark\n\n");
    md.push_str(&format!(
        "{}x{}, {} timed frames from t = {:.2} s after {} warm-up frames per configuration ({} for those whose frames have no history: no bubbles, or every face captured every frame), each row run {} times in rotated order (the reference once); final mode, animated courtyard. Errors against `reference` over the whole image and over the bubbles' pixels; times against `no-bubbles`, the same frames without the bubbles (see `bubbles/src/bench/mod.rs`).\n\n",
        o.width, o.height, o.frames, o.first_timed_frame(), o.warmup, o.warmup.min(super::NO_HISTORY_WARMUP), o.repeats
    ));
    md.push_str(&format!(
        "Machine: {} logical CPUs; GL_RENDERER `{}`; GL_VERSION `{}`; LP_NUM_THREADS {}; timer queries {} (frame time is wall time with glFinish).\n\n",
        std::thread::available_parallelism().map_or(0, |n| n.get()),
        caps.renderer,
        caps.version,
        std::env::var("LP_NUM_THREADS").unwrap_or_else(|_| "unset".into()),
        if caps.timer_query { "available" } else { "unavailable" },
    ));
    md.push_str("| scene | config | median ms | spread | x no-bubbles | bubble mean FLIP | bubble p99 FLIP | image mean FLIP | image p99 FLIP | PSNR dB | faces/frame | passes run | Pareto |\n");
    md.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (i, r) in rows.iter().enumerate() {
        md.push_str(&format!(
            "| {} | {} | {:.2} | {} | {:.2} | {:.4} | {:.3} | {:.4} | {:.4} | {:.1} | {:.1} | {:.1} | {} |\n",
            r.scene,
            r.config,
            r.frame_ms_median,
            r.spread_text(),
            r.frame_ms_median / r.no_bubbles_ms_median,
            r.flip_bubbles_mean,
            r.flip_bubbles_p99,
            r.flip_mean,
            r.flip_p99,
            r.psnr_db,
            r.cube_faces_per_frame,
            r.passes_run,
            if front.contains(&i) { "yes" } else { "" }
        ));
    }
    md.push('\n');
    md.push_str(&describe_targets(rows));
    md.push_str("\n\n");
    md.push_str(extra);
    let md = outputs.report.stage(md.as_bytes())?;
    let plot = plot::pareto_image(
        rows,
        &format!("{}x{}: frame time against bubble error", o.width, o.height),
    )
    .map_err(|e| Error::Input(format!("{}: {e}", outputs.plot.path().display())))?;
    let plot = outputs.plot.stage_png(&plot)?;
    // All three are staged before any is renamed: a failure leaves none half-written.
    framework::output_file::commit_all(vec![csv, md, plot])?;
    Ok(())
}
