//! Environment maps from HDR panoramas: an equirectangular image (a Radiance `.hdr`,
//! [`crate::image_io::load_hdr_panorama`]) resampled on the GPU into the six faces of a
//! mipmapped RGBA16F cube map, which the deferred sky then draws (`shaders/framework/common/sky.glsl`):
//! the background of every view and capture, the reflections, and a crude image-based
//! ambient term (a small mip, instead of the procedural sky's gradient).
//!
//! Convention: the panorama's first row is straight up (+Y), its middle column looks
//! along −Z and u grows toward +X (the usual "latitude-longitude" layout of Poly Haven
//! and others); `rotation_deg` turns it about +Y.
//!
//! Half floats end at 65504, and real panoramas hold brighter texels (suns of 1e5):
//! the resampling clamps there, so no map holds an Inf, and the tone map (which
//! saturates smoothly) sees a bright but finite sun.

use super::{ClearAction, Draw, Renderer};
use crate::image_io::HdrImage;
use crate::resources::{Filter, Pipeline, RenderState, Wrap};
use crate::{CubeFace, CubeMap, Result, ShaderProgram, SourceDir, Texture, TextureFormat};
use crate::{RenderTarget, Uniforms};
use glam::{Mat3, Vec3};
use std::rc::Rc;

/// How a panorama becomes the environment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvironmentSettings {
    /// Turn about +Y, degrees.
    pub rotation_deg: f32,
    /// Exposure in stops: radiance × 2^exposure.
    pub exposure: f32,
    /// Linear radiance scale.
    pub intensity: f32,
}

impl Default for EnvironmentSettings {
    fn default() -> Self {
        EnvironmentSettings {
            rotation_deg: 0.0,
            exposure: 0.0,
            intensity: 1.0,
        }
    }
}

/// The panorama as an RGBA32F texture (linear filtering, repeating so the seam wraps).
pub fn panorama_texture(gl: &crate::Gl, image: &HdrImage) -> Result<Texture> {
    let bytes: Vec<u8> = image
        .rgb
        .iter()
        .flat_map(|c| [c[0], c[1], c[2], 1.0])
        .flat_map(f32::to_ne_bytes)
        .collect();
    let t = Texture::with_data(
        gl,
        image.width,
        image.height,
        TextureFormat::Rgba32F,
        Some(&bytes),
    )?;
    t.set_filter(Filter::Linear);
    t.set_wrap(Wrap::Repeat);
    Ok(t)
}

/// The face size that keeps about the panorama's own resolution (a quarter of its
/// width: 90° of 360°), as a power of two between 16 and 2048.
pub fn face_size_for(panorama_width: u32) -> u32 {
    (panorama_width / 4).next_power_of_two().clamp(16, 2048)
}

/// Resamples `panorama` into a mipmapped RGBA16F cube map of `size`² faces.
pub fn environment_cube(
    r: &mut Renderer,
    shader_dir: &SourceDir,
    panorama: &Rc<Texture>,
    size: u32,
    settings: EnvironmentSettings,
) -> Result<Rc<CubeMap>> {
    let gl = r.gl().clone();
    let program = Rc::new(ShaderProgram::load_fullscreen(
        &gl,
        shader_dir,
        "framework/equirect_to_cube",
        "",
    )?);
    let pipeline = Pipeline::new(program, RenderState::fullscreen(), "equirect to cube");
    let cube = Rc::new(CubeMap::empty_mipmapped(&gl, size, TextureFormat::Rgba16F)?);
    let rotation = Mat3::from_rotation_y(settings.rotation_deg.to_radians());
    let scale = settings.intensity * settings.exposure.exp2();
    for face in CubeFace::ALL {
        let mut u = Uniforms::new();
        u.set("Panorama", panorama.clone())
            .set("Rotation", rotation)
            .set("Scale", scale);
        draw_cube_face(r, &pipeline, u, &cube, face, 0)?;
    }
    cube.generate_mipmaps();
    Ok(cube)
}

/// Fills `face` of `cube` at mip `level` with a full-screen `pipeline` whose fragment
/// shader finds its direction from `FaceForward`, `FaceUp` and `FaceSize` (set here, the
/// basis captures use: `CubeFace::direction` and `up`), with the other uniforms `u`.
pub fn draw_cube_face(
    r: &mut Renderer,
    pipeline: &Rc<Pipeline>,
    mut u: Uniforms,
    cube: &Rc<CubeMap>,
    face: CubeFace,
    level: u32,
) -> Result<()> {
    let target = RenderTarget::cube_face_level(r.gl(), cube, face, level)?;
    u.set("FaceForward", face.direction())
        .set("FaceUp", face.up())
        .set("FaceSize", (cube.size() >> level).max(1) as f32);
    r.begin_pass(&target, ClearAction::LOAD);
    r.apply_pipeline(pipeline);
    r.apply_uniforms(&u);
    r.draw(Draw::fullscreen())?;
    r.end_pass();
    Ok(())
}

/// The direction a panorama texel (column `x` of `width`, row `y` of `height`, at its
/// centre) looks along, before rotation: the CPU twin of the shader's mapping.
pub fn panorama_direction(x: f32, y: f32, width: u32, height: u32) -> Vec3 {
    let u = (x + 0.5) / width as f32;
    let v = (y + 0.5) / height as f32;
    let phi = (u - 0.5) * std::f32::consts::TAU; // atan(dir.x, -dir.z)
    let theta = v * std::f32::consts::PI; // acos(dir.y)
    Vec3::new(
        theta.sin() * phi.sin(),
        theta.cos(),
        -theta.sin() * phi.cos(),
    )
}
