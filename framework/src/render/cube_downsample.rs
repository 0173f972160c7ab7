//! The mip levels of some faces of up to four cube maps of one size at once: one
//! layered draw a level writes every face asked for, of every map
//! (`shaders/framework/cube_downsample.fs`, one instance a face). Made for a reflection probe —
//! its radiance and its lookup maps ([`super::LookupMaps`]) — where
//! [`CubeMap::generate_face_mipmaps`] blits each map, face and level on its own: on
//! llvmpipe each blit or draw into a small target is a pass with its own set-up, and a
//! probe's 64² faces had 72 of them a capture (four maps, six faces, six levels), about
//! as much time as the capture's draws. Now six.

use super::{ClearAction, Draw, LayeredViews, Renderer, Views};
use crate::resources::{
    Attachment, CubeFace, CubeMap, DepthAttachment, Pipeline, RenderState, RenderTarget,
    RenderTargetDesc, ShaderProgram, Uniforms,
};
use crate::{Error, Gl, Result};
use glam::Vec3;
use std::rc::Rc;

/// The most maps one pass writes (the shader's outputs).
pub const MAX_DOWNSAMPLED_MAPS: usize = 4;

/// The down-sampling pass's pipeline: `None` where the driver lacks
/// `GL_ARB_shader_viewport_layer_array` (a vertex shader cannot pick the layer), and
/// each map's faces are then blitted level by level instead
/// ([`CubeMap::generate_face_mipmaps`]: the same box filter, a pass a face and level).
pub struct CubeDownsample {
    pipeline: Option<Rc<Pipeline>>,
}

/// Up to [`MAX_DOWNSAMPLED_MAPS`] mipmapped cube maps of one size and, for each level
/// below the first, a layered target attaching that level of all of them.
pub struct DownsampleTargets {
    maps: Vec<Rc<CubeMap>>,
    /// `[level - 1]`.
    levels: Vec<RenderTarget>,
}

impl DownsampleTargets {
    /// The targets of `maps`: 1 to [`MAX_DOWNSAMPLED_MAPS`] mipmapped cube maps of one
    /// size.
    pub fn new(gl: &Gl, maps: Vec<Rc<CubeMap>>) -> Result<Self> {
        let invalid = |reason: String| Error::Invalid {
            what: "cube-map down-sampling".into(),
            reason,
        };
        let Some(first) = maps.first() else {
            return Err(invalid("no maps".into()));
        };
        if maps.len() > MAX_DOWNSAMPLED_MAPS {
            return Err(invalid(format!(
                "{} maps; one pass writes at most {MAX_DOWNSAMPLED_MAPS}",
                maps.len()
            )));
        }
        if let Some(m) = maps
            .iter()
            .find(|m| m.size() != first.size() || m.levels() != first.levels())
        {
            return Err(invalid(format!(
                "maps of {}² ({} levels) and {}² ({} levels): one size, one chain",
                first.size(),
                first.levels(),
                m.size(),
                m.levels()
            )));
        }
        let levels = (1..first.levels())
            .map(|level| {
                RenderTarget::new(
                    gl,
                    RenderTargetDesc {
                        name: format!("cube {} level {level}, layered", first.size()),
                        colors: maps
                            .iter()
                            .map(|m| Attachment::CubeLevelLayered(m.clone(), level))
                            .collect(),
                        depth: DepthAttachment::None,
                    },
                )
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(DownsampleTargets { maps, levels })
    }
}

impl CubeDownsample {
    /// Loads the pass's program from `shader_dir`, where the driver can run it.
    pub fn new(gl: &Gl, shader_dir: &crate::SourceDir) -> Result<Self> {
        use glow::HasContext;
        if !gl
            .supported_extensions()
            .contains("GL_ARB_shader_viewport_layer_array")
        {
            return Ok(CubeDownsample { pipeline: None });
        }
        let program =
            ShaderProgram::load_fullscreen(gl, shader_dir, "framework/cube_downsample", "")?;
        let pipeline = Pipeline::new(Rc::new(program), RenderState::fullscreen(), "");
        Ok(CubeDownsample {
            pipeline: Some(pipeline),
        })
    }

    /// Whether levels are made in one layered draw a level (else by blits).
    pub fn is_layered(&self) -> bool {
        self.pipeline.is_some()
    }

    /// Rebuilds levels 1.. of `faces` of every map of `targets` from their level 0,
    /// one layered draw a level (a face not in `faces` keeps its levels).
    pub fn run(
        &self,
        r: &mut Renderer,
        targets: &DownsampleTargets,
        faces: &[CubeFace],
    ) -> Result<()> {
        if faces.is_empty() {
            return Ok(());
        }
        let Some(pipeline) = &self.pipeline else {
            for map in &targets.maps {
                map.generate_face_mipmaps(faces)?;
            }
            return Ok(());
        };
        // Only each view's layer is read (the shader needs no camera).
        let views = LayeredViews::cube(Vec3::ZERO, faces, 0.5, 1.0);
        let mut u = Uniforms::new();
        for (k, map) in targets.maps.iter().enumerate() {
            u.set(&format!("Source{k}"), map.clone());
        }
        u.set("Maps", targets.maps.len() as i32);
        for (below, target) in targets.levels.iter().enumerate() {
            let level = below as u32 + 1;
            u.set("SourceLevel", (level - 1) as f32)
                .set("Size", (targets.maps[0].size() >> level).max(1) as f32);
            r.begin_pass(target, ClearAction::LOAD);
            r.apply_pipeline(pipeline);
            r.apply_uniforms(&u);
            r.draw(Draw::vertices(3, Views::Layered(&views)))?;
            r.end_pass();
        }
        Ok(())
    }
}
