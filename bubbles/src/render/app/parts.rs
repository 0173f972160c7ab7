//! The parts a [`BubblesApp`] is made of, each one thing: the stage (the world and
//! where and when the eye is), the GPU side, the bubbles and how they are drawn, the
//! frame's images, and the log of the last frame. The reflections are the fifth part,
//! [`crate::reflections::state::Reflections`].

use super::{BubblePipelines, FrameStats, Sidedness};
use crate::physics::noise::NoiseVariant;
use crate::reflections::capture_timing::CaptureTiming;
use crate::render::bubble::Bubble;
use crate::render::look::Look;
use crate::render::mode::RenderMode;
use crate::render::pass_timer::PassTimer;
use crate::render::tessellation::Tessellations;
use courtyard::Courtyard;
use framework::render::{FrameReport, Fxaa};
use framework::{
    DeferredRenderer, NodeId, RenderTarget, Renderer, ShaderProgram, SourceDir, Texture, World,
};
use glam::DVec3;
use std::rc::Rc;

/// The world, and where and when the eye is.
pub(crate) struct Stage {
    /// The scene graph: the courtyard, the models, the lights, the bubbles, the camera.
    pub world: World,
    /// The courtyard, when the scene has it.
    pub environment: Option<Courtyard>,
    /// The group the courtyard and the models hang from, placed relative to the eye.
    pub environment_root: NodeId,
    /// The scene file's lights and their absolute positions.
    pub lights: Vec<(NodeId, DVec3)>,
    /// The camera node (it stays at the origin: camera-relative rendering).
    pub camera: NodeId,
    /// The eye, absolute, in f64. The GPU only ever sees positions relative to it, so
    /// the image does not depend on where in the world the scene is.
    pub eye: DVec3,
    /// The simulated time, seconds.
    pub time: f64,
    /// Frames rendered so far.
    pub frame_index: u64,
}

/// The GPU side: the renderer, the deferred pipeline, where shaders come from.
pub(crate) struct Gpu {
    pub renderer: Renderer,
    pub deferred: DeferredRenderer,
    /// Where the bubble program is (re)loaded from.
    pub shader_dir: SourceDir,
}

/// The bubbles and how they are drawn.
pub(crate) struct BubbleSet {
    pub list: Vec<Bubble>,
    /// The bubble sphere at every tessellation.
    pub meshes: Tessellations,
    /// The bubble program, every choice a uniform: what the variants the bubbles draw
    /// with are specialised from, and the holder of the uniform values they share.
    pub program: Rc<ShaderProgram>,
    /// Its pipelines for the main view's variant (the current mode).
    pub pipelines: BubblePipelines,
    /// With the lamp correction: the same variant without it, for the bubbles whose
    /// maps no lamp changed since their capture.
    pub lamps_unchanged: Option<BubblePipelines>,
    /// The report's colour gradient (figure 2).
    pub gradient: Rc<Texture>,
    /// The physical mode's reflectance table.
    pub film_table: Rc<Texture>,
    pub look: Look,
    pub noise: NoiseVariant,
    pub mode: RenderMode,
    pub sidedness: Sidedness,
    /// `BubblesApp::force_tessellation`'s level, if any.
    pub forced_lod: Option<usize>,
}

/// A rectangle of the output in pixels: x, y (from the bottom left), width, height.
pub type Region = (u32, u32, u32, u32);

/// The frame's size and the targets its images go through.
pub(crate) struct Images {
    pub size: (u32, u32),
    /// The 8-bit output image (headless), made with the first frame.
    pub image: Option<RenderTarget>,
    /// Whether each frame also keeps its image without bubbles (`keep_backdrop`).
    pub wants_backdrop: bool,
    /// That image's target.
    pub backdrop: Option<RenderTarget>,
    /// With anti-aliasing: the tone-mapped image it reads, and its pass.
    pub tonemapped: Option<RenderTarget>,
    pub fxaa: Option<Fxaa>,
    /// The part of the output anyone sees (`BubblesApp::shade_only`); `None`: all of it.
    pub seen: Option<Region>,
    /// With the exact surface: a copy of the main view's depth after the opaque scene,
    /// which the bubbles drawn as their silhouettes test their hits against.
    pub scene_depth: Option<RenderTarget>,
}

/// What the last frame did.
#[derive(Default)]
pub(crate) struct FrameLog {
    pub stats: FrameStats,
    pub report: FrameReport,
    /// With `time_passes`: the time of every pass (`pass_timer.rs`).
    pub pass_timer: Option<PassTimer>,
    /// With `time_captures`: each capture's wall time since last taken.
    pub capture_timing: Option<Vec<CaptureTiming>>,
}
