//! RenderChimp's transform semantics.
//!
//! A node's local matrix is `T · R · S` (scale first, then rotate, then translate), so
//! a point `p` in the node's frame lands at `T(R(S p))` in its parent's frame.
//! * `translate(v)` moves the node by `v` **in the parent's frame** (not along its own
//!   axes); `rotate_x/y/z(a)` rotate about the **parent's** axes through the node's
//!   origin; `scale(v)` multiplies the scale.
//! * `set_*` replaces the component outright.
//! * The node's front is −Z: [`Transform::look_at`] turns −Z toward a target.

use glam::{Mat4, Quat, Vec3};

/// Translation, rotation and scale of a node relative to its parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// T.
    pub translation: Vec3,
    /// R.
    pub rotation: Quat,
    /// S.
    pub scale: Vec3,
}

impl Default for Transform {
    fn default() -> Self {
        Transform {
            translation: Vec3::ZERO,
            rotation: Quat::IDENTITY,
            scale: Vec3::ONE,
        }
    }
}

impl Transform {
    /// The local matrix `T · R · S`.
    pub fn matrix(&self) -> Mat4 {
        Mat4::from_scale_rotation_translation(self.scale, self.rotation, self.translation)
    }

    /// Moves by `v` in the parent's frame.
    pub fn translate(&mut self, v: Vec3) -> &mut Self {
        self.translation += v;
        self
    }
    /// Replaces the translation.
    pub fn set_translation(&mut self, v: Vec3) -> &mut Self {
        self.translation = v;
        self
    }
    /// Rotates by `angle` radians about the parent's X axis.
    pub fn rotate_x(&mut self, angle: f32) -> &mut Self {
        self.rotate(Quat::from_rotation_x(angle))
    }
    /// Rotates by `angle` radians about the parent's Y axis.
    pub fn rotate_y(&mut self, angle: f32) -> &mut Self {
        self.rotate(Quat::from_rotation_y(angle))
    }
    /// Rotates by `angle` radians about the parent's Z axis.
    pub fn rotate_z(&mut self, angle: f32) -> &mut Self {
        self.rotate(Quat::from_rotation_z(angle))
    }
    /// Applies `q` after the current rotation (about the parent's axes).
    pub fn rotate(&mut self, q: Quat) -> &mut Self {
        self.rotation = (q * self.rotation).normalize();
        self
    }
    /// Replaces the rotation.
    pub fn set_rotation(&mut self, q: Quat) -> &mut Self {
        self.rotation = q;
        self
    }
    /// Multiplies the scale component-wise.
    pub fn scale(&mut self, s: Vec3) -> &mut Self {
        self.scale *= s;
        self
    }
    /// Replaces the scale.
    pub fn set_scale(&mut self, s: Vec3) -> &mut Self {
        self.scale = s;
        self
    }

    /// Turns the node so its front (−Z) points at `target` (in the parent's frame) with
    /// its +Y as close to `up` as possible. Does nothing when `target` is the node's own
    /// position or `up` is parallel to the view direction.
    pub fn look_at(&mut self, target: Vec3, up: Vec3) -> &mut Self {
        let forward = target - self.translation;
        let right = forward.cross(up);
        if forward.length_squared() < 1e-12
            || right.length_squared() < 1e-12 * forward.length_squared()
        {
            return self;
        }
        let f = forward.normalize();
        let r = right.normalize();
        let u = r.cross(f);
        let basis = glam::Mat3::from_cols(r, u, -f);
        self.rotation = Quat::from_mat3(&basis).normalize();
        self
    }

    /// The node's front (−Z) in the parent's frame.
    pub fn front(&self) -> Vec3 {
        self.rotation * Vec3::NEG_Z
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-5
    }

    #[test]
    fn trs_order_scales_then_rotates_then_translates() {
        let mut t = Transform::default();
        t.set_scale(Vec3::new(2.0, 1.0, 1.0))
            .rotate_z(FRAC_PI_2)
            .set_translation(Vec3::new(0.0, 0.0, 5.0));
        let p = t.matrix().transform_point3(Vec3::X);
        // scale: (2,0,0); rotate 90° about Z: (0,2,0); translate: (0,2,5).
        assert!(close(p, Vec3::new(0.0, 2.0, 5.0)), "{p}");
    }

    #[test]
    fn translate_is_in_the_parent_frame_and_rotation_about_parent_axes() {
        let mut t = Transform::default();
        t.rotate_y(FRAC_PI_2).translate(Vec3::X);
        assert!(close(t.translation, Vec3::X));
        t.rotate_x(FRAC_PI_2);
        // Front was -Z; after Y 90° it is -X; rotating about the parent X leaves it -X.
        assert!(close(t.front(), Vec3::NEG_X), "{}", t.front());
    }

    #[test]
    fn look_at_points_front_at_target() {
        let mut t = Transform::default();
        t.set_translation(Vec3::new(1.0, 2.0, 3.0))
            .look_at(Vec3::new(4.0, 2.0, -1.0), Vec3::Y);
        assert!(close(t.front(), Vec3::new(3.0, 0.0, -4.0).normalize()));
        assert!((t.rotation * Vec3::Y).y > 0.99);
        let before = t.rotation;
        t.look_at(t.translation, Vec3::Y);
        assert_eq!(t.rotation, before, "degenerate look_at leaves the rotation");
    }
}
