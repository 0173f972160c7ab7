//! An egui panel drawn over the app's frame, in the same window and GL context: the
//! window's events go to egui first while the panel is open, and what egui does not
//! take goes on to the app ([`super::Input`]).
//!
//! egui-winit turns winit's events into egui's input; egui_glow paints egui's triangles
//! with glow. Both are the egui project's own integrations, at the versions built for
//! this project's winit (0.30) and glow (0.17). egui_glow wants its `glow::Context` in
//! an `Arc` where the framework shares one in an `Rc`, so the panel gets its own
//! `glow::Context` loaded from the same display: a table of the same context's entry
//! points, not a second GL context.
//!
//! A closed panel costs nothing: no egui pass runs, nothing is tessellated or drawn,
//! and events skip egui.

use crate::{Error, Result};
use std::sync::Arc;
use winit::event::WindowEvent;
use winit::window::Window;

/// egui's state for one window.
pub struct Overlay {
    context: egui::Context,
    state: egui_winit::State,
    painter: egui_glow::Painter,
}

impl Overlay {
    /// An overlay for `window`, painting with `gl` (the window's current context).
    pub fn new(window: &Window, gl: Arc<glow::Context>) -> Result<Self> {
        let painter = egui_glow::Painter::new(gl, "", None, false).map_err(|e| {
            Error::BackendUnavailable {
                backend: "window",
                reason: format!("the panel's painter: {e}"),
            }
        })?;
        let context = egui::Context::default();
        let state = egui_winit::State::new(
            context.clone(),
            egui::ViewportId::ROOT,
            window,
            Some(window.scale_factor() as f32),
            window.theme(),
            Some(painter.max_texture_side()),
        );
        Ok(Overlay {
            context,
            state,
            painter,
        })
    }

    /// Gives `event` to egui; true when egui took it (a click on the panel, typing into
    /// a field), so the app should not see it.
    pub fn on_event(&mut self, window: &Window, event: &WindowEvent) -> bool {
        self.state.on_window_event(window, event).consumed
    }

    /// Runs `ui` as this frame's egui pass and paints it over the default framebuffer
    /// of `size`.
    pub fn draw(&mut self, window: &Window, size: (u32, u32), ui: &mut dyn FnMut(&mut egui::Ui)) {
        let input = self.state.take_egui_input(window);
        let output = self.context.run_ui(input, |root| ui(root));
        self.state
            .handle_platform_output(window, output.platform_output);
        let primitives = self
            .context
            .tessellate(output.shapes, output.pixels_per_point);
        let mut textures = output.textures_delta;
        unsafe {
            use glow::HasContext;
            self.painter.gl().bind_framebuffer(glow::FRAMEBUFFER, None);
        }
        self.painter.paint_and_update_textures(
            [size.0, size.1],
            output.pixels_per_point,
            &primitives,
            &mut textures,
        );
    }
}

impl Drop for Overlay {
    fn drop(&mut self) {
        // Its textures and buffers go while the context is current (the window drops
        // the overlay before the context).
        self.painter.destroy();
    }
}
