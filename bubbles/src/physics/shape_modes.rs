//! The physical mode's shape: a soap bubble oscillating in its lowest shape modes, where
//! the report's modes wobble by noise (`shaders/bubbles/common/wobble.glsl`).
//!
//! A soap film weighs next to nothing; what it moves when it deforms is the air inside
//! and out, and what pulls it back is its surface tension, on two faces. For a massless
//! film of tension 2σ between air of density ρ inside and out, the mode of degree l
//! (spherical harmonics Y_l^m; l = 0 would change the volume, l = 1 moves the bubble)
//! oscillates at
//!
//!   ω_l² = 2σ (l − 1) l (l + 1) (l + 2) / (ρ R³ (2l + 1))
//!
//! — Lamb's drop formula with the inertia of both airs and the film's double tension
//! (U. Kornek, F. Müller, K. Harth, A. Hahn, S. Ganesan, L. Tobiska and R. Stannarius,
//! *Oscillations of soap bubbles*, New Journal of Physics 12, 073031, 2010). With
//! σ = 0.025 N/m (soap solution) and ρ = 1.2 kg/m³ a bubble of 5 cm oscillates at
//! 6.4 Hz in its l = 2 mode; the courtyard's bubbles, a metre across (scene units are
//! metres), take seconds, as giant bubbles do.
//!
//! Each mode l = 2, 3, 4 is two standing waves, `c cos(ω_l t + φ) P_l(q · a)` about
//! axes a of the bubble's own (a zonal harmonic about any axis lies in the degree-l
//! space, so the shape is a sum of true modes), with equal energy in each mode: a
//! mode's surface energy grows as (l − 1)(l + 2) times its amplitude squared, so its
//! amplitude goes as 1 / √((l − 1)(l + 2)). The six amplitudes sum to the bubble's
//! `wobble_amplitude`, and |P_l| ≤ 1, so the surface stays within the reach the shell
//! and the bounds already allow for.

use glam::{Vec3, Vec4};
use std::f64::consts::TAU;

/// The film's surface tension, N/m (one face; a film has two).
pub const SURFACE_TENSION: f64 = 0.025;
/// Air's density, kg/m³.
pub const AIR_DENSITY: f64 = 1.2;
/// The standing waves the shape is made of: two each of degree 2, 3 and 4, in this
/// order (the shader's `ShapeModes[k]` is of degree `2 + k / 2`).
pub const WAVES: usize = 6;

/// The angular frequency, rad/s, of the degree-`l` mode of a bubble of `radius` metres.
pub fn angular_frequency(l: u32, radius: f64) -> f64 {
    let l = l as f64;
    let stiffness = 2.0 * SURFACE_TENSION * (l - 1.0) * l * (l + 1.0) * (l + 2.0);
    (stiffness / (AIR_DENSITY * radius.powi(3) * (2.0 * l + 1.0))).sqrt()
}

/// The degree of wave `k`.
pub fn degree(k: usize) -> u32 {
    2 + (k / 2) as u32
}

/// Legendre polynomial P_l(s) and its derivative, for l = 2, 3, 4.
pub fn legendre(l: u32, s: f32) -> (f32, f32) {
    let s2 = s * s;
    match l {
        2 => (1.5 * s2 - 0.5, 3.0 * s),
        3 => ((2.5 * s2 - 1.5) * s, 7.5 * s2 - 1.5),
        _ => ((4.375 * s2 - 3.75) * s2 + 0.375, (17.5 * s2 - 7.5) * s),
    }
}

/// One bubble's waves: their axes and phases, from its seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeModes {
    axes: [Vec3; WAVES],
    phases: [f64; WAVES],
}

impl ShapeModes {
    /// The waves of the bubble with noise seed `seed`; `unit(k)` is its k-th number in
    /// [0, 1) (the bubble's own hash, `render/bubble.rs`).
    pub fn new(unit: impl Fn(u64) -> f64) -> Self {
        let axes = std::array::from_fn(|k| {
            // Uniform on the sphere: z uniform in [-1, 1], the azimuth uniform.
            let z = 2.0 * unit(20 + 3 * k as u64) - 1.0;
            let azimuth = TAU * unit(21 + 3 * k as u64);
            let r = (1.0 - z * z).max(0.0).sqrt();
            Vec3::new(
                (r * azimuth.cos()) as f32,
                (r * azimuth.sin()) as f32,
                z as f32,
            )
        });
        let phases = std::array::from_fn(|k| TAU * unit(22 + 3 * k as u64));
        ShapeModes { axes, phases }
    }

