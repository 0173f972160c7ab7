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
        for (i, r) in rows.iter().enumerate() {
            let on_front = front.contains(&i);
            let colour = if on_front { RED } else { BLUE };
            chart.draw_series(std::iter::once(Circle::new(
                (r.frame_ms_median, r.flip_bubbles_mean),
                4,
                colour.filled(),
            )))?;
            chart.draw_series(std::iter::once(Text::new(
                r.config.clone(),
                (r.frame_ms_median, r.flip_bubbles_mean),
                ("sans-serif", 12).into_font().color(&BLACK),
            )))?;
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
