//! The surface a capture's lights lit, kept with it: what the lamp correction of a
//! stale face looks up.

use super::{face_targets, CubeCapture};
use crate::render::DownsampleTargets;
use crate::resources::{
    Attachment, CubeMap, DepthAttachment, RenderTarget, RenderTargetDesc, TextureFormat,
};
use crate::{Gl, Result};
use std::rc::Rc;

/// The surface a capture's point lights lit, one cube map each, mipmapped with the
/// capture (`shaders/framework/deferred_composite.fs`, `LOOKUP_MAPS`). Sky texels are zero in all
/// three, so a mip level averages the surface alone.
pub struct LookupMaps {
    /// RGBA8: albedo, and specular strength in alpha.
    pub albedo: Rc<CubeMap>,
    /// RGBA16F: the world normal, and a coverage of 1 in alpha.
    pub normal: Rc<CubeMap>,
    /// RGBA16F: the radiance without the point lights (ambient, emissive, sky), and in
    /// alpha the distance from the capture's centre times the coverage.
    pub unlit: Rc<CubeMap>,
}

/// The lookup maps and the targets that composite into the radiance and them: one per
/// face (six passes) and one layered.
pub(super) struct Lookup {
    pub(super) maps: LookupMaps,
    pub(super) faces: Vec<RenderTarget>,
    pub(super) layered: RenderTarget,
}

impl CubeCapture {
    /// This capture with [`LookupMaps`] (any kind of capture: six passes, layered,
    /// relightable): every capture also writes the surface its lights lit. Costs 20
    /// bytes a texel more (and their mip levels); mipmapped like the radiance.
    pub fn with_lookup_maps(mut self, gl: &Gl) -> Result<Self> {
        let size = self.cube.size();
        let map = |format| {
            if self.mips.is_some() {
                CubeMap::empty_mipmapped(gl, size, format).map(Rc::new)
            } else {
                CubeMap::empty(gl, size, format).map(Rc::new)
            }
        };
        let maps = LookupMaps {
            albedo: map(TextureFormat::Rgba8)?,
            normal: map(TextureFormat::Rgba16F)?,
            unlit: map(TextureFormat::Rgba16F)?,
        };
        // The composite is a full-screen pass: its targets need no depth.
        let all = [&self.cube, &maps.albedo, &maps.normal, &maps.unlit];
        let faces = face_targets(gl, &all, DepthAttachment::None, " and lookup maps")?;
        let layered = RenderTarget::new(
            gl,
            RenderTargetDesc {
                name: format!("cube {size} layered and lookup maps"),
                colors: all
                    .iter()
                    .map(|&c| Attachment::CubeLayered(c.clone()))
                    .collect(),
                depth: DepthAttachment::None,
            },
        )?;
        if self.mips.is_some() {
            let all = all.iter().map(|&m| m.clone()).collect();
            self.mips = Some(DownsampleTargets::new(gl, all)?);
        }
        self.lookup = Some(Lookup {
            maps,
            faces,
            layered,
        });
        Ok(self)
    }

    /// The lookup maps, if it has them ([`CubeCapture::with_lookup_maps`]).
    pub fn lookup_maps(&self) -> Option<&LookupMaps> {
        self.lookup.as_ref().map(|l| &l.maps)
    }
}
