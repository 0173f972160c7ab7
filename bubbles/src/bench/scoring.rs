//! Scoring a row against the reference: ꟻLIP and PSNR over the whole image, and ꟻLIP
//! over the bubbles' pixels — those where the reference frame or the row's own frame
//! differs from its backdrop, so that a bubble a row draws where the reference has none
//! is judged too. Frames weigh by their bubble pixels: a frame without any adds
//! nothing (it neither dilutes the mean nor counts as perfect).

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
        Reference {
            images: m.images.clone(),
            masks: bubble_masks(m),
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

/// Fills in a row's errors: its frames against the reference's, frame by frame.
/// `row_masks` are the row's own bubble pixels (its frames against their backdrops).
/// Refuses a reference that is empty, or of another length, or a run with no bubble
/// pixels at all: a row scored against nothing would read as perfect.
pub fn score(
    row: &mut Row,
    images: &[image::RgbaImage],
    row_masks: &[Vec<bool>],
    reference: &Reference,
) -> Result<(), Error> {
    if reference.images.is_empty()
        || reference.images.len() != images.len()
        || reference.masks.len() != images.len()
        || row_masks.len() != images.len()
    {
        return Err(Error::Input(format!(
            "bench: row {} has {} frames but the reference has {} (and {} masks)",
            row.config,
            images.len(),
            reference.images.len(),
            reference.masks.len()
        )));
    }
    let (mut mean, mut p99, mut psnr, mut bmean, mut bp99) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut pixels = 0usize;
    let frames = reference.images.iter().zip(images);
    for (((a, b), theirs), ours) in frames.zip(&reference.masks).zip(row_masks) {
        let e = image_error(a, b);
        mean += e.flip_mean as f64;
        p99 += e.flip_p99 as f64;
        psnr += e.psnr_db.min(100.0);
        let union: Vec<bool> = theirs.iter().zip(ours).map(|(t, o)| *t || *o).collect();
        let m = framework::metrics::masked_error(a, b, &union);
        bmean += m.flip_mean as f64 * m.pixels as f64;
        bp99 += m.flip_p99 as f64 * m.pixels as f64;
        pixels += m.pixels;
    }
    if pixels == 0 {
        return Err(Error::Input(format!(
            "bench: no bubble is in view in scene {} (row {}): nothing to judge",
            row.scene, row.config
        )));
    }
    let n = images.len() as f64;
    (row.flip_mean, row.flip_p99, row.psnr_db) = (mean / n, p99 / n, psnr / n);
    let weight = pixels as f64;
    (row.flip_bubbles_mean, row.flip_bubbles_p99) = (bmean / weight, bp99 / weight);
    Ok(())
}

/// The bubble pixels of each frame of a run kept with its backdrops.
pub fn bubble_masks(m: &Measured) -> Vec<Vec<bool>> {
    m.images
        .iter()
        .zip(&m.backdrops)
        .map(|(a, b)| framework::metrics::difference_mask(a, b, 1))
        .collect()
}
