//! Image-based lighting of metallic-roughness surfaces, checked as the field checks it,
//! on both backends:
//!
//! - **The white furnace**: spheres of base colour 1, metalness 0 and 1, roughness 0 to
//!   1, in a constant white sky, each as bright as the sky behind it (the lighting
//!   neither makes nor loses energy) — within 2 levels of the background in the image.
//! - **The mirror**: a sphere of metalness 1 and roughness 0 reflects the panorama
//!   texel for texel: every pixel of it against the environment map looked up, on the
//!   CPU, in the direction its ray reflects about the G-buffer's normal.

use framework::image_io::HdrImage;
use framework::render::environment::{environment_cube, panorama_texture, EnvironmentSettings};
use framework::render::image_lighting::{metallic_roughness_program, ImageLighting};
use framework::render::ClearAction;
use framework::{
    shapes, CameraView, CubeFace, CubeMap, DeferredRenderer, Geometry, Pipeline, RenderState,
    RenderTarget, Renderer, TextureFormat, VertexArray, World,
};
use glam::{Mat4, Vec3, Vec4};
use integration_tests::{context, output_dir, repo_root, BACKENDS};
use std::rc::Rc;

/// The metallic-roughness surfaces' state: opaque, their pixels marked as their kind.
fn surface_state() -> RenderState {
    RenderState::default().with_stencil(framework::render::Stencil::Mark(
        framework::render::METALLIC_ROUGHNESS_MARK,
    ))
}

const W: u32 = 200;
const H: u32 = 96;

/// What [`render`] gives back.
struct Rendered {
    /// Tone mapped.
    image: image::RgbaImage,
    /// HDR, RGBA, bottom row first.
    hdr: Vec<f32>,
    /// The G-buffer's normals, RGBA (w the occlusion's code), bottom row first.
    normals: Vec<f32>,
}

/// The frame of `world` from `view`.
fn render(
    r: &mut Renderer,
    deferred: &mut DeferredRenderer,
    world: &World,
    view: &CameraView,
    size: (u32, u32),
) -> Rendered {
    let gl = deferred.gl().clone();
    let frame = deferred
        .render_scene(r, world, view, &[], None, size)
        .unwrap();
    let out =
        RenderTarget::with_textures(&gl, "out", size.0, size.1, &[TextureFormat::Rgba8], None)
            .unwrap();
    r.begin_pass(&out, ClearAction::LOAD);
    deferred
        .tonemap(r, frame.hdr().color_texture(0).unwrap())
        .unwrap();
    r.end_pass();
    Rendered {
        image: out.read_rgba8(0).unwrap(),
        hdr: frame.hdr().read_rgba_f32(0).unwrap(),
        normals: frame.gbuffer().read_rgba_f32(1).unwrap(),
    }
}

/// A sphere of `radius` at `at` with the metallic-roughness program.
fn add_sphere(
    world: &mut World,
    gl: &framework::Gl,
    pipeline: &Rc<Pipeline>,
    at: Vec3,
    radius: f32,
    metallic: f32,
    roughness: f32,
) -> framework::NodeId {
    let va = Rc::new(VertexArray::from_mesh(gl, &shapes::sphere(radius, 64, 32)).unwrap());
    let mut g = Geometry::new(va, "gbuffer", pipeline.clone()).with_bound_radius(radius);
    g.uniforms
        .set("Albedo", Vec3::ONE)
        .set("Metallic", metallic)
        .set("Roughness", roughness);
    let root = world.root();
    let id = world.add_geometry(&format!("sphere m{metallic} r{roughness}"), root, g);
    world.transform_mut(id).set_translation(at);
    id
}

/// What every test here draws with: a renderer, the deferred pipeline lighting
/// metallic-roughness surfaces by `sky` (a panorama at a face size and its settings, or
/// the procedural sky), the surfaces' G-buffer pipeline, and the environment map.
struct Lab {
    r: Renderer,
    deferred: DeferredRenderer,
    surfaces: Rc<Pipeline>,
    environment: Option<Rc<CubeMap>>,
}

