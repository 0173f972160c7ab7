//! The other bubbles drawn into cube faces as meshes wobbled once a frame, by the bubble
//! program specialised for it (`[reflections.surface] in_faces = "mesh"`), against drawing
//! them there as the main view does (the exact surface), on both backends.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::{FaceBubbles, FaceSize, ReflectionSettings, Surface};
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use integration_tests::{context, differing_pixels as differing, BACKENDS};

/// The default scene, every face of every map every frame (so both runs capture the
/// same faces), 32² faces, the exact surface in the main view.
fn scene(as_mesh: bool, mode: RenderMode) -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (192, 108);
    s.render.mode = mode;
    s.render.reflect_bubbles = true;
    s.reflections = ReflectionSettings {
        faces: FaceSize::Fixed(32),
        surface: Surface::Exact {
            in_faces: match as_mesh {
                true => FaceBubbles::WobbledMesh,
                false => FaceBubbles::Exact,
            },
        },
        ..Default::default()
    };
    s
}

/// Three frames ending at t = 3 s; the image and the cube faces.
fn render(ctx: &framework::HeadlessContext, s: Scene) -> (image::RgbaImage, Vec<f32>) {
    let mut app = BubblesApp::new(ctx, s).unwrap();
    let image = app.simulate(3, 3.0).unwrap();
    (image, app.cube_pixels().unwrap())
}

#[test]
fn bubbles_in_faces_as_meshes_change_the_faces_and_barely_the_image() {
    for backend in BACKENDS {
        let ctx = context(backend);
        for mode in [RenderMode::Final, RenderMode::Physical] {
            let (exact, cube_exact) = render(&ctx, scene(false, mode));
            let (mesh, cube_mesh) = render(&ctx, scene(true, mode));
            assert_eq!(cube_exact.len(), cube_mesh.len());
            // What the knob changes: the other bubbles in the faces.
            let texels = cube_exact
                .iter()
                .zip(&cube_mesh)
                .filter(|(a, b)| (*a - *b).abs() > 1e-3 * a.abs().max(1.0))
                .count();
            let finite = cube_mesh.iter().all(|v| v.is_finite());
            let pixels = (exact.width() * exact.height()) as usize;
            let (off, worst) = differing(&exact, &mesh, 4);
            println!(
                "bubbles in faces as meshes {backend:?} {mode:?}: {texels} of {} cube values \
                 change; the image {off} of {pixels} px more than 4 levels off (largest {worst})",
                cube_exact.len()
            );
            assert!(
                finite,
                "{backend:?} {mode:?}: a NaN or infinity in a cube face"
            );
            assert!(
                texels > cube_exact.len() / 1000,
                "{backend:?} {mode:?}: the faces must show the other bubbles differently \
                 ({texels} values change)"
            );
            // Seen in a reflection through a film that reflects a few per cent, the
            // difference between the wobbled mesh and the exact surface stays small.
            assert!(
                off <= pixels / 500 && worst <= 32,
                "{backend:?} {mode:?}: {off} px off (largest {worst})"
            );
            assert_eq!(ctx.gl_error_count(), 0, "{backend:?} {mode:?}");
        }
    }
}

#[test]
fn a_mode_switch_gives_the_faces_a_program_for_the_new_mode() {
    for backend in BACKENDS {
        let ctx = context(backend);
        // Three frames in the final mode, then three in the physical one…
        let mut switched = BubblesApp::new(&ctx, scene(true, RenderMode::Final)).unwrap();
        let before = switched.simulate(3, 2.95).unwrap();
        switched.set_mode(RenderMode::Physical).unwrap();
        let after = switched.simulate(3, 3.0).unwrap();
        // … against three frames in the physical mode from the start.
        let (fresh, _) = render(&ctx, scene(true, RenderMode::Physical));
        let pixels = (fresh.width() * fresh.height()) as usize;
        let (off, worst) = differing(&fresh, &after, 4);
        let (modes_differ, _) = differing(&before, &after, 4);
        println!(
            "mode switch {backend:?}: {off} of {pixels} px more than 4 levels off a fresh \
             physical run (largest {worst}); the final mode's image differs in {modes_differ}"
        );
        assert!(
            modes_differ > pixels / 50,
            "{backend:?}: the modes must differ"
        );
        // Only what the other bubbles' maps kept from the final mode's frames (seen
        // through two or more films) may differ.
        assert!(
            off <= pixels / 500 && worst <= 32,
            "{backend:?}: {off} px off (largest {worst})"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

/// The map's alpha keeps what still shows through the bubbles drawn over a face (the
/// physical film's mean transmittance, multiplied wall by wall). A bubble drawn into a
/// face as its mesh is one draw that shades its far wall behind its near one
/// (`bubble.fs`, `far_wall`): over the texels the other bubbles cover, what they take
/// from the background must be what the exact surface's two draws take — a near wall
/// alone would take about half.
#[test]
fn a_bubble_in_a_face_is_both_its_walls_in_one_draw() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let (_, exact) = render(&ctx, scene(false, RenderMode::Physical));
        let (_, mesh) = render(&ctx, scene(true, RenderMode::Physical));
        // Opacity (1 - alpha) summed where either draw covered the texel.
        let (mut covered, mut taken_exact, mut taken_mesh) = (0, 0.0f64, 0.0f64);
        for (e, m) in exact.chunks(4).zip(mesh.chunks(4)) {
            if e[3] < 0.999 || m[3] < 0.999 {
                covered += 1;
                taken_exact += 1.0 - e[3] as f64;
                taken_mesh += 1.0 - m[3] as f64;
            }
        }
        let ratio = taken_mesh / taken_exact;
        println!(
            "both walls in one draw {backend:?}: {covered} texels covered by other bubbles; \
             opacity taken, one draw / two draws of the exact surface: {ratio:.3}"
        );
        assert!(
            covered > 100,
            "{backend:?}: the faces must see other bubbles ({covered})"
        );
        assert!(
            (0.85..1.15).contains(&ratio),
            "{backend:?}: one draw takes {ratio:.3}x the two draws' opacity"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
