//! The window's panel (F1 opens and closes it): what runs and what it costs, and the
//! settings a user changes most, edited in place.
//!
//! The panel reads the running scene and the last frame's figures ([`Shown`]) and
//! answers with [`Action`]s; the demo carries them out (`cli/demo.rs`). Every setting
//! it edits is a field of the same [`Scene`] a scene file and the flags fill, and an
//! edited scene goes through the scene parser before it is used ([`edits::resolve`]):
//! a value out of range is refused with the parser's own message, shown in the panel,
//! and the scene runs on as it was. **Save** (or Ctrl+S) writes the scene as it runs
//! — view, time, mode and all — as a scene file that `bubbles render --scene` renders
//! the same.
//!
//! Numbers are typed or dragged (`DragValue`s without clamping, so that the parser, not
//! the widget, decides what is out of range). While a drag changes something that
//! builds the app again (a budget, the bubbles' number), the edit waits as a draft until
//! the button is released; what a frame only reads (exposure, film, wobble) applies as
//! it is dragged.

pub mod edits;
pub mod history;
#[cfg(test)]
mod tests;

use crate::cli::scene::Scene;
use crate::reflections::settings::{FaceSize, Schedule, PRESETS};
use crate::render::app::{live_change, FrameStats, Region};
use crate::render::memory;
use crate::render::mode::RenderMode;
use crate::render::pass_timer::PassTime;
use egui::{DragValue, Ui};
use framework::render::Antialias;
use framework::window::egui;
use history::{FrameHistory, Sample, Spread};
use std::path::PathBuf;

/// What the panel shows, as of the last frame.
pub struct Shown<'a> {
    /// The running scene (its mode, anti-aliasing and camera as they are now).
    pub scene: &'a Scene,
    /// The last frame's counts.
    pub stats: FrameStats,
    /// The last frame's time by pass, when the pass timers run.
    pub passes: &'a [PassTime],
    /// The memory the app planned at start, bytes.
    pub memory_estimate: u64,
    /// The fly camera's speed, units a second.
    pub camera_speed: f32,
    /// The frame rate the captures are held to (`None`: their share alone).
    pub target_fps: Option<f32>,
}

/// What the user asked for.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Run this scene (checked already): in place where only what a frame reads
    /// changed, else built again.
    Apply(Box<Scene>),
    /// Set the fly camera's speed.
    CameraSpeed(f32),
    /// Hold the frame rate at this many frames a second (`None`: no target).
    TargetFps(Option<f32>),
    /// Time every pass (true) or stop.
    TimePasses(bool),
    /// Write the running scene here.
    Save(PathBuf),
}

/// The panel's own state.
pub struct Panel {
    /// Open or closed (F1).
    pub open: bool,
    /// The last refused edit's message, or the last error from a drop or a reload.
    pub error: Option<String>,
    /// The last thing done (saved, loaded), for the status line.
    pub status: Option<String>,
    /// Where Save writes.
    pub save_path: String,
    /// The bubble whose film and wobble the panel edits.
    bubble: usize,
    /// Whether those edits go to every bubble.
    all_bubbles: bool,
    /// An edit waiting for the drag that makes it to end.
    draft: Option<Scene>,
    history: FrameHistory,
    time_passes: bool,
    /// How far from the window's left edge the panel reached when last shown, pixels;
    /// `None` while one of its widgets has the pointer (it may be its edge, being
    /// dragged: the next frame's edge is not known). A drag in the view (looking
    /// around) keeps it.
    covers: Option<u32>,
}

impl Panel {
    /// A panel, open or not, saving to `save_path`.
    pub fn new(open: bool, save_path: PathBuf) -> Self {
        Panel {
            open,
            error: None,
            status: None,
            save_path: save_path.display().to_string(),
            bubble: 0,
            all_bubbles: true,
            draft: None,
            history: FrameHistory::default(),
            time_passes: false,
            covers: None,
        }
    }

