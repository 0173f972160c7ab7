//! A capture that keeps its G-buffer between captures, so a face whose geometry did not
//! change is re-lit or only re-composited on it.

use super::CubeCapture;
use crate::render::{ClearAction, DeferredRenderer, LayeredStages, LayeredViews, Renderer, Views};
use crate::resources::{
    Attachment, CubeFace, CubeMap, DepthAttachment, RenderTarget, RenderTargetDesc, TextureFormat,
};
use crate::scene::{NodeId, World};
use crate::Result;
use glam::Vec3;
use std::rc::Rc;

/// How much of a face's capture a relightable capture redoes, least first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Refresh {
    /// The composite and what is drawn after it (its geometry and lights unchanged).
    Composite,
    /// The composite, which lights it, on the kept G-buffer (its geometry unchanged).
    Relight,
    /// Everything, G-buffer first.
    Full,
}

impl CubeCapture {
    /// A mipmapped cube map captured layered (only: [`CaptureMode::Layered`]) with its
    /// own G-buffer, kept from one capture to the next for [`CubeCapture::capture_stages`].
    /// Costs a layered G-buffer of its size (16 bytes a texel, six layers) besides the
    /// cube map.
    pub fn relightable(
        deferred: &mut DeferredRenderer,
        size: u32,
        format: TextureFormat,
    ) -> Result<Self> {
        let gl = deferred.gl().clone();
        let cube = Rc::new(CubeMap::empty_mipmapped(&gl, size, format)?);
        let mut capture = Self::around(&gl, cube, None, true)?;
        let kept = deferred.kept_layered_frame(size, size)?;
        let target = RenderTarget::new(
            &gl,
            RenderTargetDesc {
                name: format!("cube {size} layered, kept G-buffer"),
                colors: vec![Attachment::CubeLayered(capture.cube.clone())],
                depth: DepthAttachment::Shared(kept.depth().clone()),
            },
        )?;
        capture.kept = Some(kept);
        *capture.layered.borrow_mut() = Some(target);
        Ok(capture)
    }

    /// Whether this capture keeps its G-buffer ([`CubeCapture::relightable`]).
    pub fn is_relightable(&self) -> bool {
        self.kept.is_some()
    }

    /// Captures each face of `faces` redoing what its [`Refresh`] says on the kept
    /// G-buffer of a relightable capture, then calls `after` with
    /// all their views (forward passes are drawn again into every face captured, since the
    /// composite rewrote it). A face gets the image a full capture would give, provided
    /// what its refresh skips is unchanged since that face's last capture: the caller's
    /// invalidation decides (e.g. a face that only a light's change reaches is re-lit).
    #[allow(clippy::too_many_arguments)]
    pub fn capture_stages(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
        world: &World,
        (eye, near, far): (Vec3, f32, f32),
        exclude: &[NodeId],
        faces: &[(CubeFace, Refresh)],
        after: &mut dyn FnMut(&mut Renderer, Views),
    ) -> Result<()> {
        let Some(kept) = &self.kept else {
            return Err(crate::Error::Invalid {
                what: "cube capture".into(),
                reason: "capture_stages needs a relightable capture (CubeCapture::relightable)"
                    .into(),
            });
        };
        if faces.is_empty() {
            return Ok(());
        }
        let at_least = |least: Refresh| {
            let chosen: Vec<CubeFace> = faces
                .iter()
                .filter(|&&(_, refresh)| refresh >= least)
                .map(|&(f, _)| f)
                .collect();
            LayeredViews::cube(eye, &chosen, near, far)
        };
        let (geometry, lighting, composite) = (
            at_least(Refresh::Full),
            at_least(Refresh::Relight),
            at_least(Refresh::Composite),
        );
        let target = self.layered.borrow();
        let target = target.as_ref().expect("made with the capture");
        let stages = LayeredStages {
            geometry: &geometry,
            lighting: &lighting,
            composite: &composite,
            lookup: self.lookup.as_ref().map(|l| &l.layered),
        };
        deferred.render_layered_stages(r, world, stages, exclude, kept, target)?;
        // The forward passes into the radiance alone (dual-source blending allows one
        // draw buffer).
        r.begin_pass(target, ClearAction::LOAD);
        after(r, Views::Layered(&composite));
        r.end_pass();
        let captured: Vec<CubeFace> = faces.iter().map(|&(f, _)| f).collect();
        self.generate_face_mipmaps(deferred, r, &captured)
    }
}
