//! Dynamic cube maps: the scene rendered six times with 90° cameras from one point,
//! each composite written straight into one face (a render target with that face
//! attached) — what the 2014 report did by hand.

use super::{CameraView, DeferredRenderer, Renderer};
use crate::resources::{Attachment, CubeFace, CubeMap, DepthAttachment, RenderTarget, RenderTargetDesc, TextureFormat};
use crate::scene::{NodeId, World};
use crate::{Gl, Result};
use glam::Vec3;
use std::rc::Rc;

/// A renderable cube map and one render target per face.
pub struct CubeCapture {
    cube: Rc<CubeMap>,
    faces: Vec<RenderTarget>,
}

impl CubeCapture {
    /// A cube map of `size`² faces in `format` (RGBA16F keeps reflections in HDR).
    pub fn new(gl: &Gl, size: u32, format: TextureFormat) -> Result<Self> {
        let cube = Rc::new(CubeMap::empty(gl, size, format)?);
        let faces = CubeFace::ALL
            .iter()
            .map(|&face| {
                RenderTarget::new(
                    gl,
                    RenderTargetDesc {
                        name: format!("cube {size} face {}", face.label()),
                        colors: vec![Attachment::CubeFace(cube.clone(), face)],
                        depth: DepthAttachment::None,
                    },
                )
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(CubeCapture { cube, faces })
    }

    /// The cube map, to sample.
    pub fn cube_map(&self) -> &Rc<CubeMap> {
        &self.cube
    }

    /// The render target of one face (e.g. to read it back).
    pub fn face_target(&self, face: CubeFace) -> &RenderTarget {
        &self.faces[face.index()]
    }

    /// Renders the faces in `faces` from `eye`, leaving out `exclude` (a bubble must not
    /// see itself).
    #[allow(clippy::too_many_arguments)]
    pub fn capture_faces(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
        world: &World,
        eye: Vec3,
        near: f32,
        far: f32,
        exclude: &[NodeId],
        faces: &[CubeFace],
    ) -> Result<()> {
        for &face in faces {
            let view = CameraView::cube_face(eye, face, near, far);
            deferred.render_scene(r, world, &view, exclude, Some(&self.faces[face.index()]), (0, 0))?;
        }
        Ok(())
    }

    /// Renders all six faces.
    #[allow(clippy::too_many_arguments)]
    pub fn capture(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
        world: &World,
        eye: Vec3,
        near: f32,
        far: f32,
        exclude: &[NodeId],
    ) -> Result<()> {
        self.capture_faces(deferred, r, world, eye, near, far, exclude, &CubeFace::ALL)
    }
}
