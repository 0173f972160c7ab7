//! HDR panorama environments, on both backends: the sky drawn from the cube map the
//! panorama is resampled into, against a direct CPU lookup of the panorama through the
//! same camera and tone map; a scene that reflects nothing but a static panorama
//! captures no cube-map face; bad `.hdr` files are refused with their name and exit 2.

use bubbles::cli::scene::{self, Scene};
use bubbles::render::app::BubblesApp;
use framework::image_io::{load_hdr_panorama, HdrImage};
use glam::Vec3;
use integration_tests::{
    assert_render_refused, context, image_error, output_dir, repo_root, BACKENDS,
};
use std::path::PathBuf;

fn esplanade() -> PathBuf {
    repo_root().join("assets/hdri/royal_esplanade_1k.hdr")
}

/// A scene with only the panorama (and `bubbles` bubbles), 160×90.
fn panorama_scene(bubbles: usize) -> Scene {
    let text =
        format!(
        "[render]\nwidth = 160\nheight = 90\ncube_size = 32\n[environment]\ncourtyard = false\n\
         hdri = \"{}\"\nrotation_deg = 30.0\n[camera]\nposition = [0.0, 1.5, 3.0]\n\
         target = [0.4, 1.9, 0.0]\nfov_y_deg = 70.0\n{}",
        esplanade().display(),
        (0..bubbles)
            .map(|i| format!("[[bubble]]\ncenter = [{}, 1.5, 0.0]\nradius = 0.3\n", i as f32 - 0.5))
            .collect::<String>()
    );
    let file = output_dir().join(format!("panorama_{bubbles}.toml"));
    std::fs::write(&file, text).unwrap();
    scene::load(&file).unwrap()
}

/// Bilinear lookup of the panorama along `dir` (the mapping of `environment.rs`).
fn lookup(p: &HdrImage, dir: Vec3) -> Vec3 {
    let u = 0.5 + dir.x.atan2(-dir.z) / std::f32::consts::TAU;
    let v = dir.y.clamp(-1.0, 1.0).acos() / std::f32::consts::PI;
    let x = u * p.width as f32 - 0.5;
    let y = (v * p.height as f32 - 0.5).clamp(0.0, p.height as f32 - 1.0);
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let at = |i: f32, j: f32| {
        let i = (i as i64).rem_euclid(p.width as i64) as usize;
        let j = (j as usize).min(p.height as usize - 1);
        Vec3::from(p.rgb[j * p.width as usize + i])
    };
    let top = at(x0, y0).lerp(at(x0 + 1.0, y0), fx);
    let bottom = at(x0, y0 + 1.0).lerp(at(x0 + 1.0, y0 + 1.0), fx);
    top.lerp(bottom, fy)
}

/// `shaders/framework/common/tonemap.glsl` on the CPU: ACES fit, then sRGB encoding.
fn tonemap(c: Vec3) -> [u8; 3] {
    let x = c * 0.6;
    let t = ((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14)).clamp(Vec3::ZERO, Vec3::ONE);
    t.to_array().map(framework::srgb::encode8)
}

