//! The desktop window: winit 0.30's `ApplicationHandler`, a glutin context made with
//! glutin-winit, and a loop that calls a [`WindowApp`]'s `update` and `render`.
//!
//! The app renders into the default framebuffer with the same code it uses headless
//! (its own targets, then a final pass to the screen). A 0×0 window (minimised) skips
//! rendering; a resize reaches the app once per new size. While the app says its panel
//! is open, an egui panel is drawn over the frame (`overlay.rs`) and takes the events
//! aimed at it.

mod input;
mod overlay;

pub use egui;
pub use input::{Input, KeyCode};
use overlay::Overlay;

use crate::frame_times::FrameTimes;
use crate::{Error, GlContext, Result};
use glutin::config::{Config, ConfigTemplateBuilder};
use glutin::context::{
    ContextApi, ContextAttributesBuilder, GlProfile, PossiblyCurrentContext, Version,
};
use glutin::display::GetGlDisplay;
use glutin::prelude::*;
use glutin::surface::{Surface, SwapInterval, WindowSurface};
use glutin_winit::{DisplayBuilder, GlWindow};
use raw_window_handle::HasWindowHandle;
use std::num::NonZeroU32;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::keyboard::PhysicalKey;
use winit::window::{Window, WindowId};

/// What the app wants after a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// Keep running.
    Continue,
    /// Close the window and return from [`run`].
    Exit,
}

/// A program shown in a window: RenderChimp's `init` / `update` / `destroy` shape
/// (`destroy` is `Drop`).
pub trait WindowApp: Sized {
    /// What [`run`] hands to `init`.
    type Config;
    /// What [`run`] returns once the window closes.
    type Output;
    /// Makes the app once the context exists; `size` is the window's in pixels.
    fn init(context: &GlContext, size: (u32, u32), config: Self::Config) -> Result<Self>;
    /// The framebuffer changed to `size` (never 0×0).
    fn resize(&mut self, context: &GlContext, size: (u32, u32));
    /// Advances by `dt` seconds with this frame's input.
    fn update(&mut self, context: &GlContext, input: &Input, dt: f32) -> Control;
    /// Draws the frame into the default framebuffer of `size`.
    fn render(&mut self, context: &GlContext, size: (u32, u32)) -> Result<()>;
    /// Called once, with the context still current, when the loop ends.
    fn finish(self, context: &GlContext) -> Self::Output;
    /// Whether the panel is drawn over this frame.
    fn panel_open(&self) -> bool {
        false
    }
    /// The panel's widgets, for a frame it is open in (`ui` is the whole window).
    fn panel(&mut self, ui: &mut egui::Ui) {
        let _ = ui;
    }
    /// The frame, and the panel over it when `panel_drawn`, are in the back buffer and
    /// about to be shown (a screenshot with the panel reads them here). Drawing the
    /// panel changed GL state behind the app's back (blend, scissor, culling, program,
    /// buffers): an app that caches state forgets it here.
    fn presented(&mut self, context: &GlContext, size: (u32, u32), panel_drawn: bool) {
        let _ = (context, size, panel_drawn);
    }
}

/// Window options.
#[derive(Clone, Debug)]
pub struct WindowOptions {
    /// The title.
    pub title: String,
    /// Initial inner size in pixels.
    pub size: (u32, u32),
    /// Wait for vertical sync when presenting.
    pub vsync: bool,
    /// Close after this many rendered frames (tests and screenshots).
    pub max_frames: Option<u64>,
    /// Show the recent frames' median time and rate in the title, after `title`.
    pub frame_time_in_title: bool,
    /// Scripted resizes, for tests: after a frame at the previous scripted size the next
    /// size is requested from the window system. A size with a 0 is delivered as a
    /// minimise — a 0×0 resize, as Windows and some compositors send — through the same
    /// path as a real resize event.
    pub resize_script: Vec<(u32, u32)>,
}

impl Default for WindowOptions {
    fn default() -> Self {
        WindowOptions {
            title: "framework".into(),
            size: (960, 540),
            vsync: true,
            max_frames: None,
            frame_time_in_title: true,
            resize_script: Vec::new(),
        }
    }
}

// Field order is drop order: the app's GL objects, then the context, the surface and
// last the window.
struct Running<A> {
    app: Option<A>,
    /// The panel's egui state (`None` where its painter could not be made: the window
    /// runs without a panel).
    overlay: Option<Overlay>,
    context: GlContext,
    gl_context: PossiblyCurrentContext,
    surface: Surface<WindowSurface>,
    window: Window,
    size: (u32, u32),
}

