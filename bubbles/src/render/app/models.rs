//! The scene's models (`[[model]]`): OBJ and glTF 2.0 files loaded into the world as
//! G-buffer geometry under the environment's root, so they are placed relative to the
//! eye like the courtyard, drawn into the main view and every capture, and lit by the
//! deferred lights. One node per model; below it one child per OBJ part, or the glTF
//! file's own node tree.
//!
//! Each file is read, checked and uploaded once, however many `[[model]]` entries name
//! it and however many of its nodes draw one mesh: every instance draws the same
//! vertex arrays and textures (RenderChimp's `createTexture(file)` cached by file too).
//! Everything a load makes is charged to the content budget before it is made: the
//! loaders charge what a file holds, this module what each placed instance adds.
//!
//! Every model is a metallic-roughness surface (the G-buffer program built with
//! `PBR_MATERIAL`, lit by the environment: `framework::render::image_lighting`): a glTF
//! material with its factors and textures as the file gives them; an OBJ part a
//! dielectric (metalness 0) of its `Kd` and `map_Kd` at roughness [`OBJ_ROUGHNESS`].

use super::*;
use crate::cli::scene::ModelSettings;
use framework::content_budget::{ContentBudget, BYTES_PER_DRAW, BYTES_PER_NODE, MAX_FILE_LIGHTS};
use framework::gltf_model::GltfModel;
use framework::obj::ObjModel;
use framework::resources::Mesh;
use framework::{Pipeline, RenderState};
use glam::{EulerRot, Quat};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The roughness of an OBJ part (the loader reads no `Ns`): a satin dielectric.
pub const OBJ_ROUGHNESS: f32 = 0.6;
/// A glTF primitive without a material is drawn in the `[[model]]`'s colour, as a
/// dielectric of this roughness (glTF's own default material is a rough white metal,
/// which in most panoramas reads as grey).
const FALLBACK_ROUGHNESS: f32 = 0.5;

/// What the models added to the world.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct ModelsAdded {
    /// Triangles drawn, all instances.
    pub triangles: usize,
    /// Point lights, all instances.
    pub lights: usize,
}

/// A mesh uploaded once, and the farthest of its vertices from its origin (its
/// bounding sphere's radius).
#[derive(Clone)]
struct SharedMesh {
    vertex_array: Rc<VertexArray>,
    reach: f32,
}

impl SharedMesh {
    fn upload(gl: &framework::Gl, mesh: &Mesh) -> Result<Self, Error> {
        let reach = mesh.positions.iter().fold(0.0f32, |a, v| a.max(v.length()));
        Ok(SharedMesh {
            vertex_array: Rc::new(VertexArray::from_mesh(gl, mesh)?),
            reach,
        })
    }
}

/// A model file as loaded and uploaded, shared by every `[[model]]` that names it.
enum LoadedFile {
    Gltf {
        model: GltfModel,
        /// Per mesh, per primitive.
        meshes: Vec<Vec<SharedMesh>>,
        /// Per image: the uploaded texture, as sRGB colour and as linear data.
        textures: HashMap<(usize, bool), Rc<Texture>>,
    },
    Obj {
        model: ObjModel,
        /// Per part: its mesh and its `map_Kd` texture.
        parts: Vec<(SharedMesh, Option<Rc<Texture>>)>,
    },
}

