//! Image-based lighting of metallic-roughness surfaces (the models' glTF materials):
//! what the deferred composite needs to light them by their world, made once from the
//! environment cube map (or from the procedural sky drawn into one).
//!
//! - **The prefiltered specular map**: a mipmapped cube of the environment's size whose
//!   level k holds the environment seen through the GGX lobe of roughness
//!   `k / (levels − 1)` over the first [`SPECULAR_LEVELS`] levels
//!   (`shaders/framework/prefilter_specular.fs`); level 0 is the environment itself,
//!   so a mirror reflects it texel for texel.
//! - **The split-sum table** ([`brdf_table`]): the lobe's reflectance by view angle and
//!   roughness, integrated on the CPU, a 32×32 texture.
//! - **Diffuse light**: nine spherical-harmonic coefficients projected from a small
//!   level of the environment read back once ([`spherical_harmonics`]).
//!
//! The composite evaluates them in `shaders/framework/common/image_lighting.glsl`.

pub mod brdf_table;
pub mod spherical_harmonics;
mod surface_program;

pub use surface_program::metallic_roughness_program;

use super::environment::draw_cube_face;
use super::{Renderer, Sky};
use crate::resources::{
    CubeFace, CubeMap, Filter, Pipeline, RenderState, RenderTarget, ShaderProgram, Texture,
    TextureFormat, Uniforms, Wrap,
};
use crate::{Result, SourceDir};
use brdf_table::{brdf_table, BRDF_TABLE_SIZE};
use glam::Vec3;
use spherical_harmonics::{face_texel, irradiance_from, ShIrradiance};
use std::rc::Rc;

/// The levels of the specular map the roughness spans (0 to 1), at most: for a 256²
/// environment, 256² (a mirror) down to 8² (roughness 1, about the lobe's width).
pub const SPECULAR_LEVELS: u32 = 6;
/// The largest face size the diffuse coefficients are projected from.
const SH_FACE_SIZE: u32 = 32;
/// The procedural sky's cube, when there is no panorama.
const SKY_FACE_SIZE: u32 = 128;

/// The lighting a scene's environment gives metallic-roughness surfaces.
pub struct ImageLighting {
    /// The prefiltered specular map.
    pub specular: Rc<CubeMap>,
    /// The last level the roughness reaches (roughness 1).
    pub specular_last_level: u32,
    /// The split-sum table, `(A, B)` in red and green.
    pub brdf: Rc<Texture>,
    /// The diffuse light, by normal.
    pub irradiance: ShIrradiance,
}

impl ImageLighting {
    /// From a mipmapped environment cube map (an RGBA16F one, as
    /// [`super::environment::environment_cube`] makes).
    pub fn from_environment(
        r: &mut Renderer,
        shader_dir: &SourceDir,
        environment: &Rc<CubeMap>,
    ) -> Result<Self> {
        let gl = r.gl().clone();
        let size = environment.size();
        let specular = Rc::new(CubeMap::empty_mipmapped(&gl, size, TextureFormat::Rgba16F)?);
        let last = (SPECULAR_LEVELS - 1).min(specular.levels() - 1);
        let program = Rc::new(ShaderProgram::load_fullscreen(
            &gl,
            shader_dir,
            "framework/prefilter_specular",
            "",
        )?);
        let pipeline = Pipeline::new(program, RenderState::fullscreen(), "prefilter specular");
        for level in 0..specular.levels() {
            // The levels past roughness 1 (never read) hold roughness 1 too.
            let roughness = (level as f32 / last.max(1) as f32).min(1.0);
            for face in CubeFace::ALL {
                let mut u = Uniforms::new();
                u.set("Environment", environment.clone())
                    .set("SourceSize", size as f32)
                    .set("Roughness", if level == 0 { 0.0 } else { roughness });
                draw_cube_face(r, &pipeline, u, &specular, face, level)?;
            }
        }
        Ok(ImageLighting {
            specular,
            specular_last_level: last,
            brdf: Rc::new(brdf_texture(&gl)?),
            irradiance: irradiance_of(&gl, environment)?,
        })
    }

    /// From the procedural sky, drawn into a cube map first.
    pub fn from_sky(r: &mut Renderer, shader_dir: &SourceDir, sky: &Sky) -> Result<Self> {
        let gl = r.gl().clone();
        let cube = Rc::new(CubeMap::empty_mipmapped(
            &gl,
            SKY_FACE_SIZE,
            TextureFormat::Rgba16F,
        )?);
        let program = Rc::new(ShaderProgram::load_fullscreen(
            &gl,
            shader_dir,
            "framework/sky_to_cube",
            "",
        )?);
        let pipeline = Pipeline::new(program, RenderState::fullscreen(), "sky to cube");
        for face in CubeFace::ALL {
            let mut u = Uniforms::new();
            u.set("SkyZenith", sky.zenith)
                .set("SkyHorizon", sky.horizon)
                .set("SkyGround", sky.ground)
                .set("SunDirection", sky.sun_direction.normalize())
                .set("SunColor", sky.sun_color);
            draw_cube_face(r, &pipeline, u, &cube, face, 0)?;
        }
        cube.generate_mipmaps();
        Self::from_environment(r, shader_dir, &cube)
    }

    /// Sets the uniforms of `shaders/framework/common/image_lighting.glsl` on `u`.
    pub fn set_uniforms(&self, u: &mut Uniforms) {
        u.set("SpecularMap", self.specular.clone())
            .set("SpecularLevels", self.specular_last_level as f32)
            .set("BrdfTable", self.brdf.clone())
            .set("BrdfTableSize", BRDF_TABLE_SIZE as f32)
            .set("IrradianceSh", self.irradiance.to_vec());
    }
}

/// The split-sum table as an RGBA32F texture (A, B, 0, 1), bilinear, clamped.
fn brdf_texture(gl: &crate::Gl) -> Result<Texture> {
    let bytes: Vec<u8> = brdf_table()
        .iter()
        .flat_map(|[a, b]| [*a, *b, 0.0, 1.0])
        .flat_map(f32::to_ne_bytes)
        .collect();
    let n = BRDF_TABLE_SIZE as u32;
    let t = Texture::with_data(gl, n, n, TextureFormat::Rgba32F, Some(&bytes))?;
    t.set_filter(Filter::Linear);
    t.set_wrap(Wrap::Clamp);
    Ok(t)
}

/// The diffuse coefficients of `environment`, from its first level of at most
/// [`SH_FACE_SIZE`]² (its mips average the levels above, so a sun keeps its power).
fn irradiance_of(gl: &crate::Gl, environment: &Rc<CubeMap>) -> Result<ShIrradiance> {
    let mut level = 0;
    while (environment.size() >> level) > SH_FACE_SIZE && level + 1 < environment.levels() {
        level += 1;
    }
    let size = (environment.size() >> level).max(1);
    let mut samples = Vec::with_capacity((size * size * 6) as usize);
    for face in CubeFace::ALL {
        let texels =
            RenderTarget::cube_face_level(gl, environment, face, level)?.read_rgba_f32(0)?;
        for y in 0..size {
            for x in 0..size {
                let (dir, solid_angle) = face_texel(face.direction(), face.up(), x, y, size);
                let i = ((y * size + x) * 4) as usize;
                let c = Vec3::new(texels[i], texels[i + 1], texels[i + 2]);
                samples.push((dir, solid_angle, c));
            }
        }
    }
    Ok(irradiance_from(samples))
}