fn lab(ctx: &framework::GlContext, sky: Option<(&HdrImage, u32, EnvironmentSettings)>) -> Lab {
    let gl = ctx.gl();
    let shaders = framework::shader_dir();
    let mut r = Renderer::new(ctx).unwrap();
    let mut deferred = DeferredRenderer::new(gl, &shaders).unwrap();
    let lighting = match sky {
        Some((image, size, settings)) => {
            let panorama = Rc::new(panorama_texture(gl, image).unwrap());
            let env = environment_cube(&mut r, &shaders, &panorama, size, settings).unwrap();
            deferred.environment = Some(env.clone());
            ImageLighting::from_environment(&mut r, &shaders, &env).unwrap()
        }
        None => ImageLighting::from_sky(&mut r, &shaders, &deferred.sky.clone()).unwrap(),
    };
    deferred.set_image_lighting(Some(Rc::new(lighting)));
    let program = Rc::new(metallic_roughness_program(gl, &shaders).unwrap());
    Lab {
        r,
        environment: deferred.environment.clone(),
        deferred,
        surfaces: Pipeline::new(program, surface_state(), "metallic-roughness"),
    }
}

/// The shipped sharp panorama.
fn venice() -> HdrImage {
    framework::image_io::load_hdr_panorama(&repo_root().join("assets/hdri/venice_sunset_1k.hdr"))
        .unwrap()
}

