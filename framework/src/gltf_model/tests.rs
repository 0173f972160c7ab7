//! The loader on the shipped shoe and on generated files, good and bad.

use super::*;
use serde_json::json;

fn shoe() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/models/shoe/MaterialsVariantsShoe.gltf")
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("framework-gltf-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A one-triangle glTF with its buffer in a data URI: positions (3 × vec3 f32) then
/// three u16 indices.
fn triangle(positions: [[f32; 3]; 3], indices: [u16; 3]) -> serde_json::Value {
    let mut bytes: Vec<u8> = positions
        .iter()
        .flatten()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    bytes.extend(indices.iter().flat_map(|i| i.to_le_bytes()));
    let uri = format!(
        "data:application/octet-stream;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(&bytes)
    );
    json!({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": 42, "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6}
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
        ]
    })
}

const GOOD: [[f32; 3]; 3] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];

/// Parses `v` as `case.gltf` with a budget of `budget` bytes.
fn parse(v: &serde_json::Value, budget: u64) -> Result<GltfModel> {
    let mut budget = ContentBudget::new(budget);
    parse_gltf(
        v.to_string().as_bytes(),
        &dir().join("case.gltf"),
        &mut budget,
    )
}

#[test]
fn the_shoe_has_the_files_nodes_triangles_bounds_and_variants() {
    let m = load_gltf(&shoe(), &mut ContentBudget::unlimited()).unwrap();
    // The file: 3 nodes (Shoeobj ⊃ g_Shoe ⊃ Shoe), one primitive of 68 100 u32
    // indices, positions within ±1 scaled by the root's matrix (0.14893949, and a
    // translation of (0.00161, 0.0759, 0.00485)).
    assert_eq!(m.nodes.len(), 3);
    assert_eq!(m.triangles(), 68_100 / 3);
    assert_eq!(m.variants, ["midnight", "beach", "street"]);
    let (lo, hi) = m.bounds();
    let k = 0.148_939_49;
    let t = Vec3::new(0.001_610_487_7, 0.075_902_51, 0.004_850_998_5);
    let want_lo = Vec3::new(-1.0, -0.513_970_5, -0.388_741_76) * k + t;
    let want_hi = Vec3::new(1.000_000_1, 0.513_970_5, 0.388_741_76) * k + t;
    assert!(
        (lo - want_lo).abs().max_element() < 1e-5,
        "{lo} vs {want_lo}"
    );
    assert!(
        (hi - want_hi).abs().max_element() < 1e-5,
        "{hi} vs {want_hi}"
    );
    // Each variant maps the primitive to its own material, with its own texture.
    let p = &m.meshes[0][0];
    let image_of = |v: &str| {
        let v = m.variant(v).unwrap();
        let mat = p.variants.iter().find(|(pv, _)| *pv == v).unwrap().1;
        m.materials[mat].base_color_image.unwrap()
    };
    let images = [image_of("midnight"), image_of("beach"), image_of("street")];
    assert_eq!(images, [1, 3, 4]);
    for i in images {
        assert!(m.images[i].as_ref().is_some_and(|img| img.width() > 0));
    }
    // Every material shares the one normal map, decoded too.
    for mat in &m.materials {
        assert_eq!((mat.normal_image, mat.normal_scale), (Some(2), 1.0));
    }
    assert!(m.images[2].is_some());
}

#[test]
fn punctual_lights_come_with_their_nodes() {
    let mut v = triangle(GOOD, [0, 1, 2]);
    v["extensionsUsed"] = json!(["KHR_lights_punctual"]);
    v["extensions"] = json!({"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1.0, 0.5, 0.25], "intensity": 40.0, "range": 6.0},
        {"type": "directional"}
    ]}});
    v["scenes"] = json!([{"nodes": [0, 1, 2]}]);
    v["nodes"] = json!([
        {"mesh": 0},
        {"translation": [0, 2, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"extensions": {"KHR_lights_punctual": {"light": 1}}}
    ]);
    let m = parse(&v, 1 << 20).unwrap();
    let lights: Vec<_> = m.nodes.iter().filter_map(|n| n.light).collect();
    // The point light, at its node; the directional one is left out.
    assert_eq!(lights.len(), 1);
    assert_eq!(lights[0].color, Vec3::new(1.0, 0.5, 0.25));
    assert_eq!((lights[0].intensity, lights[0].range), (40.0, Some(6.0)));
    assert_eq!(m.nodes[1].translation, Vec3::new(0.0, 2.0, 0.0));
}

#[test]
fn a_data_uri_triangle_loads() {
    let m = parse(&triangle(GOOD, [0, 1, 2]), 1 << 20).unwrap();
    assert_eq!(m.triangles(), 1);
    let n = &m.meshes[0][0].mesh.normals;
    assert!(n.iter().all(|v| (*v - Vec3::Z).length() < 1e-6), "{n:?}");
}

/// A normal-mapped primitive without `TANGENT` (the shoe's) gets MikkTSpace's, one per
/// vertex, unit, perpendicular to its normal; one without a normal map gets none.
#[test]
fn tangents_are_the_files_or_mikktspaces_where_a_normal_map_needs_them() {
    let model = load_gltf(&shoe(), &mut ContentBudget::unlimited()).unwrap();
    for p in model.meshes.iter().flatten() {
        let m = &p.mesh;
        assert_eq!(
            m.tangents.len(),
            m.positions.len(),
            "the shoe is normal-mapped"
        );
        for (t, n) in m.tangents.iter().zip(&m.normals) {
            let unit = (t.truncate().length() - 1.0).abs() < 1e-4;
            assert!(
                t.w.abs() == 1.0 && unit && t.truncate().dot(*n).abs() < 1e-3,
                "{t} {n}"
            );
        }
    }
    let plain = parse(&triangle(GOOD, [0, 1, 2]), 1 << 30).unwrap();
    assert!(plain.meshes[0][0].mesh.tangents.is_empty());
}

