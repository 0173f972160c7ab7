//! The assets a default run needs, compiled into the binary so that a copied or
//! `cargo install`ed `bubbles` runs anywhere. `$FRAMEWORK_ASSETS` (or `--asset-dir`)
//! names a folder that replaces them, read from disk.

use std::path::PathBuf;

/// `assets/scenes/default.toml`.
pub const DEFAULT_SCENE: &str = include_str!("../../../assets/scenes/default.toml");

/// `assets/scenes/bench-busy.toml`, the benchmark's second scene.
pub const BUSY_SCENE: &str = include_str!("../../../assets/scenes/bench-busy.toml");

/// `assets/thin_film_gradient.png` (made by `bubbles gradient`).
pub const GRADIENT_PNG: &[u8] = include_bytes!("../../../assets/thin_film_gradient.png");

/// Where messages say an embedded asset came from.
pub fn embedded_name(rel: &str) -> PathBuf {
    PathBuf::from(format!("embedded assets/{rel}"))
}

/// The asset `rel` on disk, when an asset folder replaces the embedded copies.
pub fn on_disk(rel: &str) -> Option<PathBuf> {
    framework::asset_override().map(|dir| dir.join(rel))
}
