//! The bench's reports, scoring and rows, without GL.

use super::*;
use framework::render::CaptureMode;

fn row(name: &str, ms: f64, flip: f64) -> Row {
    Row {
        config: name.into(),
        frame_ms_median: ms,
        frame_ms_p90: ms,
        flip_mean: flip,
        flip_p99: flip,
        psnr_db: 40.0,
        cube_faces_per_frame: 0.0,
        passes_run: 0.0,
        passes_skipped: 0.0,
        scene: "seeded".into(),
        flip_bubbles_mean: flip,
        flip_bubbles_p99: flip * 5.0,
        no_bubbles_ms_median: 20.0,
        frame_ms_spread: 0.0,
    }
}

#[test]
fn targets_judge_bubble_error_and_every_row_against_the_frame_without_bubbles() {
    let mut sloppy = row("sloppy", 10.0, 0.01);
    sloppy.flip_bubbles_p99 = 0.5; // mean fine, p99 over the bound
    let mut floor = row("no-bubbles", 20.0, f64::NAN);
    floor.flip_bubbles_p99 = f64::NAN;
    let full = [
        row("seed", 700.0, 0.003),
        floor,
        row("no-reflections", 25.0, 0.1),
        row("fast", 60.0, 0.01),
        row(report::DEFAULT_ROW, 38.0, 0.015),
        sloppy,
    ];
    let text = describe_targets(&full);
    let says = |needles: &[&str]| needles.iter().all(|n| text.contains(n));
    assert!(says(&["the frame without bubbles 20.00 ms"]), "{text}");
    // The default: 38 / 20 = 1.9x the floor, within the bounds.
    assert!(
        says(&[
            "38.00 ms, 1.90x no-bubbles (target <= 2x: met)",
            "mean 0.0150 (bound 0.02: met)"
        ]),
        "{text}"
    );
    assert!(
        says(&["`no-reflections`: 25.00 ms, 1.25x no-bubbles (target <= 1.3x: met)"]),
        "{text}"
    );
    // The fastest within the bounds is the default here (sloppy's p99 is out).
    assert!(
        says(&[
            "`adaptive`, 38.00 ms, 1.90x no-bubbles and 18.4x faster than `seed`",
            "target 10x: met"
        ]),
        "{text}"
    );
    assert!(!text.contains("NaN"), "{text}");
    let partial = describe_targets(&full[1..]);
    assert!(
        partial.contains("left it out") && !partial.contains("NaN"),
        "{partial}"
    );
    let no_floor = describe_targets(&[row("seed", 700.0, 0.003), row("fast", 60.0, 0.01)]);
    assert!(no_floor.contains("`no-bubbles` did not run"), "{no_floor}");
    let none = describe_targets(&[row("seed", 700.0, 0.05), row("x", 1.0, 0.5)]);
    assert!(none.contains("No row"), "{none}");
}

#[test]
fn across_scenes_keeps_the_configurations_within_the_bounds_on_every_scene() {
    let on = |scene: &str, mut r: Row| {
        r.scene = scene.into();
        r
    };
    // `cheap` is the fastest within the bounds on `seeded` but misses on `busy`;
    // `steady` is within them on both and fastest there among those that are.
    let rows = [
        on("seeded", row("seed", 700.0, 0.003)),
        on("seeded", row("cheap", 50.0, 0.015)),
        on("seeded", row("steady", 60.0, 0.016)),
        on("seeded", row("costly", 90.0, 0.012)),
        on("busy", row("seed", 600.0, 0.003)),
        on("busy", row("cheap", 40.0, 0.025)),
        on("busy", row("steady", 55.0, 0.019)),
        on("busy", row("costly", 50.0, 0.014)),
    ];
    let text = report::across_scenes(&rows).expect("two scenes");
    assert!(
        text.contains("every scene: `seed`, `steady`, `costly`."),
        "{text}"
    );
    assert!(
        text.contains("on `seeded` `steady` (60.00 ms), on `busy` `costly` (50.00 ms)"),
        "{text}"
    );
    assert!(describe_targets(&rows).contains("Across scenes"));
    // One scene: the per-scene line already says it all.
    assert!(report::across_scenes(&rows[..4]).is_none());
    let all_miss = [
        on("seeded", row("seed", 700.0, 0.05)),
        on("busy", row("seed", 600.0, 0.05)),
    ];
    let none = report::across_scenes(&all_miss).expect("two scenes");
    assert!(none.contains("no configuration"), "{none}");
}

