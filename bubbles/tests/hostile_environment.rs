//! The environment as a hostile or careless user sets it up: another Gallium driver,
//! Mesa overrides that crash the driver, one path for two outputs, a budget that refuses
//! a benchmark, a signal in the middle of a run.

mod common;

use common::content::*;
use common::dir;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

#[test]
fn softpipe_renders_six_pass_captures_without_layered_programs() {
    let d = dir("softpipe");
    let scene = scene_with_models(&d, &[], "");
    let out = d.join("softpipe.png");
    for capture in ["six-passes", "layered"] {
        let (o, _) = bubbles(
            &[
                "render",
                "--scene",
                scene.to_str().unwrap(),
                "--capture",
                capture,
                "--width",
                "32",
                "--height",
                "18",
                "--out",
                out.to_str().unwrap(),
            ],
            &[("GALLIUM_DRIVER", "softpipe")],
        );
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{capture}: {err}");
        assert!(!err.contains("error"), "{capture}: {err}");
        let image = image::open(&out).unwrap().to_rgba8();
        assert!(
            image.pixels().any(|p| p.0[..3] != [0, 0, 0]),
            "{capture}: black"
        );
    }
}

#[test]
fn mesa_overrides_that_crash_the_driver_are_an_error_naming_them() {
    let d = dir("overrides");
    let scene = scene_with_models(&d, &[], "");
    // (variable, value, backend, whether Mesa 22.3 crashes there): EGL refuses GLSL 1.10
    // itself, cleanly.
    for (name, value, backend, crashes) in [
        (
            "MESA_EXTENSION_OVERRIDE",
            "-GL_ARB_texture_float",
            "osmesa",
            true,
        ),
        (
            "MESA_EXTENSION_OVERRIDE",
            "-GL_ARB_texture_float",
            "egl",
            true,
        ),
        ("MESA_GLSL_VERSION_OVERRIDE", "110", "osmesa", true),
        ("MESA_GLSL_VERSION_OVERRIDE", "110", "egl", false),
    ] {
        let setting = format!("{name}={value}");
        let mentions = match crashes {
            true => vec![backend, "the driver crashed", &setting],
            false => vec![backend],
        };
        refused_with(&scene, &["--backend", backend], &[(name, value)], &mentions);
    }
}

#[test]
fn one_path_for_two_outputs_is_refused_and_nothing_is_written() {
    let d = dir("two_outputs");
    let g = d.join("g.png");
    let (o, _) = bubbles(
        &[
            "gradient",
            "--out",
            g.to_str().unwrap(),
            "--csv",
            g.to_str().unwrap(),
        ],
        &[],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("is the same file as"), "{err}");
    assert!(!g.exists());
}

#[test]
fn a_bench_refused_by_the_budget_leaves_no_folder() {
    let d = dir("bench_budget");
    let out = d.join("made-by-bench");
    let (o, _) = bubbles(
        &[
            "bench",
            "--quick",
            "--out-dir",
            out.to_str().unwrap(),
            "--memory-budget",
            "16MiB",
            // The row whose 256² faces the smallest budget cannot hold at this size.
            "--configs",
            "face-256",
        ],
        &[],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("memory budget"), "{err}");
    assert!(!out.exists(), "the refused bench left {}", out.display());
}

#[test]
fn an_interrupted_figures_run_leaves_no_staging_file() {
    let d = dir("interrupted");
    for signal in ["-INT", "-TERM"] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_bubbles"))
            .args(["figures", "--out-dir", d.to_str().unwrap()])
            .args(["--width", "320", "--height", "180", "--frames", "30"])
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // Wait until the first figure is staged, then interrupt.
        let start = Instant::now();
        let staged = |d: &Path| {
            std::fs::read_dir(d).unwrap().any(|e| {
                e.unwrap()
                    .file_name()
                    .to_string_lossy()
                    .starts_with(".out-")
            })
        };
        while !staged(&d) {
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "nothing was staged"
            );
            std::thread::sleep(Duration::from_millis(5));
        }
        let pid = child.id().to_string();
        assert!(Command::new("kill")
            .args([signal, &pid])
            .status()
            .unwrap()
            .success());
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(130), "{signal}");
        let left: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert!(left.is_empty(), "{signal}: left {left:?}");
    }
}

#[test]
fn the_light_scene_renders_alike_on_both_backends() {
    // The same case from the command line, as the issue met it: exit 0, no GL error.
    let d = dir("light_cli");
    let text = "[render]\nwidth = 64\nheight = 36\n[environment]\ncourtyard = false\n\
                [[light]]\nposition = [0, 50, 0]\nradius = 1\n\
                [[bubble]]\ncenter = [0.0, 1.8, 0.0]\nradius = 1.05\n";
    std::fs::write(d.join("light.toml"), text).unwrap();
    let a = renders(
        &d.join("light.toml"),
        &["--backend", "egl", "--mode", "physical"],
    );
    let b = renders(
        &d.join("light.toml"),
        &["--backend", "osmesa", "--mode", "physical"],
    );
    assert!(a == b);
}
