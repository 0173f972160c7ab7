//! Cube-map capture orientation, on both backends. Eighteen emissive markers of
//! distinct colours sit around a point: one on each axis and, for each face, two more
//! off-centre toward the face's neighbours. After a capture:
//! * each face's centre pixel shows its axis marker (the face order is right);
//! * sampling the cube map *through GL* along each marker's direction returns that
//!   marker's colour (the in-face orientation — up and right — is right too).

use framework::render::{CaptureAt, ClearAction, CubeCapture, Draw};
use framework::shapes;
use framework::{
    CubeFace, DeferredRenderer, Geometry, Pipeline, RenderState, RenderTarget, Renderer,
    ShaderProgram, TextureFormat, Uniforms, VertexArray, World,
};
use glam::{Vec3, Vec4};
use integration_tests::{context, repo_root, BACKENDS};
use std::rc::Rc;

const EMISSIVE: f32 = 4.0;

/// Marker directions: the six axes, then two off-axis per face (toward +perp1, +perp2).
fn markers() -> Vec<Vec3> {
    let mut dirs: Vec<Vec3> = CubeFace::ALL.iter().map(|f| f.direction()).collect();
    for f in CubeFace::ALL {
        let a = f.direction();
        let (p1, p2) = if a.x != 0.0 {
            (Vec3::Y, Vec3::Z)
        } else if a.y != 0.0 {
            (Vec3::Z, Vec3::X)
        } else {
            (Vec3::X, Vec3::Y)
        };
        dirs.push((a + 0.55 * p1).normalize());
        dirs.push((a - 0.55 * p2).normalize());
    }
    dirs
}

/// Distinct albedos: the corners of a 3×3×3 grid in RGB.
fn colour(i: usize) -> Vec3 {
    let level = |k: usize| [0.1, 0.5, 0.9][k % 3];
    Vec3::new(level(i), level(i / 3), level(i / 9))
}

/// Samples `cube` through GL along each of `dirs` (at most 32), returning RGBA f32s.
fn sample_cube(
    ctx: &framework::HeadlessContext,
    cube: &Rc<framework::CubeMap>,
    dirs: &[Vec3],
) -> Vec<f32> {
    let gl = ctx.gl();
    let dir = repo_root().join("tests/shaders");
    let probe = ShaderProgram::from_files(
        gl,
        "cube_probe",
        &repo_root()
            .join("shaders")
            .join(framework::resources::FULLSCREEN_VS),
        &dir.join("cube_probe.fs"),
        "",
    )
    .unwrap();
    let probe = Pipeline::new(Rc::new(probe), framework::RenderState::fullscreen(), "");
    let out =
        RenderTarget::with_textures(gl, "probe", 32, 1, &[TextureFormat::Rgba32F], None).unwrap();
    let mut padded = dirs.to_vec();
    padded.resize(32, Vec3::Y);
    let mut u = Uniforms::new();
    u.set("Cube", cube.clone())
        .set("Directions", framework::UniformValue::Vec3Array(padded));
    let mut r = Renderer::new(ctx).unwrap();
    r.begin_pass(&out, ClearAction::color(Vec4::ZERO));
    r.apply_pipeline(&probe);
    r.apply_uniforms(&u);
    r.draw(Draw::fullscreen()).unwrap();
    r.end_pass();
    out.read_rgba_f32(0).unwrap()
}

