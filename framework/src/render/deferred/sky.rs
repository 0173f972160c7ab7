//! The procedural sky the deferred composite draws where nothing was drawn, and the
//! colour of its ambient light.

use glam::Vec3;

/// The procedural sky: a gradient from ground to horizon to zenith, and a sun.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sky {
    /// Linear radiance straight up.
    pub zenith: Vec3,
    /// At the horizon.
    pub horizon: Vec3,
    /// Below the horizon.
    pub ground: Vec3,
    /// Unit direction toward the sun.
    pub sun_direction: Vec3,
    /// The sun disc's radiance.
    pub sun_color: Vec3,
}

impl Default for Sky {
    fn default() -> Self {
        Sky {
            zenith: Vec3::new(0.18, 0.35, 0.85),
            horizon: Vec3::new(0.75, 0.82, 0.95),
            ground: Vec3::new(0.22, 0.2, 0.18),
            sun_direction: Vec3::new(0.4, 0.6, -0.7).normalize(),
            sun_color: Vec3::new(40.0, 36.0, 30.0),
        }
    }
}
