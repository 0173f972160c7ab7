//! The physical mode's GLSL against its CPU twins, on both backends: the reflectance
//! table lookup (`film_table.glsl` against `FilmTable::sample`), the draining film's
//! thickness (`film_thickness.glsl` against `film::thickness_nm`), and the shading of a
//! film over a background through dual-source blending (R ⊙ environment + (1 − R) ⊙
//! background, per channel).

use bubbles::physics::film_table::{FilmTable, COS_TEXELS, THICKNESS_TEXELS};
use bubbles::physics::gradient::MAX_THICKNESS_NM;
use bubbles::physics::noise::NoiseVariant;
use bubbles::physics::thin_film::FilmColour;
use bubbles::render::film::{self, FilmSettings};
use framework::render::{Blend, ClearAction, Draw};
use framework::BackendChoice;
use framework::{
    Pipeline, RenderState, RenderTarget, Renderer, ShaderProgram, Texture, TextureFormat, Uniforms,
};
use glam::{Vec3, Vec4};
use integration_tests::{context, repo_root, BACKENDS};
use std::rc::Rc;

const W: u32 = 64;
const H: u32 = 48;

/// Deterministic numbers in [0, 1).
fn uniform_numbers() -> impl FnMut() -> f32 {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    }
}

fn as_texture(gl: &framework::Gl, texels: &[[f32; 4]]) -> Rc<Texture> {
    let bytes: Vec<u8> = texels
        .iter()
        .flatten()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    let t = Texture::with_data(gl, W, H, TextureFormat::Rgba32F, Some(&bytes)).unwrap();
    t.set_filter(framework::resources::Filter::Nearest);
    Rc::new(t)
}

fn defines() -> String {
    format!(
        "#define SNOISE_VARIANT 0\n#define FILM_MAX_NM {:.1}\n#define FILM_TABLE_W {:.1}\n\
         #define FILM_TABLE_H {:.1}\n",
        MAX_THICKNESS_NM, THICKNESS_TEXELS as f64, COS_TEXELS as f64
    )
}

