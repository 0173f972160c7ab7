//! OBJ models in the scene graph: RenderChimp's ogre loaded (its triangle count and
//! bounds as the file states them), and a scene with it, the HDR panorama and a bubble
//! rendered on both backends against a golden image.

use bubbles::cli::scene;
use bubbles::render::app::BubblesApp;
use framework::obj::load_obj;
use glam::Vec3;
use integration_tests::{
    backend_name, check_golden, context, output_dir, repo_root, BACKENDS, SAME_RENDERER,
};

#[test]
fn the_ogre_loads_with_the_files_counts_and_bounds() {
    let model = load_obj(
        &repo_root().join("assets/models/ogre.obj"),
        &mut framework::content_budget::ContentBudget::unlimited(),
    )
    .unwrap();
    // `grep -c '^f'` counts 582 faces, all triangles; the `v` lines span these bounds.
    assert_eq!(model.triangles(), 582);
    let (lo, hi) = model.bounds();
    let close = |a: Vec3, b: Vec3| (a - b).abs().max_element() < 1e-4;
    assert!(close(lo, Vec3::new(-1.3494, -1.2304, -2.2276)), "{lo}");
    assert!(close(hi, Vec3::new(1.3921, 3.1053, 1.4478)), "{hi}");
    for part in &model.parts {
        let n = part.mesh.positions.len();
        assert_eq!(part.mesh.normals.len(), n);
        assert!(part
            .mesh
            .normals
            .iter()
            .all(|v| (v.length() - 1.0).abs() < 1e-4));
        assert!(part.mesh.indices.iter().all(|&i| (i as usize) < n));
    }
}

#[test]
fn a_scene_with_the_ogre_and_the_panorama_matches_its_golden_image() {
    let text = format!(
        "[render]\nwidth = 192\nheight = 108\ncube_size = 32\nexposure = 1.0\n\
         [environment]\ncourtyard = false\nhdri = \"{hdri}\"\n\
         [camera]\nposition = [0.0, 1.4, 3.2]\ntarget = [0.0, 1.2, 0.0]\nfov_y_deg = 50.0\n\
         [[model]]\npath = \"{ogre}\"\nposition = [-0.4, 1.0, -0.5]\nrotation_deg = [0.0, 20.0, 0.0]\n\
         scale = 0.4\ncolor = [0.55, 0.62, 0.35]\n\
         [[light]]\nposition = [2.0, 4.0, 3.0]\nintensity = 30.0\nradius = 20.0\n\
         [[bubble]]\ncenter = [0.6, 1.3, 0.3]\nradius = 0.45\n",
        hdri = repo_root().join("assets/hdri/royal_esplanade_1k.hdr").display(),
        ogre = repo_root().join("assets/models/ogre.obj").display(),
    );
    let file = output_dir().join("ogre_scene.toml");
    std::fs::write(&file, text).unwrap();
    let s = scene::load(&file).unwrap();
    assert_eq!(s.models.len(), 1);
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, s.clone()).unwrap();
        let image = app.simulate(2, 1.0).unwrap();
        // The bubble reflects the ogre: captures run (the scene is not the panorama alone).
        assert!(app.stats().cube_faces > 0, "{backend:?}");
        check_golden(
            "model_ogre_hdri",
            backend_name(backend),
            &image,
            SAME_RENDERER,
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// The glTF shoe (its node tree, textures and `KHR_materials_variants`) under the panorama.
fn shoe_scene(variant: &str) -> scene::Scene {
    let text = format!(
        "[render]\nwidth = 192\nheight = 108\ncube_size = 32\n\
         [environment]\ncourtyard = false\nhdri = \"{hdri}\"\n\
         [camera]\nposition = [0.0, 0.35, 1.0]\ntarget = [0.0, 0.1, 0.0]\nfov_y_deg = 40.0\n\
         [[model]]\npath = \"{shoe}\"\nrotation_deg = [0.0, -30.0, 0.0]\nscale = 1.5\nvariant = \"{variant}\"\n\
         [[light]]\nposition = [1.0, 2.0, 2.0]\nintensity = 20.0\nradius = 20.0\n",
        hdri = repo_root().join("assets/hdri/royal_esplanade_1k.hdr").display(),
        shoe = repo_root()
            .join("assets/models/shoe/MaterialsVariantsShoe.gltf")
            .display(),
    );
    let file = output_dir().join(format!("shoe_{variant}.toml"));
    std::fs::write(&file, text).unwrap();
    scene::load(&file).unwrap()
}

#[test]
fn the_gltf_shoe_matches_its_golden_image_and_variants_switch_its_texture() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut beach = BubblesApp::new(&ctx, shoe_scene("beach")).unwrap();
        let beach = beach.render_image().unwrap();
        // Its JPEG textures decode 2 levels apart from the golden's decoder in 100 of
        // 20 736 pixels (the image crate's JPEG decoder since): the gate is today's.
        let shoe = integration_tests::Tolerance {
            mean: 1e-3,
            p99: 0.05,
            max_levels: 3,
            over_4_levels: 0,
        };
        check_golden("model_gltf_shoe_beach", backend_name(backend), &beach, shoe);
        let mut midnight = BubblesApp::new(&ctx, shoe_scene("midnight")).unwrap();
        let midnight = midnight.render_image().unwrap();
        midnight
            .save(output_dir().join(format!("shoe_midnight_{backend:?}.png")))
            .unwrap();
        let e = integration_tests::image_error(&beach, &midnight);
        eprintln!("{backend:?}: shoe, beach against midnight: {e:?}");
        assert!(
            e.flip_mean > 0.01 && e.max_diff > 60,
            "{backend:?}: variants look alike: {e:?}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
    // A variant the file does not have is refused with the ones it has.
    let ctx = context(BACKENDS[0]);
    let e = BubblesApp::new(&ctx, shoe_scene("disco"))
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("no material variant 'disco'") && e.contains("midnight, beach, street"),
        "{e}"
    );
}

