//! What must work on the command line as it does for a careful user: links followed and
//! permissions kept, long names written, a binary moved away from the repository
//! rendering the same image, and every program's `--help` without a window.

mod common;

use common::{dir, listing, p, run};
use integration_tests::{image_error, repo_root};
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::Command;

#[test]
fn links_are_followed_permissions_kept_and_long_names_written() {
    let d = dir("written");
    let target = d.join("real.png");
    std::fs::write(&target, b"old").unwrap();
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o600)).unwrap();
    let link = d.join("link.png");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let long = d.join(format!("{}.png", "n".repeat(250)));
    for out in [&link, &long] {
        let args = [
            "render",
            "--width",
            "48",
            "--height",
            "27",
            "--reflections",
            "off",
            "--out",
            p(out),
        ]
        .map(String::from);
        let (o, _) = run(&args, &[]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    let meta = std::fs::metadata(&target).unwrap();
    assert_eq!(meta.permissions().mode() & 0o777, 0o600, "mode kept");
    assert_eq!(
        image::open(&target).unwrap().width(),
        48,
        "the link's target was written"
    );
    assert_eq!(image::open(&long).unwrap().width(), 48);
    let mut names = listing(&d);
    names.retain(|n| n.starts_with('.'));
    assert!(names.is_empty(), "temporaries left: {names:?}");
}

#[test]
fn a_binary_moved_away_from_the_repository_renders_the_same_image() {
    let d = dir("moved");
    let moved = d.join("bubbles");
    std::fs::copy(env!("CARGO_BIN_EXE_bubbles"), &moved).unwrap();
    let args = ["render", "--width", "96", "--height", "54", "--out"];
    let render = |exe: &Path, cwd: &Path, out: &str, from_disk: bool| {
        let mut cmd = Command::new(exe);
        cmd.args(args).arg(out).current_dir(cwd);
        cmd.env_remove("FRAMEWORK_SHADERS")
            .env_remove("FRAMEWORK_ASSETS");
        if from_disk {
            cmd.env("FRAMEWORK_SHADERS", repo_root().join("shaders"))
                .env("FRAMEWORK_ASSETS", repo_root().join("assets"));
        }
        // A copy just written can be "busy" for a moment: another test thread that
        // spawned a process while the copy's file was open for writing passed the open
        // descriptor to its child (fork), and exec refuses a file open for writing.
        // Waiting for that child is the known remedy (rust-lang/rust#114554).
        let mut tries = 0;
        let o = loop {
            match cmd.output() {
                Err(e) if e.kind() == std::io::ErrorKind::ExecutableFileBusy && tries < 100 => {
                    tries += 1;
                    std::thread::sleep(std::time::Duration::from_millis(50));
                }
                other => break other.unwrap(),
            }
        };
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        image::open(cwd.join(out)).unwrap().to_rgba8()
    };
    let embedded = render(&moved, &d, "moved.png", false);
    let repository = render(
        Path::new(env!("CARGO_BIN_EXE_bubbles")),
        &d,
        "repo.png",
        true,
    );
    let e = image_error(&repository, &embedded);
    println!("moved binary: embedded shaders and assets against the repository's files: max diff {} levels", e.max_diff);
    assert!(embedded == repository, "{e:?}");
}

#[test]
fn every_program_prints_its_help_without_opening_a_window() {
    let examples = std::env::current_exe()
        .unwrap()
        .parent()
        .and_then(Path::parent)
        .unwrap()
        .join("examples");
    let mut programs = vec![PathBuf::from(env!("CARGO_BIN_EXE_bubbles"))];
    for e in [
        "01_triangle",
        "04_deferred_shading",
        "06_cube_map_capture",
        "07_window",
    ] {
        programs.push(examples.join(e));
    }
    for exe in programs {
        assert!(
            exe.exists(),
            "{} is built by the test command",
            exe.display()
        );
        let o = Command::new(&exe)
            .arg("--help")
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .unwrap();
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(
            o.status.success() && out.contains("Usage:"),
            "{}: {out}",
            exe.display()
        );
    }
}
