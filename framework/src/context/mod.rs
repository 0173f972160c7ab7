//! GL contexts: headless EGL, headless OSMesa, and (in [`crate::window`]'s run loop) a
//! desktop window. All three hand the rest of the framework the same [`GlContext`]:
//! a loaded function table, its [`Capabilities`] and a [`DebugLog`].
//!
//! Everything renders into framebuffer objects; a backend only supplies a current
//! GL 3.3+ core context (and, for the window, presents the final image).

mod capabilities;
mod crash_probe;
mod debug;
mod egl;
#[cfg(feature = "osmesa")]
mod osmesa;

pub use capabilities::Capabilities;
pub use debug::DebugLog;

use crate::{Error, Gl, Result};
use glow::HasContext;
use std::rc::Rc;

/// The environment variable that picks the headless backend when no flag is given.
pub const BACKEND_ENV: &str = "FRAMEWORK_BACKEND";

/// A GL context backend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Backend {
    /// Headless EGL on the device platform, surfaceless.
    Egl,
    /// Headless libOSMesa, loaded at run time.
    Osmesa,
    /// A desktop window (winit + glutin).
    Window,
}

impl Backend {
    /// The lower-case name used on command lines.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Egl => "egl",
            Backend::Osmesa => "osmesa",
            Backend::Window => "window",
        }
    }
}

/// Which headless backend to start: one by name, or `auto` (EGL, then OSMesa).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BackendChoice {
    /// Try EGL, then OSMesa; report every attempt if all fail.
    #[default]
    Auto,
    /// Only EGL.
    Egl,
    /// Only OSMesa.
    Osmesa,
}

impl std::str::FromStr for BackendChoice {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "auto" => Ok(BackendChoice::Auto),
            "egl" => Ok(BackendChoice::Egl),
            "osmesa" => Ok(BackendChoice::Osmesa),
            other => Err(format!(
                "unknown backend '{other}' (expected egl, osmesa or auto)"
            )),
        }
    }
}

impl BackendChoice {
    /// The choice named by `$FRAMEWORK_BACKEND`, or `Auto` when it is unset.
    pub fn from_env() -> std::result::Result<Self, String> {
        match std::env::var(BACKEND_ENV) {
            Ok(v) if !v.is_empty() => v.parse(),
            _ => Ok(BackendChoice::Auto),
        }
    }
}

/// A current GL context as the rest of the framework sees it.
pub struct GlContext {
    gl: Gl,
    /// `glIsVertexArray`, which glow's context trait lacks (for leak checks).
    is_vertex_array: Option<extern "system" fn(u32) -> u8>,
    caps: Capabilities,
    debug: DebugLog,
    backend: Backend,
}

impl GlContext {
    /// Wraps a freshly loaded function table: checks the version, reads the
    /// capabilities, routes `KHR_debug` output to `log` and sets the framework's
    /// global GL state (seamless cube maps).
    ///
    /// `load` finds GL entry points by name (for `glClipControl`, which glow's context
    /// trait lacks; see `depth.rs`).
    pub(crate) fn new(
        mut gl: glow::Context,
        backend: Backend,
        load: &mut dyn FnMut(&std::ffi::CStr) -> *const std::ffi::c_void,
    ) -> Result<Self> {
        let caps = Capabilities::query(&gl);
        if (caps.major, caps.minor) < (3, 3) {
            return Err(Error::GlTooOld {
                found: caps.version.clone(),
            });
        }
        let debug = DebugLog::install(&mut gl, &caps);
        let pointer = load(c"glIsVertexArray");
        let is_vertex_array = (!pointer.is_null()).then(|| {
            // SAFETY: the driver's address for `GLboolean glIsVertexArray(GLuint)`.
            unsafe {
                std::mem::transmute::<*const std::ffi::c_void, extern "system" fn(u32) -> u8>(
                    pointer,
                )
            }
        });
        if !crate::depth::enable_clip_control(&gl, load) {
            log::warn!(
                "{}: no glClipControl (GL 4.5 or GL_ARB_clip_control): reversed-Z depth runs \
                 at reduced precision",
                caps.renderer
            );
        }
        unsafe {
            if caps.seamless_cube_map {
                gl.enable(glow::TEXTURE_CUBE_MAP_SEAMLESS);
            }
        }
        log::info!(
            "{}: GL_RENDERER = {}, GL_VERSION = {}",
            backend.name(),
            caps.renderer,
            caps.version
        );
        Ok(GlContext {
            gl: Rc::new(gl),
            is_vertex_array,
            caps,
            debug,
            backend,
        })
    }

