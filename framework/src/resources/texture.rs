//! 2D textures: from a PNG file, from pixels, or empty (to render into).

use super::TextureFormat;
use crate::{Error, Gl, Result};
use glow::HasContext;
use std::path::Path;

/// Minification/magnification filtering.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// Nearest texel.
    Nearest,
    /// Bilinear (trilinear when the texture has mipmaps).
    Linear,
}

/// Wrap mode for both axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    /// Clamp to the edge texel.
    Clamp,
    /// Repeat.
    Repeat,
    /// Mirrored repeat.
    Mirror,
}

/// A 2D texture. Freed on drop.
pub struct Texture {
    gl: Gl,
    raw: glow::Texture,
    width: u32,
    height: u32,
    format: TextureFormat,
    mipmapped: bool,
}

impl Texture {
    /// An uninitialised texture of `format`, clamped, linear (nearest for depth).
    pub fn empty(gl: &Gl, width: u32, height: u32, format: TextureFormat) -> Result<Self> {
        Self::with_data(gl, width, height, format, None)
    }

    /// A texture filled from `data`, which must hold `width*height` pixels of the
    /// format's pixel type (`u8` RGBA for `Rgba8`/`Srgb8Alpha8`, `f32` for float ones
    /// passed as bytes).
    pub fn with_data(
        gl: &Gl,
        width: u32,
        height: u32,
        format: TextureFormat,
        data: Option<&[u8]>,
    ) -> Result<Self> {
        if width == 0 || height == 0 {
            return Err(Error::Invalid {
                what: "texture".into(),
                reason: format!("size {width}x{height} is empty"),
            });
        }
        let (internal, pixel_format, pixel_type) = format.gl();
        unsafe {
            let raw = gl.create_texture().map_err(Error::Gl)?;
            gl.bind_texture(glow::TEXTURE_2D, Some(raw));
            gl.tex_image_2d(
                glow::TEXTURE_2D,
                0,
                internal,
                width as i32,
                height as i32,
                0,
                pixel_format,
                pixel_type,
                glow::PixelUnpackData::Slice(data),
            );
            let texture = Texture {
                gl: gl.clone(),
                raw,
                width,
                height,
                format,
                mipmapped: false,
            };
            let filter = if format.is_depth() {
                Filter::Nearest
            } else {
                Filter::Linear
            };
            texture.set_filter(filter);
            texture.set_wrap(Wrap::Clamp);
            gl.bind_texture(glow::TEXTURE_2D, None);
            Ok(texture)
        }
    }

    /// Replaces the whole level 0 with `data` (laid out as for [`Texture::with_data`]):
    /// a small table that changes every frame, without a new texture each time.
    pub fn write(&self, data: &[u8]) -> Result<()> {
        let texel = self.format.bytes_per_texel();
        let expected = self.width as usize * self.height as usize * texel;
        if data.len() != expected {
            return Err(Error::Invalid {
                what: "texture write".into(),
                reason: format!(
                    "{} bytes for a {}x{} texture of {texel} bytes a texel ({expected})",
                    data.len(),
                    self.width,
                    self.height
                ),
            });
        }
        let (_, pixel_format, pixel_type) = self.format.gl();
        unsafe {
            self.gl.bind_texture(glow::TEXTURE_2D, Some(self.raw));
            self.gl.tex_sub_image_2d(
                glow::TEXTURE_2D,
                0,
                0,
                0,
                self.width as i32,
                self.height as i32,
                pixel_format,
                pixel_type,
                glow::PixelUnpackData::Slice(Some(data)),
            );
            self.gl.bind_texture(glow::TEXTURE_2D, None);
        }
        Ok(())
    }

    /// Loads a PNG (RGBA8 or converted to it). `srgb` picks `Srgb8Alpha8`, so that
    /// sampling returns linear values; use it for colour images, not for data.
    /// Rows are flipped so texture coordinate (0,0) is the image's bottom-left.
    pub fn from_png(gl: &Gl, path: &Path, srgb: bool) -> Result<Self> {
        Self::from_image(gl, &crate::image_io::load_rgba(path)?, srgb)
    }

    /// A mipmapped texture holding `image` (top row first, as image files store it).
    pub fn from_image(gl: &Gl, image: &image::RgbaImage, srgb: bool) -> Result<Self> {
        let (w, h) = image.dimensions();
        let flipped = image::imageops::flip_vertical(image);
        let format = if srgb {
            TextureFormat::Srgb8Alpha8
        } else {
            TextureFormat::Rgba8
        };
        let mut texture = Self::with_data(gl, w, h, format, Some(flipped.as_raw()))?;
        texture.generate_mipmaps();
        Ok(texture)
    }

    /// Builds the mip chain and switches minification to trilinear.
    pub fn generate_mipmaps(&mut self) {
        self.mipmapped = true;
        unsafe {
            self.gl.bind_texture(glow::TEXTURE_2D, Some(self.raw));
            self.gl.generate_mipmap(glow::TEXTURE_2D);
            self.gl.tex_parameter_i32(
                glow::TEXTURE_2D,
                glow::TEXTURE_MIN_FILTER,
                glow::LINEAR_MIPMAP_LINEAR as i32,
            );
        }
    }

    /// Sets both filters (keeps mipmapped minification when mipmaps exist).
    pub fn set_filter(&self, filter: Filter) {
        let (min, mag) = match (filter, self.mipmapped) {
            (Filter::Nearest, _) => (glow::NEAREST, glow::NEAREST),
            (Filter::Linear, false) => (glow::LINEAR, glow::LINEAR),
            (Filter::Linear, true) => (glow::LINEAR_MIPMAP_LINEAR, glow::LINEAR),
        };
        unsafe {
            self.gl.bind_texture(glow::TEXTURE_2D, Some(self.raw));
            self.gl
                .tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER, min as i32);
            self.gl
                .tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAG_FILTER, mag as i32);
        }
    }

    /// Sets the wrap mode of both axes.
    pub fn set_wrap(&self, wrap: Wrap) {
        let mode = match wrap {
            Wrap::Clamp => glow::CLAMP_TO_EDGE,
            Wrap::Repeat => glow::REPEAT,
            Wrap::Mirror => glow::MIRRORED_REPEAT,
        } as i32;
        unsafe {
            self.gl.bind_texture(glow::TEXTURE_2D, Some(self.raw));
            self.gl
                .tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_S, mode);
            self.gl
                .tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_T, mode);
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
    /// The internal format.
    pub fn format(&self) -> TextureFormat {
        self.format
    }
}

impl Drop for Texture {
    fn drop(&mut self) {
        unsafe { self.gl.delete_texture(self.raw) }
    }
}
