//! The scene's models (`[[model]]`): OBJ and glTF 2.0 files loaded into the world as
//! G-buffer geometry under the environment's root, so they are placed relative to the
//! eye like the courtyard, drawn into the main view and every capture, and lit by the
//! deferred lights. One node per model; below it one child per OBJ part, or the glTF
//! file's own node tree. Textures are cached by file and image, as RenderChimp's
//! `createTexture(file)` did: a file placed twice shares them.
//!
//! glTF materials in a G-buffer of albedo and one specular weight (documented in the
//! README): albedo = base colour factor × base colour texture × (1 − 0.5 · metallic)
//! (metal has little diffuse), specular weight = (1 − roughness)² · (0.25 + 0.75 ·
//! metallic), emissive = the emissive factor's luminance over the albedo's.

use super::*;
use crate::scene::ModelSettings;
use framework::gltf_model::GltfModel;
use framework::{Pipeline, RenderState, ShaderProgram};
use glam::{EulerRot, Quat};
use std::borrow::Cow;
use std::collections::HashMap;
use std::path::PathBuf;

/// Bytes a model vertex may cost on the GPU and while loading (position, normal and
/// texcoord, its share of the indices, and the loader's copies): the vertex budget is the
/// memory budget over this.
const BYTES_PER_VERTEX: u64 = 128;

/// Loads `models` under `parent`. Returns the triangles added.
pub(super) fn add_models(
    gl: &framework::Gl,
    world: &mut World,
    parent: NodeId,
    shader_dir: &SourceDir,
    models: &[ModelSettings],
    memory_budget: u64,
) -> Result<usize, Error> {
    if models.is_empty() {
        return Ok(0);
    }
    let program = Rc::new(ShaderProgram::load(gl, shader_dir, "gbuffer", "")?);
    let white = image::RgbaImage::from_pixel(1, 1, image::Rgba([255; 4]));
    program.set_uniform(
        "BaseColorMap",
        Rc::new(Texture::from_image(gl, &white, true)?),
    );
    program.set_uniform("UseBaseColorMap", 0);
    program.set_uniform("TexcoordsFromTop", 0);
    // The normal map's sampler needs a texture of its own unit too: a flat one.
    let flat = image::RgbaImage::from_pixel(1, 1, image::Rgba([128, 128, 255, 255]));
    program.set_uniform("NormalMap", Rc::new(Texture::from_image(gl, &flat, false)?));
    program.set_uniform("UseNormalMap", 0);
    program.set_uniform("NormalScale", 1.0f32);
    let pipeline = Pipeline::new(program, RenderState::default(), "model");
    let max_vertices = (memory_budget / BYTES_PER_VERTEX) as usize;
    let mut triangles = 0;
    let mut textures = TextureCache::default();
    for (i, m) in models.iter().enumerate() {
        let node = world.add_group(&format!("model {i}"), parent);
        let r = m.rotation_deg.to_array().map(f32::to_radians);
        world
            .transform_mut(node)
            .set_translation(m.position)
            .set_rotation(Quat::from_euler(EulerRot::ZYX, r[2], r[1], r[0]))
            .set_scale(Vec3::splat(m.scale));
        let is_gltf = m
            .path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"));
        if is_gltf {
            let model = framework::gltf_model::load_gltf(&m.path, max_vertices)?;
            let variant = match &m.variant {
                None => None,
                Some(name) => Some(model.variant(name).ok_or_else(|| {
                    Error::Input(format!(
                        "{}: no material variant '{name}' (it has: {})",
                        m.path.display(),
                        model.variants.join(", ")
                    ))
                })?),
            };
            triangles += model.triangles();
            let mut cache = |image: usize, srgb: bool| {
                textures.get(gl, (m.path.clone(), image, srgb), || {
                    let decoded = model.images[image].as_ref().expect("decoded when used");
                    Ok(Cow::Borrowed(decoded))
                })
            };
            add_gltf_nodes(
                gl, world, node, &model, variant, &pipeline, &mut cache, m.color,
            )?;
            continue;
        }
        let model = framework::obj::load_obj(&m.path, max_vertices)?;
        triangles += model.triangles();
        for part in model.parts {
            let albedo = part.diffuse.unwrap_or(m.color);
            let mut g = model_geometry(gl, &part.mesh, &pipeline, albedo, 0.2, 0.0)?;
            if let Some(file) = &part.diffuse_texture {
                let texture = textures.get(gl, (file.clone(), 0, true), || {
                    Ok(Cow::Owned(framework::image_io::load_texture_image(file)?))
                })?;
                g.uniforms
                    .set("BaseColorMap", texture)
                    .set("UseBaseColorMap", 1);
            }
            world.add_geometry(&format!("model {i} {}", part.name), node, g);
        }
    }
    Ok(triangles)
}

