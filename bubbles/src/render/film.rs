//! The physical mode's draining soap film: its parameters (per bubble, from the scene
//! file) and the parts of it that depend on time, reduced in f64 on the CPU so the
//! shader only sees bounded values (the profile itself: `shaders/bubbles/common/film_thickness.glsl`).

use crate::physics::noise::{snoise, NoiseVariant};
use glam::Vec3;
use std::f64::consts::TAU;

/// How a bubble's film is shaped and drains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilmSettings {
    /// Thickness at the top when the bubble is new, nm.
    pub top_nm: f32,
    /// Thickness at the bottom when the bubble is new, nm.
    pub bottom_nm: f32,
    /// Relative depth of the swirling bands, 0 ..= 1.
    pub swirl: f32,
    /// Drainage time scale, seconds: the film is 1/√2 as thick after `drain_s`.
    pub drain_s: f32,
}

impl Default for FilmSettings {
    /// A young bubble: first-order colours at the top, pastel high orders at the bottom,
    /// turning black from the top after several minutes.
    fn default() -> Self {
        FilmSettings {
            top_nm: 180.0,
            bottom_nm: 900.0,
            swirl: 0.35,
            drain_s: 120.0,
        }
    }
}

/// The swirl fields' turning rates, radians per second (near the bottom, near the top).
pub const SWIRL_RATES: [f64; 2] = [0.07, 0.19];
/// Below this a film turns black (the shader's `BLACK_FILM_NM`).
pub const BLACK_FILM_NM: f32 = 30.0;
/// The black film's thickness (`NEWTON_BLACK_NM`).
pub const NEWTON_BLACK_NM: f32 = 6.0;
/// The swirl noise's frequency on the unit sphere (`SWIRL_FREQUENCY`).
pub const SWIRL_FREQUENCY: f32 = 1.7;

impl FilmSettings {
    /// The factor the whole film has thinned by at `time` seconds: 1 / √(1 + t / drain_s),
    /// the t^(−1/2) law of a draining vertical film (1 at t = 0, → 0, never negative).
    pub fn thinning(&self, time: f64) -> f32 {
        let t = time.max(0.0) / (self.drain_s as f64).max(1e-6);
        (1.0 / (1.0 + t).sqrt()) as f32
    }

    /// The swirl fields' angles at `time`, each reduced to [0, 2π) in f64 (a rotation by
    /// a reduced angle is the same rotation, so the pattern moves continuously).
    pub fn swirl_angles(&self, time: f64, seed: u32) -> [f64; 2] {
        // Bubbles turn their films at slightly different rates.
        let k = 1.0 + 0.1 * ((seed % 7) as f64 - 3.0) / 3.0;
        SWIRL_RATES.map(|w| (w * k * time).rem_euclid(TAU))
    }

    /// The swirl fields' turns at `time`, as the shader takes them (`SwirlTurns`): the
    /// cosine and sine of each angle, `[cos a, sin a, cos b, sin b]`, taken here in f64
    /// once a frame rather than by every pixel (on llvmpipe its four sines and cosines
    /// were about a twentieth of the bubbles' pass).
    pub fn swirl_turns(&self, time: f64, seed: u32) -> [f32; 4] {
        let [a, b] = self.swirl_angles(time, seed);
        [a.cos(), a.sin(), b.cos(), b.sin()].map(|v| v as f32)
    }
}

/// The thickness the shader computes at the bubble-local unit point `q`
/// (`shaders/bubbles/common/film_thickness.glsl`, operation by operation in f32; the tests
/// compare the two), given this frame's thinning and swirl turns
/// ([`FilmSettings::swirl_turns`]).
pub fn thickness_nm(
    f: &FilmSettings,
    q: Vec3,
    thinning: f32,
    turns: [f32; 4],
    offset: Vec3,
    variant: NoiseVariant,
) -> f32 {
    let turned =
        |q: Vec3, (c, s): (f32, f32)| Vec3::new(c * q.x + s * q.z, q.y, -s * q.x + c * q.z);
    let angles = [(turns[0], turns[1]), (turns[2], turns[3])];
    let h = (q.y * 0.5 + 0.5).clamp(0.0, 1.0);
    let (top, bottom) = (f.top_nm.max(1.0), f.bottom_nm.max(1.0));
    let mut d = bottom * (top / bottom).powf(h);
    let noise = |p: Vec3| snoise(p.to_array(), variant);
    let low = noise(turned(q, angles[0]) * SWIRL_FREQUENCY + offset);
    let high =
        noise(turned(q, angles[1]) * SWIRL_FREQUENCY + Vec3::new(offset.y, offset.z, offset.x));
    d *= (1.0 + f.swirl * (low + (high - low) * h)).max(0.0);
    d *= thinning;
    let t = ((d - (BLACK_FILM_NM - 4.0)) / 4.0).clamp(0.0, 1.0);
    let step = t * t * (3.0 - 2.0 * t);
    NEWTON_BLACK_NM + (d - NEWTON_BLACK_NM) * step
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_follows_the_drainage_law_and_stays_bounded() {
        let f = FilmSettings::default();
        assert_eq!(f.thinning(0.0), 1.0);
        assert!((f.thinning(f.drain_s as f64) - 0.5f32.sqrt()).abs() < 1e-6);
        assert!((f.thinning(3.0 * f.drain_s as f64) - 0.5).abs() < 1e-6);
        for t in [1e9, 1e15, f64::MAX] {
            let k = f.thinning(t);
            assert!(k.is_finite() && (0.0..1e-3).contains(&k), "{t}: {k}");
        }
    }

    #[test]
    fn the_film_is_thin_at_the_top_thick_at_the_bottom_and_turns_black() {
        let f = FilmSettings {
            swirl: 0.0,
            ..Default::default()
        };
        let at = |y: f32, thinning| {
            let q = Vec3::new((1.0 - y * y).sqrt(), y, 0.0);
            thickness_nm(
                &f,
                q,
                thinning,
                [1.0, 0.0, 1.0, 0.0],
                Vec3::ZERO,
                NoiseVariant::WebglNoise,
            )
        };
        assert!((at(1.0, 1.0) - f.top_nm).abs() < 1e-3);
        assert!((at(-1.0, 1.0) - f.bottom_nm).abs() < 1e-2);
        assert!(at(0.5, 1.0) < at(0.0, 1.0) && at(0.0, 1.0) < at(-0.5, 1.0));
        // Drained to a tenth: the top (18 nm) is black film, the bottom is not.
        assert_eq!(at(1.0, 0.1), NEWTON_BLACK_NM);
        assert!(at(-1.0, 0.1) > 80.0);
    }

    #[test]
    fn swirl_angles_are_reduced_and_continuous() {
        let f = FilmSettings::default();
        for t in [0.0, 1.0, 1e3, 1e6, 1e9] {
            let [a, b] = f.swirl_angles(t, 3);
            assert!((0.0..TAU).contains(&a) && (0.0..TAU).contains(&b));
            // One frame later the rotation has moved by a tiny angle (modulo 2π).
            let [a2, _] = f.swirl_angles(t + 1.0 / 60.0, 3);
            let step = (a2 - a).rem_euclid(TAU);
            assert!(step < 0.01, "{t}: {a} -> {a2}");
            // The turns the shader takes are the angles' cosines and sines.
            let [ca, sa, cb, sb] = f.swirl_turns(t, 3);
            assert!((ca - a.cos() as f32).abs() < 1e-7 && (sa - a.sin() as f32).abs() < 1e-7);
            assert!((cb * cb + sb * sb - 1.0).abs() < 1e-6, "{t}: a rotation");
        }
    }
}