#[test]
fn bad_files_are_refused_by_name_and_reason() {
    let d = dir();
    let mut cases: Vec<(&str, Vec<u8>, &str)> = Vec::new();
    // Missing .bin: the shoe's JSON alone in another folder.
    let shoe_json = std::fs::read(shoe()).unwrap();
    cases.push(("nobin.gltf", shoe_json.clone(), "MaterialsVariantsShoe.bin"));
    // Binary glTF: truncated, wrong magic, wrong version.
    let json = triangle(GOOD, [0, 1, 2]).to_string();
    let mut glb = b"glTF".to_vec();
    glb.extend(2u32.to_le_bytes());
    let padded = format!("{json:<width$}", width = json.len().div_ceil(4) * 4);
    glb.extend(((12 + 8 + padded.len()) as u32).to_le_bytes());
    glb.extend((padded.len() as u32).to_le_bytes());
    glb.extend(b"JSON");
    glb.extend(padded.as_bytes());
    assert!(
        parse_gltf(&glb, &d.join("ok.glb"), &mut ContentBudget::unlimited(),).is_ok(),
        "a valid .glb loads"
    );
    cases.push((
        "truncated.glb",
        glb[..glb.len() / 2].to_vec(),
        "not a readable glTF",
    ));
    let mut magic = glb.clone();
    magic[..4].copy_from_slice(b"glTX");
    cases.push(("magic.glb", magic, "not a readable glTF"));
    let mut version = glb.clone();
    version[4..8].copy_from_slice(&1u32.to_le_bytes());
    cases.push(("version.glb", version, "not a readable glTF"));
    cases.push((
        "notgltf.gltf",
        br#"{"hello": "world"}"#.to_vec(),
        "not a readable glTF",
    ));
    for (name, bytes, reason) in cases {
        let p = d.join(name);
        std::fs::write(&p, &bytes).unwrap();
        let e = load_gltf(&p, &mut ContentBudget::unlimited())
            .unwrap_err()
            .to_string();
        assert!(e.contains(name) && e.contains(reason), "{name}: {e}");
    }
    // JSON cases.
    let mut out_of_range = triangle(GOOD, [0, 1, 2]);
    out_of_range["accessors"][0]["count"] = json!(4);
    let mut past = triangle(GOOD, [0, 1, 7]);
    past["accessors"][1]["max"] = json!([7]);
    let mut huge = triangle(GOOD, [0, 1, 2]);
    huge["accessors"][0]["count"] = json!(400_000_000);
    huge["bufferViews"][0]["byteLength"] = json!(4_800_000_000u64);
    huge["buffers"][0]["byteLength"] = json!(4_800_000_006u64);
    let mut cycle = triangle(GOOD, [0, 1, 2]);
    cycle["nodes"] = json!([{"mesh": 0, "children": [1]}, {"children": [0]}]);
    // TANGENT must be VEC4 (xyz and the bitangent's sign): the positions' VEC3 is not.
    let mut tangent_vec3 = triangle(GOOD, [0, 1, 2]);
    tangent_vec3["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = json!(0);
    let mut occlusion = triangle(GOOD, [0, 1, 2]);
    occlusion["images"] = json!([{"uri": "none.png"}]);
    occlusion["textures"] = json!([{"source": 0}]);
    occlusion["materials"] = json!([{"occlusionTexture": {"index": 0, "strength": 2.0}}]);
    occlusion["meshes"][0]["primitives"][0]["material"] = json!(0);
    let mut draco = triangle(GOOD, [0, 1, 2]);
    draco["extensionsUsed"] = json!(["KHR_draco_mesh_compression"]);
    draco["extensionsRequired"] = json!(["KHR_draco_mesh_compression"]);
    for (name, v, reason) in [
        (
            "accessor out of range",
            out_of_range,
            "past bufferViews[0]'s 36 bytes",
        ),
        (
            "index past the vertices",
            past,
            "index 7 is past the 3 vertices",
        ),
        (
            "gigabytes of vertices",
            huge,
            "buffers[0] needs an estimated 4.47 GiB",
        ),
        (
            "NaN position",
            triangle([[f32::NAN, 0.0, 0.0], GOOD[1], GOOD[2]], [0, 1, 2]),
            "not finite",
        ),
        ("node cycle", cycle, "cycle"),
        (
            "a TANGENT of three components",
            tangent_vec3,
            "accessors[0] (TANGENT): Vec3 of F32 is not a type TANGENT may have",
        ),
        (
            "an occlusion strength of 2",
            occlusion,
            "materials[0].occlusionTexture.strength: 2 is out of range 0 ..= 1",
        ),
        // Refused by name (by the gltf crate's validation, which knows the list too).
        ("unsupported extension", draco, "KHR_draco_mesh_compression"),
    ] {
        let e = parse(&v, 1 << 30).unwrap_err().to_string();
        assert!(e.contains("case.gltf") && e.contains(reason), "{name}: {e}");
    }
}
