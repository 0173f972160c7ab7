//! The stress suite: late times, far from the origin, view and geometry extremes.
//! Each case prints one line with its measured figure. Every case checks that no HDR or
//! cube-map value is NaN or infinite, that GL reported no error, and that the image is
//! plausible: close (mean ꟻLIP) to a neighbouring configuration, so no speckles.

use bubbles::cli::scene::{self, BubbleSettings, Scene};
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use glam::{DVec3, Vec3};
use integration_tests::{context, image_error, repo_root, BACKENDS};

fn small_scene() -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height, s.render.cube_size) = (192, 108, 16);
    s
}

/// Real content: the shipped esplanade scene (HDR panorama, OBJ model, bubbles), small.
fn small_esplanade() -> Scene {
    let mut s = scene::load(&repo_root().join("assets/scenes/esplanade.toml")).unwrap();
    (s.render.width, s.render.height, s.render.cube_size) = (192, 108, 16);
    s
}

fn mean_abs_diff(a: &image::RgbaImage, b: &image::RgbaImage) -> f64 {
    let sum: u64 = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(&x, &y)| x.abs_diff(y) as u64)
        .sum();
    sum as f64 / a.as_raw().len() as f64
}

#[test]
fn late_times_change_frames_like_early_ones() {
    late_times(small_scene(), "courtyard", [10.0, 17.0, 23.0, 31.0]);
}

#[test]
fn late_times_change_frames_like_early_ones_on_real_content() {
    // Spread wider: here only the bubbles move, so the figure depends more on where
    // their slow drift has taken them (over the ogre or over the sky).
    late_times(
        small_esplanade(),
        "esplanade",
        [10.0, 170.0, 1300.0, 3100.0],
    );
}

/// The early `times` give the natural spread of the change between frames; 1e6 s and
/// 1e8 s must fall within it.
fn late_times(scene: Scene, label: &str, early: [f64; 4]) {
    let ctx = context(BACKENDS[0]);
    let mut app = BubblesApp::new(&ctx, scene).unwrap();
    let mut changes = Vec::new();
    // Eight steps of 1/60 s at each time: the mean change between frames, which is what
    // the eye sees as motion (a single pair depends too much on where the bubbles are).
    const STEPS: usize = 6;
    // Four early times give the natural spread of that figure (it depends on where the
    // bubbles and the courtyard's objects happen to be); the late ones must lie in it.
    let times = [early[0], early[1], early[2], early[3], 1e6, 1e8];
    for t in times {
        app.set_time(t);
        let mut previous = app.render_image().unwrap();
        let in_view = app.bubbles_in_view();
        let mut change = 0.0;
        let mut non_finite = 0;
        for k in 1..=STEPS {
            app.set_time(t + k as f64 / 60.0);
            let frame = app.render_image().unwrap();
            change += mean_abs_diff(&previous, &frame) / STEPS as f64;
            previous = frame;
            let mut values = app.hdr_pixels().unwrap();
            values.extend(app.cube_pixels().unwrap());
            non_finite += values.iter().filter(|v| !v.is_finite()).count();
        }
        println!("stress {label} time t = {t:>9.0e} s: mean change over 1/60 s = {change:.3} levels ({STEPS} steps), {in_view} of {} bubbles in view, {non_finite} non-finite HDR/cube values", app.bubbles().len());
        assert_eq!(non_finite, 0, "t = {t}: NaN or Inf in a float target");
        assert_eq!(ctx.gl_error_count(), 0, "t = {t}");
        assert!(change > 0.02, "t = {t}: frozen ({change})");
        assert!(
            in_view >= app.bubbles().len() - 1,
            "t = {t}: bubbles left the view"
        );
        changes.push(change);
    }
    let (early, late) = changes.split_at(4);
    let lo = early.iter().copied().fold(f64::INFINITY, f64::min) / 1.25;
    let hi = early.iter().copied().fold(0.0, f64::max) * 1.25;
    println!("stress {label} time: early changes {early:.3?} give the band {lo:.3} ..= {hi:.3} (their range ±25 %); late {late:.3?}");
    assert!(
        late.iter().all(|c| c.is_finite() && (lo..=hi).contains(c)),
        "late frames change unlike early ones: {changes:?}"
    );
}

#[test]
fn far_from_the_origin_matches_the_origin() {
    far_from_the_origin(small_scene(), "courtyard");
}

#[test]
fn far_from_the_origin_matches_the_origin_on_real_content() {
    far_from_the_origin(small_esplanade(), "esplanade");
}

/// The same image bit for bit, on both backends: the GPU only sees positions relative
/// to the eye, reduced in f64 first.
fn far_from_the_origin(scene: Scene, label: &str) {
    for backend in BACKENDS {
        far_from_the_origin_on(&scene, label, backend);
    }
}

