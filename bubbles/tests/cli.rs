//! The `bubbles` command line: every subcommand runs and writes what it says; bad input
//! exits with status 2 and one `error:` line naming the file, writing nothing; the
//! window demo renders frames under Xvfb.

use integration_tests::{image_error, output_dir, repo_root, XDisplay};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bubbles(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bubbles"))
        .args(args)
        .output()
        .expect("run bubbles")
}

fn dir(name: &str) -> PathBuf {
    let d = output_dir().join("cli").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn render_writes_the_same_image_on_egl_and_osmesa() {
    let d = dir("render");
    let mut images = Vec::new();
    for backend in ["egl", "osmesa"] {
        let out = d.join(format!("{backend}.png"));
        let o = bubbles(&[
            "render",
            "--backend",
            backend,
            "--width",
            "160",
            "--height",
            "90",
            "--frames",
            "2",
            "--time",
            "1.5",
            "--out",
            s(&out),
        ]);
        assert!(o.status.success(), "{}", text(&o));
        let img = image::open(&out).unwrap().to_rgba8();
        assert_eq!(img.dimensions(), (160, 90));
        images.push(img);
    }
    let e = image_error(&images[0], &images[1]);
    assert!(e.max_diff <= 1, "{e:?}");
}

#[test]
fn capture_is_chosen_on_the_command_line_and_changes_no_pixel() {
    let d = dir("capture");
    let mut images = Vec::new();
    for capture in ["six-passes", "layered"] {
        let out = d.join(format!("{capture}.png"));
        let o = bubbles(&[
            "render",
            "--capture",
            capture,
            "--width",
            "160",
            "--height",
            "90",
            "--stats",
            "--out",
            s(&out),
        ]);
        assert!(o.status.success(), "{}", text(&o));
        assert!(
            text(&o).contains(&format!("cube capture: {capture}")),
            "{}",
            text(&o)
        );
        images.push(image::open(&out).unwrap().to_rgba8());
    }
    assert!(images[0] == images[1], "layered and six-pass frames differ");
    let o = bubbles(&[
        "render",
        "--capture",
        "sideways",
        "--out",
        s(&d.join("x.png")),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o).contains("unknown capture mode 'sideways'"),
        "{}",
        text(&o)
    );
    assert!(!d.join("x.png").exists());
}

#[test]
fn render_writes_every_frame_of_a_pattern_the_last_as_a_single_render_does() {
    let d = dir("sequence");
    let common = ["render", "--width", "96", "--height", "54", "--frames", "3"];
    let pattern = d.join("shot-%03d.png");
    let o = bubbles(&[&common[..], &["--out", s(&pattern)]].concat());
    assert!(o.status.success(), "{}", text(&o));
    let mut files: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(files, ["shot-000.png", "shot-001.png", "shot-002.png"]);
    let frames: Vec<_> = files
        .iter()
        .map(|f| image::open(d.join(f)).unwrap().to_rgba8())
        .collect();
    assert!(frames[0] != frames[2], "the bubbles move between frames");
    let single = d.join("single.png");
    let o = bubbles(&[&common[..], &["--out", s(&single)]].concat());
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        image::open(&single).unwrap().to_rgba8() == frames[2],
        "the sequence's last frame is the single render's image"
    );
    // Checked before any frame: a missing folder, two frame numbers; nothing written.
    let bad = d.join("bad");
    std::fs::create_dir_all(&bad).unwrap();
    for (out, says) in [
        (d.join("missing/f-%02d.png"), "missing/f-00.png"),
        (bad.join("%d-%d.png"), "more than one frame number"),
    ] {
        let o = bubbles(&[&common[..], &["--out", s(&out)]].concat());
        assert_eq!(o.status.code(), Some(2), "{}", text(&o));
        assert!(text(&o).contains(says), "{}", text(&o));
    }
    assert_eq!(std::fs::read_dir(&bad).unwrap().count(), 0);
}