#[test]
fn an_empty_reference_is_refused_not_scored_as_perfect() {
    let image = image::RgbaImage::new(4, 4);
    let mut r = row("x", 1.0, 0.0);
    let empty = Reference {
        images: Vec::new(),
        masks: Vec::new(),
    };
    let one = std::slice::from_ref(&image);
    let none = vec![vec![false; 16]];
    assert!(score(&mut r, one, &none, &empty).is_err());
    let no_bubbles = Reference {
        images: vec![image.clone()],
        masks: none.clone(),
    };
    let e = score(&mut r, one, &none, &no_bubbles).unwrap_err();
    assert!(e.to_string().contains("no bubble is in view"), "{e}");
    let fine = Reference {
        images: vec![image.clone()],
        masks: vec![vec![true; 16]],
    };
    score(&mut r, one, &none, &fine).unwrap();
    assert_eq!((r.flip_mean, r.flip_bubbles_mean), (0.0, 0.0));
}

#[test]
fn bubble_error_is_over_both_masks_and_weighted_by_their_pixels() {
    // Frame 0: a white pixel only the row draws (the reference has no bubble there);
    // frame 1: nothing anywhere. The row's white pixel is judged, the empty frame
    // weighs nothing.
    let black = image::RgbaImage::from_pixel(4, 4, image::Rgba([0, 0, 0, 255]));
    let mut drawn = black.clone();
    drawn.put_pixel(1, 1, image::Rgba([255, 255, 255, 255]));
    let reference = Reference {
        images: vec![black.clone(), black.clone()],
        masks: vec![vec![false; 16], vec![false; 16]],
    };
    let mut ours = vec![vec![false; 16], vec![false; 16]];
    ours[0][5] = true;
    let mut r = row("x", 1.0, 0.0);
    score(&mut r, &[drawn, black], &ours, &reference).unwrap();
    assert!(r.flip_bubbles_mean > 0.5, "{}", r.flip_bubbles_mean);
}

#[test]
fn pareto_front_keeps_the_undominated() {
    let rows = [
        row("a", 10.0, 0.0),
        row("b", 5.0, 0.01),
        row("c", 6.0, 0.02),
        row("d", 1.0, 0.1),
    ];
    assert_eq!(pareto_front(&rows), vec![0, 1, 3]);
}

#[test]
fn only_rows_that_capture_everything_every_frame_skip_the_long_warm_up() {
    let o = BenchOptions {
        warmup: 120,
        ..BenchOptions::full()
    };
    let c = configs(&o);
    let row = |name: &str| c.iter().find(|c| c.name == name).expect(name);
    for name in [
        "reference",
        "no-bubbles",
        "seed",
        "seed-exact-surface",
        "seed-layered",
    ] {
        assert!(!row(name).has_history(), "{name}");
        assert_eq!(o.warmup_for(row(name)), NO_HISTORY_WARMUP, "{name}");
    }
    for name in ["no-reflections", "interval-4", "budget-6", "adaptive"] {
        assert!(row(name).has_history(), "{name}");
        assert_eq!(o.warmup_for(row(name)), 120, "{name}");
    }
    // Every row's timed frames start at one instant, after its whole warm-up.
    assert_eq!(o.first_timed_frame(), 2.0);
    let long = BenchOptions {
        warmup: 300,
        ..BenchOptions::full()
    };
    assert_eq!(long.first_timed_frame(), 5.0, "no frame before time 0");
}

#[test]
fn configs_have_unique_names_and_the_four_anchors() {
    let c = configs(&BenchOptions::full());
    let names: std::collections::HashSet<_> = c.iter().map(|c| c.name.clone()).collect();
    assert_eq!(names.len(), c.len());
    for anchor in ["reference", "no-bubbles", "seed", "no-reflections"] {
        assert!(names.contains(anchor));
    }
    // Every row answers a question, and only cost rows (and the floor) change the look.
    // (22 until the window's frame-rate target, whose least share has its row.)
    assert!(c.len() <= 23, "{} rows", c.len());
    for config in &c {
        assert!(!config.question.is_empty(), "{}", config.name);
        if !config.scored() && config.name != "no-bubbles" {
            assert!(
                config.name.starts_with(report::DEFAULT_ROW),
                "{}",
                config.name
            );
        }
    }
    // The layered twin differs from `seed` in its capture alone.
    let find = |name: &str| c.iter().find(|t| t.name == name).expect(name);
    assert_eq!(
        ReflectionSettings {
            capture: CaptureMode::SixPasses,
            ..find("seed-layered").reflections
        },
        find("seed").reflections
    );
    assert_eq!(
        CSV_HEADER.split(',').count(),
        row("x", 1.0, 0.0).csv().split(',').count()
    );
}

#[test]
fn the_scene_is_deterministic() {
    let a = bench_scene(16).unwrap();
    let b = bench_scene(16).unwrap();
    assert_eq!(a.bubbles, b.bubbles);
    assert_eq!(a.bubbles.len(), 16);
}
