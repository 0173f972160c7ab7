//! The reflections' state between frames: the probes and what they remember, the
//! world as it was last frame (for invalidation), the lamps of the last frames, which
//! bubbles have a map to show, and the meshes and programs that draw bubbles into
//! cube faces. One value the app holds; the settings it follows are the scene's.

use super::frame_pacing::FramePacer;
use super::invalidation::ChangeTracker;
use super::lamp_history::LampHistory;
use super::probe::Probe;
use crate::render::app::BubblePipelines;
use framework::{ShaderProgram, VertexArray};
use std::rc::Rc;

/// A bubble's mesh wobbled for this frame, with the tessellation level it copies.
pub type LevelMesh = (usize, Rc<VertexArray>);

/// Every bubble's reflection, kept between frames.
#[derive(Default)]
pub struct Reflections {
    /// One per cube map: its capture and what each face remembers.
    pub(crate) probes: Vec<Probe>,
    /// The world as it was last frame.
    pub(crate) changes: ChangeTracker,
    /// With the lamp correction: the lamps of the last frames.
    pub(crate) lamp_history: Option<LampHistory>,
    /// Per bubble: whether its `Reflection` uniform holds a complete map (its own
    /// probe's, or while that is being filled a complete neighbour's).
    pub(crate) map_ready: Vec<bool>,
    /// Per bubble: whether the map it shows has a face that a lamp's change since its
    /// capture leaves to the lamp correction (otherwise it is drawn without it).
    pub(crate) lamps_changed: Vec<bool>,
    /// Whether the memory budget has already held a probe back (warned once).
    pub(crate) warned_budget: bool,
    /// Views drawn last frame outside the captures: the main view's work, of which the
    /// adaptive captures may spend a share (`capture_cost.rs`).
    pub(crate) main_view_draws: u32,
    /// In the window: the frame-time target the captures are held to.
    pub(crate) pacer: Option<FramePacer>,
    /// With bubbles drawn into faces as meshes: the program that wobbles a mesh by
    /// transform feedback, per bubble the mesh the faces draw this frame, and the
    /// bubble program's pipelines specialised for them (made when a capture needs
    /// them, again when the main view's variant changes).
    pub(crate) wobble: Option<Rc<ShaderProgram>>,
    pub(crate) face_wobbled: Vec<Option<LevelMesh>>,
    pub(crate) face_bubble: Option<BubblePipelines>,
}
