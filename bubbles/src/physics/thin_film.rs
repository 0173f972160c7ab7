//! Thin-film interference of a soap film, the physics behind the colour gradient (the
//! report's figure 2, which was painted by hand).
//!
//! A free soap film (refractive index 1.33) in air reflects light from both of its
//! faces; the two waves interfere with a phase difference δ = 4π·n·d·cos θ₁ / λ. The
//! Airy reflectance of the film, summing all internal reflections, is
//!
//! R = (r₀₁² + r₁₂² + 2 r₀₁ r₁₂ cos δ) / (1 + r₀₁² r₁₂² + 2 r₀₁ r₁₂ cos δ)
//!
//! with the Fresnel amplitude coefficients r of each face, for s and p polarisation
//! (averaged: unpolarised light). The colour is R(λ) integrated over the visible
//! spectrum (5 nm steps) against the CIE 1931 2° observer under D65, normalised so a
//! perfect white reflector has Y = 1, then converted to linear sRGB.

use crate::physics::spectrum::{samples, xyz_to_linear_srgb, Sample};
use glam::Vec3;
use std::f64::consts::PI;

/// Refractive index of a soap film (water with surfactant).
pub const FILM_INDEX: f64 = 1.33;

/// Airy reflectance of a film of `index` and `thickness_nm` in air, at wavelength
/// `wavelength_nm` and incidence angle with cosine `cos_incidence`, unpolarised.
pub fn reflectance(thickness_nm: f64, wavelength_nm: f64, cos_incidence: f64, index: f64) -> f64 {
    let [rs, rp] = polarised_reflectance(thickness_nm, wavelength_nm, cos_incidence, index);
    0.5 * (rs + rp)
}

/// The Airy reflectance for s and p polarisation, `[Rs, Rp]` (the closed form of the
/// sum over all internal reflections, not its first terms).
pub fn polarised_reflectance(
    thickness_nm: f64,
    wavelength_nm: f64,
    cos_incidence: f64,
    index: f64,
) -> [f64; 2] {
    // Exactly grazing light (cos 0) is the limit R → 1; keep clear of the 0/0 there.
    let cos0 = cos_incidence.clamp(1e-6, 1.0);
    let sin0 = (1.0 - cos0 * cos0).sqrt();
    let sin1 = sin0 / index;
    let cos1 = (1.0 - sin1 * sin1).sqrt();
    let delta = 4.0 * PI * index * thickness_nm * cos1 / wavelength_nm;
    // The film is the same medium on both sides (air), so r12 = −r01 for each
    // polarisation.
    let rs = (cos0 - index * cos1) / (cos0 + index * cos1);
    let rp = (index * cos0 - cos1) / (index * cos0 + cos1);
    let airy = |r01: f64| {
        let r12 = -r01;
        let c = 2.0 * r01 * r12 * delta.cos();
        (r01 * r01 + r12 * r12 + c) / (1.0 + r01 * r01 * r12 * r12 + c)
    };
    [airy(rs), airy(rp)]
}

/// Integrates the film's reflectance spectrum into linear sRGB.
pub struct FilmColour {
    samples: Vec<Sample>,
    white_y: f64,
}

impl Default for FilmColour {
    fn default() -> Self {
        Self::new()
    }
}

impl FilmColour {
    /// Loads the CIE tables.
    pub fn new() -> Self {
        let samples = samples();
        let white_y = samples.iter().map(|s| s.d65 * s.cmf[1]).sum();
        FilmColour { samples, white_y }
    }

    /// CIE XYZ of the light reflected by a film of `thickness_nm` under D65 (Y of a
    /// perfect white reflector = 1).
    pub fn xyz(&self, thickness_nm: f64, cos_incidence: f64) -> [f64; 3] {
        let mut xyz = [0.0; 3];
        for s in &self.samples {
            let r = reflectance(thickness_nm, s.wavelength, cos_incidence, FILM_INDEX);
            for (k, v) in xyz.iter_mut().enumerate() {
                *v += r * s.d65 * s.cmf[k];
            }
        }
        xyz.map(|v| v / self.white_y)
    }

    /// CIE XYZ of a perfect reflector (R = 1 at every wavelength) under D65 (Y = 1).
    pub fn white_xyz(&self) -> [f64; 3] {
        let mut xyz = [0.0; 3];
        for s in &self.samples {
            for (k, v) in xyz.iter_mut().enumerate() {
                *v += s.d65 * s.cmf[k];
            }
        }
        xyz.map(|v| v / self.white_y)
    }

    /// Linear sRGB of the reflected light (may have small negative components outside
    /// the sRGB gamut).
    pub fn linear_srgb(&self, thickness_nm: f64, cos_incidence: f64) -> Vec3 {
        xyz_to_linear_srgb(self.xyz(thickness_nm, cos_incidence))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflectance_limits() {
        // No film, no reflection.
        assert_eq!(reflectance(0.0, 550.0, 1.0, FILM_INDEX), 0.0);
        // Quarter-wave film at normal incidence: the maximum 4r²/(1+r²)², r = 0.33/2.33.
        let r: f64 = 0.33 / 2.33;
        let max = (2.0 * r / (1.0 + r * r)).powi(2);
        let quarter = 550.0 / (4.0 * FILM_INDEX);
        assert!((reflectance(quarter, 550.0, 1.0, FILM_INDEX) - max).abs() < 1e-12);
        // Half-wave film: the two reflections cancel.
        assert!(reflectance(2.0 * quarter, 550.0, 1.0, FILM_INDEX) < 1e-12);
        // Grazing incidence reflects (almost) everything.
        assert!(reflectance(300.0, 550.0, 1e-4, FILM_INDEX) > 0.99);
        for d in [0.0, 50.0, 333.0, 1200.0] {
            for c in [0.0, 0.3, 1.0] {
                let r = reflectance(d, 480.0, c, FILM_INDEX);
                assert!((0.0..=1.0).contains(&r), "{d} {c}: {r}");
            }
        }
    }
}
