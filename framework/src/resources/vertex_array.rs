//! Vertex arrays: interleaved vertex data with attributes bound by name, an index
//! buffer and a primitive type.

use crate::{Error, Gl, Result};
use glam::{Vec2, Vec3, Vec4};
use glow::HasContext;

/// Attribute names and their fixed locations (RenderChimp's names): every program binds
/// `Vertex` to 0, `Normal` to 1, `Texcoord` to 2 and `Tangent` to 3 before linking, so
/// any mesh works with any program. A mesh without tangents leaves location 3 off, and
/// a program reads GL's default for it, (0, 0, 0, 1).
pub const ATTRIBUTES: [&str; 4] = ["Vertex", "Normal", "Texcoord", "Tangent"];

/// How indices are assembled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Primitive {
    /// Triangle list.
    Triangles,
    /// Line list.
    Lines,
    /// Points.
    Points,
}

/// Mesh data on the CPU: positions, normals, texture coordinates, tangents (optional)
/// and indices.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// `Vertex`.
    pub positions: Vec<Vec3>,
    /// `Normal` (unit length).
    pub normals: Vec<Vec3>,
    /// `Texcoord`.
    pub texcoords: Vec<Vec2>,
    /// `Tangent`: xyz along +u of the texture, w the bitangent's sign (glTF's
    /// convention); empty when the mesh has none.
    pub tangents: Vec<Vec4>,
    /// Triangle-list indices.
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Checks that the attribute arrays agree and indices are in range.
    pub fn validate(&self) -> Result<()> {
        let n = self.positions.len();
        let bad = |reason: String| Error::Invalid {
            what: "mesh".into(),
            reason,
        };
        let tangents_ok = self.tangents.is_empty() || self.tangents.len() == n;
        if self.normals.len() != n || self.texcoords.len() != n || !tangents_ok {
            return Err(bad(format!(
                "{n} positions, {} normals, {} texcoords, {} tangents",
                self.normals.len(),
                self.texcoords.len(),
                self.tangents.len()
            )));
        }
        if let Some(&i) = self.indices.iter().find(|&&i| i as usize >= n) {
            return Err(bad(format!("index {i} out of range for {n} vertices")));
        }
        if !self.indices.len().is_multiple_of(3) {
            return Err(bad(format!(
                "{} indices is not a triangle list",
                self.indices.len()
            )));
        }
        Ok(())
    }
}

/// A VAO with its vertex and index buffers. Freed on drop.
pub struct VertexArray {
    gl: Gl,
    vao: glow::VertexArray,
    vbo: glow::Buffer,
    ibo: glow::Buffer,
    count: i32,
    /// Vertices in the vertex buffer.
    vertices: i32,
    primitive: Primitive,
}

impl VertexArray {
    /// Uploads a triangle mesh as interleaved `Vertex, Normal, Texcoord` (8 floats),
    /// and `Tangent` (4 more) when it has them.
    pub fn from_mesh(gl: &Gl, mesh: &Mesh) -> Result<Self> {
        mesh.validate()?;
        let tangents = !mesh.tangents.is_empty();
        let mut data = Vec::with_capacity(mesh.positions.len() * if tangents { 12 } else { 8 });
        for i in 0..mesh.positions.len() {
            data.extend_from_slice(&mesh.positions[i].to_array());
            data.extend_from_slice(&mesh.normals[i].to_array());
            data.extend_from_slice(&mesh.texcoords[i].to_array());
            if tangents {
                data.extend_from_slice(&mesh.tangents[i].to_array());
            }
        }
        let layout: &[i32] = if tangents { &[3, 3, 2, 4] } else { &[3, 3, 2] };
        Self::new(gl, layout, &data, &mesh.indices, Primitive::Triangles)
    }

