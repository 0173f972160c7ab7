//! Loading the bubble's resources: the gradient texture, the bubble program and its
//! pipelines.

use super::Sidedness;
use crate::look::Look;
use crate::noise::NoiseVariant;
use crate::{gradient, Error};
use framework::render::Cull;
use framework::{Pipeline, RenderState, ShaderProgram, SourceDir, Texture};
use std::path::Path;
use std::rc::Rc;

/// Loads the shipped gradient (embedded, or from the asset folder that replaces it).
pub fn load_shipped_gradient(gl: &framework::Gl) -> Result<Texture, Error> {
    const REL: &str = "thin_film_gradient.png";
    match crate::assets::on_disk(REL) {
        Some(path) => load_gradient(gl, &path),
        None => {
            let path = crate::assets::embedded_name(REL);
            let bytes = crate::assets::GRADIENT_PNG.to_vec();
            let image = framework::image_io::decode_png(bytes, &path)?;
            checked_gradient(Texture::from_image(gl, &image, true)?, &path)
        }
    }
}

/// Loads the gradient PNG as an sRGB texture; a missing, corrupt or wrongly sized file is
/// an error naming it.
pub fn load_gradient(gl: &framework::Gl, path: &Path) -> Result<Texture, Error> {
    checked_gradient(Texture::from_png(gl, path, true)?, path)
}

fn checked_gradient(texture: Texture, path: &Path) -> Result<Texture, Error> {
    if (texture.width(), texture.height()) != (gradient::WIDTH, gradient::HEIGHT) {
        return Err(Error::Input(format!(
            "{}: the gradient must be {}x{} pixels, not {}x{} (make it with `bubbles gradient`)",
            path.display(),
            gradient::WIDTH,
            gradient::HEIGHT,
            texture.width(),
            texture.height()
        )));
    }
    Ok(texture)
}

fn bubble_defines(noise: NoiseVariant) -> String {
    format!(
        "#define SNOISE_VARIANT {}\n#define FILM_MAX_NM {:.1}\n#define FILM_TEXELS {:.1}\n\
         #define MAX_WOBBLE {:?}\n",
        noise.define(),
        gradient::MAX_THICKNESS_NM,
        gradient::WIDTH as f64,
        crate::bubble::MAX_WOBBLE
    )
}

/// Loads the bubble program for a noise variant, with its look.
pub fn load_bubble_program(
    gl: &framework::Gl,
    dir: &SourceDir,
    noise: NoiseVariant,
    look: &Look,
) -> Result<ShaderProgram, Error> {
    let program = ShaderProgram::load(gl, dir, "bubble", &bubble_defines(noise))?;
    look.apply(&program);
    Ok(program)
}

/// The bubble program's ways of drawing, all translucent (depth test, no depth write,
/// alpha blending): both sides in one draw, the report's way, or back faces then front
/// faces, the fix of its far-side defect. Two pipelines from one program, so no draw
/// changes another's state.
pub struct BubblePipelines {
    /// The program they share (its uniforms: mode, gradient, look).
    pub program: Rc<ShaderProgram>,
    /// Culling off.
    pub both_sides: Rc<Pipeline>,
    /// Front faces culled: the far wall.
    pub back_faces: Rc<Pipeline>,
    /// Back faces culled: the near wall.
    pub front_faces: Rc<Pipeline>,
}

impl BubblePipelines {
    /// The three pipelines of `program`.
    pub fn new(program: Rc<ShaderProgram>) -> Self {
        let with =
            |cull, label| Pipeline::new(program.clone(), RenderState::translucent(cull), label);
        BubblePipelines {
            both_sides: with(Cull::None, ""),
            back_faces: with(Cull::Front, "back faces"),
            front_faces: with(Cull::Back, "front faces"),
            program,
        }
    }

    /// The draws of one bubble, in order.
    pub fn draws(&self, sidedness: Sidedness) -> Vec<&Rc<Pipeline>> {
        match sidedness {
            Sidedness::SinglePass => vec![&self.both_sides],
            Sidedness::TwoPass => vec![&self.back_faces, &self.front_faces],
        }
    }
}
