//! GPU resources, each owning its GL object and freeing it on drop, and the pipelines
//! (program + render state) that draws use.
//!
//! The lowest layer above the context: it imports neither [`crate::scene`] nor
//! [`crate::render`], which both build on it.

mod auto_uniform;
mod cube_map;
mod format;
mod pipeline;
mod preprocess;
mod render_state;
mod render_target;
mod shader_program;
mod source_dir;
mod texture;
mod texture_array;
mod uniforms;
mod vertex_array;

pub use auto_uniform::{AutoInputs, AutoUniform, AutoValue};
pub use cube_map::{CubeFace, CubeMap};
pub use format::TextureFormat;
pub use pipeline::Pipeline;
pub use preprocess::{preprocess, PreprocessedSource};
pub use render_state::{Blend, Cull, DepthFunc, RenderState, Stencil};
pub use render_target::{Attachment, DepthAttachment, RenderTarget, RenderTargetDesc};
pub(crate) use shader_program::TextureUnits;
pub use shader_program::{ShaderProgram, FULLSCREEN_VS, MAX_VIEWS};
pub use source_dir::{embedded_shaders, normalize, EmbeddedDir, SourceDir};
pub use texture::{Filter, Texture, Wrap};
pub use texture_array::TextureArray;
pub use uniforms::{UniformValue, Uniforms};
pub use vertex_array::{Mesh, Primitive, VertexArray, ATTRIBUTES};
