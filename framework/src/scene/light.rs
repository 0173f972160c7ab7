//! Point lights.

use glam::Vec3;

/// A point light at its node's world position.
///
/// Radiance falls off as `intensity · colour · w(d/radius) / (1 + d²)` where
/// `w(x) = (1 − x⁴)²` clamped to 0 beyond `radius`: inverse-square-like near the light
/// and exactly zero at the radius, so a light's screen rectangle bounds its work.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Linear RGB colour.
    pub color: Vec3,
    /// Scale on the colour.
    pub intensity: f32,
    /// Distance at which the light's contribution reaches zero.
    pub radius: f32,
}

impl Default for Light {
    fn default() -> Self {
        Light {
            color: Vec3::ONE,
            intensity: 1.0,
            radius: 10.0,
        }
    }
}

impl Light {
    /// The falloff factor at distance `d` (the CPU twin of the shader's).
    pub fn attenuation(&self, d: f32) -> f32 {
        let x = (d / self.radius).clamp(0.0, 1.0);
        let w = (1.0 - x.powi(4)).max(0.0);
        w * w / (1.0 + d * d)
    }
}
