//! The sRGB transfer function (IEC 61966-2-1) between linear light and 8-bit encoded
//! values: the one copy the framework, its metrics and the applications share (the
//! GLSL twin is `shaders/framework/common/tonemap.glsl`'s `srgb_encode`).

/// Linear 0..1 (clamped) to an 8-bit sRGB-encoded value.
pub fn encode8(c: f32) -> u8 {
    let c = c.clamp(0.0, 1.0);
    let e = if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    (e * 255.0).round() as u8
}

/// An 8-bit sRGB-encoded value to linear 0..1.
pub fn decode8(v: u8) -> f32 {
    let c = v as f32 / 255.0;
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_level_round_trips() {
        for v in 0..=255u8 {
            assert_eq!(encode8(decode8(v)), v);
        }
        assert_eq!((encode8(-1.0), encode8(2.0)), (0, 255));
    }
}
