//! The GLSL simplex noise against its CPU reference (`bubbles::physics::noise`), both variants, on
//! both backends: 10 240 points from |v|∞ ≈ 0.01 to 1000, each within
//! 2e-6 + 1e-6·|v|∞, and none further than 1e-3; its gradient (`snoise_gradient`, which the
//! wobble's normal uses) within 1e-5 + 1e-5·|v|∞ of the CPU's, ten times the value's
//! bound: the gradient carries the corner offsets' rounding times the falloff's slope.

use bubbles::physics::noise::{snoise, snoise_gradient, NoiseVariant};
use framework::render::{ClearAction, Draw};
use framework::{
    Pipeline, RenderState, RenderTarget, Renderer, ShaderProgram, Texture, TextureFormat, Uniforms,
};
use integration_tests::{context, repo_root, BACKENDS};
use std::rc::Rc;

const W: u32 = 128;
const H: u32 = 80;

/// Deterministic points spread log-uniformly in magnitude, in all directions.
fn points() -> Vec<[f32; 3]> {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    (0..W * H)
        .map(|_| {
            let scale = 10f32.powf(-2.0 + 5.0 * next()); // 0.01 .. 1000
            [0, 1, 2].map(|_| (next() * 2.0 - 1.0) * scale)
        })
        .collect()
}

#[test]
fn glsl_noise_matches_the_cpu_reference() {
    let pts = points();
    let bytes: Vec<u8> = pts
        .iter()
        .flat_map(|p| [p[0], p[1], p[2], 0.0])
        .flat_map(f32::to_ne_bytes)
        .collect();
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let input =
            Rc::new(Texture::with_data(gl, W, H, TextureFormat::Rgba32F, Some(&bytes)).unwrap());
        input.set_filter(framework::resources::Filter::Nearest);
        let out = RenderTarget::with_textures(gl, "noise", W, H, &[TextureFormat::Rgba32F], None)
            .unwrap();
        let mut r = Renderer::new(&ctx).unwrap();
        for variant in [NoiseVariant::WebglNoise, NoiseVariant::McEwan2011] {
            let dir = repo_root().join("tests/shaders");
            let program = ShaderProgram::from_files(
                gl,
                "noise_probe",
                &repo_root()
                    .join("shaders")
                    .join(framework::resources::FULLSCREEN_VS),
                &dir.join("noise_probe.fs"),
                &format!("#define SNOISE_VARIANT {}\n", variant.define()),
            )
            .unwrap();
            let pipeline = Pipeline::new(Rc::new(program), RenderState::fullscreen(), "");
            let mut u = Uniforms::new();
            u.set("Points", input.clone());
            r.begin_pass(&out, ClearAction::LOAD);
            r.apply_pipeline(&pipeline);
            r.apply_uniforms(&u);
            r.draw(Draw::fullscreen()).unwrap();
            r.end_pass();
            let gpu = out.read_rgba_f32(0).unwrap();
            let (mut worst, mut worst_ratio, mut outside) = (0.0f32, 0.0f32, 0);
            let (mut gradient_outside, mut gradient_ratio) = (0, 0.0f32);
            for (i, p) in pts.iter().enumerate() {
                let cpu = snoise(*p, variant);
                let diff = (gpu[4 * i] - cpu).abs();
                let mag = p.iter().fold(0.0f32, |m, c| m.max(c.abs()));
                let (_, cpu_gradient) = snoise_gradient(*p, variant);
                let gradient_tolerance = 1e-5 + 1e-5 * mag;
                for k in 0..3 {
                    let d = (gpu[4 * i + 1 + k] - cpu_gradient[k]).abs();
                    if d.is_nan() || d > gradient_tolerance {
                        gradient_outside += 1;
                    }
                    gradient_ratio = gradient_ratio.max(d / gradient_tolerance);
                }
                let tolerance = 2e-6 + 1e-6 * mag;
                // A NaN difference fails every `>` and vanishes in `max`: count it (and
                // any infinity) as outside, and make it the worst.
                if !diff.is_finite() || diff > tolerance {
                    outside += 1;
                }
                if !diff.is_finite() {
                    worst = f32::INFINITY;
                    worst_ratio = f32::INFINITY;
                    continue;
                }
                worst = worst.max(diff);
                worst_ratio = worst_ratio.max(diff / tolerance);
            }
            eprintln!("{backend:?} {variant}: max |gpu - cpu| = {worst:.2e}, worst / tolerance = {worst_ratio:.2}, {outside} of {} outside; gradient: worst / tolerance = {gradient_ratio:.2}", pts.len());
            assert!(
                worst.is_finite() && worst <= 1e-3,
                "{backend:?} {variant}: a point differs by {worst}"
            );
            assert_eq!(
                outside, 0,
                "{backend:?} {variant}: {outside} points outside 2e-6 + 1e-6·|v|"
            );
            assert_eq!(
                gradient_outside, 0,
                "{backend:?} {variant}: {gradient_outside} gradient components outside 1e-5 + 1e-5·|v|"
            );
        }
        assert_eq!(ctx.gl_error_count(), 0);
    }
}
