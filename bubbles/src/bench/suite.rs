//! Running the benchmark: every configuration in turn against the reference, with a
//! progress bar, then (optionally) the scaling curve, then the three output files.

use super::{run_config, scaling, score, write_outputs, BenchOptions, Config, Outputs, Row};
use crate::memory::human;
use crate::Error;
use framework::GlContext;

/// Runs `configs` (the reference first), the scaling runs when `with_scaling`, writes
/// `outputs` and prints each row; returns the rows.
pub fn run_suite(
    context: &GlContext,
    o: &BenchOptions,
    configs: &[Config],
    with_scaling: bool,
    outputs: &Outputs,
) -> Result<Vec<Row>, Error> {
    let total = configs.len() as u64 * (o.frames + o.warmup) as u64;
    let bar = indicatif::ProgressBar::new(total);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames  {msg}")
            .expect("a valid template"),
    );
    let mut rows = Vec::new();
    let mut reference = Vec::new();
    for config in configs {
        bar.set_message(config.name.clone());
        let (images, mut row) = run_config(context, o, config, || bar.inc(1))?;
        if config.name == "reference" {
            reference = images.clone();
        }
        score(&mut row, &images, &reference);
        rows.push(row);
    }
    bar.finish_and_clear();
    let extra = if with_scaling {
        scaling_report(context, o)?
    } else {
        String::new()
    };
    write_outputs(outputs, &rows, o, context, &extra)?;
    for r in &rows {
        println!("{}", r.csv());
    }
    print!("{extra}");
    Ok(rows)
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
