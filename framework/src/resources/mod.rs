//! GPU resources, each owning its GL object and freeing it on drop.

mod cube_map;
mod format;
mod preprocess;
mod render_target;
mod shader_program;
mod source_dir;
mod texture;
mod texture_array;
mod uniforms;
mod vertex_array;

pub use cube_map::{CubeFace, CubeMap};
pub use format::TextureFormat;
pub use preprocess::{preprocess, PreprocessedSource};
pub use render_target::{Attachment, DepthAttachment, RenderTarget, RenderTargetDesc};
pub use shader_program::{ShaderProgram, MAX_VIEWS};
pub use source_dir::{embedded_shaders, normalize, EmbeddedDir, SourceDir};
pub use texture::{Filter, Texture, Wrap};
pub use texture_array::TextureArray;
pub use uniforms::{UniformValue, Uniforms};
pub use vertex_array::{Mesh, Primitive, VertexArray, ATTRIBUTES};