#[test]
fn glsl_film_matches_its_cpu_twins() {
    let film_colour = FilmColour::new();
    let table = FilmTable::compute(&film_colour);
    let mut next = uniform_numbers();
    // Table lookups: (thickness, cos θ) anywhere in range, also between texels.
    let lookups: Vec<[f32; 4]> = (0..W * H)
        .map(|_| [next() * 1500.0, next(), 0.0, 0.0])
        .collect();
    // Points on the unit sphere for the thickness field.
    let points: Vec<[f32; 4]> = (0..W * H)
        .map(|_| {
            let v = Vec3::new(next() * 2.0 - 1.0, next() * 2.0 - 1.0, next() * 2.0 - 1.0);
            let q = v.try_normalize().unwrap_or(Vec3::Y);
            [q.x, q.y, q.z, 0.0]
        })
        .collect();
    let f = FilmSettings {
        top_nm: 120.0,
        bottom_nm: 1100.0,
        swirl: 0.6,
        drain_s: 60.0,
    };
    let time = 250.0;
    let (thinning, turns) = (f.thinning(time), f.swirl_turns(time, 5));
    let offset = Vec3::new(3.7, -12.25, 40.5);
    let environment = Vec3::new(2.5, 0.8, 0.3);
    let background = Vec4::new(0.2, 0.6, 1.4, 1.0);

    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let gpu_table = Rc::new({
            let bytes: Vec<u8> = table
                .rgba_f32()
                .iter()
                .flat_map(|v| v.to_ne_bytes())
                .collect();
            Texture::with_data(
                gl,
                THICKNESS_TEXELS,
                COS_TEXELS,
                TextureFormat::Rgba32F,
                Some(&bytes),
            )
            .unwrap()
        });
        let out =
            RenderTarget::with_textures(gl, "film", W, H, &[TextureFormat::Rgba32F], None).unwrap();
        let dir = repo_root().join("tests/shaders");
        let program = Rc::new(
            ShaderProgram::from_files(
                gl,
                "film_probe",
                &repo_root()
                    .join("shaders")
                    .join(framework::resources::FULLSCREEN_VS),
                &dir.join("film_probe.fs"),
                &defines(),
            )
            .unwrap(),
        );
        let replace = Pipeline::new(program.clone(), RenderState::fullscreen(), "");
        let blended = Pipeline::new(
            program.clone(),
            RenderState::fullscreen().with_blend(Blend::Transmit),
            "",
        );
        let mut r = Renderer::new(&ctx).unwrap();
        let mut run = |probe: i32, inputs: &[[f32; 4]], clear: ClearAction, p: &Rc<Pipeline>| {
            let mut u = Uniforms::new();
            u.set("Inputs", as_texture(gl, inputs))
                .set("Probe", probe)
                .set("FilmTable", gpu_table.clone())
                .set("Environment", environment)
                .set("FilmTopNm", f.top_nm)
                .set("FilmBottomNm", f.bottom_nm)
                .set("FilmSwirl", f.swirl)
                .set("FilmThinning", thinning)
                .set("SwirlTurns", glam::Vec4::from_array(turns))
                .set("NoiseOffset", offset);
            r.begin_pass(&out, clear);
            r.apply_pipeline(p);
            r.apply_uniforms(&u);
            r.draw(Draw::fullscreen()).unwrap();
            r.end_pass();
            out.read_rgba_f32(0).unwrap()
        };

        let gpu = run(0, &lookups, ClearAction::LOAD, &replace);
        check_lookups(backend, &gpu, &lookups, &table);
        let gpu = run(1, &points, ClearAction::LOAD, &replace);
        check_thickness(backend, &gpu, &points, (&f, thinning, turns, offset));
        let gpu = run(2, &lookups, ClearAction::color(background), &blended);
        check_blend(backend, &gpu, &lookups, &table, (environment, background));
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// The lookup: the GPU's bilinear filter against the CPU's (llvmpipe filters in full
/// float precision; hardware with 8-bit filter weights would need more).
fn check_lookups(backend: BackendChoice, gpu: &[f32], lookups: &[[f32; 4]], table: &FilmTable) {
    // in full float precision; hardware with 8-bit filter weights would need more).
    let mut worst = 0.0f32;
    for (i, x) in lookups.iter().enumerate() {
        let cpu = table
            .sample(x[0] as f64, x[1] as f64)
            .clamp(Vec3::ZERO, Vec3::ONE);
        let g = Vec3::from_slice(&gpu[4 * i..4 * i + 3]);
        let e = (g - cpu).abs().max_element();
        assert!(e.is_finite(), "{backend:?}: non-finite lookup at {x:?}");
        worst = integration_tests::largest([worst, e]);
    }
    eprintln!("{backend:?}: table lookup, max |gpu - cpu| = {worst:.2e}");
    assert!(worst < 1e-5, "{backend:?}: lookup differs by {worst}");
}

/// The thickness field.
fn check_thickness(
    backend: BackendChoice,
    gpu: &[f32],
    points: &[[f32; 4]],
    (f, thinning, turns, offset): (&FilmSettings, f32, [f32; 4], Vec3),
) {
    let mut worst = 0.0f32;
    for (i, q) in points.iter().enumerate() {
        let q = Vec3::new(q[0], q[1], q[2]);
        let cpu = film::thickness_nm(f, q, thinning, turns, offset, NoiseVariant::WebglNoise);
        let e = (gpu[4 * i] - cpu).abs() / cpu.max(1.0);
        assert!(e.is_finite(), "{backend:?}: non-finite thickness at {q}");
        worst = integration_tests::largest([worst, e]);
    }
    eprintln!("{backend:?}: film thickness, max relative |gpu - cpu| = {worst:.2e}");
    assert!(
        worst < 2e-4,
        "{backend:?}: thickness differs by {worst} (relative)"
    );
}

/// Shading through the blend, over a background cleared into the target.
fn check_blend(
    backend: BackendChoice,
    gpu: &[f32],
    lookups: &[[f32; 4]],
    table: &FilmTable,
    (environment, background): (Vec3, Vec4),
) {
    let mut worst = 0.0f32;
    for (i, x) in lookups.iter().enumerate() {
        let rr = table
            .sample(x[0] as f64, x[1] as f64)
            .clamp(Vec3::ZERO, Vec3::ONE);
        let cpu = rr * environment + (Vec3::ONE - rr) * background.truncate();
        let g = Vec3::from_slice(&gpu[4 * i..4 * i + 3]);
        worst = integration_tests::largest([worst, (g - cpu).abs().max_element()]);
    }
    eprintln!("{backend:?}: film over background, max |gpu - cpu| = {worst:.2e}");
    assert!(worst < 1e-5, "{backend:?}: blended film differs by {worst}");
}
