//! glTF 2.0 models (`.gltf` with `.bin` files or data URIs, and `.glb`), through the
//! `gltf` crate, into plain data the scene graph is built from: the node tree with its
//! transforms, triangle meshes with their tangents (stored, or MikkTSpace's:
//! `tangents.rs`), metallic-roughness materials (base colour, metallic-roughness,
//! occlusion, emissive and normal textures with their factors),
//! `KHR_materials_variants` and `KHR_lights_punctual` point lights.
//!
//! Everything a file declares is checked before it is read (`checks.rs`): accessor
//! types, strides and byte ranges, material and light values against the
//! specification's ranges, the node tree for cycles (`nodes.rs`, without recursion);
//! then what it will make — its parsed document, vertices, indices, decoded texels,
//! nodes — is charged to a [`ContentBudget`] before it is made, and its images are held
//! to the driver's texture size by their headers. An extension the file *requires* and
//! this loader does not know is refused by name. Not read: texture coordinates past
//! `TEXCOORD_0` (a texture that names another set reads set 0, with a warning), texture
//! transforms, skins, morph targets, animations, cameras, sparse accessors (refused).

mod checks;
mod images;
mod meshes;
mod nodes;
pub mod tangents;
#[cfg(test)]
mod tests;

pub use checks::{MAX_LIGHT_INTENSITY, MAX_LIGHT_RANGE, MAX_NORMAL_SCALE};

use crate::content_budget::{ContentBudget, BYTES_PER_NODE};
use crate::input_file::read_bounded;
use crate::resources::Mesh;
use crate::{Error, Result};
use base64::Engine;
use glam::{Mat4, Quat, Vec3, Vec4};
use std::path::{Path, PathBuf};

/// `.gltf`/`.glb` files larger than this are refused before parsing.
pub const MAX_GLTF_BYTES: u64 = 512 << 20;
/// Any one `.bin` or image file larger than this is refused.
pub const MAX_RESOURCE_BYTES: u64 = 512 << 20;
/// Bytes the parsed document costs per byte of JSON text, at most (measured on node-
/// and accessor-heavy files: the gltf crate's document of a million nodes).
const JSON_BYTES_PER_BYTE: u64 = 16;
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

/// A metallic-roughness material, as the G-buffer takes it.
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
    /// The image of the metallic-roughness texture (linear: G roughness, B metalness).
    pub metallic_roughness_image: Option<usize>,
    /// The image of the occlusion texture (linear, R), and its strength.
    pub occlusion_image: Option<usize>,
    /// …
    pub occlusion_strength: f32,
    /// Emissive factor (linear RGB).
    pub emissive: Vec3,
    /// The image of the emissive texture (sRGB).
    pub emissive_image: Option<usize>,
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
    /// Decoded images: those a material uses (others `None`).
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

    /// Primitives drawn: each mesh's, once per node that draws it.
    pub fn drawn_primitives(&self) -> usize {
        self.nodes
            .iter()
            .filter_map(|n| n.mesh)
            .map(|m| self.meshes[m].len())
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

/// Loads `path` (`.gltf` or `.glb`), charging what it makes to `budget` before making
/// it and holding it to the budget's limits.
pub fn load_gltf(path: &Path, budget: &mut ContentBudget) -> Result<GltfModel> {
    if let Ok(meta) = std::fs::metadata(path) {
        budget.charge(path, "the file", meta.len())?;
    }
    let bytes = read_bounded(path, MAX_GLTF_BYTES, "glTF files")?;
    parse_gltf(&bytes, path, budget)
}

/// [`load_gltf`] of bytes already read; `path` names them and its folder holds the
/// files they refer to.
pub fn parse_gltf(bytes: &[u8], path: &Path, budget: &mut ContentBudget) -> Result<GltfModel> {
    let bad = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason,
    };
    budget.charge(path, "its parsed JSON and binary chunk", parse_cost(bytes))?;
    let gltf::Gltf { document, mut blob } = gltf::Gltf::from_slice(bytes)
        .map_err(|e| bad(format!("not a readable glTF 2.0 file: {e}")))?;
    for ext in document.extensions_required() {
        if !SUPPORTED_EXTENSIONS.contains(&ext) {
            return Err(bad(format!(
                "requires the extension {ext}, which is not supported"
            )));
        }
    }
    let node_count = document.nodes().count() as u64;
    budget.charge_each(path, "its nodes", node_count, BYTES_PER_NODE)?;
    let folder = path.parent().unwrap_or(Path::new("."));
    let mut buffers = Vec::new();
    for b in document.buffers() {
        let data = match b.source() {
            gltf::buffer::Source::Bin => blob.take().ok_or_else(|| {
                bad(format!(
                    "buffers[{}] is the BIN chunk, which is missing",
                    b.index()
                ))
            })?,
            gltf::buffer::Source::Uri(uri) => {
                budget.charge(path, &format!("buffers[{}]", b.index()), b.length() as u64)?;
                resource(uri, folder, path)?
            }
        };
        if data.len() < b.length() {
            return Err(bad(format!(
                "buffers[{}] holds {} bytes, fewer than the {} it declares",
                b.index(),
                data.len(),
                b.length()
            )));
        }
        buffers.push(data);
    }
    let nodes = nodes::flattened(&document, path)?;
    let lights = nodes.iter().filter(|n| n.light.is_some()).count();
    if lights > budget.limits.max_lights {
        return Err(bad(format!(
            "{lights} point lights, more than the {} a file may bring",
            budget.limits.max_lights
        )));
    }
    let materials = document
        .materials()
        .map(|m| checks::material(&m, path))
        .collect::<Result<Vec<_>>>()?;
    let meshes = meshes::read(&document, &buffers, path, budget)?;
    let images = images::decode_used(&document, &buffers, &materials, path, budget)?;
    let variants = document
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

/// Bytes that parsing `bytes` costs: the document the JSON becomes (measured at under
/// [`JSON_BYTES_PER_BYTE`] times its text) and a `.glb`'s binary chunk, which is copied.
fn parse_cost(bytes: &[u8]) -> u64 {
    let json = match bytes {
        [b'g', b'l', b'T', b'F', _, _, _, _, _, _, _, _, a, b, c, d, ..] => {
            u32::from_le_bytes([*a, *b, *c, *d]) as u64
        }
        _ => bytes.len() as u64,
    };
    let json = json.min(bytes.len() as u64);
    json * JSON_BYTES_PER_BYTE + (bytes.len() as u64 - json)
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
