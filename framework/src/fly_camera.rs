//! The course assignments' fly camera: WASD moves, Q/E down/up, Shift runs, dragging
//! with a mouse button held turns (yaw about world +Y, pitch about the camera's X).

use crate::scene::{NodeId, World};
use glam::{Quat, Vec3};

/// Input the fly camera reads each frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct FlyInput {
    /// Movement in the camera's frame: x right, y up, z backward (−z is forward).
    pub movement: Vec3,
    /// Mouse movement in pixels while a button is held.
    pub look: glam::Vec2,
    /// Run (faster movement).
    pub fast: bool,
}

/// Yaw/pitch state of a camera node.
#[derive(Clone, Copy, Debug)]
pub struct FlyCamera {
    /// The camera node it moves.
    pub node: NodeId,
    /// Radians about world +Y.
    pub yaw: f32,
    /// Radians about the camera's X, within ±89°.
    pub pitch: f32,
    /// Units per second.
    pub speed: f32,
    /// Radians per pixel.
    pub sensitivity: f32,
}

impl FlyCamera {
    /// Takes yaw and pitch from the node's current orientation.
    pub fn new(world: &World, node: NodeId) -> Self {
        let front = world.node(node).transform().front();
        FlyCamera {
            node,
            yaw: (-front.x).atan2(-front.z),
            pitch: front.y.clamp(-1.0, 1.0).asin(),
            speed: 3.0,
            sensitivity: 0.004,
        }
    }

    /// Moves and turns the camera by one frame of `dt` seconds.
    pub fn update(&mut self, world: &mut World, input: &FlyInput, dt: f32) {
        let limit = 89f32.to_radians();
        self.yaw -= input.look.x * self.sensitivity;
        self.pitch = (self.pitch - input.look.y * self.sensitivity).clamp(-limit, limit);
        let rotation = Quat::from_rotation_y(self.yaw) * Quat::from_rotation_x(self.pitch);
        let speed = self.speed * if input.fast { 4.0 } else { 1.0 };
        let t = world.transform_mut(self.node);
        t.set_rotation(rotation);
        t.translate(rotation * input.movement * speed * dt);
    }
}
