//! Invalidate instead of expire: which parts of the world changed since the last frame,
//! so that a cube face is captured again only when something it sees changed.
//!
//! Each frame the world is compared with the last one: every geometry node's bounding
//! sphere and every light's position, colour, intensity and range, all in absolute
//! coordinates (the world is stored relative to the eye, which the fly camera moves).
//! What differs becomes a *changed region*: both the old and the new sphere of a node
//! that moved, both ranges of a light that moved or changed (a light changes what it
//! reaches). Nodes whose look changes without moving (the bubbles: their noise drifts
//! every frame) are changed regions every frame.
//!
//! A captured face stays valid until a changed region enters its frustum or its probe
//! moves; a valid face shows what a capture now would show, bit for bit, because the
//! renderer draws only what is in a face's frustum and lights only what a light's range
//! reaches there. What changed also says how much of the face must be redone
//! ([`ChangeKind::refresh`]): a light's change leaves its G-buffer as it was, a
//! bubble's (drawn after the composite) its lighting too.

use framework::render::Refresh;
use framework::{NodeId, World};
use glam::{DVec3, Vec3};
use std::collections::{HashMap, HashSet};

/// What kind of thing changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChangeKind {
    /// A node drawn into the G-buffer.
    Geometry,
    /// A light.
    Light,
    /// A node drawn after the composite (a bubble).
    Forward,
}

impl ChangeKind {
    /// How much of a face this change reaches must be captured again, on a probe that
    /// keeps its G-buffer.
    pub fn refresh(self) -> Refresh {
        match self {
            ChangeKind::Geometry => Refresh::Full,
            ChangeKind::Light => Refresh::Relight,
            ChangeKind::Forward => Refresh::Composite,
        }
    }
}

/// A sphere in absolute coordinates whose look changed, and the node it belongs to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChangedRegion {
    /// The node (a probe leaves its own bubbles' changes out: they are not in its faces).
    pub node: NodeId,
    /// What the node is (the tracker knows geometry from lights; the app marks the
    /// nodes it draws after the composite as [`ChangeKind::Forward`]).
    pub kind: ChangeKind,
    /// Centre, absolute.
    pub center: DVec3,
    /// Radius.
    pub radius: f32,
}

impl ChangedRegion {
    /// The centre relative to `eye` (the frame's coordinates).
    pub fn relative_center(&self, eye: DVec3) -> Vec3 {
        (self.center - eye).as_vec3()
    }
}

/// What one node looked like last frame.
#[derive(Clone, Copy, Debug, PartialEq)]
enum NodeState {
    /// A geometry node's bounding sphere (absolute centre, radius).
    Bound(DVec3, f32),
    /// A light: absolute position, colour × intensity, range.
    Light(DVec3, Vec3, f32),
}

impl NodeState {
    /// The sphere this state occupies or affects.
    fn region(self, node: NodeId) -> ChangedRegion {
        let (center, radius, kind) = match self {
            NodeState::Bound(c, r) => (c, r, ChangeKind::Geometry),
            NodeState::Light(c, _, r) => (c, r, ChangeKind::Light),
        };
        ChangedRegion {
            node,
            kind,
            center,
            radius,
        }
    }

    /// Whether two states differ by more than the rounding of re-placing a node
    /// relative to a moved eye.
    fn differs(self, other: NodeState) -> bool {
        let moved = |a: DVec3, b: DVec3| (a - b).length() > 1e-5 * (1.0 + a.length());
        match (self, other) {
            (NodeState::Bound(a, r), NodeState::Bound(b, s)) => moved(a, b) || r != s,
            (NodeState::Light(a, c, r), NodeState::Light(b, d, s)) => {
                moved(a, b) || c != d || r != s
            }
            _ => true,
        }
    }
}

/// The world as it was last frame.
#[derive(Default)]
pub struct ChangeTracker {
    last: HashMap<NodeId, NodeState>,
}

impl ChangeTracker {
    /// The regions that changed since the last call. `eye` is the absolute position of
    /// the world's origin; `always` lists nodes whose look changes every frame. Nodes
    /// that appeared or disappeared count with their one sphere. The first call only
    /// records (every face is uncaptured then anyway).
    pub fn changes(&mut self, world: &World, eye: DVec3, always: &[NodeId]) -> Vec<ChangedRegion> {
        let mut now = HashMap::new();
        for (id, g) in world.geometries() {
            let model = world.world_matrix(id);
            // An unbounded node (no culling radius) reaches every face.
            let (center, radius) = g
                .world_bound(&model)
                .unwrap_or((model.w_axis.truncate(), f32::INFINITY));
            now.insert(id, NodeState::Bound(eye + center.as_dvec3(), radius));
        }
        for (id, light, position) in world.lights() {
            let state = NodeState::Light(
                eye + position.as_dvec3(),
                light.color * light.intensity,
                light.radius,
            );
            now.insert(id, state);
        }
        let first = self.last.is_empty();
        let always: HashSet<NodeId> = always.iter().copied().collect();
        let mut changed = Vec::new();
        for (&id, &state) in &now {
            match self.last.get(&id) {
                Some(&before) if before.differs(state) => {
                    changed.push(before.region(id));
                    changed.push(state.region(id));
                }
                Some(_) if always.contains(&id) => changed.push(state.region(id)),
                Some(_) => {}
                None if !first => changed.push(state.region(id)),
                None => {}
            }
        }
        for (&id, &before) in &self.last {
            if !now.contains_key(&id) {
                changed.push(before.region(id));
            }
        }
        self.last = now;
        // A stable order (the maps' is not), so runs are reproducible.
        changed.sort_by_key(|c| c.node.index());
        changed
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use framework::scene::Light;

    #[test]
    fn only_what_moved_or_changed_is_reported_with_its_old_and_new_place() {
        let mut world = World::new();
        let root = world.root();
        let lamp = world.add_light("lamp", root, Light::default());
        let group = world.add_group("g", root);
        let mut tracker = ChangeTracker::default();
        assert!(
            tracker.changes(&world, DVec3::ZERO, &[]).is_empty(),
            "first call"
        );
        assert!(
            tracker.changes(&world, DVec3::ZERO, &[]).is_empty(),
            "nothing moved"
        );
        world.transform_mut(lamp).set_translation(Vec3::X);
        let c = tracker.changes(&world, DVec3::ZERO, &[]);
        assert_eq!(c.len(), 2, "the lamp before and after: {c:?}");
        assert_eq!((c[0].center, c[1].center), (DVec3::ZERO, DVec3::X));
        assert_eq!(c[0].radius, Light::default().radius);
        assert_eq!(c[0].kind, ChangeKind::Light);
        // The eye moved, and the world moved back by as much: nothing changed.
        world.transform_mut(lamp).set_translation(Vec3::ZERO);
        assert!(tracker.changes(&world, DVec3::X, &[]).is_empty());
        if let Some(l) = world.light_mut(lamp) {
            l.intensity = 3.0;
        }
        assert_eq!(tracker.changes(&world, DVec3::X, &[]).len(), 2, "brighter");
        assert_eq!(
            tracker.changes(&world, DVec3::X, &[lamp]).len(),
            1,
            "always"
        );
        assert!(
            tracker.changes(&world, DVec3::X, &[group]).is_empty(),
            "not drawn"
        );
    }
}
