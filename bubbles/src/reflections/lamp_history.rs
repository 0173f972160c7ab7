//! The lamps of the last frames, for the lamp correction
//! (`shaders/bubbles/common/lamp_correction.glsl`): a face captured k frames ago is corrected
//! by lighting its surface with the lamps of now and of then, so the shader needs the
//! lamps as they were in every frame a face still in use was captured in.
//!
//! A ring of [`HISTORY`] (`LAMP_HISTORY_FRAMES`) frames, one row each, kept on the CPU in
//! absolute coordinates (the world is stored relative to the eye, which moves). The
//! bubble program gets them as uniforms relative to the eye of now: this frame's lamps
//! (`LampNow`, for every bubble) and, per bubble, the lamps of each face's capture
//! (`LampThen`). They were a texture, one row a frame, until the shader's four fetches a
//! lamp turned out to cost a quarter of the correction on llvmpipe (docs/notebook.md,
//! "eleventh pass"). A face older than the ring is not corrected (its row is gone); the
//! schedule captures a face in use long before (in the bench's steady state a face's age
//! is some ten frames).

use super::settings::MAX_CORRECTED_LAMPS;
use glam::{DVec3, Vec3, Vec4};

/// Frames the table remembers.
const HISTORY: u32 = crate::reflections::settings::LAMP_HISTORY_FRAMES;

/// One lamp in one frame: absolute position, colour × intensity, range.
pub type LampState = (DVec3, Vec3, f32);

/// The lamps of the last [`HISTORY`] frames.
pub struct LampHistory {
    rows: Vec<Vec<LampState>>,
    /// When a lamp last changed.
    changes: LastChange,
}

/// The last frame whose lamps differed from the ones recorded before it: a face
/// captured since is lit as the lamps light it now, and its correction would add
/// nothing.
#[derive(Default)]
struct LastChange {
    lamps: Option<Vec<LampState>>,
    frame: Option<u64>,
}

impl LastChange {
    fn record(&mut self, frame: u64, lamps: &[LampState]) {
        match &mut self.lamps {
            Some(last) if last != lamps => {
                self.frame = Some(frame);
                // In place: no allocation a frame while the lamps keep their number.
                last.clear();
                last.extend_from_slice(lamps);
            }
            Some(_) => {}
            None => self.lamps = Some(lamps.to_vec()),
        }
    }

    /// Whether a lamp changed after frame `captured`.
    fn after(&self, captured: u64) -> bool {
        self.frame.is_some_and(|c| c > captured)
    }
}

/// The lamp correction's uniforms for one bubble's map: per face whether it is
/// corrected, and the lamps of its capture (`FaceCorrected`, `LampThen`).
pub struct FaceLamps {
    /// 1 for a face captured in an earlier frame the history still holds, else 0.
    pub corrected: [f32; 6],
    /// Face f's lamp i at `2 (f · count + i)` and the next entry, as [`LampHistory::now`]
    /// gives them.
    pub then: Vec<Vec4>,
}

impl FaceLamps {
    /// No face corrected (a map without lookup maps, or none captured yet).
    pub fn none() -> Self {
        FaceLamps {
            corrected: [0.0; 6],
            then: Vec::new(),
        }
    }
}

impl Default for LampHistory {
    fn default() -> Self {
        Self::new()
    }
}

impl LampHistory {
    /// An empty history (every row without lamps).
    pub fn new() -> Self {
        LampHistory {
            rows: vec![Vec::new(); HISTORY as usize],
            changes: LastChange::default(),
        }
    }

    /// The row of frame `frame`.
    fn row(frame: u64) -> usize {
        (frame % HISTORY as u64) as usize
    }

    /// Whether frame `captured`, seen in frame `now`, is still in the ring.
    fn remembers(captured: u64, now: u64) -> bool {
        now.saturating_sub(captured) < HISTORY as u64
    }

    /// Whether the correction has anything to do for a face captured in frame
    /// `captured`, seen in frame `now`: a lamp changed after its capture, and its row is
    /// still in the table (an older face is not corrected at all).
    pub fn changed_since(&self, captured: u64, now: u64) -> bool {
        Self::remembers(captured, now) && self.changes.after(captured)
    }

    /// Records the lamps of frame `frame` (at most [`MAX_CORRECTED_LAMPS`] are
    /// corrected; the app checks at start-up that they fit).
    pub fn record(&mut self, frame: u64, lamps: Vec<LampState>) {
        self.changes.record(frame, &lamps);
        self.rows[Self::row(frame)] = lamps;
    }