/// Loads `models` under `parent`, each file once, charging `budget`.
pub(super) fn add_models(
    gl: &framework::Gl,
    world: &mut World,
    parent: NodeId,
    shader_dir: &SourceDir,
    models: &[ModelSettings],
    budget: &mut ContentBudget,
    scene_lights: usize,
) -> Result<ModelsAdded, Error> {
    let mut added = ModelsAdded::default();
    if models.is_empty() {
        return Ok(added);
    }
    let pipeline = model_pipeline(gl, shader_dir)?;
    let mut files: HashMap<PathBuf, LoadedFile> = HashMap::new();
    // OBJ textures by file: two models may share one image.
    let mut obj_textures: HashMap<PathBuf, Rc<Texture>> = HashMap::new();
    for (i, m) in models.iter().enumerate() {
        // One key per file however it is spelt (`a/../b.obj`, a link).
        let key = std::fs::canonicalize(&m.path).unwrap_or_else(|_| m.path.clone());
        if !files.contains_key(&key) {
            let loaded = load_file(gl, &m.path, budget, &mut obj_textures)?;
            files.insert(key.clone(), loaded);
        }
        let node = world.add_group(&format!("model {i}"), parent);
        let r = m.rotation_deg.to_array().map(f32::to_radians);
        world
            .transform_mut(node)
            .set_translation(m.position)
            .set_rotation(Quat::from_euler(EulerRot::ZYX, r[2], r[1], r[0]))
            .set_scale(Vec3::splat(m.scale));
        let (triangles, lights) = match &files[&key] {
            LoadedFile::Gltf {
                model,
                meshes,
                textures,
            } => {
                let variant = gltf_variant(model, m)?;
                charge_instance(budget, m, model.nodes.len(), model.drawn_primitives())?;
                let parts = GltfParts {
                    model,
                    meshes,
                    textures,
                };
                add_gltf_nodes(world, node, &parts, variant, &pipeline, m.color);
                let lights = model.nodes.iter().filter(|n| n.light.is_some()).count();
                (model.triangles(), lights)
            }
            LoadedFile::Obj { model, parts } => {
                charge_instance(budget, m, 0, parts.len())?;
                for (part, (mesh, texture)) in model.parts.iter().zip(parts) {
                    let albedo = part.diffuse.unwrap_or(m.color);
                    let surface = Surface::dielectric(albedo, OBJ_ROUGHNESS);
                    let mut g = model_geometry(mesh, &pipeline, &surface);
                    if let Some(t) = texture {
                        g.uniforms
                            .set("BaseColorMap", t.clone())
                            .set("UseBaseColorMap", 1);
                    }
                    world.add_geometry(&format!("model {i} {}", part.name), node, g);
                }
                (model.triangles(), 0)
            }
        };
        added.triangles += triangles;
        added.lights += lights;
        if scene_lights + added.lights > MAX_FILE_LIGHTS {
            return Err(Error::Input(format!(
                "{}: its point lights bring the scene's to {}, more than the {MAX_FILE_LIGHTS} \
                 the scene file and its models may bring",
                m.path.display(),
                scene_lights + added.lights
            )));
        }
    }
    Ok(added)
}

/// The G-buffer pipeline every model draws with: metallic-roughness surfaces.
fn model_pipeline(gl: &framework::Gl, shader_dir: &SourceDir) -> Result<Rc<Pipeline>, Error> {
    let program = framework::render::image_lighting::metallic_roughness_program(gl, shader_dir)?;
    // Its pixels marked as their kind, for the composite to shade them apart.
    let state = RenderState::default().with_stencil(framework::render::Stencil::Mark(
        framework::render::METALLIC_ROUGHNESS_MARK,
    ));
    Ok(Pipeline::new(Rc::new(program), state, "model"))
}

/// Charges one placed instance: its scene-graph nodes (the model's own node, `groups`
/// more and one per draw) and its `draws`.
fn charge_instance(
    budget: &mut ContentBudget,
    m: &ModelSettings,
    groups: usize,
    draws: usize,
) -> Result<(), Error> {
    let nodes = (1 + groups + draws) as u64 * BYTES_PER_NODE;
    let draws = draws as u64 * BYTES_PER_DRAW;
    Ok(budget.charge(&m.path, "a placed copy's nodes and draws", nodes + draws)?)
}

/// Reads, checks and uploads one model file.
fn load_file(
    gl: &framework::Gl,
    path: &Path,
    budget: &mut ContentBudget,
    obj_textures: &mut HashMap<PathBuf, Rc<Texture>>,
) -> Result<LoadedFile, Error> {
    let is_gltf = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"));
    if is_gltf {
        let model = framework::gltf_model::load_gltf(path, budget)?;
        let meshes = model
            .meshes
            .iter()
            .map(|prims| {
                prims
                    .iter()
                    .map(|p| SharedMesh::upload(gl, &p.mesh))
                    .collect()
            })
            .collect::<Result<Vec<Vec<_>>, Error>>()?;
        let mut textures = HashMap::new();
        for m in &model.materials {
            let maps = [
                (m.base_color_image, true),
                (m.emissive_image, true),
                (m.normal_image, false),
                (m.metallic_roughness_image, false),
                (m.occlusion_image, false),
            ];
            for (image, srgb) in maps.into_iter().filter_map(|(i, s)| Some((i?, s))) {
                if let std::collections::hash_map::Entry::Vacant(slot) =
                    textures.entry((image, srgb))
                {
                    let pixels = model.images[image].as_ref().expect("decoded when used");
                    slot.insert(Rc::new(Texture::from_image(gl, pixels, srgb)?));
                }
            }
        }
        return Ok(LoadedFile::Gltf {
            model,
            meshes,
            textures,
        });
    }
    let model = framework::obj::load_obj(path, budget)?;
    let mut parts = Vec::new();
    for part in &model.parts {
        let mesh = SharedMesh::upload(gl, &part.mesh)?;
        let texture = match &part.diffuse_texture {
            None => None,
            Some(file) => Some(match obj_textures.get(file) {
                Some(t) => t.clone(),
                None => {
                    let image = framework::image_io::load_texture_image(file, budget)
                        .map_err(|e| texture_error(path, part, e))?;
                    let t = Rc::new(Texture::from_image(gl, &image, true)?);
                    obj_textures.insert(file.clone(), t.clone());
                    t
                }
            }),
        };
        parts.push((mesh, texture));
    }
    Ok(LoadedFile::Obj { model, parts })
}

