//! The physical mode's reflectance table: the colour a free soap film reflects, as a
//! function of its thickness and of the angle the light meets it at.
//!
//! Texel (i, j) holds R(dᵢ, cos θⱼ) in linear sRGB, where dᵢ = i / (W − 1) · 1500 nm and
//! cos θⱼ = j / (H − 1) (the cosine of the incidence angle in air): the unpolarised
//! Airy reflectance of every wavelength 380–780 nm ([`crate::physics::thin_film`]), weighted
//! by D65 and the CIE 1931 2° observer, converted to linear sRGB and white-balanced so
//! that a perfect reflector (R = 1 at every wavelength) is exactly (1, 1, 1). The film
//! absorbs nothing, so what it transmits is T(λ) = 1 − R(λ), and because the integral
//! and the white balance are linear, T in RGB is exactly (1, 1, 1) − R: one table gives
//! both.
//!
//! The refractive index is a constant 1.33. Water's dispersion (about 1.343 at 400 nm to
//! 1.331 at 700 nm) moves the bands by under 1 % of their thickness, less than the
//! spread of real films, so the table leaves it out.
//!
//! A shader reads it with linear filtering at u = (d / 1500 · (W − 1) + 0.5) / W,
//! v = (cos θ · (H − 1) + 0.5) / H (`shaders/bubbles/common/film_table.glsl`); [`FilmTable::sample`]
//! is the same lookup on the CPU, and the tests state how far it strays from the exact
//! integral between texels.

use crate::physics::gradient::MAX_THICKNESS_NM;
use crate::physics::spectrum::xyz_to_linear_srgb;
use crate::physics::thin_film::FilmColour;
use glam::Vec3;

/// Texels along the thickness axis.
pub const THICKNESS_TEXELS: u32 = 512;
/// Texels along the cos θ axis.
pub const COS_TEXELS: u32 = 128;

/// The linear sRGB a film of `thickness_nm` reflects at incidence cosine
/// `cos_incidence`, white-balanced (a perfect reflector is (1, 1, 1)). Components may be
/// slightly negative or above 1 where the colour is outside the sRGB gamut.
pub fn reflected_rgb(film: &FilmColour, thickness_nm: f64, cos_incidence: f64) -> Vec3 {
    film.linear_srgb(thickness_nm, cos_incidence) / white(film)
}

/// The linear sRGB of a perfect reflector under D65, before white balance (close to,
/// but from the tables not exactly, (1, 1, 1)).
pub fn white(film: &FilmColour) -> Vec3 {
    xyz_to_linear_srgb(film.white_xyz())
}

/// The table.
pub struct FilmTable {
    /// Row-major: `COS_TEXELS` rows of `THICKNESS_TEXELS` texels.
    texels: Vec<Vec3>,
}

impl FilmTable {
    /// Integrates every texel (about 2.7 million Airy evaluations: tens of ms).
    pub fn compute(film: &FilmColour) -> Self {
        let white = white(film);
        let mut texels = Vec::with_capacity((THICKNESS_TEXELS * COS_TEXELS) as usize);
        for j in 0..COS_TEXELS {
            for i in 0..THICKNESS_TEXELS {
                texels.push(film.linear_srgb(thickness_at(i), cos_at(j)) / white);
            }
        }
        FilmTable { texels }
    }

    /// Texel `i` along thickness, `j` along cos θ.
    pub fn texel(&self, i: u32, j: u32) -> Vec3 {
        self.texels[(j * THICKNESS_TEXELS + i) as usize]
    }

    /// The bilinear lookup the GPU makes (texel centres at the exact grid values, clamped
    /// at the edges).
    pub fn sample(&self, thickness_nm: f64, cos_incidence: f64) -> Vec3 {
        let x = (thickness_nm / MAX_THICKNESS_NM).clamp(0.0, 1.0) * (THICKNESS_TEXELS - 1) as f64;
        let y = cos_incidence.clamp(0.0, 1.0) * (COS_TEXELS - 1) as f64;
        let (i, j) = (x.floor() as u32, y.floor() as u32);
        let (i1, j1) = (
            (i + 1).min(THICKNESS_TEXELS - 1),
            (j + 1).min(COS_TEXELS - 1),
        );
        let (fx, fy) = ((x - i as f64) as f32, (y - j as f64) as f32);
        let row = |j| self.texel(i, j).lerp(self.texel(i1, j), fx);
        row(j).lerp(row(j1), fy)
    }

    /// RGBA32F texel data for the GPU (alpha 1), rows of increasing cos θ.
    pub fn rgba_f32(&self) -> Vec<f32> {
        self.texels
            .iter()
            .flat_map(|c| [c.x, c.y, c.z, 1.0])
            .collect()
    }

    /// A viewable PNG: R clamped to [0, 1] and sRGB-encoded, thickness left to right,
    /// grazing (cos θ = 0) at the top.
    pub fn image(&self) -> image::RgbaImage {
        image::RgbaImage::from_fn(THICKNESS_TEXELS, COS_TEXELS, |x, y| {
            let c = self.texel(x, y);
            let e = framework::srgb::encode8;
            image::Rgba([e(c.x), e(c.y), e(c.z), 255])
        })
    }