    /// Each wave's axis (xyz) and signed amplitude now (w), in radii, for a bubble of
    /// `radius` metres whose six amplitudes sum to `amplitude` — the shader's
    /// `ShapeModes`. The phase is reduced in f64, so late times stay exact.
    pub fn at(&self, time: f64, radius: f32, amplitude: f32) -> [Vec4; WAVES] {
        let weight = |l: u32| 1.0 / (((l - 1) * (l + 2)) as f32).sqrt();
        let total: f32 = (0..WAVES).map(|k| weight(degree(k))).sum();
        std::array::from_fn(|k| {
            let l = degree(k);
            let omega = angular_frequency(l, radius.max(1e-6) as f64);
            let phase = (omega * time + self.phases[k]).rem_euclid(TAU);
            let a = amplitude * weight(l) / total;
            self.axes[k].extend(a * phase.cos() as f32)
        })
    }
}

/// The surface's offset along the unit direction `q`, in radii, for waves `w`
/// (`ShapeModes::at`): the CPU twin of `modal_offset` in wobble.glsl.
pub fn offset(w: &[Vec4; WAVES], q: Vec3) -> f32 {
    (0..WAVES)
        .map(|k| w[k].w * legendre(degree(k), q.dot(w[k].truncate())).0)
        .sum()
}

/// The gradient of the offset as a function of the point (its tangential part is what
/// turns the normal): the twin of `modal_gradient`.
pub fn gradient(w: &[Vec4; WAVES], q: Vec3) -> Vec3 {
    (0..WAVES)
        .map(|k| {
            let axis = w[k].truncate();
            w[k].w * legendre(degree(k), q.dot(axis)).1 * axis
        })
        .sum()
}

/// The outward unit normal of the surface `q (1 + offset(q))` at direction `q`.
pub fn normal(w: &[Vec4; WAVES], q: Vec3) -> Vec3 {
    let g = gradient(w, q);
    (q - (g - q * q.dot(g)) / (1.0 + offset(w, q))).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn waves(seed: u64, time: f64) -> [Vec4; WAVES] {
        let unit = |k: u64| {
            let x = (seed * 1000 + k).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 11;
            x as f64 / (1u64 << 53) as f64
        };
        ShapeModes::new(unit).at(time, 0.8, 0.04)
    }

    fn directions(n: usize) -> impl Iterator<Item = Vec3> {
        // A Fibonacci lattice: near-uniform points on the sphere.
        (0..n).map(move |i| {
            let z = 1.0 - (2.0 * i as f32 + 1.0) / n as f32;
            let azimuth = i as f32 * 2.399_963;
            let r = (1.0 - z * z).sqrt();
            Vec3::new(r * azimuth.cos(), r * azimuth.sin(), z)
        })
    }

    #[test]
    fn frequencies_follow_the_soap_bubble_formula() {
        // 5 cm: ω² = 2·0.025·24 / (1.2 · 1.25e-4 · 5) = 1600, 6.37 Hz.
        let f = angular_frequency(2, 0.05) / TAU;
        assert!((f - 6.366).abs() < 0.01, "{f}");
        // Higher modes are faster; a bubble twice the size is 2^1.5 times slower.
        assert!(angular_frequency(3, 0.5) > angular_frequency(2, 0.5));
        let ratio = angular_frequency(2, 0.5) / angular_frequency(2, 1.0);
        assert!((ratio - 2f64.powf(1.5)).abs() < 1e-9);
    }

    #[test]
    fn the_shape_keeps_its_volume_its_place_and_its_reach() {
        for (seed, time) in [(1, 0.0), (2, 3.7), (3, 1e7)] {
            let w = waves(seed, time);
            let n = 20_000;
            let (mut mean, mut moment, mut largest) = (0.0, Vec3::ZERO, 0.0f32);
            for q in directions(n) {
                let f = offset(&w, q);
                mean += f / n as f32;
                moment += q * f / n as f32;
                largest = largest.max(f.abs());
            }
            // No l = 0 (volume) or l = 1 (a shift) in it: only the lattice's error.
            assert!(
                mean.abs() < 2e-4 && moment.length() < 2e-4,
                "{mean} {moment}"
            );
            assert!(largest <= 0.04 && largest > 0.004, "{largest}");
        }
    }

    #[test]
    fn the_normal_is_the_surfaces_by_finite_differences() {
        let w = waves(7, 2.0);
        let point = |q: Vec3| q * (1.0 + offset(&w, q));
        let mut worst = 0.0f32;
        for q in directions(500) {
            let t = q.any_orthonormal_vector();
            let b = q.cross(t);
            let h = 1e-3;
            let along = |v: Vec3| point((q + v * h).normalize()) - point((q - v * h).normalize());
            let numeric = along(t).cross(along(b)).normalize();
            worst = worst.max(numeric.angle_between(normal(&w, q)));
        }
        assert!(worst < 2e-3, "{worst} rad");
    }
}
