//! Post-process anti-aliasing for a deferred renderer: FXAA (`shaders/framework/fxaa.fs`, after
//! Lottes 2009), run on the tone-mapped image. MSAA does not combine with a G-buffer
//! lit per pixel without per-sample shading; a post-process filter works on any image,
//! at the cost of one full-screen pass.
//!
//! The pass copies the image into its target first and then draws only the pixels on
//! an edge: the others `discard`, and keep the copy, which is what the filter would have
//! written there (its own texel). On llvmpipe a pixel that leaves by `return` still runs
//! the whole shader under a mask, while a SIMD group whose pixels have all discarded
//! stops; the window's look at 640×360 spent 5.7–9.8 ms in the pass and 1.1–1.7 with the
//! edge work edited out (docs/notebook.md, "tenth pass").

use super::{Draw, Renderer};
use crate::resources::{Pipeline, RenderState};
use crate::{Gl, RenderTarget, Result, ShaderProgram, SourceDir, Uniforms};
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

/// How far from a pixel FXAA reads, in pixels: its search along an edge reaches 20.5
/// texels each way (`shaders/framework/fxaa.fs`, `SEARCH_STEPS`), its last sample half a
/// texel across, and its neighbourhood one; rounded up with a margin. A region shaded
/// this much wider than what is seen is anti-aliased there as the whole image would be.
pub const FXAA_REACH: u32 = 24;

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

    /// Draws `ldr`'s image (tone-mapped, its first colour texture with linear
    /// filtering, the size of the open pass's target) anti-aliased into the open pass.
    pub fn apply(&self, r: &mut Renderer, ldr: &RenderTarget) -> Result<()> {
        let texture = ldr.color_texture(0).ok_or_else(|| {
            crate::Error::Gl(format!("FXAA: '{}' has no colour texture", ldr.name()))
        })?;
        r.copy_colour_from(ldr);
        let mut u = Uniforms::new();
        u.set("Ldr", texture.clone());
        r.apply_pipeline(&self.pipeline);
        r.apply_uniforms(&u);
        r.draw(Draw::fullscreen())?;
        Ok(())
    }
}
