//! The wall time of each capture, for fitting the cost model (`capture_cost.rs`):
//! `bubbles render --capture-log FILE.csv` writes one row a capture and one a frame.
//!
//! Each capture is bracketed by `glFinish`, so its time is its own work: llvmpipe bins a
//! pass's draws and runs them when something forces it, and without the finishes a
//! capture's work lands in whatever comes next. The finishes serialise the frame, so
//! a logged run is a little slower than an unlogged one; the fit uses the ratios. The
//! frame's row gives its wall time, and the main view's counts the model prices it by;
//! the main view's cost is the frame's time less its captures'.

use std::fmt::Write;

/// One capture: what it drew and how long it took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CaptureTiming {
    /// Texels on a face's side.
    pub face_size: u32,
    /// Faces captured.
    pub faces: u32,
    /// Views of the scene's nodes and lights drawn into them.
    pub scene_views: u32,
    /// Views of other bubbles drawn into them.
    pub bubble_views: u32,
    /// Lights that reach the probe (the composite shades each at every texel they
    /// reach).
    pub lights: u32,
    /// Faces rendered from their G-buffer up.
    pub full: u32,
    /// Faces re-lit on their kept G-buffer.
    pub relit: u32,
    /// Faces only re-composited.
    pub recomposited: u32,
    /// Wall time between the finishes, ms.
    pub ms: f64,
}

/// One frame: its wall time, the main view's counts and its captures.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameTiming {
    /// The frame's number in the run, from 0.
    pub frame: u32,
    /// Its wall time (from the end of the frame before, both finished), ms.
    pub wall_ms: f64,
    /// The main view's pixels.
    pub pixels: u32,
    /// Views drawn into the main view (`FrameStats::main_view_draws`).
    pub main_view_draws: u32,
    /// The bubbles' summed share of the screen.
    pub bubble_coverage: f32,
    /// The lights within reach of the eye.
    pub lights: u32,
    /// The captures, in the order they ran.
    pub captures: Vec<CaptureTiming>,
}

/// The CSV header of [`to_csv`].
pub const CSV_HEADER: &str = "frame,row,wall_ms,pixels,main_view_draws,bubble_coverage,\
face_size,faces,scene_views,bubble_views,lights,full,relit,recomposited,ms";

/// The frames as CSV: a `frame` row each, then a `capture` row for each capture.
pub fn to_csv(frames: &[FrameTiming]) -> String {
    let mut out = String::from(CSV_HEADER);
    out.push('\n');
    for f in frames {
        let _ = writeln!(
            out,
            "{},frame,{:.3},{},{},{:.5},,,,,{},,,,",
            f.frame, f.wall_ms, f.pixels, f.main_view_draws, f.bubble_coverage, f.lights
        );
        for c in &f.captures {
            let _ = writeln!(
                out,
                "{},capture,,,,,{},{},{},{},{},{},{},{},{:.3}",
                f.frame,
                c.face_size,
                c.faces,
                c.scene_views,
                c.bubble_views,
                c.lights,
                c.full,
                c.relit,
                c.recomposited,
                c.ms
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_has_the_headers_columns() {
        let capture = CaptureTiming {
            face_size: 64,
            faces: 6,
            scene_views: 100,
            bubble_views: 12,
            lights: 4,
            full: 6,
            relit: 0,
            recomposited: 0,
            ms: 5.25,
        };
        let frames = [FrameTiming {
            frame: 3,
            wall_ms: 80.0,
            pixels: 57_600,
            main_view_draws: 40,
            bubble_coverage: 0.2,
            lights: 4,
            captures: vec![capture, capture],
        }];
        let csv = to_csv(&frames);
        let columns = CSV_HEADER.split(',').count();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 4);
        assert!(
            lines.iter().all(|l| l.split(',').count() == columns),
            "{csv}"
        );
        assert!(lines[2].starts_with("3,capture,") && lines[2].ends_with(",6,0,0,5.250"));
    }
}
