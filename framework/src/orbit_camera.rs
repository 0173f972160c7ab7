//! The model viewer's turntable camera: dragging orbits a target (yaw about world +Y,
//! pitch within ±89°), the wheel dollies toward it, a middle-button drag pans it.
//!
//! The target is always `distance` ahead of the camera, so the camera node is all the
//! state the scene sees: each update finds the target from the node as it is (the app
//! may have re-centred the world on the eye meanwhile: it moves the node and the world
//! together, which leaves the target where it was), then puts the node back `distance`
//! behind it.

use crate::scene::{NodeId, World};
use glam::{Quat, Vec2, Vec3};

/// Input the orbit camera reads each frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct OrbitInput {
    /// Mouse movement in pixels while the left or right button is held.
    pub rotate: Vec2,
    /// Mouse movement in pixels while the middle button is held.
    pub pan: Vec2,
    /// Wheel steps toward the target (negative: away).
    pub dolly: f32,
}

/// Orbit state of a camera node.
#[derive(Clone, Copy, Debug)]
pub struct OrbitCamera {
    /// The camera node it moves.
    pub node: NodeId,
    /// Radians about world +Y.
    pub yaw: f32,
    /// Radians about the camera's X, within ±89°.
    pub pitch: f32,
    /// From the camera to the target, world units.
    pub distance: f32,
    /// Radians per pixel of drag.
    pub sensitivity: f32,
}

/// The nearest and farthest a dolly goes.
const DISTANCE_RANGE: (f32, f32) = (0.05, 1.0e4);
/// How much one wheel step dollies: the distance times e^-0.1 per step toward.
const DOLLY_PER_STEP: f32 = 0.1;
/// Pan per pixel, in units of the distance (so a drag moves the view alike at any zoom).
const PAN_PER_PIXEL: f32 = 0.0015;

impl OrbitCamera {
    /// Orbits the point `distance` ahead of the node as it is now.
    pub fn new(world: &World, node: NodeId, distance: f32) -> Self {
        let front = world.node(node).transform().front();
        OrbitCamera {
            node,
            yaw: (-front.x).atan2(-front.z),
            pitch: front.y.clamp(-1.0, 1.0).asin(),
            distance: sanitised(distance),
            sensitivity: 0.005,
        }
    }

    fn rotation(&self) -> Quat {
        Quat::from_rotation_y(self.yaw) * Quat::from_rotation_x(self.pitch)
    }

    /// The target, in the node's parent space.
    pub fn target(&self, world: &World) -> Vec3 {
        world.node(self.node).transform().translation
            + self.rotation() * Vec3::NEG_Z * self.distance
    }

    /// Turns, dollies and pans by one frame's input.
    pub fn update(&mut self, world: &mut World, input: &OrbitInput) {
        let mut target = self.target(world);
        let old = self.rotation();
        target += (old * Vec3::X * -input.pan.x + old * Vec3::Y * input.pan.y)
            * (self.distance * PAN_PER_PIXEL);
        let limit = 89f32.to_radians();
        self.yaw -= input.rotate.x * self.sensitivity;
        self.pitch = (self.pitch - input.rotate.y * self.sensitivity).clamp(-limit, limit);
        self.distance = sanitised(self.distance * (-DOLLY_PER_STEP * input.dolly).exp());
        let rotation = self.rotation();
        let t = world.transform_mut(self.node);
        t.set_rotation(rotation);
        t.set_translation(target + rotation * Vec3::Z * self.distance);
    }
}

/// The distance within the range (an infinite one the farthest, a NaN the nearest).
fn sanitised(distance: f32) -> f32 {
    if distance.is_nan() {
        DISTANCE_RANGE.0
    } else {
        distance.clamp(DISTANCE_RANGE.0, DISTANCE_RANGE.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Camera;

    fn setup() -> (World, NodeId) {
        let mut world = World::new();
        let root = world.root();
        let camera = world.add_camera("camera", root, Camera::perspective(1.0, 1.5, 0.1, 100.0));
        world
            .transform_mut(camera)
            .set_translation(Vec3::new(0.0, 2.0, 6.0))
            .look_at(Vec3::new(0.0, -0.5, -6.0), Vec3::Y);
        (world, camera)
    }

    #[test]
    fn orbiting_keeps_the_target_ahead_at_its_distance() {
        let (mut world, node) = setup();
        let mut orbit = OrbitCamera::new(&world, node, 6.0);
        let target = orbit.target(&world);
        for rotate in [
            Vec2::new(120.0, 0.0),
            Vec2::new(-40.0, 35.0),
            Vec2::new(0.0, -900.0),
        ] {
            orbit.update(
                &mut world,
                &OrbitInput {
                    rotate,
                    ..Default::default()
                },
            );
            let t = world.node(node).transform();
            assert!(
                (orbit.target(&world) - target).length() < 1e-4,
                "the target stays"
            );
            assert!(
                ((t.translation - target).length() - 6.0).abs() < 1e-4,
                "at its distance"
            );
            let towards = (target - t.translation).normalize();
            assert!(t.front().dot(towards) > 0.99999, "looking at it");
        }
        assert!(
            orbit.pitch.abs() <= 89f32.to_radians() + 1e-6,
            "never over the pole"
        );
    }

    #[test]
    fn the_wheel_dollies_and_the_middle_button_pans() {
        let (mut world, node) = setup();
        let mut orbit = OrbitCamera::new(&world, node, 6.0);
        let target = orbit.target(&world);
        orbit.update(
            &mut world,
            &OrbitInput {
                dolly: 5.0,
                ..Default::default()
            },
        );
        assert!((orbit.distance - 6.0 * (-0.5f32).exp()).abs() < 1e-4);
        assert!(
            (orbit.target(&world) - target).length() < 1e-4,
            "a dolly keeps the target"
        );
        let before = world.node(node).transform().translation;
        orbit.update(
            &mut world,
            &OrbitInput {
                pan: Vec2::new(100.0, 0.0),
                ..Default::default()
            },
        );
        let moved = world.node(node).transform().translation - before;
        let target_moved = orbit.target(&world) - target;
        assert!(
            (moved - target_moved).length() < 1e-4,
            "a pan moves both alike"
        );
        assert!(
            moved.length() > 0.1 && moved.y.abs() < 1e-4,
            "sideways: {moved}"
        );
        orbit.update(
            &mut world,
            &OrbitInput {
                dolly: f32::INFINITY,
                ..Default::default()
            },
        );
        assert_eq!(
            orbit.distance, DISTANCE_RANGE.0,
            "clamped, never zero or NaN"
        );
        let bad = OrbitCamera::new(&world, node, f32::NAN);
        assert_eq!(bad.distance, DISTANCE_RANGE.0);
    }
}
