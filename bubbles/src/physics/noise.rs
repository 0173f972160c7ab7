//! The CPU reference of `shaders/bubbles/common/simplex_noise.glsl`: McEwan's 3D simplex noise,
//! both variants, following the GLSL operation by operation in `f32`.
//!
//! The exact order matters: in float32 the literal `0.142857142857` for 1/7 and the
//! rounding of each product decide which of the 49 gradients a corner gets at cell
//! edges, so an `f64` port with exact constants computes a (slightly) different
//! function. Dot products are summed left to right, as Mesa does.

// The long literals are the shader's, digit for digit: their f32 rounding is part of
// the function.
#![allow(clippy::excessive_precision)]

use std::fmt;
use std::str::FromStr;

/// Which constants of the noise function. One name table (`FromStr`), read by the
/// command line and, through `serde(try_from)`, by scene files.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Deserialize)]
#[serde(try_from = "String")]
pub enum NoiseVariant {
    /// The current upstream function: permutation (34x + 10)x, r² = 0.5, scale 105.
    #[default]
    WebglNoise,
    /// The function the 2014 report used: (34x + 1)x, r² = 0.6, scale 42.
    McEwan2011,
}

impl TryFrom<String> for NoiseVariant {
    type Error = String;
    fn try_from(s: String) -> Result<Self, String> {
        s.parse()
    }
}

impl NoiseVariant {
    /// The value of `SNOISE_VARIANT` in the shader.
    pub fn define(self) -> u32 {
        match self {
            NoiseVariant::WebglNoise => 0,
            NoiseVariant::McEwan2011 => 1,
        }
    }

    /// (permutation addend, kernel radius², output scale).
    fn constants(self) -> (f32, f32, f32) {
        match self {
            NoiseVariant::WebglNoise => (10.0, 0.5, 105.0),
            NoiseVariant::McEwan2011 => (1.0, 0.6, 42.0),
        }
    }

    /// The names accepted on the command line and in scene files.
    pub const NAMES: [&'static str; 2] = ["webgl-noise", "mcewan2011"];
}

impl fmt::Display for NoiseVariant {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(Self::NAMES[*self as usize])
    }
}

impl FromStr for NoiseVariant {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "webgl-noise" => Ok(NoiseVariant::WebglNoise),
            "mcewan2011" => Ok(NoiseVariant::McEwan2011),
            _ => Err(format!(
                "unknown noise '{}' (expected webgl-noise or mcewan2011)",
                framework::input_file::excerpt(s)
            )),
        }
    }
}

type V3 = [f32; 3];
type V4 = [f32; 4];

fn mod289(x: f32) -> f32 {
    x - (x * (1.0 / 289.0)).floor() * 289.0
}

fn permute(x: V4, add: f32) -> V4 {
    x.map(|x| mod289((x * 34.0 + add) * x))
}

fn dot3(a: V3, b: V3) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn step(edge: f32, x: f32) -> f32 {
    if x < edge {
        0.0
    } else {
        1.0
    }
}

