//! The words of a pass: where it draws ([`PassTarget`]), what it does to the target
//! first ([`ClearAction`]) and what one draw draws ([`Draw`]).

use super::Views;
use crate::resources::{RenderTarget, VertexArray};
use crate::scene::{NodeId, World};
use glam::Vec4;

/// Where a pass draws.
#[derive(Clone, Copy)]
pub enum PassTarget<'a> {
    /// The default framebuffer (the window) of this size.
    Screen(u32, u32),
    /// A render target.
    Target(&'a RenderTarget),
}

impl<'a> From<&'a RenderTarget> for PassTarget<'a> {
    fn from(t: &'a RenderTarget) -> Self {
        PassTarget::Target(t)
    }
}

/// What [`Renderer::begin_pass`] does to the target before drawing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClearAction {
    /// Clear the colour attachments to this value (`None`: keep what is there).
    pub color: Option<Vec4>,
    /// Clear depth to the far plane ([`crate::depth::CLEAR_DEPTH`]).
    pub depth: bool,
}

impl ClearAction {
    /// Keep colour and depth (draw over what an earlier pass left).
    pub const LOAD: ClearAction = ClearAction {
        color: None,
        depth: false,
    };

    /// Clear colour, keep depth.
    pub fn color(c: Vec4) -> Self {
        ClearAction {
            color: Some(c),
            depth: false,
        }
    }

    /// Clear colour and depth.
    pub fn color_and_depth(c: Vec4) -> Self {
        ClearAction {
            color: Some(c),
            depth: true,
        }
    }
}

/// One draw.
#[derive(Clone, Copy)]
pub enum Draw<'a> {
    /// Geometry node `id` of `world`, with its mesh and uniforms, culled against the
    /// views by its bounding sphere (layered: drawn only for the views that see it).
    Node {
        /// The scene.
        world: &'a World,
        /// The node.
        id: NodeId,
        /// Seen from.
        views: Views<'a>,
        /// Drawn with this mesh instead of the node's own (a level of detail chosen for
        /// where it is drawn); `None`: the node's.
        mesh: Option<&'a VertexArray>,
    },
    /// `count` vertices made by the vertex shader from `gl_VertexID`, with no vertex
    /// buffer (a full-screen triangle, a screen rectangle). Automatic uniforms get the
    /// views with an identity world, when there are views.
    Vertices {
        /// How many vertices.
        count: i32,
        /// Seen from (`None`: a screen-space pass that needs no camera).
        views: Option<Views<'a>>,
    },
}

impl<'a> Draw<'a> {
    /// A geometry node seen from `views`.
    pub fn node(world: &'a World, id: NodeId, views: Views<'a>) -> Self {
        Draw::Node {
            world,
            id,
            views,
            mesh: None,
        }
    }
    /// A geometry node seen from `views`, drawn with `mesh` in place of its own (same
    /// uniforms, placement and culling): another tessellation of the same shape.
    pub fn node_as(world: &'a World, id: NodeId, mesh: &'a VertexArray, views: Views<'a>) -> Self {
        Draw::Node {
            world,
            id,
            views,
            mesh: Some(mesh),
        }
    }
    /// A full-screen triangle with no camera (`shaders/framework/fullscreen.vs`).
    pub fn fullscreen() -> Self {
        Draw::Vertices {
            count: 3,
            views: None,
        }
    }
    /// `count` generated vertices seen from `views`.
    pub fn vertices(count: i32, views: Views<'a>) -> Self {
        Draw::Vertices {
            count,
            views: Some(views),
        }
    }
}
