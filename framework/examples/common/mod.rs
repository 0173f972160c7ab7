//! What the examples share: the command line and error reporting.
#![allow(dead_code)]

use framework::{BackendChoice, Result};
use std::path::PathBuf;

/// Flags of the headless examples.
#[derive(clap::Parser, Debug)]
pub struct Args {
    /// GL backend: egl, osmesa or auto (EGL, then OSMesa).
    #[arg(long, default_value = "auto")]
    pub backend: BackendChoice,
    /// Image width in pixels.
    #[arg(long, default_value_t = 640, value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 360, value_parser = clap::value_parser!(u32).range(1..=16384))]
    pub height: u32,
    /// Cube-map face size (cube_capture only).
    #[arg(long, default_value_t = 128, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub size: u32,
    /// Output PNG.
    #[arg(long, default_value = "out.png")]
    pub out: PathBuf,
}

/// Prints `error: …` and exits with status 2 on failure.
pub fn exit_on_error(result: Result<()>) {
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}
