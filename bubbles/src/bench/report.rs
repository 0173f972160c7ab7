//! What the benchmark reports: the Pareto front, the targets line, and the three files
//! (results.csv, report.md, pareto.png), staged together and renamed together.

use super::{plot, BenchOptions, Outputs, Row, CSV_HEADER};
use crate::Error;
use framework::GlContext;

/// The rows no other row beats in both frame time and error.
pub fn pareto_front(rows: &[Row]) -> Vec<usize> {
    (0..rows.len())
        .filter(|&i| {
            !rows.iter().enumerate().any(|(j, r)| {
                j != i
                    && r.frame_ms_median <= rows[i].frame_ms_median
                    && r.flip_mean <= rows[i].flip_mean
                    && (r.frame_ms_median < rows[i].frame_ms_median
                        || r.flip_mean < rows[i].flip_mean)
            })
        })
        .collect()
}

/// What the targets of the issue ask, evaluated on the rows.
#[derive(Clone, Debug)]
pub struct Targets {
    /// The fastest configuration within mean ꟻLIP 0.02 of the reference, and its time.
    pub fastest_within: Option<(String, f64)>,
    /// `seed`'s median frame time.
    pub seed_ms: f64,
    /// `no-reflections`' median frame time.
    pub floor_ms: f64,
}

impl Targets {
    /// Evaluates the rows.
    pub fn of(rows: &[Row]) -> Self {
        let ms = |name: &str| {
            rows.iter()
                .find(|r| r.config == name)
                .map_or(f64::NAN, |r| r.frame_ms_median)
        };
        let fastest_within = rows
            .iter()
            .filter(|r| r.flip_mean <= 0.02 && r.config != "no-reflections")
            .min_by(|a, b| a.frame_ms_median.total_cmp(&b.frame_ms_median))
            .map(|r| (r.config.clone(), r.frame_ms_median));
        Targets {
            fastest_within,
            seed_ms: ms("seed"),
            floor_ms: ms("no-reflections"),
        }
    }

    /// The lines of the report about the targets.
    pub fn describe(&self) -> String {
        if self.seed_ms.is_nan() || self.floor_ms.is_nan() {
            return "The targets need the `seed` and `no-reflections` rows; this run (--configs) \
                    left one out."
                .into();
        }
        match &self.fastest_within {
            Some((name, t)) => {
                let speedup = self.seed_ms / t;
                let floor = t / self.floor_ms;
                format!(
                    "The fastest configuration within mean FLIP 0.02 of `reference` is `{name}`: {t:.2} ms, \
                     {speedup:.1}x faster than `seed` ({:.2} ms; target 5x: {}) and {floor:.2}x the time of \
                     `no-reflections` ({:.2} ms; target within 1.5x: {}).",
                    self.seed_ms,
                    if speedup >= 5.0 { "met" } else { "missed" },
                    self.floor_ms,
                    if floor <= 1.5 { "met" } else { "missed" },
                )
            }
            None => "No configuration is within mean FLIP 0.02 of `reference`.".into(),
        }
    }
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
        "{} bubbles, {}x{}, {} timed frames after {} warm-up frames per configuration, final mode, animated courtyard.\n\n",
        o.bubbles, o.width, o.height, o.frames, o.warmup
    ));
    md.push_str(&format!(
        "Machine: {} logical CPUs; GL_RENDERER `{}`; GL_VERSION `{}`; LP_NUM_THREADS {}; timer queries {} (frame time is wall time with glFinish).\n\n",
        std::thread::available_parallelism().map_or(0, |n| n.get()),
        caps.renderer,
        caps.version,
        std::env::var("LP_NUM_THREADS").unwrap_or_else(|_| "unset".into()),
        if caps.timer_query { "available" } else { "unavailable" },
    ));
    md.push_str("| config | median ms | p90 ms | mean FLIP | p99 FLIP | PSNR dB | faces/frame | passes run | passes skipped | Pareto |\n");
    md.push_str("|---|---|---|---|---|---|---|---|---|---|\n");
    for (i, r) in rows.iter().enumerate() {
        md.push_str(&format!(
            "| {} | {:.2} | {:.2} | {:.4} | {:.4} | {:.1} | {:.1} | {:.1} | {:.1} | {} |\n",
            r.config,
            r.frame_ms_median,
            r.frame_ms_p90,
            r.flip_mean,
            r.flip_p99,
            r.psnr_db,
            r.cube_faces_per_frame,
            r.passes_run,
            r.passes_skipped,
            if front.contains(&i) { "yes" } else { "" }
        ));
    }
    md.push('\n');
    md.push_str(&Targets::of(rows).describe());
    md.push_str("\n\n");
    md.push_str(extra);
    let md = outputs.report.stage(md.as_bytes())?;
    let plot = plot::pareto_image(
        rows,
        &format!(
            "{} bubbles, {}x{}: frame time against error",
            o.bubbles, o.width, o.height
        ),
    )
    .map_err(|e| Error::Input(format!("{}: {e}", outputs.plot.path().display())))?;
    let plot = outputs.plot.stage_png(&plot)?;
    // All three are staged before any is renamed: a failure leaves none half-written.
    framework::output_file::commit_all(vec![csv, md, plot])?;
    Ok(())
}
