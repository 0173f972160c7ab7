//! Image error metrics: ꟻLIP (the `nv-flip` crate, mean and 99th percentile), PSNR and
//! the largest channel difference. Used by the golden-image tests and the benchmark.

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
