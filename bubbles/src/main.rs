//! `bubbles`: the desktop demo, and the headless renderer (`render`, `figures`,
//! `gradient`). Exit status 0 on success, 2 on bad usage or input, with one line
//! `error: …` that names the file.

use bubbles::app::BubblesApp;
use bubbles::demo::{Demo, DemoConfig};
use bubbles::mode::RenderMode;
use bubbles::noise::NoiseVariant;
use bubbles::scene::{self, Scene};
use bubbles::{gradient, thin_film, Error};
use clap::{Args, Parser, Subcommand};
use framework::render::CaptureMode;
use framework::{image_io, BackendChoice, HeadlessContext};
use std::path::{Path, PathBuf};

#[derive(Parser)]
#[command(
    name = "bubbles",
    version,
    about = "Soap bubbles with dynamic reflections (EDAN35 2014, in Rust)"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    scene: SceneArgs,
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
            let (w, h) = p
                .split_once('x')
                .ok_or_else(|| format!("'{p}' is not WxH"))?;
            let n = |v: &str| {
                v.trim()
                    .parse::<u32>()
                    .map_err(|_| format!("'{p}' is not WxH"))
            };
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
    /// A small run (smoke test): 4 bubbles, 160x90, 6 frames.
    #[arg(long)]
    quick: bool,
    /// Number of bubbles (default 16).
    #[arg(long)]
    bubbles: Option<usize>,
    /// Timed frames per configuration (default 120).
    #[arg(long = "bench-frames")]
    frames: Option<u32>,
    /// Also measure the adaptive policy at 4, 16, 64 and 256 bubbles, and 2000.
    #[arg(long)]
    scaling: bool,
    /// Run only these configurations (comma-separated names; `reference` always runs).
    #[arg(long, value_delimiter = ',')]
    configs: Vec<String>,
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    backend: BackendChoice,
    /// Folder for results.csv, pareto.png and report.md.
    #[arg(long)]
    out_dir: PathBuf,
}

/// Scene selection and overrides shared by all rendering commands.
#[derive(Args, Clone)]
struct SceneArgs {
    /// Scene file (TOML); default: assets/scenes/default.toml.
    #[arg(long, global = true)]
    scene: Option<PathBuf>,
    /// Render mode: radial, noise, cubemap, final or underwater.
    #[arg(long, global = true)]
    mode: Option<RenderMode>,
    /// Image width.
    #[arg(long, global = true)]
    width: Option<u32>,
    /// Image height.
    #[arg(long, global = true)]
    height: Option<u32>,
    /// Time of the last frame, seconds.
    #[arg(long, global = true)]
    time: Option<f64>,
    /// Frames to simulate, 1/60 s apart, ending at --time.
    #[arg(long, global = true)]
    frames: Option<u32>,
    /// Noise function: webgl-noise or mcewan2011.
    #[arg(long, global = true)]
    noise: Option<NoiseVariant>,
    /// Reflection preset: every-frame, reference, off or adaptive.
    #[arg(long, global = true)]
    reflections: Option<String>,
    /// Cube-map capture: six-passes or layered (one pass for all faces; the same image).
    #[arg(long, global = true)]
    capture: Option<CaptureMode>,
    /// Move the whole scene by X,Y,Z (precision far from the origin).
    #[arg(long, global = true, value_parser = parse_offset, allow_hyphen_values = true)]
    world_offset: Option<[f64; 3]>,
}

fn parse_offset(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    let bad = || format!("'{s}' is not X,Y,Z (three finite numbers within ±1e12)");
    if parts.len() != 3 {
        return Err(bad());
    }
    let mut v = [0.0; 3];
    for (slot, p) in v.iter_mut().zip(parts) {
        *slot = p.trim().parse::<f64>().map_err(|_| bad())?;
        if !slot.is_finite() || slot.abs() > 1e12 {
            return Err(bad());
        }
    }
    Ok(v)
}

#[derive(Args)]
struct RenderArgs {
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    backend: BackendChoice,
    /// Output PNG.
    #[arg(long)]
    out: PathBuf,
    /// Print what the frame plan ran and skipped, cube faces and draw calls.
    #[arg(long)]
    stats: bool,
}

#[derive(Args)]
struct FiguresArgs {
    /// GL backend: egl, osmesa or auto.
    #[arg(long, default_value = "auto")]
    backend: BackendChoice,
    /// Folder for fig3-radial.png … fig7-underwater.png.
    #[arg(long)]
    out_dir: PathBuf,
}

#[derive(Args)]
struct GradientArgs {
    /// Output PNG (exposure-normalised, sRGB).
    #[arg(long)]
    out: PathBuf,
    /// Also write the linear, un-normalised colours as CSV.
    #[arg(long)]
    csv: Option<PathBuf>,
}