    /// The GL function table, shared with every resource made from it.
    pub fn gl(&self) -> &Gl {
        &self.gl
    }

    /// Whether `name` is a live vertex array object (`glIsVertexArray`; false where the
    /// driver did not give the entry point).
    pub fn is_vertex_array(&self, name: u32) -> bool {
        self.is_vertex_array.is_some_and(|f| f(name) != 0)
    }

    /// What this context can do.
    pub fn caps(&self) -> &Capabilities {
        &self.caps
    }

    /// Which backend made this context.
    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// GL errors seen so far: `KHR_debug` error messages plus any `glGetError` codes
    /// pending now (which this call drains).
    pub fn gl_error_count(&self) -> u32 {
        let mut pending = 0;
        unsafe {
            while self.gl.get_error() != glow::NO_ERROR {
                pending += 1;
                if pending > 64 {
                    break;
                }
            }
        }
        self.debug.error_count() + pending
    }

    /// The debug log (messages and counts).
    pub fn debug_log(&self) -> &DebugLog {
        &self.debug
    }
}

/// A headless context: EGL or OSMesa, current on this thread until dropped.
///
/// Dereferences to [`GlContext`]. Drop every resource made from it before it.
pub struct HeadlessContext {
    // Field order is drop order: the function table goes before the context itself.
    context: GlContext,
    _keep: Keep,
}

// Held only for their `Drop`, which destroys the context.
#[allow(dead_code)]
enum Keep {
    Egl(egl::EglHeadless),
    #[cfg(feature = "osmesa")]
    Osmesa(osmesa::OsmesaHeadless),
}

impl HeadlessContext {
    /// Starts a headless context with the given choice. `Auto` tries EGL then OSMesa
    /// and, if both fail, returns [`Error::NoBackend`] listing each attempt.
    pub fn new(choice: BackendChoice) -> Result<Self> {
        match choice {
            BackendChoice::Egl => Self::egl(),
            BackendChoice::Osmesa => Self::osmesa(),
            BackendChoice::Auto => {
                let mut attempts = Vec::new();
                for start in [Self::egl as fn() -> Result<Self>, Self::osmesa] {
                    match start() {
                        Ok(ctx) => return Ok(ctx),
                        Err(e) => {
                            log::warn!("{e}");
                            attempts.push(Self::backend_of(&e));
                        }
                    }
                }
                Err(Error::NoBackend { attempts })
            }
        }
    }

    /// The backend named by `$FRAMEWORK_BACKEND` (default `auto`).
    pub fn from_env() -> Result<Self> {
        let choice = BackendChoice::from_env().map_err(|reason| Error::BackendUnavailable {
            backend: BACKEND_ENV,
            reason,
        })?;
        Self::new(choice)
    }

    fn backend_of(e: &Error) -> (&'static str, String) {
        match e {
            Error::BackendUnavailable { backend, reason } => (backend, reason.clone()),
            other => ("?", other.to_string()),
        }
    }

    /// Headless EGL (device platform, surfaceless).
    pub fn egl() -> Result<Self> {
        crash_probe::survives(|| egl::EglHeadless::new().is_ok()).map_err(|reason| {
            Error::BackendUnavailable {
                backend: "egl",
                reason,
            }
        })?;
        let (keep, gl) = egl::EglHeadless::new()?;
        Ok(HeadlessContext {
            context: GlContext::new(gl, Backend::Egl, &mut |n| keep.proc_address(n))?,
            _keep: Keep::Egl(keep),
        })
    }

    /// Headless OSMesa. Fails with "backend unavailable" when the library is missing
    /// or the crate was built without the `osmesa` feature.
    pub fn osmesa() -> Result<Self> {
        #[cfg(feature = "osmesa")]
        {
            osmesa::check_environment()?;
            crash_probe::survives(|| osmesa::OsmesaHeadless::new().is_ok()).map_err(|reason| {
                Error::BackendUnavailable {
                    backend: "osmesa",
                    reason,
                }
            })?;
            let (keep, gl) = osmesa::OsmesaHeadless::new()?;
            Ok(HeadlessContext {
                context: GlContext::new(gl, Backend::Osmesa, &mut |n| keep.proc_address(n))?,
                _keep: Keep::Osmesa(keep),
            })
        }
        #[cfg(not(feature = "osmesa"))]
        Err(Error::BackendUnavailable {
            backend: "osmesa",
            reason: "built without the `osmesa` feature".into(),
        })
    }
}

impl std::ops::Deref for HeadlessContext {
    type Target = GlContext;
    fn deref(&self) -> &GlContext {
        &self.context
    }
}
