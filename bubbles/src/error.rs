//! The bubbles program's error: bad input (exit status 2) or a failure of the framework.

use crate::cli::scene::SceneError;

/// Everything that can go wrong, each with a one-line message naming the file.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A scene file is wrong.
    #[error("{0}")]
    Scene(#[from] SceneError),
    /// Some other input is wrong (an argument, an asset).
    #[error("{0}")]
    Input(String),
    /// GL, a shader, an image file.
    #[error("{0}")]
    Framework(#[from] framework::Error),
    /// Writing an output file.
    #[error("{}: {source}", .path.display())]
    Io {
        /// The file.
        path: std::path::PathBuf,
        /// The error.
        source: std::io::Error,
    },
}
