//! What each subcommand does: read the scene and the flags through the one resolver,
//! check every output before any work, render, write. Exit status and messages are
//! `main`'s.

use crate::cli::args::{
    BenchArgs, Cli, Command, FiguresArgs, GradientArgs, RenderArgs, DEFAULT_TARGET_FPS,
};
use crate::cli::demo::{Demo, DemoConfig};
use crate::cli::frame_pattern::FramePattern;
use crate::cli::scene::{self, Scene};
use crate::physics::{gradient, thin_film};
use crate::reflections::capture_timing::{self, FrameTiming};
use crate::reflections::frame_pacing::MIN_BUDGET_SHARE;
use crate::render::app::BubblesApp;
use crate::render::memory;
use crate::render::mode::RenderMode;
use crate::render::pass_timer::PassTime;
use crate::Error;
use framework::frame_times::{FrameSummary, FrameTimes};
use framework::output_file::{commit_all, OutputFile};
use framework::render::Antialias;
use framework::HeadlessContext;
use std::path::{Path, PathBuf};

/// Headless runs keep the report's scheme (every cube map every frame) unless the scene
/// or the command line says otherwise; the golden images were made with it.
pub const HEADLESS_PRESET: &str = "every-frame";

/// What a headless run measures besides its image.
#[derive(Default)]
struct Measure<'a> {
    /// Each frame finished (`glFinish`) and its wall time kept here.
    times: Option<&'a mut FrameTimes>,
    /// The passes of every frame after the first timed on the GPU.
    pass_times: bool,
    /// Every frame is written (show the progress whatever the length).
    sequence: bool,
}

