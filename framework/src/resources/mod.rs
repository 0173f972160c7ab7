//! GPU resources, each owning its GL object and freeing it on drop.

mod cube_map;
mod format;
mod preprocess;
mod render_target;
mod shader_program;
mod texture;
mod uniforms;
mod vertex_array;

pub use cube_map::{CubeFace, CubeMap};
pub use format::TextureFormat;
pub use preprocess::{preprocess, PreprocessedSource};
pub use render_target::{Attachment, DepthAttachment, RenderTarget, RenderTargetDesc};
pub use shader_program::ShaderProgram;
pub use texture::{Filter, Texture, Wrap};
pub use uniforms::{UniformValue, Uniforms};
pub use vertex_array::{Mesh, Primitive, VertexArray, ATTRIBUTES};
