//! A reflection probe: one cube map at the centre of one bubble (or of a group of
//! bubbles that share it), with the time and frame each face was last captured.

use framework::render::CubeCapture;
use framework::{CubeFace, NodeId};

/// One cube map and the bubbles that sample it.
pub struct Probe {
    /// Indices of the bubbles that sample this probe.
    pub members: Vec<usize>,
    /// Their nodes (left out of the probe's own capture).
    pub member_nodes: Vec<NodeId>,
    /// The cube map and its face targets.
    pub capture: CubeCapture,
    /// For each face: the simulated time and frame number of its last capture.
    captured: [Option<(f64, u64)>; 6],
}

impl Probe {
    /// A probe with a fresh (never captured) cube map.
    pub fn new(members: Vec<usize>, member_nodes: Vec<NodeId>, capture: CubeCapture) -> Self {
        Probe {
            members,
            member_nodes,
            capture,
            captured: [None; 6],
        }
    }

    /// The face size.
    pub fn size(&self) -> u32 {
        self.capture.cube_map().size()
    }

    /// Replaces the cube map (a new face size); every face is then uncaptured.
    pub fn replace_capture(&mut self, capture: CubeCapture) {
        self.capture = capture;
        self.captured = [None; 6];
    }

    /// The largest on-screen radius of this probe's bubbles (`sizes`: per bubble,
    /// visible and radius in pixels).
    pub fn largest_radius_px(&self, sizes: &[(bool, f32)]) -> f32 {
        self.members.iter().map(|&i| sizes[i].1).fold(0.0, f32::max)
    }

    /// Frames since `face` was captured, or `u32::MAX` if never.
    pub fn age(&self, face: CubeFace, frame: u64) -> u32 {
        match self.captured[face.index()] {
            Some((_, f)) => frame.saturating_sub(f).min(u32::MAX as u64 - 1) as u32,
            None => u32::MAX,
        }
    }

    /// Whether `face` already shows the scene at `time`: captured at that very time, or
    /// captured at all when the scene does not change over time.
    pub fn face_current(&self, face: CubeFace, time: f64, scene_static: bool) -> bool {
        match self.captured[face.index()] {
            Some((t, _)) => scene_static || t == time,
            None => false,
        }
    }

    /// Whether every face holds a capture (only then do its bubbles sample it).
    pub fn complete(&self) -> bool {
        self.captured.iter().all(Option::is_some)
    }

    /// Whether any face was never captured.
    pub fn has_empty_faces(&self) -> bool {
        self.captured.iter().any(Option::is_none)
    }

    /// Records a capture of `face`.
    pub fn mark_captured(&mut self, face: CubeFace, time: f64, frame: u64) {
        self.captured[face.index()] = Some((time, frame));
    }
}
