//! The world: an arena of nodes addressed by typed [`NodeId`]s (no `Rc<RefCell>` webs).
//!
//! World matrices are cached per node. Changing a node's transform through
//! [`World::transform_mut`] marks it and its whole subtree stale; a stale matrix is
//! recomputed (from the parent's) the next time it is asked for.

use super::{Camera, Geometry, Light, Transform};
use glam::{Mat4, Vec3};
use std::cell::Cell;
use std::collections::HashMap;

/// A node's index in its [`World`]. Only valid for the world that made it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(u32);

impl NodeId {
    /// The arena index.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// What a node is.
pub enum NodeKind {
    /// A plain transform node (also the root).
    Group,
    /// A camera.
    Camera(Camera),
    /// A point light.
    Light(Light),
    /// Something to draw.
    Geometry(Geometry),
}

/// One node: name, place in the tree, transform, kind.
pub struct Node {
    name: String,
    parent: Option<NodeId>,
    children: Vec<NodeId>,
    transform: Transform,
    /// Hidden nodes and their subtrees are not drawn.
    pub visible: bool,
    /// What the node is.
    pub kind: NodeKind,
    world: Cell<Mat4>,
    stale: Cell<bool>,
}

impl Node {
    /// The node's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The parent (None for the root).
    pub fn parent(&self) -> Option<NodeId> {
        self.parent
    }
    /// The children, in insertion order.
    pub fn children(&self) -> &[NodeId] {
        &self.children
    }
    /// The local transform.
    pub fn transform(&self) -> &Transform {
        &self.transform
    }
}

/// The scene graph root and arena.
pub struct World {
    nodes: Vec<Node>,
    by_name: HashMap<String, NodeId>,
}

impl Default for World {
    fn default() -> Self {
        Self::new()
    }
}

impl World {
    /// A world holding only its root group, named `"World"`.
    pub fn new() -> Self {
        let root = Node {
            name: "World".into(),
            parent: None,
            children: Vec::new(),
            transform: Transform::default(),
            visible: true,
            kind: NodeKind::Group,
            world: Cell::new(Mat4::IDENTITY),
            stale: Cell::new(false),
        };
        let mut by_name = HashMap::new();
        by_name.insert("World".to_string(), NodeId(0));
        World {
            nodes: vec![root],
            by_name,
        }
    }

    /// The root.
    pub fn root(&self) -> NodeId {
        NodeId(0)
    }

    /// Adds a node under `parent`. Names need not be unique; [`World::find`] returns
    /// the first node added with a name.
    pub fn add(&mut self, name: &str, parent: NodeId, kind: NodeKind) -> NodeId {
        let id = NodeId(self.nodes.len() as u32);
        self.nodes.push(Node {
            name: name.into(),
            parent: Some(parent),
            children: Vec::new(),
            transform: Transform::default(),
            visible: true,
            kind,
            world: Cell::new(Mat4::IDENTITY),
            stale: Cell::new(true),
        });
        self.nodes[parent.index()].children.push(id);
        self.by_name.entry(name.to_string()).or_insert(id);
        id
    }

    /// Adds a group.
    pub fn add_group(&mut self, name: &str, parent: NodeId) -> NodeId {
        self.add(name, parent, NodeKind::Group)
    }
    /// Adds a camera.
    pub fn add_camera(&mut self, name: &str, parent: NodeId, camera: Camera) -> NodeId {
        self.add(name, parent, NodeKind::Camera(camera))
    }
    /// Adds a light.
    pub fn add_light(&mut self, name: &str, parent: NodeId, light: Light) -> NodeId {
        self.add(name, parent, NodeKind::Light(light))
    }
    /// Adds geometry.
    pub fn add_geometry(&mut self, name: &str, parent: NodeId, geometry: Geometry) -> NodeId {
        self.add(name, parent, NodeKind::Geometry(geometry))
    }

    /// The first node added with `name`.
    pub fn find(&self, name: &str) -> Option<NodeId> {
        self.by_name.get(name).copied()
    }