struct Handler<A: WindowApp> {
    options: WindowOptions,
    config: Option<A::Config>,
    running: Option<Running<A>>,
    input: Input,
    last_frame: Option<std::time::Instant>,
    frames: u64,
    times: FrameTimes,
    /// When the title last showed the frame time.
    title_shown: Option<std::time::Instant>,
    result: Result<()>,
    finished: Option<<A as WindowApp>::Output>,
    cursor: Option<(f64, f64)>,
    script: std::collections::VecDeque<(u32, u32)>,
    /// A requested size not yet granted, and since when (a window system may refuse or
    /// clamp a size; after 3 s the script goes on).
    awaiting: Option<((u32, u32), std::time::Instant)>,
}

fn window_error(e: impl std::fmt::Display) -> Error {
    Error::BackendUnavailable {
        backend: "window",
        reason: e.to_string(),
    }
}

fn pick_config(configs: Box<dyn Iterator<Item = Config> + '_>) -> Config {
    // Prefer no multisampling: every pass renders into the framework's own targets.
    configs
        .min_by_key(|c| c.num_samples())
        .expect("glutin returns at least one config")
}

impl<A: WindowApp> Handler<A> {
    /// Twice a second, the last second's median frame time in the title.
    fn show_frame_time(&mut self) {
        let due = self
            .title_shown
            .is_none_or(|t| t.elapsed() >= std::time::Duration::from_millis(500));
        let (Some(run), true) = (
            self.running.as_ref(),
            due && self.options.frame_time_in_title,
        ) else {
            return;
        };
        let Some(last) = self.times.all_ms().last() else {
            return;
        };
        // About a second of frames at the current rate.
        let n = (1000.0 / last.max(1.0)).ceil() as usize;
        if let Some(s) = self.times.recent(n.clamp(1, 240)) {
            run.window.set_title(&format!(
                "{} — {:.1} ms ({:.0} fps), p95 {:.1} ms",
                self.options.title,
                s.median_ms,
                s.fps(),
                s.p95_ms
            ));
            self.title_shown = Some(std::time::Instant::now());
        }
    }

    fn start(&mut self, event_loop: &ActiveEventLoop) -> Result<Running<A>> {
        let attributes = Window::default_attributes()
            .with_title(self.options.title.clone())
            .with_inner_size(winit::dpi::PhysicalSize::new(
                self.options.size.0,
                self.options.size.1,
            ));
        let (window, config) = DisplayBuilder::new()
            .with_window_attributes(Some(attributes))
            .build(event_loop, ConfigTemplateBuilder::new(), pick_config)
            .map_err(window_error)?;
        let window = window.ok_or_else(|| window_error("no window was created"))?;
        let display = config.display();
        let handle = window.window_handle().map_err(window_error)?.as_raw();
        let attributes = ContextAttributesBuilder::new()
            .with_context_api(ContextApi::OpenGl(Some(Version::new(3, 3))))
            .with_profile(GlProfile::Core)
            .build(Some(handle));
        let not_current =
            unsafe { display.create_context(&config, &attributes) }.map_err(window_error)?;
        let size = window.inner_size();
        let surface_attributes = window
            .build_surface_attributes(Default::default())
            .map_err(window_error)?;
        let surface = unsafe { display.create_window_surface(&config, &surface_attributes) }
            .map_err(window_error)?;
        let gl_context = not_current.make_current(&surface).map_err(window_error)?;
        let interval = if self.options.vsync {
            SwapInterval::Wait(NonZeroU32::MIN)
        } else {
            SwapInterval::DontWait
        };
        if let Err(e) = surface.set_swap_interval(&gl_context, interval) {
            log::warn!("cannot set the swap interval: {e}");
        }
        let gl =
            unsafe { glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s)) };
        let context = GlContext::new(gl, crate::Backend::Window, &mut |s| {
            display.get_proc_address(s)
        })?;
        let size = (size.width, size.height);
        let config = self
            .config
            .take()
            .ok_or_else(|| window_error("the app was started twice"))?;
        let app = A::init(&context, size, config)?;
        let panel_gl =
            unsafe { glow::Context::from_loader_function_cstr(|s| display.get_proc_address(s)) };
        let overlay = Overlay::new(&window, std::sync::Arc::new(panel_gl))
            .map_err(|e| log::warn!("no panel: {e}"))
            .ok();
        Ok(Running {
            overlay,
            window,
            surface,
            gl_context,
            context,
            app: Some(app),
            size,
        })
    }

    fn frame(&mut self, event_loop: &ActiveEventLoop) {
        let Some(run) = self.running.as_mut() else {
            return;
        };
        let Some(app) = run.app.as_mut() else { return };
        let now = std::time::Instant::now();
        let dt = self
            .last_frame
            .map_or(1.0 / 60.0, |t| (now - t).as_secs_f32())
            .min(0.25);
        self.last_frame = Some(now);
        let mut control = app.update(&run.context, &self.input, dt);
        if self.input.was_pressed(KeyCode::Escape) {
            control = Control::Exit;
        }
        self.input.end_frame();
        if run.size.0 > 0 && run.size.1 > 0 {
            let rendered = app.render(&run.context, run.size);
            if rendered.is_ok() {
                let overlay = run.overlay.as_mut().filter(|_| app.panel_open());
                let panel_drawn = overlay.is_some();
                if let Some(overlay) = overlay {
                    overlay.draw(&run.window, run.size, &mut |ui| app.panel(ui));
                }
                app.presented(&run.context, run.size, panel_drawn);
            }
            if let Err(e) = rendered {
                self.result = Err(e);
                control = Control::Exit;
            } else if let Err(e) = run.surface.swap_buffers(&run.gl_context) {
                self.result = Err(window_error(e));
                control = Control::Exit;
            }
            self.frames += 1;
            self.times.frame_ended();
            self.show_frame_time();
        } else {
            self.times.pause();
        }
        self.advance_script();
        let script_done = self.script.is_empty() && self.awaiting.is_none();
        if self.options.max_frames.is_some_and(|n| self.frames >= n) && script_done {
            control = Control::Exit;
        }
        let Some(run) = self.running.as_mut() else {
            return;
        };
        if control == Control::Exit {
            self.finished = run.app.take().map(|a| a.finish(&run.context));
            event_loop.exit();
        } else {
            run.window.request_redraw();
        }
    }
}

