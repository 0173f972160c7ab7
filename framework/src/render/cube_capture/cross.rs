//! A cube map's faces laid out as a cross, for looking at one.

use super::CubeCapture;
use crate::render::{ClearAction, DeferredRenderer, Renderer};
use crate::resources::{CubeFace, RenderTarget, TextureFormat};
use crate::Result;
use glow::HasContext;

impl CubeCapture {
    /// The cube map as a 4:3 horizontal cross, tone mapped: row 1 has +Y in column 2;
    /// row 2 is −X, +Z, +X, −Z; row 3 has −Y in column 2. Each face is shown in GL's
    /// texel layout (its row 0, `t = 0`, at the top), so neighbouring faces meet along
    /// their shared edges.
    pub fn cross_image(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
    ) -> Result<image::RgbaImage> {
        let gl = r.gl().clone();
        let s = self.cube.size();
        let hdr = RenderTarget::with_textures(
            &gl,
            "cross face hdr",
            s,
            s,
            &[TextureFormat::Rgba16F],
            None,
        )?;
        let ldr = RenderTarget::with_textures(
            &gl,
            "cross face ldr",
            s,
            s,
            &[TextureFormat::Rgba8],
            None,
        )?;
        let mut cross = image::RgbaImage::from_pixel(4 * s, 3 * s, image::Rgba([0, 0, 0, 255]));
        for face in CubeFace::ALL {
            // The tone-map pass reads a 2D texture: copy the face into one first.
            unsafe {
                let n = s as i32;
                gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.faces[face.index()].raw()));
                gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(hdr.raw()));
                gl.blit_framebuffer(
                    0,
                    0,
                    n,
                    n,
                    0,
                    0,
                    n,
                    n,
                    glow::COLOR_BUFFER_BIT,
                    glow::NEAREST,
                );
                gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            }
            r.begin_pass(&ldr, ClearAction::LOAD);
            deferred.tonemap(r, hdr.color_texture(0).expect("colour"))?;
            r.end_pass();
            // read_rgba8 gives image order (GL's top row first); flip so row 0 is t = 0.
            let image = image::imageops::flip_vertical(&ldr.read_rgba8(0)?);
            let (cx, cy) = match face {
                CubeFace::PosY => (1, 0),
                CubeFace::NegX => (0, 1),
                CubeFace::PosZ => (1, 1),
                CubeFace::PosX => (2, 1),
                CubeFace::NegZ => (3, 1),
                CubeFace::NegY => (1, 2),
            };
            image::imageops::replace(&mut cross, &image, (cx * s) as i64, (cy * s) as i64);
        }
        Ok(cross)
    }
}
