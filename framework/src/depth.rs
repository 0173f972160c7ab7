//! The depth convention: **reversed-Z** into a 32-bit float depth buffer.
//!
//! A float has the same relative precision at every magnitude, while a perspective
//! projection crowds depth values toward one end. The standard mapping (near → 0,
//! far → 1) puts the crowded end where floats are coarsest, so a near plane of 1e-6
//! cannot tell the floor from the sky. Reversed (near → 1, far → 0) puts it at 0, where
//! floats are finest: the two effects cancel and depth resolves about 1e-7 relative
//! distance everywhere (the technique the big engines use).
//!
//! It needs clip-space depth 0..1 instead of OpenGL's −1..1: `glClipControl(
//! GL_LOWER_LEFT, GL_ZERO_TO_ONE)`, core in GL 4.5 (`GL_ARB_clip_control` before), set
//! once when the context starts. Without it the same matrices still work — depth lands
//! in window range 0.5..1 and loses the precision gain, and beyond-far geometry is not
//! clipped — and the shaders are told by `CLIP_ZERO_TO_ONE` (`shaders/framework/common/depth.glsl`).
//!
//! So, everywhere: depth is cleared to [`CLEAR_DEPTH`] (0, the far plane), a fragment
//! is in front when its depth is *greater* ([`crate::resources::DepthFunc::Nearer`] maps to
//! `GL_GREATER`), and the projections below map near to 1 and far to 0.

use glam::Mat4;

/// The depth buffer's clear value: the far plane.
pub const CLEAR_DEPTH: f32 = 0.0;

/// The nearest near plane a camera may have. Reversed float depth resolves it against
/// far planes up to 1e6 (tested); below it the f32 projection loses the eye's own
/// precision, so scene files refuse smaller values.
pub const MIN_NEAR: f32 = 1e-6;

/// A right-handed perspective projection with reversed depth (near → 1, far → 0).
pub fn perspective(fov_y: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    // glam's 0..1 projection maps its first plane to 0: give it far first.
    Mat4::perspective_rh(fov_y, aspect, far, near)
}

/// A right-handed orthographic projection with reversed depth.
pub fn orthographic(width: f32, height: f32, near: f32, far: f32) -> Mat4 {
    Mat4::orthographic_rh(
        -width / 2.0,
        width / 2.0,
        -height / 2.0,
        height / 2.0,
        far,
        near,
    )
}

/// Whether `gl` can set clip depth 0..1 (`glClipControl`).
pub fn has_clip_control(gl: &glow::Context) -> bool {
    use glow::HasContext;
    let v = gl.version();
    (v.major, v.minor) >= (4, 5) || gl.supported_extensions().contains("GL_ARB_clip_control")
}

/// The `#define` the shader loader adds so that shaders turn window depth into NDC the
/// way this context maps it.
pub fn shader_define(gl: &glow::Context) -> &'static str {
    if has_clip_control(gl) {
        "#define CLIP_ZERO_TO_ONE 1\n"
    } else {
        "#define CLIP_ZERO_TO_ONE 0\n"
    }
}

/// `GL_LOWER_LEFT` and `GL_ZERO_TO_ONE`.
const LOWER_LEFT: u32 = 0x8CA1;
const ZERO_TO_ONE: u32 = 0x935F;

/// Sets clip depth 0..1 through `glClipControl`, loaded with `load` (glow's context
/// trait lacks this one entry point, so it is fetched by name like any GL function).
/// Returns whether it was set.
pub(crate) fn enable_clip_control(
    gl: &glow::Context,
    load: &mut dyn FnMut(&std::ffi::CStr) -> *const std::ffi::c_void,
) -> bool {
    if !has_clip_control(gl) {
        return false;
    }
    let pointer = load(c"glClipControl");
    if pointer.is_null() {
        return false;
    }
    // SAFETY: the driver gave this address for glClipControl, whose signature is
    // `void (GLenum origin, GLenum depth)`; the context is current on this thread.
    unsafe {
        let clip_control: extern "system" fn(u32, u32) = std::mem::transmute(pointer);
        clip_control(LOWER_LEFT, ZERO_TO_ONE);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    fn depth(p: Mat4, z: f32) -> f32 {
        let c = p * Vec4::new(0.0, 0.0, z, 1.0);
        c.z / c.w
    }

    #[test]
    fn near_maps_to_one_and_far_to_zero_even_at_extreme_ratios() {
        for (near, far) in [(0.05, 100.0), (1e-6, 1e6)] {
            let p = perspective(1.0, 1.5, near, far);
            assert!((depth(p, -near) - 1.0).abs() < 1e-5, "near {near}");
            assert!(depth(p, -far).abs() < 1e-6, "far {far}");
            // Distinct f32 depths for surfaces 0.1 % apart anywhere in the range.
            for z in [1e-5_f32, 1e-2, 1.0, 1e3, 5e5] {
                if z > near && z * 1.001 < far {
                    assert!(depth(p, -z) > depth(p, -z * 1.001), "z {z}");
                }
            }
        }
        let o = orthographic(2.0, 2.0, 1.0, 10.0);
        assert!((depth(o, -1.0) - 1.0).abs() < 1e-6 && depth(o, -10.0).abs() < 1e-6);
    }
}