#[test]
fn faces_and_sampling_follow_the_gl_convention() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let shaders = framework::shader_dir();
        let program = Rc::new(ShaderProgram::load(gl, &shaders, "framework/gbuffer", "").unwrap());
        let program = Pipeline::new(program, RenderState::default(), "");
        let ball = Rc::new(VertexArray::from_mesh(gl, &shapes::sphere(1.0, 16, 8)).unwrap());
        let mut world = World::new();
        let root = world.root();
        let eye = Vec3::new(0.5, 1.0, -0.25);
        let dirs = markers();
        for (i, d) in dirs.iter().enumerate() {
            let mut g =
                Geometry::new(ball.clone(), "gbuffer", program.clone()).with_bound_radius(1.0);
            g.uniforms
                .set("Albedo", colour(i))
                .set("Albedo2", colour(i))
                .set("Specular", 0.0f32)
                .set("Emissive", EMISSIVE)
                .set("Pattern", 0)
                .set("PatternScale", 1.0f32);
            let id = world.add_geometry(&format!("marker {i}"), root, g);
            world
                .transform_mut(id)
                .set_translation(eye + *d * 6.0)
                .set_scale(Vec3::splat(0.9));
        }
        let mut r = Renderer::new(&ctx).unwrap();
        let mut deferred = DeferredRenderer::new(gl, &shaders).unwrap();
        deferred.ambient = 0.0; // only the emissive term: the marker colour times EMISSIVE
        let capture = CubeCapture::new(gl, 64, TextureFormat::Rgba16F).unwrap();
        capture
            .capture(
                &mut deferred,
                &mut r,
                &world,
                CaptureAt {
                    centre: eye,
                    near: 0.1,
                    far: 50.0,
                    exclude: &[],
                },
            )
            .unwrap();

        for (i, face) in CubeFace::ALL.into_iter().enumerate() {
            let px = capture.face_target(face).read_rgba_f32(0).unwrap();
            let centre = ((32 * 64 + 32) * 4) as usize;
            let got = Vec3::new(px[centre], px[centre + 1], px[centre + 2]);
            assert!(
                (got - colour(i) * EMISSIVE).length() < 0.05,
                "{backend:?} face {}: {got} vs {}",
                face.label(),
                colour(i) * EMISSIVE
            );
        }

        let px = sample_cube(&ctx, capture.cube_map(), &dirs);
        for i in 0..dirs.len() {
            let got = Vec3::new(px[4 * i], px[4 * i + 1], px[4 * i + 2]);
            assert!(
                (got - colour(i) * EMISSIVE).length() < 0.1,
                "{backend:?} marker {i} along {}: sampled {got}, expected {}",
                dirs[i],
                colour(i) * EMISSIVE
            );
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// A cube map loaded from six PNG files: each axis direction samples its own file.
#[test]
fn cube_map_from_six_png_files() {
    let dir = integration_tests::output_dir().join("cube_files");
    std::fs::create_dir_all(&dir).unwrap();
    let colours: [[u8; 3]; 6] = [
        [255, 0, 0],
        [0, 255, 0],
        [0, 0, 255],
        [255, 255, 0],
        [0, 255, 255],
        [255, 0, 255],
    ];
    let paths: Vec<_> = CubeFace::ALL
        .iter()
        .map(|f| dir.join(format!("face{}.png", f.index())))
        .collect();
    for (p, c) in paths.iter().zip(colours) {
        image::RgbaImage::from_pixel(8, 8, image::Rgba([c[0], c[1], c[2], 255]))
            .save(p)
            .unwrap();
    }
    let bad = dir.join("not_square.png");
    image::RgbaImage::new(8, 4).save(&bad).unwrap();
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let refs: [&std::path::Path; 6] = std::array::from_fn(|i| paths[i].as_path());
        let cube = Rc::new(framework::CubeMap::from_png_files(gl, refs).unwrap());
        let mut wrong = refs;
        wrong[3] = &bad;
        let err = framework::CubeMap::from_png_files(gl, wrong)
            .err()
            .unwrap()
            .to_string();
        assert!(err.contains("not_square.png"), "{err}");

        let dirs: Vec<Vec3> = CubeFace::ALL.iter().map(|f| f.direction()).collect();
        let px = sample_cube(&ctx, &cube, &dirs);
        for (i, c) in colours.iter().enumerate() {
            let got = Vec3::new(px[4 * i], px[4 * i + 1], px[4 * i + 2]);
            let want = Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32) / 255.0;
            assert!(
                (got - want).length() < 1e-3,
                "{backend:?} face {i}: {got} vs {want}"
            );
        }
    }
}
