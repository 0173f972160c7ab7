//! Drawing: render state, automatic uniforms, the [`Renderer`], the deferred pipeline
//! and cube-map capture.

mod auto_uniforms;
mod camera_view;
mod cube_capture;
mod deferred;
pub mod depth;
mod frame_plan;
mod renderer;
mod state;
mod views;

pub use auto_uniforms::AutoUniform;
pub use camera_view::CameraView;
pub use cube_capture::{CaptureMode, CubeCapture};
pub use deferred::{DeferredRenderer, DeferredStats, Destination, Sky};
pub use frame_plan::{FramePlan, PassId, PlanReport, SkipReason};
pub use renderer::{DrawStats, Renderer};
pub use state::{Blend, Cull, DepthFunc, RenderState};
pub use views::{LayeredViews, Views};
