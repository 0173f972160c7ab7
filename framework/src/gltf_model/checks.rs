//! What a glTF file declares, checked before anything is read: every accessor a
//! primitive uses (its type, its stride, its byte range inside its view and buffer, in
//! arithmetic that cannot wrap), and every material and light value against the range
//! the glTF specification gives it — the same rule as the scene file's: out of range is
//! refused, naming the field.

use super::{GltfLight, GltfMaterial};
use crate::{Error, Result};
use glam::{Vec3, Vec4};
use gltf::accessor::{DataType, Dimensions};
use std::path::Path;

/// The largest light intensity accepted (the scene file's `[[light]] intensity` range).
pub const MAX_LIGHT_INTENSITY: f32 = 1e6;
/// The largest light range accepted, scene units (the scene file's `radius` range).
pub const MAX_LIGHT_RANGE: f32 = 1e6;
/// Normal-map scales accepted (the specification sets no range; beyond this a normal
/// map is all slope and no surface).
pub const MAX_NORMAL_SCALE: f32 = 100.0;

/// What a primitive's attribute is read as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Semantic {
    Position,
    Normal,
    Texcoord,
    Tangent,
    Indices,
}

impl Semantic {
    fn name(self) -> &'static str {
        match self {
            Semantic::Position => "POSITION",
            Semantic::Normal => "NORMAL",
            Semantic::Texcoord => "TEXCOORD_0",
            Semantic::Tangent => "TANGENT",
            Semantic::Indices => "indices",
        }
    }

    /// The element types the specification allows for it.
    fn allows(self, data: DataType, dims: Dimensions, normalized: bool) -> bool {
        use DataType::*;
        match self {
            Semantic::Position | Semantic::Normal => (data, dims) == (F32, Dimensions::Vec3),
            Semantic::Tangent => (data, dims) == (F32, Dimensions::Vec4),
            Semantic::Texcoord => {
                dims == Dimensions::Vec2
                    && (data == F32 || (matches!(data, U8 | U16) && normalized))
            }
            Semantic::Indices => {
                dims == Dimensions::Scalar && matches!(data, U8 | U16 | U32) && !normalized
            }
        }
    }
}

/// Checks the accessor `a`, read as `semantic`, against its view and `buffer_lengths`;
/// returns its element count. An accessor whose range does not fit, whose stride is
/// not one the specification allows (at least the element size, a multiple of 4,
/// 4 ..= 252, and none for indices) or whose type is not its semantic's is refused.
pub(super) fn accessor(
    a: &gltf::Accessor,
    semantic: Semantic,
    buffer_lengths: &[u64],
    path: &Path,
) -> Result<u64> {
    let what = format!("accessors[{}] ({})", a.index(), semantic.name());
    let bad = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason: format!("{what}: {reason}"),
    };
    if a.sparse().is_some() {
        return Err(bad("is sparse: not supported".into()));
    }
    if !semantic.allows(a.data_type(), a.dimensions(), a.normalized()) {
        return Err(bad(format!(
            "{:?} of {:?}{} is not a type {} may have",
            a.dimensions(),
            a.data_type(),
            if a.normalized() { " (normalized)" } else { "" },
            semantic.name()
        )));
    }
    let count = a.count() as u64;
    if count == 0 {
        return Err(bad("has count 0".into()));
    }
    let view = a.view().ok_or_else(|| bad("has no buffer view".into()))?;
    let element = a.size() as u128;
    let stride = match view.stride() {
        Some(s) if semantic == Semantic::Indices => {
            return Err(bad(format!(
                "bufferViews[{}].byteStride = {s}: index data must be tightly packed",
                view.index()
            )))
        }
        Some(s) if (s as u128) < element || s % 4 != 0 || !(4..=252).contains(&s) => {
            return Err(bad(format!(
                "bufferViews[{}].byteStride = {s}: must be a multiple of 4 in 4 ..= 252 and at \
                 least the element's {element} bytes",
                view.index()
            )))
        }
        Some(s) => s as u128,
        None => element,
    };
    let component = a.data_type().size() as u128;
    if !(a.offset() as u128).is_multiple_of(component) {
        return Err(bad(format!(
            "byteOffset {} is not a multiple of its component size {component}",
            a.offset()
        )));
    }
    let buffer = view.buffer().index();
    let buffer_length = buffer_lengths.get(buffer).copied().unwrap_or(0) as u128;
    let view_end = view.offset() as u128 + view.length() as u128;
    if view_end > buffer_length {
        return Err(bad(format!(
            "bufferViews[{}] ends at byte {view_end}, past buffers[{buffer}]'s {buffer_length}",
            view.index()
        )));
    }
    let end = a.offset() as u128 + stride * (count as u128 - 1) + element;
    if end > view.length() as u128 {
        return Err(bad(format!(
            "{count} elements from byte {} reach byte {end}, past bufferViews[{}]'s {} bytes",
            a.offset(),
            view.index(),
            view.length()
        )));
    }
    Ok(count)
}

