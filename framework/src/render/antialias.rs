//! Post-process anti-aliasing for a deferred renderer: FXAA (`shaders/framework/fxaa.fs`, after
//! Lottes 2009), run on the tone-mapped image. MSAA does not combine with a G-buffer
//! lit per pixel without per-sample shading; a post-process filter works on any image,
//! at the cost of one full-screen pass.

use super::{Draw, Renderer};
use crate::resources::{Pipeline, RenderState};
use crate::{Gl, Result, ShaderProgram, SourceDir, Texture, Uniforms};
use std::fmt;
use std::rc::Rc;
use std::str::FromStr;

/// Which anti-aliasing the output gets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Antialias {
    /// None: one sample per pixel, aliased edges.
    #[default]
    None,
    /// FXAA on the tone-mapped image.
    Fxaa,
}

impl Antialias {
    /// The names `FromStr` reads.
    pub const NAMES: [&'static str; 2] = ["none", "fxaa"];

    /// The name.
    pub fn name(self) -> &'static str {
        match self {
            Antialias::None => "none",
            Antialias::Fxaa => "fxaa",
        }
    }
}

impl fmt::Display for Antialias {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Antialias {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "none" => Ok(Antialias::None),
            "fxaa" => Ok(Antialias::Fxaa),
            other => Err(format!(
                "unknown anti-aliasing '{}' (expected none or fxaa)",
                crate::input_file::excerpt(other)
            )),
        }
    }
}

/// The FXAA pass.
pub struct Fxaa {
    pipeline: Rc<Pipeline>,
}

impl Fxaa {
    /// Loads `fxaa.vs`/`fxaa.fs` from `shader_dir`.
    pub fn new(gl: &Gl, shader_dir: &SourceDir) -> Result<Self> {
        let program = Rc::new(ShaderProgram::load_fullscreen(
            gl,
            shader_dir,
            "framework/fxaa",
            "",
        )?);
        Ok(Fxaa {
            pipeline: Pipeline::new(program, RenderState::fullscreen(), "fxaa"),
        })
    }

    /// Draws `ldr` (a tone-mapped image with linear filtering, the size of the open
    /// pass's target) anti-aliased into the open pass.
    pub fn apply(&self, r: &mut Renderer, ldr: &Rc<Texture>) -> Result<()> {
        let mut u = Uniforms::new();
        u.set("Ldr", ldr.clone());
        r.apply_pipeline(&self.pipeline);
        r.apply_uniforms(&u);
        r.draw(Draw::fullscreen())?;
        Ok(())
    }
}
