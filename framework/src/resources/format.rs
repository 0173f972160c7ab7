//! Texture formats: one enum for colour and depth, mapped to GL's three numbers.

/// An internal format the framework can allocate, sample and render into.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TextureFormat {
    /// 8-bit unsigned normalised RGBA.
    Rgba8,
    /// 8-bit sRGB-encoded RGB with linear alpha; sampling decodes to linear.
    Srgb8Alpha8,
    /// Half-float RGBA (the HDR format).
    Rgba16F,
    /// Float RGBA.
    Rgba32F,
    /// Half-float RG.
    Rg16F,
    /// Single float channel.
    R32F,
    /// Packed small floats, RGB only.
    R11fG11fB10f,
    /// 24-bit depth.
    Depth24,
    /// 32-bit float depth.
    Depth32F,
    /// 24-bit depth with 8-bit stencil.
    Depth24Stencil8,
    /// 32-bit float depth with 8-bit stencil (the G-buffer's where surfaces of two
    /// kinds are composited apart: `DeferredRenderer::set_image_lighting`).
    Depth32FStencil8,
}

impl TextureFormat {
    /// Every format, for tests that check completeness of each.
    pub const ALL: [TextureFormat; 11] = [
        TextureFormat::Rgba8,
        TextureFormat::Srgb8Alpha8,
        TextureFormat::Rgba16F,
        TextureFormat::Rgba32F,
        TextureFormat::Rg16F,
        TextureFormat::R32F,
        TextureFormat::R11fG11fB10f,
        TextureFormat::Depth24,
        TextureFormat::Depth32F,
        TextureFormat::Depth24Stencil8,
        TextureFormat::Depth32FStencil8,
    ];

    /// `(internal format, pixel format, pixel type)` for `glTexImage*`.
    pub fn gl(self) -> (i32, u32, u32) {
        use glow::*;
        let (i, f, t) = match self {
            TextureFormat::Rgba8 => (RGBA8, RGBA, UNSIGNED_BYTE),
            TextureFormat::Srgb8Alpha8 => (SRGB8_ALPHA8, RGBA, UNSIGNED_BYTE),
            TextureFormat::Rgba16F => (RGBA16F, RGBA, HALF_FLOAT),
            TextureFormat::Rgba32F => (RGBA32F, RGBA, FLOAT),
            TextureFormat::Rg16F => (RG16F, RG, HALF_FLOAT),
            TextureFormat::R32F => (R32F, RED, FLOAT),
            TextureFormat::R11fG11fB10f => (R11F_G11F_B10F, RGB, FLOAT),
            TextureFormat::Depth24 => (DEPTH_COMPONENT24, DEPTH_COMPONENT, UNSIGNED_INT),
            TextureFormat::Depth32F => (DEPTH_COMPONENT32F, DEPTH_COMPONENT, FLOAT),
            TextureFormat::Depth24Stencil8 => (DEPTH24_STENCIL8, DEPTH_STENCIL, UNSIGNED_INT_24_8),
            TextureFormat::Depth32FStencil8 => (
                DEPTH32F_STENCIL8,
                DEPTH_STENCIL,
                FLOAT_32_UNSIGNED_INT_24_8_REV,
            ),
        };
        (i as i32, f, t)
    }

    /// Bytes a texel takes in the data [`TextureFormat::gl`]'s pixel format and type
    /// describe (what an upload passes, not what the driver stores).
    pub fn bytes_per_texel(self) -> usize {
        match self {
            TextureFormat::Rgba8 | TextureFormat::Srgb8Alpha8 => 4,
            TextureFormat::Rgba16F => 8,
            TextureFormat::Rgba32F => 16,
            TextureFormat::Rg16F | TextureFormat::R32F => 4,
            TextureFormat::R11fG11fB10f => 12,
            TextureFormat::Depth24 | TextureFormat::Depth32F | TextureFormat::Depth24Stencil8 => 4,
            TextureFormat::Depth32FStencil8 => 8,
        }
    }

    /// Whether this is a depth (or depth-stencil) format.
    pub fn is_depth(self) -> bool {
        matches!(
            self,
            TextureFormat::Depth24
                | TextureFormat::Depth32F
                | TextureFormat::Depth24Stencil8
                | TextureFormat::Depth32FStencil8
        )
    }

    /// Whether this depth format has a stencil.
    pub fn has_stencil(self) -> bool {
        matches!(
            self,
            TextureFormat::Depth24Stencil8 | TextureFormat::Depth32FStencil8
        )
    }

    /// The framebuffer attachment point a texture of this format uses.
    pub fn depth_attachment_point(self) -> u32 {
        if self.has_stencil() {
            glow::DEPTH_STENCIL_ATTACHMENT
        } else {
            glow::DEPTH_ATTACHMENT
        }
    }

    /// Whether colour values are floating point (read back as `f32`).
    pub fn is_float(self) -> bool {
        matches!(
            self,
            TextureFormat::Rgba16F
                | TextureFormat::Rgba32F
                | TextureFormat::Rg16F
                | TextureFormat::R32F
                | TextureFormat::R11fG11fB10f
        )
    }
}