impl SceneArgs {
    /// Loads the scene and applies the command-line overrides.
    fn load(&self) -> Result<Scene, Error> {
        let path = self.scene.clone().unwrap_or_else(scene::default_path);
        let mut s = scene::load(&path)?;
        if let Some(m) = self.mode {
            s.render.mode = m;
        }
        let check = |v: u32, what: &str| {
            if (1..=16384).contains(&v) {
                Ok(v)
            } else {
                Err(Error::Input(format!(
                    "--{what} {v} is out of range 1 ..= 16384"
                )))
            }
        };
        if let Some(w) = self.width {
            s.render.width = check(w, "width")?;
        }
        if let Some(h) = self.height {
            s.render.height = check(h, "height")?;
        }
        if let Some(t) = self.time {
            if !t.is_finite() || t < 0.0 {
                return Err(Error::Input(format!(
                    "--time {t} must be a finite number ≥ 0"
                )));
            }
            s.render.time = t;
        }
        if let Some(f) = self.frames {
            s.render.frames = f.clamp(1, 100_000);
        }
        if let Some(n) = self.noise {
            s.render.noise = n;
        }
        if let Some(o) = self.world_offset {
            s.render.world_offset = o;
        }
        if let Some(name) = &self.reflections {
            s.reflections =
                bubbles::reflections::ReflectionSettings::preset(name, s.render.cube_size)
                    .map_err(Error::Input)?;
        }
        if let Some(c) = self.capture {
            s.reflections.capture = c;
        }
        Ok(s)
    }
}

fn render(scene_args: &SceneArgs, args: &RenderArgs) -> Result<(), Error> {
    let scene = scene_args.load()?;
    image_io::check_writable(&args.out)?;
    let context = HeadlessContext::new(args.backend)?;
    let (frames, time) = (scene.render.frames, scene.render.time);
    let mut app = BubblesApp::new(&context, scene)?;
    let image = app.simulate(frames, time)?;
    image_io::save_png(&args.out, &image)?;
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
        let plan = app.plan_report();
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
        println!(
            "draw calls: {} ({} of bubbles)",
            s.draw_calls, s.bubble_draws
        );
        println!("render targets allocated: {}", app.allocated_targets());
    }
    Ok(())
}

/// The file name of a mode's figure.
fn figure_name(mode: RenderMode) -> String {
    format!("fig{}-{}.png", mode.figure(), mode.name())
}

