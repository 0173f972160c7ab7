//! Helpers for the GL integration tests: contexts on a named backend (a test that
//! cannot get one fails and says why — it never skips), golden-image comparison with
//! ꟻLIP, and an Xvfb display for the window tests.
//!
//! Golden images live in `tests/golden/`. A missing one fails the test. Regenerate
//! them only on purpose, from one named backend, then review them:
//! `UPDATE_GOLDEN=egl cargo test --workspace --release` (see docs/testing.md). The named
//! backend writes every golden image; the other backend (and the window) are compared
//! against what it wrote in the same run, so a backend difference still fails.

use framework::{BackendChoice, HeadlessContext};
use std::path::{Path, PathBuf};

/// The pixels of `a` and `b` (the same size) that differ by more than `levels` in any
/// colour channel, and the largest difference in any.
pub fn differing_pixels(a: &image::RgbaImage, b: &image::RgbaImage, levels: u8) -> (usize, u8) {
    let mut count = 0;
    let mut worst = 0;
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d = (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap_or(0);
        worst = worst.max(d);
        count += (d > levels) as usize;
    }
    (count, worst)
}

/// The largest of `values`, and NaN when any is NaN: `f32::max` drops a NaN, so a fold
/// with it would let a non-finite result pass a bound it should fail.
pub fn largest(values: impl IntoIterator<Item = f32>) -> f32 {
    values.into_iter().fold(0.0f32, |worst, v| {
        if v.is_nan() || worst.is_nan() {
            f32::NAN
        } else {
            worst.max(v)
        }
    })
}

/// Both headless backends; GL tests run on each.
pub const BACKENDS: [BackendChoice; 2] = [BackendChoice::Egl, BackendChoice::Osmesa];

/// A headless context on `backend`, held for the test's turn at the GL (see
/// [`TestContext`]). Panics with the backend's own error if it cannot be made: a GL test
/// must fail, not skip, when its context is missing.
pub fn context(backend: BackendChoice) -> TestContext {
    let _ = env_logger::builder().is_test(true).try_init();
    let turn = GlTurn::take();
    match HeadlessContext::new(backend) {
        Ok(context) => TestContext {
            context,
            _turn: turn,
        },
        Err(e) => panic!(
            "cannot create a {backend:?} GL context: {e}\n\
             (Debian: apt-get install libegl1 libgl1-mesa-dri libosmesa6)"
        ),
    }
}

/// A test's GL context. While one exists, GL tests on other threads of the same test
/// binary wait: Mesa 22.3's llvmpipe shares one screen between the contexts of a
/// process, and a texture allocated in one context while another thread draws in its
/// own crashed inside `swrast_dri.so` (SIGSEGV in CI, and here in 2 of 13 paired runs
/// of the stability tests; with turns, none in 60). Tests still run in parallel with
/// each other's CPU work, and test binaries are separate processes.
///
/// Dereferences to [`HeadlessContext`]. Fields drop in order: the context first, then
/// the turn.
pub struct TestContext {
    context: HeadlessContext,
    _turn: GlTurn,
}

impl std::ops::Deref for TestContext {
    type Target = HeadlessContext;
    fn deref(&self) -> &HeadlessContext {
        &self.context
    }
}

/// One thread's hold on the process-wide GL turn; re-entrant, so a test may hold two
/// contexts at once.
struct GlTurn {
    guard: Option<std::sync::MutexGuard<'static, ()>>,
}

static GL_TURN: std::sync::Mutex<()> = std::sync::Mutex::new(());