fn far_from_the_origin_on(scene: &Scene, label: &str, backend: framework::BackendChoice) {
    let ctx = context(backend);
    let render = |offset: [f64; 3]| {
        let mut s = scene.clone();
        s.render.world_offset = offset;
        let mut app = BubblesApp::new(&ctx, s).unwrap();
        let image = app.simulate(2, 3.0).unwrap();
        let mut values = app.hdr_pixels().unwrap();
        values.extend(app.cube_pixels().unwrap());
        let non_finite = values.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(non_finite, 0, "{offset:?}: NaN or Inf in a float target");
        image
    };
    let origin = render([0.0; 3]);
    for offset in [[1e4, 0.0, 1e4], [1e5, 0.0, 1e5], [1e7, -1e6, 3e6]] {
        let moved = render(offset);
        let e = image_error(&origin, &moved);
        println!(
            "stress {label} {backend:?} offset {offset:?}: max diff {} levels, flip mean {:.5} (reflections included)",
            e.max_diff, e.flip_mean
        );
        assert!(
            moved == origin,
            "{backend:?} {offset:?}: not the same image: {e:?}"
        );
    }
}

/// Renders `scene` with the eye at `eye` looking at `target`; returns the image and the
/// number of non-finite values in the HDR target and the cube maps.
fn shot(
    ctx: &framework::HeadlessContext,
    scene: Scene,
    eye: DVec3,
    target: DVec3,
) -> (image::RgbaImage, usize) {
    let mut app = BubblesApp::new(ctx, scene).unwrap();
    app.set_camera(eye, target);
    let image = app.render_image().unwrap();
    let mut values = app.hdr_pixels().unwrap();
    values.extend(app.cube_pixels().unwrap());
    (image, values.iter().filter(|v| !v.is_finite()).count())
}

struct Case {
    name: &'static str,
    scene: Scene,
    eye: DVec3,
    target: DVec3,
    neighbour: Scene,
    neighbour_eye: DVec3,
    /// Largest mean ꟻLIP against the neighbour.
    gate: f32,
}

fn cases() -> Vec<Case> {
    let base = small_scene();
    let b0 = base.bubbles[0];
    let c = b0.center.as_dvec3();
    let r = b0.radius as f64;
    let still = |mut s: Scene| {
        s.animated = false;
        for b in &mut s.bubbles {
            b.drift = Vec3::ZERO;
        }
        s
    };
    let base = still(base);
    let ahead = DVec3::new(0.0, 0.0, -1.0);
    let mut out = vec![
        Case {
            name: "camera inside a bubble",
            scene: base.clone(),
            eye: c + DVec3::Z * 0.5 * r,
            target: c + ahead * 3.0,
            neighbour: base.clone(),
            neighbour_eye: c + DVec3::Z * 0.505 * r,
            gate: 0.05,
        },
        Case {
            name: "camera at a bubble's centre",
            scene: base.clone(),
            eye: c,
            target: c + ahead,
            neighbour: base.clone(),
            neighbour_eye: c + DVec3::Z * 1e-3 * r,
            gate: 0.05,
        },
        Case {
            name: "near plane cuts a bubble",
            scene: base.clone(),
            eye: c + DVec3::Z * (r * 1.04 + 0.025),
            target: c,
            neighbour: base.clone(),
            neighbour_eye: c + DVec3::Z * (r * 1.04 + 0.026),
            gate: 0.05,
        },
        Case {
            name: "grazing: eye on the surface",
            scene: base.clone(),
            eye: c + DVec3::Z * r * 1.0001,
            target: c + DVec3::Z * r * 1.0001 + DVec3::X,
            neighbour: base.clone(),
            neighbour_eye: c + DVec3::Z * r * 1.001,
            gate: 0.05,
        },
    ];
    let mut wobbly = base.clone();
    for b in &mut wobbly.bubbles {
        b.wobble_amplitude = scene::MAX_WOBBLE; // what 2.0 in a file becomes
    }
    let mut less = wobbly.clone();
    for b in &mut less.bubbles {
        b.wobble_amplitude = 0.45;
    }
    let eye = base.camera.position.as_dvec3();
    let look = base.camera.target.as_dvec3();
    out.push(Case {
        name: "wobble larger than the radius",
        scene: wobbly,
        eye,
        target: look,
        neighbour: less,
        neighbour_eye: eye,
        gate: 0.05,
    });

    let tiny = |radius: f32| {
        let mut s = base.clone();
        s.bubbles = vec![BubbleSettings {
            center: Vec3::new(0.0, 1.7, 6.7),
            radius,
            ..b0
        }];
        s
    };
    out.push(Case {
        name: "radius 1e-3, 0.1 from the eye",
        scene: tiny(1e-3),
        eye,
        target: look,
        neighbour: tiny(1.1e-3),
        neighbour_eye: eye,
        gate: 0.02,
    });
    let huge = |radius: f32| {
        let mut s = base.clone();
        s.camera.far = 5000.0;
        s.bubbles = vec![BubbleSettings {
            center: Vec3::new(0.0, 1.7, 0.0),
            radius,
            ..b0
        }];
        s
    };
    out.push(Case {
        name: "radius 1e3, eye inside",
        scene: huge(1e3),
        eye,
        target: look,
        neighbour: huge(1.01e3),
        neighbour_eye: eye,
        gate: 0.05,
    });

    let many = |dy: f32| {
        let mut s = base.clone();
        s.render.mode = RenderMode::Radial;
        s.bubbles = (0..1000)
            .map(|i| {
                let f = i as f32;
                let at = Vec3::new(
                    (f * 0.618).fract() * 8.0 - 4.0,
                    0.3 + (f * 0.382).fract() * 3.5 + dy,
                    (f * 0.757).fract() * 8.0 - 4.0,
                );
                BubbleSettings {
                    center: at,
                    radius: 0.04 + 0.06 * (f * 0.123).fract(),
                    seed: i,
                    ..b0
                }
            })
            .collect();
        s
    };
    out.push(Case {
        name: "1000 small bubbles (radial)",
        scene: many(0.0),
        eye,
        target: look,
        neighbour: many(0.002),
        neighbour_eye: eye,
        gate: 0.05,
    });

    let twins = |gap: f32| {
        let mut s = base.clone();
        let mut twin = s.bubbles[0];
        twin.center.x += gap;
        s.bubbles.push(twin);
        s
    };
    out.push(Case {
        name: "two bubbles at the same place",
        scene: twins(0.0),
        eye,
        target: look,
        neighbour: twins(1e-4),
        neighbour_eye: eye,
        gate: 0.05,
    });
    out
}

