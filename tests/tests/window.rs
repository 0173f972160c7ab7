//! The window backend under Xvfb: a real window opens, renders a few frames of the
//! deferred demo, is read back and closes. Its image matches the headless golden image
//! of the same scene. Xvfb is started by the test when no `DISPLAY` is set.

use integration_tests::{check_golden, output_dir, XDisplay, SAME_RENDERER};

#[test]
fn window_renders_frames_under_xvfb_and_matches_headless() {
    let display = XDisplay::get();
    let out = output_dir().join("window_probe.png");
    let _ = std::fs::remove_file(&out);
    let result = std::process::Command::new(env!("CARGO_BIN_EXE_window_probe"))
        .args(["192", "108", "4", out.to_str().unwrap()])
        .env("DISPLAY", &display.display)
        .output()
        .expect("run window_probe");
    let stdout = String::from_utf8_lossy(&result.stdout);
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(
        result.status.success(),
        "window_probe failed: {stdout}\n{stderr}"
    );
    assert!(stdout.contains("rendered 4 frames"), "{stdout}");
    let image = image::open(&out).expect("probe wrote its PNG").to_rgba8();
    assert_eq!(image.dimensions(), (192, 108));
    // The same scene, camera and time as the headless golden image.
    check_golden("deferred_scene", "window", &image, SAME_RENDERER);
}
