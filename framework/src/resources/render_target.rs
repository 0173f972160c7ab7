//! Render targets (framebuffer objects): N colour attachments, each with its own format,
//! an optional *sampleable* depth texture that several targets may share, and
//! attachment of one cube-map face or of a whole cube map (layered) — the extension the
//! 2014 report had to write by hand.
//! Every attachment kind (texture, renderbuffer, cube face, layered cube, array layer,
//! layered array, shared) is made, checked and read back here, in one place.

use super::{CubeFace, CubeMap, Texture, TextureArray, TextureFormat, UniformValue};
use crate::{Error, Gl, Result};
use glow::HasContext;
use std::rc::Rc;

/// What one attachment point of a render target holds.
#[derive(Clone)]
pub enum Attachment {
    /// A 2D texture (colour or depth).
    Texture(Rc<Texture>),
    /// One face of a cube map.
    CubeFace(Rc<CubeMap>, CubeFace),
    /// One face of a cube map at a mip level (to write a level from the one above).
    CubeFaceLevel(Rc<CubeMap>, CubeFace, u32),
    /// All six faces; a shader picks one with `gl_Layer` (layered rendering).
    CubeLayered(Rc<CubeMap>),
    /// All six faces at a mip level, layered (to write a level of several faces at once).
    CubeLevelLayered(Rc<CubeMap>, u32),
    /// Every layer of a 2D array texture; a shader picks one with `gl_Layer`.
    ArrayLayered(Rc<TextureArray>),
    /// One layer of a 2D array texture (to clear or read just that layer).
    ArrayLayer(Rc<TextureArray>, u32),
}

impl Attachment {
    fn size(&self) -> (u32, u32) {
        match self {
            Attachment::Texture(t) => (t.width(), t.height()),
            Attachment::CubeFace(c, _) | Attachment::CubeLayered(c) => (c.size(), c.size()),
            Attachment::CubeFaceLevel(c, _, level) | Attachment::CubeLevelLayered(c, level) => {
                let s = (c.size() >> level).max(1);
                (s, s)
            }
            Attachment::ArrayLayered(a) | Attachment::ArrayLayer(a, _) => (a.width(), a.height()),
        }
    }

    /// Whether both attach the same image: the same texture, and of a cube map or an
    /// array the same face, level or layer (or both all of them).
    pub fn same_image(&self, other: &Attachment) -> bool {
        use Attachment::*;
        match (self, other) {
            (Texture(a), Texture(b)) => Rc::ptr_eq(a, b),
            (CubeFace(a, f), CubeFace(b, g)) => Rc::ptr_eq(a, b) && f == g,
            (CubeFaceLevel(a, f, l), CubeFaceLevel(b, g, m)) => {
                Rc::ptr_eq(a, b) && f == g && l == m
            }
            (CubeLayered(a), CubeLayered(b)) => Rc::ptr_eq(a, b),
            (CubeLevelLayered(a, l), CubeLevelLayered(b, m)) => Rc::ptr_eq(a, b) && l == m,
            (ArrayLayered(a), ArrayLayered(b)) => Rc::ptr_eq(a, b),
            (ArrayLayer(a, l), ArrayLayer(b, m)) => Rc::ptr_eq(a, b) && l == m,
            _ => false,
        }
    }

    /// The attached texture's format.
    pub fn format(&self) -> TextureFormat {
        match self {
            Attachment::Texture(t) => t.format(),
            Attachment::CubeFace(c, _)
            | Attachment::CubeFaceLevel(c, _, _)
            | Attachment::CubeLayered(c)
            | Attachment::CubeLevelLayered(c, _) => c.format(),
            Attachment::ArrayLayered(a) | Attachment::ArrayLayer(a, _) => a.format(),
        }
    }

    /// The attachment as a sampler value (a 2D texture or a 2D array), or `None` for a
    /// cube map.
    pub fn sampled(&self) -> Option<UniformValue> {
        match self {
            Attachment::Texture(t) => Some(UniformValue::Texture2D(t.clone())),
            Attachment::ArrayLayered(a) => Some(UniformValue::TextureArray(a.clone())),
            Attachment::CubeFace(..)
            | Attachment::CubeFaceLevel(..)
            | Attachment::CubeLayered(_)
            | Attachment::CubeLevelLayered(..)
            | Attachment::ArrayLayer(..) => None,
        }
    }