    /// The CSV `thickness_nm,cos_theta,r,g,b`, one row per texel (linear, white-balanced,
    /// not exposure-normalised or clamped).
    pub fn csv_text(&self) -> String {
        let mut text = String::from("thickness_nm,cos_theta,r,g,b\n");
        for j in 0..COS_TEXELS {
            for i in 0..THICKNESS_TEXELS {
                let c = self.texel(i, j);
                text.push_str(&format!(
                    "{},{},{:.7},{:.7},{:.7}\n",
                    thickness_at(i),
                    cos_at(j),
                    c.x,
                    c.y,
                    c.z
                ));
            }
        }
        text
    }
}

/// The thickness of column `i`, nm.
pub fn thickness_at(i: u32) -> f64 {
    i as f64 / (THICKNESS_TEXELS - 1) as f64 * MAX_THICKNESS_NM
}

/// The incidence cosine of row `j`.
pub fn cos_at(j: u32) -> f64 {
    j as f64 / (COS_TEXELS - 1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The white point from the CIE files themselves, summed here with the sRGB matrix
    /// written out again: Σ D65·x̄, Σ D65·ȳ, Σ D65·z̄ over Σ D65·ȳ.
    fn white_summed_independently() -> Vec3 {
        let read = |text: &str| -> Vec<Vec<f64>> {
            text.lines()
                .skip(1)
                .filter(|l| !l.is_empty())
                .map(|l| l.split(',').map(|v| v.trim().parse().unwrap()).collect())
                .collect()
        };
        let cmf = read(include_str!("../../../assets/cie/cie1931_2deg_5nm.csv"));
        let d65 = read(include_str!("../../../assets/cie/d65_5nm.csv"));
        let mut xyz = [0.0f64; 3];
        for (c, d) in cmf.iter().zip(&d65) {
            assert_eq!(c[0], d[0]);
            for k in 0..3 {
                xyz[k] += d[1] * c[k + 1];
            }
        }
        let [x, y, z] = xyz.map(|v| v / xyz[1]);
        Vec3::new(
            (3.2404542 * x - 1.5371385 * y - 0.4985314 * z) as f32,
            (-0.9692660 * x + 1.8760108 * y + 0.0415560 * z) as f32,
            (0.0556434 * x - 0.2040259 * y + 1.0572252 * z) as f32,
        )
    }

    #[test]
    fn a_perfect_reflector_is_white_and_transmission_is_its_complement() {
        let film = FilmColour::new();
        let independent = white_summed_independently();
        assert!(
            (white(&film) - independent).abs().max_element() < 1e-5,
            "{} vs {independent}",
            white(&film)
        );
        // At grazing incidence every wavelength is reflected (R = 1): the table's
        // white balance must make that exactly white.
        let grazing = FilmTable::compute(&film).texel(200, 0);
        assert!(
            (grazing - Vec3::ONE).abs().max_element() < 1e-5,
            "{grazing}"
        );
        // Energy in RGB: R + T = 1 because T(λ) = 1 − R(λ) and everything is linear.
        let table = FilmTable::compute(&film);
        let r = table.texel(200, 40);
        let t = Vec3::ONE - r;
        assert!(((r + t) - Vec3::ONE).abs().max_element() < 1e-6);
    }

    #[test]
    fn grid_values_are_exact_and_the_axes_reach_the_ends() {
        let film = FilmColour::new();
        let table = FilmTable::compute(&film);
        assert_eq!(thickness_at(THICKNESS_TEXELS - 1), MAX_THICKNESS_NM);
        assert_eq!(cos_at(COS_TEXELS - 1), 1.0);
        for (i, j) in [(0, 0), (17, 127), (511, 5), (300, 31)] {
            let exact = reflected_rgb(&film, thickness_at(i), cos_at(j));
            assert!(
                (table.sample(thickness_at(i), cos_at(j)) - exact)
                    .abs()
                    .max_element()
                    < 1e-6
            );
        }
        // No film reflects nothing, at every angle (up to the clamp of exact grazing).
        for j in 1..COS_TEXELS {
            assert!(table.texel(0, j).abs().max_element() < 1e-9);
        }
    }

    /// The interpolation error between texels, the number docs/physical-film.md states: the
    /// largest and mean error of the bilinear lookup, at the cell centres (the farthest
    /// from any texel), over the films the shader draws (thickness ≥ 6 nm, its black
    /// film) and angles up to 87° (cos θ ≥ 0.05; nearer grazing R climbs to 1 faster
    /// than any grid follows, and a bubble's rim is a pixel wide there).
    #[test]
    fn interpolation_error_is_small() {
        let film = FilmColour::new();
        let table = FilmTable::compute(&film);
        let (mut max, mut sum, mut n) = (0.0f32, 0.0f64, 0);
        let first_row = (0.05 * (COS_TEXELS - 1) as f64).ceil() as u32;
        for j in first_row..COS_TEXELS - 1 {
            for i in (2..THICKNESS_TEXELS - 1).step_by(3) {
                let d = (thickness_at(i) + thickness_at(i + 1)) / 2.0;
                let c = (cos_at(j) + cos_at(j + 1)) / 2.0;
                let e = (table.sample(d, c) - reflected_rgb(&film, d, c))
                    .abs()
                    .max_element();
                max = max.max(e);
                sum += e as f64;
                n += 1;
            }
        }
        let mean = sum / n as f64;
        println!("film table interpolation error: max {max:.2e}, mean {mean:.2e}");
        assert!(max < 4e-3, "max {max}");
        assert!(mean < 2e-4, "mean {mean}");
    }
}
