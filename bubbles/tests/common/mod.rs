//! Helpers the command-line tests share: a clean folder per test, a run of `bubbles`
//! that cannot hang the suite, a folder's listing.
#![allow(dead_code)] // each test file uses some of them

pub mod content;

use integration_tests::output_dir;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

pub fn dir(name: &str) -> PathBuf {
    // One folder per test file (its crate) and test: files run in parallel.
    let d = output_dir().join(env!("CARGO_CRATE_NAME")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

pub fn listing(d: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Runs `bubbles` with `args` and `env`, killing it after 60 s (a hang fails the test).
pub fn run(args: &[String], env: &[(&str, &str)]) -> (Output, Duration) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_bubbles"));
    cmd.args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    for (k, v) in env {
        cmd.env(k, v);
    }
    let start = Instant::now();
    let mut child = cmd.spawn().expect("run bubbles");
    // Keep stdin open and silent: a program that reads it would block, not see EOF.
    let _stdin = child.stdin.take();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > Duration::from_secs(60) {
            child.kill().unwrap();
            panic!("bubbles {args:?} hung for 60 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    (child.wait_with_output().unwrap(), start.elapsed())
}

pub fn p(path: &Path) -> &str {
    path.to_str().unwrap()
}
