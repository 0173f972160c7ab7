//! Image files: loading with errors that name the file (through the bounded reader),
//! and PNG writing through [`crate::output_file`], which never destroys what is at the
//! path and never leaves a half-written image behind.

use crate::content_budget::{ContentBudget, BYTES_PER_TEXEL};
use crate::output_file::OutputFile;
use crate::{Error, Result};
use std::path::Path;

/// PNG files larger than this are refused before decoding (a 16384² RGBA image
/// compresses far below it).
pub const MAX_PNG_BYTES: u64 = 256 << 20;

/// Loads any PNG as 8-bit RGBA.
pub fn load_rgba(path: &Path) -> Result<image::RgbaImage> {
    let bytes = crate::input_file::read_bounded(path, MAX_PNG_BYTES, "PNG files")?;
    decode_png(bytes, path)
}

/// Loads a PNG or JPEG texture as 8-bit RGBA (a model's material image), refused by
/// its header before it is decoded when it is larger than the driver's textures or than
/// what is left of `budget` ([`decode_texture`]).
pub fn load_texture_image(path: &Path, budget: &mut ContentBudget) -> Result<image::RgbaImage> {
    let bytes = crate::input_file::read_bounded(path, MAX_PNG_BYTES, "texture images")?;
    decode_texture(bytes, path, budget)
}

/// Decodes a PNG or JPEG texture as 8-bit RGBA; `path` names it in messages. Its header
/// is read first: an image wider or taller than the budget's `max_texture_size` is refused
/// by that limit's name (the driver could not hold it), and its texels are charged to
/// `budget` before a byte is decoded (a 375 KB PNG can declare 11000² texels).
pub fn decode_texture(
    bytes: Vec<u8>,
    path: &Path,
    budget: &mut ContentBudget,
) -> Result<image::RgbaImage> {
    let bad = |reason: String| Error::Image {
        path: path.to_path_buf(),
        reason,
    };
    let reader = || {
        image::ImageReader::new(std::io::Cursor::new(&bytes))
            .with_guessed_format()
            .map_err(|e| bad(format!("cannot read: {e}")))
    };
    let (w, h) = reader()?
        .into_dimensions()
        .map_err(|e| bad(format!("not a readable PNG or JPEG image: {e}")))?;
    let max = budget.limits.max_texture_size;
    if w > max || h > max {
        return Err(bad(format!(
            "{w}x{h} is larger than the driver's textures (GL_MAX_TEXTURE_SIZE = {max})"
        )));
    }
    budget.charge_each(
        path,
        &format!("a {w}x{h} texture"),
        w as u64 * h as u64,
        BYTES_PER_TEXEL,
    )?;
    let mut reader = reader()?;
    reader.limits(image::Limits::default());
    let image = reader
        .decode()
        .map_err(|e| bad(format!("not a readable PNG or JPEG image: {e}")))?;
    Ok(image.into_rgba8())
}

/// Decodes PNG `bytes` as 8-bit RGBA; `path` names them in messages.
pub fn decode_png(bytes: Vec<u8>, path: &Path) -> Result<image::RgbaImage> {
    let mut reader =
        image::ImageReader::with_format(std::io::Cursor::new(bytes), image::ImageFormat::Png);
    // The image crate's own limits bound what a small file may ask to allocate.
    reader.limits(image::Limits::default());
    let image = reader.decode().map_err(|e| Error::Image {
        path: path.to_path_buf(),
        reason: format!("not a readable PNG: {e}"),
    })?;
    Ok(image.to_rgba8())
}

/// Radiance `.hdr` files larger than this are refused before decoding.
pub const MAX_HDR_BYTES: u64 = 512 << 20;
/// The largest panorama width accepted (8k: 8192×4096, 400 MB of f32 RGB).
pub const MAX_HDR_SIDE: u32 = 8192;

/// A linear HDR image: RGB floats, rows top first.
#[derive(Clone, Debug)]
pub struct HdrImage {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// `width × height` RGB triples, every component finite and ≥ 0.
    pub rgb: Vec<[f32; 3]>,
}

/// Loads a Radiance RGBE `.hdr` file as an equirectangular panorama: 2:1 (±1 texel),
/// at least 8×4 and at most [`MAX_HDR_SIDE`] wide, checked from the header before the
/// pixels are decoded; a corrupt or truncated file is an error naming it.
pub fn load_hdr_panorama(path: &Path) -> Result<HdrImage> {
    let bytes = crate::input_file::read_bounded(path, MAX_HDR_BYTES, "HDR files")?;
    decode_hdr_panorama(bytes, path)
}

/// [`load_hdr_panorama`] of bytes already read; `path` names them in messages.
pub fn decode_hdr_panorama(bytes: Vec<u8>, path: &Path) -> Result<HdrImage> {
    use image::ImageDecoder;
    let bad = |reason: String| Error::Image {
        path: path.to_path_buf(),
        reason,
    };
    let decoder = image::codecs::hdr::HdrDecoder::new(std::io::Cursor::new(bytes))
        .map_err(|e| bad(format!("not a readable Radiance HDR file: {e}")))?;
    let (width, height) = decoder.dimensions();
    if !(8..=MAX_HDR_SIDE).contains(&width) || width.abs_diff(2 * height) > 1 {
        return Err(bad(format!(
            "{width}x{height} is not an equirectangular panorama (2:1, 8 ..= {MAX_HDR_SIDE} texels wide)"
        )));
    }
    let mut data = vec![0u8; decoder.total_bytes() as usize];
    decoder
        .read_image(&mut data)
        .map_err(|e| bad(format!("corrupt or truncated pixel data: {e}")))?;
    let rgb: Vec<[f32; 3]> = data
        .chunks_exact(12)
        .map(|c| {
            let f = |i: usize| f32::from_ne_bytes([c[i], c[i + 1], c[i + 2], c[i + 3]]);
            // RGBE cannot hold a NaN or a negative value; keep it that way for any input.
            [f(0), f(4), f(8)].map(|v| if v.is_finite() { v.max(0.0) } else { 0.0 })
        })
        .collect();
    Ok(HdrImage { width, height, rgb })
}

/// Checks `path` and writes `image` there as PNG (for one-output programs and tests;
/// programs with several outputs check them all first, see [`crate::output_file`]).
pub fn save_png(path: &Path, image: &image::RgbaImage) -> Result<()> {
    OutputFile::check(path)?.write_png(image)
}
