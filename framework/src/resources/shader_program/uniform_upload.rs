//! Uniform values into a linked program: its active uniforms read once at link time,
//! each draw's values uploaded by cached location with a type check (a wrong type or an
//! unknown name warns once), textures bound to units in order, and the samplers a draw
//! gives no texture parked where they cannot clash with another target.

use super::ShaderProgram;
use crate::resources::{UniformValue, Uniforms};
use glow::HasContext;
use std::collections::HashMap;

#[derive(Clone, Copy, Debug)]
pub(super) struct UniformInfo {
    pub(super) location: glow::NativeUniformLocation,
    pub(super) gl_type: u32,
    /// Array length (1 for a plain uniform).
    pub(super) size: i32,
    /// Its index in [`ShaderProgram::samplers`], for a sampler.
    pub(super) sampler: Option<usize>,
}

/// The texture units of one draw: the next free one, and which of the program's samplers
/// were given a texture.
///
/// A sampler keeps the unit it was last set to in the program object, across draws. A
/// draw that gives it no texture (a branch that does not sample it this time) would
/// leave it pointing at a unit that now holds a texture of another target, which makes
/// the draw fail (`GL_INVALID_OPERATION`: two sampler types on one unit). So every
/// sampler a draw leaves without a texture is parked on a unit of its own target that
/// nothing binds ([`PARKING_UNIT_BASE`]): it samples an incomplete texture (black), and
/// the draw goes through.
#[derive(Default)]
pub(crate) struct TextureUnits {
    next: u32,
    given: u64,
}

/// The first of the units unassigned samplers are parked on, one per texture target; the
/// four end below GL 3.3's guaranteed 48 combined units, and no draw binds that many.
const PARKING_UNIT_BASE: u32 = 44;

impl ShaderProgram {
    /// Uploads the program's defaults, then `overrides`; textures take units from `units`.
    pub(crate) fn upload(&self, overrides: Option<&Uniforms>, unit: &mut TextureUnits) {
        let defaults = self.defaults.borrow();
        for (name, value) in defaults.iter() {
            let lacked = self.inherits_defaults && !self.uniforms.contains_key(name);
            if lacked || overrides.is_some_and(|o| o.get(name).is_some()) {
                continue;
            }
            self.upload_one(name, value, unit);
        }
        if let Some(o) = overrides {
            self.upload_only(o, unit);
        }
    }

    /// Uploads exactly `values` (no program defaults).
    pub(crate) fn upload_only(&self, values: &Uniforms, unit: &mut TextureUnits) {
        for (name, value) in values.iter() {
            if self.inherits_defaults && !self.uniforms.contains_key(name) {
                continue;
            }
            self.upload_one(name, value, unit);
        }
    }

    /// Parks every sampler that the uploads into `units` gave no texture (why:
    /// [`TextureUnits`]). Call after the last upload of a draw.
    pub(crate) fn park_samplers_without_texture(&self, units: &TextureUnits) {
        for (i, (location, unit)) in self.samplers.iter().enumerate() {
            if units.given & (1 << i) == 0 {
                unsafe { self.gl.uniform_1_i32(Some(location), *unit as i32) }
            }
        }
    }

    fn warn_once(&self, name: &str, why: &str) {
        if self.warned.borrow_mut().insert(name.to_string()) {
            log::warn!("program {}: uniform '{name}' {why}", self.name);
        }
    }

    fn upload_one(&self, name: &str, value: &UniformValue, units: &mut TextureUnits) {
        let Some(info) = self.uniforms.get(name) else {
            self.warn_once(
                name,
                "is not an active uniform (misspelt, or optimised away)",
            );
            return;
        };
        if !value.matches(info.gl_type) {
            self.warn_once(
                name,
                &format!("has GL type 0x{:04X}; value ignored", info.gl_type),
            );
            return;
        }
        let gl = &self.gl;
        let loc = Some(&info.location);
        unsafe {
            match value {
                UniformValue::Int(v) => gl.uniform_1_i32(loc, *v),
                UniformValue::Float(v) => gl.uniform_1_f32(loc, *v),
                UniformValue::Vec2(v) => gl.uniform_2_f32_slice(loc, &v.to_array()),
                UniformValue::Vec3(v) => gl.uniform_3_f32_slice(loc, &v.to_array()),
                UniformValue::Vec4(v) => gl.uniform_4_f32_slice(loc, &v.to_array()),
                UniformValue::Mat3(m) => {
                    gl.uniform_matrix_3_f32_slice(loc, false, &m.to_cols_array())
                }
                UniformValue::Mat4(m) => {
                    gl.uniform_matrix_4_f32_slice(loc, false, &m.to_cols_array())
                }
                UniformValue::FloatArray(v) => gl.uniform_1_f32_slice(loc, v),
                UniformValue::Vec3Array(v) => {
                    let flat: Vec<f32> = v.iter().flat_map(|x| x.to_array()).collect();
                    gl.uniform_3_f32_slice(loc, &flat)
                }
                UniformValue::Vec4Array(v) => {
                    let flat: Vec<f32> = v.iter().flat_map(|x| x.to_array()).collect();
                    gl.uniform_4_f32_slice(loc, &flat)
                }
                UniformValue::Texture2D(t) => self.bind(info, glow::TEXTURE_2D, t.raw(), units),
                UniformValue::CubeMap(c) => self.bind(info, glow::TEXTURE_CUBE_MAP, c.raw(), units),
                UniformValue::TextureArray(t) => {
                    self.bind(info, glow::TEXTURE_2D_ARRAY, t.raw(), units)
                }
            }
        }
    }

