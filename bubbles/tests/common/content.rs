//! Generated content for the hostile-input tests: one-triangle glTF files, a PNG of any
//! size written row by row, a GLB of many indices, scenes of models, and runs of
//! `bubbles` that must be refused by name — quickly, writing nothing.

use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// `bubbles` with `args` and `env`; how long it took.
pub fn bubbles(args: &[&str], env: &[(&str, &str)]) -> (Output, Duration) {
    let start = Instant::now();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_bubbles"));
    cmd.args(args);
    for (k, v) in env {
        cmd.env(k, v);
    }
    (cmd.output().expect("run bubbles"), start.elapsed())
}

/// A scene of one bubble and `models` (paths relative to the scene), no courtyard.
pub fn scene_with_models(d: &Path, models: &[&str], extra: &str) -> PathBuf {
    let mut text =
        format!("[render]\nwidth = 64\nheight = 36\n[environment]\ncourtyard = false\n{extra}\n");
    for m in models {
        text.push_str(&format!(
            "[[model]]\npath = \"{m}\"\nposition = [0, 1.5, 0]\n"
        ));
    }
    text.push_str("[[bubble]]\ncenter = [0.0, 1.8, 0.0]\nradius = 0.5\n");
    let p = d.join("scene.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// Renders `scene` with a 64 MiB budget and checks it is refused: exit 2, every one of
/// `mentions` in the message, no panic, no image, and quickly (nothing was loaded).
pub fn refused(scene: &Path, mentions: &[&str]) {
    refused_with(scene, &[], &[], mentions)
}

pub fn refused_with(scene: &Path, args: &[&str], env: &[(&str, &str)], mentions: &[&str]) {
    let out = scene.with_extension("png");
    let mut all = vec!["render", "--memory-budget", "64MiB", "--scene"];
    all.push(scene.to_str().unwrap());
    all.extend(["--out", out.to_str().unwrap()]);
    all.extend(args);
    let (o, took) = bubbles(&all, env);
    let err = String::from_utf8_lossy(&o.stderr);
    println!(
        "{}: {} ({:.2} s)",
        scene.display(),
        err.trim(),
        took.as_secs_f64()
    );
    assert_eq!(o.status.code(), Some(2), "{err}");
    for m in mentions {
        assert!(err.contains(m), "expected '{m}' in: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
    assert!(!out.exists(), "an image was written");
    assert!(took < Duration::from_secs(20), "took {took:?}");
}

/// Renders `scene` and checks it succeeds; returns the image.
pub fn renders(scene: &Path, args: &[&str]) -> image::RgbaImage {
    let out = scene.with_extension("png");
    let mut all = vec!["render", "--scene", scene.to_str().unwrap()];
    all.extend(["--out", out.to_str().unwrap()]);
    all.extend(args);
    let (o, _) = bubbles(&all, &[]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{}: {err}", scene.display());
    assert!(!err.contains("GL_INVALID"), "{err}");
    image::open(&out).unwrap().to_rgba8()
}

/// Little-endian bytes of `floats` then `indices` (u16).
pub fn triangle_bytes() -> Vec<u8> {
    let positions = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
    let mut b: Vec<u8> = positions.iter().flat_map(|v| v.to_le_bytes()).collect();
    b.extend([0u16, 1, 2].iter().flat_map(|i| i.to_le_bytes()));
    b
}

/// A glTF of one triangle (its buffer a data URI) drawn by one node.
pub fn triangle_gltf() -> Value {
    use base64::Engine;
    let uri = format!(
        "data:application/octet-stream;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(triangle_bytes())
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

pub fn write_json(d: &Path, name: &str, v: &Value) -> String {
    std::fs::write(d.join(name), v.to_string()).unwrap();
    name.to_string()
}

/// A PNG of `w`×`h` black texels, written row by row (an 11000² one is 375 KB on disk
/// and 484 MB decoded, and never that in this process).
pub fn black_png(path: &Path, w: u32, h: u32) {
    let file = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    let mut encoder = png::Encoder::new(file, w, h);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_compression(png::Compression::Fast);
    let mut writer = encoder
        .write_header()
        .unwrap()
        .into_stream_writer()
        .unwrap();
    let row = vec![0u8; w as usize * 4];
    for _ in 0..h {
        std::io::Write::write_all(&mut writer, &row).unwrap();
    }
    writer.finish().unwrap();
}

/// A glTF of the triangle with a base colour texture `image`.
pub fn textured_gltf(image: &str) -> Value {
    let mut v = triangle_gltf();
    v["materials"] = json!([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]);
    v["textures"] = json!([{"source": 0}]);
    v["images"] = json!([{"uri": image}]);
    v["meshes"][0]["primitives"][0]["material"] = json!(0);
    v
}

/// A GLB whose one primitive indexes its three vertices `count` times over.
pub fn glb_of_indices(path: &Path, count: usize) {
    let mut bin = triangle_bytes()[..36].to_vec();
    bin.extend((0..count).flat_map(|i| ((i % 3) as u32).to_le_bytes()));
    let json = json!({
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": bin.len()}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": count * 4}
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5125, "count": count, "type": "SCALAR"}
        ]
    })
    .to_string();
    let json = format!("{json:<w$}", w = json.len().div_ceil(4) * 4);
    let mut glb = b"glTF".to_vec();
    glb.extend(2u32.to_le_bytes());
    glb.extend(((12 + 8 + json.len() + 8 + bin.len()) as u32).to_le_bytes());
    glb.extend((json.len() as u32).to_le_bytes());
    glb.extend(b"JSON");
    glb.extend(json.as_bytes());
    glb.extend((bin.len() as u32).to_le_bytes());
    glb.extend(b"BIN\0");
    glb.extend(&bin);
    std::fs::write(path, glb).unwrap();
}

/// The `--stats` memory line's total and content, in bytes (to a KiB).
pub fn memory_line(text: &str) -> (u64, u64) {
    let line = text
        .lines()
        .find(|l| l.starts_with("memory: estimated"))
        .unwrap();
    let sizes: Vec<u64> = line
        .split(['(', ')', ','])
        .flat_map(|part| parse_size(part.trim()))
        .collect();
    (sizes[0], sizes[1])
}

pub fn parse_size(text: &str) -> Option<u64> {
    let mut words = text
        .split_whitespace()
        .skip_while(|w| w.parse::<f64>().is_err());
    let value: f64 = words.next()?.parse().ok()?;
    let unit = match words.next()? {
        "KiB" => 1u64 << 10,
        "MiB" => 1 << 20,
        "GiB" => 1 << 30,
        _ => return None,
    };
    Some((value * unit as f64) as u64)
}
