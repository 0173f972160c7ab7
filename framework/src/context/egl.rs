//! Headless EGL through glutin: the EGL device platform (`EGL_EXT_platform_device`),
//! a config with no surface types, and `make_current_surfaceless`. There is no default
//! framebuffer: everything renders into FBOs.

use crate::{Error, Result};
use glutin::api::egl::{context::PossiblyCurrentContext, device::Device, display::Display};
use glutin::config::{Api, ConfigSurfaceTypes, ConfigTemplateBuilder};
use glutin::context::{ContextApi, ContextAttributesBuilder, GlProfile, Version};
use glutin::prelude::*;

pub(crate) struct EglHeadless {
    // Drop order: the context before the display it came from.
    _context: PossiblyCurrentContext,
    _display: Display,
}

fn unavailable(reason: impl std::fmt::Display) -> Error {
    Error::BackendUnavailable {
        backend: "egl",
        reason: reason.to_string(),
    }
}

/// Prefers Mesa's software device (llvmpipe) when several devices exist, so results do
/// not depend on which GPU a machine happens to have; any device otherwise.
fn pick_device() -> Result<Device> {
    let devices: Vec<Device> = Device::query_devices()
        .map_err(|e| unavailable(format!("no EGL devices: {e}")))?
        .collect();
    let software = devices
        .iter()
        .position(|d| d.extensions().contains("EGL_MESA_device_software"));
    let index = software.unwrap_or(0);
    devices
        .into_iter()
        .nth(index)
        .ok_or_else(|| unavailable("EGL reports no devices"))
}

impl EglHeadless {
    /// A GL entry point by name.
    pub(crate) fn proc_address(&self, name: &std::ffi::CStr) -> *const std::ffi::c_void {
        self._display.get_proc_address(name)
    }

    pub(crate) fn new() -> Result<(Self, glow::Context)> {
        let device = pick_device()?;
        let display = unsafe { Display::with_device(&device, None) }
            .map_err(|e| unavailable(format!("eglGetPlatformDisplay: {e}")))?;
        let template = ConfigTemplateBuilder::new()
            .with_surface_type(ConfigSurfaceTypes::empty())
            .with_api(Api::OPENGL)
            .build();
        let config = unsafe { display.find_configs(template) }
            .map_err(|e| unavailable(format!("eglChooseConfig: {e}")))?
            .next()
            .ok_or_else(|| unavailable("no surfaceless OpenGL config"))?;
        let attributes = ContextAttributesBuilder::new()
            .with_context_api(ContextApi::OpenGl(Some(Version::new(3, 3))))
            .with_profile(GlProfile::Core)
            .with_debug(cfg!(debug_assertions))
            .build(None);
        let context = unsafe { display.create_context(&config, &attributes) }
            .map_err(|e| unavailable(format!("eglCreateContext (3.3 core): {e}")))?
            .make_current_surfaceless()
            .map_err(|e| unavailable(format!("eglMakeCurrent (surfaceless): {e}")))?;
        let gl = unsafe {
            glow::Context::from_loader_function_cstr(|name| display.get_proc_address(name))
        };
        Ok((
            EglHeadless {
                _context: context,
                _display: display,
            },
            gl,
        ))
    }
}
