//! glTF 2.0 models (`.gltf` with `.bin` files or data URIs, and `.glb`), through the
//! `gltf` crate, into plain data the scene graph is built from: the node tree with its
//! transforms, triangle meshes, materials (base colour factor and texture, metallic,
//! roughness, emissive), `KHR_materials_variants` and `KHR_lights_punctual` point
//! lights.
//!
//! Every byte range is checked before it is read (an accessor past its buffer view, a
//! view past its buffer, a buffer shorter than declared), the vertex count against a
//! budget before any vertex is read, every index against the vertex count, every
//! position for being finite, and the node tree for cycles; an extension the file
//! *requires* and this loader does not know is refused by name. Not read: occlusion
//! and metallic-roughness textures (their factors are), skins, morph targets,
//! animations, cameras, sparse accessors (refused).

use crate::input_file::read_bounded;
use crate::obj::generated_normals;
use crate::resources::Mesh;
use crate::{Error, Result};
use base64::Engine;
use glam::{Mat4, Quat, Vec2, Vec3, Vec4};
use std::path::{Path, PathBuf};

/// `.gltf`/`.glb` files larger than this are refused before parsing.
pub const MAX_GLTF_BYTES: u64 = 512 << 20;
/// Any one `.bin` or image file larger than this is refused.
pub const MAX_RESOURCE_BYTES: u64 = 512 << 20;
/// The required extensions this loader implements.
pub const SUPPORTED_EXTENSIONS: [&str; 2] = ["KHR_materials_variants", "KHR_lights_punctual"];

/// One node of the tree.
#[derive(Clone, Debug)]
pub struct GltfNode {
    /// Its name (or `node N`).
    pub name: String,
    /// Its parent's index in [`GltfModel::nodes`] (parents come first).
    pub parent: Option<usize>,
    /// Local translation, rotation, scale (a matrix is decomposed).
    pub translation: Vec3,
    /// …
    pub rotation: Quat,
    /// …
    pub scale: Vec3,
    /// The mesh it draws, an index into [`GltfModel::meshes`].
    pub mesh: Option<usize>,
    /// A `KHR_lights_punctual` point or spot light at the node (spots as points).
    pub light: Option<GltfLight>,
}

/// A punctual light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GltfLight {
    /// Linear colour.
    pub color: Vec3,
    /// The file's intensity (candela for point lights).
    pub intensity: f32,
    /// Its range, if the file gives one.
    pub range: Option<f32>,
}

/// One triangle list of a mesh.
#[derive(Clone, Debug)]
pub struct GltfPrimitive {
    /// The triangles.
    pub mesh: Mesh,
    /// Its default material.
    pub material: Option<usize>,
    /// `KHR_materials_variants`: (variant index, material index).
    pub variants: Vec<(usize, usize)>,
}

/// What the G-buffer uses of a material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GltfMaterial {
    /// Base colour factor (linear RGBA).
    pub base_color: Vec4,
    /// The image of the base colour texture (sRGB), an index into [`GltfModel::images`].
    pub base_color_image: Option<usize>,
    /// Metallic factor.
    pub metallic: f32,
    /// Roughness factor.
    pub roughness: f32,
    /// Emissive factor (linear RGB).
    pub emissive: Vec3,
    /// The image of the tangent-space normal map (linear), and its scale.
    pub normal_image: Option<usize>,
    /// …
    pub normal_scale: f32,
}

/// A loaded model.
#[derive(Clone, Debug)]
pub struct GltfModel {
    /// The default scene's nodes, parents before children.
    pub nodes: Vec<GltfNode>,
    /// Meshes, each a list of primitives.
    pub meshes: Vec<Vec<GltfPrimitive>>,
    /// Materials.
    pub materials: Vec<GltfMaterial>,
    /// Decoded images: those used as base colour or normal map (others `None`).
    pub images: Vec<Option<image::RgbaImage>>,
    /// `KHR_materials_variants` names.
    pub variants: Vec<String>,
}

