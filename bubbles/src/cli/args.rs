//! The command line: every subcommand and its options (clap's derive). Each subcommand
//! accepts only the options it honours; the window's own go before any subcommand.
//!
//! clap turns doc comments into help text, so the help is each item's documentation
//! (`bubbles --help`, `bubbles render --help`) and the lint for it is off here.
#![allow(missing_docs)]

use crate::cli::scene::{self, Scene};
use crate::cli::settings::{self, Overrides};
use crate::physics::noise::NoiseVariant;
use crate::render::mode::RenderMode;
use crate::Error;
use clap::{Args, Parser, Subcommand};
use framework::render::{Antialias, CaptureMode};
use framework::{BackendChoice, SourceDir};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "bubbles",
    version,
    about = "Soap bubbles with dynamic reflections (EDAN35 2014, in Rust)",
    // The window's options belong to the window: `bubbles --mode noise render …` is an
    // error, not an option silently ignored.
    args_conflicts_with_subcommands = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Render mode: radial, noise, cubemap, final, underwater or physical.
    #[arg(long)]
    pub mode: Option<RenderMode>,
    /// Close the window after this many frames.
    #[arg(long)]
    pub exit_after: Option<u64>,
    /// Write the last frame here when the window closes (without the panel).
    #[arg(long)]
    pub screenshot: Option<PathBuf>,
    /// Write the last frame the panel was drawn over here when the window closes.
    #[arg(long, value_name = "FILE")]
    pub screenshot_ui: Option<PathBuf>,
    /// Hold the window at this frame rate by what the adaptive reflections capture
    /// each frame (0: capture the schedule's share of the frame, as headless)
    /// [default: 30].
    #[arg(long, value_name = "FPS", value_parser = parse_fps, allow_negative_numbers = true)]
    pub target_fps: Option<f32>,
    /// Start with the panel closed (F1 opens it).
    #[arg(long)]
    pub no_panel: bool,
    /// Where the panel's Save (Ctrl+S) writes the running scene [default: bubbles-saved.toml].
    #[arg(long, value_name = "FILE")]
    pub save_to: Option<PathBuf>,
    /// Resize the window through these sizes, WxH,WxH,… (tests; 0x0 is a minimise).
    #[arg(long, hide = true, value_parser = parse_sizes)]
    pub resize_script: Option<Sizes>,
}

/// A list of window sizes (one flag value, not repeated flags).
#[derive(Clone, Debug)]
pub struct Sizes(pub Vec<(u32, u32)>);

pub fn parse_sizes(s: &str) -> Result<Sizes, String> {
    s.split(',')
        .map(|p| {
            let bad = || format!("'{}' is not WxH", framework::input_file::excerpt(p));
            let (w, h) = p.split_once('x').ok_or_else(bad)?;
            let n = |v: &str| v.trim().parse::<u32>().map_err(|_| bad());
            Ok((n(w)?, n(h)?))
        })
        .collect::<Result<Vec<_>, String>>()
        .map(Sizes)
}

/// The window's frame-rate target when none is given.
pub const DEFAULT_TARGET_FPS: f32 = 30.0;

/// A frame-rate target: 0 (none) ..= 1000 frames a second (`--target-fps`).
pub fn parse_fps(s: &str) -> Result<f32, String> {
    let typed = framework::input_file::excerpt(s);
    let fps = s.trim().parse::<f32>().map_err(|_| refused_fps(&typed))?;
    checked_fps(fps).map_err(|_| refused_fps(&typed))
}

/// `fps` if it is a frame-rate target, 0 (none) ..= 1000 (the panel's field too).
pub fn checked_fps(fps: f32) -> Result<f32, String> {
    match (0.0..=1000.0).contains(&fps) {
        true => Ok(fps),
        false => Err(refused_fps(&fps.to_string())),
    }
}

fn refused_fps(typed: &str) -> String {
    format!("'{typed}' is not a frame rate from 0 (none) to 1000")
}

#[derive(Subcommand)]
pub enum Command {
    /// Render the scene headless into a PNG.
    Render(RenderArgs),
    /// Regenerate the report's figures 3–7 (one PNG per render mode).
    Figures(FiguresArgs),
    /// Build the thin-film colour gradient (the report's figure 2) from physics.
    Gradient(GradientArgs),
    /// Measure frame time against image error for every reflection knob.
    Bench(BenchArgs),
}

