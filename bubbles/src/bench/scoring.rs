//! Scoring a row against the reference: ꟻLIP and PSNR over the whole image, and ꟻLIP
//! over the bubbles' own pixels (where the reference frame differs from its backdrop).

use super::{Measured, Row};
use crate::Error;
use framework::metrics::image_error;

/// The reference frames and, per frame, which pixels are the bubbles'.
pub struct Reference {
    /// The reference's frames.
    pub images: Vec<image::RgbaImage>,
    /// Per frame: the pixels where the frame differs from its backdrop.
    pub masks: Vec<Vec<bool>>,
}

impl Reference {
    /// From the reference run (kept with [`Keep::ImagesAndBackdrops`]).
    pub fn of(m: &Measured) -> Reference {
        let masks = m
            .images
            .iter()
            .zip(&m.backdrops)
            .map(|(a, b)| framework::metrics::difference_mask(a, b, 1))
            .collect();
        Reference {
            images: m.images.clone(),
            masks,
        }
    }

    /// The mean share of the image that is bubble.
    pub fn coverage(&self) -> f64 {
        let n = self.masks.len().max(1) as f64;
        self.masks
            .iter()
            .map(|m| m.iter().filter(|&&b| b).count() as f64 / m.len().max(1) as f64)
            .sum::<f64>()
            / n
    }
}

/// Fills in a row's errors: `images` against the reference frames, frame by frame.
/// Refuses a reference that is empty, or of another length, or that has no bubble
/// pixels at all: a row scored against nothing would read as perfect.
pub fn score(
    row: &mut Row,
    images: &[image::RgbaImage],
    reference: &Reference,
) -> Result<(), Error> {
    if reference.images.is_empty()
        || reference.images.len() != images.len()
        || reference.masks.len() != images.len()
    {
        return Err(Error::Input(format!(
            "bench: row {} has {} frames but the reference has {} (and {} masks)",
            row.config,
            images.len(),
            reference.images.len(),
            reference.masks.len()
        )));
    }
    if reference.masks.iter().all(|m| !m.contains(&true)) {
        return Err(Error::Input(format!(
            "bench: no bubble is in view in scene {}: nothing to judge",
            row.scene
        )));
    }
    let (mut mean, mut p99, mut psnr, mut bmean, mut bp99) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for ((a, b), mask) in reference.images.iter().zip(images).zip(&reference.masks) {
        let e = image_error(a, b);
        mean += e.flip_mean as f64;
        p99 += e.flip_p99 as f64;
        psnr += e.psnr_db.min(100.0);
        let m = framework::metrics::masked_error(a, b, mask);
        bmean += m.flip_mean as f64;
        bp99 += m.flip_p99 as f64;
    }
    let n = images.len() as f64;
    (row.flip_mean, row.flip_p99, row.psnr_db) = (mean / n, p99 / n, psnr / n);
    (row.flip_bubbles_mean, row.flip_bubbles_p99) = (bmean / n, bp99 / n);
    Ok(())
}
