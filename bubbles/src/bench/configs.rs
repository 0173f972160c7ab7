//! What the benchmark runs: its seeded scene and the list of configurations, one knob
//! at a time, each with its layered twin where capture is the knob.

use super::{BenchOptions, Config};
use crate::cli::scene::{self, BubbleSettings, Scene};
use crate::reflections::settings::{Policy, Priority, ReflectionSettings};
use crate::render::mode::RenderMode;
use crate::Error;
use framework::render::{Antialias, CaptureMode};
use glam::Vec3;

/// A well-mixed hash to place bubbles deterministically.
fn unit(i: usize, k: u64) -> f32 {
    let mut x =
        (i as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ k.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x ^= x >> 31;
    x = x.wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^= x >> 29;
    (x >> 40) as f32 / (1u64 << 24) as f32
}

/// The seeded benchmark scene: `n` bubbles seeded in the middle of the courtyard, sizes
/// shrinking as their number grows so they fit, the courtyard animated.
pub fn bench_scene(n: usize) -> Result<Scene, Error> {
    let mut s = scene::load_default()?;
    s.render.mode = RenderMode::Final;
    s.animated = true;
    let template = s.bubbles[0];
    let shrink = (16.0 / n.max(1) as f32).cbrt().min(1.5);
    s.bubbles = (0..n)
        .map(|i| BubbleSettings {
            center: Vec3::new(
                unit(i, 1) * 7.0 - 3.5,
                0.6 + unit(i, 2) * 2.8,
                unit(i, 3) * 6.0 - 3.0,
            ),
            radius: (0.25 + 0.55 * unit(i, 4)) * shrink,
            seed: i as u32,
            ..template
        })
        .collect();
    Ok(s)
}

/// The configurations: the reference, the report's scheme, the floor, and a sweep of
/// every knob.
pub fn configs(o: &BenchOptions) -> Vec<Config> {
    let seed = ReflectionSettings {
        face_size: o.seed_face,
        ..Default::default()
    };
    let mut c = vec![
        Config::new(
            "reference",
            ReflectionSettings {
                face_size: o.reference_face,
                // The true surface found per pixel (the finest mesh as its shell), so
                // a row that picks a finer mesh, better normals or the exact surface
                // is not scored as error for it.
                fine_tessellation: true,
                pixel_normals: true,
                exact_surface: true,
                ..seed
            },
        ),
        Config::new("seed", seed),
        Config::new(
            "no-reflections",
            ReflectionSettings {
                policy: Policy::Off,
                ..seed
            },
        ),
    ];
    let mut add = |name: String, r: ReflectionSettings| c.push(Config::new(name, r));
    for face in [16, 32, 64, 256] {
        if face != o.seed_face {
            add(
                format!("face-{face}"),
                ReflectionSettings {
                    face_size: face,
                    ..seed
                },
            );
        }
    }
    for n in [2, 4, 8, 16] {
        add(
            format!("interval-{n}"),
            ReflectionSettings {
                interval: n,
                ..seed
            },
        );
    }
    for k in [1, 3, 6, 12, 24] {
        add(
            format!("budget-{k}"),
            ReflectionSettings {
                budget_faces: k,
                ..seed
            },
        );
    }
    add(
        "budget-6-screen-priority".into(),
        ReflectionSettings {
            budget_faces: 6,
            priority: Priority::ScreenSize,
            ..seed
        },
    );
    for d in [1.5, 3.0] {
        add(
            format!("share-{d}"),
            ReflectionSettings {
                share_distance: d,
                ..seed
            },
        );
    }
    add(
        "face-by-screen".into(),
        ReflectionSettings {
            face_by_screen: true,
            face_size: 256,
            ..seed
        },
    );
    add(
        "lod-by-screen".into(),
        ReflectionSettings {
            lod_by_screen: true,
            ..seed
        },
    );
    add(
        "interval-4-face-by-screen".into(),
        ReflectionSettings {
            interval: 4,
            face_by_screen: true,
            face_size: 256,
            lod_by_screen: true,
            ..seed
        },
    );
    for e in [0.001, 0.004, 0.016] {
        let mut r = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
        r.policy = Policy::Adaptive { error_budget: e };
        // Every sweep captures in six passes, as `seed` does; the `-layered` rows below
        // are the only ones that change the capture (the adaptive preset itself, the
        // demo's default, is `adaptive-0.004-layered`).
        r.capture = CaptureMode::SixPasses;
        add(format!("adaptive-{e}"), r);
    }
    // The surface alone: the reference draws the finest mesh with per-pixel normals;
    // these rows tell how much of a row's bubble error is the mesh and its normals
    // rather than the reflections.
    add(
        "seed-fine-mesh".into(),
        ReflectionSettings {
            fine_tessellation: true,
            ..seed
        },
    );
    add(
        "seed-pixel-normals".into(),
        ReflectionSettings {
            pixel_normals: true,
            ..seed
        },
    );
    // Each differs from the reference in one thing: the face size, or the mesh.
    add(
        "seed-pixel-normals-fine-mesh".into(),
        ReflectionSettings {
            pixel_normals: true,
            fine_tessellation: true,
            ..seed
        },
    );
    add(
        "seed-pixel-normals-face-512".into(),
        ReflectionSettings {
            pixel_normals: true,
            face_size: o.reference_face,
            ..seed
        },
    );
    // The report's scheme with each mesh wobbled once a frame (transform feedback)
    // instead of in every draw: the same image, so what it buys is time.
    add(
        "seed-wobble-once".into(),
        ReflectionSettings {
            wobble_once: true,
            ..seed
        },
    );
    // The true surface found per pixel: the mesh is then only a shell.
    add(
        "seed-exact-surface".into(),
        ReflectionSettings {
            exact_surface: true,
            ..seed
        },
    );
    let mut mesh = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
    (mesh.exact_surface, mesh.lod_by_screen) = (false, false);
    mesh.capture = CaptureMode::SixPasses;
    add("adaptive-0.004-mesh-surface".into(), mesh);
    // Smaller faces by screen size (one texel per pixel of radius instead of two):
    // cheaper captures, but measured no faster here and less accurate.
    let mut small = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
    (small.face_texels_per_radius, small.capture) = (1.0, CaptureMode::SixPasses);
    add("adaptive-0.004-face-1r".into(), small);
    // Expiry alone, as before invalidation: every face out of date once anything moves.
    let mut expiry = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
    (expiry.invalidation, expiry.capture) = (false, CaptureMode::SixPasses);
    add("adaptive-0.004-expiry".into(), expiry);
    let mut uncorrected = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
    (uncorrected.parallax_correction, uncorrected.capture) = (false, CaptureMode::SixPasses);
    add("adaptive-0.004-no-parallax".into(), uncorrected);
    // With the exact surface the mesh is a shell and tessellation by screen size only
    // saves vertices; this row keeps one 48×24 shell for every bubble.
    let mut one = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
    (one.lod_by_screen, one.capture) = (false, CaptureMode::SixPasses);
    add("adaptive-0.004-one-mesh".into(), one);
    // The mesh as the surface, as the report drew it: interpolated vertex normals, the
    // 48×24 mesh.
    let mut vertex = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
    (
        vertex.pixel_normals,
        vertex.exact_surface,
        vertex.lod_by_screen,
    ) = (false, false, false);
    vertex.capture = CaptureMode::SixPasses;
    add("adaptive-0.004-vertex-normals".into(), vertex);
    let mut fine = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
    (fine.fine_tessellation, fine.lod_by_screen) = (true, false);
    (fine.exact_surface, fine.capture) = (false, CaptureMode::SixPasses);
    add("adaptive-0.004-fine-mesh".into(), fine);
    // Single-pass layered capture against six passes: the same image (the error column
    // must equal the six-pass twin's), so what it buys is time alone.
    let twins: Vec<Config> = c
        .iter()
        .filter(|t| LAYERED_TWINS.contains(&t.name.as_str()))
        .cloned()
        .collect();
    for t in twins {
        c.push(Config {
            name: format!("{}-layered", t.name),
            reflections: ReflectionSettings {
                capture: CaptureMode::Layered,
                ..t.reflections
            },
            ..t
        });
    }
    // Cost rows: the default's reflections with the physical film, and with FXAA. They
    // change the look, so their error columns are not scored (`Config::scored`).
    let default = ReflectionSettings::preset("adaptive", o.seed_face).expect("a preset");
    // Kept G-buffers against capturing every due face in full, both layered: the same
    // image (re-lighting is exact), so what it buys is time — where a face's geometry
    // stays still while lights or other bubbles change.
    c.push(Config::new(
        "adaptive-0.004-layered-no-relight",
        ReflectionSettings {
            relight: false,
            ..default
        },
    ));
    // Stale faces not corrected for the lamps' change since their capture: the lamps
    // baked into the maps as they were.
    c.push(Config::new(
        "adaptive-0.004-layered-no-lamp-correction",
        ReflectionSettings {
            lamp_correction: false,
            ..default
        },
    ));
    // The other bubbles drawn into faces as the main view draws them (the exact
    // surface, the program's uniform branches), as before `face_bubbles_as_mesh`.
    c.push(Config::new(
        "adaptive-0.004-layered-exact-in-faces",
        ReflectionSettings {
            face_bubbles_as_mesh: false,
            ..default
        },
    ));
    // The frame's capture budget, the knob that trades time for staleness: on both
    // sides of the default's.
    for share in [0.2, 0.3, 0.4, 0.6, 0.8] {
        if share == default.budget_share {
            continue;
        }
        c.push(Config::new(
            format!("adaptive-0.004-layered-budget-{share}"),
            ReflectionSettings {
                budget_share: share,
                ..default
            },
        ));
    }
    // No budget at all: every face that is out of date, every frame, at the default's
    // face sizes and meshes — the staleness gone, what is left is the default's own
    // resolution and surface error, and the cost of live reflections.
    let unlimited = ReflectionSettings {
        policy: Policy::Adaptive { error_budget: 0.0 },
        budget_share: 0.0,
        ..default
    };
    c.push(Config::new("adaptive-0-layered-unlimited", unlimited));
    // Twice the face size by screen size (four texels per pixel of radius): what the
    // faces' resolution costs and buys, with the default's budget and with none.
    c.push(Config::new(
        "adaptive-0.004-layered-face-4r",
        ReflectionSettings {
            face_texels_per_radius: 4.0,
            ..default
        },
    ));
    c.push(Config::new(
        "adaptive-0-layered-unlimited-face-4r",
        ReflectionSettings {
            face_texels_per_radius: 4.0,
            ..unlimited
        },
    ));
    // Small faces at the rest's two texels per pixel of radius, as before
    // `small_face_texels_per_radius`: the busy scene's 5–8-pixel bubbles at 16².
    c.push(Config::new(
        "adaptive-0.004-layered-small-faces-2r",
        ReflectionSettings {
            small_face_texels_per_radius: default.face_texels_per_radius,
            ..default
        },
    ));
    c.push(Config {
        mode: RenderMode::Physical,
        ..Config::new("adaptive-0.004-layered-physical", default)
    });
    c.push(Config {
        antialias: Antialias::Fxaa,
        ..Config::new("adaptive-0.004-layered-fxaa", default)
    });
    c
}

/// The configurations also run with layered capture.
pub(super) const LAYERED_TWINS: [&str; 4] = [
    "seed",
    "interval-4",
    "budget-6-screen-priority",
    "adaptive-0.004",
];
