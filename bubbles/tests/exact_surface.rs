//! The exact surface (`[reflections.surface] kind = "exact"`): each pixel finds the
//! wobbled surface along its ray, so the image no longer depends on the sphere mesh,
//! which is only a shell around the surface — why its shells can be tessellated by
//! screen size, and the reference's need not be the finest. Against the mesh drawn as
//! the surface (the report's), where the outline, the rim and the normals follow it.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::{FaceBubbles, FaceSize, ReflectionSettings, Surface};
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use bubbles::render::tessellation::{DEFAULT_LOD, FINEST_LOD};
use integration_tests::{
    backend_name, context, differing_pixels, image_error, output_dir, BACKENDS,
};

/// The default scene at 224×126 with the exact surface or the mesh.
fn scene(exact_surface: bool) -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (224, 126);
    s.render.mode = RenderMode::Final;
    s.reflections = ReflectionSettings {
        faces: FaceSize::Fixed(32),
        surface: match exact_surface {
            true => Surface::Exact {
                in_faces: FaceBubbles::Exact,
            },
            false => Surface::Mesh,
        },
        ..Default::default()
    };
    s
}

/// Pixels whose colour differs by more than 4 levels in any channel.
fn differing(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    differing_pixels(a, b, 4).0
}

/// The scene at t = 3 s with every bubble's mesh at tessellation `lod` (`None`: as the
/// settings choose, by screen size for the exact surface).
fn render(ctx: &framework::HeadlessContext, s: Scene, lod: Option<usize>) -> image::RgbaImage {
    let mut app = BubblesApp::new(ctx, s).unwrap();
    app.force_tessellation(lod);
    app.set_time(3.0);
    app.render_image().unwrap()
}