fn figures(scene_args: &SceneArgs, args: &FiguresArgs) -> Result<(), Error> {
    let scene = scene_args.load()?;
    std::fs::create_dir_all(&args.out_dir).map_err(|source| Error::Io {
        path: args.out_dir.clone(),
        source,
    })?;
    for mode in RenderMode::ALL {
        image_io::check_writable(&args.out_dir.join(figure_name(mode)))?;
    }
    let context = HeadlessContext::new(args.backend)?;
    let (frames, time) = (scene.render.frames, scene.render.time);
    let mut app = BubblesApp::new(&context, scene)?;
    for mode in RenderMode::ALL {
        app.set_mode(mode);
        let image = app.simulate(frames, time)?;
        let path = args.out_dir.join(figure_name(mode));
        image_io::save_png(&path, &image)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn gradient(args: &GradientArgs) -> Result<(), Error> {
    image_io::check_writable(&args.out)?;
    let film = thin_film::FilmColour::new();
    image_io::save_png(&args.out, &gradient::image(&film))?;
    println!(
        "wrote {} ({}x{}, 0..{} nm, exposure x{:.2})",
        args.out.display(),
        gradient::WIDTH,
        gradient::HEIGHT,
        gradient::MAX_THICKNESS_NM,
        gradient::exposure(&gradient::texels(&film))
    );
    if let Some(csv) = &args.csv {
        gradient::write_csv(&film, csv).map_err(|source| Error::Io {
            path: csv.clone(),
            source,
        })?;
        println!("wrote {}", csv.display());
    }
    Ok(())
}

fn bench(scene_args: &SceneArgs, args: &BenchArgs) -> Result<(), Error> {
    use bubbles::bench::{self as b, BenchOptions};
    let mut o = if args.quick {
        BenchOptions::quick()
    } else {
        BenchOptions::full()
    };
    if let Some(n) = args.bubbles {
        o.bubbles = n.clamp(1, 100_000);
    }
    if let Some(f) = args.frames.or(scene_args.frames) {
        o.frames = f.clamp(1, 100_000);
    }
    if let Some(w) = scene_args.width {
        o.width = w.clamp(1, 16384);
    }
    if let Some(h) = scene_args.height {
        o.height = h.clamp(1, 16384);
    }
    std::fs::create_dir_all(&args.out_dir).map_err(|source| Error::Io {
        path: args.out_dir.clone(),
        source,
    })?;
    for f in ["results.csv", "report.md", "pareto.png"] {
        image_io::check_writable(&args.out_dir.join(f))?;
    }
    let context = HeadlessContext::new(args.backend)?;
    let mut configs = b::configs(&o);
    if !args.configs.is_empty() {
        let known: Vec<String> = configs.iter().map(|c| c.name.clone()).collect();
        if let Some(bad) = args.configs.iter().find(|n| !known.contains(n)) {
            return Err(Error::Input(format!(
                "--configs: unknown configuration '{bad}' (known: {})",
                known.join(", ")
            )));
        }
        configs.retain(|c| c.name == "reference" || args.configs.contains(&c.name));
    }
    let total = configs.len() as u64 * (o.frames + o.warmup) as u64;
    let bar = indicatif::ProgressBar::new(total);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames  {msg}")
            .expect("a valid template"),
    );
    let mut rows = Vec::new();
    let mut reference = Vec::new();
    for config in &configs {
        bar.set_message(config.name.clone());
        let (images, mut row) = b::run_config(&context, &o, config, || bar.inc(1))?;
        if config.name == "reference" {
            reference = images.clone();
        }
        b::score(&mut row, &images, &reference);
        rows.push(row);
    }
    bar.finish_and_clear();
    let mut extra = String::new();
    if args.scaling {
        let counts = [4, 16, 64, 256];
        let curve = b::scaling(&context, &o, &counts, o.frames.min(30))?;
        extra.push_str("## Scaling of the adaptive policy\n\n| bubbles | median ms | faces/frame |\n|---|---|---|\n");
        for (n, ms, faces) in &curve {
            extra.push_str(&format!("| {n} | {ms:.2} | {faces:.1} |\n"));
        }
        let start = std::time::Instant::now();
        let big = b::scaling(&context, &o, &[2000], 2)?;
        extra.push_str(&format!(
            "\n2000 bubbles (adaptive): {:.0} ms median frame over 2 frames; {:.1} s in all including the setup and the first captures.\n",
            big[0].1,
            start.elapsed().as_secs_f64()
        ));
    }
    b::write_outputs(&args.out_dir, &rows, &o, &context, &extra)?;
    for r in &rows {
        println!("{}", r.csv());
    }
    println!("{}", b::Targets::of(&rows).describe());
    print!("{extra}");
    println!(
        "wrote {}/results.csv, report.md, pareto.png",
        args.out_dir.display()
    );
    Ok(())
}

fn demo(cli: &Cli) -> Result<(), Error> {
    let mut scene = cli.scene.load()?;
    if cli.scene.reflections.is_none() && !scene.reflections_from_file {
        // The demo's default: reflections at a fraction of the report's cost.
        let capture = scene.reflections.capture;
        scene.reflections =
            bubbles::reflections::ReflectionSettings::preset("adaptive", scene.render.cube_size)
                .map_err(Error::Input)?;
        if cli.scene.capture.is_some() {
            scene.reflections.capture = capture;
        }
    }
    if let Some(p) = &cli.screenshot {
        image_io::check_writable(p)?;
    }
    let options = framework::window::WindowOptions {
        title: "Bubbles".into(),
        size: (scene.render.width, scene.render.height),
        vsync: true,
        max_frames: cli.exit_after,
        resize_script: cli.resize_script.clone().map(|s| s.0).unwrap_or_default(),
    };
    let config = DemoConfig {
        scene,
        screenshot_dir: Path::new(".").to_path_buf(),
        final_screenshot: cli.screenshot.clone(),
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
    let cli = Cli::parse();
    let result = match &cli.command {
        None => demo(&cli),
        Some(Command::Render(args)) => render(&cli.scene, args),
        Some(Command::Figures(args)) => figures(&cli.scene, args),
        Some(Command::Gradient(args)) => gradient(args),
        Some(Command::Bench(args)) => bench(&cli.scene, args),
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
        let cli = Cli::try_parse_from([
            "bubbles",
            "--resize-script",
            "1x1,0x0,20x10",
            "render",
            "--out",
            "x.png",
            "--world-offset",
            "-1,2.5,3e5",
        ])
        .unwrap();
        assert_eq!(cli.resize_script.unwrap().0, vec![(1, 1), (0, 0), (20, 10)]);
        assert_eq!(cli.scene.world_offset, Some([-1.0, 2.5, 3e5]));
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
