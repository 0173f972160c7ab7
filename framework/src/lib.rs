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
//! state tracking beyond the [`RenderState`] of the [`Pipeline`] being drawn.
//!
//! # Layers
//! `context` (GL contexts and capabilities) → `resources` (GL objects, programs,
//! pipelines) → `scene` (the node graph) → `render` (passes, deferred shading, cube
//! capture, the frame graph) → `window`. Each imports only the layers before it;
//! [`depth`] is the depth convention all of them share.
//!
//! # Coordinate spaces
//! * **Local/model space**: a node's own frame. **World space**: right-handed, +Y up.
//! * **View space**: the camera looks down −Z with +Y up (RenderChimp's "front is −Z").
//! * **Clip/NDC**: x, y as OpenGL's; depth is **reversed-Z**, 0..1 (`glClipControl`):
//!   near → 1, far → 0, into a 32-bit float depth buffer ([`depth`]).
//! * **Cube maps**: OpenGL's convention (see [`CubeFace`]).
#![warn(missing_docs)]

pub mod content_budget;
pub mod context;
pub mod depth;
mod error;
pub mod fly_camera;
pub mod frame_times;
pub mod gltf_model;
pub mod image_io;
pub mod input_file;
#[cfg(feature = "metrics")]
pub mod metrics;
pub mod obj;
pub mod orbit_camera;
pub mod output_file;
pub mod render;
pub mod resources;
pub mod scene;
pub mod shapes;
pub mod srgb;
#[cfg(feature = "window")]
pub mod window;

pub use context::{Backend, BackendChoice, Capabilities, GlContext, HeadlessContext};
pub use error::{Error, Result};
pub use render::{CameraView, DeferredRenderer, Renderer};
pub use resources::{Attachment, DepthAttachment, RenderTarget, RenderTargetDesc};
pub use resources::{
    CubeFace, CubeMap, ShaderProgram, Texture, TextureFormat, UniformValue, Uniforms, VertexArray,
};
pub use resources::{Pipeline, RenderState, SourceDir};
pub use scene::{Camera, Geometry, Light, NodeId, NodeKind, Projection, Transform, World};

/// The shared handle to the GL function table. Every resource keeps one so that it can
/// free its GL object on drop. Resources must be dropped while their context is current.
pub type Gl = std::rc::Rc<glow::Context>;

/// The environment variable naming a shader folder that replaces the embedded copy.
pub const SHADERS_ENV: &str = "FRAMEWORK_SHADERS";

/// The environment variable naming an asset folder that replaces the embedded assets.
pub const ASSETS_ENV: &str = "FRAMEWORK_ASSETS";

/// The project's GLSL files: the folder `$FRAMEWORK_SHADERS` if set (read from disk, so
/// edits show on reload), else the copy of `shaders/` compiled into the binary.
pub fn shader_dir() -> resources::SourceDir {
    match std::env::var_os(SHADERS_ENV) {
        Some(dir) if !dir.is_empty() => resources::SourceDir::disk(dir),
        _ => resources::embedded_shaders(),
    }
}

/// The asset folder `$FRAMEWORK_ASSETS`, when set; programs use their embedded assets
/// otherwise.
pub fn asset_override() -> Option<std::path::PathBuf> {
    std::env::var_os(ASSETS_ENV)
        .filter(|d| !d.is_empty())
        .map(Into::into)
}