thread_local! {
    /// How many [`GlTurn`]s this thread holds.
    static HELD: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

impl GlTurn {
    fn take() -> GlTurn {
        let guard = if HELD.get() == 0 {
            // A test that panicked while holding the turn poisons it; the next test
            // still gets its turn (its own context is new).
            Some(
                GL_TURN
                    .lock()
                    .unwrap_or_else(|poisoned| poisoned.into_inner()),
            )
        } else {
            None
        };
        HELD.set(HELD.get() + 1);
        GlTurn { guard }
    }
}

impl Drop for GlTurn {
    fn drop(&mut self) {
        HELD.set(HELD.get() - 1);
        drop(self.guard.take());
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

/// A stale map and its corrected version against a fresh capture (the parallax and the
/// lamp correction tests): saves the three images as `{test}_{fresh,stale,corrected}_
/// {backend}.png` in [`output_dir`] and returns the error of the stale and of the
/// corrected one.
pub fn stale_and_corrected(
    test: &str,
    backend: BackendChoice,
    fresh: &image::RgbaImage,
    stale: &image::RgbaImage,
    corrected: &image::RgbaImage,
) -> (ImageError, ImageError) {
    let (name, dir) = (backend_name(backend), output_dir());
    for (what, image) in [("fresh", fresh), ("stale", stale), ("corrected", corrected)] {
        image
            .save(dir.join(format!("{test}_{what}_{name}.png")))
            .unwrap();
    }
    (image_error(fresh, stale), image_error(fresh, corrected))
}

/// Live GL objects of each kind (names 1..=8000; GL hands out small names first).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct LiveObjects {
    /// Textures (2D, arrays, cube maps).
    pub textures: usize,
    /// Framebuffer objects.
    pub framebuffers: usize,
    /// Buffer objects.
    pub buffers: usize,
    /// Linked programs.
    pub programs: usize,
    /// Vertex array objects.
    pub vertex_arrays: usize,
    /// Shader objects (deleted once linked, so normally none).
    pub shaders: usize,
}

/// Counts the live GL objects of `context` (for leak tests: equal before and after).
pub fn live_objects(context: &framework::GlContext) -> LiveObjects {
    use glow::HasContext;
    let gl = context.gl();
    use std::num::NonZeroU32;
    let mut c = LiveObjects::default();
    for i in 1..=8000u32 {
        let n = NonZeroU32::new(i).expect("i > 0");
        unsafe {
            c.textures += gl.is_texture(glow::NativeTexture(n)) as usize;
            c.framebuffers += gl.is_framebuffer(glow::NativeFramebuffer(n)) as usize;
            c.buffers += gl.is_buffer(glow::NativeBuffer(n)) as usize;
            c.programs += gl.is_program(glow::NativeProgram(n)) as usize;
            c.vertex_arrays += context.is_vertex_array(n.get()) as usize;
            c.shaders += gl.is_shader(glow::NativeShader(n)) as usize;
        }
    }
    c
}

/// Gates for a golden comparison: perceptual (ꟻLIP) and per pixel, so that neither a
/// few badly wrong pixels (which a mean and a 99th percentile let through: 1 % may be
/// anything) nor a faint change everywhere passes.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// Largest allowed mean ꟻLIP.
    pub mean: f32,
    /// Largest allowed 99th-percentile ꟻLIP.
    pub p99: f32,
    /// Largest allowed difference of any channel of any pixel, in levels of 255.
    pub max_levels: u8,
    /// How many pixels may be more than 4 levels off in some channel.
    pub over_4_levels: usize,
}

/// Images of the same code on llvmpipe, on either backend and any thread count: today
/// every golden but the shoe's is bit-identical to its file on both backends; the gate
/// allows a level of rounding and no more.
pub const SAME_RENDERER: Tolerance = Tolerance {
    mean: 1e-4,
    p99: 1e-3,
    max_levels: 1,
    over_4_levels: 0,
};

/// The environment variable that regenerates golden images: `UPDATE_GOLDEN=egl` or
/// `UPDATE_GOLDEN=osmesa` names the one backend whose images are written.
pub const UPDATE_GOLDEN: &str = "UPDATE_GOLDEN";

/// Compares `image`, rendered by `source` (`egl`, `osmesa`, `window`), with
/// `tests/golden/{name}.png`; when `UPDATE_GOLDEN` names `source`, writes it there
/// first. Saves the image under `target/test-output/` either way.
pub fn check_golden(
    name: &str,
    source: &str,
    image: &image::RgbaImage,
    tolerance: Tolerance,
) -> ImageError {
    let actual_path = output_dir().join(format!("{name}-{source}.png"));
    image.save(&actual_path).expect("write test output");
    let golden = repo_root().join("tests/golden").join(format!("{name}.png"));
    match std::env::var(UPDATE_GOLDEN) {
        Ok(b) if b == source && (b == "egl" || b == "osmesa") => {
            // Through a temporary file and a rename: a test reading the golden in
            // parallel sees the old file or the new one, never half of one. The
            // writer is not compared against what it wrote; the other sources are.
            let staged = golden.with_extension("png.tmp");
            image
                .save_with_format(&staged, image::ImageFormat::Png)
                .expect("write golden image");
            std::fs::rename(&staged, &golden).expect("rename the golden image into place");
            eprintln!("updated {} from {source}", golden.display());
            return image_error(image, image);
        }
        Ok(b) if b == "egl" || b == "osmesa" => {}
        Ok(other) if !other.is_empty() => panic!(
            "{UPDATE_GOLDEN}={other}: name the backend that writes the golden images \
             (egl or osmesa); the other is compared against them"
        ),
        _ => {}
    }
    let reference = match image::open(&golden) {
        Ok(i) => i.to_rgba8(),
        Err(e) => panic!(
            "missing golden image {} ({e}); render it with UPDATE_GOLDEN=egl and review it",
            golden.display()
        ),
    };
    let err = image_error(&reference, image);
    let (over_4, _) = differing_pixels(&reference, image, 4);
    eprintln!(
        "{name}: flip mean {:.5} p99 {:.5} psnr {:.1} dB, largest difference {} levels, {over_4} \
         px over 4 (gates {:.4} / {:.4} / {} / {})",
        err.flip_mean,
        err.flip_p99,
        err.psnr_db,
        err.max_diff,
        tolerance.mean,
        tolerance.p99,
        tolerance.max_levels,
        tolerance.over_4_levels
    );
    assert!(
        err.flip_mean <= tolerance.mean
            && err.flip_p99 <= tolerance.p99
            && err.max_diff <= tolerance.max_levels
            && over_4 <= tolerance.over_4_levels,
        "{name}: differs from {}: {err:?}, {over_4} px over 4 levels; see {}",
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
            // Ours once its lock names our child and its socket exists. Two tests
            // starting servers at once both pick the first free number; the one whose
            // server lost the lock (and exited) moves on to the next number instead of
            // borrowing the other's server, which its owner stops when it is done.
            let mine = child.id().to_string();
            let mut ready = false;
            for _ in 0..100 {
                if child.try_wait().ok().flatten().is_some() {
                    break;
                }
                let lock = std::fs::read_to_string(format!("/tmp/.X{n}-lock"));
                if lock.is_ok_and(|l| l.trim() == mine)
                    && Path::new(&format!("/tmp/.X11-unix/X{n}")).exists()
                {
                    ready = true;
                    break;
                }
                std::thread::sleep(std::time::Duration::from_millis(50));
            }
            if ready {
                return XDisplay {
                    display,
                    child: Some(child),
                };
            }
            let _ = child.kill();
            let _ = child.wait();
        }
        panic!("no X display of :90..:140 was free, or Xvfb did not come up within 5 s on one");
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

/// Runs `bin render --scene scene` (EGL, 32×18) and checks that it was refused: exit
/// status 2, a message naming every one of `mentions`, no panic, and no image written.
/// `bin` is the crate's `env!("CARGO_BIN_EXE_bubbles")`.
pub fn assert_render_refused(bin: &str, scene: &Path, mentions: &[&str]) {
    let out = scene.with_extension("png");
    let o = std::process::Command::new(bin)
        .args([
            "render",
            "--backend",
            "egl",
            "--width",
            "32",
            "--height",
            "18",
            "--scene",
        ])
        .arg(scene)
        .arg("--out")
        .arg(&out)
        .output()
        .expect("run the program");
    let err = String::from_utf8_lossy(&o.stderr);
    let what = scene.display();
    assert_eq!(o.status.code(), Some(2), "{what}: {err}");
    for m in mentions {
        assert!(err.contains(m), "{what}: expected '{m}' in: {err}");
    }
    assert!(!err.contains("panicked"), "{what}: {err}");
    assert!(!out.exists(), "{what}: an output was written");
}
