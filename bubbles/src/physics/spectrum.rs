//! Spectral data: the CIE 1931 2° colour-matching functions and illuminant D65 at 5 nm
//! from 380 to 780 nm (`assets/cie/`, embedded at build time), and the XYZ → linear
//! sRGB (Rec. 709 primaries, D65 white) matrix.

use glam::{Mat3, Vec3};

/// One row of the tables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Wavelength in nm.
    pub wavelength: f64,
    /// x̄, ȳ, z̄.
    pub cmf: [f64; 3],
    /// D65 relative power.
    pub d65: f64,
}

const CMF_CSV: &str = include_str!("../../../assets/cie/cie1931_2deg_5nm.csv");
const D65_CSV: &str = include_str!("../../../assets/cie/d65_5nm.csv");

fn rows(csv: &str) -> impl Iterator<Item = Vec<f64>> + '_ {
    csv.lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|v| v.trim().parse::<f64>().expect("embedded CSV is numeric"))
                .collect()
        })
}

/// The 81 samples, 380..=780 nm in 5 nm steps.
pub fn samples() -> Vec<Sample> {
    rows(CMF_CSV)
        .zip(rows(D65_CSV))
        .map(|(c, d)| {
            assert_eq!(c[0], d[0], "the two tables share wavelengths");
            Sample {
                wavelength: c[0],
                cmf: [c[1], c[2], c[3]],
                d65: d[1],
            }
        })
        .collect()
}

/// XYZ → linear sRGB (IEC 61966-2-1; Rec. 709 primaries, D65 white).
pub fn xyz_to_linear_srgb(xyz: [f64; 3]) -> Vec3 {
    let m = Mat3::from_cols_array(&[
        3.240_454_2,
        -0.969_266,
        0.055_643_4, //
        -1.537_138_5,
        1.876_010_8,
        -0.204_025_9, //
        -0.498_531_4,
        0.041_556,
        1.057_225_2,
    ]);
    m * Vec3::new(xyz[0] as f32, xyz[1] as f32, xyz[2] as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_complete_and_plausible() {
        let s = samples();
        assert_eq!(s.len(), 81);
        assert_eq!((s[0].wavelength, s[80].wavelength), (380.0, 780.0));
        let peak = s
            .iter()
            .max_by(|a, b| a.cmf[1].total_cmp(&b.cmf[1]))
            .unwrap();
        assert_eq!(peak.wavelength, 555.0, "ȳ peaks at 555 nm");
        assert_eq!(s.iter().find(|x| x.wavelength == 560.0).unwrap().d65, 100.0);
    }

    #[test]
    fn d65_white_maps_to_srgb_white() {
        let s = samples();
        let mut xyz = [0.0; 3];
        let norm: f64 = s.iter().map(|x| x.d65 * x.cmf[1]).sum();
        for x in &s {
            for (k, v) in xyz.iter_mut().enumerate() {
                *v += x.d65 * x.cmf[k] / norm;
            }
        }
        let rgb = xyz_to_linear_srgb(xyz);
        assert!((rgb - Vec3::ONE).abs().max_element() < 0.01, "{rgb}");
    }
}