/// The glTF file's node tree under `root`, drawing each primitive with its material
/// (or, with `variant`, the variant's).
#[allow(clippy::too_many_arguments)]
fn add_gltf_nodes(
    gl: &framework::Gl,
    world: &mut World,
    root: NodeId,
    model: &GltfModel,
    variant: Option<usize>,
    pipeline: &Rc<Pipeline>,
    texture: &mut dyn FnMut(usize, bool) -> Result<Rc<Texture>, Error>,
    fallback: Vec3,
) -> Result<(), Error> {
    let mut ids: Vec<NodeId> = Vec::with_capacity(model.nodes.len());
    for n in &model.nodes {
        let parent = n.parent.map_or(root, |p| ids[p]);
        let id = world.add_group(&n.name, parent);
        world
            .transform_mut(id)
            .set_translation(n.translation)
            .set_rotation(n.rotation)
            .set_scale(n.scale);
        ids.push(id);
        if let Some(l) = n.light {
            let light = Light {
                color: l.color,
                intensity: l.intensity,
                radius: l.range.unwrap_or(20.0),
            };
            world.add_light(&format!("{} light", n.name), id, light);
        }
        for (k, p) in n
            .mesh
            .iter()
            .flat_map(|&m| model.meshes[m].iter())
            .enumerate()
        {
            let material = variant
                .and_then(|v| p.variants.iter().find(|(pv, _)| *pv == v).map(|(_, m)| *m))
                .or(p.material)
                .and_then(|m| model.materials.get(m));
            let (albedo, specular, emissive) = match material {
                Some(m) => {
                    let base = m.base_color.truncate() * (1.0 - 0.5 * m.metallic);
                    let luminance = |c: Vec3| c.dot(Vec3::new(0.2126, 0.7152, 0.0722));
                    let emissive = luminance(m.emissive) / luminance(base).max(1e-3);
                    let specular = (1.0 - m.roughness).powi(2) * (0.25 + 0.75 * m.metallic);
                    (base, specular, emissive)
                }
                None => (fallback, 0.2, 0.0),
            };
            let mut g = model_geometry(gl, &p.mesh, pipeline, albedo, specular, emissive)?;
            g.uniforms.set("TexcoordsFromTop", 1);
            if let Some(image) = material.and_then(|m| m.base_color_image) {
                g.uniforms
                    .set("BaseColorMap", texture(image, true)?)
                    .set("UseBaseColorMap", 1);
            }
            if let Some(m) = material.filter(|m| m.normal_image.is_some()) {
                let image = m.normal_image.expect("filtered");
                g.uniforms
                    .set("NormalMap", texture(image, false)?)
                    .set("UseNormalMap", 1)
                    .set("NormalScale", m.normal_scale);
            }
            world.add_geometry(&format!("{} primitive {k}", n.name), id, g);
        }
    }
    Ok(())
}

/// A model's mesh as G-buffer geometry with a plain material (the uniforms every model
/// geometry sets; textures are added by the caller).
fn model_geometry(
    gl: &framework::Gl,
    mesh: &framework::resources::Mesh,
    pipeline: &Rc<Pipeline>,
    albedo: Vec3,
    specular: f32,
    emissive: f32,
) -> Result<Geometry, Error> {
    let reach = mesh.positions.iter().fold(0.0f32, |a, v| a.max(v.length()));
    let va = Rc::new(VertexArray::from_mesh(gl, mesh)?);
    let mut g = Geometry::new(va, "gbuffer", pipeline.clone()).with_bound_radius(reach);
    g.uniforms
        .set("Albedo", albedo)
        .set("Albedo2", albedo)
        .set("Specular", specular.clamp(0.0, 1.0))
        .set("Emissive", emissive.clamp(0.0, 100.0))
        .set("Pattern", 0)
        .set("PatternScale", 1.0f32);
    Ok(g)
}

/// Textures uploaded once per (file, image index, sRGB or linear): colour textures
/// are sRGB, normal maps linear; an OBJ's texture is image 0 of its own file.
#[derive(Default)]
struct TextureCache(HashMap<(PathBuf, usize, bool), Rc<Texture>>);

impl TextureCache {
    /// The texture for `key`, uploading `pixels()` the first time.
    fn get<'a>(
        &mut self,
        gl: &framework::Gl,
        key: (PathBuf, usize, bool),
        pixels: impl FnOnce() -> Result<Cow<'a, image::RgbaImage>, Error>,
    ) -> Result<Rc<Texture>, Error> {
        if let Some(t) = self.0.get(&key) {
            return Ok(t.clone());
        }
        let t = Rc::new(Texture::from_image(gl, &*pixels()?, key.2)?);
        self.0.insert(key, t.clone());
        Ok(t)
    }
}