impl GltfModel {
    /// Triangles drawn (meshes counted once per node that draws them).
    pub fn triangles(&self) -> usize {
        self.nodes
            .iter()
            .filter_map(|n| n.mesh)
            .map(|m| {
                self.meshes[m]
                    .iter()
                    .map(|p| p.mesh.indices.len() / 3)
                    .sum::<usize>()
            })
            .sum()
    }

    /// Each node's transform in the model's frame.
    pub fn world_matrices(&self) -> Vec<Mat4> {
        let mut out: Vec<Mat4> = Vec::with_capacity(self.nodes.len());
        for n in &self.nodes {
            let local = Mat4::from_scale_rotation_translation(n.scale, n.rotation, n.translation);
            out.push(match n.parent {
                Some(p) => out[p] * local,
                None => local,
            });
        }
        out
    }

    /// The axis-aligned bounds of every drawn vertex in the model's frame.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let (mut lo, mut hi) = (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN));
        for (n, m) in self.nodes.iter().zip(self.world_matrices()) {
            for p in n.mesh.iter().flat_map(|&i| &self.meshes[i]) {
                for v in &p.mesh.positions {
                    let w = m.transform_point3(*v);
                    (lo, hi) = (lo.min(w), hi.max(w));
                }
            }
        }
        (lo, hi)
    }

    /// The index of the variant called `name`.
    pub fn variant(&self, name: &str) -> Option<usize> {
        self.variants.iter().position(|v| v == name)
    }
}

/// Loads `path` (`.gltf` or `.glb`), refusing more than `max_vertices` vertices.
pub fn load_gltf(path: &Path, max_vertices: usize) -> Result<GltfModel> {
    let bytes = read_bounded(path, MAX_GLTF_BYTES, "glTF files")?;
    parse_gltf(&bytes, path, max_vertices)
}

