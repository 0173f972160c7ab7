//! Diffuse image-based lighting as nine spherical-harmonic coefficients: the radiance
//! of a cube map projected onto the real SH basis up to band 2, convolved with the
//! clamped cosine (Ramamoorthi and Hanrahan 2001, "An Efficient Representation for
//! Irradiance Environment Maps": the bands scale by π, 2π/3 and π/4), and divided by π,
//! so the shader's `sh_irradiance(n)` is the outgoing radiance of a white Lambertian
//! surface: 1 in a constant white sky. Band 2 keeps an irradiance map within a few
//! percent of the exact convolution (the paper's bound, about 3 % on average).

use glam::Vec3;

/// The nine coefficients, in the order of [`basis`].
pub type ShIrradiance = [Vec3; 9];

/// The real SH basis at unit direction `d`, bands 0 to 2.
pub fn basis(d: Vec3) -> [f32; 9] {
    let (x, y, z) = (d.x, d.y, d.z);
    [
        0.282_095,
        0.488_603 * y,
        0.488_603 * z,
        0.488_603 * x,
        1.092_548 * x * y,
        1.092_548 * y * z,
        0.315_392 * (3.0 * z * z - 1.0),
        1.092_548 * x * z,
        0.546_274 * (x * x - y * y),
    ]
}

/// The cosine lobe's band factors over π: what turns radiance coefficients into
/// those of a white diffuse surface's outgoing radiance.
const BAND_SCALE: [f32; 9] = [
    1.0,
    2.0 / 3.0,
    2.0 / 3.0,
    2.0 / 3.0,
    0.25,
    0.25,
    0.25,
    0.25,
    0.25,
];

/// Projects radiance samples — (direction, solid angle, radiance) — and convolves:
/// the result evaluates, with [`evaluate`], to the cosine-weighted mean radiance
/// about a normal.
pub fn irradiance_from(samples: impl IntoIterator<Item = (Vec3, f32, Vec3)>) -> ShIrradiance {
    let mut c = [Vec3::ZERO; 9];
    let mut total = 0.0f64;
    for (d, solid_angle, radiance) in samples {
        for (ci, yi) in c.iter_mut().zip(basis(d)) {
            *ci += radiance * (yi * solid_angle);
        }
        total += solid_angle as f64;
    }
    // The texels' solid angles sum to about 4π; normalise so a constant map projects
    // to exactly that constant (the white furnace depends on it).
    let norm = (4.0 * std::f64::consts::PI / total.max(1e-30)) as f32;
    for (ci, s) in c.iter_mut().zip(BAND_SCALE) {
        *ci *= norm * s;
    }
    c
}

/// The outgoing radiance of a white diffuse surface facing `n` under the projected sky.
pub fn evaluate(sh: &ShIrradiance, n: Vec3) -> Vec3 {
    sh.iter().zip(basis(n)).map(|(c, y)| *c * y).sum()
}

/// The direction through texel `(x, y)` (y from the bottom row, as GL reads it) of a
/// `size`² face looking along `forward` with `up`, and its solid angle: the same
/// basis as the faces are rendered with (`shaders/framework/equirect_to_cube.fs`).
pub fn face_texel(forward: Vec3, up: Vec3, x: u32, y: u32, size: u32) -> (Vec3, f32) {
    let right = forward.cross(up).normalize();
    let up = right.cross(forward);
    let px = (x as f32 + 0.5) / size as f32 * 2.0 - 1.0;
    let py = (y as f32 + 0.5) / size as f32 * 2.0 - 1.0;
    let r2 = 1.0 + px * px + py * py;
    let texel = 2.0 / size as f32;
    let dir = (forward + px * right + py * up).normalize();
    (dir, texel * texel / (r2 * r2.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::resources::CubeFace;

    /// Every texel of a cube of `size`² faces with `radiance(direction)`.
    fn cube_samples(size: u32, radiance: impl Fn(Vec3) -> Vec3) -> Vec<(Vec3, f32, Vec3)> {
        let mut out = Vec::new();
        for face in CubeFace::ALL {
            for y in 0..size {
                for x in 0..size {
                    let (d, w) = face_texel(face.direction(), face.up(), x, y, size);
                    out.push((d, w, radiance(d)));
                }
            }
        }
        out
    }

    #[test]
    fn a_constant_sky_lights_a_white_surface_to_itself() {
        let sh = irradiance_from(cube_samples(16, |_| Vec3::new(1.0, 0.5, 2.0)));
        for n in [Vec3::X, Vec3::NEG_Y, Vec3::new(0.3, -0.5, 0.8).normalize()] {
            let e = evaluate(&sh, n);
            assert!(
                (e - Vec3::new(1.0, 0.5, 2.0)).abs().max_element() < 1e-4,
                "{n}: {e}"
            );
        }
    }

    #[test]
    fn the_face_texels_cover_the_sphere() {
        // Each texel's solid angle at its centre: the midpoint rule, within 0.05 % at
        // 32² (the projection normalises the rest away).
        let total: f32 = cube_samples(32, |_| Vec3::ZERO).iter().map(|s| s.1).sum();
        let sphere = 4.0 * std::f32::consts::PI;
        assert!((total - sphere).abs() < 5e-4 * sphere, "{total}");
    }

    #[test]
    fn a_sky_lit_from_above_matches_the_exact_convolution() {
        // Radiance max(y, 0): the exact cosine-weighted mean about n = +Y is
        // (1/π) ∫ y · y dω over the upper hemisphere = 2/3, about −Y it is 0, and about
        // a horizontal normal (1/π) ∫ max(y, 0) max(x, 0) dω = 2/(3π). Band 2 is
        // within a few hundredths of each.
        let sh = irradiance_from(cube_samples(32, |d| Vec3::splat(d.y.max(0.0))));
        let up = evaluate(&sh, Vec3::Y).x;
        let down = evaluate(&sh, Vec3::NEG_Y).x;
        let side = evaluate(&sh, Vec3::X).x;
        assert!((up - 2.0 / 3.0).abs() < 0.03, "up {up}");
        assert!(down.abs() < 0.04, "down {down}");
        assert!(
            (side - 2.0 / (3.0 * std::f32::consts::PI)).abs() < 0.03,
            "side {side}"
        );
    }
}
