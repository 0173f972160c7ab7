//! 2D array textures: `layers` images of one size and format under one name — the
//! layered G-buffer of a single-pass cube capture, one layer per face.

use super::TextureFormat;
use crate::{Error, Gl, Result};
use glow::HasContext;

/// A 2D array texture, nearest-filtered and clamped (it is read with `texelFetch`).
/// Freed on drop.
pub struct TextureArray {
    gl: Gl,
    raw: glow::Texture,
    width: u32,
    height: u32,
    layers: u32,
    format: TextureFormat,
}

impl TextureArray {
    /// An uninitialised array of `layers` images of `width`×`height` in `format`.
    pub fn empty(
        gl: &Gl,
        width: u32,
        height: u32,
        layers: u32,
        format: TextureFormat,
    ) -> Result<Self> {
        if width == 0 || height == 0 || layers == 0 {
            return Err(Error::Invalid {
                what: "texture array".into(),
                reason: format!("size {width}x{height}x{layers} is empty"),
            });
        }
        let (internal, pixel_format, pixel_type) = format.gl();
        unsafe {
            let raw = gl.create_texture().map_err(Error::Gl)?;
            gl.bind_texture(glow::TEXTURE_2D_ARRAY, Some(raw));
            gl.tex_image_3d(
                glow::TEXTURE_2D_ARRAY,
                0,
                internal,
                width as i32,
                height as i32,
                layers as i32,
                0,
                pixel_format,
                pixel_type,
                glow::PixelUnpackData::Slice(None),
            );
            for (pname, value) in [
                (glow::TEXTURE_MIN_FILTER, glow::NEAREST),
                (glow::TEXTURE_MAG_FILTER, glow::NEAREST),
                (glow::TEXTURE_WRAP_S, glow::CLAMP_TO_EDGE),
                (glow::TEXTURE_WRAP_T, glow::CLAMP_TO_EDGE),
            ] {
                gl.tex_parameter_i32(glow::TEXTURE_2D_ARRAY, pname, value as i32);
            }
            gl.bind_texture(glow::TEXTURE_2D_ARRAY, None);
            Ok(TextureArray {
                gl: gl.clone(),
                raw,
                width,
                height,
                layers,
                format,
            })
        }
    }

    /// The GL name.
    pub fn raw(&self) -> glow::Texture {
        self.raw
    }
    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }
    /// Number of layers.
    pub fn layers(&self) -> u32 {
        self.layers
    }
    /// The internal format.
    pub fn format(&self) -> TextureFormat {
        self.format
    }
}

impl Drop for TextureArray {
    fn drop(&mut self) {
        unsafe { self.gl.delete_texture(self.raw) }
    }
}
