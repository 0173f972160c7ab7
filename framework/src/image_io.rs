//! Image files: loading with errors that name the file, and PNG writing that is atomic
//! (a temporary file in the same folder, then a rename), so a crash never leaves a
//! half-written image behind.

use crate::{Error, Result};
use std::path::{Path, PathBuf};

/// Loads any PNG as 8-bit RGBA.
pub fn load_rgba(path: &Path) -> Result<image::RgbaImage> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let image =
        image::load_from_memory_with_format(&bytes, image::ImageFormat::Png).map_err(|e| {
            Error::Image {
                path: path.to_path_buf(),
                reason: format!("not a readable PNG: {e}"),
            }
        })?;
    Ok(image.to_rgba8())
}

/// The temporary name used while writing `path`.
fn temporary_name(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

/// Checks, before any work, that `path` can be written: its folder exists and accepts a
/// file. Nothing is left behind.
pub fn check_writable(path: &Path) -> Result<()> {
    let tmp = temporary_name(path);
    std::fs::write(&tmp, b"").map_err(|e| Error::io(path, e))?;
    let _ = std::fs::remove_file(&tmp);
    Ok(())
}

/// Writes `image` as PNG to `path` atomically.
pub fn save_png(path: &Path, image: &image::RgbaImage) -> Result<()> {
    let tmp = temporary_name(path);
    let result = image
        .save_with_format(&tmp, image::ImageFormat::Png)
        .map_err(|e| Error::Image {
            path: path.to_path_buf(),
            reason: format!("cannot write PNG: {e}"),
        })
        .and_then(|()| std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e)));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
