//! The G-buffer program of metallic-roughness surfaces: `shaders/framework/gbuffer.fs`
//! built with `PBR_MATERIAL`, its texture units filled with stand-ins that change
//! nothing (white for what multiplies, a flat normal), so a geometry sets only the
//! factors and textures it has.

use crate::resources::{ShaderProgram, Texture};
use crate::{Gl, Result, SourceDir};
use std::rc::Rc;

/// The program, with every map a neutral 1×1 texture until a geometry's uniforms set
/// its own. Its uniforms: `Albedo` (the base colour factor), `Metallic`, `Roughness`,
/// `OcclusionStrength`, `EmissiveColor`; the maps `BaseColorMap` (with
/// `UseBaseColorMap`), `MetallicRoughnessMap`, `OcclusionMap`, `EmissiveMap`,
/// `NormalMap` (with `UseNormalMap`, `NormalScale`); `TexcoordsFromTop` for glTF's
/// texture orientation.
pub fn metallic_roughness_program(gl: &Gl, shader_dir: &SourceDir) -> Result<ShaderProgram> {
    let program = ShaderProgram::load(
        gl,
        shader_dir,
        "framework/gbuffer",
        "#define PBR_MATERIAL\n",
    )?;
    let white = image::RgbaImage::from_pixel(1, 1, image::Rgba([255; 4]));
    let white_srgb = Rc::new(Texture::from_image(gl, &white, true)?);
    let white_linear = Rc::new(Texture::from_image(gl, &white, false)?);
    let flat = image::RgbaImage::from_pixel(1, 1, image::Rgba([128, 128, 255, 255]));
    program.set_uniform("BaseColorMap", white_srgb.clone());
    program.set_uniform("EmissiveMap", white_srgb);
    program.set_uniform("MetallicRoughnessMap", white_linear.clone());
    program.set_uniform("OcclusionMap", white_linear);
    program.set_uniform("NormalMap", Rc::new(Texture::from_image(gl, &flat, false)?));
    program.set_uniform("UseBaseColorMap", 0);
    program.set_uniform("UseNormalMap", 0);
    program.set_uniform("NormalScale", 1.0f32);
    program.set_uniform("TexcoordsFromTop", 0);
    program.set_uniform("Albedo", glam::Vec3::ONE);
    program.set_uniform("Albedo2", glam::Vec3::ONE);
    program.set_uniform("Metallic", 0.0f32);
    program.set_uniform("Roughness", 1.0f32);
    program.set_uniform("OcclusionStrength", 0.0f32);
    program.set_uniform("EmissiveColor", glam::Vec3::ZERO);
    program.set_uniform("Pattern", 0);
    program.set_uniform("PatternScale", 1.0f32);
    Ok(program)
}
