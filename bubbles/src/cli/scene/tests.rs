//! Unit tests of the scene parser (the bad-input table is in `bubbles/tests/bad_input.rs`).
use super::*;
use crate::reflections::settings::Policy;
use framework::render::CaptureMode;

fn err(text: &str) -> SceneError {
    parse(text, Path::new("s.toml")).unwrap_err()
}

#[test]
fn empty_file_is_the_defaults() {
    let s = parse("", Path::new("e.toml")).unwrap();
    assert_eq!(
        (s.render.width, s.render.height, s.render.mode),
        (640, 360, RenderMode::Final)
    );
    assert!(s.bubbles.is_empty() && s.courtyard);
}

#[test]
fn a_full_file_parses() {
    let s = parse(
        "[render]\nwidth = 200\nheight = 100\nmode = \"noise\"\ntime = 2.5\nnoise = \"mcewan2011\"\n\
         [camera]\nposition = [0, 1, 5]\ntarget = [0, 1, 0]\n\
         [[light]]\nposition = [1, 2, 3]\n\
         [[bubble]]\ncenter = [0, 1, 0]\nradius = 0.5\n[[bubble]]\ncenter = [1, 1, 0]\nradius = 0.25\nseed = 9\n",
        Path::new("f.toml"),
    )
    .unwrap();
    assert_eq!(s.render.mode, RenderMode::Noise);
    assert_eq!(s.render.noise, NoiseVariant::McEwan2011);
    assert_eq!(s.bubbles.len(), 2);
    assert_eq!((s.bubbles[0].seed, s.bubbles[1].seed), (0, 9));
    assert_eq!(s.lights[0].position, Vec3::new(1.0, 2.0, 3.0));
}

#[test]
fn the_reflections_table_sets_every_knob() {
    let s = parse(
        "[reflections]\npreset = \"adaptive\"\nface_size = 64\nbudget_faces = 5\n\
         error_budget = 0.01\ncapture = \"layered\"\nshare_distance = 0.5\nbudget_share = 0.25\n",
        Path::new("f.toml"),
    )
    .unwrap();
    let r = s.reflections;
    assert!(s.reflections_from_file);
    assert_eq!(
        (r.face_size, r.budget_faces, r.share_distance),
        (64, 5, 0.5)
    );
    assert_eq!(r.policy, Policy::Adaptive { error_budget: 0.01 });
    assert_eq!(r.capture, CaptureMode::Layered);
    assert_eq!(r.budget_share, 0.25);
    assert_eq!(
        parse("", Path::new("f.toml")).unwrap().reflections.capture,
        CaptureMode::SixPasses
    );
}

#[test]
fn errors_name_line_column_and_field() {
    let e = err("[render]\nwidth = 200\n\n[[bubble]]\ncenter = [0, 1, 0]\nradius = -1.0\n");
    assert_eq!((e.line, e.column), (6, 10), "{e}");
    assert!(e.message.contains("bubble[0].radius"), "{e}");
    assert!(e.to_string().starts_with("s.toml:6:10: "), "{e}");

    let e = err("[render]\nwidht = 200\n");
    assert_eq!(e.line, 2, "{e}");
    assert!(e.message.contains("widht"), "{e}");

    let e = err("[render]\nmode = \"glossy\"\n");
    assert_eq!(e.line, 2, "{e}");
    assert!(e.message.contains("glossy"), "{e}");

    let e = err("[camera]\nposition = [1, 2]\n");
    assert_eq!(e.line, 2, "{e}");

    let e = err("[camera]\nposition = [0, 1, 0]\ntarget = [0, 1, 0]\n");
    assert!(e.message.contains("camera.target"), "{e}");

    let e = err("[render]\ntime = nan\n");
    assert!(e.message.contains("render.time"), "{e}");

    let e = err("[[bubble]]\ncenter = [0, 1, 0]\n");
    assert!(e.message.contains("radius"), "missing required field: {e}");

    let e = err("this is not toml");
    assert_eq!(e.line, 1, "{e}");
}
