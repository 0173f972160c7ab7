//! Cube maps: from six images, from pixels, or empty and renderable (the dynamic
//! reflections of the bubbles are rendered into them).
//!
//! # Orientation (OpenGL's convention)
//! A direction `r` selects the face of its largest component; within the face the
//! texel coordinates are `s = (sc/|ma| + 1)/2`, `t = (tc/|ma| + 1)/2` with
//!
//! | face | ma | sc | tc |
//! |------|----|----|----|
//! | PosX | +rx | −rz | −ry |
//! | NegX | −rx | +rz | −ry |
//! | PosY | +ry | +rx | +rz |
//! | NegY | −ry | +rx | −rz |
//! | PosZ | +rz | +rx | −ry |
//! | NegZ | −rz | −rx | −ry |
//!
//! Row 0 of a face's pixel data is `t = 0`. So a camera that renders a face into an FBO
//! (whose row 0 is the bottom) must look along the face's axis with "up" =
//! [`CubeFace::up`]: −Y for the four side faces, +Z for PosY, −Z for NegY.

use super::TextureFormat;
use crate::{Error, Gl, Result};
use glam::Vec3;
use glow::HasContext;
use std::cell::OnceCell;

/// One face of a cube map, in GL's order (`GL_TEXTURE_CUBE_MAP_POSITIVE_X + index`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CubeFace {
    /// +X.
    PosX,
    /// −X.
    NegX,
    /// +Y.
    PosY,
    /// −Y.
    NegY,
    /// +Z.
    PosZ,
    /// −Z.
    NegZ,
}

impl CubeFace {
    /// All six, in GL order.
    pub const ALL: [CubeFace; 6] = [
        CubeFace::PosX,
        CubeFace::NegX,
        CubeFace::PosY,
        CubeFace::NegY,
        CubeFace::PosZ,
        CubeFace::NegZ,
    ];

    /// 0..6 in GL order (also the layer index for layered rendering).
    pub fn index(self) -> usize {
        self as usize
    }

    /// `GL_TEXTURE_CUBE_MAP_POSITIVE_X + index`.
    pub fn gl_target(self) -> u32 {
        glow::TEXTURE_CUBE_MAP_POSITIVE_X + self as u32
    }

    /// The world direction through the face's centre.
    pub fn direction(self) -> Vec3 {
        match self {
            CubeFace::PosX => Vec3::X,
            CubeFace::NegX => Vec3::NEG_X,
            CubeFace::PosY => Vec3::Y,
            CubeFace::NegY => Vec3::NEG_Y,
            CubeFace::PosZ => Vec3::Z,
            CubeFace::NegZ => Vec3::NEG_Z,
        }
    }

    /// The camera "up" that makes an FBO render match the face's texel layout.
    pub fn up(self) -> Vec3 {
        match self {
            CubeFace::PosY => Vec3::Z,
            CubeFace::NegY => Vec3::NEG_Z,
            _ => Vec3::NEG_Y,
        }
    }

    /// The short name, e.g. `"+X"`.
    pub fn label(self) -> &'static str {
        ["+X", "-X", "+Y", "-Y", "+Z", "-Z"][self.index()]
    }
}

/// A cube-map texture. Freed on drop.
pub struct CubeMap {
    gl: Gl,
    raw: glow::Texture,
    size: u32,
    format: TextureFormat,
    /// Read and draw framebuffers for [`CubeMap::generate_face_mipmaps`], made on first
    /// use.
    blit_framebuffers: OnceCell<(glow::Framebuffer, glow::Framebuffer)>,
}

impl CubeMap {
    /// An empty, renderable cube map with `size`×`size` faces, linear filtering, no mips.
    pub fn empty(gl: &Gl, size: u32, format: TextureFormat) -> Result<Self> {
        Self::from_faces(gl, size, format, [None; 6])
    }