    /// Uploads interleaved data. `components[i]` floats belong to attribute location `i`
    /// (see [`ATTRIBUTES`]).
    pub fn new(
        gl: &Gl,
        components: &[i32],
        data: &[f32],
        indices: &[u32],
        primitive: Primitive,
    ) -> Result<Self> {
        let floats_per_vertex: i32 = components.iter().sum();
        let stride = floats_per_vertex * 4;
        if components.len() > ATTRIBUTES.len() || stride == 0 {
            return Err(Error::Invalid {
                what: "vertex array".into(),
                reason: format!("layout {components:?}"),
            });
        }
        unsafe {
            let vao = gl.create_vertex_array().map_err(Error::Gl)?;
            let vbo = gl.create_buffer().map_err(Error::Gl)?;
            let ibo = gl.create_buffer().map_err(Error::Gl)?;
            gl.bind_vertex_array(Some(vao));
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(vbo));
            gl.buffer_data_u8_slice(glow::ARRAY_BUFFER, as_bytes(data), glow::STATIC_DRAW);
            gl.bind_buffer(glow::ELEMENT_ARRAY_BUFFER, Some(ibo));
            gl.buffer_data_u8_slice(
                glow::ELEMENT_ARRAY_BUFFER,
                as_bytes(indices),
                glow::STATIC_DRAW,
            );
            let mut offset = 0;
            for (location, &n) in components.iter().enumerate() {
                gl.enable_vertex_attrib_array(location as u32);
                gl.vertex_attrib_pointer_f32(
                    location as u32,
                    n,
                    glow::FLOAT,
                    false,
                    stride,
                    offset,
                );
                offset += n * 4;
            }
            gl.bind_vertex_array(None);
            Ok(VertexArray {
                gl: gl.clone(),
                vao,
                vbo,
                ibo,
                count: indices.len() as i32,
                vertices: (data.len() / floats_per_vertex as usize) as i32,
                primitive,
            })
        }
    }

    /// Draws all indices (`instances` > 1 draws instanced).
    pub fn draw(&self, instances: u32) {
        let mode = match self.primitive {
            Primitive::Triangles => glow::TRIANGLES,
            Primitive::Lines => glow::LINES,
            Primitive::Points => glow::POINTS,
        };
        unsafe {
            self.gl.bind_vertex_array(Some(self.vao));
            if instances > 1 {
                self.gl.draw_elements_instanced(
                    mode,
                    self.count,
                    glow::UNSIGNED_INT,
                    0,
                    instances as i32,
                );
            } else {
                self.gl
                    .draw_elements(mode, self.count, glow::UNSIGNED_INT, 0);
            }
        }
    }

    /// The number of indices.
    pub fn index_count(&self) -> u32 {
        self.count as u32
    }

    /// The number of vertices.
    pub fn vertex_count(&self) -> u32 {
        self.vertices as u32
    }

    /// A vertex array of `vertices` zeroed vertices in the layout `components`, drawn
    /// with `indices`: the target of `Renderer::transform_vertices`, which fills it.
    pub fn for_feedback(
        gl: &Gl,
        components: &[i32],
        vertices: usize,
        indices: &[u32],
        primitive: Primitive,
    ) -> Result<Self> {
        let floats: i32 = components.iter().sum();
        let zeros = vec![0.0f32; vertices * floats.max(0) as usize];
        Self::new(gl, components, &zeros, indices, primitive)
    }

    /// The vertex buffer (what transform feedback writes into).
    pub(crate) fn vertex_buffer(&self) -> glow::Buffer {
        self.vbo
    }

    /// The VAO.
    pub(crate) fn raw(&self) -> glow::VertexArray {
        self.vao
    }
}

fn as_bytes<T: Copy>(data: &[T]) -> &[u8] {
    // SAFETY: only called with f32 and u32, which have no padding.
    unsafe { std::slice::from_raw_parts(data.as_ptr().cast(), std::mem::size_of_val(data)) }
}

impl Drop for VertexArray {
    fn drop(&mut self) {
        unsafe {
            self.gl.delete_vertex_array(self.vao);
            self.gl.delete_buffer(self.vbo);
            self.gl.delete_buffer(self.ibo);
        }
    }
}