#[test]
fn figures_writes_five_different_images() {
    let d = dir("figures");
    let o = bubbles(&[
        "figures",
        "--backend",
        "auto",
        "--width",
        "128",
        "--height",
        "72",
        "--out-dir",
        s(&d),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let names = [
        "fig3-radial.png",
        "fig4-noise.png",
        "fig5-cubemap.png",
        "fig6-final.png",
        "fig7-underwater.png",
    ];
    let images: Vec<_> = names
        .iter()
        .map(|n| image::open(d.join(n)).unwrap().to_rgba8())
        .collect();
    for i in 0..5 {
        for j in i + 1..5 {
            assert!(images[i] != images[j], "{} equals {}", names[i], names[j]);
        }
    }
}

#[test]
fn gradient_writes_png_and_csv() {
    let d = dir("gradient");
    let (png, csv) = (d.join("g.png"), d.join("g.csv"));
    let o = bubbles(&["gradient", "--out", s(&png), "--csv", s(&csv)]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(
        image::open(&png).unwrap().to_rgba8().dimensions(),
        (512, 16)
    );
    let t = std::fs::read_to_string(&csv).unwrap();
    assert!(
        t.starts_with("thickness_nm,r,g,b\n0,0.000000,0.000000,0.000000\n"),
        "{}",
        &t[..80]
    );
    // The shipped asset is what the command makes.
    let shipped =
        image::open(Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/thin_film_gradient.png"))
            .unwrap()
            .to_rgba8();
    assert!(
        shipped == image::open(&png).unwrap().to_rgba8(),
        "assets/thin_film_gradient.png is stale: run `bubbles gradient`"
    );
}

#[test]
fn bad_input_exits_2_naming_the_file_and_writes_nothing() {
    let d = dir("bad");
    let scene = d.join("bad.toml");
    std::fs::write(
        &scene,
        "[render]\nwidth = 100\n\n[[bubble]]\ncenter = [0, 1, 0]\nradius = -2\n",
    )
    .unwrap();
    let out = d.join("never.png");
    let o = bubbles(&["render", "--scene", s(&scene), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with("error: ")
            && err.contains("bad.toml:6:10")
            && err.contains("bubble[0].radius"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    assert!(!out.exists());

    let o = bubbles(&["render", "--mode", "glossy", "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    // The window's frame target, refused before a window opens.
    for fps in ["-3", "nan", "1e9", "fast"] {
        let o = bubbles(&["--target-fps", fps]);
        assert_eq!(o.status.code(), Some(2), "{fps}: {}", text(&o));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains("--target-fps") && err.contains("frame rate"),
            "{err}"
        );
    }
    let o = bubbles(&[
        "render",
        "--scene",
        s(&d.join("missing.toml")),
        "--out",
        s(&out),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("missing.toml"));
    let o = bubbles(&["render", "--out", "/nonexistent-dir/x.png"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent-dir/x.png"));
    assert!(
        std::fs::read_dir(&d).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .contains("tmp")),
        "no temporary files left"
    );
}

/// Runs the window demo at 200×120 under Xvfb in `folder` with extra `args`, writing its
/// last frame to `folder/shot.png`.
fn demo_under_xvfb(folder: &str, args: &[&str]) -> (Output, PathBuf) {
    let display = XDisplay::get();
    let d = dir(folder);
    let shot = d.join("shot.png");
    let mut all = vec![
        "--width",
        "200",
        "--height",
        "120",
        "--screenshot",
        s(&shot),
    ];
    all.extend_from_slice(args);
    let o = Command::new(env!("CARGO_BIN_EXE_bubbles"))
        .args(&all)
        .env("DISPLAY", &display.display)
        .current_dir(&d)
        .output()
        .unwrap();
    (o, shot)
}

/// The (median, p95, frames) of a `frame time: median … ms (… fps), p95 … ms over N
/// frames` line.
fn frame_time_line(out: &str) -> (f64, f64, usize) {
    let line = out
        .lines()
        .find(|l| l.starts_with("frame time: median"))
        .unwrap_or_else(|| panic!("no frame time line in:\n{out}"));
    let words: Vec<&str> = line.split_whitespace().collect();
    let after = |w: &str| words[words.iter().position(|x| *x == w).unwrap() + 1];
    let median: f64 = after("median").parse().unwrap();
    let p95: f64 = after("p95").parse().unwrap();
    let frames: usize = after("over").parse().unwrap();
    assert!(
        median > 0.0 && median.is_finite() && p95 >= median,
        "{line}"
    );
    (median, p95, frames)
}

#[test]
fn render_stats_report_the_frame_time_and_the_time_of_each_pass() {
    let d = dir("frame-time");
    let out = d.join("f.png");
    let args = [
        "--width",
        "96",
        "--height",
        "54",
        "--frames",
        "4",
        "--out",
        s(&out),
    ];
    let o = bubbles(&[&["render", "--stats"][..], &args].concat());
    assert!(o.status.success(), "{}", text(&o));
    // Four frames, the first (start-up) not counted.
    assert_eq!(frame_time_line(&text(&o)).2, 3);
    // The report's scheme: every face of the six maps, 128², every frame; and what the
    // adaptive schedule's cost model makes of those captures.
    let t = text(&o);
    assert!(
        t.contains("cube faces rendered: 36 (6 probes, ")
            && t.contains(&format!("{} texels)", 36 * 128 * 128)),
        "{t}"
    );
    let model = t
        .lines()
        .find(|l| l.starts_with("cost model (capture_cost.rs)"))
        .unwrap_or_else(|| panic!("no cost model line: {t}"));
    let captures: f64 = model
        .split("captures ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(captures > 0.0 && captures.is_finite(), "{model}");
    let o = bubbles(&[&["render", "--pass-times"][..], &args].concat());
    let t = text(&o);
    assert!(o.status.success(), "{t}");
    // Each line: the wall time, the GL timer's, the pass.
    let passes: Vec<(f64, f64, &str)> = t
        .lines()
        .skip_while(|l| !l.starts_with("time by pass"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .map(|l| {
            let (wall, rest) = l.trim().split_once("  ").unwrap();
            let (timer, name) = rest.trim().split_once("  ").unwrap();
            let ms = |s: &str| s.trim().parse::<f64>().unwrap();
            (ms(wall), ms(timer), name.trim())
        })
        .collect();
    let wall_sum = t
        .lines()
        .find(|l| l.starts_with("time by pass"))
        .and_then(|l| l.split("(sum ").nth(1))
        .and_then(|s| s.split(')').next())
        .map(|s| s.parse::<f64>().unwrap())
        .unwrap_or_else(|| panic!("no sum of the wall times: {t}"));
    let listed: f64 = passes.iter().map(|p| p.0).sum();
    // The sum is of the unrounded times; each line is rounded to 0.01 ms.
    assert!(
        (wall_sum - listed).abs() <= 0.05 + 0.005 * passes.len() as f64,
        "{wall_sum} against {listed}: {t}"
    );
    for pass in [
        "gbuffer",
        "composite",
        "bubbles",
        "tonemap",
        "capture probe",
    ] {
        assert!(
            passes
                .iter()
                .any(|&(wall, timer, n)| n == pass && wall > 0.0 && timer >= 0.0),
            "{pass}: {t}"
        );
    }
}

/// Waits until a line of `lines` contains `text` (at most a minute), and returns it.
fn wait_for_line(
    lines: &std::sync::mpsc::Receiver<String>,
    text: &str,
    seen: &mut String,
) -> String {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while let Some(left) = deadline.checked_duration_since(std::time::Instant::now()) {
        match lines.recv_timeout(left) {
            Ok(line) => {
                seen.push_str(&line);
                seen.push('\n');
                if line.contains(text) {
                    return line;
                }
            }
            Err(_) => break,
        }
    }
    panic!("no line with '{text}' within a minute; the demo said:\n{seen}");
}

/// The window demo running under `display` in `folder` with `args` (until it is told to
/// stop), and its output's lines, stdout and stderr together.
fn spawn_demo(
    display: &XDisplay,
    folder: &Path,
    args: &[&str],
) -> (std::process::Child, std::sync::mpsc::Receiver<String>) {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_bubbles"))
        .args(args)
        .args(["--exit-after", "1000000"])
        .env("DISPLAY", &display.display)
        .current_dir(folder)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let (tx, lines) = std::sync::mpsc::channel();
    for stream in [
        Box::new(child.stdout.take().unwrap()) as Box<dyn std::io::Read + Send>,
        Box::new(child.stderr.take().unwrap()),
    ] {
        let tx = tx.clone();
        std::thread::spawn(move || {
            for line in std::io::BufReader::new(stream)
                .lines()
                .map_while(Result::ok)
            {
                let _ = tx.send(line);
            }
        });
    }
    (child, lines)
}

/// Types `keys` (xdotool's names: `F1`, `ctrl+s`) into the demo's window on `display`.
fn press_keys(display: &XDisplay, keys: &[&str]) {
    let xdotool = |args: &[&str]| {
        let o = Command::new("xdotool")
            .args(args)
            .env("DISPLAY", &display.display)
            .output()
            .unwrap_or_else(|e| panic!("xdotool ({e}); Debian: apt-get install xdotool"));
        assert!(o.status.success(), "xdotool {args:?}: {}", text(&o));
        String::from_utf8_lossy(&o.stdout).trim().to_string()
    };
    let window = xdotool(&["search", "--sync", "--name", "^Bubbles"]);
    let window = window.lines().next().unwrap_or_default().to_string();
    xdotool(&["windowfocus", "--sync", &window]);
    for key in keys {
        xdotool(&["key", "--delay", "50", key]);
    }
}

#[test]
fn the_panel_opens_saves_the_running_scene_which_render_draws_and_the_window_reloads() {
    let display = XDisplay::get();
    let d = dir("panel");
    let scene = d.join("s.toml");
    // Reflections of the other bubbles fill over a first frame; without them a saved
    // view renders from a single frame as the window shows it.
    let text_of_scene = "[render]\ncube_size = 16\nreflect_bubbles = false\n\
        [reflections]\npreset = \"every-frame\"\n\
        [[bubble]]\ncenter = [0, 1.7, 0]\nradius = 0.8\n";
    std::fs::write(&scene, text_of_scene).unwrap();
    let args = ["--width", "240", "--height", "140", "--scene", s(&scene)];
    let more = [
        "--no-panel",
        "--save-to",
        "saved.toml",
        "--screenshot-ui",
        "ui.png",
    ];
    let (mut child, lines) = spawn_demo(&display, &d, &[&args[..], &more[..]].concat());
    let mut seen = String::new();
    wait_for_line(&lines, "WASD", &mut seen);
    press_keys(&display, &["F1"]);
    wait_for_line(&lines, "panel open", &mut seen);
    // A value changed from the keyboard, which the panel shows; Ctrl+S is the panel's.
    press_keys(&display, &["2"]);
    wait_for_line(&lines, "mode: noise", &mut seen);
    press_keys(&display, &["ctrl+s"]);
    let saved = wait_for_line(&lines, "saved", &mut seen);
    assert!(saved.contains("saved.toml"), "{saved}");
    // The saved scene, written over the scene file the window watches, is read again.
    std::fs::copy(d.join("saved.toml"), &scene).unwrap();
    let ahead = std::time::SystemTime::now() + std::time::Duration::from_secs(2);
    let file = std::fs::File::options().write(true).open(&scene).unwrap();
    file.set_modified(ahead).unwrap();
    let loaded = wait_for_line(&lines, "(changed on disk)", &mut seen);
    assert!(loaded.starts_with("loaded"), "{loaded}");
    press_keys(&display, &["Escape"]);
    let status = child.wait().unwrap();
    assert!(status.success(), "{seen}");
    let written = std::fs::read_to_string(d.join("saved.toml")).unwrap();
    assert!(written.contains("mode = \"noise\""), "{written}");
    // The saved scene renders what the window showed when it was saved.
    let frame = image::open(d.join("saved.png")).unwrap().to_rgba8();
    assert_eq!(frame.dimensions(), (240, 140));
    let out = d.join("again.png");
    let o = bubbles(&[
        "render",
        "--scene",
        s(&d.join("saved.toml")),
        "--out",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let again = image::open(&out).unwrap().to_rgba8();
    // The same code on llvmpipe (the goldens' mean gate), but for the view: the fly
    // camera's yaw and pitch come back as a look-at of the written eye and target, in
    // f32, which moves an edge by a few levels (measured: at most 6 levels, 1 pixel of
    // 33 600 over 4, ꟻLIP mean 4e-5). FXAA's tests are thresholds, so where such a shift
    // tips one the pixel takes another filter: once in a full test run, 1 pixel by 25
    // levels. A few pixels may do that; a wrong frame moves many.
    let err = image_error(&frame, &again);
    let (over_4, _) = integration_tests::differing_pixels(&frame, &again, 4);
    let gate = integration_tests::SAME_RENDERER;
    assert!(
        err.flip_mean <= gate.mean && err.max_diff <= 64 && over_4 <= 8,
        "window frame against render of the saved scene: {err:?}, {over_4} px over 4"
    );
    // The panel was on screen: on the left of the last frame with it, egui's dark grey
    // panel; the frame without it has the courtyard there.
    let grey = |img: &image::RgbaImage| {
        let column = (0..140).map(|y| img.get_pixel(20, y).0);
        column
            .filter(|&[r, g, b, _]| r.max(g).max(b) < 70 && r.abs_diff(g) < 8 && g.abs_diff(b) < 8)
            .count()
    };
    let ui = image::open(d.join("ui.png")).unwrap().to_rgba8();
    assert!(
        grey(&ui) > 100 && grey(&frame) < 40,
        "{} {}",
        grey(&ui),
        grey(&frame)
    );
}

#[test]
fn the_window_reads_its_scene_again_when_the_file_changes_and_keeps_it_when_it_breaks() {
    let display = XDisplay::get();
    let d = dir("reload");
    let scene = d.join("s.toml");
    let bubble = "[[bubble]]\ncenter = [0, 1.7, 0]\nradius = 0.6\n";
    std::fs::write(&scene, format!("[reflections]\npreset = \"off\"\n{bubble}")).unwrap();
    let args = ["--width", "160", "--height", "90", "--scene", s(&scene)];
    let (mut child, lines) = spawn_demo(&display, &d, &args);
    let mut seen = String::new();
    wait_for_line(&lines, "WASD", &mut seen);
    // Each edit is dated seconds ahead, so a file system's coarse times still differ.
    let rewrite = |text: String, ahead: u64| {
        std::fs::write(&scene, text).unwrap();
        let at = std::time::SystemTime::now() + std::time::Duration::from_secs(ahead);
        std::fs::File::options()
            .write(true)
            .open(&scene)
            .unwrap()
            .set_modified(at)
            .unwrap();
    };
    rewrite(
        format!("[reflections]\npreset = \"off\"\n{bubble}{bubble}"),
        2,
    );
    let loaded = wait_for_line(&lines, "(changed on disk)", &mut seen);
    assert!(
        loaded.starts_with("loaded") && loaded.contains("s.toml"),
        "{loaded}"
    );
    rewrite(format!("{bubble}radius = -1\n"), 4);
    let kept = wait_for_line(&lines, "keeping the last good scene", &mut seen);
    let at = kept
        .find("s.toml:")
        .map(|i| &kept[i + 7..])
        .unwrap_or_default();
    assert!(
        at.starts_with(|c: char| c.is_ascii_digit()),
        "names the file and line: {kept}"
    );
    let _ = child.kill();
    let _ = child.wait();
}

#[test]
fn the_window_demo_renders_frames_under_xvfb() {
    let (o, shot) = demo_under_xvfb("demo", &["--exit-after", "3"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("rendered 3 frames"), "{}", text(&o));
    // What a user compares builds by: the frames after the first, timed; and the
    // frame target the captures were held to (the default).
    assert_eq!(frame_time_line(&text(&o)).2, 2);
    assert!(text(&o).contains("frame target: 30 fps"), "{}", text(&o));
    let img = image::open(&shot).unwrap().to_rgba8();
    assert_eq!(img.dimensions(), (200, 120));
    let distinct: std::collections::HashSet<_> = img.pixels().map(|p| p.0).collect();
    assert!(
        distinct.len() > 500,
        "a real picture, not a clear colour: {} colours",
        distinct.len()
    );
}

#[test]
fn the_window_demo_opens_a_scene_of_real_content() {
    let scene = repo_root().join("assets/scenes/esplanade.toml");
    let (o, shot) = demo_under_xvfb(
        "demo-esplanade",
        &["--exit-after", "3", "--scene", s(&scene)],
    );
    let out = text(&o);
    assert!(o.status.success(), "{out}");
    assert!(
        out.contains("rendered 3 frames") && out.contains("0 GL errors"),
        "{out}"
    );
    // A real picture: the photograph's many colours, not a clear colour.
    let img = image::open(&shot).unwrap().to_rgba8();
    let distinct: std::collections::HashSet<_> = img.pixels().map(|p| p.0).collect();
    assert!(distinct.len() > 500, "{} colours", distinct.len());
}

#[test]
fn the_window_survives_minimise_and_extreme_sizes() {
    // The report's scheme: one cube-face size, so the count below is exact.
    let script = "1x1,0x0,200x120,2560x1440,0x0,320x180";
    let (o, shot) = demo_under_xvfb(
        "resize",
        &[
            "--exit-after",
            "2",
            "--reflections",
            "every-frame",
            "--target-fps",
            "0",
            "--resize-script",
            script,
        ],
    );
    let out = text(&o);
    assert!(out.contains("frame target: none"), "{out}");
    println!(
        "stress window resize {script}: {}",
        out.lines().last().unwrap_or("")
    );
    assert!(o.status.success(), "{out}");
    assert!(out.contains("0 GL errors"), "{out}");
    // 200x120 at start, the 128² cube faces, then 1x1, 200x120 again, 2560x1440 and
    // 320x180: once per size change, none for the minimised 0x0.
    assert!(out.contains("render targets made for 6 sizes"), "{out}");
    assert_eq!(
        image::open(&shot).unwrap().to_rgba8().dimensions(),
        (320, 180)
    );
}

#[test]
fn bench_quick_writes_its_three_files() {
    let d = dir("bench");
    let rows_of = |d: &Path, extra: &[&str]| {
        let mut args = vec!["bench", "--quick", "--backend", "auto", "--out-dir", s(d)];
        args.extend_from_slice(extra);
        let o = bubbles(&args);
        assert!(o.status.success(), "{}", text(&o));
        let csv = std::fs::read_to_string(d.join("results.csv")).unwrap();
        let mut lines = csv.lines();
        assert_eq!(lines.next(), Some("config,frame_ms_median,frame_ms_p90,flip_mean,flip_p99,psnr_db,cube_faces_per_frame,passes_run,passes_skipped,scene,flip_bubbles_mean,flip_bubbles_p99,no_bubbles_ms_median,frame_ms_spread"));
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split(',').map(String::from).collect())
            .collect();
        (rows, text(&o))
    };
    let twins = "seed,no-reflections,seed-layered,adaptive";
    let (rows, out) = rows_of(&d, &["--configs", twins]);
    let row = |name: &str| {
        rows.iter()
            .find(|r| r[0] == name)
            .unwrap_or_else(|| panic!("no row {name}"))
    };
    let number = |name: &str, c: usize| -> f64 { row(name)[c].parse().unwrap() };
    assert_eq!(
        row("no-reflections")[6],
        "0.00",
        "no faces captured while timed"
    );
    assert!(number("seed", 6) > 0.0);
    // The claims the figures rest on: the reference is the reference (error 0); every
    // other row's error is a number above 0; the report's scheme scores worse than the
    // default, over the bubbles' pixels.
    for c in [3, 4, 10, 11] {
        assert_eq!(number("reference", c), 0.0, "the reference's column {c}");
    }
    for name in ["seed", "no-reflections", "seed-layered", "adaptive"] {
        for c in [3, 4, 10, 11] {
            let v = number(name, c);
            assert!(v.is_finite() && v > 0.0, "{name} column {c}: {v}");
        }
    }
    assert!(
        number("seed", 10) > number("adaptive", 10),
        "seed {} against the default {}",
        number("seed", 10),
        number("adaptive", 10)
    );
    // Twins that differ only in how cube maps are captured render the same image: every
    // error column is equal (whole image 3..=5, bubble pixels 10..=11).
    for c in [3, 4, 5, 10, 11] {
        assert_eq!(
            number("seed-layered", c),
            number("seed", c),
            "column {c} of seed-layered and seed"
        );
    }
    // The floor is the frame without bubbles: timed, not scored (its difference from
    // the reference is the bubbles themselves), and every row's ratio is to it.
    let floor = number("no-bubbles", 1);
    assert!(floor > 0.0 && number("no-bubbles", 10).is_nan());
    for r in &rows {
        assert_eq!(r.len(), 14);
        assert_eq!(r[9], "seeded");
        assert!(r[1].parse::<f64>().unwrap() > 0.0, "{r:?}");
        assert_eq!(r[12].parse::<f64>().unwrap(), floor, "{r:?}");
    }
    // The terminal reads without the docs: a header, a table, the verdicts; no CSV.
    assert!(
        out.contains("bubbles bench: ") && out.contains("x no-bubbles"),
        "{out}"
    );
    assert!(
        out.contains("*adaptive") && out.contains("Scene `seeded`: the frame without bubbles"),
        "{out}"
    );
    assert!(!out.contains(",seeded,"), "{out}");
    let md = std::fs::read_to_string(d.join("report.md")).unwrap();
    assert!(
        md.contains("GL_RENDERER") && md.contains("| seeded | reference |"),
        "{md}"
    );
    assert!(md.contains("the bubbles cover"), "{md}");
    let png = image::open(d.join("pareto.png")).unwrap();
    assert!(png.width() >= 800);
    // Any scene file, by --scene.
    let busy = dir("bench-busy");
    let scene = integration_tests::repo_root().join("assets/scenes/bench-busy.toml");
    let (rows, _) = rows_of(
        &busy,
        &["--scene", s(&scene), "--configs", "seed", "--repeats", "1"],
    );
    assert!(rows.iter().all(|r| r[9] == "bench-busy") && rows.len() == 3);
    println!(
        "bench quick: {} configurations; {}",
        rows.len(),
        out.lines()
            .find(|l| l.starts_with("Scene `seeded`: the"))
            .unwrap_or("")
    );
}
