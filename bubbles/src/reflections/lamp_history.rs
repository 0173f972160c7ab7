//! The lamps of the last frames, for the lamp correction
//! (`shaders/bubbles/common/lamp_correction.glsl`): a face captured k frames ago is corrected
//! by lighting its surface with the lamps of now and of then, so the shader needs the
//! lamps as they were in every frame a face still in use was captured in.
//!
//! A ring of [`HISTORY`] (`LAMP_HISTORY_FRAMES`) frames, one row each, kept on the CPU in absolute coordinates
//! (the world is stored relative to the eye, which moves) and uploaded each frame
//! relative to the eye of now, as one RGBA32F texture: 2 × [`MAX_CORRECTED_LAMPS`]
//! texels a row (position and range; colour × intensity), 128 KiB in all. A face older
//! than the ring is not corrected (its row is gone); the schedule captures a face in
//! use long before (in the bench's steady state a face's age is some ten frames).

use super::settings::MAX_CORRECTED_LAMPS;
use crate::Error;
use framework::{Texture, TextureFormat};
use glam::{DVec3, Vec3};
use std::rc::Rc;

/// Frames the table remembers.
const HISTORY: u32 = crate::reflections::settings::LAMP_HISTORY_FRAMES;

/// One lamp in one frame: absolute position, colour × intensity, range.
pub type LampState = (DVec3, Vec3, f32);

/// The lamps of the last [`HISTORY`] frames and the texture that holds them.
pub struct LampHistory {
    rows: Vec<Vec<LampState>>,
    texture: Rc<Texture>,
    /// The table's bytes, kept so a frame's upload allocates nothing.
    bytes: Vec<u8>,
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

impl LampHistory {
    /// An empty history (every row without lamps).
    pub fn new(gl: &framework::Gl) -> Result<Self, Error> {
        let width = 2 * MAX_CORRECTED_LAMPS as u32;
        let texture = Texture::empty(gl, width, HISTORY, TextureFormat::Rgba32F)?;
        texture.set_filter(framework::resources::Filter::Nearest);
        Ok(LampHistory {
            rows: vec![Vec::new(); HISTORY as usize],
            texture: Rc::new(texture),
            bytes: Vec::new(),
            changes: LastChange::default(),
        })
    }

    /// The table (what the bubble program samples as `LampHistory`).
    pub fn texture(&self) -> &Rc<Texture> {
        &self.texture
    }

    /// The row of frame `frame`.
    pub fn row(frame: u64) -> u32 {
        (frame % HISTORY as u64) as u32
    }

    /// The row of a face captured in `captured` as seen in frame `now`, `None` when it
    /// has been overwritten since.
    pub fn row_of_capture(captured: u64, now: u64) -> Option<u32> {
        (now.saturating_sub(captured) < HISTORY as u64).then(|| Self::row(captured))
    }

    /// Whether the correction has anything to do for a face captured in frame
    /// `captured`, seen in frame `now`: a lamp changed after its capture, and its row is
    /// still in the table (an older face is not corrected at all).
    pub fn changed_since(&self, captured: u64, now: u64) -> bool {
        Self::row_of_capture(captured, now).is_some() && self.changes.after(captured)
    }

    /// Records the lamps of frame `frame` and uploads the table relative to `eye`.
    pub fn record(&mut self, frame: u64, lamps: Vec<LampState>, eye: DVec3) -> Result<(), Error> {
        self.changes.record(frame, &lamps);
        self.rows[Self::row(frame) as usize] = lamps;
        self.bytes.clear();
        for row in &self.rows {
            for i in 0..MAX_CORRECTED_LAMPS {
                // An unused slot is a black lamp (it adds nothing).
                let texels = match row.get(i) {
                    Some(&(at, color, radius)) => {
                        let at = (at - eye).as_vec3();
                        [at.x, at.y, at.z, radius, color.x, color.y, color.z, 0.0]
                    }
                    None => [0.0; 8],
                };
                self.bytes
                    .extend(texels.iter().flat_map(|v| v.to_ne_bytes()));
            }
        }
        self.texture.write(&self.bytes)?;
        Ok(())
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
}