/// A `map_Kd` that cannot be used, named with the OBJ and the `.mtl` that refer to it.
fn texture_error(obj: &Path, part: &framework::obj::ObjPart, e: framework::Error) -> Error {
    let (material, mtl) = part.material.clone().unwrap_or_default();
    Error::Input(format!(
        "{}: material '{material}' of {}: map_Kd: {e}",
        obj.display(),
        mtl.display()
    ))
}

/// The variant a `[[model]]` asks for, by index.
fn gltf_variant(model: &GltfModel, m: &ModelSettings) -> Result<Option<usize>, Error> {
    let Some(name) = &m.variant else {
        return Ok(None);
    };
    let found = model.variant(name).ok_or_else(|| {
        Error::Input(format!(
            "{}: no material variant '{name}' (it has: {})",
            m.path.display(),
            model.variants.join(", ")
        ))
    })?;
    Ok(Some(found))
}

/// A glTF file's shared parts.
struct GltfParts<'a> {
    model: &'a GltfModel,
    meshes: &'a [Vec<SharedMesh>],
    textures: &'a HashMap<(usize, bool), Rc<Texture>>,
}

/// The glTF file's node tree under `root`, drawing each primitive with its material
/// (or, with `variant`, the variant's).
fn add_gltf_nodes(
    world: &mut World,
    root: NodeId,
    parts: &GltfParts,
    variant: Option<usize>,
    pipeline: &Rc<Pipeline>,
    fallback: Vec3,
) {
    let model = parts.model;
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
        let Some(mesh) = n.mesh else { continue };
        for (k, p) in model.meshes[mesh].iter().enumerate() {
            let material = variant
                .and_then(|v| p.variants.iter().find(|(pv, _)| *pv == v).map(|(_, m)| *m))
                .or(p.material)
                .and_then(|m| model.materials.get(m));
            let surface = match material {
                Some(m) => Surface {
                    base: m.base_color.truncate(),
                    metallic: m.metallic,
                    roughness: m.roughness,
                    occlusion_strength: m.occlusion_strength,
                    emission: m.emissive,
                },
                None => Surface::dielectric(fallback, FALLBACK_ROUGHNESS),
            };
            let mut g = model_geometry(&parts.meshes[mesh][k], pipeline, &surface);
            g.uniforms.set("TexcoordsFromTop", 1);
            if let Some(m) = material {
                let maps = [
                    ("BaseColorMap", m.base_color_image, true),
                    ("EmissiveMap", m.emissive_image, true),
                    ("MetallicRoughnessMap", m.metallic_roughness_image, false),
                    ("OcclusionMap", m.occlusion_image, false),
                ];
                for (name, image, srgb) in maps {
                    if let Some(image) = image {
                        g.uniforms.set(name, parts.textures[&(image, srgb)].clone());
                    }
                }
                if m.base_color_image.is_some() {
                    g.uniforms.set("UseBaseColorMap", 1);
                }
                if let Some(image) = m.normal_image {
                    g.uniforms
                        .set("NormalMap", parts.textures[&(image, false)].clone())
                        .set("UseNormalMap", 1)
                        .set("NormalScale", m.normal_scale);
                }
            }
            world.add_geometry(&format!("{} primitive {k}", n.name), id, g);
        }
    }
}

/// A metallic-roughness surface's factors (its textures multiply them).
struct Surface {
    base: Vec3,
    metallic: f32,
    roughness: f32,
    occlusion_strength: f32,
    emission: Vec3,
}

impl Surface {
    fn dielectric(base: Vec3, roughness: f32) -> Self {
        Surface {
            base,
            metallic: 0.0,
            roughness,
            occlusion_strength: 0.0,
            emission: Vec3::ZERO,
        }
    }
}

/// A model's mesh as G-buffer geometry with `surface`'s factors (textures are added
/// by the caller).
fn model_geometry(mesh: &SharedMesh, pipeline: &Rc<Pipeline>, surface: &Surface) -> Geometry {
    let mut g = Geometry::new(mesh.vertex_array.clone(), "gbuffer", pipeline.clone())
        .with_bound_radius(mesh.reach);
    g.uniforms
        .set("Albedo", surface.base)
        .set("Albedo2", surface.base)
        .set("Metallic", surface.metallic)
        .set("Roughness", surface.roughness)
        .set("OcclusionStrength", surface.occlusion_strength)
        .set("EmissiveColor", surface.emission)
        .set("Pattern", 0)
        .set("PatternScale", 1.0f32);
    g
}
