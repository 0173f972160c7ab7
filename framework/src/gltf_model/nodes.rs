//! The default scene's node tree, flattened parents first with an explicit stack: a
//! chain of a hundred thousand nodes is a loop, not a recursion that overflows the
//! stack. A node reached twice is a cycle (or a node with two parents, which glTF
//! forbids too).

use super::{checks, GltfNode};
use crate::{Error, Result};
use glam::{Quat, Vec3};
use std::path::Path;

/// The nodes of the default scene (or the first), parents before children, with their
/// lights checked.
pub(super) fn flattened(document: &gltf::Document, path: &Path) -> Result<Vec<GltfNode>> {
    let bad = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason,
    };
    let scene = document
        .default_scene()
        .or_else(|| document.scenes().next())
        .ok_or_else(|| bad("no scene".into()))?;
    let mut nodes = Vec::new();
    let mut seen = vec![false; document.nodes().count()];
    let mut stack: Vec<(gltf::Node, Option<usize>)> = scene.nodes().map(|n| (n, None)).collect();
    stack.reverse();
    while let Some((node, parent)) = stack.pop() {
        if std::mem::replace(&mut seen[node.index()], true) {
            return Err(bad(format!(
                "nodes[{}] is reached twice: the node tree has a cycle or a node with two parents",
                node.index()
            )));
        }
        let (t, r, s) = node.transform().decomposed();
        let (translation, rotation, scale) = (Vec3::from(t), Quat::from_array(r), Vec3::from(s));
        if !(translation.is_finite() && rotation.is_finite() && scale.is_finite()) {
            return Err(bad(format!(
                "nodes[{}]: its transform is not finite",
                node.index()
            )));
        }
        let light = match node.light() {
            Some(l) if !matches!(l.kind(), gltf::khr_lights_punctual::Kind::Directional) => {
                Some(checks::light(&l, path)?)
            }
            _ => None,
        };
        let me = nodes.len();
        nodes.push(GltfNode {
            name: node
                .name()
                .map_or_else(|| format!("node {}", node.index()), String::from),
            parent,
            translation,
            rotation: rotation.normalize(),
            scale,
            mesh: node.mesh().map(|m| m.index()),
            light,
        });
        let first_child = stack.len();
        stack.extend(node.children().map(|c| (c, Some(me))));
        stack[first_child..].reverse();
    }
    Ok(nodes)
}
