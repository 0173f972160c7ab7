//! The ladder of examples (`framework/examples/01_*` … `08_*`, the teaching reference):
//! each runs headless on both backends and matches its golden image; lesson 7 also in a
//! real window under Xvfb, whose first frame matches the same golden image.

use integration_tests::{
    backend_name, check_golden, output_dir, Tolerance, XDisplay, BACKENDS, SAME_RENDERER,
};
use std::path::PathBuf;
use std::process::Command;

/// Where cargo put the examples: `target/<profile>/examples/`, beside this test's `deps/`.
fn example(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test's path");
    let dir = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("target/<profile>");
    let path = dir.join("examples").join(name);
    assert!(
        path.exists(),
        "{} is built by `cargo test` (the examples of the framework package)",
        path.display()
    );
    path
}

fn run(name: &str, args: &[&str]) -> image::RgbaImage {
    let out = output_dir().join(format!(
        "{name}-{}.png",
        args.join("_").replace(['-', '/'], "")
    ));
    let o = Command::new(example(name))
        .args(args)
        .arg(if name == "07_window" {
            "--headless-out"
        } else {
            "--out"
        })
        .arg(&out)
        .output()
        .expect("run the example");
    assert!(
        o.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    image::open(&out).expect("its PNG").to_rgba8()
}

const LESSONS: [&str; 8] = [
    "01_triangle",
    "02_textured_mesh",
    "03_scene_graph",
    "04_deferred_shading",
    "05_render_to_texture",
    "06_cube_map_capture",
    "07_window",
    "08_frame_graph",
];

#[test]
fn every_lesson_matches_its_golden_image_on_both_backends() {
    let mut images = Vec::new();
    for backend in BACKENDS {
        let b = backend_name(backend);
        for lesson in LESSONS {
            let image = run(
                lesson,
                &["--backend", b, "--width", "160", "--height", "90"],
            );
            check_golden(&format!("example_{lesson}"), b, &image, SAME_RENDERER);
            let colours: std::collections::HashSet<_> = image.pixels().map(|p| p.0).collect();
            assert!(
                colours.len() > 4,
                "{lesson}: a picture, not a clear colour ({} colours)",
                colours.len()
            );
            images.push(image);
        }
    }
    // Each lesson draws something of its own.
    for i in 0..LESSONS.len() {
        for j in i + 1..LESSONS.len() {
            if !(LESSONS[i].starts_with("04") && LESSONS[j].starts_with("07")) {
                assert!(
                    images[i] != images[j],
                    "{} and {} drew the same image",
                    LESSONS[i],
                    LESSONS[j]
                );
            }
        }
    }
    assert!(
        images[3] == images[6],
        "lesson 7's headless frame is lesson 4's scene at the same time"
    );
}

#[test]
fn lesson_7_in_a_window_matches_its_headless_frame() {
    let display = XDisplay::get();
    let shot = output_dir().join("example_07_window-window.png");
    let o = Command::new(example("07_window"))
        .args([
            "--width",
            "160",
            "--height",
            "90",
            "--still",
            "--exit-after",
            "2",
            "--screenshot",
        ])
        .arg(&shot)
        .env("DISPLAY", &display.display)
        .output()
        .expect("run lesson 7");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let image = image::open(&shot).expect("the screenshot").to_rgba8();
    // The window's fly camera rebuilds the rotation from its yaw and pitch, a few ulps
    // off the scene's own, so a pixel on an edge may round to the next level (one of
    // 14 400 does): the same frame, but ꟻLIP's filter spreads that one pixel over about
    // 1 % of a 160×90 image, past SAME_RENDERER's 99th percentile.
    let rounded_camera = Tolerance {
        p99: 0.02,
        ..SAME_RENDERER
    };
    check_golden("example_07_window", "window", &image, rounded_camera);
}

#[test]
fn lesson_8_reports_what_its_graph_culled_and_why() {
    let out = output_dir().join("example_08_report.png");
    let o = Command::new(example("08_frame_graph"))
        .args(["--width", "64", "--height", "36", "--out"])
        .arg(&out)
        .output()
        .expect("run lesson 8");
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for line in [
        "ran: gbuffer, composite, tonemap",
        "culled: normals view (Unread)",
        "culled: sky probe (UpToDate)",
    ] {
        assert!(text.contains(line), "expected '{line}' in: {text}");
    }
}