    /// How many lamps frame `frame` had, as the shader loops over them (`LampCount`).
    pub fn count(&self, frame: u64) -> usize {
        self.rows[Self::row(frame)].len().min(MAX_CORRECTED_LAMPS)
    }

    /// Frame `now`'s lamps relative to `eye`, two entries each (`LampNow`).
    pub fn now(&self, now: u64, eye: DVec3) -> Vec<Vec4> {
        let mut out = Vec::with_capacity(2 * self.count(now));
        self.push_row(&mut out, now, now, eye);
        out
    }

    /// The lamps of the faces captured in `captured` (per face, `None`: never), seen in
    /// frame `now` from `eye`.
    pub fn faces(&self, captured: [Option<u64>; 6], now: u64, eye: DVec3) -> FaceLamps {
        let corrected =
            captured.map(|c| c.is_some_and(|c| c != now && Self::remembers(c, now)) as u8 as f32);
        let mut then = Vec::with_capacity(12 * self.count(now));
        for (f, c) in captured.iter().enumerate() {
            match c {
                &Some(c) if corrected[f] != 0.0 => self.push_row(&mut then, c, now, eye),
                // Never read (the face is not corrected): the slots keep their place.
                _ => then.resize(then.len() + 2 * self.count(now), Vec4::ZERO),
            }
        }
        FaceLamps { corrected, then }
    }

    /// Appends the first `count(now)` lamps of frame `frame`'s row relative to `eye`: a
    /// lamp that row lacks is black (it adds nothing).
    fn push_row(&self, out: &mut Vec<Vec4>, frame: u64, now: u64, eye: DVec3) {
        let row = &self.rows[Self::row(frame)];
        for i in 0..self.count(now) {
            match row.get(i) {
                Some(&(at, color, radius)) => {
                    out.push((at - eye).as_vec3().extend(radius));
                    out.push(color.extend(0.0));
                }
                None => out.extend([Vec4::ZERO; 2]),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_face_needs_correcting_only_for_a_change_after_its_capture() {
        let lamp = |x: f64| (DVec3::new(x, 1.0, 0.0), Vec3::ONE, 4.0);
        let mut changes = LastChange::default();
        for frame in 0..5 {
            changes.record(frame, &[lamp(0.0)]);
        }
        assert!(!changes.after(0), "still lamps change nothing");
        changes.record(5, &[lamp(0.5)]);
        assert!(changes.after(4) && !changes.after(5));
        changes.record(6, &[lamp(0.5)]);
        assert!(
            changes.after(4) && !changes.after(5),
            "a still frame keeps the change"
        );
        changes.record(7, &[lamp(0.5), lamp(2.0)]);
        assert!(changes.after(6), "a lamp added is a change");
        changes.record(8, &[]);
        assert!(changes.after(7), "and so is one taken away");
    }

    #[test]
    fn each_face_gets_the_lamps_of_its_capture_relative_to_the_eye_of_now() {
        let lamp = |x: f64| (DVec3::new(x, 1.0, 0.0), Vec3::new(1.0, 2.0, 3.0), 4.0);
        let mut h = LampHistory::new();
        for frame in 0..=300 {
            // Two lamps until frame 299, which has one.
            let lamps = match frame {
                299.. => vec![lamp(frame as f64)],
                _ => vec![lamp(frame as f64), lamp(-(frame as f64))],
            };
            h.record(frame, lamps);
        }
        let eye = DVec3::new(10.0, 0.0, 0.0);
        let now = h.now(300, eye);
        assert_eq!(h.count(300), 1);
        assert_eq!(
            now,
            vec![
                Vec4::new(290.0, 1.0, 0.0, 4.0),
                Vec4::new(1.0, 2.0, 3.0, 0.0)
            ]
        );
        // Face 0 this frame, 1 a frame ago, 2 too old for the ring, 3 never, 4 and 5
        // ten frames ago.
        let faces = h.faces(
            [Some(300), Some(299), Some(20), None, Some(290), Some(290)],
            300,
            eye,
        );
        assert_eq!(faces.corrected, [0.0, 1.0, 0.0, 0.0, 1.0, 1.0]);
        // Two entries a face (one lamp now), every face keeping its place.
        assert_eq!(faces.then.len(), 12);
        assert_eq!(faces.then[2], Vec4::new(289.0, 1.0, 0.0, 4.0));
        assert_eq!(faces.then[8], Vec4::new(280.0, 1.0, 0.0, 4.0));
        assert_eq!(
            faces.then[0],
            Vec4::ZERO,
            "a face not corrected is never read"
        );
    }
}
