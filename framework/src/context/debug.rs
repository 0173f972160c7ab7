//! `KHR_debug` output routed to `log`, with a count of error messages that tests read.

use super::Capabilities;
use glow::HasContext;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::Arc;

/// Counts of the debug messages the driver sent.
#[derive(Clone, Debug, Default)]
pub struct DebugLog {
    errors: Arc<AtomicU32>,
    installed: bool,
}

impl DebugLog {
    pub(crate) fn install(gl: &mut glow::Context, caps: &Capabilities) -> Self {
        let errors = Arc::new(AtomicU32::new(0));
        if !caps.khr_debug {
            return DebugLog {
                errors,
                installed: false,
            };
        }
        let counter = errors.clone();
        unsafe {
            gl.enable(glow::DEBUG_OUTPUT);
            // Synchronous so a message is logged inside the call that caused it.
            gl.enable(glow::DEBUG_OUTPUT_SYNCHRONOUS);
            gl.debug_message_callback(move |source, kind, id, severity, message: &str| {
                let _ = (source, id);
                match kind {
                    glow::DEBUG_TYPE_ERROR => {
                        counter.fetch_add(1, Ordering::Relaxed);
                        log::error!("GL: {message}");
                    }
                    glow::DEBUG_TYPE_PERFORMANCE
                    | glow::DEBUG_TYPE_UNDEFINED_BEHAVIOR
                    | glow::DEBUG_TYPE_DEPRECATED_BEHAVIOR
                    | glow::DEBUG_TYPE_PORTABILITY => log::warn!("GL: {message}"),
                    _ if severity == glow::DEBUG_SEVERITY_NOTIFICATION => {
                        log::trace!("GL: {message}")
                    }
                    _ => log::debug!("GL: {message}"),
                }
            });
        }
        DebugLog {
            errors,
            installed: true,
        }
    }

    /// How many `DEBUG_TYPE_ERROR` messages arrived.
    pub fn error_count(&self) -> u32 {
        self.errors.load(Ordering::Relaxed)
    }

    /// Whether messages are being received at all.
    pub fn installed(&self) -> bool {
        self.installed
    }
}
