//! Headless OSMesa: `libOSMesa.so.8` (falling back to `.so.6`) loaded at run time, so a
//! machine without it gets "backend unavailable", never a crash or a link error.
//! Mesa removed OSMesa in 25.1; on Debian 12 it is the package `libosmesa6`.
//!
//! OSMesa needs a colour buffer to make a context current. The framework renders into
//! FBOs only, so a 1×1 buffer is enough and is kept alive with the context.

use crate::{Error, Result};
use libloading::Library;
use std::ffi::{c_char, c_int, c_void, CStr};

// From Mesa's GL/osmesa.h.
const OSMESA_FORMAT: c_int = 0x22;
const OSMESA_RGBA: c_int = 0x1908; // = GL_RGBA
const OSMESA_DEPTH_BITS: c_int = 0x30;
const OSMESA_STENCIL_BITS: c_int = 0x31;
const OSMESA_ACCUM_BITS: c_int = 0x32;
const OSMESA_PROFILE: c_int = 0x33;
const OSMESA_CORE_PROFILE: c_int = 0x34;
const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;
const GL_UNSIGNED_BYTE: u32 = 0x1401;

type OsmesaContext = *mut c_void;
type CreateContextAttribs = unsafe extern "C" fn(*const c_int, OsmesaContext) -> OsmesaContext;
type MakeCurrent = unsafe extern "C" fn(OsmesaContext, *mut c_void, u32, c_int, c_int) -> u8;
type DestroyContext = unsafe extern "C" fn(OsmesaContext);
type GetProcAddress = unsafe extern "C" fn(*const c_char) -> *const c_void;

pub(crate) struct OsmesaHeadless {
    context: OsmesaContext,
    destroy: DestroyContext,
    get_proc: GetProcAddress,
    _buffer: Box<[u8; 4]>,
    // Last: the library must outlive every pointer taken from it.
    _library: Library,
}

fn unavailable(reason: impl std::fmt::Display) -> Error {
    Error::BackendUnavailable {
        backend: "osmesa",
        reason: reason.to_string(),
    }
}

/// The Gallium drivers libOSMesa can run on. Mesa 22's OSMesa does not check that the
/// driver named by `GALLIUM_DRIVER` exists: with any other name it dereferences a null
/// screen inside `OSMesaCreateContextAttribs` and the process dies with SIGSEGV. So the
/// variable is checked here, before the library is called.
pub(crate) const OSMESA_DRIVERS: [&str; 2] = ["llvmpipe", "softpipe"];

/// Refuses an environment in which libOSMesa would crash instead of failing.
pub(crate) fn check_environment() -> Result<()> {
    match std::env::var("GALLIUM_DRIVER") {
        Ok(d) if !d.is_empty() && !OSMESA_DRIVERS.contains(&d.as_str()) => {
            Err(unavailable(format!(
                "GALLIUM_DRIVER={} names no software driver OSMesa can use (it supports {}); \
                 unset it or pick one of those (Mesa's OSMesa would crash, not fail)",
                crate::input_file::excerpt(&d),
                OSMESA_DRIVERS.join(" or ")
            )))
        }
        _ => Ok(()),
    }
}

fn load_library() -> Result<Library> {
    let mut missing = Vec::new();
    for name in ["libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"] {
        match unsafe { Library::new(name) } {
            Ok(lib) => return Ok(lib),
            Err(e) => {
                let text = e.to_string();
                // dlopen says "No such file" only when the name is nowhere on the search
                // path; anything else means a file was found and could not be loaded.
                if text.contains("No such file") {
                    missing.push(format!("{name}: {text}"));
                } else {
                    return Err(unavailable(format!(
                        "{name} was found but cannot be loaded (corrupt or wrong architecture?): {text}"
                    )));
                }
            }
        }
    }
    Err(unavailable(format!(
        "libOSMesa not found (Debian: apt-get install libosmesa6): {}",
        missing.join("; ")
    )))
}

unsafe fn symbol<T: Copy>(lib: &Library, name: &str) -> Result<T> {
    lib.get::<T>(name.as_bytes())
        .map(|s| *s)
        .map_err(|e| unavailable(format!("{name}: {e}")))
}

impl OsmesaHeadless {
    pub(crate) fn new() -> Result<(Self, glow::Context)> {
        check_environment()?;
        let library = load_library()?;
        unsafe {
            let create: CreateContextAttribs = symbol(&library, "OSMesaCreateContextAttribs")?;
            let make_current: MakeCurrent = symbol(&library, "OSMesaMakeCurrent")?;
            let destroy: DestroyContext = symbol(&library, "OSMesaDestroyContext")?;
            let get_proc: GetProcAddress = symbol(&library, "OSMesaGetProcAddress")?;
            let attribs = [
                OSMESA_FORMAT,
                OSMESA_RGBA,
                OSMESA_DEPTH_BITS,
                0,
                OSMESA_STENCIL_BITS,
                0,
                OSMESA_ACCUM_BITS,
                0,
                OSMESA_PROFILE,
                OSMESA_CORE_PROFILE,
                OSMESA_CONTEXT_MAJOR_VERSION,
                3,
                OSMESA_CONTEXT_MINOR_VERSION,
                3,
                0,
            ];
            let context = create(attribs.as_ptr(), std::ptr::null_mut());
            if context.is_null() {
                return Err(unavailable(
                    "OSMesaCreateContextAttribs (3.3 core) returned NULL",
                ));
            }
            let mut buffer = Box::new([0u8; 4]);
            if make_current(context, buffer.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 1, 1) == 0 {
                destroy(context);
                return Err(unavailable("OSMesaMakeCurrent failed"));
            }
            let gl =
                glow::Context::from_loader_function_cstr(|name: &CStr| get_proc(name.as_ptr()));
            Ok((
                OsmesaHeadless {
                    context,
                    destroy,
                    get_proc,
                    _buffer: buffer,
                    _library: library,
                },
                gl,
            ))
        }
    }
}

impl OsmesaHeadless {
    /// A GL entry point by name.
    pub(crate) fn proc_address(&self, name: &CStr) -> *const c_void {
        unsafe { (self.get_proc)(name.as_ptr()) }
    }
}

impl Drop for OsmesaHeadless {
    fn drop(&mut self) {
        unsafe { (self.destroy)(self.context) }
    }
}
