//! A cube map's faces as a 2D array texture: the same texels, every mip level, face `i`
//! (in [`CubeFace::ALL`] order) in layer `i`, kept up to date by copies
//! (`glCopyImageSubData`) after the faces change.
//!
//! Why: llvmpipe samples a `samplerCube` about five times slower than a 2D array — a
//! bubble's one reflection lookup cost more than its whole ray cast — while the face
//! selection and the face coordinates are a few instructions of the shader
//! (`shaders/framework/common/cube_faces.glsl`). What the array lacks is the seamless
//! filter across a face's edge; that shader does it (within half a texel of an edge it
//! blends in the texel of the face across), so the image stays within a few levels of
//! the cube map's (`bubbles/tests/map_sampling.rs`).

use super::{CubeFace, CubeMap, TextureArray};
use crate::Result;
use glow::HasContext;
use std::rc::Rc;

impl CubeMap {
    /// Its faces as a 2D array of as many mip levels, made (and filled) on first call;
    /// from then on [`CubeMap::copy_to_faces`] keeps it up to date.
    pub fn faces(&self) -> Result<Rc<TextureArray>> {
        if let Some(f) = self.faces.get() {
            return Ok(f.clone());
        }
        let array = Rc::new(TextureArray::empty_mipmapped(
            &self.gl,
            self.size,
            6,
            self.mip_levels,
            self.format,
        )?);
        let faces = self.faces.get_or_init(|| array).clone();
        self.copy_to_faces(&CubeFace::ALL);
        Ok(faces)
    }

    /// Whether [`CubeMap::faces`] was asked for (and the copies are made).
    pub fn has_faces(&self) -> bool {
        self.faces.get().is_some()
    }

    /// Copies every level of `faces` into the 2D array, if there is one.
    pub fn copy_to_faces(&self, faces: &[CubeFace]) {
        let Some(array) = self.faces.get() else {
            return;
        };
        for level in 0..self.mip_levels {
            let s = (self.size >> level).max(1) as i32;
            for &face in faces {
                let i = face.index() as i32;
                unsafe {
                    self.gl.copy_image_sub_data(
                        self.raw,
                        glow::TEXTURE_CUBE_MAP,
                        level as i32,
                        0,
                        0,
                        i,
                        array.raw(),
                        glow::TEXTURE_2D_ARRAY,
                        level as i32,
                        0,
                        0,
                        i,
                        s,
                        s,
                        1,
                    );
                }
            }
        }
    }
}