    unsafe fn attach(&self, gl: &glow::Context, point: u32) {
        match self {
            Attachment::Texture(t) => gl.framebuffer_texture_2d(
                glow::FRAMEBUFFER,
                point,
                glow::TEXTURE_2D,
                Some(t.raw()),
                0,
            ),
            Attachment::CubeFace(c, face) => gl.framebuffer_texture_2d(
                glow::FRAMEBUFFER,
                point,
                face.gl_target(),
                Some(c.raw()),
                0,
            ),
            Attachment::CubeFaceLevel(c, face, level) => gl.framebuffer_texture_2d(
                glow::FRAMEBUFFER,
                point,
                face.gl_target(),
                Some(c.raw()),
                *level as i32,
            ),
            Attachment::CubeLayered(c) => {
                gl.framebuffer_texture(glow::FRAMEBUFFER, point, Some(c.raw()), 0)
            }
            Attachment::CubeLevelLayered(c, level) => {
                gl.framebuffer_texture(glow::FRAMEBUFFER, point, Some(c.raw()), *level as i32)
            }
            Attachment::ArrayLayered(a) => {
                gl.framebuffer_texture(glow::FRAMEBUFFER, point, Some(a.raw()), 0)
            }
            Attachment::ArrayLayer(a, layer) => gl.framebuffer_texture_layer(
                glow::FRAMEBUFFER,
                point,
                Some(a.raw()),
                0,
                *layer as i32,
            ),
        }
    }
}

/// The depth attachment of a new target.
#[derive(Clone)]
pub enum DepthAttachment {
    /// No depth buffer.
    None,
    /// Make a new sampleable depth texture of this format.
    New(TextureFormat),
    /// Use an existing depth attachment (shared with another target).
    Shared(Attachment),
}

/// How to build a [`RenderTarget`].
#[derive(Clone)]
pub struct RenderTargetDesc {
    /// Name used in errors and logs.
    pub name: String,
    /// Colour attachments, bound to `COLOR_ATTACHMENT0..N` and draw buffers `0..N`.
    pub colors: Vec<Attachment>,
    /// The depth attachment.
    pub depth: DepthAttachment,
}

/// A framebuffer object with its attachments. Freed on drop (the textures are freed
/// when their last owner drops).
pub struct RenderTarget {
    gl: Gl,
    raw: glow::Framebuffer,
    name: String,
    width: u32,
    height: u32,
    colors: Vec<Attachment>,
    depth: Option<Attachment>,
}

fn status_name(status: u32) -> String {
    match status {
        glow::FRAMEBUFFER_UNDEFINED => "GL_FRAMEBUFFER_UNDEFINED".into(),
        glow::FRAMEBUFFER_INCOMPLETE_ATTACHMENT => "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT".into(),
        glow::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT => {
            "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT".into()
        }
        glow::FRAMEBUFFER_UNSUPPORTED => "GL_FRAMEBUFFER_UNSUPPORTED".into(),
        glow::FRAMEBUFFER_INCOMPLETE_MULTISAMPLE => "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE".into(),
        glow::FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS => {
            "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS".into()
        }
        other => format!("status 0x{other:04X}"),
    }
}

impl RenderTarget {
    /// A target with new 2D textures of the given colour formats and optional depth.
    pub fn with_textures(
        gl: &Gl,
        name: &str,
        width: u32,
        height: u32,
        colors: &[TextureFormat],
        depth: Option<TextureFormat>,
    ) -> Result<Self> {
        let colors = colors
            .iter()
            .map(|&f| Texture::empty(gl, width, height, f).map(|t| Attachment::Texture(Rc::new(t))))
            .collect::<Result<Vec<_>>>()?;
        Self::new(
            gl,
            RenderTargetDesc {
                name: name.into(),
                colors,
                depth: depth.map_or(DepthAttachment::None, DepthAttachment::New),
            },
        )
    }

    /// A target drawing into (or read back from) one face of `cube` at mip `level`.
    pub fn cube_face_level(
        gl: &Gl,
        cube: &Rc<CubeMap>,
        face: CubeFace,
        level: u32,
    ) -> Result<Self> {
        Self::new(
            gl,
            RenderTargetDesc {
                name: format!("cube {} level {level}", face.label()),
                colors: vec![Attachment::CubeFaceLevel(cube.clone(), face, level)],
                depth: DepthAttachment::None,
            },
        )
    }