/// The material's values, each in its specification range or refused by its JSON path.
pub(super) fn material(m: &gltf::Material, path: &Path) -> Result<GltfMaterial> {
    let index = m.index().map_or("default".into(), |i| i.to_string());
    let field = |f: &str| format!("materials[{index}].{f}");
    let pbr = m.pbr_metallic_roughness();
    let base_color = Vec4::from(pbr.base_color_factor());
    unit_range(
        path,
        &field("pbrMetallicRoughness.baseColorFactor"),
        &base_color.to_array(),
    )?;
    let metallic = pbr.metallic_factor();
    unit_range(
        path,
        &field("pbrMetallicRoughness.metallicFactor"),
        &[metallic],
    )?;
    let roughness = pbr.roughness_factor();
    unit_range(
        path,
        &field("pbrMetallicRoughness.roughnessFactor"),
        &[roughness],
    )?;
    let emissive = Vec3::from(m.emissive_factor());
    unit_range(path, &field("emissiveFactor"), &emissive.to_array())?;
    let occlusion_strength = m.occlusion_texture().map_or(1.0, |t| t.strength());
    unit_range(
        path,
        &field("occlusionTexture.strength"),
        &[occlusion_strength],
    )?;
    let normal_scale = m.normal_texture().map_or(1.0, |t| t.scale());
    if !(-MAX_NORMAL_SCALE..=MAX_NORMAL_SCALE).contains(&normal_scale) {
        return Err(out_of_range(
            path,
            &field("normalTexture.scale"),
            normal_scale,
            &format!("-{MAX_NORMAL_SCALE} ..= {MAX_NORMAL_SCALE}"),
        ));
    }
    // Every texture reads TEXCOORD_0 (the only set the meshes keep).
    let image = |t: Option<gltf::texture::Info>, name: &str| {
        t.map(|t| {
            warn_other_set(path, &field(name), t.tex_coord());
            t.texture().source().index()
        })
    };
    Ok(GltfMaterial {
        base_color,
        base_color_image: image(
            pbr.base_color_texture(),
            "pbrMetallicRoughness.baseColorTexture",
        ),
        metallic,
        roughness,
        metallic_roughness_image: image(
            pbr.metallic_roughness_texture(),
            "pbrMetallicRoughness.metallicRoughnessTexture",
        ),
        occlusion_image: m.occlusion_texture().map(|t| {
            warn_other_set(path, &field("occlusionTexture"), t.tex_coord());
            t.texture().source().index()
        }),
        occlusion_strength,
        emissive,
        emissive_image: image(m.emissive_texture(), "emissiveTexture"),
        normal_image: m.normal_texture().map(|t| {
            warn_other_set(path, &field("normalTexture"), t.tex_coord());
            t.texture().source().index()
        }),
        normal_scale,
    })
}

/// A texture that names a coordinate set other than 0 is drawn with set 0: said once.
fn warn_other_set(path: &Path, field: &str, set: u32) {
    if set != 0 {
        log::warn!(
            "{}: {field}.texCoord = {set}: only TEXCOORD_0 is read; the texture uses it",
            path.display()
        );
    }
}

/// A `KHR_lights_punctual` light's values (`node` names it), checked: colour in
/// 0 ..= 1, intensity in 0 ..= [`MAX_LIGHT_INTENSITY`], range in (0, [`MAX_LIGHT_RANGE`]].
pub(super) fn light(l: &gltf::khr_lights_punctual::Light, path: &Path) -> Result<GltfLight> {
    let field = |f: &str| format!("KHR_lights_punctual.lights[{}].{f}", l.index());
    let color = Vec3::from(l.color());
    unit_range(path, &field("color"), &color.to_array())?;
    let intensity = l.intensity();
    if !(0.0..=MAX_LIGHT_INTENSITY).contains(&intensity) {
        return Err(out_of_range(
            path,
            &field("intensity"),
            intensity,
            &format!("0 ..= {MAX_LIGHT_INTENSITY:e}"),
        ));
    }
    let range = l.range();
    if let Some(r) = range.filter(|r| *r <= 0.0 || !(..=MAX_LIGHT_RANGE).contains(r)) {
        return Err(out_of_range(
            path,
            &field("range"),
            r,
            &format!("(0, {MAX_LIGHT_RANGE:e}]"),
        ));
    }
    Ok(GltfLight {
        color,
        intensity,
        range,
    })
}

/// Refuses `values` unless every one is in 0 ..= 1 (NaN is not).
fn unit_range(path: &Path, field: &str, values: &[f32]) -> Result<()> {
    match values.iter().find(|v| !(0.0..=1.0).contains(*v)) {
        Some(&v) => Err(out_of_range(path, field, v, "0 ..= 1")),
        None => Ok(()),
    }
}

fn out_of_range(path: &Path, field: &str, value: f32, range: &str) -> Error {
    // 1e38, not thirty-nine digits.
    let value = if value != 0.0 && !(1e-4..1e6).contains(&value.abs()) {
        format!("{value:e}")
    } else {
        value.to_string()
    };
    Error::Input {
        path: path.to_path_buf(),
        reason: format!("{field}: {value} is out of range {range}"),
    }
}
