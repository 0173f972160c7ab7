//! What the current context can do, read once at start. Optional features are
//! detected here and never assumed elsewhere.

use glow::HasContext;

/// The driver's identity and the optional features the framework uses.
#[derive(Clone, Debug)]
pub struct Capabilities {
    /// `GL_RENDERER`, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    pub renderer: String,
    /// `GL_VERSION`.
    pub version: String,
    /// `GL_VENDOR`.
    pub vendor: String,
    /// Major GL version.
    pub major: u32,
    /// Minor GL version.
    pub minor: u32,
    /// `GL_KHR_debug` (or GL 4.3): debug messages are routed to `log`.
    pub khr_debug: bool,
    /// Timer queries (`GL_ARB_timer_query` or GL 3.3).
    pub timer_query: bool,
    /// `GL_ARB_shader_viewport_layer_array`: `gl_Layer` from the vertex shader.
    pub viewport_layer_array: bool,
    /// Seamless cube-map filtering (`GL_ARB_seamless_cube_map` or GL 3.2).
    pub seamless_cube_map: bool,
    /// `GL_MAX_TEXTURE_SIZE`.
    pub max_texture_size: u32,
    /// `GL_MAX_CUBE_MAP_TEXTURE_SIZE`.
    pub max_cube_map_size: u32,
    /// `GL_MAX_RENDERBUFFER_SIZE`.
    pub max_renderbuffer_size: u32,
    /// `GL_MAX_ARRAY_TEXTURE_LAYERS`.
    pub max_array_layers: u32,
    /// Reversed-Z is possible: `glClipControl` (GL 4.5 or `GL_ARB_clip_control`).
    pub clip_control: bool,
    /// `GL_MAX_COLOR_ATTACHMENTS`.
    pub max_color_attachments: u32,
    /// `GL_MAX_SAMPLES`.
    pub max_samples: u32,
}

impl Capabilities {
    pub(crate) fn query(gl: &glow::Context) -> Self {
        let ext = gl.supported_extensions();
        let has = |name: &str| ext.contains(name);
        let v = gl.version();
        let (major, minor) = (v.major, v.minor);
        let at_least = |a: u32, b: u32| (major, minor) >= (a, b);
        let int = |pname| unsafe { gl.get_parameter_i32(pname).max(0) as u32 };
        unsafe {
            Capabilities {
                renderer: gl.get_parameter_string(glow::RENDERER),
                version: gl.get_parameter_string(glow::VERSION),
                vendor: gl.get_parameter_string(glow::VENDOR),
                major,
                minor,
                khr_debug: has("GL_KHR_debug") || at_least(4, 3),
                timer_query: has("GL_ARB_timer_query") || at_least(3, 3),
                viewport_layer_array: has("GL_ARB_shader_viewport_layer_array"),
                seamless_cube_map: has("GL_ARB_seamless_cube_map") || at_least(3, 2),
                max_texture_size: int(glow::MAX_TEXTURE_SIZE),
                max_cube_map_size: int(glow::MAX_CUBE_MAP_TEXTURE_SIZE),
                max_renderbuffer_size: int(glow::MAX_RENDERBUFFER_SIZE),
                max_array_layers: int(glow::MAX_ARRAY_TEXTURE_LAYERS),
                clip_control: has("GL_ARB_clip_control") || at_least(4, 5),
                max_color_attachments: int(glow::MAX_COLOR_ATTACHMENTS),
                max_samples: int(glow::MAX_SAMPLES),
            }
        }
    }
}
