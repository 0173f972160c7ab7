//! The scene's models (`[[model]]`): OBJ files loaded into the world as G-buffer
//! geometry under the environment's root, so they are placed relative to the eye like
//! the courtyard, drawn into the main view and every capture, and lit by the deferred
//! lights. One node per model, one child per part of the file.

use super::*;
use crate::scene::ModelSettings;
use framework::{Pipeline, RenderState, ShaderProgram};
use glam::{EulerRot, Quat};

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
    let pipeline = Pipeline::new(program, RenderState::default(), "model");
    let max_vertices = (memory_budget / BYTES_PER_VERTEX) as usize;
    let mut triangles = 0;
    for (i, m) in models.iter().enumerate() {
        let model = framework::obj::load_obj(&m.path, max_vertices)?;
        triangles += model.triangles();
        let node = world.add_group(&format!("model {i}"), parent);
        let r = m.rotation_deg.to_array().map(f32::to_radians);
        world
            .transform_mut(node)
            .set_translation(m.position)
            .set_rotation(Quat::from_euler(EulerRot::ZYX, r[2], r[1], r[0]))
            .set_scale(Vec3::splat(m.scale));
        for part in model.parts {
            let reach = part
                .mesh
                .positions
                .iter()
                .fold(0.0f32, |a, p| a.max(p.length()));
            let va = Rc::new(VertexArray::from_mesh(gl, &part.mesh)?);
            let mut g = Geometry::new(va, "gbuffer", pipeline.clone()).with_bound_radius(reach);
            let albedo = part.diffuse.unwrap_or(m.color);
            g.uniforms
                .set("Albedo", albedo)
                .set("Albedo2", albedo)
                .set("Specular", 0.2f32)
                .set("Emissive", 0.0f32)
                .set("Pattern", 0)
                .set("PatternScale", 1.0f32);
            world.add_geometry(&format!("model {i} {}", part.name), node, g);
        }
    }
    Ok(triangles)
}
