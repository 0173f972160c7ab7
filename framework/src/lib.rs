//! A RenderChimp-style teaching framework for real-time OpenGL in Rust.
//!
//! RenderChimp (M. Andersson, Lund University) was the C++ framework of the EDAN35
//! course. This crate keeps its nouns — [`World`], [`Camera`], [`Light`], [`Geometry`],
//! [`RenderTarget`], [`ShaderProgram`], [`Renderer`] — and replaces its clumsier parts:
//!
//! * no global state: a [`GlContext`] value owns the GL context and is passed around;
//! * GL objects are owned by Rust values and freed on `Drop`;
//! * uniforms are typed and their locations cached; unknown names warn once;
//! * every fallible call returns a [`Result`] whose error names file, line and cause;
//! * render targets have a format per attachment, sampleable depth, and can attach one
//!   face (or all six layers) of a [`CubeMap`].
//!
//! What it does *not* do: no SPIR-V, no multi-threaded GL, no resource streaming, no
//! state tracking beyond the [`RenderState`] of the program being drawn.
//!
//! # Coordinate spaces
//! * **Local/model space**: a node's own frame. **World space**: right-handed, +Y up.
//! * **View space**: the camera looks down −Z with +Y up (RenderChimp's "front is −Z").
//! * **Clip/NDC**: OpenGL's, depth −1..1 mapped to window depth 0..1.
//! * **Cube maps**: OpenGL's convention (see [`CubeFace`]).
#![warn(missing_docs)]

pub mod context;
pub mod demo_env;
mod error;
pub mod fly_camera;
pub mod image_io;
#[cfg(feature = "metrics")]
pub mod metrics;
pub mod render;
pub mod resources;
pub mod scene;
pub mod shapes;
#[cfg(feature = "window")]
pub mod window;

pub use context::{Backend, BackendChoice, Capabilities, GlContext, HeadlessContext};
pub use error::{Error, Result};
pub use render::{CameraView, DeferredRenderer, RenderState, Renderer};
pub use resources::{Attachment, DepthAttachment, RenderTarget, RenderTargetDesc};
pub use resources::{
    CubeFace, CubeMap, ShaderProgram, Texture, TextureFormat, UniformValue, Uniforms, VertexArray,
};
pub use scene::{Camera, Geometry, Light, NodeId, NodeKind, Projection, Transform, World};

/// The shared handle to the GL function table. Every resource keeps one so that it can
/// free its GL object on drop. Resources must be dropped while their context is current.
pub type Gl = std::rc::Rc<glow::Context>;

/// The folder with the project's GLSL files: `$FRAMEWORK_SHADERS` if set, else the
/// repository's `shaders/` (found from this crate's manifest directory at build time).
pub fn shader_dir() -> std::path::PathBuf {
    match std::env::var_os("FRAMEWORK_SHADERS") {
        Some(dir) => dir.into(),
        None => std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shaders"),
    }
}

/// The folder with the project's assets: `$FRAMEWORK_ASSETS` if set, else the
/// repository's `assets/`.
pub fn asset_dir() -> std::path::PathBuf {
    match std::env::var_os("FRAMEWORK_ASSETS") {
        Some(dir) => dir.into(),
        None => std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets"),
    }
}
