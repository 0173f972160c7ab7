//! Bad input is refused with a clear error naming the file, line, column and field —
//! never a panic. One line is printed per case.

use bubbles::scene::{self, SceneError, MAX_SCENE_BYTES};
use integration_tests::output_dir;
use proptest::prelude::*;
use std::path::{Path, PathBuf};

fn parse(text: &str) -> Result<scene::Scene, SceneError> {
    scene::parse(text, Path::new("case.toml"))
}

fn file(name: &str, bytes: &[u8]) -> PathBuf {
    let d = output_dir().join("bad_input");
    std::fs::create_dir_all(&d).unwrap();
    let p = d.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// (name, scene text, what the error must mention, expected line)
const CASES: &[(&str, &str, &str, usize)] = &[
    ("not TOML", "this is not toml at all", "", 1),
    ("truncated", "[render]\nwidth = 100\n[camera]\nposition = [1, 2", "", 4),
    ("wrong type", "[render]\nwidth = \"wide\"\n", "render.width", 2),
    ("wrong type in a bubble", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1\n[[bubble]]\ncenter = [0, 0, 0]\nradius = \"big\"\n", "bubble[1].radius", 6),
    ("vector too short", "[camera]\nposition = [1, 2]\n", "camera.position", 2),
    ("vector too long", "[camera]\ntarget = [1, 2, 3, 4]\n", "camera.target", 2),
    ("vector of strings", "[camera]\ntarget = [\"a\", 2, 3]\n", "camera.target", 2),
    ("misspelt key", "[render]\nwidht = 100\n", "did you mean `width`", 2),
    ("misspelt table", "[camra]\nnear = 1\n", "did you mean `camera`", 1),
    ("misspelt bubble key", "[[bubble]]\ncenter = [0, 0, 0]\nradious = 1\n", "did you mean `radius`", 3),
    ("NaN radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = nan\n", "bubble[0].radius", 3),
    ("infinite radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = inf\n", "bubble[0].radius", 3),
    ("negative radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = -1.0\n", "bubble[0].radius", 3),
    ("zero radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 0.0\n", "bubble[0].radius", 3),
    ("absurd radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1e30\n", "bubble[0].radius", 3),
    ("NaN centre", "[[bubble]]\ncenter = [0, nan, 0]\nradius = 1\n", "bubble[0].center", 2),
    ("zero fov", "[camera]\nfov_y_deg = 0.0\n", "camera.fov_y_deg", 2),
    ("fov 180", "[camera]\nfov_y_deg = 180.0\n", "camera.fov_y_deg", 2),
    ("far before near", "[camera]\nnear = 5.0\nfar = 1.0\n", "camera.far", 3),
    ("degenerate camera", "[camera]\nposition = [1, 2, 3]\ntarget = [1, 2, 3]\n", "camera.target", 3),
    ("negative intensity", "[[light]]\nposition = [0, 1, 0]\nintensity = -3.0\n", "light[0].intensity", 3),
    ("negative colour", "[[light]]\nposition = [0, 1, 0]\ncolor = [1, -1, 0]\n", "light[0].color", 3),
    ("negative time", "[render]\ntime = -1.0\n", "render.time", 2),
    ("infinite time", "[render]\ntime = inf\n", "render.time", 2),
    ("unknown mode", "[render]\nmode = \"glossy\"\n", "glossy", 2),
    ("unknown noise", "[render]\nnoise = \"perlin\"\n", "perlin", 2),
    ("zero width", "[render]\nwidth = 0\n", "render.width", 2),
    ("absurd height", "[render]\nheight = 100000\n", "render.height", 2),
    ("zero cube size", "[render]\ncube_size = 0\n", "render.cube_size", 2),
    ("zero exposure", "[render]\nexposure = 0.0\n", "render.exposure", 2),
    ("missing radius", "[[bubble]]\ncenter = [0, 0, 0]\n", "radius", 1),
    ("bubble not a table", "bubble = 3\n", "", 1),
    ("unknown preset", "[reflections]\npreset = \"always\"\n", "reflections.preset", 2),
    ("unknown capture", "[reflections]\ncapture = \"layerd\"\n", "reflections.capture", 2),
    ("negative budget", "[reflections]\nbudget_faces = -1\n", "reflections.budget_faces", 2),
    ("zero interval", "[reflections]\ninterval = 0\n", "reflections.interval", 2),
    ("budget without adaptive", "[reflections]\nerror_budget = 0.01\n", "reflections.error_budget", 2),
];

#[test]
fn every_bad_scene_is_refused_with_file_line_and_field() {
    for &(name, text, mention, line) in CASES {
        let e = parse(text).expect_err(name);
        let shown = e.to_string();
        println!("bad input {name:>22}: {shown}");
        assert!(shown.starts_with("case.toml:"), "{name}: {shown}");
        assert!(
            shown.contains(mention),
            "{name}: expected '{mention}' in {shown}"
        );
        assert_eq!(e.line, line, "{name}: {shown}");
        assert!(!shown.contains('\n'), "{name}: one line: {shown}");
    }
}

#[test]
fn bad_files_are_refused() {
    let utf8 = file(
        "invalid_utf8.toml",
        b"[render]\nwidth = 100\n\xff\xfe = 1\n",
    );
    let e = scene::load(&utf8).unwrap_err();
    println!("bad input {:>22}: {e}", "invalid UTF-8");
    assert!(
        e.to_string().contains("invalid_utf8.toml:3:1") && e.message.contains("UTF-8"),
        "{e}"
    );

    let nested = file(
        "nested.toml",
        format!("x = {}{}\n", "[".repeat(50_000), "]".repeat(50_000)).as_bytes(),
    );
    let e = scene::load(&nested).unwrap_err();
    println!("bad input {:>22}: {e}", "deeply nested arrays");
    assert!(e.to_string().contains("nested.toml:1:"), "{e}");

    // A 100 MB file is refused from its size alone, without reading it.
    let big = output_dir().join("bad_input/huge.toml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(100 << 20).unwrap();
    let e = scene::load(&big).unwrap_err();
    println!("bad input {:>22}: {e}", "100 MB file");
    assert!(e.message.contains(&MAX_SCENE_BYTES.to_string()), "{e}");
    std::fs::remove_file(&big).unwrap();

    let missing = scene::load(Path::new("/nonexistent/scene.toml")).unwrap_err();
    assert!(missing.to_string().contains("/nonexistent/scene.toml"));

    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let bytes: Vec<u8> = (0..4096)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state as u8
        })
        .collect();
    let random = file("random.toml", &bytes);
    let e = scene::load(&random).unwrap_err();
    println!("bad input {:>22}: {e}", "random bytes");
}

