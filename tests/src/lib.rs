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

/// Error statistics of one image against another.
#[derive(Clone, Copy, Debug)]
pub struct ImageError {
    /// Mean ꟻLIP error (0 = identical, 1 = maximal).
    pub flip_mean: f32,
    /// 99th percentile of the ꟻLIP error.
    pub flip_p99: f32,
    /// PSNR in dB over RGB (infinite when identical).
    pub psnr_db: f64,
    /// The largest difference of any channel of any pixel, in 8-bit levels.
    pub max_diff: u8,
}

fn rgb(image: &image::RgbaImage) -> Vec<u8> {
    image.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect()
}

/// ꟻLIP and PSNR of `test` against `reference` (same size).
pub fn image_error(reference: &image::RgbaImage, test: &image::RgbaImage) -> ImageError {
    assert_eq!(
        reference.dimensions(),
        test.dimensions(),
        "image sizes differ"
    );
    let (w, h) = reference.dimensions();
    let a = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(reference));
    let b = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(test));
    let error = nv_flip::flip(a, b, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    let mut pool = nv_flip::FlipPool::from_image(&error);
    let (ra, rb) = (rgb(reference), rgb(test));
    let mse = ra
        .iter()
        .zip(&rb)
        .map(|(&x, &y)| (x as f64 - y as f64).powi(2))
        .sum::<f64>()
        / ra.len() as f64;
    let psnr_db = if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    };
    let max_diff = ra
        .iter()
        .zip(&rb)
        .map(|(&x, &y)| x.abs_diff(y))
        .max()
        .unwrap_or(0);
    ImageError {
        max_diff,
        flip_mean: pool.mean(),
        flip_p99: pool.get_percentile(0.99, true),
        psnr_db,
    }
}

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
            if Path::new(&format!("/tmp/.X11-unix/X{n}")).exists()
                || Path::new(&format!("/tmp/.X{n}-lock")).exists()
            {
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

impl Drop for XDisplay {
    fn drop(&mut self) {
        if let Some(c) = self.child.as_mut() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}