    /// Adds a frame to the graph: its wall time and, when timed, its passes'.
    pub fn frame_done(&mut self, frame_ms: f32, passes: &[PassTime]) {
        let passes_ms = (self.time_passes && !passes.is_empty())
            .then(|| passes.iter().map(|t| t.wall_ms as f32).sum());
        self.history.push(Sample {
            frame_ms,
            passes_ms,
        });
    }

    /// The panel's widgets for this frame; what the user did.
    pub fn show(&mut self, root: &mut Ui, shown: &Shown) -> Vec<Action> {
        let mut actions = Vec::new();
        let panel = egui::Panel::left("bubbles panel")
            .default_size(290.0)
            .resizable(true)
            .show(root, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    self.contents(ui, shown, &mut actions);
                });
            });
        let ctx = root.ctx();
        let right = panel.response.rect.max.x * ctx.pixels_per_point();
        let resizing = ctx.egui_is_using_pointer();
        self.covers = (!resizing && right.is_finite()).then(|| right.max(0.0).ceil() as u32);
        actions
    }

    /// The part of a window of `size` pixels the panel leaves visible, as the app's
    /// `shade_only` takes it, while the panel is open; `None` where the whole window
    /// is seen, or where the panel's edge is not known.
    pub fn leaves_visible(&self, size: (u32, u32)) -> Option<Region> {
        let covers = self.covers.filter(|_| self.open)?.min(size.0);
        Some((covers, 0, size.0 - covers, size.1))
    }

    fn contents(&mut self, ui: &mut Ui, shown: &Shown, actions: &mut Vec<Action>) {
        ui.heading("Bubbles");
        ui.label("F1 hides this panel · Ctrl+S saves");
        self.timings(ui, shown, actions);
        let mut edited = self.draft.take().unwrap_or_else(|| shown.scene.clone());
        egui::CollapsingHeader::new("Frame")
            .default_open(true)
            .show(ui, |ui| {
                frame_settings(ui, &mut edited);
                let mut speed = shown.camera_speed;
                if number(ui, "camera speed", &mut speed, 0.05).changed() {
                    actions.push(Action::CameraSpeed(speed.clamp(0.01, 1000.0)));
                }
            });
        egui::CollapsingHeader::new("Reflections")
            .default_open(true)
            .show(ui, |ui| {
                reflection_settings(ui, &mut edited, &mut self.error)
            });
        egui::CollapsingHeader::new("Bubbles")
            .default_open(true)
            .show(ui, |ui| self.bubble_settings(ui, &mut edited));
        self.commit(ui, edited, shown.scene, actions);
        ui.separator();
        ui.horizontal(|ui| {
            let label = ui.label("save to");
            ui.text_edit_singleline(&mut self.save_path)
                .labelled_by(label.id);
        });
        let shortcut = ui.input(|i| i.modifiers.command && i.key_pressed(egui::Key::S));
        if ui.button("Save").clicked() || shortcut {
            actions.push(Action::Save(PathBuf::from(self.save_path.trim())));
        }
        if let Some(e) = &self.error {
            ui.colored_label(
                egui::Color32::from_rgb(255, 110, 90),
                format!("refused: {e}"),
            );
        }
        if let Some(s) = &self.status {
            ui.label(s);
        }
    }

    /// Sends `edited` on when it differs from the running scene: at once where a frame
    /// only reads what changed, else when no button is held (a drag has ended).
    fn commit(&mut self, ui: &Ui, edited: Scene, running: &Scene, actions: &mut Vec<Action>) {
        if edited == *running {
            return;
        }
        let dragging = ui.input(|i| i.pointer.any_down());
        if dragging && !live_change(running, &edited) {
            self.draft = Some(edited);
            return;
        }
        match edits::resolve(&edited) {
            Ok(scene) => {
                self.error = None;
                actions.push(Action::Apply(Box::new(scene)));
            }
            Err(message) => self.error = Some(message),
        }
    }

    fn timings(&mut self, ui: &mut Ui, shown: &Shown, actions: &mut Vec<Action>) {
        let spread = |s: Option<Spread>| {
            s.map_or("–".to_string(), |s| {
                format!("{:.1} ms (p95 {:.1})", s.median, s.p95)
            })
        };
        let frame = self.history.frame();
        let fps = frame.map_or(0.0, |s| 1000.0 / s.median.max(1e-3));
        ui.label(format!("frame {} · {fps:.1} fps", spread(frame)));
        if self.time_passes {
            ui.label(format!("passes {}", spread(self.history.passes())));
        }
        let points = |passes: bool| {
            let mut t = 0.0;
            let mut out = Vec::new();
            for s in self.history.samples() {
                t += s.frame_ms as f64 / 1e3;
                let y = if passes {
                    s.passes_ms
                } else {
                    Some(s.frame_ms)
                };
                if let Some(y) = y {
                    out.push([t, y as f64]);
                }
            }
            out
        };
        let (frame_line, passes_line) = (points(false), points(true));
        egui_plot::Plot::new("frame times")
            .height(90.0)
            .include_y(0.0)
            .allow_zoom(false)
            .allow_drag(false)
            .allow_scroll(false)
            .show_axes([false, true])
            .y_axis_label("ms")
            .legend(egui_plot::Legend::default())
            .show(ui, |plot| {
                plot.line(egui_plot::Line::new("frame", frame_line));
                if !passes_line.is_empty() {
                    plot.line(egui_plot::Line::new("passes", passes_line));
                }
            });
        if ui
            .checkbox(
                &mut self.time_passes,
                "time each pass (serialises the frame)",
            )
            .changed()
        {
            actions.push(Action::TimePasses(self.time_passes));
        }
        if self.time_passes && !shown.passes.is_empty() {
            // The wall clock between glFinishes, then the GL timer (pass_timer.rs says
            // why both).
            egui::Grid::new("passes").striped(true).show(ui, |ui| {
                ui.label("pass");
                ui.label("wall");
                ui.label("GL timer");
                ui.end_row();
                for t in shown.passes {
                    ui.label(&t.kind);
                    ui.label(format!("{:.2} ms", t.wall_ms));
                    ui.label(format!("{:.2} ms", t.timer_ms));
                    ui.end_row();
                }
            });
        }
        let mut fps = shown.target_fps.unwrap_or(0.0);
        if number(ui, "frame target, fps (0: none)", &mut fps, 0.5).changed() {
            match crate::cli::args::checked_fps(fps) {
                Ok(fps) => actions.push(Action::TargetFps(Some(fps).filter(|&f| f > 0.0))),
                Err(e) => self.error = Some(format!("frame target: {e}")),
            }
        }
        let s = shown.stats;
        ui.label(format!(
            "cube faces this frame: {} ({} probes, {} re-lit, {} re-composited)",
            s.cube_faces, s.probes_captured, s.faces_relit, s.faces_recomposited
        ));
        if let Some(cap) = s.capture_cap_ms {
            ui.label(format!(
                "captures: {:.1} of at most {cap:.1} ms by the cost model (the frame target)",
                s.capture_ms_estimated
            ));
        }
        let budget = shown.scene.render.memory_budget;
        let used = shown.memory_estimate as f32 / budget.max(1) as f32;
        ui.add(egui::ProgressBar::new(used.clamp(0.0, 1.0)).text(format!(
            "memory {} of {}",
            memory::human(shown.memory_estimate),
            memory::human(budget)
        )));
    }

    fn bubble_settings(&mut self, ui: &mut Ui, s: &mut Scene) {
        let mut count = s.bubbles.len();
        number(ui, "bubbles", &mut count, 0.2);
        if count != s.bubbles.len() {
            *s = edits::with_bubble_count(s, count);
        }
        if s.bubbles.is_empty() {
            return;
        }
        self.bubble = self.bubble.min(s.bubbles.len() - 1);
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.all_bubbles, "every bubble");
            if !self.all_bubbles {
                let label = ui.label("bubble");
                let last = s.bubbles.len() - 1;
                ui.add(DragValue::new(&mut self.bubble).range(0..=last))
                    .labelled_by(label.id);
            }
        });
        let mut b = s.bubbles[self.bubble];
        let before = b;
        number(ui, "wobble amplitude", &mut b.wobble_amplitude, 0.002);
        number(ui, "film top, nm", &mut b.film.top_nm, 2.0);
        number(ui, "film bottom, nm", &mut b.film.bottom_nm, 2.0);
        number(ui, "swirl", &mut b.film.swirl, 0.01);
        number(ui, "drainage, s", &mut b.film.drain_s, 1.0);
        if b != before {
            let (film, wobble) = (b.film, b.wobble_amplitude);
            match self.all_bubbles {
                true => s.bubbles.iter_mut().for_each(|x| {
                    x.film = film;
                    x.wobble_amplitude = wobble;
                }),
                false => s.bubbles[self.bubble] = b,
            }
        }
    }
}