    /// A layered target: new 2D array textures of `layers` layers in the given colour
    /// formats and optional depth format, every layer attached (`gl_Layer` picks one).
    pub fn with_arrays(
        gl: &Gl,
        name: &str,
        (width, height, layers): (u32, u32, u32),
        colors: &[TextureFormat],
        depth: Option<TextureFormat>,
    ) -> Result<Self> {
        let array = |f| {
            TextureArray::empty(gl, width, height, layers, f)
                .map(|a| Attachment::ArrayLayered(Rc::new(a)))
        };
        let colors = colors
            .iter()
            .map(|&f| array(f))
            .collect::<Result<Vec<_>>>()?;
        let depth = match depth {
            Some(f) => DepthAttachment::Shared(array(f)?),
            None => DepthAttachment::None,
        };
        Self::new(
            gl,
            RenderTargetDesc {
                name: name.into(),
                colors,
                depth,
            },
        )
    }

    /// A target with only a new depth texture (a shadow map or depth pre-pass).
    pub fn depth_only(
        gl: &Gl,
        name: &str,
        width: u32,
        height: u32,
        format: TextureFormat,
    ) -> Result<Self> {
        let depth = Texture::empty(gl, width, height, format)?;
        Self::new(
            gl,
            RenderTargetDesc {
                name: name.into(),
                colors: Vec::new(),
                depth: DepthAttachment::Shared(Attachment::Texture(Rc::new(depth))),
            },
        )
    }

