//! The scene graph: a [`World`] arena of nodes — groups, cameras, lights, geometry —
//! each with a RenderChimp-style [`Transform`].

mod camera;
mod geometry;
mod light;
mod transform;
mod world;

pub use camera::{Camera, Frustum, Projection};
pub use geometry::Geometry;
pub use light::Light;
pub use transform::Transform;
pub use world::{Node, NodeId, NodeKind, World};
