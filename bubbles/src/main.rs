//! `bubbles`: the desktop demo, and the headless renderer (`render`, `figures`,
//! `gradient`). Exit status 0 on success, 2 on bad usage or input, with one line
//! `error: …` that names the file.
//!
//! Over 400 lines on purpose: the whole command line — every subcommand's options and
//! the function that runs it — reads in one file; the work itself is in the library.

use bubbles::cli::demo::{Demo, DemoConfig};
use bubbles::cli::scene::{self, Scene};
use bubbles::cli::settings::{self, Overrides};
use bubbles::physics::noise::NoiseVariant;
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use bubbles::{physics::gradient, physics::thin_film, render::memory, Error};
use clap::{Args, Parser, Subcommand};
use framework::output_file::{commit_all, OutputFile};
use framework::render::{Antialias, CaptureMode};
use framework::{BackendChoice, HeadlessContext, SourceDir};
use std::path::{Path, PathBuf};

#[derive(Parser)]
#[command(
    name = "bubbles",
    version,
    about = "Soap bubbles with dynamic reflections (EDAN35 2014, in Rust)",
    // The window's options belong to the window: `bubbles --mode noise render …` is an
    // error, not an option silently ignored.
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    scene: SceneArgs,
    /// Render mode: radial, noise, cubemap, final, underwater or physical.
    #[arg(long)]
    mode: Option<RenderMode>,
    /// Close the window after this many frames.
    #[arg(long)]
    exit_after: Option<u64>,
    /// Write the last frame here when the window closes.
    #[arg(long)]
    screenshot: Option<PathBuf>,
    /// Resize the window through these sizes, WxH,WxH,… (tests; 0x0 is a minimise).
    #[arg(long, hide = true, value_parser = parse_sizes)]
    resize_script: Option<Sizes>,
}

/// A list of window sizes (one flag value, not repeated flags).
#[derive(Clone, Debug)]
struct Sizes(Vec<(u32, u32)>);