    /// Builds the framebuffer from `desc` and checks completeness; an incomplete target
    /// is an [`Error::IncompleteTarget`] naming it and the status.
    pub fn new(gl: &Gl, desc: RenderTargetDesc) -> Result<Self> {
        let invalid = |reason: String| Error::Invalid {
            what: format!("render target '{}'", desc.name),
            reason,
        };
        let first = desc
            .colors
            .first()
            .map(Attachment::size)
            .or(match &desc.depth {
                DepthAttachment::Shared(a) => Some(a.size()),
                _ => None,
            });
        // A new depth texture takes its size from the colour attachments, so a target
        // needs at least one colour or shared attachment (see `depth_only`).
        let (width, height) = first.ok_or_else(|| invalid("no attachments".into()))?;
        for a in &desc.colors {
            if a.size() != (width, height) {
                return Err(invalid(format!(
                    "attachment {:?} differs from {width}x{height}",
                    a.size()
                )));
            }
            if a.format().is_depth() {
                return Err(invalid("a depth format used as a colour attachment".into()));
            }
        }
        let depth = match desc.depth {
            DepthAttachment::None => None,
            DepthAttachment::New(format) => {
                if !format.is_depth() {
                    return Err(invalid(format!("{format:?} is not a depth format")));
                }
                Some(Attachment::Texture(Rc::new(Texture::empty(
                    gl, width, height, format,
                )?)))
            }
            DepthAttachment::Shared(a) => {
                if a.size() != (width, height) {
                    return Err(invalid(format!(
                        "shared depth {:?} differs from {width}x{height}",
                        a.size()
                    )));
                }
                Some(a)
            }
        };
        unsafe {
            let raw = gl.create_framebuffer().map_err(Error::Gl)?;
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(raw));
            for (i, a) in desc.colors.iter().enumerate() {
                a.attach(gl, glow::COLOR_ATTACHMENT0 + i as u32);
            }
            if let Some(d) = &depth {
                d.attach(gl, d.format().depth_attachment_point());
            }
            let buffers: Vec<u32> = (0..desc.colors.len() as u32)
                .map(|i| glow::COLOR_ATTACHMENT0 + i)
                .collect();
            if buffers.is_empty() {
                gl.draw_buffers(&[glow::NONE]);
                gl.read_buffer(glow::NONE);
            } else {
                gl.draw_buffers(&buffers);
            }
            let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            let target = RenderTarget {
                gl: gl.clone(),
                raw,
                name: desc.name,
                width,
                height,
                colors: desc.colors,
                depth,
            };
            if status != glow::FRAMEBUFFER_COMPLETE {
                return Err(Error::IncompleteTarget {
                    name: target.name.clone(),
                    status: status_name(status),
                });
            }
            Ok(target)
        }
    }

    /// For a layered target: a target of the same attachments at layer `layer` only
    /// (e.g. to clear one layer; clearing a layered target clears them all).
    pub fn layer(&self, layer: u32) -> Result<RenderTarget> {
        let face = || {
            CubeFace::ALL
                .get(layer as usize)
                .copied()
                .ok_or_else(|| self.not_layered(&format!("a cube map has no layer {layer}")))
        };
        let one = |a: &Attachment| match a {
            Attachment::ArrayLayered(t) => Ok(Attachment::ArrayLayer(t.clone(), layer)),
            Attachment::CubeLayered(c) => face().map(|f| Attachment::CubeFace(c.clone(), f)),
            Attachment::CubeLevelLayered(c, level) => {
                face().map(|f| Attachment::CubeFaceLevel(c.clone(), f, *level))
            }
            _ => Err(self.not_layered("has a non-layered attachment")),
        };
        Self::new(
            &self.gl,
            RenderTargetDesc {
                name: format!("{} layer {layer}", self.name),
                colors: self.colors.iter().map(one).collect::<Result<Vec<_>>>()?,
                depth: match &self.depth {
                    Some(d) => DepthAttachment::Shared(one(d)?),
                    None => DepthAttachment::None,
                },
            },
        )
    }

    fn not_layered(&self, reason: &str) -> Error {
        Error::Invalid {
            what: format!("render target '{}'", self.name),
            reason: format!("{reason}: not layered"),
        }
    }

    /// The GL framebuffer name.
    pub fn raw(&self) -> glow::Framebuffer {
        self.raw
    }
    /// The name given at creation.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }
    /// The colour attachments.
    pub fn colors(&self) -> &[Attachment] {
        &self.colors
    }

    /// Colour attachment `i` as a 2D texture, if it is one.
    pub fn color_texture(&self, i: usize) -> Option<&Rc<Texture>> {
        match self.colors.get(i) {
            Some(Attachment::Texture(t)) => Some(t),
            _ => None,
        }
    }

    /// The depth attachment, to share with another target.
    pub fn depth(&self) -> Option<&Attachment> {
        self.depth.as_ref()
    }

    /// Whether the depth attachment has a stencil.
    pub fn has_stencil(&self) -> bool {
        self.depth
            .as_ref()
            .is_some_and(|d| d.format().has_stencil())
    }

    /// The depth attachment as a 2D array texture, if it is one.
    pub fn depth_array(&self) -> Option<&Rc<TextureArray>> {
        match &self.depth {
            Some(Attachment::ArrayLayered(a)) => Some(a),
            _ => None,
        }
    }

    /// The depth attachment as a 2D texture, if it is one.
    pub fn depth_texture(&self) -> Option<&Rc<Texture>> {
        match &self.depth {
            Some(Attachment::Texture(t)) => Some(t),
            _ => None,
        }
    }

    fn bind_for_read(&self, index: usize) -> Result<TextureFormat> {
        let attachment = self.colors.get(index).ok_or_else(|| Error::Invalid {
            what: format!("render target '{}'", self.name),
            reason: format!("no colour attachment {index}"),
        })?;
        unsafe {
            self.gl
                .bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.raw));
            self.gl.read_buffer(glow::COLOR_ATTACHMENT0 + index as u32);
            self.gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
        }
        Ok(attachment.format())
    }

    /// Reads colour attachment `index` as 8-bit RGBA, top row first (image order).
    /// Float attachments are clamped to 0..1 by GL.
    pub fn read_rgba8(&self, index: usize) -> Result<image::RgbaImage> {
        self.bind_for_read(index)?;
        let (w, h) = (self.width, self.height);
        let mut data = vec![0u8; (w * h * 4) as usize];
        unsafe {
            self.gl.read_pixels(
                0,
                0,
                w as i32,
                h as i32,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelPackData::Slice(Some(&mut data)),
            );
            self.gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        }
        let image = image::RgbaImage::from_raw(w, h, data).expect("buffer sized to the target");
        Ok(image::imageops::flip_vertical(&image))
    }

    /// Reads colour attachment `index` as RGBA `f32`, bottom row first (GL order).
    pub fn read_rgba_f32(&self, index: usize) -> Result<Vec<f32>> {
        self.bind_for_read(index)?;
        let (w, h) = (self.width, self.height);
        let mut data = vec![0f32; (w * h * 4) as usize];
        unsafe {
            self.gl.read_pixels(
                0,
                0,
                w as i32,
                h as i32,
                glow::RGBA,
                glow::FLOAT,
                glow::PixelPackData::Slice(Some(bytemuck_f32(&mut data))),
            );
            self.gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        }
        Ok(data)
    }
}

/// Views an `f32` buffer as bytes for `glReadPixels`.
fn bytemuck_f32(data: &mut [f32]) -> &mut [u8] {
    // SAFETY: f32 has no invalid bit patterns and u8 has alignment 1.
    unsafe { std::slice::from_raw_parts_mut(data.as_mut_ptr().cast(), data.len() * 4) }
}

impl Drop for RenderTarget {
    fn drop(&mut self) {
        unsafe { self.gl.delete_framebuffer(self.raw) }
    }
}
