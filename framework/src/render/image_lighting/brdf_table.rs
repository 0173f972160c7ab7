//! The split-sum table of image-based lighting: for a view angle and a roughness, the
//! GGX specular lobe's reflectance as `F0 · A + B` (Schlick's Fresnel split in two),
//! integrated once on the CPU and sampled by the light stages as a small 2D texture.
//!
//! The integral is the usual one of Karis's split sum (SIGGRAPH 2013 course, "Real
//! Shading in Unreal Engine 4"), here with the height-correlated Smith visibility
//! (Heitz 2014): for `n·v = μ` and perceptual roughness `ρ` (α = ρ²),
//! `A + B = ∫ D · V · (n·l) dl`, `B = ∫ (1 − v·h)⁵ D · V · (n·l) dl`, by importance
//! sampling the half vector from D over a Hammersley set. At ρ = 0 the lobe is a
//! mirror and `A + B = 1` exactly; `1 − (A + B)` is the energy a single scattering
//! loses, which the shader gives back (`shaders/framework/common/image_lighting.glsl`).

use glam::Vec3;

/// Texels along each axis: n·v across, roughness up.
pub const BRDF_TABLE_SIZE: usize = 32;
/// Half vectors a texel.
const SAMPLES: u32 = 1024;

/// The table, row-major with roughness rows: `(A, B)` at n·v = `(i + 0.5) / size`,
/// ρ = `j / (size − 1)` (the rows hold both ends, so ρ = 0 and 1 are exact).
pub fn brdf_table() -> Vec<[f32; 2]> {
    let n = BRDF_TABLE_SIZE;
    let mut out = Vec::with_capacity(n * n);
    for j in 0..n {
        let roughness = j as f32 / (n - 1) as f32;
        for i in 0..n {
            let n_dot_v = (i as f32 + 0.5) / n as f32;
            out.push(split_sum(n_dot_v, roughness));
        }
    }
    out
}

/// `(A, B)` at one view angle and perceptual roughness.
pub fn split_sum(n_dot_v: f32, roughness: f32) -> [f32; 2] {
    let alpha = roughness * roughness;
    let v = Vec3::new((1.0 - n_dot_v * n_dot_v).max(0.0).sqrt(), 0.0, n_dot_v);
    let (mut a, mut b) = (0.0f64, 0.0f64);
    for k in 0..SAMPLES {
        let h = ggx_half_vector(hammersley(k, SAMPLES), alpha);
        let v_dot_h = v.dot(h);
        let l = 2.0 * v_dot_h * h - v;
        let (n_dot_l, n_dot_h) = (l.z, h.z);
        if n_dot_l <= 0.0 || v_dot_h <= 0.0 {
            continue;
        }
        // D · V · (n·l) / pdf with pdf = D · (n·h) / (4 v·h): D cancels.
        let weight = visibility(n_dot_v, n_dot_l, alpha) * n_dot_l * 4.0 * v_dot_h / n_dot_h;
        let fresnel = (1.0 - v_dot_h).powi(5);
        a += ((1.0 - fresnel) * weight) as f64;
        b += (fresnel * weight) as f64;
    }
    [(a / SAMPLES as f64) as f32, (b / SAMPLES as f64) as f32]
}

/// Point `k` of an `n`-point Hammersley set in the unit square.
pub fn hammersley(k: u32, n: u32) -> (f32, f32) {
    (
        k as f32 / n as f32,
        k.reverse_bits() as f32 / 4_294_967_296.0,
    )
}

/// A half vector about +Z drawn from the GGX distribution of roughness `alpha` by the
/// point `xi` of the unit square.
pub fn ggx_half_vector(xi: (f32, f32), alpha: f32) -> Vec3 {
    let a2 = alpha * alpha;
    let phi = std::f32::consts::TAU * xi.0;
    let cos_theta = ((1.0 - xi.1) / (1.0 + (a2 - 1.0) * xi.1)).max(0.0).sqrt();
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    Vec3::new(sin_theta * phi.cos(), sin_theta * phi.sin(), cos_theta)
}

/// The height-correlated Smith visibility `G / (4 (n·v)(n·l))` of GGX.
pub fn visibility(n_dot_v: f32, n_dot_l: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let gv = n_dot_l * (n_dot_v * n_dot_v * (1.0 - a2) + a2).sqrt();
    let gl = n_dot_v * (n_dot_l * n_dot_l * (1.0 - a2) + a2).sqrt();
    0.5 / (gv + gl).max(1e-12)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mirror_reflects_everything() {
        for &mu in &[0.05, 0.3, 0.7, 1.0] {
            let [a, b] = split_sum(mu, 0.0);
            assert!((a + b - 1.0).abs() < 1e-5, "μ {mu}: {a} + {b}");
        }
    }

    #[test]
    fn a_rough_lobe_loses_energy_and_never_gains_it() {
        // Single scattering loses energy as the lobe widens (most at grazing angles):
        // what the multiple-scattering term puts back.
        let table = brdf_table();
        for j in 0..BRDF_TABLE_SIZE {
            for i in 0..BRDF_TABLE_SIZE {
                let [a, b] = table[j * BRDF_TABLE_SIZE + i];
                assert!(
                    a >= 0.0 && b >= 0.0 && a + b <= 1.0 + 1e-3,
                    "({i}, {j}): {a} {b}"
                );
            }
        }
        let rough = split_sum(0.5, 1.0);
        let smooth = split_sum(0.5, 0.3);
        assert!(rough[0] + rough[1] < smooth[0] + smooth[1]);
        // The same integral by direct quadrature over the hemisphere (a 2000 × 4000
        // grid of directions, numpy, when this was written): E = 0.4507 at ρ = 1,
        // n·v = 0.5.
        let e = rough[0] + rough[1];
        assert!((e - 0.4507).abs() < 0.005, "E = {e}");
    }

    #[test]
    fn fresnel_weight_grows_toward_grazing() {
        let grazing = split_sum(0.1, 0.5)[1];
        let facing = split_sum(0.9, 0.5)[1];
        assert!(grazing > facing, "{grazing} {facing}");
    }
}
