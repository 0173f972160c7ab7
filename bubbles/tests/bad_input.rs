//! Bad input is refused with a clear error naming the file, line, column and field —
//! never a panic. One line is printed per case.

use bubbles::cli::scene::{self, SceneError, MAX_SCENE_BYTES};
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

/// (name, scene text, what the error must mention — the field wherever there is one —,
/// expected line, expected column).
const CASES: &[(&str, &str, &str, usize, usize)] = &[
    ("not TOML", "this is not toml at all", "expected `=`", 1, 6),
    ("truncated", "[render]\nwidth = 100\n[camera]\nposition = [1, 2", "camera.position: unclosed array", 4, 17),
    ("wrong type", "[render]\nwidth = \"wide\"\n", "render.width: invalid type: string", 2, 9),
    ("wrong type in a bubble", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1\n[[bubble]]\ncenter = [0, 0, 0]\nradius = \"big\"\n", "bubble[1].radius", 6, 10),
    ("vector too short", "[camera]\nposition = [1, 2]\n", "camera.position: expected 3 numbers", 2, 12),
    ("vector too long", "[camera]\ntarget = [1, 2, 3, 4]\n", "camera.target: expected 3 numbers", 2, 10),
    ("vector of strings", "[camera]\ntarget = [\"a\", 2, 3]\n", "camera.target: invalid type", 2, 11),
    ("misspelt key", "[render]\nwidht = 100\n", "render.widht: unknown field `widht`", 2, 1),
    ("misspelt table", "[camra]\nnear = 1\n", "unknown field `camra`", 1, 2),
    ("misspelt bubble key", "[[bubble]]\ncenter = [0, 0, 0]\nradious = 1\n", "bubble[0].radious", 3, 1),
    ("NaN radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = nan\n", "bubble[0].radius: NaN must be > 0", 3, 10),
    ("infinite radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = inf\n", "bubble[0].radius: inf must be > 0", 3, 10),
    ("negative radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = -1.0\n", "bubble[0].radius: -1 must be > 0", 3, 10),
    ("zero radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 0.0\n", "bubble[0].radius: 0 must be > 0", 3, 10),
    ("absurd radius", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1e30\n", "bubble[0].radius: 1e30 must be > 0", 3, 10),
    ("NaN centre", "[[bubble]]\ncenter = [0, nan, 0]\nradius = 1\n", "bubble[0].center: component NaN", 2, 10),
    ("zero fov", "[camera]\nfov_y_deg = 0.0\n", "camera.fov_y_deg: 0 is out of range 1 ..= 170", 2, 13),
    ("fov 180", "[camera]\nfov_y_deg = 180.0\n", "camera.fov_y_deg: 180 is out of range", 2, 13),
    ("far before near", "[camera]\nnear = 5.0\nfar = 1.0\n", "camera.far: 1 must be greater than camera.near (5)", 3, 7),
    ("near below 1e-6", "[camera]\nnear = 1e-7\n", "camera.near: 1e-7 is below 1e-6", 2, 8),
    ("degenerate camera", "[camera]\nposition = [1, 2, 3]\ntarget = [1, 2, 3]\n", "camera.target: equals camera.position", 3, 10),
    ("negative intensity", "[[light]]\nposition = [0, 1, 0]\nintensity = -3.0\n", "light[0].intensity: -3 is out of range", 3, 13),
    ("negative colour", "[[light]]\nposition = [0, 1, 0]\ncolor = [1, -1, 0]\n", "light[0].color: components must be ≥ 0", 3, 9),
    ("negative time", "[render]\ntime = -1.0\n", "render.time: -1 is out of range", 2, 8),
    ("infinite time", "[render]\ntime = inf\n", "render.time: inf is out of range", 2, 8),
    ("time 1e308", "[render]\ntime = 1e308\n", "render.time: 1e308 is out of range 0 ..= 1000000000", 2, 8),
    ("unknown mode", "[render]\nmode = \"glossy\"\n", "render.mode: unknown mode 'glossy' (expected radial, noise, cubemap, final, underwater, physical)", 2, 8),
    ("unknown noise", "[render]\nnoise = \"perlin\"\n", "render.noise: unknown noise 'perlin' (expected webgl-noise or mcewan2011)", 2, 9),
    ("zero width", "[render]\nwidth = 0\n", "render.width: 0 is out of range 1 ..= 16384", 2, 9),
    ("absurd height", "[render]\nheight = 100000\n", "render.height: 100000 is out of range", 2, 10),
    ("zero frames", "[render]\nframes = 0\n", "render.frames: 0 is out of range 1 ..= 100000", 2, 10),
    ("zero cube size", "[render]\ncube_size = 0\n", "render.cube_size: 0 is out of range 1 ..= 4096", 2, 13),
    ("zero exposure", "[render]\nexposure = 0.0\n", "render.exposure: 0 must be > 0", 2, 12),
    ("memory budget not a size", "[render]\nmemory_budget = \"lots\"\n", "render.memory_budget: 'lots' is not a size", 2, 17),
    ("memory budget too small", "[render]\nmemory_budget = \"1MiB\"\n", "render.memory_budget: 1MiB is out of range", 2, 17),
    ("negative film thickness", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1\nfilm = { top_nm = -5 }\n", "bubble[0].film.top_nm: -5 is out of range 0 ..= 1500", 4, 19),
    ("film swirl above 1", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1\nfilm = { swirl = 2.5 }\n", "bubble[0].film.swirl: 2.5 is out of range 0 ..= 1", 4, 18),
    ("zero drain time", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1\nfilm = { drain_s = 0 }\n", "bubble[0].film.drain_s: 0 must be > 0", 4, 20),
    ("unknown film field", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1\nfilm = { thickness = 300 }\n", "unknown field `thickness`", 4, 10),
    ("missing model file", "[[model]]\npath = \"nowhere.obj\"\n", "model[0].path: ", 2, 8),
    ("zero model scale", "[[model]]\npath = \"../assets/models/ogre.obj\"\nscale = 0\n", "model[0].scale: 0 must be > 0", 3, 9),
    ("environment placement without a panorama", "[environment]\nexposure = 2.0\n", "environment: rotation_deg, exposure and intensity place an hdri; there is none", 2, 12),
    ("unknown anti-aliasing", "[render]\nantialias = \"msaa\"\n", "render.antialias: unknown anti-aliasing 'msaa' (expected none or fxaa)", 2, 13),
    ("missing radius", "[[bubble]]\ncenter = [0, 0, 0]\n", "bubble[0].radius: missing field `radius`", 1, 1),
    ("missing radius, second bubble", "[[bubble]]\ncenter = [0, 0, 0]\nradius = 1\n[[bubble]]\ncenter = [0, 0, 0]\n", "bubble[1].radius: missing field", 4, 1),
    ("bubble not a table", "bubble = 3\n", "bubble: invalid type: integer `3`, expected a sequence", 1, 10),
    ("unknown preset", "[reflections]\npreset = \"always\"\n", "reflections.preset: unknown reflections preset 'always'", 2, 10),
    ("unknown capture", "[reflections]\ncapture = \"layerd\"\n", "reflections.capture: unknown capture mode 'layerd'", 2, 11),
    ("negative budget", "[reflections.schedule]\nbudget_faces = -1\n", "reflections.schedule.budget_faces: -1 is out of range", 2, 16),
    ("zero interval", "[reflections.schedule]\ninterval = 0\n", "reflections.schedule.interval: 0 is out of range 1 ..= 1000", 2, 12),
    ("budget without adaptive", "[reflections.schedule]\nerror_budget = 0.01\n", "reflections.schedule.error_budget: only the adaptive policy", 2, 16),
    ("capture budget without adaptive", "[reflections.schedule]\nbudget_share = 0.5\n", "reflections.schedule.budget_share: only the adaptive policy", 2, 16),
    ("negative capture budget", "[reflections]\npreset = \"adaptive\"\n[reflections.schedule]\nbudget_share = -1\n", "reflections.schedule.budget_share: -1 is out of range", 4, 16),
    ("relight with six passes", "[reflections.freshness]\ninvalidation = true\nrelight = true\n", "reflections.freshness.relight: needs capture = \"layered\"", 3, 11),
    ("unknown surface", "[reflections.surface]\nkind = \"smooth\"\n", "reflections.surface.kind: unknown surface 'smooth' (expected mesh or exact)", 2, 8),
    ("a megabyte value", "[render]\nmode = \"{MB}\"\n", "render.mode: unknown mode 'xxxxxxxx", 2, 8),
];

#[test]
fn every_bad_scene_is_refused_with_file_line_and_field() {
    let megabyte = "x".repeat(1 << 20);
    for &(name, text, mention, line, column) in CASES {
        assert!(
            !mention.is_empty(),
            "{name}: every case says what the error must name"
        );
        let text = text.replace("{MB}", &megabyte);
        let e = parse(&text).expect_err(name);
        let shown = e.to_string();
        println!("bad input {name:>29}: {shown}");
        assert!(
            shown.starts_with(&format!("case.toml:{line}:{column}: ")),
            "{name}: expected line {line}, column {column}: {shown}"
        );
        assert!(
            shown.contains(mention),
            "{name}: expected '{mention}' in {shown}"
        );
        assert_eq!((e.line, e.column), (line, column), "{name}: {shown}");
        assert!(!shown.contains('\n'), "{name}: one line: {shown}");
        assert!(shown.len() < 400, "{name}: a {} byte message", shown.len());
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

    // A 100 MB file is refused from its size alone, without reading it; devices and
    // pipes (whose size says 0) are refused without reading, so they cannot hang.
    let big = output_dir().join("bad_input/huge.toml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(100 << 20).unwrap();
    let e = scene::load(&big).unwrap_err();
    println!("bad input {:>22}: {e}", "100 MB file");
    assert!(e.message.contains(&MAX_SCENE_BYTES.to_string()), "{e}");
    std::fs::remove_file(&big).unwrap();

    for device in ["/dev/zero", "/dev/urandom"] {
        let e = scene::load(Path::new(device)).unwrap_err();
        println!("bad input {device:>22}: {e}");
        assert!(e.message.contains("character device"), "{e}");
    }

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