#[derive(Args)]
pub struct BenchArgs {
    /// A small run (smoke test): the seeded scene alone, 4 bubbles, 160x90, 6 frames, 2 repeats.
    #[arg(long)]
    pub quick: bool,
    /// Number of bubbles of the seeded scene (default 16; 1 ..= 100000).
    #[arg(long)]
    pub bubbles: Option<i64>,
    /// Bench this scene file alone (default: the seeded scene, then assets/scenes/bench-busy.toml; --quick: the seeded one).
    #[arg(long)]
    pub scene: Option<PathBuf>,
    /// How many times every row runs, each time in a rotated order (default 2; quick 2; 1 ..= 100).
    #[arg(long)]
    pub repeats: Option<i64>,
    /// Timed frames per configuration (default 12; quick 6; 1 ..= 100000).
    #[arg(long = "bench-frames")]
    pub frames: Option<i64>,
    /// Untimed frames before them (default 116: the steady state of schedules that keep
    /// maps from frame to frame; rows without history warm up 4 at most; quick 2;
    /// 0 ..= 100000).
    #[arg(long = "warmup-frames")]
    pub warmup: Option<i64>,
    /// Image width (default 640).
    #[arg(long)]
    pub width: Option<i64>,
    /// Image height (default 360).
    #[arg(long)]
    pub height: Option<i64>,
    /// Also measure the adaptive policy at 4, 16, 64 and 256 bubbles, and 5000.
    #[arg(long)]
    pub scaling: bool,
    /// Run these configurations (comma-separated names, or `all`; `reference` and `no-bubbles` always run; default: reference, no-bubbles, seed, no-reflections, adaptive, adaptive-unlimited).
    #[arg(long, value_delimiter = ',')]
    pub configs: Vec<String>,
    /// GPU memory each configuration may plan to use (e.g. 2GiB).
    #[arg(long)]
    pub memory_budget: Option<String>,
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    pub backend: BackendChoice,
    /// Folder for results.csv, pareto.png and report.md.
    #[arg(long)]
    pub out_dir: PathBuf,
}

/// Scene selection and the overrides every rendering command honours. Each value is
/// checked with the scene file's rules (`bubbles/src/settings.rs`).
#[derive(Args, Clone)]
pub struct SceneArgs {
    /// Scene file (TOML); default: the shipped assets/scenes/default.toml.
    #[arg(long)]
    pub scene: Option<PathBuf>,
    /// Image width, 1 ..= 16384.
    #[arg(long)]
    pub width: Option<i64>,
    /// Image height, 1 ..= 16384.
    #[arg(long)]
    pub height: Option<i64>,
    /// Time of the last frame, seconds (0 ..= 1e9).
    #[arg(long)]
    pub time: Option<f64>,
    /// Frames to simulate, 1/60 s apart, ending at --time (1 ..= 100000).
    #[arg(long)]
    pub frames: Option<i64>,
    /// Noise function: webgl-noise or mcewan2011.
    #[arg(long)]
    pub noise: Option<NoiseVariant>,
    /// Reflection preset: every-frame, reference, off or adaptive.
    #[arg(long)]
    pub reflections: Option<String>,
    /// Cube-map capture: six-passes or layered (one pass for all faces; the same image).
    #[arg(long)]
    pub capture: Option<CaptureMode>,
    /// Anti-aliasing of the output: none or fxaa (default: fxaa in the window, none headless).
    #[arg(long)]
    pub antialias: Option<Antialias>,
    /// Move the whole scene by X,Y,Z (precision far from the origin).
    #[arg(long, value_parser = parse_offset, allow_hyphen_values = true)]
    pub world_offset: Option<[f64; 3]>,
    /// GPU memory the frame may plan to use, e.g. 512MiB or 4GiB (default 2GiB).
    #[arg(long)]
    pub memory_budget: Option<String>,
    /// Read shaders from this folder instead of the copy in the binary (F6 reloads
    /// them in the window); also `$FRAMEWORK_SHADERS`.
    #[arg(long)]
    pub shader_dir: Option<PathBuf>,
}

pub fn parse_offset(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    let bad = || {
        format!(
            "'{}' is not X,Y,Z (three finite numbers within ±{})",
            framework::input_file::excerpt(s),
            scene::limits::WORLD_OFFSET
        )
    };
    if parts.len() != 3 {
        return Err(bad());
    }
    let mut v = [0.0; 3];
    for (slot, p) in v.iter_mut().zip(parts) {
        *slot = p.trim().parse::<f64>().map_err(|_| bad())?;
    }
    Ok(v)
}

