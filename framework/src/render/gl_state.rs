//! Render state onto GL: the depth, blend and cull calls a [`RenderState`] stands for,
//! issued only where it differs from the state set before.

use crate::resources::{Blend, Cull, DepthFunc, RenderState, Stencil};
use glow::HasContext;

/// Sets GL state to `s`, changing only what differs from `old` (the state set last, if
/// known). Returns `s`, the state now set.
pub(super) fn apply(gl: &glow::Context, old: Option<RenderState>, s: RenderState) -> RenderState {
    let changed = |f: fn(&RenderState) -> bool| old.is_none_or(|o| f(&o) != f(&s));
    unsafe {
        if changed(|s| s.depth_test) {
            toggle(gl, glow::DEPTH_TEST, s.depth_test);
        }
        if changed(|s| s.depth_write) {
            gl.depth_mask(s.depth_write);
        }
        if old.is_none_or(|o| o.depth_func != s.depth_func) {
            gl.depth_func(match s.depth_func {
                DepthFunc::Nearer => glow::GREATER,
                DepthFunc::NearerOrEqual => glow::GEQUAL,
                DepthFunc::Farther => glow::LESS,
                DepthFunc::Always => glow::ALWAYS,
            });
        }
        if old.is_none_or(|o| o.blend != s.blend) {
            set_blend(gl, s.blend);
        }
        if old.is_none_or(|o| o.stencil != s.stencil) {
            set_stencil(gl, s.stencil);
        }
        if old.is_none_or(|o| o.cull != s.cull) {
            match s.cull {
                Cull::None => gl.disable(glow::CULL_FACE),
                Cull::Back => {
                    gl.enable(glow::CULL_FACE);
                    gl.cull_face(glow::BACK);
                }
                Cull::Front => {
                    gl.enable(glow::CULL_FACE);
                    gl.cull_face(glow::FRONT);
                }
            }
        }
    }
    s
}

unsafe fn set_stencil(gl: &glow::Context, stencil: Stencil) {
    match stencil {
        Stencil::Off => gl.disable(glow::STENCIL_TEST),
        Stencil::Mark(value) => {
            gl.enable(glow::STENCIL_TEST);
            gl.stencil_func(glow::ALWAYS, value as i32, 0xff);
            // Written where the fragment passes the depth test: the nearest surface's.
            gl.stencil_op(glow::KEEP, glow::KEEP, glow::REPLACE);
            gl.stencil_mask(0xff);
        }
        Stencil::Only(value) => {
            gl.enable(glow::STENCIL_TEST);
            gl.stencil_func(glow::EQUAL, value as i32, 0xff);
            gl.stencil_op(glow::KEEP, glow::KEEP, glow::KEEP);
            gl.stencil_mask(0);
        }
    }
}

unsafe fn set_blend(gl: &glow::Context, blend: Blend) {
    match blend {
        Blend::None => {
            gl.disable(glow::BLEND);
            // Mesa validates dual-source factors against the draw buffers even with
            // blending off: a G-buffer pass after a `Transmit` draw would fail.
            gl.blend_func(glow::ONE, glow::ZERO);
        }
        Blend::Alpha => {
            gl.enable(glow::BLEND);
            // The destination's alpha becomes what still shows through of what was
            // there (an opaque composite starts it at 1): a reflection probe's sampler
            // scales its correction of the lamps' light behind bubbles by it.
            gl.blend_func_separate(
                glow::SRC_ALPHA,
                glow::ONE_MINUS_SRC_ALPHA,
                glow::ZERO,
                glow::ONE_MINUS_SRC_ALPHA,
            );
        }
        Blend::Additive => {
            gl.enable(glow::BLEND);
            gl.blend_func(glow::ONE, glow::ONE);
        }
        Blend::Premultiplied => {
            gl.enable(glow::BLEND);
            gl.blend_func_separate(glow::ONE, glow::ONE_MINUS_SRC_ALPHA, glow::ZERO, glow::ONE);
        }
        Blend::Transmit => {
            gl.enable(glow::BLEND);
            // Alpha as for `Alpha`: the second output's alpha is its mean transmittance.
            gl.blend_func_separate(glow::ONE, glow::SRC1_COLOR, glow::ZERO, glow::SRC1_ALPHA);
        }
    }
}

unsafe fn toggle(gl: &glow::Context, cap: u32, on: bool) {
    if on {
        gl.enable(cap)
    } else {
        gl.disable(cap)
    }
}
