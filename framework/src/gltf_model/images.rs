//! The images a glTF file's materials use, each decoded once, after its header is
//! checked against the driver's texture size and its texels charged to the budget.

use super::{resource, GltfMaterial};
use crate::content_budget::ContentBudget;
use crate::{Error, Result};
use std::path::Path;

/// Decodes each image a material uses; the others stay `None`.
pub(super) fn decode_used(
    document: &gltf::Document,
    buffers: &[Vec<u8>],
    materials: &[GltfMaterial],
    path: &Path,
    budget: &mut ContentBudget,
) -> Result<Vec<Option<image::RgbaImage>>> {
    let folder = path.parent().unwrap_or(Path::new("."));
    let mut images: Vec<Option<image::RgbaImage>> = vec![None; document.images().count()];
    let used = materials
        .iter()
        .flat_map(|m| {
            [
                m.base_color_image,
                m.normal_image,
                m.metallic_roughness_image,
                m.occlusion_image,
                m.emissive_image,
            ]
        })
        .flatten();
    for i in used {
        if images[i].is_some() {
            continue;
        }
        let img = document.images().nth(i).expect("a validated index");
        let (bytes, name) = match img.source() {
            gltf::image::Source::Uri { uri, .. } => {
                (resource(uri, folder, path)?, format!("images[{i}] ({uri})"))
            }
            gltf::image::Source::View { view, .. } => {
                let data = &buffers[view.buffer().index()];
                let start = view.offset();
                let slice = start
                    .checked_add(view.length())
                    .and_then(|end| data.get(start..end))
                    .ok_or_else(|| Error::Input {
                        path: path.to_path_buf(),
                        reason: format!("images[{i}]'s buffer view is past its buffer"),
                    })?;
                (slice.to_vec(), format!("images[{i}]"))
            }
        };
        // Messages name the file, then the image in it.
        let named = std::path::PathBuf::from(format!("{}: {name}", path.display()));
        let decoded = crate::image_io::decode_texture(bytes, &named, budget)?;
        images[i] = Some(decoded);
    }
    Ok(images)
}