/// [`load_gltf`] of bytes already read; `path` names them and its folder holds the
/// files they refer to.
pub fn parse_gltf(bytes: &[u8], path: &Path, max_vertices: usize) -> Result<GltfModel> {
    let bad = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason,
    };
    let gltf = gltf::Gltf::from_slice(bytes)
        .map_err(|e| bad(format!("not a readable glTF 2.0 file: {e}")))?;
    for ext in gltf.extensions_required() {
        if !SUPPORTED_EXTENSIONS.contains(&ext) {
            return Err(bad(format!(
                "requires the extension {ext}, which is not supported"
            )));
        }
    }
    let folder = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    let buffers = gltf
        .buffers()
        .map(|b| {
            let data = match b.source() {
                gltf::buffer::Source::Bin => gltf.blob.clone().ok_or_else(|| {
                    bad(format!(
                        "buffer {} is the BIN chunk, which is missing",
                        b.index()
                    ))
                })?,
                gltf::buffer::Source::Uri(uri) => resource(uri, &folder, path)?,
            };
            if data.len() < b.length() {
                return Err(bad(format!(
                    "buffer {} holds {} bytes, fewer than the {} it declares",
                    b.index(),
                    data.len(),
                    b.length()
                )));
            }
            Ok(data)
        })
        .collect::<Result<Vec<Vec<u8>>>>()?;

    // Every accessor a primitive reads must lie inside its view and buffer.
    let check = |a: &gltf::Accessor, what: &str| -> Result<()> {
        if a.sparse().is_some() {
            return Err(bad(format!(
                "accessor {} ({what}) is sparse: not supported",
                a.index()
            )));
        }
        let view = a.view().ok_or_else(|| {
            bad(format!(
                "accessor {} ({what}) has no buffer view",
                a.index()
            ))
        })?;
        let buffer_len = buffers[view.buffer().index()].len() as u64;
        let view_end = view.offset() as u64 + view.length() as u64;
        let stride = view.stride().unwrap_or(a.size()) as u64;
        let end = view.offset() as u64
            + a.offset() as u64
            + stride * (a.count() as u64).saturating_sub(1)
            + a.size() as u64;
        if a.count() > 0 && (end > view_end || view_end > buffer_len) {
            return Err(bad(format!(
                "accessor {} ({what}) reaches byte {end}, past its buffer view or buffer",
                a.index()
            )));
        }
        Ok(())
    };
    let mut vertices = 0usize;
    for mesh in gltf.meshes() {
        for p in mesh.primitives() {
            if let Some(a) = p.get(&gltf::Semantic::Positions) {
                vertices = vertices.saturating_add(a.count());
            }
        }
    }
    if vertices > max_vertices {
        return Err(bad(format!(
            "{vertices} vertices is more than the {max_vertices} allowed"
        )));
    }

    let mut meshes = Vec::new();
    for mesh in gltf.meshes() {
        let mut prims = Vec::new();
        for p in mesh.primitives() {
            if p.mode() != gltf::mesh::Mode::Triangles {
                log::warn!(
                    "{}: mesh {} has a non-triangle primitive; left out",
                    path.display(),
                    mesh.index()
                );
                continue;
            }
            let pos = p.get(&gltf::Semantic::Positions).ok_or_else(|| {
                bad(format!(
                    "mesh {} has a primitive without POSITION",
                    mesh.index()
                ))
            })?;
            check(&pos, "POSITION")?;
            for (s, what) in [
                (gltf::Semantic::Normals, "NORMAL"),
                (gltf::Semantic::TexCoords(0), "TEXCOORD_0"),
            ] {
                if let Some(a) = p.get(&s) {
                    check(&a, what)?;
                }
            }
            if let Some(a) = p.indices() {
                check(&a, "indices")?;
            }
            let reader = p.reader(|b| buffers.get(b.index()).map(|d| d.as_slice()));
            let positions: Vec<Vec3> = reader
                .read_positions()
                .map(|it| it.map(Vec3::from).collect())
                .unwrap_or_default();
            let n = positions.len();
            if let Some(i) = positions.iter().position(|v| !v.is_finite()) {
                return Err(bad(format!(
                    "mesh {}: position {i} is not finite",
                    mesh.index()
                )));
            }
            let indices: Vec<u32> = match reader.read_indices() {
                Some(r) => r.into_u32().collect(),
                None => (0..n as u32).collect(),
            };
            if let Some(&i) = indices.iter().find(|&&i| i as usize >= n) {
                return Err(bad(format!(
                    "mesh {}: index {i} is past the {n} vertices",
                    mesh.index()
                )));
            }
            if !indices.len().is_multiple_of(3) {
                return Err(bad(format!(
                    "mesh {}: {} indices is not whole triangles",
                    mesh.index(),
                    indices.len()
                )));
            }
            let normals = match reader.read_normals() {
                Some(it) => {
                    let v: Vec<Vec3> = it.map(|v| Vec3::from(v).normalize_or(Vec3::Y)).collect();
                    if v.len() == n {
                        v
                    } else {
                        generated_normals(&positions, &indices)
                    }
                }
                None => generated_normals(&positions, &indices),
            };
            let texcoords = match reader.read_tex_coords(0) {
                Some(t) => {
                    let v: Vec<Vec2> = t.into_f32().map(Vec2::from).collect();
                    if v.len() == n {
                        v
                    } else {
                        vec![Vec2::ZERO; n]
                    }
                }
                None => vec![Vec2::ZERO; n],
            };
            let mesh_data = Mesh {
                positions,
                normals,
                texcoords,
                indices,
            };
            mesh_data.validate()?;
            let variants = p
                .mappings()
                .flat_map(|m| {
                    let material = m.material().index().unwrap_or(0);
                    m.variants()
                        .iter()
                        .map(move |&v| (v as usize, material))
                        .collect::<Vec<_>>()
                })
                .collect();
            prims.push(GltfPrimitive {
                mesh: mesh_data,
                material: p.material().index(),
                variants,
            });
        }
        meshes.push(prims);
    }

    let materials: Vec<GltfMaterial> = gltf
        .materials()
        .map(|m| {
            let pbr = m.pbr_metallic_roughness();
            GltfMaterial {
                base_color: Vec4::from(pbr.base_color_factor()),
                base_color_image: pbr
                    .base_color_texture()
                    .map(|t| t.texture().source().index()),
                metallic: pbr.metallic_factor(),
                roughness: pbr.roughness_factor(),
                emissive: Vec3::from(m.emissive_factor()),
                normal_image: m.normal_texture().map(|t| t.texture().source().index()),
                normal_scale: m.normal_texture().map_or(1.0, |t| t.scale()),
            }
        })
        .collect();

    // Decode each image used as a base colour or normal map, once.
    let mut images: Vec<Option<image::RgbaImage>> = vec![None; gltf.images().count()];
    let used: Vec<usize> = materials
        .iter()
        .flat_map(|m| [m.base_color_image, m.normal_image])
        .flatten()
        .collect();
    for i in used {
        if images[i].is_some() {
            continue;
        }
        let img = gltf.images().nth(i).expect("validated index");
        let (bytes, name) = match img.source() {
            gltf::image::Source::Uri { uri, .. } => {
                (resource(uri, &folder, path)?, uri.to_string())
            }
            gltf::image::Source::View { view, .. } => {
                let data = &buffers[view.buffer().index()];
                let (start, end) = (view.offset(), view.offset() + view.length());
                let slice = data
                    .get(start..end)
                    .ok_or_else(|| bad(format!("image {i}'s buffer view is past its buffer")))?;
                (slice.to_vec(), format!("image {i}"))
            }
        };
        let decoded = image::load_from_memory(&bytes)
            .map_err(|e| bad(format!("{name}: not a readable image: {e}")))?;
        images[i] = Some(decoded.to_rgba8());
    }

    // The default scene's tree, parents first; a node reached twice is a cycle (or a
    // node with two parents, which glTF forbids too).
    let scene = gltf
        .default_scene()
        .or_else(|| gltf.scenes().next())
        .ok_or_else(|| bad("no scene".into()))?;
    let mut nodes = Vec::new();
    let mut seen = vec![false; gltf.nodes().count()];
    let mut stack: Vec<(gltf::Node, Option<usize>)> = scene.nodes().map(|n| (n, None)).collect();
    stack.reverse();
    while let Some((node, parent)) = stack.pop() {
        if std::mem::replace(&mut seen[node.index()], true) {
            return Err(bad(format!(
                "node {} is reached twice: the node tree has a cycle or a node with two parents",
                node.index()
            )));
        }
        let (t, r, s) = node.transform().decomposed();
        let (translation, rotation, scale) = (Vec3::from(t), Quat::from_array(r), Vec3::from(s));
        if !(translation.is_finite() && rotation.is_finite() && scale.is_finite()) {
            return Err(bad(format!(
                "node {}: its transform is not finite",
                node.index()
            )));
        }
        let light = node.light().and_then(|l| match l.kind() {
            gltf::khr_lights_punctual::Kind::Directional => None,
            _ => Some(GltfLight {
                color: Vec3::from(l.color()),
                intensity: l.intensity(),
                range: l.range(),
            }),
        });
        let me = nodes.len();
        nodes.push(GltfNode {
            name: node
                .name()
                .map_or_else(|| format!("node {}", node.index()), String::from),
            parent,
            translation,
            rotation: rotation.normalize(),
            scale,
            mesh: node.mesh().map(|m| m.index()),
            light,
        });
        let children: Vec<_> = node.children().collect();
        for c in children.into_iter().rev() {
            stack.push((c, Some(me)));
        }
    }
    let variants = gltf
        .variants()
        .map(|v| v.map(|v| v.name().to_string()).collect())
        .unwrap_or_default();
    Ok(GltfModel {
        nodes,
        meshes,
        materials,
        images,
        variants,
    })
}

