//! The benchmark's Pareto plot: frame time against the error over the bubbles' pixels,
//! one panel per scene, one point per configuration, the Pareto front joined by a line.

use crate::bench::{pareto_front, Row};
use plotters::prelude::*;
use plotters::style::FontStyle;

/// The font the plot's text uses (Debian: fonts-dejavu-core).
pub const FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

fn register_font() -> Result<(), String> {
    static REGISTERED: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            let bytes = std::fs::read(FONT)
                .map_err(|e| format!("{FONT}: {e} (apt-get install fonts-dejavu-core)"))?;
            // plotters keeps fonts for the life of the program.
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
                .map_err(|_| format!("{FONT}: not a usable font"))
        })
        .clone()
}

/// One panel's size in pixels.
const PANEL: (u32, u32) = (1000, 600);

/// The scenes of `rows`, in order of first appearance.
fn scenes(rows: &[Row]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for r in rows {
        if !out.contains(&r.scene) {
            out.push(r.scene.clone());
        }
    }
    out
}

/// Draws `rows` into an image, one panel per scene (the caller writes it, see
/// `framework::output_file`).
pub fn pareto_image(rows: &[Row], title: &str) -> Result<image::RgbaImage, String> {
    register_font()?;
    let names = scenes(rows);
    let size = (PANEL.0, PANEL.1 * names.len().max(1) as u32);
    let mut rgb = vec![0u8; (size.0 * size.1 * 3) as usize];
    let mut draw = || -> Result<(), Box<dyn std::error::Error>> {
        let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
        root.fill(&WHITE)?;
        let panels = root.split_evenly((names.len().max(1), 1));
        for (panel, name) in panels.iter().zip(&names) {
            // Cost rows (error not scored) have no place on an error axis.
            let rows: Vec<Row> = rows
                .iter()
                .filter(|r| &r.scene == name && r.flip_bubbles_mean.is_finite())
                .cloned()
                .collect();
            draw_panel(panel, &rows, &format!("{title} — scene {name}"))?;
        }
        root.present()?;
        Ok(())
    };
    draw().map_err(|e| e.to_string())?;
    let rgb = image::RgbImage::from_raw(size.0, size.1, rgb).ok_or("plot buffer size")?;
    Ok(image::DynamicImage::ImageRgb8(rgb).to_rgba8())
}

/// A label's box on the image, pixels: left, top, right, bottom.
type LabelBox = (i32, i32, i32, i32);

/// Where to put `label` beside the point at pixel `p`, within `area` (left, top, right,
/// bottom): the nearest of a fan of offsets — beside the point, then further above and
/// below — whose box overlaps no box in `placed`; the box is added.
fn place_label(
    p: (i32, i32),
    label: &str,
    area: LabelBox,
    placed: &mut Vec<LabelBox>,
) -> (i32, i32) {
    let w = 7 * label.chars().count() as i32;
    let h = 14;
    let boxed = |(dx, dy): (i32, i32)| (p.0 + dx, p.1 + dy, p.0 + dx + w, p.1 + dy + h);
    let fits = |b: &LabelBox| {
        b.0 >= area.0
            && b.1 >= area.1
            && b.2 <= area.2
            && b.3 <= area.3
            && placed
                .iter()
                .all(|o| b.2 <= o.0 || o.2 <= b.0 || b.3 <= o.1 || o.3 <= b.1)
    };
    let mut candidates = Vec::new();
    for step in 0..12 {
        for dy in [-7 - 14 * step, 7 + 14 * step] {
            candidates.push((8, dy));
            candidates.push((-w - 8, dy));
        }
    }
    let offset = candidates
        .iter()
        .copied()
        .find(|c| fits(&boxed(*c)))
        .unwrap_or((8, -7));
    placed.push(boxed(offset));
    offset
}

fn draw_panel(
    root: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
    rows: &[Row],
    title: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    {
        let max_ms = rows.iter().map(|r| r.frame_ms_median).fold(1.0, f64::max) * 1.15;
        let min_ms = rows
            .iter()
            .map(|r| r.frame_ms_median)
            .fold(f64::MAX, f64::min)
            .max(0.1)
            * 0.8;
        let max_err = rows
            .iter()
            .map(|r| r.flip_bubbles_mean)
            .fold(0.005, f64::max)
            * 1.1;
        let mut chart = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d((min_ms..max_ms).log_scale(), 0.0..max_err)?;
        chart
            .configure_mesh()
            .x_desc("median frame time, ms (log)")
            .x_labels(8)
            .y_desc("mean FLIP over the bubbles' pixels")
            .label_style(("sans-serif", 14))
            .draw()?;
        let front = pareto_front(rows);
        let mut line: Vec<(f64, f64)> = front
            .iter()
            .map(|&i| (rows[i].frame_ms_median, rows[i].flip_bubbles_mean))
            .collect();
        line.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(line, RED.stroke_width(2)))?
            .label("Pareto front")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        // Labels placed in pixels, each where it overlaps no label placed before it:
        // the default's first, then by frame time; one set apart from its point gets a
        // leader line.
        let (xs, ys) = chart.plotting_area().get_pixel_range();
        let area = (xs.start, ys.start, xs.end, ys.end);
        let mut placed: Vec<LabelBox> = Vec::new();
        let mut order: Vec<usize> = (0..rows.len()).collect();
        let not_default = |i: usize| rows[i].config != super::report::DEFAULT_ROW;
        order.sort_by(|&a, &b| {
            (not_default(a).cmp(&not_default(b)))
                .then(rows[a].frame_ms_median.total_cmp(&rows[b].frame_ms_median))
        });
        for i in order {
            let r = &rows[i];
            let at = (r.frame_ms_median, r.flip_bubbles_mean);
            let is_default = !not_default(i);
            let (colour, radius) = match (is_default, front.contains(&i)) {
                (true, _) => (GREEN.mix(0.9), 7),
                (false, true) => (RED.mix(1.0), 4),
                (false, false) => (BLUE.mix(1.0), 4),
            };
            let label = if is_default {
                format!("{} (default)", r.config)
            } else {
                r.config.clone()
            };
            let offset = place_label(chart.backend_coord(&at), &label, area, &mut placed);
            let size = if is_default { 15 } else { 12 };
            let end = if offset.0 > 0 {
                offset.0
            } else {
                offset.0 + 7 * label.chars().count() as i32
            };
            let leader = vec![
                (0, 0),
                if offset.1.abs() > 10 {
                    (end, offset.1 + 7)
                } else {
                    (0, 0)
                },
            ];
            chart.draw_series(std::iter::once(
                EmptyElement::at(at)
                    + PathElement::new(leader, BLACK.mix(0.3))
                    + Circle::new((0, 0), radius, colour.filled())
                    + Text::new(
                        label,
                        offset,
                        ("sans-serif", size).into_font().color(&BLACK),
                    ),
            ))?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()?;
    }
    Ok(())
}