impl<A: WindowApp> Handler<A> {
    /// The framebuffer is now `new`: resize the surface and tell the app, once per
    /// change; a size with a 0 (minimised) only stops rendering.
    fn resized(&mut self, new: (u32, u32)) {
        let Some(run) = self.running.as_mut() else {
            return;
        };
        if new == run.size {
            return;
        }
        run.size = new;
        if let (Some(w), Some(h)) = (NonZeroU32::new(new.0), NonZeroU32::new(new.1)) {
            run.surface.resize(&run.gl_context, w, h);
            if let Some(app) = run.app.as_mut() {
                app.resize(&run.context, new);
            }
        }
    }

    /// Applies the next scripted size once the previous one has taken effect.
    fn advance_script(&mut self) {
        let Some(run) = self.running.as_ref() else {
            return;
        };
        if let Some((size, since)) = self.awaiting {
            if size != run.size && since.elapsed() < std::time::Duration::from_secs(3) {
                return;
            }
        }
        self.awaiting = None;
        let Some(next) = self.script.pop_front() else {
            return;
        };
        if next.0 == 0 || next.1 == 0 {
            self.resized((0, 0));
            return;
        }
        self.awaiting = Some((next, std::time::Instant::now()));
        let granted = run
            .window
            .request_inner_size(winit::dpi::PhysicalSize::new(next.0, next.1));
        if let Some(size) = granted {
            self.resized((size.width, size.height));
        }
    }
}

