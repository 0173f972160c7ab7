//! A camera as the renderer needs it: view and projection matrices and the eye position.
//! Made from a camera node, or directly (the six 90° cameras of a cube capture).

use crate::resources::{AutoInputs, CubeFace};
use crate::scene::{Frustum, NodeId, World};
use glam::{Mat4, Vec3};

/// View (world → view space), projection (view → clip) and the eye in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraView {
    /// World → view.
    pub view: Mat4,
    /// View → clip.
    pub projection: Mat4,
    /// The eye, in world space.
    pub position: Vec3,
}

impl CameraView {
    /// The view of camera node `id` (its view matrix is its inverse world matrix).
    /// Returns `None` if `id` is not a camera.
    pub fn from_camera(world: &World, id: NodeId) -> Option<Self> {
        let camera = world.camera(id)?;
        let m = world.world_matrix(id);
        Some(CameraView {
            view: m.inverse(),
            projection: camera.projection_matrix(),
            position: m.w_axis.truncate(),
        })
    }

    /// A perspective view from `eye` toward `target`.
    pub fn look_at(
        eye: Vec3,
        target: Vec3,
        up: Vec3,
        fov_y: f32,
        aspect: f32,
        near: f32,
        far: f32,
    ) -> Self {
        CameraView {
            view: Mat4::look_at_rh(eye, target, up),
            projection: crate::depth::perspective(fov_y, aspect, near, far),
            position: eye,
        }
    }

    /// The 90° square view that renders `face` of a cube map centred at `eye` in the
    /// texel layout GL samples (see [`CubeFace`]).
    pub fn cube_face(eye: Vec3, face: CubeFace, near: f32, far: f32) -> Self {
        Self::look_at(
            eye,
            eye + face.direction(),
            face.up(),
            std::f32::consts::FRAC_PI_2,
            1.0,
            near,
            far,
        )
    }

    /// `projection · view`.
    pub fn view_projection(&self) -> Mat4 {
        self.projection * self.view
    }

    /// What automatic uniforms are computed from, for a node with world matrix `world`.
    pub fn auto_inputs(&self, world: Mat4) -> AutoInputs {
        AutoInputs {
            world,
            view: self.view,
            projection: self.projection,
            eye: self.position,
        }
    }

    /// The world-space frustum.
    pub fn frustum(&self) -> Frustum {
        Frustum::from_matrix(self.view_projection())
    }
}