#[derive(Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Render mode: radial, noise, cubemap, final, underwater or physical.
    #[arg(long)]
    pub mode: Option<RenderMode>,
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    pub backend: BackendChoice,
    /// Output PNG; with a frame number in it (`shot-%04d.png`), one PNG a frame, numbered from 0.
    #[arg(long)]
    pub out: PathBuf,
    /// Print what the frame graph ran and skipped, cube faces and draw calls, memory,
    /// and the frame time (median and p95 of the frames after the first).
    #[arg(long)]
    pub stats: bool,
    /// Print the time of each kind of pass, per frame, over the frames after the first:
    /// by the wall clock between glFinishes, and by GL timer queries (both serialise the
    /// frame, so its frame time is higher)
    #[arg(long)]
    pub pass_times: bool,
    /// Write each capture's wall time and counts, and each frame's, to this CSV (for
    /// fitting the adaptive schedule's cost model: docs/reflections.md).
    #[arg(long, value_name = "CSV")]
    pub capture_log: Option<PathBuf>,
}

#[derive(Args)]
pub struct FiguresArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    pub backend: BackendChoice,
    /// Folder for fig3-radial.png … fig7-underwater.png.
    #[arg(long)]
    pub out_dir: PathBuf,
}

#[derive(Args)]
pub struct GradientArgs {
    /// Output PNG of the report's 1D gradient (exposure-normalised, sRGB).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also write the gradient's linear, un-normalised colours as CSV.
    #[arg(long, requires = "out")]
    pub csv: Option<PathBuf>,
    /// Output PNG of the physical mode's 2D reflectance table R(thickness, cos θ)
    /// (clamped, sRGB; thickness left to right, grazing at the top).
    #[arg(long)]
    pub lut: Option<PathBuf>,
    /// Also write the table as CSV `thickness_nm,cos_theta,r,g,b` (linear, white-balanced).
    #[arg(long)]
    pub lut_csv: Option<PathBuf>,
}

impl SceneArgs {
    /// The resolved scene: defaults, the file, then these flags (and `mode`).
    pub fn load(&self, mode: Option<RenderMode>, default_preset: &str) -> Result<Scene, Error> {
        let overrides = Overrides {
            mode,
            width: self.width,
            height: self.height,
            time: self.time,
            frames: self.frames,
            noise: self.noise,
            reflections: self.reflections.clone(),
            capture: self.capture,
            antialias: self.antialias,
            world_offset: self.world_offset,
            memory_budget: self.memory_budget.clone(),
        };
        settings::resolve(self.scene.as_deref(), &overrides, default_preset)
    }

    /// Where shaders come from: `--shader-dir`, `$FRAMEWORK_SHADERS`, or the binary.
    pub fn shader_dir(&self) -> Result<SourceDir, Error> {
        match &self.shader_dir {
            Some(d) if d.is_dir() => Ok(SourceDir::disk(d)),
            Some(d) => Err(Error::Input(format!(
                "--shader-dir {}: not a folder",
                d.display()
            ))),
            None => Ok(framework::shader_dir()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;
    use clap::Parser;

    #[test]
    fn the_command_line_is_well_formed() {
        Cli::command().debug_assert();
        let cli = Cli::try_parse_from(["bubbles", "--resize-script", "1x1,0x0,20x10"]).unwrap();
        assert_eq!(cli.resize_script.unwrap().0, vec![(1, 1), (0, 0), (20, 10)]);
        let cli = Cli::try_parse_from([
            "bubbles",
            "render",
            "--out",
            "x.png",
            "--world-offset",
            "-1,2.5,3e5",
        ])
        .unwrap();
        let Some(Command::Render(r)) = cli.command else {
            panic!("render")
        };
        assert_eq!(r.scene.world_offset, Some([-1.0, 2.5, 3e5]));
        // Options a subcommand does not honour are not accepted.
        for argv in [
            &["bubbles", "bench", "--out-dir", "b", "--mode", "noise"][..],
            &["bubbles", "bench", "--out-dir", "b", "--time", "3"],
            &["bubbles", "figures", "--out-dir", "f", "--mode", "noise"],
            &["bubbles", "gradient", "--out", "g.png", "--width", "0"],
            &["bubbles", "--mode", "noise", "render", "--out", "x.png"],
        ] {
            assert!(Cli::try_parse_from(argv).is_err(), "{argv:?} accepted");
        }
        assert!(Cli::try_parse_from([
            "bubbles",
            "render",
            "--out",
            "x.png",
            "--world-offset",
            "1,2"
        ])
        .is_err());
        assert!(
            Cli::try_parse_from(["bubbles", "render", "--out", "x.png", "--mode", "glossy"])
                .is_err()
        );
    }
}