    /// Binds `texture` to the next free unit and points the sampler `info` at it.
    unsafe fn bind(
        &self,
        info: &UniformInfo,
        target: u32,
        texture: glow::Texture,
        units: &mut TextureUnits,
    ) {
        debug_assert!(
            units.next < PARKING_UNIT_BASE,
            "too many textures in one draw"
        );
        let gl = &self.gl;
        gl.active_texture(glow::TEXTURE0 + units.next);
        gl.bind_texture(target, Some(texture));
        gl.uniform_1_i32(Some(&info.location), units.next as i32);
        units.next += 1;
        if let Some(i) = info.sampler {
            units.given |= 1 << i;
        }
    }
}

/// The unit a sampler of GL type `gl_type` is parked on: one per texture target.
fn parking_unit(gl_type: u32) -> u32 {
    use glow::*;
    PARKING_UNIT_BASE
        + match gl_type {
            SAMPLER_CUBE | SAMPLER_CUBE_SHADOW | INT_SAMPLER_CUBE | UNSIGNED_INT_SAMPLER_CUBE => 1,
            SAMPLER_2D_ARRAY
            | SAMPLER_2D_ARRAY_SHADOW
            | INT_SAMPLER_2D_ARRAY
            | UNSIGNED_INT_SAMPLER_2D_ARRAY => 2,
            SAMPLER_3D | INT_SAMPLER_3D | UNSIGNED_INT_SAMPLER_3D => 3,
            _ => 0,
        }
}

fn is_sampler(gl_type: u32) -> bool {
    use glow::*;
    matches!(
        gl_type,
        SAMPLER_1D
            | SAMPLER_2D
            | SAMPLER_3D
            | SAMPLER_CUBE
            | SAMPLER_2D_SHADOW
            | SAMPLER_CUBE_SHADOW
            | SAMPLER_2D_ARRAY
            | SAMPLER_2D_ARRAY_SHADOW
            | SAMPLER_2D_RECT
            | SAMPLER_BUFFER
            | SAMPLER_2D_MULTISAMPLE
            | INT_SAMPLER_2D
            | INT_SAMPLER_3D
            | INT_SAMPLER_CUBE
            | INT_SAMPLER_2D_ARRAY
            | UNSIGNED_INT_SAMPLER_2D
            | UNSIGNED_INT_SAMPLER_3D
            | UNSIGNED_INT_SAMPLER_CUBE
            | UNSIGNED_INT_SAMPLER_2D_ARRAY
    )
}

/// Every active uniform by name (arrays also under `name[i]` for each element), and
/// every sampler with its parking unit ([`TextureUnits`]).
pub(super) unsafe fn active_uniforms(
    gl: &glow::Context,
    program: glow::Program,
) -> (
    HashMap<String, UniformInfo>,
    Vec<(glow::NativeUniformLocation, u32)>,
) {
    let mut map = HashMap::new();
    let mut samplers = Vec::new();
    for index in 0..gl.get_active_uniforms(program) {
        let Some(active) = gl.get_active_uniform(program, index) else {
            continue;
        };
        let base = active.name.trim_end_matches("[0]").to_string();
        let mut sampler = None;
        if is_sampler(active.utype) && samplers.len() < 64 {
            if let Some(location) = gl.get_uniform_location(program, &base) {
                sampler = Some(samplers.len());
                samplers.push((location, parking_unit(active.utype)));
            }
        }
        let mut names = vec![base.clone()];
        if active.size > 1 {
            names.extend((0..active.size).map(|i| format!("{base}[{i}]")));
        }
        for name in names {
            if let Some(location) = gl.get_uniform_location(program, &name) {
                map.insert(
                    name,
                    UniformInfo {
                        location,
                        gl_type: active.utype,
                        size: active.size,
                        sampler,
                    },
                );
            }
        }
    }
    (map, samplers)
}