    /// An empty, renderable cube map with a full mip chain and trilinear filtering:
    /// render into level 0, then call [`CubeMap::generate_mipmaps`]. Sampled far away
    /// (a small bubble), it is filtered instead of aliasing.
    pub fn empty_mipmapped(gl: &Gl, size: u32, format: TextureFormat) -> Result<Self> {
        let cube = Self::from_faces(gl, size, format, [None; 6])?;
        let (internal, pixel_format, pixel_type) = format.gl();
        let levels = 32 - size.leading_zeros(); // log2(size) + 1
        unsafe {
            gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(cube.raw));
            for level in 1..levels {
                let s = (size >> level).max(1) as i32;
                for face in CubeFace::ALL {
                    gl.tex_image_2d(
                        face.gl_target(),
                        level as i32,
                        internal,
                        s,
                        s,
                        0,
                        pixel_format,
                        pixel_type,
                        glow::PixelUnpackData::Slice(None),
                    );
                }
            }
            gl.tex_parameter_i32(
                glow::TEXTURE_CUBE_MAP,
                glow::TEXTURE_MAX_LEVEL,
                levels as i32 - 1,
            );
            gl.tex_parameter_i32(
                glow::TEXTURE_CUBE_MAP,
                glow::TEXTURE_MIN_FILTER,
                glow::LINEAR_MIPMAP_LINEAR as i32,
            );
            // Make the driver settle the storage of the whole chain now, before any
            // framebuffer attaches it: Mesa allocates level 0 alone first and moves the
            // texture to a new resource holding every level on first use, and a
            // layered attachment made before that move kept writing to the old one.
            gl.generate_mipmap(glow::TEXTURE_CUBE_MAP);
            gl.bind_texture(glow::TEXTURE_CUBE_MAP, None);
        }
        Ok(cube)
    }

    /// The number of mip levels of a mipmapped cube map of this size (log2 size + 1).
    pub fn levels(&self) -> u32 {
        32 - self.size.leading_zeros()
    }

    /// Rebuilds the mip chain from level 0 (after rendering into it).
    pub fn generate_mipmaps(&self) {
        unsafe {
            self.gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(self.raw));
            self.gl.generate_mipmap(glow::TEXTURE_CUBE_MAP);
            self.gl.bind_texture(glow::TEXTURE_CUBE_MAP, None);
        }
    }

    /// Rebuilds the mip chain of `faces` alone from their level 0, each level a linear
    /// 2:1 blit of the one above (the box filter `glGenerateMipmap` applies: each texel
    /// the mean of the four below it). `glGenerateMipmap` has no way to name faces and
    /// rebuilds all six; on llvmpipe each face and level is a pass of its own, so for
    /// the one or two faces a time-sliced capture renders this is several times
    /// cheaper. All six faces go to `glGenerateMipmap`.
    pub fn generate_face_mipmaps(&self, faces: &[CubeFace]) -> Result<()> {
        if faces.len() >= CubeFace::ALL.len() {
            self.generate_mipmaps();
            return Ok(());
        }
        let gl = &self.gl;
        let (read, draw) = match self.blit_framebuffers.get() {
            Some(&pair) => pair,
            None => {
                let pair = unsafe {
                    (
                        gl.create_framebuffer().map_err(Error::Gl)?,
                        gl.create_framebuffer().map_err(Error::Gl)?,
                    )
                };
                *self.blit_framebuffers.get_or_init(|| pair)
            }
        };
        let levels = 32 - self.size.leading_zeros();
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(read));
            gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(draw));
            gl.disable(glow::SCISSOR_TEST);
            for &face in faces {
                for level in 1..levels {
                    let attach = |target, level: u32| {
                        gl.framebuffer_texture_2d(
                            target,
                            glow::COLOR_ATTACHMENT0,
                            face.gl_target(),
                            Some(self.raw),
                            level as i32,
                        )
                    };
                    attach(glow::READ_FRAMEBUFFER, level - 1);
                    attach(glow::DRAW_FRAMEBUFFER, level);
                    let (from, to) = (
                        (self.size >> (level - 1)).max(1),
                        (self.size >> level).max(1),
                    );
                    gl.blit_framebuffer(
                        0,
                        0,
                        from as i32,
                        from as i32,
                        0,
                        0,
                        to as i32,
                        to as i32,
                        glow::COLOR_BUFFER_BIT,
                        glow::LINEAR,
                    );
                }
            }
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
        Ok(())
    }

    /// A cube map from six RGBA8 images of `size`×`size` each, in [`CubeFace::ALL`]
    /// order, each with row 0 at `t = 0`.
    pub fn from_rgba8(gl: &Gl, size: u32, faces: [&[u8]; 6]) -> Result<Self> {
        for (face, data) in CubeFace::ALL.iter().zip(faces) {
            if data.len() != (size * size * 4) as usize {
                return Err(Error::Invalid {
                    what: format!("cube map face {}", face.label()),
                    reason: format!("{} bytes, expected {}", data.len(), size * size * 4),
                });
            }
        }
        Self::from_faces(gl, size, TextureFormat::Rgba8, faces.map(Some))
    }

    /// A cube map from six PNG files in [`CubeFace::ALL`] order (+X, −X, +Y, −Y, +Z,
    /// −Z), square and all the same size, each in GL's texel layout (top row = `t = 0`).
    /// Colour images are stored as sRGB. An error names the offending file.
    pub fn from_png_files(gl: &Gl, paths: [&std::path::Path; 6]) -> Result<Self> {
        let mut images = Vec::with_capacity(6);
        for path in paths {
            let image = crate::image_io::load_rgba(path)?;
            let (w, h) = image.dimensions();
            let size = images.first().map_or(w, |i: &image::RgbaImage| i.width());
            if w != h || w != size {
                return Err(Error::Image {
                    path: path.to_path_buf(),
                    reason: format!(
                        "cube faces must be square and equal: {w}x{h}, expected {size}x{size}"
                    ),
                });
            }
            images.push(image);
        }
        let size = images[0].width();
        let faces: [Option<&[u8]>; 6] =
            std::array::from_fn(|i| Some(images[i].as_raw().as_slice()));
        Self::from_faces(gl, size, TextureFormat::Srgb8Alpha8, faces)
    }

    fn from_faces(
        gl: &Gl,
        size: u32,
        format: TextureFormat,
        faces: [Option<&[u8]>; 6],
    ) -> Result<Self> {
        if size == 0 {
            return Err(Error::Invalid {
                what: "cube map".into(),
                reason: "face size 0".into(),
            });
        }
        let (internal, pixel_format, pixel_type) = format.gl();
        unsafe {
            let raw = gl.create_texture().map_err(Error::Gl)?;
            gl.bind_texture(glow::TEXTURE_CUBE_MAP, Some(raw));
            for (face, data) in CubeFace::ALL.iter().zip(faces) {
                gl.tex_image_2d(
                    face.gl_target(),
                    0,
                    internal,
                    size as i32,
                    size as i32,
                    0,
                    pixel_format,
                    pixel_type,
                    glow::PixelUnpackData::Slice(data),
                );
            }
            let filter = if format.is_depth() {
                glow::NEAREST
            } else {
                glow::LINEAR
            } as i32;
            let t = glow::TEXTURE_CUBE_MAP;
            gl.tex_parameter_i32(t, glow::TEXTURE_MIN_FILTER, filter);
            gl.tex_parameter_i32(t, glow::TEXTURE_MAG_FILTER, filter);
            for wrap in [
                glow::TEXTURE_WRAP_S,
                glow::TEXTURE_WRAP_T,
                glow::TEXTURE_WRAP_R,
            ] {
                gl.tex_parameter_i32(t, wrap, glow::CLAMP_TO_EDGE as i32);
            }
            gl.tex_parameter_i32(t, glow::TEXTURE_MAX_LEVEL, 0);
            gl.bind_texture(t, None);
            Ok(CubeMap {
                gl: gl.clone(),
                raw,
                size,
                format,
                blit_framebuffers: OnceCell::new(),
            })
        }
    }

    /// The GL name.
    pub fn raw(&self) -> glow::Texture {
        self.raw
    }
    /// Face size in texels.
    pub fn size(&self) -> u32 {
        self.size
    }
    /// The internal format.
    pub fn format(&self) -> TextureFormat {
        self.format
    }
}

impl Drop for CubeMap {
    fn drop(&mut self) {
        unsafe {
            if let Some(&(read, draw)) = self.blit_framebuffers.get() {
                self.gl.delete_framebuffer(read);
                self.gl.delete_framebuffer(draw);
            }
            self.gl.delete_texture(self.raw)
        }
    }
}
