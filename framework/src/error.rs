//! The one error type of the framework. Every variant names what failed and where.

use std::path::PathBuf;

/// A framework error. Its `Display` is one line meant for a user.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A GL backend could not be started.
    #[error("backend unavailable: {backend}: {reason}")]
    BackendUnavailable {
        /// Which backend.
        backend: &'static str,
        /// Why it failed.
        reason: String,
    },
    /// `auto` tried every backend and all failed.
    #[error("no GL backend could be started: {}", .attempts.iter().map(|(b, e)| format!("{b}: {e}")).collect::<Vec<_>>().join("; "))]
    NoBackend {
        /// Each backend tried and its error.
        attempts: Vec<(&'static str, String)>,
    },
    /// The context is older than the framework needs.
    #[error("OpenGL {found} is too old: the framework needs 3.3 core")]
    GlTooOld {
        /// The version string the driver reported.
        found: String,
    },
    /// A file could not be read.
    #[error("{}: {source}", .path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A shader source problem found by the preprocessor (bad `#include`, cycle).
    #[error("{}:{line}: {message}", .file.display())]
    ShaderSource {
        /// The file with the directive.
        file: PathBuf,
        /// 1-based line of the directive.
        line: u32,
        /// What is wrong.
        message: String,
    },
    /// The GLSL compiler rejected a shader.
    #[error("{}:{line}: {message}", .file.display())]
    ShaderCompile {
        /// The file (after resolving includes) where the error is.
        file: PathBuf,
        /// 1-based line in that file (0 when the driver gave none).
        line: u32,
        /// The compiler's first error message.
        message: String,
        /// The full compiler log, with file names substituted.
        log: String,
    },
    /// Linking a program failed.
    #[error("program {program}: link failed: {log}")]
    ShaderLink {
        /// The program's name.
        program: String,
        /// The linker log.
        log: String,
    },
    /// A framebuffer object is not complete.
    #[error("render target '{name}' is incomplete: {status}")]
    IncompleteTarget {
        /// The target's name.
        name: String,
        /// The GL status, by name.
        status: String,
    },
    /// An image file could not be decoded or has the wrong shape.
    #[error("{}: {reason}", .path.display())]
    Image {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// A resource was described in a way GL cannot make.
    #[error("{what}: {reason}")]
    Invalid {
        /// The resource.
        what: String,
        /// What is wrong.
        reason: String,
    },
    /// An output path cannot be written safely (it is a device, a folder, a missing
    /// folder's child, …); nothing was written.
    #[error("{}: {reason}", .path.display())]
    Output {
        /// The path as given.
        path: PathBuf,
        /// Why it is refused.
        reason: String,
    },
    /// An input file is not something the program can read in bounded time and space.
    #[error("{}: {reason}", .path.display())]
    Input {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The frame would need more memory than allowed, or more than the driver can make.
    #[error("{0}")]
    Budget(String),
    /// GL itself failed (object creation, a reported error).
    #[error("GL error: {0}")]
    Gl(String),
}

/// The framework's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}
