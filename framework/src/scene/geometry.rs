//! Geometry nodes: a vertex array, a pipeline per named pass, and uniforms of its own.

use crate::resources::{Pipeline, Uniforms, VertexArray};
use std::collections::HashMap;
use std::rc::Rc;

/// Drawable geometry. A node is drawn in a pass (e.g. `"gbuffer"`) only if it has a
/// pipeline for that pass. Its uniforms override the pipeline's program's on every draw.
pub struct Geometry {
    /// The mesh.
    pub vertex_array: Rc<VertexArray>,
    /// Pipeline per pass name.
    pub pipelines: HashMap<String, Rc<Pipeline>>,
    /// Uniform values of this geometry (override the program's).
    pub uniforms: Uniforms,
    /// Local-space bounding sphere radius (for culling and capture).
    pub bound_radius: f32,
}

impl Geometry {
    /// Geometry drawn with `pipeline` in `pass`.
    pub fn new(vertex_array: Rc<VertexArray>, pass: &str, pipeline: Rc<Pipeline>) -> Self {
        let mut pipelines = HashMap::new();
        pipelines.insert(pass.to_string(), pipeline);
        Geometry {
            vertex_array,
            pipelines,
            uniforms: Uniforms::new(),
            bound_radius: f32::INFINITY,
        }
    }

    /// Adds or replaces the pipeline for `pass`.
    pub fn with_pipeline(mut self, pass: &str, pipeline: Rc<Pipeline>) -> Self {
        self.pipelines.insert(pass.to_string(), pipeline);
        self
    }

    /// Sets the bounding radius used for culling.
    pub fn with_bound_radius(mut self, r: f32) -> Self {
        self.bound_radius = r;
        self
    }

    /// The world-space bounding sphere (centre, radius) under the world matrix
    /// `model`, scaled by its largest axis; `None` when unbounded.
    pub fn world_bound(&self, model: &glam::Mat4) -> Option<(glam::Vec3, f32)> {
        if !self.bound_radius.is_finite() {
            return None;
        }
        let scale = model
            .x_axis
            .length()
            .max(model.y_axis.length())
            .max(model.z_axis.length());
        Some((model.w_axis.truncate(), self.bound_radius * scale))
    }

    /// The pipeline for `pass`, if any.
    pub fn pipeline(&self, pass: &str) -> Option<&Rc<Pipeline>> {
        self.pipelines.get(pass)
    }
}