fn parse_sizes(s: &str) -> Result<Sizes, String> {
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

#[derive(Subcommand)]
enum Command {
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
struct BenchArgs {
    /// A small run (smoke test): the seeded scene alone, 4 bubbles, 160x90, 6 frames, 2 repeats.
    #[arg(long)]
    quick: bool,
    /// Number of bubbles of the seeded scene (default 16; 1 ..= 100000).
    #[arg(long)]
    bubbles: Option<i64>,
    /// Bench this scene file alone (default: the seeded scene, then assets/scenes/bench-busy.toml; --quick: the seeded one).
    #[arg(long)]
    scene: Option<PathBuf>,
    /// How many times every row runs, each time in a rotated order (default 3; quick 2; 1 ..= 100).
    #[arg(long)]
    repeats: Option<i64>,
    /// Timed frames per configuration (default 120; 1 ..= 100000).
    #[arg(long = "bench-frames")]
    frames: Option<i64>,
    /// Untimed frames before them (default 4; quick 2; 0 ..= 100000): 120 or so measures
    /// the steady state of schedules that keep maps from frame to frame.
    #[arg(long = "warmup-frames")]
    warmup: Option<i64>,
    /// Image width (default 640).
    #[arg(long)]
    width: Option<i64>,
    /// Image height (default 360).
    #[arg(long)]
    height: Option<i64>,
    /// Also measure the adaptive policy at 4, 16, 64 and 256 bubbles, and 5000.
    #[arg(long)]
    scaling: bool,
    /// Run only these configurations (comma-separated names; `reference` always runs).
    #[arg(long, value_delimiter = ',')]
    configs: Vec<String>,
    /// GPU memory each configuration may plan to use (e.g. 2GiB).
    #[arg(long)]
    memory_budget: Option<String>,
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    backend: BackendChoice,
    /// Folder for results.csv, pareto.png and report.md.
    #[arg(long)]
    out_dir: PathBuf,
}

/// Scene selection and the overrides every rendering command honours. Each value is
/// checked with the scene file's rules (`bubbles/src/settings.rs`).
#[derive(Args, Clone)]
struct SceneArgs {
    /// Scene file (TOML); default: the shipped assets/scenes/default.toml.
    #[arg(long)]
    scene: Option<PathBuf>,
    /// Image width, 1 ..= 16384.
    #[arg(long)]
    width: Option<i64>,
    /// Image height, 1 ..= 16384.
    #[arg(long)]
    height: Option<i64>,
    /// Time of the last frame, seconds (0 ..= 1e9).
    #[arg(long)]
    time: Option<f64>,
    /// Frames to simulate, 1/60 s apart, ending at --time (1 ..= 100000).
    #[arg(long)]
    frames: Option<i64>,
    /// Noise function: webgl-noise or mcewan2011.
    #[arg(long)]
    noise: Option<NoiseVariant>,
    /// Reflection preset: every-frame, reference, off or adaptive.
    #[arg(long)]
    reflections: Option<String>,
    /// Cube-map capture: six-passes or layered (one pass for all faces; the same image).
    #[arg(long)]
    capture: Option<CaptureMode>,
    /// Anti-aliasing of the output: none or fxaa (default: fxaa in the window, none headless).
    #[arg(long)]
    antialias: Option<Antialias>,
    /// Move the whole scene by X,Y,Z (precision far from the origin).
    #[arg(long, value_parser = parse_offset, allow_hyphen_values = true)]
    world_offset: Option<[f64; 3]>,
    /// GPU memory the frame may plan to use, e.g. 512MiB or 4GiB (default 2GiB).
    #[arg(long)]
    memory_budget: Option<String>,
    /// Read shaders from this folder instead of the copy in the binary (F6 reloads
    /// them in the window); also `$FRAMEWORK_SHADERS`.
    #[arg(long)]
    shader_dir: Option<PathBuf>,
}

fn parse_offset(s: &str) -> Result<[f64; 3], String> {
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
struct RenderArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Render mode: radial, noise, cubemap, final, underwater or physical.
    #[arg(long)]
    mode: Option<RenderMode>,
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    backend: BackendChoice,
    /// Output PNG.
    #[arg(long)]
    out: PathBuf,
    /// Print what the frame graph ran and skipped, cube faces and draw calls.
    #[arg(long)]
    stats: bool,
}

#[derive(Args)]
struct FiguresArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    backend: BackendChoice,
    /// Folder for fig3-radial.png … fig7-underwater.png.
    #[arg(long)]
    out_dir: PathBuf,
}

#[derive(Args)]
struct GradientArgs {
    /// Output PNG of the report's 1D gradient (exposure-normalised, sRGB).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Also write the gradient's linear, un-normalised colours as CSV.
    #[arg(long, requires = "out")]
    csv: Option<PathBuf>,
    /// Output PNG of the physical mode's 2D reflectance table R(thickness, cos θ)
    /// (clamped, sRGB; thickness left to right, grazing at the top).
    #[arg(long)]
    lut: Option<PathBuf>,
    /// Also write the table as CSV `thickness_nm,cos_theta,r,g,b` (linear, white-balanced).
    #[arg(long)]
    lut_csv: Option<PathBuf>,
}

impl SceneArgs {
    /// The resolved scene: defaults, the file, then these flags (and `mode`).
    fn load(&self, mode: Option<RenderMode>, default_preset: &str) -> Result<Scene, Error> {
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
    fn shader_dir(&self) -> Result<SourceDir, Error> {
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

/// Headless runs keep the report's scheme (every cube map every frame) unless the scene
/// or the command line says otherwise; the golden images were made with it.
const HEADLESS_PRESET: &str = "every-frame";

/// Runs `frames` frames ending at `time`, with a progress bar on a terminal for long runs.
fn simulate(app: &mut BubblesApp, frames: u32, time: f64) -> Result<image::RgbaImage, Error> {
    let bar = if frames > 60 {
        indicatif::ProgressBar::new(frames as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let image = app.simulate_with(frames, time, || bar.inc(1));
    bar.finish_and_clear();
    image
}

fn render(args: &RenderArgs) -> Result<(), Error> {
    let scene = args.scene.load(args.mode, HEADLESS_PRESET)?;
    let out = OutputFile::check(&args.out)?;
    let shaders = args.scene.shader_dir()?;
    let context = HeadlessContext::new(args.backend)?;
    let (frames, time) = (scene.render.frames, scene.render.time);
    let mut app = BubblesApp::with_shader_dir(&context, scene, shaders)?;
    let image = simulate(&mut app, frames, time)?;
    out.write_png(&image)?;
    let s = app.stats();
    println!(
        "{}: wrote {} ({} cube faces, {} bubble draws, {} draw calls in the last frame)",
        context.backend().name(),
        args.out.display(),
        s.cube_faces,
        s.bubble_draws,
        s.draw_calls
    );
    if args.stats {
        let plan = app.frame_report();
        println!("reflections: {}", app.reflections());
        println!("cube capture: {}", app.capture_mode().name());
        println!("passes run ({}): {}", plan.ran.len(), plan.ran.join(", "));
        let skipped: Vec<String> = plan
            .skipped
            .iter()
            .map(|(n, why)| format!("{n} ({why:?})"))
            .collect();
        println!("passes skipped ({}): {}", skipped.len(), skipped.join(", "));
        println!("cube faces rendered: {}", s.cube_faces);
        if s.faces_relit + s.faces_recomposited > 0 {
            println!(
                "  on kept G-buffers: {} re-lit, {} re-composited ({} with a G-buffer pass)",
                s.faces_relit, s.faces_recomposited, s.faces_geometry
            );
        }
        println!(
            "draw calls: {} ({} of bubbles)",
            s.draw_calls, s.bubble_draws
        );
        println!("render targets allocated: {}", app.allocated_targets());
        let memory = app.memory_estimate();
        println!(
            "memory: estimated {} at start ({} of it content) of the {} budget; peak RSS {}",
            memory::human(memory.total()),
            memory::human(memory.content()),
            memory::human(app.scene.render.memory_budget),
            peak_rss().map_or("unknown".into(), memory::human)
        );
    }
    Ok(())
}

/// The process's peak resident memory (`VmHWM` of `/proc/self/status`), where Linux
/// gives it.
fn peak_rss() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// The file name of a mode's figure.
fn figure_name(mode: RenderMode) -> String {
    format!("fig{}-{}.png", mode.figure(), mode.name())
}

/// Runs `command` with `dir` made if needed (an existing non-folder is refused by the
/// output checks); when the command fails, a folder it made is removed again if it is
/// still empty, so a refused run leaves nothing behind.
fn in_output_dir<T>(dir: &Path, command: impl FnOnce() -> Result<T, Error>) -> Result<T, Error> {
    let existed = std::fs::symlink_metadata(dir).is_ok();
    std::fs::create_dir_all(dir).map_err(|source| Error::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let result = command();
    if result.is_err() && !existed {
        let _ = std::fs::remove_dir(dir);
    }
    result
}

fn figures(args: &FiguresArgs) -> Result<(), Error> {
    let scene = args.scene.load(None, HEADLESS_PRESET)?;
    in_output_dir(&args.out_dir, || write_figures(args, scene))
}

fn write_figures(args: &FiguresArgs, scene: Scene) -> Result<(), Error> {
    let outputs = RenderMode::ALL
        .iter()
        .map(|&m| OutputFile::check(&args.out_dir.join(figure_name(m))))
        .collect::<framework::Result<Vec<_>>>()?;
    let shaders = args.scene.shader_dir()?;
    let context = HeadlessContext::new(args.backend)?;
    let (frames, time) = (scene.render.frames, scene.render.time);
    let mut app = BubblesApp::with_shader_dir(&context, scene, shaders)?;
    let mut staged = Vec::new();
    for (mode, out) in RenderMode::ALL.into_iter().zip(&outputs) {
        app.set_mode(mode);
        staged.push(out.stage_png(&simulate(&mut app, frames, time)?)?);
    }
    commit_all(staged)?;
    for out in &outputs {
        println!("wrote {}", out.path().display());
    }
    Ok(())
}

fn gradient(args: &GradientArgs) -> Result<(), Error> {
    use bubbles::physics::film_table::{self, FilmTable};
    if args.out.is_none() && args.lut.is_none() && args.lut_csv.is_none() {
        return Err(Error::Input(
            "nothing to write: give --out (the gradient) and/or --lut / --lut-csv (the table)"
                .into(),
        ));
    }
    let check = |p: &Option<PathBuf>| p.as_deref().map(OutputFile::check).transpose();
    let (png, csv, lut, lut_csv) = (
        check(&args.out)?,
        check(&args.csv)?,
        check(&args.lut)?,
        check(&args.lut_csv)?,
    );
    let all: Vec<&OutputFile> = [&png, &csv, &lut, &lut_csv].into_iter().flatten().collect();
    framework::output_file::check_distinct(&all)?;
    let film = thin_film::FilmColour::new();
    let mut staged = Vec::new();
    if let Some(png) = &png {
        staged.push(png.stage_png(&gradient::image(&film))?);
    }
    if let Some(csv) = &csv {
        staged.push(csv.stage(gradient::csv_text(&film).as_bytes())?);
    }
    if lut.is_some() || lut_csv.is_some() {
        let table = FilmTable::compute(&film);
        if let Some(lut) = &lut {
            staged.push(lut.stage_png(&table.image())?);
        }
        if let Some(csv) = &lut_csv {
            staged.push(csv.stage(table.csv_text().as_bytes())?);
        }
    }
    commit_all(staged)?;
    if let Some(png) = &png {
        println!(
            "wrote {} ({}x{}, 0..{} nm, exposure x{:.2})",
            png.path().display(),
            gradient::WIDTH,
            gradient::HEIGHT,
            gradient::MAX_THICKNESS_NM,
            gradient::exposure(&gradient::texels(&film))
        );
    }
    for out in [&csv, &lut, &lut_csv].into_iter().flatten() {
        println!("wrote {}", out.path().display());
    }
    if lut.is_some() || lut_csv.is_some() {
        println!(
            "reflectance table: {}x{} (0..{} nm by cos θ 0..1)",
            film_table::THICKNESS_TEXELS,
            film_table::COS_TEXELS,
            gradient::MAX_THICKNESS_NM
        );
    }
    Ok(())
}

fn bench(args: &BenchArgs) -> Result<(), Error> {
    use bubbles::bench::{self as b, BenchOptions};
    use scene::{check_integer, limits};
    let flag = |name: &'static str| move |m: String| Error::Input(format!("--{name}: {m}"));
    let mut o = if args.quick {
        BenchOptions::quick()
    } else {
        BenchOptions::full()
    };
    if let Some(n) = args.bubbles {
        if args.scene.is_some() {
            return Err(Error::Input(
                "--bubbles sets the seeded scene's count; a --scene file has its own bubbles"
                    .into(),
            ));
        }
        o.bubbles = check_integer(n, (1, 100_000)).map_err(flag("bubbles"))? as usize;
    }
    if let Some(r) = args.repeats {
        o.repeats = check_integer(r, (1, 100)).map_err(flag("repeats"))?;
    }
    let scenes = match &args.scene {
        Some(path) => vec![b::BenchScene {
            name: path
                .file_stem()
                .map_or("scene".into(), |s| s.to_string_lossy().into_owned()),
            scene: scene::load(path)?,
        }],
        None => {
            let mut scenes = vec![b::BenchScene {
                name: "seeded".into(),
                scene: b::bench_scene(o.bubbles)?,
            }];
            // The smoke test keeps to the seeded scene; `--quick --scene FILE` runs another.
            if !args.quick {
                scenes.push(b::BenchScene {
                    name: "busy".into(),
                    scene: scene::load_busy()?,
                });
            }
            scenes
        }
    };
    if let Some(f) = args.frames {
        o.frames = check_integer(f, limits::FRAMES).map_err(flag("bench-frames"))?;
    }
    if let Some(w) = args.warmup {
        o.warmup = check_integer(w, (0, limits::FRAMES.1)).map_err(flag("warmup-frames"))?;
    }
    if let Some(w) = args.width {
        o.width = check_integer(w, limits::IMAGE_SIZE).map_err(flag("width"))?;
    }
    if let Some(h) = args.height {
        o.height = check_integer(h, limits::IMAGE_SIZE).map_err(flag("height"))?;
    }
    if let Some(m) = &args.memory_budget {
        o.memory_budget = scene::parse_memory_size(m).map_err(flag("memory-budget"))?;
    }
    let mut configs = b::configs(&o);
    if !args.configs.is_empty() {
        let known: Vec<String> = configs.iter().map(|c| c.name.clone()).collect();
        if let Some(bad) = args.configs.iter().find(|n| !known.contains(n)) {
            return Err(Error::Input(format!(
                "--configs: unknown configuration '{}' (known: {})",
                framework::input_file::excerpt(bad),
                known.join(", ")
            )));
        }
        configs.retain(|c| c.name == "reference" || args.configs.contains(&c.name));
    }
    in_output_dir(&args.out_dir, || run_bench(args, &o, &scenes, &configs))
}

fn run_bench(
    args: &BenchArgs,
    o: &bubbles::bench::BenchOptions,
    scenes: &[bubbles::bench::BenchScene],
    configs: &[bubbles::bench::Config],
) -> Result<(), Error> {
    use bubbles::bench as b;
    let outputs = ["results.csv", "report.md", "pareto.png"]
        .map(|f| OutputFile::check(&args.out_dir.join(f)));
    let [csv, md, png] = outputs;
    let outputs = b::Outputs {
        csv: csv?,
        report: md?,
        plot: png?,
    };
    let context = HeadlessContext::new(args.backend)?;
    let rows = b::run_suite(&context, o, scenes, configs, args.scaling, &outputs)?;
    println!("{}", b::describe_targets(&rows));
    println!(
        "wrote {}/results.csv, report.md, pareto.png",
        args.out_dir.display()
    );
    Ok(())
}

fn demo(cli: &Cli) -> Result<(), Error> {
    // The demo's defaults: reflections at a fraction of the report's cost, and the
    // physical film (headless rendering keeps the report's `final`, so the figures and
    // goldens stay the port's).
    let mut scene = cli.scene.load(cli.mode, "adaptive")?;
    if cli.mode.is_none() && !scene.mode_from_file {
        scene.render.mode = RenderMode::Physical;
    }
    scene.render.antialias.get_or_insert(Antialias::Fxaa);
    let screenshot = cli
        .screenshot
        .as_deref()
        .map(OutputFile::check)
        .transpose()?;
    let shaders = cli.scene.shader_dir()?;
    let options = framework::window::WindowOptions {
        title: "Bubbles".into(),
        size: (scene.render.width, scene.render.height),
        vsync: true,
        max_frames: cli.exit_after,
        resize_script: cli.resize_script.clone().map(|s| s.0).unwrap_or_default(),
    };
    let config = DemoConfig {
        scene,
        shaders,
        screenshot_dir: Path::new(".").to_path_buf(),
        final_screenshot: screenshot,
    };
    let report = framework::window::run::<Demo>(options, config)?;
    println!(
        "rendered {} frames; render targets made for {} sizes; {} GL errors",
        report.frames, report.targets_created, report.gl_errors
    );
    Ok(())
}

fn main() {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    if let Err(e) = framework::output_file::clean_up_on_signal() {
        log::warn!("{e}: an interrupted run may leave temporary files");
    }
    let cli = Cli::parse();
    let result = match &cli.command {
        None => demo(&cli),
        Some(Command::Render(args)) => render(args),
        Some(Command::Figures(args)) => figures(args),
        Some(Command::Gradient(args)) => gradient(args),
        Some(Command::Bench(args)) => bench(args),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(2);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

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