#[test]
fn the_exact_surface_is_the_same_on_every_shell_tessellation() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let (coarse, fine) = (
            render(&ctx, scene(true), Some(DEFAULT_LOD)),
            render(&ctx, scene(true), Some(FINEST_LOD)),
        );
        let dir = output_dir();
        let name = backend_name(backend);
        coarse
            .save(dir.join(format!("exact_surface_48x24_{name}.png")))
            .unwrap();
        fine.save(dir.join(format!("exact_surface_96x48_{name}.png")))
            .unwrap();
        let exact = image_error(&coarse, &fine);
        let (coarse_mesh, fine_mesh) = (
            render(&ctx, scene(false), Some(DEFAULT_LOD)),
            render(&ctx, scene(false), Some(FINEST_LOD)),
        );
        let mesh = image_error(&coarse_mesh, &fine_mesh);
        let (moved_exact, moved_mesh) = (
            differing(&coarse, &fine),
            differing(&coarse_mesh, &fine_mesh),
        );
        println!(
            "{backend:?}: 48×24 against 96×48 — exact surface: {moved_exact} px differ by more \
             than 4 levels, FLIP mean {:.5}; the mesh as the surface: {moved_mesh} px, FLIP \
             mean {:.5} ({} px in all)",
            exact.flip_mean,
            mesh.flip_mean,
            coarse.width() * coarse.height()
        );
        // The shell's triangles only decide which pixels run the ray cast. This bound
        // was 64 px while the march's ends could round to a miss where a wobble trough
        // touches the inner sphere (pinholes that moved with the shell) and a missed
        // pixel's shell point set its neighbours' mip level on the outline: 25 px here
        // between the two meshes, 55 with shells by screen size, FLIP mean 0.00121.
        let by_screen = render(&ctx, scene(true), None);
        let moved_by_screen = differing(&by_screen, &fine);
        println!(
            "{backend:?}: shells by size on screen against 96×48: {moved_by_screen} px differ \
             by more than 4 levels"
        );
        assert!(
            moved_exact == 0 && moved_by_screen == 0 && moved_mesh >= 100,
            "{backend:?}: the mesh still shows: {moved_exact} px (by screen size: \
             {moved_by_screen}) against {moved_mesh}"
        );
        assert!(
            exact.flip_mean * 4.0 <= mesh.flip_mean,
            "{backend:?}: {exact:?} against {mesh:?}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// The scene with the exact surface and one bubble where `center` and `radius` put it,
/// seen from `eye` toward `target`, at t = 3 s; drawn as its silhouette's polygon (as
/// the main view draws it) or, with `shell`, as the finest shell.
fn render_one(
    ctx: &framework::HeadlessContext,
    (center, radius): (glam::Vec3, f32),
    (eye, target): (glam::Vec3, glam::Vec3),
    shell: bool,
) -> image::RgbaImage {
    let mut s = scene(true);
    s.bubbles.truncate(1);
    s.bubbles[0].center = center;
    s.bubbles[0].radius = radius;
    s.bubbles[0].drift = glam::Vec3::ZERO;
    (s.camera.position, s.camera.target) = (eye, target);
    render(ctx, s, shell.then_some(FINEST_LOD))
}

/// A bubble half sunk into the floor. Its silhouette's polygon lies in front of the
/// whole bubble, so the depth test passes it over the floor; the fragment stage's test
/// of each hit against the scene's depth is what hides the walls below the floor. The
/// finest shell follows the surface to a percent of its radius and shows what the depth
/// test does to the surface itself; the two may differ only on the thin band where the
/// floor cuts the walls. Without the hit's test every pixel of the bubble below the
/// floor differs (128 px here, with the hit's test edited out).
#[test]
fn a_wall_behind_the_floor_is_hidden_though_its_polygon_is_in_front() {
    let bubble = (glam::Vec3::new(0.8, 0.1, 0.0), 0.7);
    let camera = (
        glam::Vec3::new(0.0, 1.9, 6.8),
        glam::Vec3::new(0.0, 0.8, 0.0),
    );
    for backend in BACKENDS {
        let ctx = context(backend);
        let polygon = render_one(&ctx, bubble, camera, false);
        let shell = render_one(&ctx, bubble, camera, true);
        let name = backend_name(backend);
        let dir = output_dir();
        polygon
            .save(dir.join(format!("sunk_bubble_polygon_{name}.png")))
            .unwrap();
        shell
            .save(dir.join(format!("sunk_bubble_shell_{name}.png")))
            .unwrap();
        let moved = differing(&polygon, &shell);
        println!("{backend:?}: polygon against the finest shell, a bubble in the floor: {moved} px differ by more than 4 levels");
        assert!(moved <= 40, "{backend:?}: {moved} px");
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// An eye inside a bubble (the fly camera can go there): the polygon cannot be made,
/// and the bubble is drawn over the whole view, where each pixel finds the wall in
/// front of it; the same image as the shell's, whose back faces the eye sees from
/// inside.
#[test]
fn an_eye_inside_a_bubble_sees_its_wall_all_round() {
    let bubble = (glam::Vec3::new(0.0, 1.8, 0.0), 1.05);
    let camera = (
        glam::Vec3::new(0.1, 1.85, 0.05),
        glam::Vec3::new(0.0, 1.7, -5.0),
    );
    for backend in BACKENDS {
        let ctx = context(backend);
        let polygon = render_one(&ctx, bubble, camera, false);
        let shell = render_one(&ctx, bubble, camera, true);
        let moved = differing(&polygon, &shell);
        let plain = render_one(&ctx, (glam::Vec3::new(0.0, 30.0, 0.0), 0.1), camera, false);
        let film = differing(&polygon, &plain);
        println!(
            "{backend:?}: inside a bubble, polygon against shell {moved} px, against no bubble {film} px"
        );
        let all = (polygon.width() * polygon.height()) as usize;
        assert!(moved <= 10, "{backend:?}: {moved} px");
        assert!(
            film * 2 > all,
            "{backend:?}: the wall covers only {film} of {all} px"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
