//! One bubble at run time: its settings, its scene-graph node, its reflection, and its
//! motion. Everything derived from time is reduced in `f64` to a bounded range before
//! it becomes an `f32` uniform, so a bubble looks the same after a week as after a
//! second.

/// The largest wobble amplitude, as a fraction of the radius: a deeper dent would turn
/// the sphere inside out. Scene files clamp to it, the bound uses it, and the shader
/// gets it as `MAX_WOBBLE` (`render/app/loading.rs`).
pub const MAX_WOBBLE: f32 = 0.5;

use crate::cli::scene::BubbleSettings;
use crate::physics::shape_modes::{ShapeModes, WAVES};
use framework::NodeId;
use glam::Vec3;
use std::f64::consts::TAU;

/// Period of the simplex noise along the diagonal (1,1,1): shifting the input by
/// 144.5·(1,1,1) moves the lattice by 289 on every axis, where the permutation
/// polynomial repeats. Noise drift wraps at this length without a visible jump.
pub const NOISE_DIAGONAL_PERIOD: f64 = 144.5;
/// How fast the noise pattern drifts, noise units per second.
pub const NOISE_DRIFT_SPEED: f64 = 0.04;

/// A bubble in the running demo.
pub struct Bubble {
    /// Its settings from the scene file.
    pub settings: BubbleSettings,
    /// Its geometry node.
    pub node: NodeId,
    /// The probe (cube map) it samples its reflection from.
    pub probe: usize,
    /// Angular frequencies of the floating motion per axis, rad/s.
    float_rate: [f64; 3],
    /// Phases of the floating motion.
    float_phase: [f64; 3],
    /// The bubble's own place in noise space, within [0, 64)³.
    noise_seed: Vec3,
    /// Its shape's standing waves in the physical mode.
    shape: ShapeModes,
}

/// A well-mixed 64-bit hash (SplitMix64's finaliser) for per-bubble constants.
fn mix(mut x: u64) -> u64 {
    x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}

/// The `k`-th pseudo-random number in [0, 1) of `seed`.
fn unit(seed: u32, k: u64) -> f64 {
    (mix(((seed as u64) << 8) ^ k) >> 11) as f64 / (1u64 << 53) as f64
}

impl Bubble {
    /// A bubble for `settings` drawn by `node`.
    pub fn new(settings: BubbleSettings, node: NodeId, probe: usize) -> Self {
        let s = settings.seed;
        Bubble {
            settings,
            node,
            probe,
            float_rate: [0, 1, 2].map(|k| 0.25 + 0.35 * unit(s, k)),
            float_phase: [3, 4, 5].map(|k| TAU * unit(s, k)),
            noise_seed: Vec3::new(unit(s, 6) as f32, unit(s, 7) as f32, unit(s, 8) as f32) * 64.0,
            shape: ShapeModes::new(|k| unit(s, k)),
        }
    }

    /// The physical mode's shape at `time`: each standing wave's axis and amplitude
    /// (`physics/shape_modes.rs`), within the wobble's reach.
    pub fn shape_waves(&self, time: f64) -> [glam::Vec4; WAVES] {
        let amplitude = self.settings.wobble_amplitude.clamp(0.0, MAX_WOBBLE);
        self.shape.at(time, self.settings.radius, amplitude)
    }

    /// Where the centre is at `time` seconds: the rest position plus a bounded float.
    pub fn center(&self, time: f64) -> Vec3 {
        let offset: [f32; 3] = std::array::from_fn(|k| {
            let angle = (self.float_rate[k] * time + self.float_phase[k]).rem_euclid(TAU);
            angle.sin() as f32
        });
        self.settings.center + self.settings.drift * Vec3::from_array(offset)
    }

    /// The wobble phase at `time`, in [0, 2π).
    pub fn wobble_phase(&self, time: f64) -> f32 {
        (self.settings.wobble_speed as f64 * time).rem_euclid(TAU) as f32
    }

    /// The noise-space offset at `time`: the bubble's seed plus a drift along the
    /// noise's periodic diagonal, wrapped (bounded, and continuous across the wrap).
    pub fn noise_offset(&self, time: f64) -> Vec3 {
        let drift = (NOISE_DRIFT_SPEED * time).rem_euclid(NOISE_DIAGONAL_PERIOD) as f32;
        self.noise_seed + Vec3::splat(drift)
    }

    /// The radius of the bounding sphere (the wobble adds at most half the radius).
    pub fn bound_radius(&self) -> f32 {
        self.settings.radius * (1.0 + self.settings.wobble_amplitude.min(MAX_WOBBLE))
    }
}

