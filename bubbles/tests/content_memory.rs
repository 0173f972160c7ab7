//! The memory estimate against what the process really holds: for a few content-heavy
//! scenes, the peak resident memory a render reaches above the same scene without its
//! models is within the content's estimate plus the rasteriser's working memory (not
//! estimated: it depends on the pixels the triangles cover, see
//! `framework/src/content_budget.rs`), and the estimate is not wildly above it.

mod common;

use common::content::{parse_size, textured_gltf, triangle_bytes, triangle_gltf, write_json};
use integration_tests::{output_dir, repo_root};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The rasteriser's working memory while it bins a frame: up to about 60 MiB measured
/// with fifty shoes in one view.
const RASTER_SLACK: u64 = 96 << 20;

fn dir() -> PathBuf {
    let d = output_dir().join("content_memory");
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn scene(d: &Path, name: &str, models: &[String]) -> PathBuf {
    let mut text =
        "[render]\nwidth = 96\nheight = 54\n[environment]\ncourtyard = false\n".to_string();
    for (i, m) in models.iter().enumerate() {
        text.push_str(&format!(
            "[[model]]\npath = \"{m}\"\nposition = [{}, 1, 0]\n",
            i % 7
        ));
    }
    text.push_str("[[bubble]]\ncenter = [0.0, 1.8, 0.0]\nradius = 0.5\n");
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// (estimated content bytes, peak RSS bytes) of a render of `scene`.
fn measure(scene: &Path) -> (u64, u64) {
    let out = scene.with_extension("png");
    let o = Command::new(env!("CARGO_BIN_EXE_bubbles"))
        .args(["render", "--stats", "--memory-budget", "8GiB", "--scene"])
        .arg(scene)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let line = text
        .lines()
        .find(|l| l.starts_with("memory: estimated"))
        .expect("the --stats memory line");
    let sizes: Vec<u64> = line
        .split(['(', ')', ';'])
        .flat_map(|part| parse_size(part.trim()))
        .collect();
    // estimated total, of it content, the budget, peak RSS
    assert_eq!(sizes.len(), 4, "{line}");
    println!("{}: {line}", scene.display());
    (sizes[1], sizes[3])
}

/// A glTF of one textured triangle (with texture coordinates) whose image is `w`²
/// noise (it does not compress).
fn textured(d: &Path, name: &str, w: u32) -> String {
    let image = format!("{name}.png");
    let mut seed = 1u32;
    let noise = image::RgbaImage::from_fn(w, w, |_, _| {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        image::Rgba(seed.to_le_bytes())
    });
    noise.save(d.join(&image)).unwrap();
    // The triangle's 42 bytes, two of padding, then three UVs at byte 44.
    let mut bytes = triangle_bytes();
    bytes.extend([0, 0]);
    bytes.extend(
        [0.0f32, 0.0, 1.0, 0.0, 0.0, 1.0]
            .iter()
            .flat_map(|v| v.to_le_bytes()),
    );
    use base64::Engine;
    let uri = format!(
        "data:application/octet-stream;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(&bytes)
    );
    let mut v = textured_gltf(&image);
    v["buffers"] = json!([{"byteLength": bytes.len(), "uri": uri}]);
    let views = v["bufferViews"].as_array_mut().unwrap();
    views.push(json!({"buffer": 0, "byteOffset": 44, "byteLength": 24}));
    let accessors = v["accessors"].as_array_mut().unwrap();
    accessors.push(json!({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"}));
    v["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = json!(2);
    write_json(d, &format!("{name}.gltf"), &v)
}

/// A glTF of `n` nodes, each drawing the same triangle.
fn many_nodes(d: &Path, n: usize) -> String {
    let mut v = triangle_gltf();
    v["scenes"] = json!([{"nodes": (0..n).collect::<Vec<_>>()}]);
    v["nodes"] = json!((0..n).map(|_| json!({"mesh": 0})).collect::<Vec<_>>());
    write_json(d, &format!("nodes{n}.gltf"), &v)
}

#[test]
fn the_estimate_covers_what_content_heavy_scenes_hold() {
    let d = dir();
    let shoe = repo_root().join("assets/models/shoe/MaterialsVariantsShoe.gltf");
    let shoe = shoe.to_str().unwrap().to_string();
    let cases = [
        (
            "textures.toml",
            vec![textured(&d, "a", 2048), textured(&d, "b", 2048)],
        ),
        ("nodes.toml", vec![many_nodes(&d, 50_000)]),
        ("shoes.toml", vec![shoe; 20]),
    ];
    let (_, floor) = measure(&scene(&d, "none.toml", &[]));
    for (name, models) in cases {
        let (content, peak) = measure(&scene(&d, name, &models));
        let held = peak.saturating_sub(floor);
        println!(
            "{name}: content estimated {:.1} MiB, held {:.1} MiB above the scene without it",
            content as f64 / (1 << 20) as f64,
            held as f64 / (1 << 20) as f64
        );
        assert!(
            held <= content + RASTER_SLACK,
            "{name}: the estimate misses memory"
        );
        assert!(
            content <= 3 * held + (16 << 20),
            "{name}: the estimate is far too high"
        );
    }
}
