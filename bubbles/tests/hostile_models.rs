//! Model files as a hostile or careless user brings them: files that must be refused by
//! name before they cost what they ask for, values out of their specification's range,
//! textures the driver cannot hold — and valid scenes that must render right. Files are
//! generated (a bomb is small to describe and large to load): `common/content.rs`.

mod common;

use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use common::content::*;
use common::dir;
use integration_tests::{context, BACKENDS};
use serde_json::{json, Value};
use std::path::Path;

#[test]
fn a_light_that_reaches_nothing_on_screen_changes_no_pixel() {
    // The black frame: a light whose sphere only one cube face sees made that face's
    // composite bind the light accumulation; the main view's composite, binding none,
    // then found its stale sampler on the sky map's unit and every draw failed.
    let base = "[render]\nwidth = 96\nheight = 54\n[environment]\ncourtyard = false\n\
                [[bubble]]\ncenter = [0.0, 1.8, 0.0]\nradius = 1.05\n";
    let lit = format!("{base}[[light]]\nposition = [0.0, 50.0, 0.0]\nradius = 1.0\n");
    for backend in BACKENDS {
        let ctx = context(backend);
        for mode in [
            RenderMode::Cubemap,
            RenderMode::Final,
            RenderMode::Underwater,
            RenderMode::Physical,
        ] {
            let render = |text: &str| {
                let mut s = bubbles::cli::scene::parse(text, Path::new("light.toml")).unwrap();
                s.render.mode = mode;
                let mut app = BubblesApp::new(&ctx, s).unwrap();
                let image = app.render_image().unwrap();
                (image, app.frame_report().clone())
            };
            let (without, _) = render(base);
            let (with, report) = render(&lit);
            let black = with.pixels().filter(|p| p.0[..3] == [0, 0, 0]).count();
            println!(
                "{backend:?} {mode:?}: {black} black pixels; ran {:?}",
                report.ran
            );
            assert!(
                with == without,
                "{backend:?} {mode:?}: the light changed the image"
            );
            assert_eq!(black, 0, "{backend:?} {mode:?}");
            assert_eq!(ctx.gl_error_count(), 0, "{backend:?} {mode:?}");
        }
    }
}

#[test]
fn a_stride_shorter_than_its_element_is_refused() {
    let d = dir("stride");
    let mut v = triangle_gltf();
    v["bufferViews"][0]["byteStride"] = json!(4);
    let m = write_json(&d, "stride.gltf", &v);
    refused(
        &scene_with_models(&d, &[&m], ""),
        &[
            "stride.gltf",
            "bufferViews[0].byteStride = 4",
            "at least the element's 12 bytes",
        ],
    );
    // (The gltf crate's own validation refuses 256, naming the field.)
    for (stride, why) in [(14, "a multiple of 4"), (256, "bufferViews[0].byteStride")] {
        v["bufferViews"][0]["byteStride"] = json!(stride);
        write_json(&d, "stride.gltf", &v);
        refused(&scene_with_models(&d, &[&m], ""), &["byteStride", why]);
    }
}

