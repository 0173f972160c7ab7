//! Cameras: perspective and orthographic projections (OpenGL clip space, depth −1..1),
//! and the view frustum for culling. A camera node looks down its local −Z.

use glam::{Mat4, Vec3, Vec4};

/// The projection of a camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// A perspective projection.
    Perspective {
        /// Vertical field of view in radians.
        fov_y: f32,
        /// Width / height.
        aspect: f32,
        /// Near plane distance (> 0).
        near: f32,
        /// Far plane distance (> near).
        far: f32,
    },
    /// An orthographic projection of a `width`×`height` box.
    Orthographic {
        /// Width of the view volume.
        width: f32,
        /// Height of the view volume.
        height: f32,
        /// Near plane.
        near: f32,
        /// Far plane.
        far: f32,
    },
}

/// A camera: its projection. Its view matrix is the inverse of its node's world matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The projection.
    pub projection: Projection,
}

impl Camera {
    /// A perspective camera.
    pub fn perspective(fov_y: f32, aspect: f32, near: f32, far: f32) -> Self {
        Camera {
            projection: Projection::Perspective {
                fov_y,
                aspect,
                near,
                far,
            },
        }
    }

    /// An orthographic camera.
    pub fn orthographic(width: f32, height: f32, near: f32, far: f32) -> Self {
        Camera {
            projection: Projection::Orthographic {
                width,
                height,
                near,
                far,
            },
        }
    }

    /// The projection matrix.
    pub fn projection_matrix(&self) -> Mat4 {
        match self.projection {
            Projection::Perspective {
                fov_y,
                aspect,
                near,
                far,
            } => crate::depth::perspective(fov_y, aspect, near, far),
            Projection::Orthographic {
                width,
                height,
                near,
                far,
            } => crate::depth::orthographic(width, height, near, far),
        }
    }

    /// Sets the aspect ratio of a perspective camera (after a resize).
    pub fn set_aspect(&mut self, new_aspect: f32) {
        if let Projection::Perspective { aspect, .. } = &mut self.projection {
            *aspect = new_aspect;
        }
    }

    /// Near and far distances.
    pub fn near_far(&self) -> (f32, f32) {
        match self.projection {
            Projection::Perspective { near, far, .. }
            | Projection::Orthographic { near, far, .. } => (near, far),
        }
    }
}

/// Six planes `n·p + d ≥ 0` inside, in world space, from a view-projection matrix.
#[derive(Clone, Copy, Debug)]
pub struct Frustum {
    planes: [Vec4; 6],
}

impl Frustum {
    /// The frustum of `view_projection` (Gribb–Hartmann plane extraction).
    pub fn from_matrix(view_projection: Mat4) -> Self {
        let m = view_projection;
        let rows = [m.row(0), m.row(1), m.row(2), m.row(3)];
        let mut planes = [
            rows[3] + rows[0],
            rows[3] - rows[0],
            rows[3] + rows[1],
            rows[3] - rows[1],
            // Clip depth is 0..w (reversed-Z, `depth.rs`): the far plane is
            // z ≥ 0, the near plane z ≤ w.
            rows[2],
            rows[3] - rows[2],
        ];
        for p in &mut planes {
            let len = p.truncate().length();
            if len > 0.0 {
                *p /= len;
            }
        }
        Frustum { planes }
    }

    /// Whether a sphere touches the frustum (conservative: may say yes near corners).
    pub fn intersects_sphere(&self, center: Vec3, radius: f32) -> bool {
        self.planes
            .iter()
            .all(|p| p.truncate().dot(center) + p.w >= -radius)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perspective_maps_near_to_one_and_far_to_zero() {
        let c = Camera::perspective(1.0, 1.5, 0.5, 50.0);
        let p = c.projection_matrix();
        let near = p.project_point3(Vec3::new(0.0, 0.0, -0.5));
        let far = p.project_point3(Vec3::new(0.0, 0.0, -50.0));
        // Reversed-Z (depth.rs).
        assert!(
            (near.z - 1.0).abs() < 1e-5 && far.z.abs() < 1e-4,
            "{near} {far}"
        );
        // The top edge of the view at distance 1 is tan(fov/2).
        let top = p.project_point3(Vec3::new(0.0, (0.5f32).tan(), -1.0));
        assert!((top.y - 1.0).abs() < 1e-5);
        let right = p.project_point3(Vec3::new(1.5 * (0.5f32).tan(), 0.0, -1.0));
        assert!((right.x - 1.0).abs() < 1e-5);
        assert!((p.inverse() * p - Mat4::IDENTITY).abs_diff_eq(Mat4::ZERO, 1e-5));
    }

    #[test]
    fn orthographic_is_a_box() {
        let c = Camera::orthographic(4.0, 2.0, 1.0, 11.0);
        let p = c.projection_matrix();
        // The far top-right corner: x and y at the edge, depth 0 (reversed-Z).
        let q = p.project_point3(Vec3::new(2.0, 1.0, -11.0));
        assert!((q - Vec3::new(1.0, 1.0, 0.0)).length() < 1e-5, "{q}");
        let n = p.project_point3(Vec3::new(-2.0, -1.0, -1.0));
        assert!((n - Vec3::new(-1.0, -1.0, 1.0)).length() < 1e-5, "{n}");
    }

    #[test]
    fn frustum_accepts_visible_spheres_only() {
        let c = Camera::perspective(1.0, 1.0, 0.1, 100.0);
        let f = Frustum::from_matrix(c.projection_matrix());
        assert!(f.intersects_sphere(Vec3::new(0.0, 0.0, -10.0), 1.0));
        assert!(!f.intersects_sphere(Vec3::new(0.0, 0.0, 10.0), 1.0));
        assert!(!f.intersects_sphere(Vec3::new(100.0, 0.0, -10.0), 1.0));
        assert!(
            f.intersects_sphere(Vec3::new(0.0, 0.0, 0.5), 1.0),
            "straddles the near plane"
        );
        assert!(!f.intersects_sphere(Vec3::new(0.0, 0.0, -200.0), 1.0));
    }
}
