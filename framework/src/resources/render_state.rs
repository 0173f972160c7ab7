//! Render state: depth test and write, blending, culling — the fixed-function half of a
//! [`super::Pipeline`].

/// How source and destination colours combine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Blend {
    /// No blending: the fragment replaces the destination.
    None,
    /// `RGB_d = A_s·RGB_s + (1 − A_s)·RGB_d` — the report's equation (1);
    /// `A_d = (1 − A_s)·A_d`, what still shows through of what was there.
    Alpha,
    /// `RGB_d = RGB_s + RGB_d` (lights added to a composite).
    Additive,
    /// `RGB_d = RGB_s + (1 − A_s)·RGB_d` (premultiplied alpha).
    Premultiplied,
    /// `RGB_d = RGB_s0 + RGB_s1 ⊙ RGB_d`: dual-source blending (core since GL 3.3), the
    /// shader's second output (`layout(location = 0, index = 1)`) a per-channel
    /// transmittance — a coloured filter, which scalar alpha cannot express;
    /// `A_d = A_s1·A_d`, its alpha the mean transmittance. Needs a target with one
    /// colour attachment.
    Transmit,
}

/// Which faces are discarded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cull {
    /// Draw both sides.
    None,
    /// Discard back faces (counter-clockwise is front).
    Back,
    /// Discard front faces.
    Front,
}

/// The depth comparison, by meaning: with reversed-Z (`depth.rs`) "nearer" is
/// a *greater* depth value, and the renderer maps it so.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthFunc {
    /// Passes when nearer than what is there (`GL_GREATER` with reversed-Z).
    Nearer,
    /// Passes when nearer or at the same depth (`GL_GEQUAL`).
    NearerOrEqual,
    /// Passes when farther than what is there (`GL_LESS`): a rectangle at the clear
    /// depth over what was drawn.
    Farther,
    /// Always passes.
    Always,
}

/// The stencil test, by use: marking the pixels a kind of surface covers, and drawing
/// only where a mark is (a full-screen pass then shades each kind apart — on llvmpipe,
/// which runs both sides of a branch, a branch by kind costs both kinds everywhere).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stencil {
    /// No stencil test, nothing written.
    Off,
    /// Always passes; writes this value where the fragment lands.
    Mark(u8),
    /// Passes where the stencil holds this value; writes nothing.
    Only(u8),
}

/// The fixed-function state a pipeline draws with.
///
/// The default is what opaque geometry wants: depth test `Nearer` and depth write on,
/// no blending, back faces culled, and on a target with a stencil its pixels marked 0,
/// the framework's own kind of surface (a kind marked otherwise is composited apart:
/// `DeferredRenderer::set_image_lighting`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderState {
    /// Test fragments against the depth buffer.
    pub depth_test: bool,
    /// Write depth.
    pub depth_write: bool,
    /// The depth comparison (when testing).
    pub depth_func: DepthFunc,
    /// Blending.
    pub blend: Blend,
    /// Face culling.
    pub cull: Cull,
    /// The stencil test (on a target whose depth has a stencil).
    pub stencil: Stencil,
}

impl Default for RenderState {
    fn default() -> Self {
        RenderState {
            depth_test: true,
            depth_write: true,
            depth_func: DepthFunc::Nearer,
            blend: Blend::None,
            cull: Cull::Back,
            stencil: Stencil::Mark(0),
        }
    }
}

impl RenderState {
    /// A full-screen pass: no depth, no culling, no blending.
    pub fn fullscreen() -> Self {
        RenderState {
            depth_test: false,
            depth_write: false,
            depth_func: DepthFunc::Always,
            blend: Blend::None,
            cull: Cull::None,
            stencil: Stencil::Off,
        }
    }

    /// Translucent geometry: depth test on, depth write off, alpha blending.
    pub fn translucent(cull: Cull) -> Self {
        RenderState {
            depth_test: true,
            depth_write: false,
            depth_func: DepthFunc::Nearer,
            blend: Blend::Alpha,
            cull,
            stencil: Stencil::Off,
        }
    }

    /// Returns the state with a different blend.
    pub fn with_blend(mut self, blend: Blend) -> Self {
        self.blend = blend;
        self
    }

    /// Returns the state with a stencil test.
    pub fn with_stencil(mut self, stencil: Stencil) -> Self {
        self.stencil = stencil;
        self
    }

    /// Returns the state with a different cull mode.
    pub fn with_cull(mut self, cull: Cull) -> Self {
        self.cull = cull;
        self
    }
}
