//! Unit tests of the scene parser (the bad-input table is in `bubbles/tests/bad_input.rs`).
use super::*;
use crate::physics::noise::NoiseVariant;
use crate::reflections::settings::{FaceBubbles, FaceSize, Freshness, Schedule, Surface};
use crate::render::mode::RenderMode;
use framework::render::CaptureMode;
use glam::Vec3;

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
fn the_reflections_tables_set_every_knob() {
    let s = parse(
        "[reflections]\npreset = \"adaptive\"\ncapture = \"layered\"\nshare_distance = 0.5\n\
         [reflections.schedule]\nerror_budget = 0.01\nbudget_share = 0.25\n\
         [reflections.faces]\nsize = 64\n\
         [reflections.surface]\nin_faces = \"exact\"\n\
         [reflections.freshness]\nrelight = false\n\
         [reflections.corrections]\nlamps = false\n",
        Path::new("f.toml"),
    )
    .unwrap();
    let r = s.reflections;
    assert!(s.reflections_from_file);
    let adaptive = Schedule::Adaptive {
        error_budget: 0.01,
        budget_share: 0.25,
    };
    assert_eq!(
        (r.schedule, r.faces),
        (adaptive, FaceSize::ByScreen { max: 64 })
    );
    let exact = Surface::Exact {
        in_faces: FaceBubbles::Exact,
    };
    assert_eq!((r.surface, r.share_distance), (exact, 0.5));
    assert_eq!(r.freshness, Freshness::Invalidation { relight: false });
    assert!(r.corrections.parallax && !r.corrections.lamps);
    assert_eq!(r.capture, CaptureMode::Layered);
    // The fixed policy's keys, from the default preset.
    let s = parse(
        "[reflections.schedule]\ninterval = 4\nbudget_faces = 5\n[reflections.faces]\nby_screen = true\n",
        Path::new("f.toml"),
    )
    .unwrap();
    let fixed = Schedule::Fixed {
        interval: 4,
        budget_faces: 5,
    };
    assert_eq!(s.reflections.schedule, fixed);
    assert_eq!(s.reflections.faces, FaceSize::ByScreen { max: 128 });
    assert_eq!(
        parse("", Path::new("f.toml")).unwrap().reflections.capture,
        CaptureMode::SixPasses
    );
}

#[test]
fn a_key_of_another_variant_is_refused_at_its_place() {
    for (text, line, column, message) in [
        (
            "[reflections.schedule]\nerror_budget = 0.01\n",
            2,
            16,
            "reflections.schedule.error_budget: only the adaptive policy has it",
        ),
        (
            "[reflections]\npreset = \"adaptive\"\n[reflections.schedule]\ninterval = 2\n",
            4,
            12,
            "reflections.schedule.interval: only the fixed policy has it",
        ),
        (
            "[reflections.surface]\nin_faces = \"mesh\"\n",
            2,
            12,
            "reflections.surface.in_faces: only the exact surface",
        ),
        (
            "[reflections.freshness]\nrelight = true\n",
            2,
            11,
            "reflections.freshness.relight: only with invalidation = true",
        ),
        (
            "[reflections.freshness]\ninvalidation = true\nrelight = true\n",
            3,
            11,
            "reflections.freshness.relight: needs capture = \"layered\"",
        ),
        (
            "[reflections]\npreset = \"off\"\n[reflections.schedule]\nbudget_faces = 2\n",
            4,
            16,
            "reflections.schedule.budget_faces: the once policy captures each map once",
        ),
        (
            "[reflections.schedule]\npolicy = \"sometimes\"\n",
            2,
            10,
            "reflections.schedule.policy: unknown policy 'sometimes'",
        ),
    ] {
        let e = err(text);
        assert_eq!((e.line, e.column), (line, column), "{e}");
        assert!(e.message.starts_with(message), "{e}");
    }
    // A preset's relight goes with its layered capture.
    let s = parse(
        "[reflections]\npreset = \"adaptive\"\ncapture = \"six-passes\"\n",
        Path::new("f.toml"),
    )
    .unwrap();
    assert_eq!(
        s.reflections.freshness,
        Freshness::Invalidation { relight: false }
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

#[test]
fn bubbles_scatters_after_the_listed_ones() {
    let s = parse(
        "[[bubble]]\ncenter = [0, 1, 0]\nradius = 0.5\n\
         [bubbles]\ncount = 30\nseed = 4\nregion_min = [-1, 0.5, -1]\nregion_max = [1, 2.5, 1]\nradius = [0.1, 0.2]\n",
        Path::new("f.toml"),
    )
    .unwrap();
    assert_eq!(s.bubbles.len(), 31);
    assert_eq!(s.bubbles[0].radius, 0.5);
    for (i, b) in s.bubbles[1..].iter().enumerate() {
        assert!(
            b.center.abs().x <= 1.0 && (0.5..=2.5).contains(&b.center.y),
            "{:?}",
            b.center
        );
        assert!((0.1..=0.2).contains(&b.radius));
        assert_eq!(b.seed, 1 + i as u32, "seeds after the listed bubble's");
    }
    let defaults = parse("[bubbles]\ncount = 16\n", Path::new("d.toml")).unwrap();
    assert_eq!(defaults.bubbles.len(), 16);
}

#[test]
fn bubbles_refuses_what_it_cannot_place() {
    for (text, says) in [
        (
            "[bubbles]\ncount = 0\n",
            "bubbles.count: 0 is out of range 1 ..= 100000",
        ),
        (
            "[bubbles]\ncount = 100001\n",
            "bubbles.count: 100001 is out of range",
        ),
        (
            "[[bubble]]\ncenter = [0, 1, 0]\nradius = 0.5\n[bubbles]\ncount = 100000\n",
            "1 ..= 99999",
        ),
        (
            "[bubbles]\ncount = 3\nradius = [0.5, 0.1]\n",
            "bubbles.radius: expected [smallest, largest]",
        ),
        ("[bubbles]\ncount = 3\nradius = [0, 1]\n", "bubbles.radius"),
        (
            "[bubbles]\ncount = 3\nregion_min = [0, 0, 0]\nregion_max = [1, -1, 1]\n",
            "region_max: each component",
        ),
        ("[bubbles]\nseed = 3\n", "missing field `count`"),
        (
            "[bubbles]\ncount = 3\nspread = 2\n",
            "unknown field `spread`",
        ),
    ] {
        let e = err(text);
        assert!(e.to_string().contains(says), "{text}: {e}");
        assert!(e.line > 0, "{text}: the error names a line: {e}");
    }
}