#[test]
fn the_hdri_sky_matches_a_direct_panorama_lookup() {
    let panorama = load_hdr_panorama(&esplanade()).unwrap();
    assert_eq!((panorama.width, panorama.height), (1024, 512));
    let s = panorama_scene(0);
    let c = s.camera;
    let (w, h) = (s.render.width, s.render.height);
    let rotation = glam::Mat3::from_rotation_y(30f32.to_radians());
    let forward = (c.target - c.position).normalize();
    let right = forward.cross(Vec3::Y).normalize();
    let up = right.cross(forward);
    let t = (c.fov_y_deg.to_radians() / 2.0).tan();
    let aspect = w as f32 / h as f32;
    let expected = image::RgbaImage::from_fn(w, h, |x, y| {
        let ndc_x = 2.0 * (x as f32 + 0.5) / w as f32 - 1.0;
        let ndc_y = 1.0 - 2.0 * (y as f32 + 0.5) / h as f32;
        let dir = (forward + ndc_x * t * aspect * right + ndc_y * t * up).normalize();
        let [r, g, b] = tonemap(lookup(&panorama, rotation * dir) * s.render.exposure);
        image::Rgba([r, g, b, 255])
    });
    expected
        .save(output_dir().join("hdri_direct_lookup.png"))
        .unwrap();
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, s.clone()).unwrap();
        let image = app.render_image().unwrap();
        image
            .save(output_dir().join(format!("hdri_sky_{backend:?}.png")))
            .unwrap();
        let e = image_error(&expected, &image);
        eprintln!("{backend:?}: HDRI sky through its cube map against a direct lookup: {e:?}");
        // The cube map (256² faces from a 1024-wide panorama) resamples twice: the
        // bound allows that blur, not a wrong orientation or a missing sky.
        assert!(e.flip_mean < 0.01 && e.max_diff <= 4, "{backend:?}: {e:?}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn a_bubble_that_reflects_only_a_static_hdri_captures_nothing() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut lone = BubblesApp::new(&ctx, panorama_scene(1)).unwrap();
        let mut faces = 0;
        for k in 0..3 {
            lone.set_time(1.0 + k as f64 / 60.0);
            lone.render_image().unwrap();
            faces += lone.stats().cube_faces;
        }
        assert_eq!(
            faces, 0,
            "{backend:?}: a lone bubble under an HDRI captured faces"
        );
        // Two bubbles reflect each other: then captures are needed.
        let mut pair = BubblesApp::new(&ctx, panorama_scene(2)).unwrap();
        pair.render_image().unwrap();
        assert!(
            pair.stats().cube_faces > 0,
            "{backend:?}: two bubbles must capture"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn bad_hdr_files_are_refused_with_their_name() {
    let d = output_dir().join("bad_hdr");
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let good = std::fs::read(esplanade()).unwrap();
    let header = |w: u32, h: u32| format!("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n");
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "corrupt.hdr",
            b"#?RADIANCE\nthis is not a header\x00\x01".to_vec(),
            "not a readable Radiance HDR file",
        ),
        (
            "truncated.hdr",
            good[..good.len() / 2].to_vec(),
            "corrupt or truncated pixel data",
        ),
        (
            "one.hdr",
            [header(1, 1).as_bytes(), &[128, 128, 128, 128]].concat(),
            "1x1 is not an equirectangular panorama",
        ),
        (
            "wide.hdr",
            header(100_000, 1).into_bytes(),
            "100000x1 is not an equirectangular panorama",
        ),
        ("empty.hdr", Vec::new(), "not a readable Radiance HDR file"),
    ];
    for (name, bytes, reason) in cases {
        let hdr = d.join(name);
        std::fs::write(&hdr, &bytes).unwrap();
        let scene = d.join(format!("{name}.toml"));
        std::fs::write(
            &scene,
            format!("[environment]\ncourtyard = false\nhdri = \"{name}\"\n"),
        )
        .unwrap();
        assert_render_refused(env!("CARGO_BIN_EXE_bubbles"), &scene, &[name, reason]);
    }
    // A missing file is refused when the scene is read, at its line and column.
    let scene = d.join("missing.toml");
    std::fs::write(&scene, "[environment]\nhdri = \"nowhere.hdr\"\n").unwrap();
    let e = scene::load(&scene).unwrap_err().to_string();
    assert!(
        e.contains("missing.toml:2:8") && e.contains("nowhere.hdr is not a file"),
        "{e}"
    );
}

/// A flat (not run-length encoded) RGBE panorama of `w`×`h` sky of radiance 0.5 with one
/// texel of `sun` (RGBE holds up to about 1.7e38).
fn panorama_with_a_sun(w: u32, h: u32, sun: f32) -> Vec<u8> {
    let rgbe = |v: f32| -> [u8; 4] {
        let e = v.log2().floor() as i32 + 1;
        let m = (v / 2f32.powi(e) * 256.0) as u8;
        [m, m, m, (e + 128) as u8]
    };
    let mut bytes = format!("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n").into_bytes();
    for y in 0..h {
        for x in 0..w {
            let v = if (x, y) == (w / 2, h / 4) { sun } else { 0.5 };
            bytes.extend(rgbe(v));
        }
    }
    bytes
}

