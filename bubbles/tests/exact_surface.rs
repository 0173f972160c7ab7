//! The exact surface (`[reflections] exact_surface`): each pixel finds the wobbled
//! surface along its ray, so the image no longer depends on the sphere mesh, which is
//! only a shell around the surface. Against the mesh drawn as the surface (with the
//! surface's own normals per pixel), where the outline and the rim follow the mesh.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::ReflectionSettings;
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use integration_tests::{
    backend_name, context, differing_pixels, image_error, output_dir, BACKENDS,
};

fn scene(exact_surface: bool, fine_tessellation: bool) -> Scene {
    scene_with(exact_surface, fine_tessellation, false)
}

/// With `lod_by_screen`, each bubble's shell by its size on screen: the coarsest levels
/// for the small ones.
fn scene_with(exact_surface: bool, fine_tessellation: bool, lod_by_screen: bool) -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (224, 126);
    s.render.mode = RenderMode::Final;
    s.reflections = ReflectionSettings {
        face_size: 32,
        pixel_normals: true,
        exact_surface,
        fine_tessellation,
        lod_by_screen,
        ..Default::default()
    };
    s
}

/// Pixels whose colour differs by more than 4 levels in any channel.
fn differing(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    differing_pixels(a, b, 4).0
}

fn render(ctx: &framework::HeadlessContext, s: Scene) -> image::RgbaImage {
    let mut app = BubblesApp::new(ctx, s).unwrap();
    app.set_time(3.0);
    app.render_image().unwrap()
}

#[test]
fn the_exact_surface_is_the_same_on_every_shell_tessellation() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let (coarse, fine) = (
            render(&ctx, scene(true, false)),
            render(&ctx, scene(true, true)),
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
            render(&ctx, scene(false, false)),
            render(&ctx, scene(false, true)),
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
        let by_screen = render(&ctx, scene_with(true, false, true));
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