impl<A: WindowApp> ApplicationHandler for Handler<A> {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.running.is_some() {
            return;
        }
        match self.start(event_loop) {
            Ok(r) => {
                r.window.request_redraw();
                self.running = Some(r);
            }
            Err(e) => {
                self.result = Err(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        // While the panel is open it sees every event first; what it takes (a press or
        // a wheel over it, typing into a field) the app does not, but releases always
        // reach the app, so no key or button stays held.
        let taken = match self.running.as_mut() {
            Some(run) if run.app.as_ref().is_some_and(|a| a.panel_open()) => run
                .overlay
                .as_mut()
                .is_some_and(|o| o.on_event(&run.window, &event)),
            _ => false,
        };
        match event {
            WindowEvent::CloseRequested => {
                if let Some(run) = self.running.as_mut() {
                    self.finished = run.app.take().map(|a| a.finish(&run.context));
                }
                event_loop.exit();
            }
            WindowEvent::Resized(size) => self.resized((size.width, size.height)),
            WindowEvent::KeyboardInput { event, .. } => {
                if let PhysicalKey::Code(code) = event.physical_key {
                    match event.state {
                        ElementState::Pressed if taken => {}
                        ElementState::Pressed => {
                            if !event.repeat {
                                self.input.pressed.push(code);
                            }
                            self.input.held.insert(code);
                        }
                        ElementState::Released => {
                            self.input.held.remove(&code);
                        }
                    }
                }
            }
            WindowEvent::MouseInput { state, .. } if taken && state.is_pressed() => {}
            WindowEvent::MouseInput { state, button, .. } => {
                let pressed = state == ElementState::Pressed;
                match button {
                    MouseButton::Middle => self.input.middle_held = pressed,
                    _ => self.input.button_held = pressed,
                }
            }
            WindowEvent::CursorMoved { position, .. } => {
                if let Some((x, y)) = self.cursor {
                    let moved = glam::Vec2::new((position.x - x) as f32, (position.y - y) as f32);
                    if self.input.button_held {
                        self.input.drag += moved;
                    }
                    if self.input.middle_held {
                        self.input.middle_drag += moved;
                    }
                }
                self.cursor = Some((position.x, position.y));
            }
            WindowEvent::MouseWheel { .. } if taken => {}
            WindowEvent::MouseWheel { delta, .. } => {
                self.input.scroll += match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
            }
            WindowEvent::DroppedFile(path) => self.input.dropped.push(path),
            WindowEvent::RedrawRequested => self.frame(event_loop),
            _ => {}
        }
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        // The app's GL objects go while the context is still current.
        if let Some(run) = self.running.as_mut() {
            if self.finished.is_none() {
                self.finished = run.app.take().map(|a| a.finish(&run.context));
            }
        }
    }
}

/// Opens a window, runs `A` until it exits (Esc, the close button, `Control::Exit` or
/// `max_frames`) and returns what its `finish` made. An error from `init` or `render`
/// ends the loop and is returned. May be called once per process (a winit limitation),
/// from any thread.
pub fn run<A: WindowApp>(options: WindowOptions, config: A::Config) -> Result<A::Output> {
    run_timed::<A>(options, config).map(|(output, _)| output)
}

/// [`run`], and the time of every frame after the first (from the end of one frame's
/// buffer swap to the next's).
pub fn run_timed<A: WindowApp>(
    options: WindowOptions,
    config: A::Config,
) -> Result<(A::Output, FrameTimes)> {
    let mut builder = EventLoop::builder();
    #[cfg(target_os = "linux")]
    {
        use winit::platform::wayland::EventLoopBuilderExtWayland;
        use winit::platform::x11::EventLoopBuilderExtX11;
        EventLoopBuilderExtX11::with_any_thread(&mut builder, true);
        EventLoopBuilderExtWayland::with_any_thread(&mut builder, true);
    }
    let event_loop = builder.build().map_err(window_error)?;
    let options_script = options.resize_script.iter().copied().collect();
    let mut handler = Handler::<A> {
        options,
        config: Some(config),
        running: None,
        input: Input::default(),
        last_frame: None,
        frames: 0,
        times: FrameTimes::new(),
        title_shown: None,
        result: Ok(()),
        finished: None,
        cursor: None,
        script: options_script,
        awaiting: None,
    };
    event_loop.run_app(&mut handler).map_err(window_error)?;
    handler.result?;
    let output = handler
        .finished
        .take()
        .ok_or_else(|| window_error("the window closed before the app started"))?;
    Ok((output, handler.times))
}

/// Reads the default framebuffer (the window's back buffer after `render`) as RGBA8,
/// top row first.
pub fn read_screen(context: &GlContext, width: u32, height: u32) -> image::RgbaImage {
    use glow::HasContext;
    let gl = context.gl();
    let mut data = vec![0u8; (width * height * 4) as usize];
    unsafe {
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        gl.read_buffer(glow::BACK);
        gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
        gl.read_pixels(
            0,
            0,
            width as i32,
            height as i32,
            glow::RGBA,
            glow::UNSIGNED_BYTE,
            glow::PixelPackData::Slice(Some(&mut data)),
        );
    }
    let image = image::RgbaImage::from_raw(width, height, data).expect("sized buffer");
    image::imageops::flip_vertical(&image)
}