#[test]
fn a_sun_past_half_floats_range_leaves_every_target_finite() {
    // 1e6: past half-float's 65504 (real suns reach 1e5 and more).
    let d = output_dir().join("hot_hdr");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("sun.hdr"), panorama_with_a_sun(64, 32, 1e6)).unwrap();
    let loaded = load_hdr_panorama(&d.join("sun.hdr")).unwrap();
    let hottest = loaded.rgb.iter().flatten().fold(0.0f32, |a, &b| a.max(b));
    assert!(
        hottest > 65504.0,
        "the test panorama holds its sun: {hottest}"
    );
    let scene_file = d.join("sun.toml");
    std::fs::write(
        &scene_file,
        "[render]\nwidth = 96\nheight = 54\ncube_size = 16\n[environment]\ncourtyard = false\n\
         hdri = \"sun.hdr\"\n[camera]\nposition = [0.0, 0.0, 2.0]\ntarget = [0.0, 0.7, -1.0]\n\
         [[bubble]]\ncenter = [0.0, 0.3, 0.0]\nradius = 0.5\n[[bubble]]\ncenter = [0.8, 0.3, 0.0]\nradius = 0.3\n",
    )
    .unwrap();
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, scene::load(&scene_file).unwrap()).unwrap();
        app.set_mode(bubbles::render::mode::RenderMode::Physical)
            .unwrap();
        let image = app.render_image().unwrap();
        let mut values = app.hdr_pixels().unwrap();
        values.extend(app.cube_pixels().unwrap());
        let bad = values.iter().filter(|v| !v.is_finite()).count();
        assert_eq!(
            bad, 0,
            "{backend:?}: {bad} non-finite values in the HDR target and cube maps"
        );
        // The sun is in view and saturates the tone map to white, not to a NaN's black.
        let white = image
            .pixels()
            .filter(|p| p[0] == 255 && p[1] == 255 && p[2] == 255)
            .count();
        assert!(white > 0, "{backend:?}: the sun is not white");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// The shipped showcase (`assets/scenes/showcase.toml`: the sharp Venice Sunset panorama,
/// the ogre, the glTF shoe, four bubbles) in the physical film, small, on both backends:
/// the sun sits low on the right, warm, and the photograph shows through.
#[test]
fn the_showcase_scene_shows_its_sunset() {
    let mut s = scene::load(&repo_root().join("assets/scenes/showcase.toml")).unwrap();
    (s.render.width, s.render.height) = (160, 90);
    s.render.mode = bubbles::render::mode::RenderMode::Physical;
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, s.clone()).unwrap();
        let image = app.simulate(2, 4.0).unwrap();
        let (w, h) = image.dimensions();
        // The sun: the warmest of the bright pixels (red and green near full, blue low;
        // the white haze above the horizon is as bright but not warm).
        let warmth = |p: &image::Rgba<u8>| {
            let [r, g, b, _] = p.0.map(i32::from);
            if r + g > 400 {
                r - b
            } else {
                i32::MIN
            }
        };
        let (x, y, sun) = image
            .enumerate_pixels()
            .max_by_key(|(_, _, p)| warmth(p))
            .map(|(x, y, p)| (x, y, *p))
            .unwrap();
        assert!(
            x > w * 3 / 4 && (h * 3 / 10..h / 2).contains(&y),
            "{backend:?}: the sun at {x},{y} {:?}",
            sun.0
        );
        assert!(warmth(&sun) > 100, "{backend:?}: a warm sun {:?}", sun.0);
        let distinct: std::collections::HashSet<_> = image.pixels().map(|p| p.0).collect();
        assert!(
            distinct.len() > 1000,
            "{backend:?}: {} colours",
            distinct.len()
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
