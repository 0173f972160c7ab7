//! The deferred renderer's targets for one resolution: the G-buffer and the HDR colour
//! target, each made on first use and kept.

use super::{ClearAction, Renderer, Views};
use crate::resources::{
    Attachment, DepthAttachment, RenderTarget, RenderTargetDesc, Texture, TextureFormat, MAX_VIEWS,
};
use crate::{Gl, Result};
use glam::Vec4;
use std::cell::OnceCell;
use std::rc::Rc;

/// The targets of one resolution. The G-buffer always exists; the HDR target is made on
/// first use, so a resolution used only for cube faces (composited straight into the
/// face) never allocates one. Layered targets (for single-pass cube
/// captures) hold 2D arrays of [`MAX_VIEWS`] layers and have no HDR target: they
/// composite straight into a layered cube map.
pub struct FrameTargets {
    gl: Gl,
    pub(super) size: (u32, u32),
    /// `Some(layers)` for layered targets.
    layers: Option<u32>,
    pub(super) gbuffer: RenderTarget,
    hdr: OnceCell<RenderTarget>,
    /// Layered only: one target per layer of the G-buffer, to
    /// clear just the layers a capture renders (a layered clear clears all of them).
    /// They attach the same textures, so they allocate no memory.
    pub(super) gbuffer_layers: OnceCell<Vec<RenderTarget>>,
}

/// Albedo and specular; normal and emissive; with metallic-roughness surfaces, a third:
/// emission and metalness (`shaders/framework/common/gbuffer_read.glsl`).
const GBUFFER_COLORS: [TextureFormat; 3] = [
    TextureFormat::Rgba8,
    TextureFormat::Rgba16F,
    TextureFormat::Rgba16F,
];
const GBUFFER_DEPTH: TextureFormat = TextureFormat::Depth32F;
/// With the third target, the depth also holds each pixel's kind of surface (0 the
/// framework's, 1 metallic-roughness: `resources::Stencil`), so the composite shades
/// each kind with its own program where it is.
const GBUFFER_DEPTH_STENCIL: TextureFormat = TextureFormat::Depth32FStencil8;

impl FrameTargets {
    /// The targets of a `width`×`height` frame, `layers` deep when layered; with
    /// `material`, the G-buffer's third target for metallic-roughness surfaces.
    pub(super) fn new(
        gl: &Gl,
        width: u32,
        height: u32,
        layers: Option<u32>,
        material: bool,
    ) -> Result<Self> {
        let colors = &GBUFFER_COLORS[..if material { 3 } else { 2 }];
        let depth = if material {
            GBUFFER_DEPTH_STENCIL
        } else {
            GBUFFER_DEPTH
        };
        let gbuffer = match layers {
            None => RenderTarget::with_textures(
                gl,
                &format!("gbuffer {width}x{height}"),
                width,
                height,
                colors,
                Some(depth),
            )?,
            Some(n) => RenderTarget::with_arrays(
                gl,
                &format!("layered gbuffer {width}x{height}x{n}"),
                (width, height, n),
                colors,
                Some(depth),
            )?,
        };
        Ok(FrameTargets {
            gl: gl.clone(),
            size: (width, height),
            layers,
            gbuffer,
            hdr: OnceCell::new(),
            gbuffer_layers: OnceCell::new(),
        })
    }

    /// Begins a pass on `target` that clears to zero (and depth to the far plane if
    /// `depth`) what `views` will render into: the whole target, or for a layered
    /// capture of fewer faces than layers just theirs (one short pass per layer first).
    pub(super) fn begin_cleared(
        r: &mut Renderer,
        target: &RenderTarget,
        per_layer: &OnceCell<Vec<RenderTarget>>,
        views: Views,
        depth: bool,
    ) -> Result<()> {
        let clear = if depth {
            ClearAction::color_and_depth(Vec4::ZERO)
        } else {
            ClearAction::color(Vec4::ZERO)
        };
        if let Views::Layered(layered) = views {
            if layered.len() < MAX_VIEWS {
                let targets = match per_layer.get() {
                    Some(t) => t,
                    None => {
                        let t = (0..MAX_VIEWS as u32)
                            .map(|i| target.layer(i))
                            .collect::<Result<Vec<_>>>()?;
                        per_layer.get_or_init(|| t)
                    }
                };
                for &layer in layered.layers() {
                    r.begin_pass(&targets[layer as usize], clear);
                    r.end_pass();
                }
                r.begin_pass(target, ClearAction::LOAD);
                return Ok(());
            }
        }
        r.begin_pass(target, clear);
        Ok(())
    }

    /// The HDR colour target (its depth is the G-buffer's), made on first use. Layered
    /// targets have none.
    pub fn ensure_hdr(&self) -> Result<&RenderTarget> {
        if let Some(t) = self.hdr.get() {
            return Ok(t);
        }
        if self.layers.is_some() {
            return Err(crate::Error::Invalid {
                what: "layered frame targets".into(),
                reason: "have no HDR target: composite into a layered target".into(),
            });
        }
        let (w, h) = self.size;
        let colour = Rc::new(Texture::empty(&self.gl, w, h, TextureFormat::Rgba16F)?);
        let t = RenderTarget::new(
            &self.gl,
            RenderTargetDesc {
                name: format!("hdr {w}x{h}"),
                colors: vec![Attachment::Texture(colour)],
                depth: DepthAttachment::Shared(
                    self.gbuffer.depth().expect("made with depth").clone(),
                ),
            },
        )?;
        Ok(self.hdr.get_or_init(|| t))
    }

    /// The HDR colour target (its depth is the G-buffer's). Exists once a scene was
    /// rendered into it (`render_scene` with no `out`).
    ///
    /// # Panics
    /// If no scene was rendered into this frame's own HDR target yet.
    pub fn hdr(&self) -> &RenderTarget {
        self.hdr
            .get()
            .expect("render_scene(…, None, …) makes the HDR target first")
    }
    /// The G-buffer (albedo+specular, normal+emissive, depth).
    pub fn gbuffer(&self) -> &RenderTarget {
        &self.gbuffer
    }
    /// The G-buffer's depth attachment (a 2D texture, or a 2D array when layered), to
    /// share with a target that forward passes draw into.
    pub fn depth(&self) -> &Attachment {
        self.gbuffer.depth().expect("made with depth")
    }
    /// The pixel size.
    pub fn size(&self) -> (u32, u32) {
        self.size
    }
    /// How many render targets this resolution has allocated (1 or 2).
    pub fn allocated(&self) -> usize {
        1 + self.hdr.get().is_some() as usize
    }
}
