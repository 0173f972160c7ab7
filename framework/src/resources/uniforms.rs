//! Typed uniform values, and the ordered set of them that programs and geometry carry.

use super::{CubeMap, Texture, TextureArray};
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use std::rc::Rc;

/// One uniform value. Textures are bound to texture units at draw time, in the order
/// they are applied.
#[derive(Clone)]
pub enum UniformValue {
    /// `int` or `bool`.
    Int(i32),
    /// `float`.
    Float(f32),
    /// `vec2`.
    Vec2(Vec2),
    /// `vec3`.
    Vec3(Vec3),
    /// `vec4`.
    Vec4(Vec4),
    /// `mat3`.
    Mat3(Mat3),
    /// `mat4`.
    Mat4(Mat4),
    /// `float[N]`.
    FloatArray(Vec<f32>),
    /// `vec3[N]`.
    Vec3Array(Vec<Vec3>),
    /// `vec4[N]`.
    Vec4Array(Vec<Vec4>),
    /// `sampler2D` (or a shadow sampler).
    Texture2D(Rc<Texture>),
    /// `samplerCube`.
    CubeMap(Rc<CubeMap>),
    /// `sampler2DArray` (or its shadow sampler).
    TextureArray(Rc<TextureArray>),
}

impl UniformValue {
    /// Whether a GL uniform of type `gl_type` accepts this value.
    pub fn matches(&self, gl_type: u32) -> bool {
        use glow::*;
        match self {
            UniformValue::Int(_) => matches!(gl_type, INT | BOOL),
            UniformValue::Float(_) | UniformValue::FloatArray(_) => gl_type == FLOAT,
            UniformValue::Vec2(_) => gl_type == FLOAT_VEC2,
            UniformValue::Vec3(_) | UniformValue::Vec3Array(_) => gl_type == FLOAT_VEC3,
            UniformValue::Vec4(_) | UniformValue::Vec4Array(_) => gl_type == FLOAT_VEC4,
            UniformValue::Mat3(_) => gl_type == FLOAT_MAT3,
            UniformValue::Mat4(_) => gl_type == FLOAT_MAT4,
            UniformValue::Texture2D(_) => matches!(gl_type, SAMPLER_2D | SAMPLER_2D_SHADOW),
            UniformValue::CubeMap(_) => gl_type == SAMPLER_CUBE,
            UniformValue::TextureArray(_) => {
                matches!(gl_type, SAMPLER_2D_ARRAY | SAMPLER_2D_ARRAY_SHADOW)
            }
        }
    }
}

macro_rules! from_value {
    ($t:ty, $v:ident) => {
        impl From<$t> for UniformValue {
            fn from(x: $t) -> Self {
                UniformValue::$v(x)
            }
        }
    };
}
from_value!(i32, Int);
from_value!(f32, Float);
from_value!(Vec2, Vec2);
from_value!(Vec3, Vec3);
from_value!(Vec4, Vec4);
from_value!(Mat3, Mat3);
from_value!(Mat4, Mat4);
from_value!(Rc<Texture>, Texture2D);
from_value!(Rc<CubeMap>, CubeMap);
from_value!(Rc<TextureArray>, TextureArray);
from_value!(Vec<f32>, FloatArray);
from_value!(Vec<Vec3>, Vec3Array);
from_value!(Vec<Vec4>, Vec4Array);

impl From<bool> for UniformValue {
    fn from(b: bool) -> Self {
        UniformValue::Int(b as i32)
    }
}

/// An ordered set of named uniform values; setting a name again replaces its value.
#[derive(Clone, Default)]
pub struct Uniforms {
    values: Vec<(String, UniformValue)>,
}

impl Uniforms {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Sets `name` to `value`, replacing an earlier value.
    pub fn set(&mut self, name: &str, value: impl Into<UniformValue>) -> &mut Self {
        let value = value.into();
        match self.values.iter_mut().find(|(n, _)| n == name) {
            Some(slot) => slot.1 = value,
            None => self.values.push((name.to_string(), value)),
        }
        self
    }

    /// The value of `name`, if set.
    pub fn get(&self, name: &str) -> Option<&UniformValue> {
        self.values.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }

    /// Removes `name`.
    pub fn remove(&mut self, name: &str) {
        self.values.retain(|(n, _)| n != name);
    }

    /// Iterates in insertion order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &UniformValue)> {
        self.values.iter().map(|(n, v)| (n.as_str(), v))
    }
}
