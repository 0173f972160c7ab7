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
    /// What its last capture drew: what the schedule's cost model predicts the next
    /// one from (`capture_cost.rs`).
    last_draws: CaptureDraws,
}

/// The other bubbles' views drawn per face in a probe's capture
/// (`DrawStats::view_draws`), and how many bubbles it could draw: what the cost model
/// prices a capture by besides its texels (`capture_cost.rs`; the scene's own views
/// were too cheap to show in the fit).
///
/// The bubbles a capture may draw change: a first capture draws none (no bubble has a
/// map to show yet), and a prediction from its count alone would make every later
/// capture look cheap — with 5000 bubbles, the frames spent ten times their capture
/// budget. So the count is kept per bubble that could be drawn.
#[derive(Clone, Copy, Debug, Default)]
struct CaptureDraws {
    bubble_views_per_face: f32,
    drawable_bubbles: usize,
}

/// The views per face a bubble adds before a capture has drawn any: the six faces
/// share the directions, so a small bubble lands in one of them, a sixth a face on
/// average (more for bubbles over the faces' edges, fewer for those too small to draw;
/// the probe's own ratio replaces it after its first capture with bubbles).
const BUBBLE_VIEWS_PER_FACE: f32 = 1.0 / 6.0;

impl CaptureDraws {
    fn new(bubble_views: u32, faces: usize, drawable_bubbles: usize) -> Self {
        CaptureDraws {
            bubble_views_per_face: bubble_views as f32 / faces.max(1) as f32,
            drawable_bubbles,
        }
    }

    /// The bubble views per face of a capture with `drawable_bubbles` other bubbles to
    /// draw: as last time per bubble (or a sixth of each before any was drawn).
    fn predicted(&self, drawable_bubbles: usize) -> f32 {
        let per_bubble = if self.drawable_bubbles > 0 {
            self.bubble_views_per_face / self.drawable_bubbles as f32
        } else {
            BUBBLE_VIEWS_PER_FACE
        };
        per_bubble * drawable_bubbles as f32
    }
}

impl Probe {
    /// A probe with a fresh (never captured) cube map.
    pub fn new(members: Vec<usize>, member_nodes: Vec<NodeId>, capture: CubeCapture) -> Self {
        Probe {
            members,
            member_nodes,
            capture,
            captured: [None; 6],
            last_draws: CaptureDraws::default(),
        }
    }

    /// Records what a capture drew: `bubble_views` views of other bubbles over `faces`
    /// faces, with `drawable_bubbles` other bubbles it could have drawn.
    pub fn record_draws(&mut self, bubble_views: u32, faces: usize, drawable_bubbles: usize) {
        self.last_draws = CaptureDraws::new(bubble_views, faces, drawable_bubbles);
    }

    /// The other bubbles' views per face its next capture will draw when
    /// `drawable_bubbles` of them can be drawn (`CaptureDraws::predicted`).
    pub fn predicted_bubble_views_per_face(&self, drawable_bubbles: usize) -> f32 {
        self.last_draws.predicted(drawable_bubbles)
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

    /// The frame each face was captured in, `None` for a face never captured.
    pub fn capture_frames(&self) -> [Option<u64>; 6] {
        self.captured.map(|r| r.map(|r| r.frame))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_first_capture_without_bubbles_does_not_make_the_next_look_cheap() {
        // The first capture drew no bubble over its 6 faces (none had a map yet); 4999
        // others can be drawn now: a sixth of each a face, not none.
        let first = CaptureDraws::new(0, 6, 0);
        assert_eq!(first.predicted(0), 0.0);
        assert!((first.predicted(4999) - 4999.0 / 6.0).abs() < 1e-3);
        // Once it has drawn bubbles, its own ratio: 30 views of 90 bubbles over 6 faces,
        // then 180 bubbles draw twice as many.
        let drawn = CaptureDraws::new(30, 6, 90);
        assert_eq!(drawn.predicted(90), 5.0);
        assert_eq!(drawn.predicted(180), 10.0);
        assert_eq!(
            CaptureDraws::new(0, 0, 0).predicted(0),
            0.0,
            "no faces: no NaN"
        );
    }
}
