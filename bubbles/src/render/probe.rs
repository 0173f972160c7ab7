//! A reflection probe: one cube map at the centre of one bubble (or of a group of
//! bubbles that share it), with the time, frame and place each face was last captured,
//! and whether it is still valid (nothing it sees changed since: `invalidation.rs`) or
//! what it needs redone.

use super::invalidation::ChangedRegion;
use framework::render::{CubeCapture, Refresh};
use framework::{CameraView, CubeFace, NodeId};
use glam::{DVec3, Vec3};

/// One face's last capture.
#[derive(Clone, Copy, Debug)]
struct FaceRecord {
    /// Simulated time of the capture.
    time: f64,
    /// Frame number of the capture.
    frame: u64,
    /// The probe's absolute position then.
    eye: DVec3,
    /// What a capture now must redo to show the world as it is (`None`: nothing, the
    /// face is valid).
    stale: Option<Refresh>,
}

/// One cube map and the bubbles that sample it.
pub struct Probe {
    /// Indices of the bubbles that sample this probe.
    pub members: Vec<usize>,
    /// Their nodes (left out of the probe's own capture).
    pub member_nodes: Vec<NodeId>,
    /// The cube map and its face targets.
    pub capture: CubeCapture,
    /// For each face: its last capture.
    captured: [Option<FaceRecord>; 6],
    /// Views drawn per face in its last capture (`DrawStats::view_draws`): what the
    /// schedule's cost model reads (`capture_cost.rs`); 0 before the first.
    pub view_draws_per_face: f32,
}

impl Probe {
    /// A probe with a fresh (never captured) cube map.
    pub fn new(members: Vec<usize>, member_nodes: Vec<NodeId>, capture: CubeCapture) -> Self {
        Probe {
            members,
            member_nodes,
            capture,
            captured: [None; 6],
            view_draws_per_face: 0.0,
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
            Some(r) => frame.saturating_sub(r.frame).min(u32::MAX as u64 - 1) as u32,
            None => u32::MAX,
        }
    }

    /// Whether `face` already shows the scene at `time`: captured at that very time, or
    /// captured at all when the scene does not change over time.
    pub fn face_current(&self, face: CubeFace, time: f64, scene_static: bool) -> bool {
        match self.captured[face.index()] {
            Some(r) => scene_static || r.time == time,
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

    /// Where each face was captured (absolute; faces may come from different frames),
    /// `None` for a face never captured.
    pub fn capture_eyes(&self) -> [Option<DVec3>; 6] {
        self.captured.map(|r| r.map(|r| r.eye))
    }

    /// Whether `face` holds a capture that nothing has invalidated.
    pub fn face_valid(&self, face: CubeFace) -> bool {
        self.captured[face.index()].is_some_and(|r| r.stale.is_none())
    }

    /// What capturing `face` now must redo on a relightable capture: everything for a
    /// face never captured, else what invalidated it, else (a valid face captured
    /// again, e.g. with bubbles after a first fill) the composite.
    pub fn refresh(&self, face: CubeFace) -> Refresh {
        match self.captured[face.index()] {
            None => Refresh::Full,
            Some(r) => r.stale.unwrap_or(Refresh::Composite),
        }
    }

    /// Records a capture of `face` made at `time`, frame `frame`, from the absolute
    /// position `eye`.
    pub fn mark_captured(&mut self, face: CubeFace, time: f64, frame: u64, eye: DVec3) {
        self.captured[face.index()] = Some(FaceRecord {
            time,
            frame,
            eye,
            stale: None,
        });
    }

    /// Invalidates every face (something every capture shows changed: the render
    /// mode, the shaders).
    pub fn invalidate_all(&mut self) {
        for r in self.captured.iter_mut().flatten() {
            r.stale = Some(Refresh::Full);
        }
    }

    /// Invalidates the faces that `changes` reach, each as much as the worst change
    /// in it asks (`ChangeKind::refresh`), and every face wholly when the probe moved.
    /// `eye` is the absolute position of the world's origin, `at` the probe's position
    /// in the world now, `far` the capture's far plane.
    pub fn invalidate(&mut self, changes: &[ChangedRegion], eye: DVec3, at: Vec3, far: f32) {
        let here = eye + at.as_dvec3();
        for (f, record) in self.captured.iter_mut().enumerate() {
            let Some(r) = record.as_mut() else {
                continue;
            };
            if r.stale == Some(Refresh::Full) {
                continue;
            }
            if (r.eye - here).length() > 1e-5 * (1.0 + here.length()) {
                r.stale = Some(Refresh::Full);
                continue;
            }
            let frustum = CameraView::cube_face(at, CubeFace::ALL[f], 0.02, far).frustum();
            let reached = changes
                .iter()
                .filter(|c| {
                    !self.member_nodes.contains(&c.node)
                        && frustum.intersects_sphere(c.relative_center(eye), c.radius)
                })
                .map(|c| c.kind.refresh())
                .max();
            r.stale = r.stale.max(reached);
        }
    }
}
