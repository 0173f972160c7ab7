//! A glTF file's triangle meshes, read after their accessors are checked and their
//! vertices and indices charged to the budget: a 96 MB file of 24 million indices is
//! refused by its counts, before one index is read.

use super::checks::{self, Semantic};
use super::GltfPrimitive;
use crate::content_budget::{ContentBudget, BYTES_PER_INDEX, BYTES_PER_VERTEX};
use crate::obj::generated_normals;
use crate::resources::Mesh;
use crate::{Error, Result};
use glam::{Vec2, Vec3, Vec4};
use std::path::Path;

/// Every mesh's triangle primitives (others are left out with a warning).
pub(super) fn read(
    document: &gltf::Document,
    buffers: &[Vec<u8>],
    path: &Path,
    budget: &mut ContentBudget,
) -> Result<Vec<Vec<GltfPrimitive>>> {
    let lengths: Vec<u64> = buffers.iter().map(|b| b.len() as u64).collect();
    let mut meshes = Vec::new();
    for mesh in document.meshes() {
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
            let what = format!("meshes[{}].primitives[{}]", mesh.index(), p.index());
            let vertices = checked_counts(&p, &what, &lengths, path)?;
            budget.charge_each(
                path,
                &format!("{what}: vertices"),
                vertices,
                BYTES_PER_VERTEX,
            )?;
            let indices = match p.indices() {
                Some(a) => a.count() as u64,
                None => vertices,
            };
            budget.charge_each(path, &format!("{what}: indices"), indices, BYTES_PER_INDEX)?;
            prims.push(primitive(&p, &what, buffers, path)?);
        }
        meshes.push(prims);
    }
    Ok(meshes)
}

/// Checks every accessor of `p`; returns its vertex count. Every attribute must have as
/// many elements as POSITION (the specification's rule), and indices whole triangles.
fn checked_counts(p: &gltf::Primitive, what: &str, lengths: &[u64], path: &Path) -> Result<u64> {
    let bad = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason: format!("{what}: {reason}"),
    };
    let position = p
        .get(&gltf::Semantic::Positions)
        .ok_or_else(|| bad("has no POSITION".into()))?;
    let vertices = checks::accessor(&position, Semantic::Position, lengths, path)?;
    for (s, semantic) in [
        (gltf::Semantic::Normals, Semantic::Normal),
        (gltf::Semantic::TexCoords(0), Semantic::Texcoord),
        (gltf::Semantic::Tangents, Semantic::Tangent),
    ] {
        if let Some(a) = p.get(&s) {
            let n = checks::accessor(&a, semantic, lengths, path)?;
            if n != vertices {
                return Err(bad(format!(
                    "accessors[{}] has {n} elements, POSITION has {vertices}",
                    a.index()
                )));
            }
        }
    }
    let indices = match p.indices() {
        Some(a) => checks::accessor(&a, Semantic::Indices, lengths, path)?,
        None => vertices,
    };
    if !indices.is_multiple_of(3) {
        return Err(bad(format!("{indices} indices is not whole triangles")));
    }
    Ok(vertices)
}

/// Reads a checked primitive.
fn primitive(
    p: &gltf::Primitive,
    what: &str,
    buffers: &[Vec<u8>],
    path: &Path,
) -> Result<GltfPrimitive> {
    let bad = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason: format!("{what}: {reason}"),
    };
    let reader = p.reader(|b| buffers.get(b.index()).map(|d| d.as_slice()));
    let positions: Vec<Vec3> = reader
        .read_positions()
        .map(|it| it.map(Vec3::from).collect())
        .unwrap_or_default();
    let n = positions.len();
    if let Some(i) = positions.iter().position(|v| !v.is_finite()) {
        return Err(bad(format!("position {i} is not finite")));
    }
    let indices: Vec<u32> = match reader.read_indices() {
        Some(r) => r.into_u32().collect(),
        None => (0..n as u32).collect(),
    };
    if let Some(&i) = indices.iter().find(|&&i| i as usize >= n) {
        return Err(bad(format!("index {i} is past the {n} vertices")));
    }
    let normals = match reader.read_normals() {
        Some(it) => it.map(|v| Vec3::from(v).normalize_or(Vec3::Y)).collect(),
        None => generated_normals(&positions, &indices),
    };
    let texcoords = match reader.read_tex_coords(0) {
        // A NaN coordinate would sample no texel in particular: the corner, then.
        Some(t) => t
            .into_f32()
            .map(Vec2::from)
            .map(|c| if c.is_finite() { c } else { Vec2::ZERO })
            .collect(),
        None => vec![Vec2::ZERO; n],
    };
    let mut mesh = Mesh {
        positions,
        normals,
        texcoords,
        tangents: Vec::new(),
        indices,
    };
    mesh.validate()?;
    // A frame for the normal map: the file's, else MikkTSpace's; meshes drawn without a
    // normal map need none.
    mesh.tangents = match reader.read_tangents() {
        Some(t) => {
            let t: Vec<Vec4> = t.map(Vec4::from).collect();
            if let Some(i) = t.iter().position(|v| !v.is_finite()) {
                return Err(bad(format!("tangent {i} is not finite")));
            }
            t
        }
        None if normal_mapped(p) => super::tangents::mikktspace_tangents(&mesh),
        None => Vec::new(),
    };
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
    Ok(GltfPrimitive {
        mesh,
        material: p.material().index(),
        variants,
    })
}

/// Whether any material `p` may be drawn with (its own, or a variant's) has a normal map.
fn normal_mapped(p: &gltf::Primitive) -> bool {
    p.material().normal_texture().is_some()
        || p.mappings()
            .any(|m| m.material().normal_texture().is_some())
}