/// The bytes of `uri`: a base64 `data:` URI, or a file relative to `folder`.
fn resource(uri: &str, folder: &Path, gltf: &Path) -> Result<Vec<u8>> {
    if let Some(rest) = uri.strip_prefix("data:") {
        let (_, payload) = rest.split_once(";base64,").ok_or_else(|| Error::Input {
            path: gltf.to_path_buf(),
            reason: "a data URI that is not base64".into(),
        })?;
        return base64::engine::general_purpose::STANDARD
            .decode(payload)
            .map_err(|e| Error::Input {
                path: gltf.to_path_buf(),
                reason: format!("a data URI that is not valid base64: {e}"),
            });
    }
    let file: PathBuf = folder.join(percent_decoded(uri));
    read_bounded(&file, MAX_RESOURCE_BYTES, "glTF resources").map_err(|e| Error::Input {
        path: gltf.to_path_buf(),
        reason: format!("a file it refers to cannot be used: {e}"),
    })
}

/// `%20` and the like in a relative URI.
fn percent_decoded(uri: &str) -> String {
    let b = uri.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| (c as char).to_digit(16);
        if b[i] == b'%' && i + 2 < b.len() {
            if let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2])) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn shoe() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../assets/models/shoe/MaterialsVariantsShoe.gltf")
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

    fn parse(v: &serde_json::Value, max: usize) -> Result<GltfModel> {
        parse_gltf(v.to_string().as_bytes(), &dir().join("case.gltf"), max)
    }

    #[test]
    fn the_shoe_has_the_files_nodes_triangles_bounds_and_variants() {
        let m = load_gltf(&shoe(), 1_000_000).unwrap();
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
        let m = parse(&v, 100).unwrap();
        let lights: Vec<_> = m.nodes.iter().filter_map(|n| n.light).collect();
        // The point light, at its node; the directional one is left out.
        assert_eq!(lights.len(), 1);
        assert_eq!(lights[0].color, Vec3::new(1.0, 0.5, 0.25));
        assert_eq!((lights[0].intensity, lights[0].range), (40.0, Some(6.0)));
        assert_eq!(m.nodes[1].translation, Vec3::new(0.0, 2.0, 0.0));
    }

    #[test]
    fn a_data_uri_triangle_loads() {
        let m = parse(&triangle(GOOD, [0, 1, 2]), 100).unwrap();
        assert_eq!(m.triangles(), 1);
        let n = &m.meshes[0][0].mesh.normals;
        assert!(n.iter().all(|v| (*v - Vec3::Z).length() < 1e-6), "{n:?}");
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
            parse_gltf(&glb, &d.join("ok.glb"), 100).is_ok(),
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
            let e = load_gltf(&p, 1_000_000).unwrap_err().to_string();
            assert!(e.contains(name) && e.contains(reason), "{name}: {e}");
        }
        // JSON cases.
        let mut out_of_range = triangle(GOOD, [0, 1, 2]);
        out_of_range["accessors"][0]["count"] = json!(4);
        let mut past = triangle(GOOD, [0, 1, 7]);
        past["accessors"][1]["max"] = json!([7]);
        let mut huge = triangle(GOOD, [0, 1, 2]);
        huge["accessors"][0]["count"] = json!(400_000_000);
        let mut cycle = triangle(GOOD, [0, 1, 2]);
        cycle["nodes"] = json!([{"mesh": 0, "children": [1]}, {"children": [0]}]);
        let mut draco = triangle(GOOD, [0, 1, 2]);
        draco["extensionsUsed"] = json!(["KHR_draco_mesh_compression"]);
        draco["extensionsRequired"] = json!(["KHR_draco_mesh_compression"]);
        for (name, v, reason) in [
            (
                "accessor out of range",
                out_of_range,
                "past its buffer view",
            ),
            (
                "index past the vertices",
                past,
                "index 7 is past the 3 vertices",
            ),
            (
                "gigabytes of vertices",
                huge,
                "400000000 vertices is more than",
            ),
            (
                "NaN position",
                triangle([[f32::NAN, 0.0, 0.0], GOOD[1], GOOD[2]], [0, 1, 2]),
                "not finite",
            ),
            ("node cycle", cycle, "cycle"),
            // Refused by name (by the gltf crate's validation, which knows the list too).
            ("unsupported extension", draco, "KHR_draco_mesh_compression"),
        ] {
            let e = parse(&v, 1_000_000).unwrap_err().to_string();
            assert!(e.contains("case.gltf") && e.contains(reason), "{name}: {e}");
        }
    }
}