#[test]
fn big_wobble_is_clamped_not_refused() {
    let s = parse("[[bubble]]\ncenter = [0, 0, 0]\nradius = 1\nwobble_amplitude = 2.0\n").unwrap();
    assert_eq!(s.bubbles[0].wobble_amplitude, scene::MAX_WOBBLE);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    /// Any string is a valid scene or an error, never a panic.
    #[test]
    fn any_text_parses_or_errors(text in "\\PC{0,200}") {
        let _ = parse(&text);
    }

    /// Text that looks like a scene, with random keys and values, never panics either.
    #[test]
    fn scene_like_text_never_panics(
        table in prop::sample::select(vec!["render", "camera", "[bubble]", "[light]", "environment", "x"]),
        key in prop::sample::select(vec!["width", "height", "mode", "time", "radius", "center", "position", "target", "near", "far", "fov_y_deg", "frames", "cube_size", "seed", "drift", "color"]),
        value in prop::sample::select(vec!["0", "-1", "1e308", "-0.0", "nan", "inf", "\"final\"", "[0,0,0]", "[1e300, -1e300, 0]", "[]", "true", "18446744073709551615", "{}"]),
    ) {
        let text = format!("[{table}]\n{key} = {value}\ncenter = [0, 0, 0]\nradius = 1\nposition = [0, 1, 0]\n");
        let _ = parse(&text);
    }
}