/// The simplex around `v`: the offsets of `v` from its four corners, and the corners'
/// gradients (the shader's `snoise_corners`).
fn corners(v: V3, variant: NoiseVariant) -> ([V3; 4], [V3; 4]) {
    let (add, _, _) = variant.constants();
    const F3: f32 = 1.0 / 3.0;
    const G3: f32 = 1.0 / 6.0;

    let s = dot3(v, [F3; 3]);
    let cell = v.map(|c| (c + s).floor());
    let u = dot3(cell, [G3; 3]);
    let d0: V3 = std::array::from_fn(|k| v[k] - cell[k] + u);

    // ge = step(d0.yzx, d0.xyz); lt = 1 - ge.
    let ge: V3 = [step(d0[1], d0[0]), step(d0[2], d0[1]), step(d0[0], d0[2])];
    let lt: V3 = ge.map(|g| 1.0 - g);
    // o1 = min(ge.xyz, lt.zxy); o2 = max(ge.xyz, lt.zxy).
    let lt_zxy = [lt[2], lt[0], lt[1]];
    let o1: V3 = std::array::from_fn(|k| ge[k].min(lt_zxy[k]));
    let o2: V3 = std::array::from_fn(|k| ge[k].max(lt_zxy[k]));

    let d1: V3 = std::array::from_fn(|k| d0[k] - o1[k] + G3);
    let (d2, d3): (V3, V3) = match variant {
        // The 2011 file: x2 = x0 - i2 + 2.0 * C.xxx; x3 = x0 - 1. + 3.0 * C.xxx.
        NoiseVariant::McEwan2011 => (
            std::array::from_fn(|k| d0[k] - o2[k] + 2.0 * G3),
            d0.map(|c| c - 1.0 + 3.0 * G3),
        ),
        // Upstream now: x2 = x0 - i2 + C.yyy; x3 = x0 - D.yyy.
        NoiseVariant::WebglNoise => (
            std::array::from_fn(|k| d0[k] - o2[k] + F3),
            d0.map(|c| c - 0.5),
        ),
    };

    let cell = cell.map(mod289);
    let corner = |k: usize| -> V4 { [0.0, o1[k], o2[k], 1.0] };
    let add4 = |a: V4, s: f32, b: V4| -> V4 { std::array::from_fn(|i| a[i] + s + b[i]) };
    let h0 = permute(corner(2).map(|c| cell[2] + c), add);
    let h1 = permute(add4(h0, cell[1], corner(1)), add);
    let h = permute(add4(h1, cell[0], corner(0)), add);

    const ONE_SEVENTH: f32 = 0.142857142857;
    let j = h.map(|h| h - 49.0 * (h * ONE_SEVENTH * ONE_SEVENTH).floor());
    let gx_ = j.map(|j| (j * ONE_SEVENTH).floor());
    let gy_: V4 = std::array::from_fn(|i| (j[i] - 7.0 * gx_[i]).floor());
    let a = 2.0 * ONE_SEVENTH;
    let b = 0.5 * ONE_SEVENTH - 1.0;
    let mut gx = gx_.map(|x| x * a + b);
    let mut gy = gy_.map(|y| y * a + b);
    let gz: V4 = std::array::from_fn(|i| 1.0 - gx[i].abs() - gy[i].abs());
    for i in 0..4 {
        let fold = -step(gz[i], 0.0);
        let sx = gx[i].floor() * 2.0 + 1.0;
        let sy = gy[i].floor() * 2.0 + 1.0;
        gx[i] += sx * fold;
        gy[i] += sy * fold;
    }
    let g: [V3; 4] = std::array::from_fn(|i| [gx[i], gy[i], gz[i]]);
    let norm: V4 = std::array::from_fn(|i| 1.79284291400159 - 0.85373472095314 * dot3(g[i], g[i]));
    let g: [V3; 4] = std::array::from_fn(|i| g[i].map(|c| c * norm[i]));
    ([d0, d1, d2, d3], g)
}

/// Each corner's falloff t = max(r² - |d|², 0) and ramp g . d.
fn falloffs_and_ramps(d: &[V3; 4], g: &[V3; 4], radius2: f32) -> (V4, V4) {
    let t: V4 = std::array::from_fn(|i| (radius2 - dot3(d[i], d[i])).max(0.0));
    let ramps: V4 = std::array::from_fn(|i| dot3(g[i], d[i]));
    (t, ramps)
}

/// `snoise(v)` of the given variant, as the shader computes it.
pub fn snoise(v: V3, variant: NoiseVariant) -> f32 {
    let (_, radius2, scale) = variant.constants();
    let (d, g) = corners(v, variant);
    let (t, ramps) = falloffs_and_ramps(&d, &g, radius2);
    let w4 = t.map(|t| {
        let w = t * t;
        w * w
    });
    scale * (w4[0] * ramps[0] + w4[1] * ramps[1] + w4[2] * ramps[2] + w4[3] * ramps[3])
}

