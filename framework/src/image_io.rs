//! Image files: loading with errors that name the file (through the bounded reader),
//! and PNG writing through [`crate::output_file`], which never destroys what is at the
//! path and never leaves a half-written image behind.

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

/// Checks `path` and writes `image` there as PNG (for one-output programs and tests;
/// programs with several outputs check them all first, see [`crate::output_file`]).
pub fn save_png(path: &Path, image: &image::RgbaImage) -> Result<()> {
    OutputFile::check(path)?.write_png(image)
}
