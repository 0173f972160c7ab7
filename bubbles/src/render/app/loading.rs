//! Loading the bubble's resources: the gradient texture and the bubble program.

use crate::look::Look;
use crate::noise::NoiseVariant;
use crate::{gradient, Error};
use framework::render::Cull;
use framework::{RenderState, ShaderProgram, SourceDir, Texture};
use std::path::Path;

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

/// Loads the bubble program for a noise variant, with its render state and look.
pub fn load_bubble_program(
    gl: &framework::Gl,
    dir: &SourceDir,
    noise: NoiseVariant,
    look: &Look,
) -> Result<ShaderProgram, Error> {
    let program = ShaderProgram::load(gl, dir, "bubble", &bubble_defines(noise))?;
    program.set_render_state(RenderState::translucent(Cull::None));
    look.apply(&program);
    Ok(program)
}