#[test]
fn white_furnace_spheres_are_as_bright_as_the_sky() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let white = HdrImage {
            width: 64,
            height: 32,
            rgb: vec![[1.0; 3]; 64 * 32],
        };
        let Lab {
            mut r,
            mut deferred,
            surfaces: pipeline,
            ..
        } = lab(&ctx, Some((&white, 32, EnvironmentSettings::default())));
        let mut world = World::new();
        let roughness = [0.0, 0.25, 0.5, 0.75, 1.0];
        for (row, metallic) in [0.0f32, 1.0].into_iter().enumerate() {
            for (col, &rough) in roughness.iter().enumerate() {
                let at = Vec3::new(col as f32 * 1.1 - 2.2, 0.55 - row as f32 * 1.1, 0.0);
                add_sphere(&mut world, gl, &pipeline, at, 0.5, metallic, rough);
            }
        }
        let view = CameraView::look_at(
            Vec3::new(0.0, 0.0, 6.0),
            Vec3::ZERO,
            Vec3::Y,
            0.42,
            W as f32 / H as f32,
            0.1,
            50.0,
        );
        let Rendered { image, hdr, .. } = render(&mut r, &mut deferred, &world, &view, (W, H));
        image.save(output_dir().join("white_furnace.png")).unwrap();
        let background = image.get_pixel(0, 0).0;
        let (mut worst, mut worst_hdr) = (0u8, 0.0f32);
        for p in image.pixels() {
            let d = (0..3).map(|c| p[c].abs_diff(background[c])).max().unwrap();
            worst = worst.max(d);
        }
        for h in hdr.chunks(4) {
            assert!(h.iter().all(|v| v.is_finite()), "{backend:?}: {h:?}");
            let off = (0..3).map(|c| (h[c] - 1.0).abs()).fold(0.0, f32::max);
            worst_hdr = worst_hdr.max(off);
        }
        eprintln!(
            "{backend:?} white furnace: background {background:?}, worst pixel {worst} levels \
             from it, worst HDR value {worst_hdr:.5} from 1"
        );
        // The spheres cover 40 % of the image; a lost or made 1 % of energy is about
        // 2 levels here.
        assert!(
            worst <= 2,
            "{backend:?}: a sphere {worst} levels from the sky"
        );
        assert!(worst_hdr <= 0.01, "{backend:?}: {worst_hdr}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// Level 0 of `cube`'s faces, RGBA f32 each (bottom row first).
fn read_faces(gl: &framework::Gl, cube: &Rc<CubeMap>) -> Vec<Vec<f32>> {
    CubeFace::ALL
        .iter()
        .map(|&face| {
            RenderTarget::cube_face_level(gl, cube, face, 0)
                .unwrap()
                .read_rgba_f32(0)
                .unwrap()
        })
        .collect()
}

/// The map's radiance toward `dir`, bilinear inside the face it falls on (as the faces
/// were drawn: `framework::render::image_lighting::spherical_harmonics::face_texel`);
/// `None` within a texel of a face's edge, where GL filters across faces.
fn cube_lookup(faces: &[Vec<f32>], size: u32, dir: Vec3) -> Option<Vec3> {
    let (face, forward) = CubeFace::ALL
        .iter()
        .map(|&f| (f, dir.dot(f.direction())))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let right = face.direction().cross(face.up()).normalize();
    let up = right.cross(face.direction());
    let px = dir.dot(right) / forward;
    let py = dir.dot(up) / forward;
    let x = (px + 1.0) / 2.0 * size as f32 - 0.5;
    let y = (py + 1.0) / 2.0 * size as f32 - 0.5;
    let edge = size as f32 - 2.0;
    if !(1.0..edge).contains(&x) || !(1.0..edge).contains(&y) {
        return None;
    }
    let texels = &faces[face.index()];
    let at = |x: u32, y: u32| {
        let i = ((y * size + x) * 4) as usize;
        Vec3::new(texels[i], texels[i + 1], texels[i + 2])
    };
    let (x0, y0) = (x.floor() as u32, y.floor() as u32);
    let (fx, fy) = (x.fract(), y.fract());
    let bottom = at(x0, y0).lerp(at(x0 + 1, y0), fx);
    let top = at(x0, y0 + 1).lerp(at(x0 + 1, y0 + 1), fx);
    Some(bottom.lerp(top, fy))
}

#[test]
fn a_mirror_sphere_reflects_the_panorama_texel_for_texel() {
    let image = venice();
    let size = framework::render::environment::face_size_for(image.width);
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let Lab {
            mut r,
            mut deferred,
            surfaces: pipeline,
            environment,
        } = lab(&ctx, Some((&image, size, EnvironmentSettings::default())));
        let faces = read_faces(gl, &environment.unwrap());
        let mut world = World::new();
        let (centre, radius) = (Vec3::new(0.0, 0.3, 0.0), 1.0);
        add_sphere(&mut world, gl, &pipeline, centre, radius, 1.0, 0.0);
        let eye = Vec3::new(0.4, 0.8, 3.2);
        let (w, h) = (160, 160);
        let view = CameraView::look_at(eye, centre, Vec3::Y, 0.75, 1.0, 0.1, 50.0);
        let Rendered {
            image: picture,
            hdr,
            normals,
        } = render(&mut r, &mut deferred, &world, &view, (w, h));
        picture
            .save(output_dir().join("mirror_sphere.png"))
            .unwrap();
        let inverse: Mat4 = (view.projection * view.view).inverse();
        let (mut compared, mut worst, mut sum) = (0usize, 0.0f32, 0.0f64);
        for y in 0..h {
            for x in 0..w {
                // The pixel's ray, from two points on it.
                let ndc = |z: f32| {
                    let p = inverse
                        * Vec4::new(
                            (x as f32 + 0.5) / w as f32 * 2.0 - 1.0,
                            (y as f32 + 0.5) / h as f32 * 2.0 - 1.0,
                            z,
                            1.0,
                        );
                    p.truncate() / p.w
                };
                let d = (ndc(0.25) - ndc(0.5)).normalize();
                let d = if d.dot(centre - eye) < 0.0 { -d } else { d };
                let oc = eye - centre;
                let b = oc.dot(d);
                let disc = b * b - (oc.length_squared() - radius * radius);
                if disc <= 0.0 {
                    continue;
                }
                // The analytic sphere says which pixels are well inside it (near the
                // silhouette a pixel's reflection sweeps many texels); the normal is the
                // G-buffer's, so the mesh's facets are not what is measured.
                let analytic = (eye + d * (-b - disc.sqrt()) - centre) / radius;
                if analytic.dot(-d) < 0.35 {
                    continue;
                }
                let i = ((y * w + x) * 4) as usize;
                let n = Vec3::new(normals[i], normals[i + 1], normals[i + 2]).normalize();
                let reflected = d - 2.0 * d.dot(n) * n;
                let Some(want) = cube_lookup(&faces, size, reflected) else {
                    continue;
                };
                let got = Vec3::new(hdr[i], hdr[i + 1], hdr[i + 2]);
                let error = ((got - want).abs() / (want + 0.05)).max_element();
                compared += 1;
                worst = worst.max(error);
                sum += error as f64;
            }
        }
        let mean = sum / compared.max(1) as f64;
        eprintln!(
            "{backend:?} mirror sphere: {compared} pixels against the map, mean relative \
             error {mean:.5}, worst {worst:.4}"
        );
        assert!(compared > 8000, "{backend:?}: {compared} pixels compared");
        // Half floats hold 11 bits: a texel's own rounding is 0.05 %, the map's
        // bilinear weights' a little more.
        assert!(mean < 0.002, "{backend:?}: mean {mean}");
        assert!(worst < 0.01, "{backend:?}: worst {worst}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// The furnace's spheres in a real panorama (`roughness_grid.png`: dielectrics above,
/// metals below, roughness 0 to 1 left to right): each metal reflects a blurrier world
/// than the one before it, its pixels varying less — the prefiltered levels follow the
/// roughness — and none is a NaN.
#[test]
fn rougher_metals_reflect_a_blurrier_world() {
    let image = venice();
    let size = framework::render::environment::face_size_for(image.width);
    let settings = EnvironmentSettings {
        rotation_deg: 150.0,
        ..EnvironmentSettings::default()
    };
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let Lab {
            mut r,
            mut deferred,
            surfaces: pipeline,
            ..
        } = lab(&ctx, Some((&image, size, settings)));
        let mut world = World::new();
        let roughness = [0.0, 0.25, 0.5, 0.75, 1.0];
        let mut centres = Vec::new();
        for (row, metallic) in [0.0f32, 1.0].into_iter().enumerate() {
            for (col, &rough) in roughness.iter().enumerate() {
                let at = Vec3::new(col as f32 * 1.1 - 2.2, 0.55 - row as f32 * 1.1, 0.0);
                add_sphere(&mut world, gl, &pipeline, at, 0.5, metallic, rough);
                centres.push(at);
            }
        }
        let (w, h) = (W * 2, H * 2);
        let view = CameraView::look_at(
            Vec3::new(0.0, 0.0, 6.0),
            Vec3::ZERO,
            Vec3::Y,
            0.42,
            w as f32 / h as f32,
            0.1,
            50.0,
        );
        let Rendered { image, hdr, .. } = render(&mut r, &mut deferred, &world, &view, (w, h));
        image.save(output_dir().join("roughness_grid.png")).unwrap();
        assert!(hdr.iter().all(|v| v.is_finite()), "{backend:?}: a NaN");
        let clip = view.projection * view.view;
        // The spread of each sphere's luminance over the disc of half its radius.
        let spread = |centre: Vec3| {
            let c = clip * centre.extend(1.0);
            let edge = clip * (centre + Vec3::X * 0.25).extend(1.0);
            let to_pixel = |p: Vec4| {
                Vec3::new(
                    (p.x / p.w + 1.0) * 0.5 * w as f32,
                    (1.0 - p.y / p.w) * 0.5 * h as f32,
                    0.0,
                )
            };
            let (c, reach) = (to_pixel(c), (to_pixel(edge) - to_pixel(c)).length());
            let values: Vec<f32> = image
                .enumerate_pixels()
                .filter(|(x, y, _)| (Vec3::new(*x as f32, *y as f32, 0.0) - c).length() < reach)
                .map(|(_, _, p)| 0.2126 * p[0] as f32 + 0.7152 * p[1] as f32 + 0.0722 * p[2] as f32)
                .collect();
            let mean = values.iter().sum::<f32>() / values.len() as f32;
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f32>() / values.len() as f32).sqrt()
        };
        let metals: Vec<f32> = centres[5..].iter().map(|&c| spread(c)).collect();
        eprintln!("{backend:?} metals' luminance spread by roughness 0 .. 1: {metals:.2?}");
        for pair in metals.windows(2) {
            assert!(pair[1] < pair[0], "{backend:?}: {metals:?}");
        }
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// A G-buffer-program geometry of `mesh` at the origin.
fn add_mesh(
    world: &mut World,
    gl: &framework::Gl,
    pipeline: &Rc<Pipeline>,
    mesh: &framework::resources::Mesh,
) -> framework::NodeId {
    let va = Rc::new(VertexArray::from_mesh(gl, mesh).unwrap());
    let g = Geometry::new(va, "gbuffer", pipeline.clone());
    let root = world.root();
    world.add_geometry("mesh", root, g)
}

/// A 1×1 texture of one texel.
fn texel(gl: &framework::Gl, rgba: [u8; 4], srgb: bool) -> Rc<framework::Texture> {
    let image = image::RgbaImage::from_pixel(1, 1, image::Rgba(rgba));
    Rc::new(framework::Texture::from_image(gl, &image, srgb).unwrap())
}

/// glTF's channels: roughness in the metallic-roughness texture's G and metalness in its
/// B (each times its factor), occlusion in R scaled by its strength, emission the
/// sRGB texture times its factor — each checked in the furnace or against the same
/// surface made by factors alone.
#[test]
fn the_material_textures_read_the_channels_gltf_names() {
    let image = venice();
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let Lab {
            mut r,
            mut deferred,
            surfaces: pipeline,
            ..
        } = lab(&ctx, Some((&image, 64, EnvironmentSettings::default())));
        let view = CameraView::look_at(
            Vec3::new(0.3, 0.4, 2.6),
            Vec3::ZERO,
            Vec3::Y,
            0.8,
            1.0,
            0.1,
            20.0,
        );
        // One sphere with the given uniforms, its HDR frame.
        let mut sphere = |set: &dyn Fn(&mut framework::Uniforms)| {
            let mut world = World::new();
            let va = Rc::new(VertexArray::from_mesh(gl, &shapes::sphere(0.8, 48, 24)).unwrap());
            let mut g = Geometry::new(va, "gbuffer", pipeline.clone());
            g.uniforms.set("Albedo", Vec3::new(0.9, 0.6, 0.3));
            set(&mut g.uniforms);
            let root = world.root();
            world.add_geometry("sphere", root, g);
            render(&mut r, &mut deferred, &world, &view, (64, 64)).hdr
        };
        let largest_difference = |a: &[f32], b: &[f32]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0f32, f32::max)
        };
        // Roughness in G, metalness in B.
        let by_factors = sphere(&|u| {
            u.set("Metallic", 1.0f32).set("Roughness", 0.2f32);
        });
        let mr = texel(gl, [0, 51, 255, 255], false); // G = 0.2, B = 1
        let by_texture = sphere(&|u| {
            u.set("Metallic", 1.0f32)
                .set("Roughness", 1.0f32)
                .set("MetallicRoughnessMap", mr.clone());
        });
        let swapped = texel(gl, [0, 255, 51, 255], false);
        let by_swapped = sphere(&|u| {
            u.set("Metallic", 1.0f32)
                .set("Roughness", 1.0f32)
                .set("MetallicRoughnessMap", swapped.clone());
        });
        let same = largest_difference(&by_factors, &by_texture);
        let other = largest_difference(&by_factors, &by_swapped);
        eprintln!("{backend:?} metallic-roughness texture: {same:.4} from its factors, {other:.4} with G and B swapped");
        assert!(same < 0.01 && other > 0.05, "{backend:?}: {same} {other}");
        // Occlusion: R at strength 0.5 halves the environment's light, emission adds.
        let lit = sphere(&|u| {
            u.set("Metallic", 0.0f32).set("Roughness", 0.5f32);
        });
        let dark = texel(gl, [0, 255, 255, 255], false);
        let half = sphere(&|u| {
            u.set("Metallic", 0.0f32)
                .set("Roughness", 0.5f32)
                .set("OcclusionMap", dark.clone())
                .set("OcclusionStrength", 0.5f32);
        });
        let red = texel(gl, [255, 0, 0, 255], true);
        let glowing = sphere(&|u| {
            u.set("Metallic", 0.0f32)
                .set("Roughness", 0.5f32)
                .set("OcclusionMap", dark.clone())
                .set("OcclusionStrength", 1.0f32)
                .set("EmissiveMap", red.clone())
                .set("EmissiveColor", Vec3::splat(0.5));
        });
        let centre = ((32 * 64 + 32) * 4) as usize;
        let ratio = half[centre] / lit[centre];
        let glow = &glowing[centre..centre + 3];
        eprintln!(
            "{backend:?} occlusion at strength 0.5: {ratio:.4} of the light; emission {glow:.4?}"
        );
        assert!((ratio - 0.5).abs() < 0.01, "{backend:?}: {ratio}");
        assert!(
            (glow[0] - 0.5).abs() < 0.002 && glow[1].abs() < 1e-4 && glow[2].abs() < 1e-4,
            "{backend:?}: {glow:?}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// A normal map read in the mesh's stored tangent frame (MikkTSpace's, generated as
/// for a glTF file without `TANGENT`) and in the derivative frame the G-buffer falls
/// back on agree on a flat quad, and both turn the normal where the map says.
#[test]
fn stored_tangents_and_the_derivative_frame_agree_on_a_flat_quad() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let Lab {
            mut r,
            mut deferred,
            surfaces: pipeline,
            ..
        } = lab(&ctx, None);
        // The quad in XZ, u along +X; its texture coordinates as glTF's (v down the
        // image), read with TexcoordsFromTop.
        let mut quad = shapes::plane(2.0, 2.0, 1.0);
        for t in &mut quad.texcoords {
            t.y = 1.0 - t.y;
        }
        // Tangent space (0.5, 0.3, 0.81): toward +u and up the image.
        let m = Vec3::new(0.5, 0.3, 0.81).normalize();
        let encode = |c: f32| ((c * 0.5 + 0.5) * 255.0).round() as u8;
        let map = texel(gl, [encode(m.x), encode(m.y), encode(m.z), 255], false);
        let view = CameraView::look_at(
            Vec3::new(0.0, 3.0, 0.01),
            Vec3::ZERO,
            Vec3::Y,
            0.6,
            1.0,
            0.1,
            20.0,
        );
        let mut normals = |mesh: &framework::resources::Mesh| {
            let mut world = World::new();
            let id = add_mesh(&mut world, gl, &pipeline, mesh);
            world
                .geometry_mut(id)
                .unwrap()
                .uniforms
                .set("NormalMap", map.clone())
                .set("UseNormalMap", 1)
                .set("TexcoordsFromTop", 1);
            let n = render(&mut r, &mut deferred, &world, &view, (32, 32)).normals;
            let centre = ((16 * 32 + 16) * 4) as usize;
            Vec3::new(n[centre], n[centre + 1], n[centre + 2]).normalize()
        };
        let derivative = normals(&quad);
        quad.tangents = framework::gltf_model::tangents::mikktspace_tangents(&quad);
        let stored = normals(&quad);
        // u runs along +X and up the image is -Z (the plane's v grows toward -Z).
        let want = (m.x * Vec3::X + m.y * Vec3::NEG_Z + m.z * Vec3::Y).normalize();
        let degrees = |a: Vec3, b: Vec3| a.dot(b).clamp(-1.0, 1.0).acos().to_degrees();
        eprintln!(
            "{backend:?} normal map: stored frame {:.3}°, derivative frame {:.3}° from the map's \
             normal ({:.1}° from the surface's)",
            degrees(stored, want),
            degrees(derivative, want),
            degrees(want, Vec3::Y)
        );
        assert!(degrees(stored, want) < 1.0, "{backend:?}: {stored}");
        assert!(degrees(derivative, want) < 1.0, "{backend:?}: {derivative}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// The composite shades each kind of surface with its own program where the G-buffer's
/// stencil marks it (llvmpipe would run both kinds' code everywhere for a branch); into
/// a target without the marks one program tells them apart per pixel. The two give the
/// same image, bit for bit, with the framework's surfaces, models, the sky and a lamp in
/// one view.
#[test]
fn kinds_composited_apart_match_kinds_told_apart_per_pixel() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let gl = ctx.gl();
        let shaders = framework::shader_dir();
        let Lab {
            mut r,
            mut deferred,
            surfaces: mr,
            ..
        } = lab(&ctx, None);
        let plain =
            Rc::new(framework::ShaderProgram::load(gl, &shaders, "framework/gbuffer", "").unwrap());
        let plain = Pipeline::new(plain, RenderState::default(), "framework's");
        let mut world = World::new();
        let spheres = [
            add_sphere(
                &mut world,
                gl,
                &mr,
                Vec3::new(-0.6, 0.0, 0.0),
                0.7,
                1.0,
                0.3,
            ),
            add_sphere(
                &mut world,
                gl,
                &mr,
                Vec3::new(0.9, 0.2, -0.6),
                0.5,
                0.0,
                0.6,
            ),
        ];
        let va =
            Rc::new(VertexArray::from_mesh(gl, &shapes::cuboid(Vec3::new(3.0, 0.2, 2.0))).unwrap());
        let mut g = Geometry::new(va, "gbuffer", plain.clone());
        g.uniforms
            .set("Albedo", Vec3::new(0.6, 0.5, 0.4))
            .set("Albedo2", Vec3::new(0.6, 0.5, 0.4))
            .set("Specular", 0.5f32)
            .set("Emissive", 0.0f32)
            .set("Pattern", 0)
            .set("PatternScale", 1.0f32);
        let root = world.root();
        let floor = world.add_geometry("floor", root, g);
        world
            .transform_mut(floor)
            .set_translation(Vec3::new(0.0, -0.7, 0.0));
        let lamp = world.add_light(
            "lamp",
            root,
            framework::scene::Light {
                color: Vec3::new(1.0, 0.9, 0.8),
                intensity: 8.0,
                radius: 6.0,
            },
        );
        world
            .transform_mut(lamp)
            .set_translation(Vec3::new(0.5, 1.5, 1.5));
        let (w, h) = (96, 64);
        let view = CameraView::look_at(
            Vec3::new(0.2, 0.8, 3.5),
            Vec3::ZERO,
            Vec3::Y,
            0.8,
            w as f32 / h as f32,
            0.1,
            20.0,
        );
        let apart = deferred
            .render_scene(&mut r, &world, &view, &[], None, (w, h))
            .unwrap()
            .hdr()
            .read_rgba_f32(0)
            .unwrap();
        let unmarked =
            RenderTarget::with_textures(gl, "unmarked", w, h, &[TextureFormat::Rgba16F], None)
                .unwrap();
        deferred
            .render_scene(&mut r, &world, &view, &[], Some(&unmarked), (w, h))
            .unwrap();
        let per_pixel = unmarked.read_rgba_f32(0).unwrap();
        let differing = apart.iter().zip(&per_pixel).filter(|(a, b)| a != b).count();
        // And the models are in the image: without them, their pixels change.
        let without = deferred
            .render_scene(&mut r, &world, &view, &spheres, None, (w, h))
            .unwrap()
            .hdr()
            .read_rgba_f32(0)
            .unwrap();
        let model_pixels = apart
            .chunks(4)
            .zip(without.chunks(4))
            .filter(|(a, b)| a != b)
            .count();
        eprintln!(
            "{backend:?}: {differing} values differ of {}; the models cover {model_pixels} pixels",
            apart.len()
        );
        assert_eq!(differing, 0, "{backend:?}");
        assert!(model_pixels > 500, "{backend:?}: {model_pixels}");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
