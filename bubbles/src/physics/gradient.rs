//! The colour gradient texture (the report's figure 2), built from thin-film physics.
//!
//! The texture's axis is film thickness at normal incidence: texel `i` holds the colour
//! of thickness `i / (WIDTH − 1) · MAX_THICKNESS_NM`, so the first texel is exactly
//! 0 nm and the last exactly [`MAX_THICKNESS_NM`]; a shader reads thickness `d` at
//! `u = (d / MAX · (WIDTH − 1) + 0.5) / WIDTH` (`shaders/bubbles/common/thin_film.glsl`). The PNG stores the reflected
//! colour scaled by an exposure that brings the brightest channel to 1 (negative,
//! out-of-gamut components clamped to 0), sRGB-encoded; sample it as an sRGB texture to
//! get linear values back. The CSV keeps the physical, un-normalised linear colour.
//!
//! How the bubble shader maps its values to thickness is documented in
//! `shaders/bubbles/bubble.fs`.

use crate::physics::thin_film::FilmColour;
use framework::srgb::encode8;
use glam::Vec3;

/// The thickness at u = 1.
pub const MAX_THICKNESS_NM: f64 = 1500.0;
/// Texture width in texels.
pub const WIDTH: u32 = 512;
/// Texture height in texels (rows are identical; the height only makes it viewable).
pub const HEIGHT: u32 = 16;
/// Thickness step of the CSV.
pub const CSV_STEP_NM: f64 = 2.5;

/// The linear colour of each texel, un-normalised.
pub fn texels(film: &FilmColour) -> Vec<Vec3> {
    (0..WIDTH)
        .map(|i| {
            let d = i as f64 / (WIDTH - 1) as f64 * MAX_THICKNESS_NM;
            film.linear_srgb(d, 1.0)
        })
        .collect()
}

/// The exposure that maps the brightest texel channel to 1.
pub fn exposure(texels: &[Vec3]) -> f32 {
    let peak = texels
        .iter()
        .map(|c| c.max(Vec3::ZERO).max_element())
        .fold(0.0, f32::max);
    1.0 / peak
}

/// The PNG image: exposure-normalised, clamped, sRGB-encoded.
pub fn image(film: &FilmColour) -> image::RgbaImage {
    let t = texels(film);
    let k = exposure(&t);
    image::RgbaImage::from_fn(WIDTH, HEIGHT, |x, _| {
        let c = t[x as usize] * k;
        image::Rgba([encode8(c.x), encode8(c.y), encode8(c.z), 255])
    })
}

/// The CSV `thickness_nm,r,g,b` (linear, un-normalised) from 0 to
/// [`MAX_THICKNESS_NM`] in [`CSV_STEP_NM`] steps.
pub fn csv_text(film: &FilmColour) -> String {
    let mut text = String::from("thickness_nm,r,g,b\n");
    let steps = (MAX_THICKNESS_NM / CSV_STEP_NM).round() as usize;
    for i in 0..=steps {
        let d = i as f64 * CSV_STEP_NM;
        let c = film.linear_srgb(d, 1.0);
        text.push_str(&format!("{d},{:.6},{:.6},{:.6}\n", c.x, c.y, c.z));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hue_order(c: Vec3) -> [usize; 3] {
        let mut idx = [0, 1, 2];
        idx.sort_by(|&a, &b| c[b].total_cmp(&c[a]));
        idx
    }

    #[test]
    fn black_at_zero_then_white_near_100_nm() {
        let film = FilmColour::new();
        assert_eq!(
            film.linear_srgb(0.0, 1.0),
            Vec3::ZERO,
            "a vanishing film is black"
        );
        // Luminance Y over the first 400 nm: the brightest band is the first-order
        // white, near 100 nm.
        let (mut best, mut best_y) = (0.0, 0.0);
        for i in 0..=400 {
            let d = i as f64;
            let y = film.xyz(d, 1.0)[1];
            if y > best_y {
                (best, best_y) = (d, y);
            }
        }
        assert!((85.0..=125.0).contains(&best), "brightest at {best} nm");
        // A few percent of white (the quarter-wave maximum is 7.7 %).
        assert!((0.04..0.08).contains(&best_y), "{best_y}");
        let white = film.linear_srgb(best, 1.0);
        assert!(
            white.min_element() / white.max_element() > 0.6,
            "near-white: {white}"
        );
    }

    #[test]
    fn interference_orders_follow_the_soap_film_sequence() {
        let film = FilmColour::new();
        // Newton's sequence of reflected colours as a soap film thickens: first-order
        // white, yellow, then violet; second-order blue, yellow, magenta; third-order
        // green. (Channel indices: 0 red, 1 green, 2 blue.)
        let expect = [
            (150.0, [0, 1, 2], "first-order yellow: red > green > blue"),
            (250.0, [2, 1, 0], "second-order blue: blue > green > red"),
            (325.0, [0, 1, 2], "second-order yellow"),
            (500.0, [1, 2, 0], "third-order green"),
        ];
        for (d, order, what) in expect {
            let c = film.linear_srgb(d, 1.0);
            assert_eq!(hue_order(c), order, "{d} nm ({what}): {c}");
        }
        for (d, what) in [
            (200.0, "first-order violet"),
            (400.0, "second-order magenta"),
        ] {
            let c = film.linear_srgb(d, 1.0);
            assert_eq!(
                hue_order(c)[2],
                1,
                "{d} nm ({what}): green is the weakest: {c}"
            );
        }
        // Thin films below the white band are dim and bluish (R grows as 1/λ²).
        let grey = film.linear_srgb(40.0, 1.0);
        assert!(grey.z > grey.x && film.xyz(40.0, 1.0)[1] < 0.035, "{grey}");
    }

    #[test]
    fn texture_is_normalised_and_csv_is_physical() {
        let film = FilmColour::new();
        let t = texels(&film);
        let k = exposure(&t);
        assert!(k > 10.0 && k < 30.0, "peak of a few percent: exposure {k}");
        let img = image(&film);
        assert_eq!(img.dimensions(), (WIDTH, HEIGHT));
        assert_eq!(img.get_pixel(0, 0).0[..3], [0, 0, 0], "0 nm is black");
        let brightest = img
            .pixels()
            .map(|p| p[0].max(p[1]).max(p[2]))
            .max()
            .unwrap();
        assert_eq!(brightest, 255);
        let text = csv_text(&film);
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("thickness_nm,r,g,b"));
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 601);
        assert_eq!(rows.last().unwrap()[0], 1500.0);
        assert!(rows.windows(2).all(|w| w[1][0] - w[0][0] <= 5.0));
        let peak = rows
            .iter()
            .map(|r| r[1].max(r[2]).max(r[3]))
            .fold(0.0, f64::max);
        assert!(
            peak > 0.03 && peak < 0.12,
            "linear, un-normalised: peak {peak}"
        );
    }
}
