//! Geometry nodes: a vertex array, a program per named pass, and uniforms of its own.

use crate::resources::{ShaderProgram, Uniforms, VertexArray};
use std::collections::HashMap;
use std::rc::Rc;

/// Drawable geometry. A node is drawn in a pass (e.g. `"gbuffer"`) only if it has a
/// program for that pass. Its uniforms override the program's on every draw.
pub struct Geometry {
    /// The mesh.
    pub vertex_array: Rc<VertexArray>,
    /// Program per pass name.
    pub programs: HashMap<String, Rc<ShaderProgram>>,
    /// Uniform values of this geometry (override the program's).
    pub uniforms: Uniforms,
    /// Local-space bounding sphere radius (for culling and capture).
    pub bound_radius: f32,
}

impl Geometry {
    /// Geometry drawn with `program` in `pass`.
    pub fn new(vertex_array: Rc<VertexArray>, pass: &str, program: Rc<ShaderProgram>) -> Self {
        let mut programs = HashMap::new();
        programs.insert(pass.to_string(), program);
        Geometry {
            vertex_array,
            programs,
            uniforms: Uniforms::new(),
            bound_radius: f32::INFINITY,
        }
    }

    /// Adds or replaces the program for `pass`.
    pub fn with_program(mut self, pass: &str, program: Rc<ShaderProgram>) -> Self {
        self.programs.insert(pass.to_string(), program);
        self
    }

    /// Sets the bounding radius used for culling.
    pub fn with_bound_radius(mut self, r: f32) -> Self {
        self.bound_radius = r;
        self
    }

    /// The program for `pass`, if any.
    pub fn program(&self, pass: &str) -> Option<&Rc<ShaderProgram>> {
        self.programs.get(pass)
    }
}
