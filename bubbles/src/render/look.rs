//! The constants of the bubble shading (`shaders/bubbles/bubble.fs` explains each formula).
//! Chosen by eye against the report's figures and photographs of soap bubbles, with
//! the film thicknesses of real bubbles (a few hundred nanometres).

use framework::ShaderProgram;
use glam::Vec2;

/// Shading constants shared by all bubbles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Look {
    /// c: alpha at grazing angles (the rim).
    pub alpha_rim: f32,
    /// Alpha where the surface faces the eye (the clear middle).
    pub alpha_centre: f32,
    /// γ in f(x) = (c − alpha_centre)·x^γ.
    pub alpha_power: f32,
    /// Film thickness (nm) at the rim and facing the eye, for the radial component.
    pub radial_thickness: Vec2,
    /// Film thickness (nm) at noise −1 and +1, for the noise component.
    pub noise_thickness: Vec2,
    /// Frequency of the colour noise on the unit sphere.
    pub colour_noise_frequency: f32,
    /// Weight of the reflection in the final mode.
    pub reflection_weight: f32,
    /// Weight of the film colour added in the final mode.
    pub film_weight: f32,
    /// How much the film colour tints the reflection (0 none, 1 fully).
    pub film_tint: f32,
}

impl Default for Look {
    fn default() -> Self {
        Look {
            alpha_rim: 0.8,
            alpha_centre: 0.08,
            alpha_power: 1.5,
            radial_thickness: Vec2::new(230.0, 620.0),
            noise_thickness: Vec2::new(200.0, 900.0),
            colour_noise_frequency: 1.6,
            reflection_weight: 1.0,
            film_weight: 0.35,
            film_tint: 0.7,
        }
    }
}

impl Look {
    /// Sets the constants on the bubble program.
    pub fn apply(&self, program: &ShaderProgram) {
        program.set_uniform("AlphaRim", self.alpha_rim);
        program.set_uniform("AlphaCentre", self.alpha_centre);
        program.set_uniform("AlphaPower", self.alpha_power);
        program.set_uniform("RadialThickness", self.radial_thickness);
        program.set_uniform("NoiseThickness", self.noise_thickness);
        program.set_uniform("ColourNoiseFrequency", self.colour_noise_frequency);
        program.set_uniform("ReflectionWeight", self.reflection_weight);
        program.set_uniform("FilmWeight", self.film_weight);
        program.set_uniform("FilmTint", self.film_tint);
    }
}
