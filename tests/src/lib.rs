//! Helpers for the GL integration tests: contexts on a named backend (a test that
//! cannot get one fails and says why — it never skips), golden-image comparison with
//! ꟻLIP, and an Xvfb display for the window tests.
//!
//! Golden images live in `tests/golden/`. A missing one fails the test. Regenerate
//! them only on purpose, then review them:
//! `UPDATE_GOLDEN=1 cargo test --release -p integration-tests` (see the README).

use framework::{BackendChoice, HeadlessContext};
use std::path::{Path, PathBuf};

/// Both headless backends; GL tests run on each.
pub const BACKENDS: [BackendChoice; 2] = [BackendChoice::Egl, BackendChoice::Osmesa];

/// A headless context on `backend`. Panics with the backend's own error if it cannot
/// be made: a GL test must fail, not skip, when its context is missing.
pub fn context(backend: BackendChoice) -> HeadlessContext {
    let _ = env_logger::builder().is_test(true).try_init();
    match HeadlessContext::new(backend) {
        Ok(c) => c,
        Err(e) => panic!(
            "cannot create a {backend:?} GL context: {e}\n\
             (Debian: apt-get install libegl1 libgl1-mesa-dri libosmesa6)"
        ),
    }
}

/// A short name for file names.
pub fn backend_name(backend: BackendChoice) -> &'static str {
    match backend {
        BackendChoice::Egl => "egl",
        BackendChoice::Osmesa => "osmesa",
        BackendChoice::Auto => "auto",
    }
}

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Where tests write what they rendered (for looking at after a failure).
pub fn output_dir() -> PathBuf {
    let dir = repo_root().join("target/test-output");
    std::fs::create_dir_all(&dir).expect("create target/test-output");
    dir
}

pub use framework::metrics::{image_error, ImageError};

/// Gates for a golden comparison.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// Largest allowed mean ꟻLIP.
    pub mean: f32,
    /// Largest allowed 99th-percentile ꟻLIP.
    pub p99: f32,
}

/// Tolerance for images from the same renderer (llvmpipe on another thread count or
/// backend): tiny differences only.
pub const SAME_RENDERER: Tolerance = Tolerance {
    mean: 0.005,
    p99: 0.05,
};

/// Compares `image` with `tests/golden/{name}.png`, or writes it there when
/// `UPDATE_GOLDEN=1`. Saves the image under `target/test-output/` either way.
pub fn check_golden(name: &str, image: &image::RgbaImage, tolerance: Tolerance) -> ImageError {
    let actual_path = output_dir().join(format!("{name}.png"));
    image.save(&actual_path).expect("write test output");
    let golden = repo_root().join("tests/golden").join(format!("{name}.png"));
    if std::env::var_os("UPDATE_GOLDEN").is_some_and(|v| v == "1") {
        image.save(&golden).expect("write golden image");
        eprintln!("updated {}", golden.display());
    }
    let reference = match image::open(&golden) {
        Ok(i) => i.to_rgba8(),
        Err(e) => panic!(
            "missing golden image {} ({e}); render it with UPDATE_GOLDEN=1 and review it",
            golden.display()
        ),
    };
    let err = image_error(&reference, image);
    eprintln!(
        "{name}: flip mean {:.5} p99 {:.5} psnr {:.1} dB (gates {:.4}/{:.4})",
        err.flip_mean, err.flip_p99, err.psnr_db, tolerance.mean, tolerance.p99
    );
    assert!(
        err.flip_mean <= tolerance.mean && err.flip_p99 <= tolerance.p99,
        "{name}: differs from {}: {err:?}; see {}",
        golden.display(),
        actual_path.display()
    );
    err
}

/// A private X server for a window test: uses `$DISPLAY` when set, else starts `Xvfb`
/// on a free display number and stops it on drop. Panics if neither works.
pub struct XDisplay {
    /// The value for `DISPLAY`.
    pub display: String,
    child: Option<std::process::Child>,
}

impl XDisplay {
    /// Finds or starts a display.
    pub fn get() -> Self {
        if let Ok(d) = std::env::var("DISPLAY") {
            if !d.is_empty() {
                return XDisplay {
                    display: d,
                    child: None,
                };
            }
        }
        for n in 90..140 {
            if display_in_use(n) {
                continue;
            }
            let display = format!(":{n}");
            let mut child = std::process::Command::new("Xvfb")
                .args([
                    display.as_str(),
                    "-screen",
                    "0",
                    "1280x800x24",
                    "-nolisten",
                    "tcp",
                ])
                .stdout(std::process::Stdio::null())
                .stderr(std::process::Stdio::null())
                .spawn()
                .unwrap_or_else(|e| {
                    panic!("cannot start Xvfb ({e}); Debian: apt-get install xvfb")
                });
            for _ in 0..100 {
                if Path::new(&format!("/tmp/.X11-unix/X{n}")).exists() {
                    return XDisplay {
                        display,
                        child: Some(child),
                    };
                }
                std::thread::sleep(std::time::Duration::from_millis(50));
            }
            let _ = child.kill();
            let _ = child.wait();
            panic!("Xvfb {display} did not come up within 5 s");
        }
        panic!("no free X display number in :90..:140");
    }
}

/// Whether an X server holds display `n`: its lock file names a live process. A lock
/// left by a server that died (killed hard, it cannot clean up) does not count: Xvfb
/// replaces a stale lock itself.
fn display_in_use(n: u32) -> bool {
    match std::fs::read_to_string(format!("/tmp/.X{n}-lock")) {
        Ok(text) => match text.trim().parse::<u32>() {
            Ok(pid) => Path::new(&format!("/proc/{pid}")).exists(),
            Err(_) => true,
        },
        Err(_) => false,
    }
}

impl Drop for XDisplay {
    fn drop(&mut self) {
        if let Some(c) = self.child.as_mut() {
            // SIGTERM lets Xvfb remove its lock file and socket; SIGKILL would leave them.
            let terminated = std::process::Command::new("kill")
                .args(["-TERM", &c.id().to_string()])
                .status()
                .is_ok_and(|s| s.success());
            if !terminated {
                let _ = c.kill();
            }
            let _ = c.wait();
        }
    }
}
