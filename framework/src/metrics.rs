//! Image error metrics: ꟻLIP (the `nv-flip` crate, mean and 99th percentile), PSNR and
//! the largest channel difference; masks of what is judged; supersampled references. Used by the golden-image tests and the benchmark.

/// Error statistics of one image against another.
#[derive(Clone, Copy, Debug)]
pub struct ImageError {
    /// Mean ꟻLIP error (0 = identical, 1 = maximal).
    pub flip_mean: f32,
    /// 99th percentile of the ꟻLIP error.
    pub flip_p99: f32,
    /// PSNR in dB over RGB (infinite when identical).
    pub psnr_db: f64,
    /// The largest difference of any channel of any pixel, in 8-bit levels.
    pub max_diff: u8,
}

fn rgb(image: &image::RgbaImage) -> Vec<u8> {
    image.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect()
}

/// ꟻLIP and PSNR of `test` against `reference` (same size).
pub fn image_error(reference: &image::RgbaImage, test: &image::RgbaImage) -> ImageError {
    assert_eq!(
        reference.dimensions(),
        test.dimensions(),
        "image sizes differ"
    );
    let (w, h) = reference.dimensions();
    let a = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(reference));
    let b = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(test));
    let error = nv_flip::flip(a, b, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    let mut pool = nv_flip::FlipPool::from_image(&error);
    let (ra, rb) = (rgb(reference), rgb(test));
    let mse = ra
        .iter()
        .zip(&rb)
        .map(|(&x, &y)| (x as f64 - y as f64).powi(2))
        .sum::<f64>()
        / ra.len() as f64;
    let psnr_db = if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    };
    let max_diff = ra
        .iter()
        .zip(&rb)
        .map(|(&x, &y)| x.abs_diff(y))
        .max()
        .unwrap_or(0);
    ImageError {
        max_diff,
        flip_mean: pool.mean(),
        flip_p99: pool.get_percentile(0.99, true),
        psnr_db,
    }
}

/// ꟻLIP of `test` against `reference` over the pixels where `mask` is true (row-major,
/// top row first, as the images): the error of what is judged, not diluted by pixels
/// that never change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaskedError {
    /// Mean ꟻLIP over the masked pixels (0 when there are none).
    pub flip_mean: f32,
    /// 99th percentile of ꟻLIP over the masked pixels (nearest rank).
    pub flip_p99: f32,
    /// How many pixels the mask holds.
    pub pixels: usize,
}

/// [`MaskedError`] of `test` against `reference` over `mask`.
///
/// # Panics
/// If the sizes differ, or the mask is not one entry per pixel.
pub fn masked_error(
    reference: &image::RgbaImage,
    test: &image::RgbaImage,
    mask: &[bool],
) -> MaskedError {
    assert_eq!(
        reference.dimensions(),
        test.dimensions(),
        "image sizes differ"
    );
    let (w, h) = reference.dimensions();
    assert_eq!(mask.len(), (w * h) as usize, "one mask entry per pixel");
    let a = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(reference));
    let b = nv_flip::FlipImageRgb8::with_data(w, h, &rgb(test));
    let error = nv_flip::flip(a, b, nv_flip::DEFAULT_PIXELS_PER_DEGREE).to_vec();
    let mut values: Vec<f32> = error
        .iter()
        .zip(mask)
        .filter(|(_, &m)| m)
        .map(|(&e, _)| e)
        .collect();
    if values.is_empty() {
        return MaskedError {
            flip_mean: 0.0,
            flip_p99: 0.0,
            pixels: 0,
        };
    }
    let mean = values.iter().map(|&v| v as f64).sum::<f64>() / values.len() as f64;
    values.sort_by(f32::total_cmp);
    let rank = ((values.len() as f64 * 0.99).ceil() as usize).clamp(1, values.len());
    MaskedError {
        flip_mean: mean as f32,
        flip_p99: values[rank - 1],
        pixels: values.len(),
    }
}

/// The pixels where `a` and `b` differ in any colour channel by at least `levels`
/// (8-bit levels): e.g. what a translucent layer covers, from a render with it and one
/// without.
pub fn difference_mask(a: &image::RgbaImage, b: &image::RgbaImage, levels: u8) -> Vec<bool> {
    assert_eq!(a.dimensions(), b.dimensions(), "image sizes differ");
    a.pixels()
        .zip(b.pixels())
        .map(|(p, q)| (0..3).any(|c| p[c].abs_diff(q[c]) >= levels))
        .collect()
}

