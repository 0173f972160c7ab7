//! Pipelines: a shader program and the render state it draws with, fixed when built.
//!
//! A draw never changes a program's state behind another draw's back: to draw the same
//! shaders two ways (a bubble's back faces, then its front faces), build two pipelines
//! from one program. This is sokol's `sg_pipeline` and miniquad's `Pipeline`, without
//! the vertex layout (the framework's meshes all use [`super::ATTRIBUTES`]).

use super::{RenderState, ShaderProgram};
use std::rc::Rc;

/// A program with its render state. Immutable; cheap to share (`Rc`).
pub struct Pipeline {
    name: String,
    program: Rc<ShaderProgram>,
    state: RenderState,
}

impl Pipeline {
    /// `program` drawn with `state`. Named after the program, plus `label` if not empty
    /// (e.g. `"bubble (back faces)"`), for messages and statistics.
    pub fn new(program: Rc<ShaderProgram>, state: RenderState, label: &str) -> Rc<Pipeline> {
        let name = if label.is_empty() {
            program.name().to_string()
        } else {
            format!("{} ({label})", program.name())
        };
        Rc::new(Pipeline {
            name,
            program,
            state,
        })
    }

    /// The program.
    pub fn program(&self) -> &Rc<ShaderProgram> {
        &self.program
    }

    /// The render state.
    pub fn state(&self) -> RenderState {
        self.state
    }

    /// The name.
    pub fn name(&self) -> &str {
        &self.name
    }
}
