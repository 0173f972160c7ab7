//! Drawing: the [`Renderer`]'s pass vocabulary, views, the deferred pipeline, cube-map
//! capture, post-process anti-aliasing and the frame graph. Builds on [`crate::resources`] and [`crate::scene`].

mod antialias;
mod camera_view;
mod cube_capture;
mod cube_downsample;
mod deferred;
pub mod environment;
pub mod frame_graph;
mod frame_targets;
mod gl_state;
pub mod image_lighting;
mod light_batches;
pub use light_batches::MAX_LIGHTS;
mod light_culling;
mod pass;
mod renderer;
mod views;

pub use antialias::{Antialias, Fxaa, FXAA_REACH};
pub use camera_view::CameraView;
pub use cube_capture::{CaptureAt, CaptureMode, CubeCapture, LookupMaps, Refresh};
pub use cube_downsample::{CubeDownsample, DownsampleTargets, MAX_DOWNSAMPLED_MAPS};
pub use deferred::{
    DeferredRenderer, DeferredStats, Destination, FrameTargets, LayeredStages, Sky, VisibleLight,
    METALLIC_ROUGHNESS_MARK,
};
pub use frame_graph::{
    FrameGraph, FrameReport, Handle, PassBuilder, PassId, PassObserver, SkipReason,
};
pub use pass::{ClearAction, Draw, PassTarget};
pub use renderer::{DrawStats, Renderer};
// The pipeline's parts, where drawing code looks for them.
pub use crate::resources::{Blend, Cull, DepthFunc, Pipeline, RenderState, Stencil};
pub use views::{LayeredViews, Views};