/// `snoise(v)` and its gradient, as the shader's `snoise_gradient` computes them: the
/// derivative of each corner's t⁴ (g . d) is t⁴ g - 8 t³ (g . d) d.
pub fn snoise_gradient(v: V3, variant: NoiseVariant) -> (f32, V3) {
    let (_, radius2, scale) = variant.constants();
    let (d, g) = corners(v, variant);
    let (t, ramps) = falloffs_and_ramps(&d, &g, radius2);
    let t4 = t.map(|t| (t * t) * (t * t));
    let slopes: V4 = std::array::from_fn(|i| -8.0 * (t[i] * t[i]) * t[i] * ramps[i]);
    let gradient = std::array::from_fn(|k| {
        let mut sum = 0.0;
        for i in 0..4 {
            sum += t4[i] * g[i][k];
        }
        for i in 0..4 {
            sum += slopes[i] * d[i][k];
        }
        scale * sum
    });
    let value = scale * (t4[0] * ramps[0] + t4[1] * ramps[1] + t4[2] * ramps[2] + t4[3] * ramps[3]);
    (value, gradient)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gradient_is_the_noise_s_derivative() {
        // Central differences of the f32 function, step 1e-3: the rounding (1e-7 / 1e-3)
        // and the truncation (the falloff's third derivative times 1e-6) both stay near
        // 1e-3 of the gradient's scale (a few units). The 2011 variant jumps where a
        // corner's falloff is cut off at the simplex's faces (r² = 0.6 reaches past them);
        // a difference across a jump is no derivative, so there only the points whose
        // differences stay smooth are compared: nearly all of them.
        for (variant, smooth_share) in [
            (NoiseVariant::WebglNoise, 1.0),
            (NoiseVariant::McEwan2011, 0.97),
        ] {
            let (mut worst, mut compared, mut total) = (0.0f32, 0, 0);
            for i in 0..4000 {
                let t = i as f32 * 0.0173;
                let v = [t.sin() * 3.3, t * 0.41 - 2.0, (t * 1.3).cos() * 2.9];
                let (value, gradient) = snoise_gradient(v, variant);
                assert_eq!(
                    value,
                    snoise(v, variant),
                    "{variant}: the same value at {v:?}"
                );
                for k in 0..3 {
                    let h = 1e-3f32;
                    let at = |s: f32| {
                        let mut p = v;
                        p[k] += s * h;
                        snoise(p, variant)
                    };
                    let (lo, hi) = ((at(0.0) - at(-1.0)) / h, (at(1.0) - at(0.0)) / h);
                    total += 1;
                    if (hi - lo).abs() > 0.05 {
                        continue; // a jump between the samples
                    }
                    compared += 1;
                    worst = worst.max(((lo + hi) / 2.0 - gradient[k]).abs());
                }
            }
            println!("{variant}: |gradient - central difference| <= {worst:.2e} at {compared} of {total}");
            assert!(worst < 0.02, "{variant}: the gradient is off by {worst}");
            assert!(
                compared as f32 >= smooth_share * total as f32,
                "{variant}: {compared} of {total}"
            );
        }
    }

    #[test]
    fn stays_in_range_and_spans_it() {
        for variant in [NoiseVariant::WebglNoise, NoiseVariant::McEwan2011] {
            let mut lo = f32::MAX;
            let mut hi = f32::MIN;
            for i in 0..20000 {
                let t = i as f32 * 0.0137;
                let v = [t.sin() * 7.3, t * 0.91, (t * 1.7).cos() * 5.1];
                let n = snoise(v, variant);
                assert!(n.is_finite(), "{variant} at {v:?}: {n}");
                lo = lo.min(n);
                hi = hi.max(n);
            }
            assert!(lo >= -1.1 && hi <= 1.1, "{variant}: {lo}..{hi}");
            assert!(
                lo < -0.5 && hi > 0.5,
                "{variant} spans its range: {lo}..{hi}"
            );
        }
    }

    #[test]
    fn webgl_noise_is_continuous_and_2011_is_not_quite() {
        // Largest jump between points 1e-4 apart along a line through many cells.
        let jump = |variant| {
            let mut worst = 0.0f32;
            let mut prev = snoise([0.0, 0.3, 0.7], variant);
            for i in 1..200_000 {
                let t = i as f32 * 1e-4;
                let n = snoise([t, 0.3 + t * 0.37, 0.7 - t * 0.11], variant);
                assert!(n.is_finite(), "{variant} at {t}: {n}");
                worst = worst.max((n - prev).abs());
                prev = n;
            }
            worst
        };
        let smooth = jump(NoiseVariant::WebglNoise);
        assert!(smooth < 5e-3, "webgl-noise jumps by {smooth}");
        let rough = jump(NoiseVariant::McEwan2011);
        assert!(
            rough > smooth,
            "the 2011 kernel radius 0.6 reaches past the simplex: {rough} vs {smooth}"
        );
    }

    #[test]
    fn periodic_along_the_diagonal() {
        // Shifting by 144.5·(1,1,1) moves the lattice by 289 in each axis: the same noise.
        for variant in [NoiseVariant::WebglNoise, NoiseVariant::McEwan2011] {
            for i in 0..100 {
                let v = [i as f32 * 0.173, 1.0 - i as f32 * 0.05, 0.3 * i as f32];
                let a = snoise(v, variant);
                let b = snoise(v.map(|c| c + 144.5), variant);
                assert!((a - b).abs() < 2e-4, "{variant} at {v:?}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn names_parse() {
        for name in NoiseVariant::NAMES {
            assert_eq!(name.parse::<NoiseVariant>().unwrap().to_string(), name);
        }
        assert!("perlin".parse::<NoiseVariant>().is_err());
    }
}