    /// A node.
    pub fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id.index()]
    }
    /// A node, mutably (its transform only through [`World::transform_mut`]).
    pub fn node_mut(&mut self, id: NodeId) -> &mut Node {
        &mut self.nodes[id.index()]
    }

    /// All node ids, in insertion order (parents before children).
    pub fn ids(&self) -> impl Iterator<Item = NodeId> {
        (0..self.nodes.len() as u32).map(NodeId)
    }

    /// The local transform, to change. Marks the node's subtree stale.
    pub fn transform_mut(&mut self, id: NodeId) -> &mut Transform {
        self.mark_stale(id);
        &mut self.nodes[id.index()].transform
    }

    fn mark_stale(&self, id: NodeId) {
        let mut stack = vec![id];
        while let Some(n) = stack.pop() {
            let node = &self.nodes[n.index()];
            // A stale node's subtree is already stale (invariant kept by this walk).
            if node.stale.replace(true) && n != id {
                continue;
            }
            stack.extend_from_slice(&node.children);
        }
    }

    /// The node's world matrix (parent's world × local), recomputed only when stale.
    ///
    /// A loop, not a recursion: a file may nest nodes a hundred thousand deep. The stale
    /// ancestors are collected up to the first fresh one (whose own ancestors are fresh
    /// too: a node is only made fresh through its parent), then computed downward.
    pub fn world_matrix(&self, id: NodeId) -> Mat4 {
        let node = &self.nodes[id.index()];
        if !node.stale.get() {
            return node.world.get();
        }
        let mut chain = vec![id];
        let mut above = node.parent;
        while let Some(p) = above.filter(|p| self.nodes[p.index()].stale.get()) {
            chain.push(p);
            above = self.nodes[p.index()].parent;
        }
        let mut world = above.map_or(Mat4::IDENTITY, |p| self.nodes[p.index()].world.get());
        for n in chain.into_iter().rev() {
            let node = &self.nodes[n.index()];
            world *= node.transform.matrix();
            node.world.set(world);
            node.stale.set(false);
        }
        world
    }

    /// The node's origin in world space.
    pub fn world_position(&self, id: NodeId) -> Vec3 {
        self.world_matrix(id).w_axis.truncate()
    }

    /// Whether the node and all its ancestors are visible.
    pub fn is_visible(&self, id: NodeId) -> bool {
        let mut n = Some(id);
        while let Some(i) = n {
            let node = &self.nodes[i.index()];
            if !node.visible {
                return false;
            }
            n = node.parent;
        }
        true
    }

    /// Visible geometry nodes, in insertion order.
    pub fn geometries(&self) -> impl Iterator<Item = (NodeId, &Geometry)> + '_ {
        self.ids()
            .filter_map(move |id| match &self.nodes[id.index()].kind {
                NodeKind::Geometry(g) if self.is_visible(id) => Some((id, g)),
                _ => None,
            })
    }

    /// Visible lights with their world positions.
    pub fn lights(&self) -> impl Iterator<Item = (NodeId, &Light, Vec3)> + '_ {
        self.ids()
            .filter_map(move |id| match &self.nodes[id.index()].kind {
                NodeKind::Light(l) if self.is_visible(id) => Some((id, l, self.world_position(id))),
                _ => None,
            })
    }

    /// The camera of a camera node.
    pub fn camera(&self, id: NodeId) -> Option<&Camera> {
        match &self.nodes[id.index()].kind {
            NodeKind::Camera(c) => Some(c),
            _ => None,
        }
    }
    /// The camera of a camera node, mutably.
    pub fn camera_mut(&mut self, id: NodeId) -> Option<&mut Camera> {
        match &mut self.nodes[id.index()].kind {
            NodeKind::Camera(c) => Some(c),
            _ => None,
        }
    }
    /// The geometry of a geometry node.
    pub fn geometry(&self, id: NodeId) -> Option<&Geometry> {
        match &self.nodes[id.index()].kind {
            NodeKind::Geometry(g) => Some(g),
            _ => None,
        }
    }
    /// The geometry of a geometry node, mutably.
    pub fn geometry_mut(&mut self, id: NodeId) -> Option<&mut Geometry> {
        match &mut self.nodes[id.index()].kind {
            NodeKind::Geometry(g) => Some(g),
            _ => None,
        }
    }
    /// The light of a light node, mutably.
    pub fn light_mut(&mut self, id: NodeId) -> Option<&mut Light> {
        match &mut self.nodes[id.index()].kind {
            NodeKind::Light(l) => Some(l),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn world_matrices_follow_parents_and_refresh_when_stale() {
        let mut w = World::new();
        let a = w.add_group("a", w.root());
        let b = w.add_group("b", a);
        w.transform_mut(a).set_translation(Vec3::new(1.0, 0.0, 0.0));
        w.transform_mut(b).set_translation(Vec3::new(0.0, 2.0, 0.0));
        assert_eq!(w.world_position(b), Vec3::new(1.0, 2.0, 0.0));
        w.transform_mut(a).translate(Vec3::new(0.0, 0.0, 3.0));
        assert_eq!(
            w.world_position(b),
            Vec3::new(1.0, 2.0, 3.0),
            "child follows a moved parent"
        );
        w.transform_mut(a).set_scale(Vec3::splat(2.0));
        assert_eq!(
            w.world_position(b),
            Vec3::new(1.0, 4.0, 3.0),
            "parent scale applies to child offset"
        );
    }

    #[test]
    fn lookup_by_name_and_visibility() {
        let mut w = World::new();
        let g = w.add_group("g", w.root());
        let l = w.add_light("lamp", g, Light::default());
        assert_eq!(w.find("lamp"), Some(l));
        assert_eq!(w.find("nothing"), None);
        assert_eq!(w.lights().count(), 1);
        w.node_mut(g).visible = false;
        assert_eq!(w.lights().count(), 0, "hidden parent hides the subtree");
    }
}
