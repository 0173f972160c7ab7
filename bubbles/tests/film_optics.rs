//! The physical mode's optics checked by a second, independent method: the film's 2×2
//! characteristic (transfer) matrix, which composes the two interfaces and the phase
//! across the layer as matrices of complex numbers, instead of summing the Airy series
//! in closed form as `thin_film::polarised_reflectance` does.

use bubbles::physics::film_table::{self, FilmTable};
use bubbles::physics::thin_film::{polarised_reflectance, FilmColour, FILM_INDEX};

/// A complex number, as little as the matrix method needs.
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);

impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: C) -> C {
        C(self.0 - o.0, self.1 - o.1)
    }
    fn scale(self, k: f64) -> C {
        C(self.0 * k, self.1 * k)
    }
    fn norm2(self) -> f64 {
        self.0 * self.0 + self.1 * self.1
    }
    fn div(self, o: C) -> C {
        let d = o.norm2();
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
}

/// Reflectance [Rs, Rp] of a layer of index `n`, thickness `d` nm, in air, by the
/// characteristic matrix (Born & Wolf §1.6; Macleod, "Thin-Film Optical Filters" ch. 2):
/// M = [[cos β, i sin β / η₁], [i η₁ sin β, cos β]], β = 2π n d cos θ₁ / λ,
/// [B, C] = M · [1, η₀], r = (η₀ B − C) / (η₀ B + C), with the tilted admittances
/// η = n cos θ (s) and η = n / cos θ (p).
fn matrix_reflectance(d: f64, wavelength: f64, cos0: f64, n: f64) -> [f64; 2] {
    let sin0 = (1.0 - cos0 * cos0).sqrt();
    let cos1 = (1.0 - (sin0 / n).powi(2)).sqrt();
    let beta = 2.0 * std::f64::consts::PI * n * d * cos1 / wavelength;
    let (cb, sb) = (beta.cos(), beta.sin());
    let one_pol = |eta0: f64, eta1: f64| {
        let m11 = C(cb, 0.0);
        let m12 = C(0.0, sb / eta1);
        let m21 = C(0.0, eta1 * sb);
        let m22 = C(cb, 0.0);
        // The substrate is air again: [1, η₀].
        let b = m11.add(m12.scale(eta0));
        let c = m21.add(m22.scale(eta0));
        let r = b.scale(eta0).sub(c).div(b.scale(eta0).add(c));
        r.norm2()
    };
    [one_pol(cos0, n * cos1), one_pol(1.0 / cos0, n / cos1)]
}

const THICKNESSES: [f64; 8] = [0.0, 5.0, 30.0, 104.0, 250.0, 555.5, 1000.0, 1500.0];
const COSINES: [f64; 7] = [1.0, 0.9, 0.7, 0.5, 0.3, 0.1, 0.02];
const WAVELENGTHS: [f64; 5] = [380.0, 450.0, 550.0, 632.8, 780.0];

#[test]
fn airy_sum_matches_the_transfer_matrix_per_wavelength() {
    let mut worst = 0.0f64;
    for d in THICKNESSES {
        for c in COSINES {
            for l in WAVELENGTHS {
                let airy = polarised_reflectance(d, l, c, FILM_INDEX);
                let matrix = matrix_reflectance(d, l, c, FILM_INDEX);
                for k in 0..2 {
                    let e = (airy[k] - matrix[k]).abs();
                    worst = worst.max(e);
                    assert!(
                        e < 1e-5,
                        "d {d} nm, cos {c}, {l} nm, pol {k}: Airy {} vs matrix {}",
                        airy[k],
                        matrix[k]
                    );
                }
            }
        }
    }
    println!("largest |Airy − matrix|: {worst:.1e}");
}

#[test]
fn energy_is_conserved_and_the_limits_hold() {
    for d in THICKNESSES {
        for c in COSINES {
            for l in WAVELENGTHS {
                let [rs, rp] = polarised_reflectance(d, l, c, FILM_INDEX);
                for r in [rs, rp] {
                    // R + T = 1 with T = 1 − R is an identity; what can fail is R
                    // leaving [0, 1], which would make T negative or over 1.
                    assert!((0.0..=1.0).contains(&r), "d {d} cos {c} λ {l}: R {r}");
                }
            }
        }
    }
    // No film: R → 0 at every angle (short of exact grazing, the limit R → 1).
    for c in COSINES {
        for l in WAVELENGTHS {
            let [rs, rp] = polarised_reflectance(1e-6, l, c, FILM_INDEX);
            assert!(rs < 1e-12 && rp < 1e-12, "cos {c} λ {l}: {rs} {rp}");
        }
    }
    // Grazing incidence: R → 1 at every thickness other than none.
    for d in [30.0, 250.0, 1500.0] {
        let [rs, rp] = polarised_reflectance(d, 550.0, 1e-5, FILM_INDEX);
        assert!(rs > 0.999 && rp > 0.999, "d {d}: {rs} {rp}");
    }
    // Brewster's angle, tan θ = n: Rp vanishes at every thickness, since the inner face
    // is then at its own Brewster angle too; Rs does not.
    let theta = FILM_INDEX.atan();
    let cos_inside = (1.0 - (theta.sin() / FILM_INDEX).powi(2)).sqrt();
    for d in THICKNESSES {
        for l in WAVELENGTHS {
            let [rs, rp] = polarised_reflectance(d, l, theta.cos(), FILM_INDEX);
            let [_, rp_matrix] = matrix_reflectance(d, l, theta.cos(), FILM_INDEX);
            assert!(
                rp < 1e-12 && rp_matrix < 1e-12,
                "d {d} λ {l}: Rp {rp} / {rp_matrix}"
            );
            // Rs vanishes only where the round trip is a whole number of waves.
            let waves = 2.0 * FILM_INDEX * d * cos_inside / l;
            if (0.2..0.8).contains(&waves.fract()) {
                assert!(rs > 1e-3, "Rs at Brewster, d {d} λ {l}: {rs}");
            }
        }
    }
}

#[test]
fn the_table_is_the_spectral_integral_of_the_matrix_reflectance() {
    // An RGB texel recomputed from the matrix method through the same CIE integral.
    let film = FilmColour::new();
    let table = FilmTable::compute(&film);
    let samples = bubbles::physics::spectrum::samples();
    let white = film_table::white(&film);
    let white_y: f64 = samples.iter().map(|s| s.d65 * s.cmf[1]).sum();
    for (i, j) in [(0u32, 127u32), (35, 127), (120, 80), (333, 40), (511, 7)] {
        let (d, c) = (film_table::thickness_at(i), film_table::cos_at(j));
        let mut xyz = [0.0; 3];
        for s in &samples {
            let [rs, rp] = matrix_reflectance(d, s.wavelength, c.max(1e-6), FILM_INDEX);
            for (k, v) in xyz.iter_mut().enumerate() {
                *v += 0.5 * (rs + rp) * s.d65 * s.cmf[k] / white_y;
            }
        }
        let expected = bubbles::physics::spectrum::xyz_to_linear_srgb(xyz) / white;
        let got = table.texel(i, j);
        assert!(
            (got - expected).abs().max_element() < 1e-5,
            "texel ({i}, {j}) = {d} nm, cos {c}: {got} vs {expected}"
        );
    }
}
