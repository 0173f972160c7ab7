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
