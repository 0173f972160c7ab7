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

    /// Records the lamps of frame `frame` and uploads the table relative to `eye`.
    pub fn record(&mut self, frame: u64, lamps: Vec<LampState>, eye: DVec3) -> Result<(), Error> {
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
