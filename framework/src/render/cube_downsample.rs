//! The mip levels of some faces of three cube maps of one size at once: one draw a face
//! and level writes all three (`shaders/cube_downsample.fs`), where
//! [`CubeMap::generate_face_mipmaps`] blits each map on its own. Made for a reflection
//! probe's lookup maps ([`super::LookupMaps`]): three blits a face and level cost a
//! capture more than the rest of its lookup maps (on llvmpipe each blit is a pass).

use super::{ClearAction, Draw, Renderer};
use crate::resources::{
    Attachment, CubeFace, CubeMap, DepthAttachment, Pipeline, RenderState, RenderTarget,
    RenderTargetDesc, ShaderProgram, Uniforms,
};
use crate::{Gl, Result};
use std::rc::Rc;

/// The down-sampling pass's pipeline.
pub struct CubeDownsample {
    pipeline: Rc<Pipeline>,
}

/// Three cube maps of one size and, for each face and level below the first, a target
/// attaching that level of all three.
pub struct DownsampleTargets {
    maps: [Rc<CubeMap>; 3],
    /// `[face][level - 1]`.
    levels: Vec<Vec<RenderTarget>>,
}

impl DownsampleTargets {
    /// The targets of `maps`, which must be mipmapped and of one size.
    pub fn new(gl: &Gl, maps: [Rc<CubeMap>; 3]) -> Result<Self> {
        let levels = CubeFace::ALL
            .iter()
            .map(|&face| {
                (1..maps[0].levels())
                    .map(|level| {
                        RenderTarget::new(
                            gl,
                            RenderTargetDesc {
                                name: format!(
                                    "cube {} face {} level {level}",
                                    maps[0].size(),
                                    face.label()
                                ),
                                colors: maps
                                    .iter()
                                    .map(|m| Attachment::CubeFaceLevel(m.clone(), face, level))
                                    .collect(),
                                depth: DepthAttachment::None,
                            },
                        )
                    })
                    .collect::<Result<Vec<_>>>()
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(DownsampleTargets { maps, levels })
    }
}

impl CubeDownsample {
    /// Loads the pass's program from `shader_dir`.
    pub fn new(gl: &Gl, shader_dir: &crate::SourceDir) -> Result<Self> {
        let program = ShaderProgram::load(gl, shader_dir, "cube_downsample", "")?;
        let pipeline = Pipeline::new(Rc::new(program), RenderState::fullscreen(), "");
        Ok(CubeDownsample { pipeline })
    }

    /// Rebuilds levels 1.. of `faces` of the three maps of `targets` from their level 0.
    pub fn run(
        &self,
        r: &mut Renderer,
        targets: &DownsampleTargets,
        faces: &[CubeFace],
    ) -> Result<()> {
        let levels = targets.maps[0].levels();
        for level in 1..levels {
            let mut u = Uniforms::new();
            u.set("SourceLevel", (level - 1) as f32);
            u.set("Source0", targets.maps[0].clone())
                .set("Source1", targets.maps[1].clone())
                .set("Source2", targets.maps[2].clone())
                .set("Size", (targets.maps[0].size() >> level).max(1) as f32);
            for &face in faces {
                u.set("Face", face.index() as i32);
                r.begin_pass(
                    &targets.levels[face.index()][level as usize - 1],
                    ClearAction::LOAD,
                );
                r.apply_pipeline(&self.pipeline);
                r.apply_uniforms(&u);
                r.draw(Draw::fullscreen())?;
                r.end_pass();
            }
        }
        Ok(())
    }
}