#[test]
fn view_and_geometry_extremes_stay_finite_and_plausible() {
    let ctx = context(BACKENDS[0]);
    for case in cases() {
        let errors_before = ctx.gl_error_count();
        let (image, bad) = shot(&ctx, case.scene.clone(), case.eye, case.target);
        let (neighbour, bad_n) = shot(
            &ctx,
            case.neighbour.clone(),
            case.neighbour_eye,
            case.target,
        );
        let errors = ctx.gl_error_count() - errors_before;
        let e = image_error(&neighbour, &image);
        println!("stress {:>30}: {bad} non-finite values, {errors} GL errors, flip mean {:.4} vs its neighbour", case.name, e.flip_mean);
        image
            .save(integration_tests::output_dir().join(format!("stress {}.png", case.name)))
            .unwrap();
        assert_eq!(
            (bad, bad_n),
            (0, 0),
            "{}: NaN or Inf in a float target",
            case.name
        );
        assert_eq!(errors, 0, "{}: GL errors", case.name);
        assert!(
            e.flip_mean <= case.gate,
            "{}: implausible, {e:?}",
            case.name
        );
    }
}

#[test]
fn a_near_plane_of_1e_6_with_far_1e6_renders_like_near_0_05() {
    // Reversed-Z into a float depth buffer (framework/src/depth.rs): with the
    // conventional mapping this near plane loses the floor and the sky.
    for backend in BACKENDS {
        let ctx = context(backend);
        let render = |near: f32, far: f32| {
            let mut s = small_scene();
            (s.camera.near, s.camera.far) = (near, far);
            let mut app = BubblesApp::new(&ctx, s).unwrap();
            let image = app.render_image().unwrap();
            let non_finite = app
                .hdr_pixels()
                .unwrap()
                .iter()
                .filter(|v| !v.is_finite())
                .count();
            (image, non_finite)
        };
        let (usual, _) = render(0.05, 100.0);
        let (extreme, non_finite) = render(1e-6, 1e6);
        let e = image_error(&usual, &extreme);
        println!(
            "stress depth {backend:?}: near 1e-6 far 1e6 against near 0.05 far 100: flip mean {:.5}, p99 {:.4}, max diff {} levels (asserted: the same image)",
            e.flip_mean, e.flip_p99, e.max_diff
        );
        assert_eq!(non_finite, 0);
        // Reversed-Z into f32 depth resolves both the same: the same image.
        assert!(extreme == usual, "{backend:?}: {e:?}");
        assert_eq!(ctx.gl_error_count(), 0);
    }
}