#[test]
fn byte_ranges_near_two_to_the_64_are_refused_not_wrapped() {
    let d = dir("overflow");
    let mut v = triangle_gltf();
    v["accessors"][0]["byteOffset"] = json!(u64::MAX - 3);
    let m = write_json(&d, "offset.gltf", &v);
    refused(
        &scene_with_models(&d, &[&m], ""),
        &["offset.gltf", "accessors[0] (POSITION)"],
    );
    // An attribute whose count overflows the range arithmetic is refused, not dropped.
    let mut v = triangle_gltf();
    v["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = json!(2);
    let normals = json!({"bufferView": 0, "componentType": 5126,
        "count": 1u64 << 62, "type": "VEC3"});
    v["accessors"].as_array_mut().unwrap().push(normals);
    let m = write_json(&d, "count.gltf", &v);
    refused(
        &scene_with_models(&d, &[&m], ""),
        &[
            "count.gltf",
            "accessors[2] (NORMAL)",
            "4611686018427387904 elements",
        ],
    );
}

#[test]
fn a_node_chain_a_hundred_thousand_deep_renders_like_one_node() {
    let d = dir("deep");
    let n = 100_000;
    let mut v = triangle_gltf();
    let mut nodes: Vec<Value> = (1..n).map(|i| json!({"children": [i]})).collect();
    nodes.push(json!({"mesh": 0}));
    v["nodes"] = Value::Array(nodes);
    let deep = write_json(&d, "deep.gltf", &v);
    let one = write_json(&d, "one.gltf", &triangle_gltf());
    let a = renders(
        &scene_with_models(&d, &[&deep], ""),
        &["--reflections", "off"],
    );
    let b = renders(
        &scene_with_models(&d, &[&one], ""),
        &["--reflections", "off"],
    );
    assert!(a == b, "the chain's triangle is not where one node puts it");
}

#[test]
fn content_past_the_memory_budget_is_refused_before_it_is_read() {
    let d = dir("budget");
    // A million nodes drawing one triangle: 20 MB of JSON.
    let mut v = triangle_gltf();
    let n = 1_000_000;
    v["scenes"][0]["nodes"] = Value::Array((0..n).map(|i| json!(i)).collect());
    v["nodes"] = Value::Array((0..n).map(|_| json!({"mesh": 0})).collect());
    let nodes = write_json(&d, "nodes.gltf", &v);
    refused(
        &scene_with_models(&d, &[&nodes], ""),
        &["nodes.gltf", "--memory-budget"],
    );
    // Five 11000² textures (375 KB each on disk).
    black_png(&d.join("big.png"), 11000, 11000);
    let t = write_json(&d, "textures.gltf", &textured_gltf("big.png"));
    refused(
        &scene_with_models(&d, &[&t], ""),
        &[
            "textures.gltf: images[0] (big.png)",
            "a 11000x11000 texture needs",
            "--memory-budget",
        ],
    );
    // An OBJ of 3 vertices and 6 million faces (48 MB: under the budget itself, so its
    // faces are what is refused).
    let mut obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\n".to_vec();
    obj.extend(b"f 1 2 3\n".repeat(6_000_000));
    std::fs::write(d.join("faces.obj"), &obj).unwrap();
    refused(
        &scene_with_models(&d, &["faces.obj"], ""),
        &["faces.obj", "6000000 faces needs an estimated"],
    );
    // A GLB of 3 vertices and 6 million indices (24 MB).
    glb_of_indices(&d.join("indices.glb"), 6_000_000);
    refused(
        &scene_with_models(&d, &["indices.glb"], ""),
        &["indices.glb", "needs an estimated"],
    );
}

#[test]
fn a_file_of_twenty_thousand_lights_is_refused_by_the_cap() {
    let d = dir("lights");
    let n = 20_000;
    let mut v = triangle_gltf();
    v["extensionsUsed"] = json!(["KHR_lights_punctual"]);
    v["extensions"] = json!({"KHR_lights_punctual": {"lights": [
        {"type": "point", "intensity": 10.0, "range": 5.0}]}});
    v["scenes"][0]["nodes"] = Value::Array((0..n).map(|i| json!(i)).collect());
    v["nodes"] = Value::Array(
        (0..n)
            .map(|_| json!({"extensions": {"KHR_lights_punctual": {"light": 0}}}))
            .collect(),
    );
    let m = write_json(&d, "lights.gltf", &v);
    refused(
        &scene_with_models(&d, &[&m], ""),
        &[
            "lights.gltf",
            "20000 point lights, more than the 256 a file may bring",
        ],
    );
    // Under the cap per file, but over it together.
    v["scenes"][0]["nodes"] = Value::Array((0..200).map(|i| json!(i)).collect());
    v["nodes"] = Value::Array(v["nodes"].as_array().unwrap()[..200].to_vec());
    let m = write_json(&d, "two_hundred.gltf", &v);
    refused(
        &scene_with_models(&d, &[&m, &m], ""),
        &[
            "two_hundred.gltf",
            "bring the scene's to 400, more than the 256",
        ],
    );
}

#[test]
fn a_thousand_models_of_one_file_load_it_once() {
    let d = dir("thousand");
    let m = write_json(&d, "one.gltf", &triangle_gltf());
    let (o, _) = bubbles(
        &[
            "render",
            "--scene",
            scene_with_models(&d, &[m.as_str(); 1000], "")
                .to_str()
                .unwrap(),
            "--out",
            d.join("out.png").to_str().unwrap(),
            "--reflections",
            "off",
            "--stats",
        ],
        &[],
    );
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    println!("{text}");
    // The file is read and parsed once; each copy adds its nodes (its own, the file's
    // and the drawn one's) and its draw, not the file again.
    let content = memory_line(&text).1;
    let per_copy = 3 * 1024 + 1024;
    assert!(
        content < 1000 * per_copy + (1 << 20),
        "{content} bytes for a thousand copies of a 600-byte file"
    );
}

#[test]
fn model_values_out_of_their_range_are_refused_by_field() {
    let d = dir("values");
    let cases: [(&str, &str, Value, &str); 6] = [
        (
            "normal_scale",
            "/materials/0/normalTexture/scale",
            json!(1e38),
            "materials[0].normalTexture.scale: 1e38 is out of range -100 ..= 100",
        ),
        (
            "metallic",
            "/materials/0/pbrMetallicRoughness/metallicFactor",
            json!(3),
            "materials[0].pbrMetallicRoughness.metallicFactor: 3 is out of range 0 ..= 1",
        ),
        (
            "base_colour",
            "/materials/0/pbrMetallicRoughness/baseColorFactor",
            json!([-1, 0, 0, 1]),
            "materials[0].pbrMetallicRoughness.baseColorFactor: -1 is out of range 0 ..= 1",
        ),
        (
            "emissive",
            "/materials/0/emissiveFactor",
            json!([5, 0, 0]),
            "materials[0].emissiveFactor: 5 is out of range 0 ..= 1",
        ),
        (
            "intensity",
            "/extensions/KHR_lights_punctual/lights/0/intensity",
            json!(-1e38),
            "KHR_lights_punctual.lights[0].intensity:",
        ),
        (
            "colour",
            "/extensions/KHR_lights_punctual/lights/0/color",
            json!([1e38, 1, 1]),
            "KHR_lights_punctual.lights[0].color:",
        ),
    ];
    for (name, pointer, value, message) in cases {
        let mut v = triangle_gltf();
        v["materials"] = json!([{"pbrMetallicRoughness": {}, "normalTexture": {"index": 0}}]);
        v["textures"] = json!([{"source": 0}]);
        v["images"] = json!([{"uri": "flat.png"}]);
        v["meshes"][0]["primitives"][0]["material"] = json!(0);
        v["extensionsUsed"] = json!(["KHR_lights_punctual"]);
        v["extensions"] = json!({"KHR_lights_punctual": {"lights": [{"type": "point"}]}});
        v["scenes"][0]["nodes"] = json!([0, 1]);
        v["nodes"] = json!([{"mesh": 0}, {"extensions": {"KHR_lights_punctual": {"light": 0}}}]);
        let (parent, key) = pointer.rsplit_once('/').unwrap();
        v.pointer_mut(parent).unwrap()[key] = value;
        image::RgbaImage::from_pixel(2, 2, image::Rgba([128, 128, 255, 255]))
            .save(d.join("flat.png"))
            .unwrap();
        let m = write_json(&d, &format!("{name}.gltf"), &v);
        refused(&scene_with_models(&d, &[&m], ""), &[&m, message]);
    }
    std::fs::write(d.join("dark.mtl"), "newmtl dark\nKd -5 0.5 0.5\n").unwrap();
    std::fs::write(
        d.join("dark.obj"),
        "mtllib dark.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl dark\nf 1 2 3\n",
    )
    .unwrap();
    refused(
        &scene_with_models(&d, &["dark.obj"], ""),
        &["dark.mtl", "line 2: Kd: -5 is out of range 0 ..= 1"],
    );
}

#[test]
fn textures_past_the_drivers_size_are_refused_by_its_limit() {
    let d = dir("texture_size");
    for (w, h) in [(20000, 1), (16385, 2)] {
        let name = format!("wide_{w}x{h}.png");
        black_png(&d.join(&name), w, h);
        let m = write_json(&d, "wide.gltf", &textured_gltf(&name));
        let message = format!("{w}x{h} is larger than the driver's textures (GL_MAX_TEXTURE_SIZE");
        refused(
            &scene_with_models(&d, &[&m], ""),
            &["wide.gltf", &name, &message],
        );
        std::fs::write(d.join("wide.mtl"), format!("newmtl w\nmap_Kd {name}\n")).unwrap();
        std::fs::write(
            d.join("wide.obj"),
            "mtllib wide.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n\
             usemtl w\nf 1/1 2/2 3/3\n",
        )
        .unwrap();
        // The OBJ and the .mtl that refer to the image are named with it.
        refused(
            &scene_with_models(&d, &["wide.obj"], ""),
            &["wide.obj: material 'w' of", "wide.mtl", &name, &message],
        );
    }
}

#[test]
fn a_variant_on_an_obj_model_is_refused() {
    let d = dir("variant");
    std::fs::write(d.join("t.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let text = "[[model]]\npath = \"t.obj\"\nvariant = \"beach\"\n";
    std::fs::write(d.join("scene.toml"), text).unwrap();
    refused(
        &d.join("scene.toml"),
        &[
            "scene.toml:3:11",
            "model[0].variant: only glTF models have material variants",
        ],
    );
}

#[test]
fn a_bad_map_kd_names_the_obj_and_the_mtl() {
    let d = dir("map_kd");
    std::fs::write(d.join("broken.png"), b"not a png").unwrap();
    std::fs::write(d.join("m.mtl"), "newmtl skin\nmap_Kd broken.png\n").unwrap();
    std::fs::write(
        d.join("m.obj"),
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl skin\nf 1 2 3\n",
    )
    .unwrap();
    refused(
        &scene_with_models(&d, &["m.obj"], ""),
        &["m.obj: material 'skin' of", "m.mtl: map_Kd:", "broken.png"],
    );
}