/// The radius, in radii, of the shell drawn for a bubble whose surface the fragment
/// stage finds itself (`exact_surface`, `shaders/bubbles/common/surface_hit.glsl`): the sphere
/// mesh of `segments` × `rings` scaled so that every flat triangle lies outside the
/// wobble's reach, 1 + `wobble_amplitude` (clamped as the shader clamps it).
///
/// A triangle's nearest point to the centre is at least its plane's distance, which is
/// the vertex radius times the cosine of the triangle's angular circumradius; a half
/// quad's circumradius is half its diagonal, and 0.58 of the diagonal (over 1/√3 of the
/// longest side, the equilateral case) bounds every triangle of the mesh.
pub fn shell_radius(segments: u32, rings: u32, wobble_amplitude: f32) -> f32 {
    use std::f32::consts::{PI, TAU};
    let d_phi = TAU / segments.max(3) as f32;
    let d_theta = PI / rings.max(2) as f32;
    let circumradius = (0.58 * d_phi.hypot(d_theta)).min(1.2);
    (1.0 + wobble_amplitude.clamp(0.0, MAX_WOBBLE)) / circumradius.cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::scene::BubbleSettings;

    /// Why the exact surface: the wobble `a·sin(3·snoise(f·q + o) + φ)` ripples, and a
    /// flat triangle between wobbled vertices misses it. The largest radial gap over six
    /// noise offsets and phases, at the default amplitude and frequency, in radii.
    #[test]
    fn the_mesh_misses_the_rippled_surface_by_percents_of_the_radius() {
        use crate::physics::noise::{snoise, NoiseVariant};
        use std::f32::consts::{PI, TAU};
        let (a, f) = (0.04f32, 1.3f32);
        let gap = |seg: u32, rings: u32| {
            let mut worst = 0.0f32;
            for k in 0..6 {
                let o = Vec3::new(7.1, 3.3, 5.7) * k as f32 + Vec3::new(0.0, 1.0, 2.0);
                let w = |q: Vec3| {
                    let n = snoise((q * f + o).to_array(), NoiseVariant::WebglNoise);
                    a * (3.0 * n + 1.1 * k as f32).sin()
                };
                let vertex = |i: u32, j: u32| {
                    let (th, ph) = (PI * j as f32 / rings as f32, TAU * i as f32 / seg as f32);
                    let q = Vec3::new(th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin());
                    q * (1.0 + w(q))
                };
                for (i, j) in (0..seg).flat_map(|i| (0..rings).map(move |j| (i, j))) {
                    let [p00, p10, p01, p11] =
                        [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)].map(|(i, j)| vertex(i, j));
                    for [t0, t1, t2] in [[p00, p10, p11], [p00, p11, p01]] {
                        for (u, v) in [(1.0 / 3.0, 1.0 / 3.0), (0.5, 0.5), (0.5, 0.0), (0.0, 0.5)] {
                            let p = t0 * (1.0 - u - v) + t1 * u + t2 * v;
                            worst = worst.max(1.0 + w(p.normalize()) - p.length());
                        }
                    }
                }
            }
            worst
        };
        let (default, finest) = (gap(48, 24), gap(96, 48));
        println!("the surface outside the mesh by up to {default:.4} (48×24), {finest:.4} (96×48)");
        assert!(default > 0.03 && finest > 0.01, "{default} {finest}");
    }

    #[test]
    fn the_shell_encloses_the_wobbles_reach_at_every_tessellation() {
        for (seg, rings) in [(12, 6), (24, 12), (48, 24), (96, 48), (3, 2)] {
            for a in [0.0, 0.04, 0.5, 3.0] {
                let shell = shell_radius(seg, rings, a);
                let reach = 1.0 + a.min(MAX_WOBBLE);
                let m = framework::shapes::sphere(shell, seg, rings);
                let mut nearest = f32::INFINITY;
                for t in m.indices.chunks(3) {
                    let [p0, p1, p2] = [0, 1, 2].map(|k| m.positions[t[k] as usize]);
                    let n = (p1 - p0).cross(p2 - p0);
                    if n.length() < 1e-9 {
                        continue; // a pole's degenerate triangle
                    }
                    nearest = nearest.min(n.normalize().dot(p0).abs());
                }
                assert!(
                    nearest >= reach * (1.0 - 1e-5),
                    "{seg}×{rings}, a {a}: nearest plane {nearest} inside the reach {reach}"
                );
                if seg >= 12 {
                    let wide = shell / reach;
                    assert!(
                        wide < 1.12,
                        "{seg}×{rings}: a needlessly wide shell, {wide}×"
                    );
                }
            }
        }
    }

    fn bubble(seed: u32) -> Bubble {
        let settings = BubbleSettings {
            center: Vec3::new(0.0, 1.5, 0.0),
            radius: 0.5,
            wobble_amplitude: 0.05,
            wobble_frequency: 1.3,
            wobble_speed: 1.7,
            drift: Vec3::new(0.2, 0.3, 0.2),
            noise_weight: 0.4,
            seed,
            film: Default::default(),
        };
        Bubble::new(settings, framework::World::new().root(), 0)
    }

    #[test]
    fn motion_is_bounded_and_time_inputs_are_reduced() {
        let b = bubble(3);
        for t in [0.0, 10.0, 1e6, 1e8, 1e12] {
            let c = b.center(t);
            assert!(
                (c - b.settings.center)
                    .abs()
                    .cmple(b.settings.drift + 1e-6)
                    .all(),
                "{t}: {c}"
            );
            assert!((0.0..std::f32::consts::TAU + 1e-6).contains(&b.wobble_phase(t)));
            let n = b.noise_offset(t);
            assert!(
                n.max_element() < 64.0 + 145.0 && n.min_element() >= 0.0,
                "{t}: {n}"
            );
        }
    }

    #[test]
    fn seeds_differ() {
        assert_ne!(bubble(1).noise_seed, bubble(2).noise_seed);
        assert_ne!(bubble(1).center(5.0), bubble(2).center(5.0));
    }
}