fn frame_settings(ui: &mut Ui, s: &mut Scene) {
    egui::ComboBox::from_label("mode")
        .selected_text(s.render.mode.name())
        .show_ui(ui, |ui| {
            for m in RenderMode::ALL {
                ui.selectable_value(&mut s.render.mode, m, m.name());
            }
        });
    let shown = s.render.antialias.unwrap_or_default();
    let mut aa = shown;
    egui::ComboBox::from_label("anti-aliasing")
        .selected_text(aa.name())
        .show_ui(ui, |ui| {
            for a in [Antialias::None, Antialias::Fxaa] {
                ui.selectable_value(&mut aa, a, a.name());
            }
        });
    if aa != shown {
        s.render.antialias = Some(aa);
    }
    number(ui, "exposure", &mut s.render.exposure, 0.01);
}

/// A labelled number, typed or dragged; the label names it to assistive technology
/// (and to the panel's tests).
fn number<T: egui::emath::Numeric>(
    ui: &mut Ui,
    name: &str,
    v: &mut T,
    speed: f64,
) -> egui::Response {
    ui.horizontal(|ui| {
        let label = ui.label(name);
        ui.add(DragValue::new(v).speed(speed)).labelled_by(label.id)
    })
    .inner
}

fn reflection_settings(ui: &mut Ui, s: &mut Scene, error: &mut Option<String>) {
    let current = edits::preset_of(&s.reflections, s.render.cube_size);
    let mut chosen = current;
    egui::ComboBox::from_label("preset")
        .selected_text(current.unwrap_or("(changed)"))
        .show_ui(ui, |ui| {
            for p in PRESETS {
                ui.selectable_value(&mut chosen, Some(p), p);
            }
        });
    if let (Some(p), true) = (chosen, chosen != current) {
        match edits::with_preset(s, p) {
            Ok(with) => *s = with,
            Err(e) => *error = Some(e),
        }
    }
    let r = &mut s.reflections;
    match &mut r.schedule {
        Schedule::Once => {
            ui.label("captured once");
        }
        Schedule::Fixed {
            interval,
            budget_faces,
        } => {
            number(ui, "every n-th frame", interval, 0.1);
            number(ui, "faces a frame (0: all)", budget_faces, 0.2);
        }
        Schedule::Adaptive {
            error_budget,
            budget_share,
        } => {
            number(ui, "error budget", error_budget, 0.0005);
            number(ui, "capture share", budget_share, 0.01);
        }
    }
    let mut size = r.max_face();
    number(ui, "largest face, texels", &mut size, 1.0);
    r.faces = match r.faces {
        FaceSize::Fixed(_) => FaceSize::Fixed(size),
        FaceSize::ByScreen { .. } => FaceSize::ByScreen { max: size },
    };
    ui.checkbox(&mut r.corrections.parallax, "parallax correction");
    ui.checkbox(&mut r.corrections.lamps, "lamp correction");
}