/// The mean absolute difference over RGB, in 8-bit levels, of `test` against
/// `reference` over the pixels where `mask` is true (0 when there are none).
pub fn masked_mean_abs(
    reference: &image::RgbaImage,
    test: &image::RgbaImage,
    mask: &[bool],
) -> f64 {
    assert_eq!(
        reference.dimensions(),
        test.dimensions(),
        "image sizes differ"
    );
    assert_eq!(
        mask.len(),
        reference.pixels().len(),
        "one mask entry per pixel"
    );
    let (mut sum, mut n) = (0.0f64, 0usize);
    for ((p, q), &m) in reference.pixels().zip(test.pixels()).zip(mask) {
        if m {
            sum += (0..3).map(|c| p[c].abs_diff(q[c]) as f64).sum::<f64>() / 3.0;
            n += 1;
        }
    }
    if n == 0 {
        0.0
    } else {
        sum / n as f64
    }
}

/// A supersampled reference: each `factor`×`factor` block of the sRGB-encoded `image`
/// averaged in linear light (a box filter, as a display would integrate it).
///
/// # Panics
/// If the size is not a multiple of `factor`.
pub fn downsample(image: &image::RgbaImage, factor: u32) -> image::RgbaImage {
    let (w, h) = image.dimensions();
    assert!(
        factor > 0 && w % factor == 0 && h % factor == 0,
        "size not a multiple of {factor}"
    );
    let n = (factor * factor) as f32;
    image::RgbaImage::from_fn(w / factor, h / factor, |x, y| {
        let mut sum = [0.0f32; 3];
        for dy in 0..factor {
            for dx in 0..factor {
                let p = image.get_pixel(x * factor + dx, y * factor + dy);
                for (c, s) in sum.iter_mut().enumerate() {
                    *s += crate::srgb::decode8(p[c]);
                }
            }
        }
        let [r, g, b] = sum.map(|s| crate::srgb::encode8(s / n));
        image::Rgba([r, g, b, 255])
    })
}

/// The pixels of the downsampled image whose `factor`×`factor` block in `supersampled`
/// spans at least `levels` of 8-bit luma: the edges, where anti-aliasing acts.
pub fn edge_mask(supersampled: &image::RgbaImage, factor: u32, levels: u8) -> Vec<bool> {
    let (w, h) = supersampled.dimensions();
    let (w, h) = (w / factor, h / factor);
    let luma =
        |p: &image::Rgba<u8>| 0.299 * p[0] as f32 + 0.587 * p[1] as f32 + 0.114 * p[2] as f32;
    let mut mask = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let (mut lo, mut hi) = (f32::MAX, f32::MIN);
            for dy in 0..factor {
                for dx in 0..factor {
                    let l = luma(supersampled.get_pixel(x * factor + dx, y * factor + dy));
                    (lo, hi) = (lo.min(l), hi.max(l));
                }
            }
            mask.push(hi - lo >= levels as f32);
        }
    }
    mask
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masked_error_sees_only_the_masked_pixels() {
        let reference = image::RgbaImage::from_pixel(32, 16, image::Rgba([100, 120, 140, 255]));
        let mut test = reference.clone();
        // A bright square in the left half only.
        for y in 4..12 {
            for x in 4..12 {
                test.put_pixel(x, y, image::Rgba([250, 250, 250, 255]));
            }
        }
        let left: Vec<bool> = (0..32 * 16).map(|i| i % 32 < 16).collect();
        let right: Vec<bool> = left.iter().map(|&l| !l).collect();
        let whole = image_error(&reference, &test);
        let l = masked_error(&reference, &test, &left);
        let r = masked_error(&reference, &test, &right);
        assert_eq!(l.pixels, 256);
        assert!(l.flip_mean > 1.5 * whole.flip_mean, "{l:?} vs {whole:?}");
        assert!(r.flip_mean < l.flip_mean / 4.0, "{r:?}");
        assert!(l.flip_p99 > 0.5 && l.flip_p99 >= l.flip_mean);
        let none = masked_error(&reference, &test, &vec![false; 512]);
        assert_eq!(none.pixels, 0);
        assert_eq!(
            difference_mask(&reference, &test, 1)
                .iter()
                .filter(|&&m| m)
                .count(),
            64
        );
    }
}