/// An OBJ square with a `.mtl` texture of four coloured texels: each corner of the
/// square shows the texel the OBJ's texture coordinates (v up) put there.
#[test]
fn an_obj_textures_its_faces_the_right_way_up() {
    let d = output_dir().join("obj_texture");
    std::fs::create_dir_all(&d).unwrap();
    // Rows top first: red, green / blue, white.
    let texels = [[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 255]];
    let image = image::RgbaImage::from_fn(2, 2, |x, y| {
        let [r, g, b] = texels[(y * 2 + x) as usize];
        image::Rgba([r, g, b, 255])
    });
    image.save(d.join("four.png")).unwrap();
    std::fs::write(
        d.join("square.mtl"),
        "newmtl four\nKd 1 1 1\nmap_Kd four.png\n",
    )
    .unwrap();
    std::fs::write(
        d.join("square.obj"),
        "mtllib square.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n\
         vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl four\nf 1/1/1 2/2/1 3/3/1 4/4/1\n",
    )
    .unwrap();
    std::fs::write(
        d.join("square.toml"),
        "[render]\nwidth = 96\nheight = 96\n[environment]\ncourtyard = false\n\
         [camera]\nposition = [0.0, 0.0, 2.0]\ntarget = [0.0, 0.0, 0.0]\nfov_y_deg = 55.0\n\
         [[model]]\npath = \"square.obj\"\n\
         [[light]]\nposition = [0.0, 0.0, 3.0]\nintensity = 30.0\nradius = 30.0\n",
    )
    .unwrap();
    let s = scene::load(&d.join("square.toml")).unwrap();
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, s.clone()).unwrap();
        let img = app.render_image().unwrap();
        img.save(d.join(format!("square_{backend:?}.png"))).unwrap();
        // (image x, image y) of each quadrant's centre, and the channel that must win.
        for (x, y, name, channel) in [
            (24, 24, "red", 0),
            (72, 24, "green", 1),
            (24, 72, "blue", 2),
        ] {
            let p = img.get_pixel(x, y);
            let others = (0..3)
                .filter(|&c| c != channel)
                .map(|c| p[c])
                .max()
                .unwrap();
            assert!(
                p[channel] > others + 40,
                "{backend:?}: {name} quadrant is {p:?}"
            );
        }
        let w = img.get_pixel(72, 72);
        assert!(
            w[0].min(w[1]).min(w[2]) > 120,
            "{backend:?}: white quadrant is {w:?}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// Bad model files through the command line: exit status 2, the file named with what is
/// wrong, no panic, nothing written.
#[test]
fn bad_model_files_are_refused_by_the_command_line() {
    let d = output_dir().join("bad_models");
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let cases: [(&str, &[u8], &str); 5] = [
        (
            "zero.obj",
            b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
            "not a readable OBJ",
        ),
        (
            "range.obj",
            b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
            "not a readable OBJ",
        ),
        (
            "notgltf.gltf",
            br#"{"hello": "world"}"#,
            "not a readable glTF 2.0 file",
        ),
        (
            "truncated.glb",
            b"glTF\x02\x00\x00\x00\xff\x00\x00\x00",
            "not a readable glTF 2.0 file",
        ),
        (
            "nobin.gltf",
            br#"{"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"gone.bin"}]}"#,
            "gone.bin",
        ),
    ];
    for (name, bytes, reason) in cases {
        std::fs::write(d.join(name), bytes).unwrap();
        let scene = d.join(format!("{name}.toml"));
        std::fs::write(&scene, format!("[[model]]\npath = \"{name}\"\n")).unwrap();
        integration_tests::assert_render_refused(
            env!("CARGO_BIN_EXE_bubbles"),
            &scene,
            &[name, reason],
        );
    }
}