/// Runs `frames` frames ending at `time`, with a progress bar on a terminal for long runs
/// and sequences, measuring what `measure` asks; `each` gets the app and the frame's
/// index after every frame (a sequence writes it). The last frame stays in the app's
/// image target (`read_image`).
fn simulate(
    app: &mut BubblesApp,
    frames: u32,
    time: f64,
    measure: Measure,
    mut each: impl FnMut(&mut BubblesApp, u32) -> Result<(), Error>,
) -> Result<(), Error> {
    let Measure {
        mut times,
        pass_times,
        sequence,
    } = measure;
    let bar = if frames > 60 || sequence {
        indicatif::ProgressBar::new(frames as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    if let Some(t) = times.as_deref_mut() {
        t.frame_ended(); // the clock starts before the first frame
    }
    let run = app.simulate_each(frames, time, |app, k| {
        if let Some(t) = times.as_deref_mut() {
            app.finish();
            t.frame_ended();
        }
        if pass_times {
            app.time_passes();
        }
        each(app, k)?;
        bar.inc(1);
        Ok(())
    });
    bar.finish_and_clear();
    run
}

/// The frames of a `--capture-log` run, each with its wall time (the frames are
/// finished, so the time between two calls of `frame_done` is one frame's).
#[derive(Default)]
struct CaptureLog {
    frames: Vec<FrameTiming>,
    last: Option<std::time::Instant>,
}

impl CaptureLog {
    fn frame_done(&mut self, app: &mut BubblesApp) {
        let now = std::time::Instant::now();
        let s = app.stats();
        let (w, h) = app.size();
        self.frames.push(FrameTiming {
            frame: self.frames.len() as u32,
            wall_ms: self.last.map_or(0.0, |t| (now - t).as_secs_f64() * 1e3),
            pixels: w * h,
            main_view_draws: s.main_view_draws,
            bubble_coverage: s.bubble_coverage,
            lights: s.main_view_lights,
            captures: app.take_capture_timings(),
        });
        self.last = Some(now);
    }
}

/// One frame's estimates by the adaptive schedule's cost model (`capture_cost.rs`) and
/// the captures' counts they come from: what `--stats` sets beside the frame time.
#[derive(Clone, Copy, Default)]
struct CostSample {
    main_view_ms: f64,
    captures_ms: f64,
    probes: f64,
    views: f64,
    texels: f64,
}

impl CostSample {
    fn of(app: &BubblesApp) -> Self {
        let s = app.stats();
        CostSample {
            main_view_ms: s.main_view_ms_estimated as f64,
            captures_ms: s.capture_ms_estimated as f64,
            probes: s.probes_captured as f64,
            views: s.capture_view_draws as f64,
            texels: s.capture_texels as f64,
        }
    }

    /// The mean of `samples`; `None` for none.
    fn mean(samples: &[CostSample]) -> Option<CostSample> {
        let n = samples.len() as f64;
        (n > 0.0).then(|| {
            let sum = |f: fn(&CostSample) -> f64| samples.iter().map(f).sum::<f64>() / n;
            CostSample {
                main_view_ms: sum(|c| c.main_view_ms),
                captures_ms: sum(|c| c.captures_ms),
                probes: sum(|c| c.probes),
                views: sum(|c| c.views),
                texels: sum(|c| c.texels),
            }
        })
    }
}

/// Where `render` writes: one PNG, or one a frame.
enum RenderOutput {
    One(OutputFile),
    /// Every frame's file, checked, in order.
    Frames(Vec<OutputFile>),
}

impl RenderOutput {
    /// Checks every path `--out` names for `frames` frames before any work.
    fn check(out: &Path, frames: u32) -> Result<RenderOutput, Error> {
        Ok(match FramePattern::parse(out)? {
            None => RenderOutput::One(OutputFile::check(out)?),
            Some(pattern) => RenderOutput::Frames(
                (0..frames.max(1))
                    .map(|k| OutputFile::check(&pattern.path(k)))
                    .collect::<Result<_, _>>()?,
            ),
        })
    }
}

/// `bubbles render`: the scene headless into one PNG (with `--stats`, what the frame ran,
/// what it skipped and the memory it planned against what it held).
pub fn render(args: &RenderArgs) -> Result<(), Error> {
    let scene = args.scene.load(args.mode, HEADLESS_PRESET)?;
    let (frames, time) = (scene.render.frames, scene.render.time);
    let outputs = RenderOutput::check(&args.out, frames)?;
    let shaders = args.scene.shader_dir()?;
    let context = HeadlessContext::new(args.backend)?;
    let log_file = args
        .capture_log
        .as_deref()
        .map(OutputFile::check)
        .transpose()?;
    let mut app = BubblesApp::with_shader_dir(&context, scene, shaders)?;
    let mut times = FrameTimes::new();
    let mut log = log_file.as_ref().map(|_| {
        app.time_captures();
        CaptureLog::default()
    });
    let measure = Measure {
        times: (args.stats || log.is_some()).then_some(&mut times),
        pass_times: args.pass_times,
        sequence: matches!(outputs, RenderOutput::Frames(_)),
    };
    let mut costs: Vec<CostSample> = Vec::new();
    let mut estimate = |app: &mut BubblesApp| {
        costs.push(CostSample::of(app));
        if let Some(log) = log.as_mut() {
            log.frame_done(app);
        }
    };
    // A sequence writes each frame whole (staged, then renamed) as it is drawn; an
    // error stops at that frame and keeps the frames before it.
    let wrote = match &outputs {
        RenderOutput::One(out) => {
            simulate(&mut app, frames, time, measure, |app, _| {
                estimate(app);
                Ok(())
            })?;
            out.write_png(&app.read_image()?)?;
            args.out.display().to_string()
        }
        RenderOutput::Frames(files) => {
            simulate(&mut app, frames, time, measure, |app, k| {
                estimate(app);
                Ok(files[k as usize].write_png(&app.read_image()?)?)
            })?;
            let (first, last) = (&files[0], &files[files.len() - 1]);
            format!(
                "{} frames, {} … {}",
                files.len(),
                first.path().display(),
                last.path().display()
            )
        }
    };
    if let (Some(file), Some(log)) = (&log_file, &log) {
        file.write(capture_timing::to_csv(&log.frames).as_bytes())?;
        println!(
            "wrote {} ({} frames)",
            file.path().display(),
            log.frames.len()
        );
    }
    let s = app.stats();
    println!(
        "{}: wrote {} ({} cube faces, {} bubble draws, {} draw calls in the last frame)",
        context.backend().name(),
        wrote,
        s.cube_faces,
        s.bubble_draws,
        s.draw_calls
    );
    if args.pass_times {
        print_pass_times(&app.pass_times());
    }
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
        println!(
            "cube faces rendered: {} ({} probes, {} views drawn, {} texels)",
            s.cube_faces, s.probes_captured, s.capture_view_draws, s.capture_texels
        );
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
        if app.scene.reflections.corrections.lamps {
            println!(
                "lamp correction: {} of {} bubbles' maps (the others: no lamp changed since their capture)",
                s.lamp_corrected_bubbles,
                app.scene.bubbles.len()
            );
        }
        println!("render targets allocated: {}", app.allocated_targets());
        // The first frame compiles shaders and fills every map: start-up, not a frame.
        match FrameSummary::of(times.all_ms().get(1..).unwrap_or_default()) {
            Some(s) => println!("frame time: {s} (the first frame, start-up, not counted)"),
            None => println!("frame time: one frame is start-up alone (give --frames 2 or more)"),
        }
        if let Some(m) = costs.get(1..).and_then(CostSample::mean) {
            println!(
                "cost model (capture_cost.rs), mean a frame after the first: main view {:.1} ms, \
                 captures {:.1} ms ({:.1} probes, {:.0} views drawn, {:.0} texels)",
                m.main_view_ms, m.captures_ms, m.probes, m.views, m.texels
            );
        }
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

/// Time per frame by kind of pass, largest first by the wall clock, and the sums.
fn print_pass_times(times: &[PassTime]) {
    if times.is_empty() {
        println!("time by pass: no frame after the first (give --frames 2 or more)");
        return;
    }
    let mut sorted = times.to_vec();
    sorted.sort_by(|a, b| b.wall_ms.total_cmp(&a.wall_ms));
    let wall: f64 = times.iter().map(|t| t.wall_ms).sum();
    let timer: f64 = times.iter().map(|t| t.timer_ms).sum();
    println!(
        "time by pass, ms per frame: wall clock between glFinishes (sum {wall:.1}), \
         GL timer query (sum {timer:.1}; on llvmpipe not the pass's cost: pass_timer.rs)"
    );
    for t in sorted {
        println!("  {:8.2}  {:8.2}  {}", t.wall_ms, t.timer_ms, t.kind);
    }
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

/// `bubbles figures`: the report's figures 3–7 and the physical mode's, one PNG each.
pub fn figures(args: &FiguresArgs) -> Result<(), Error> {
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
        app.set_mode(mode)?;
        simulate(&mut app, frames, time, Measure::default(), |_, _| Ok(()))?;
        staged.push(out.stage_png(&app.read_image()?)?);
    }
    commit_all(staged)?;
    for out in &outputs {
        println!("wrote {}", out.path().display());
    }
    Ok(())
}

/// `bubbles gradient`: the thin-film gradient and/or the physical mode's reflectance table.
pub fn gradient(args: &GradientArgs) -> Result<(), Error> {
    use crate::physics::film_table::{self, FilmTable};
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

/// `bubbles bench`: frame time against image error for every row (`bench/configs.rs`).
pub fn bench(args: &BenchArgs) -> Result<(), Error> {
    use crate::bench::{self as b, BenchOptions};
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
    if args.configs.is_empty() {
        configs.retain(|c| b::DEFAULT_ROWS.contains(&c.name.as_str()));
    } else if args.configs != ["all"] {
        let known: Vec<String> = configs.iter().map(|c| c.name.clone()).collect();
        if let Some(bad) = args.configs.iter().find(|n| !known.contains(n)) {
            return Err(Error::Input(format!(
                "--configs: unknown configuration '{}' (known: all, {})",
                framework::input_file::excerpt(bad),
                known.join(", ")
            )));
        }
        configs
            .retain(|c| b::ALWAYS_RUN.contains(&c.name.as_str()) || args.configs.contains(&c.name));
    }
    in_output_dir(&args.out_dir, || run_bench(args, &o, &scenes, &configs))
}

fn run_bench(
    args: &BenchArgs,
    o: &crate::bench::BenchOptions,
    scenes: &[crate::bench::BenchScene],
    configs: &[crate::bench::Config],
) -> Result<(), Error> {
    use crate::bench as b;
    let outputs = ["results.csv", "report.md", "pareto.png"]
        .map(|f| OutputFile::check(&args.out_dir.join(f)));
    let [csv, md, png] = outputs;
    let outputs = b::Outputs {
        csv: csv?,
        report: md?,
        plot: png?,
    };
    let context = HeadlessContext::new(args.backend)?;
    b::run_suite(&context, o, scenes, configs, args.scaling, &outputs)?;
    println!(
        "wrote {}/results.csv, report.md, pareto.png",
        args.out_dir.display()
    );
    Ok(())
}

/// The window demo: the adaptive preset and the physical film, FXAA.
pub fn demo(cli: &Cli) -> Result<(), Error> {
    // The demo's defaults: reflections at a fraction of the report's cost, and the
    // physical film (headless rendering keeps the report's `final`, so the figures and
    // goldens stay the port's).
    let load = {
        let (settings, mode) = (cli.scene.clone(), cli.mode);
        move || -> Result<Scene, Error> {
            let mut scene = settings.load(mode, "adaptive")?;
            if mode.is_none() && !scene.mode_from_file {
                scene.render.mode = RenderMode::Physical;
            }
            scene.render.antialias.get_or_insert(Antialias::Fxaa);
            Ok(scene)
        }
    };
    // Before the first read: an edit from here on is seen by the window.
    let watch = cli
        .scene
        .scene
        .as_deref()
        .and_then(crate::cli::live_scene::SceneWatch::new);
    let scene = load()?;
    let screenshot = cli
        .screenshot
        .as_deref()
        .map(OutputFile::check)
        .transpose()?;
    let panel_screenshot = cli
        .screenshot_ui
        .as_deref()
        .map(OutputFile::check)
        .transpose()?;
    if let (Some(a), Some(b)) = (&screenshot, &panel_screenshot) {
        framework::output_file::check_distinct(&[a, b])?;
    }
    let shaders = cli.scene.shader_dir()?;
    let options = framework::window::WindowOptions {
        title: "Bubbles (F1: panel)".into(),
        size: (scene.render.width, scene.render.height),
        vsync: true,
        max_frames: cli.exit_after,
        frame_time_in_title: true,
        resize_script: cli.resize_script.clone().map(|s| s.0).unwrap_or_default(),
    };
    let target_fps = Some(cli.target_fps.unwrap_or(DEFAULT_TARGET_FPS)).filter(|&f| f > 0.0);
    let config = DemoConfig {
        scene,
        shaders,
        screenshot_dir: Path::new(".").to_path_buf(),
        final_screenshot: screenshot,
        panel_screenshot,
        panel_open: !cli.no_panel,
        target_fps,
        save_path: cli
            .save_to
            .clone()
            .unwrap_or_else(|| PathBuf::from("bubbles-saved.toml")),
        reload: Box::new(load),
        watch,
    };
    let (report, times) = framework::window::run_timed::<Demo>(options, config)?;
    println!(
        "rendered {} frames; render targets made for {} sizes; {} GL errors",
        report.frames, report.targets_created, report.gl_errors
    );
    if let Some(summary) = times.summary() {
        println!("frame time: {summary} (the first frame, start-up, not counted)");
    }
    match target_fps {
        Some(fps) => println!(
            "frame target: {fps} fps (the adaptive captures held to the time it leaves, at \
             least {MIN_BUDGET_SHARE} of the main view; --target-fps 0: their share alone)"
        ),
        None => println!("frame target: none (the adaptive captures at their share alone)"),
    }
    Ok(())
}

/// Runs the subcommand `cli` names, or the window demo.
pub fn run(cli: &Cli) -> Result<(), Error> {
    match &cli.command {
        None => demo(cli),
        Some(Command::Render(args)) => render(args),
        Some(Command::Figures(args)) => figures(args),
        Some(Command::Gradient(args)) => gradient(args),
        Some(Command::Bench(args)) => bench(args),
    }
}
