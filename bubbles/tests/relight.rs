//! Re-light instead of re-render (`[reflections.freshness] relight`): a probe keeps its G-buffer
//! and light accumulation, and a face whose geometry did not change is re-lit (a light
//! that reaches it changed) or only re-composited (only the bubbles drawn after the
//! composite changed). Twin apps run the same frames, one re-lighting and one
//! capturing every due face in full: every cube face and every image bit-identical, on
//! both backends, and the counts show which faces skipped their G-buffer pass.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::{FaceSize, Freshness, ReflectionSettings};
use bubbles::render::app::{BubblesApp, FrameStats};
use bubbles::render::mode::RenderMode;
use framework::render::CaptureMode;
use framework::scene::Light;
use framework::{HeadlessContext, NodeId};
use glam::Vec3;
use integration_tests::{context, BACKENDS};

/// Two still bubbles that reflect each other in the still courtyard; every face that is
/// not valid is due every frame, captured layered.
fn scene(relight: bool) -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (160, 90);
    s.render.mode = RenderMode::Final;
    s.render.reflect_bubbles = true;
    s.animated = false;
    s.bubbles.truncate(2);
    for b in &mut s.bubbles {
        b.drift = Vec3::ZERO;
    }
    s.reflections = ReflectionSettings {
        faces: FaceSize::Fixed(32),
        freshness: Freshness::Invalidation { relight },
        capture: CaptureMode::Layered,
        ..Default::default()
    };
    s
}

/// One frame's world: the time (the bubbles wobble), the lamp's offset from bubble 0
/// and its intensity, the red ball's offset from bubble 0.
#[derive(Clone, Copy)]
struct Frame {
    time: f64,
    lamp: Vec3,
    intensity: f32,
    ball: Vec3,
}

struct Twin {
    app: BubblesApp,
    lamp: NodeId,
}

impl Twin {
    fn new(ctx: &HeadlessContext, relight: bool) -> Self {
        let mut app = BubblesApp::new(ctx, scene(relight)).unwrap();
        let world = app.world_mut();
        let root = world.root();
        let light = Light {
            color: Vec3::new(1.0, 0.8, 0.6),
            intensity: 4.0,
            radius: 1.5,
        };
        let lamp = world.add_light("test lamp", root, light);
        Twin { app, lamp }
    }

    /// Renders `f`; the frame's counts, every cube face's pixels and the image.
    fn render(&mut self, f: Frame) -> (FrameStats, Vec<f32>, image::RgbaImage) {
        self.app.set_time(f.time);
        let world = self.app.world_mut();
        let centre = world.world_position(world.find("bubble 0").unwrap());
        // Just above the floor, which it lights (the world is placed relative to the eye).
        let floor = world.world_position(world.find("floor").expect("the courtyard's floor"));
        let lamp = Vec3::new(centre.x + f.lamp.x, floor.y + 0.4, centre.z + f.lamp.z);
        world.transform_mut(self.lamp).set_translation(lamp);
        world.light_mut(self.lamp).unwrap().intensity = f.intensity;
        let ball = world.find("red ball").expect("the courtyard's red ball");
        let parent = world.world_position(ball) - world.node(ball).transform().translation;
        world
            .transform_mut(ball)
            .set_translation(centre + f.ball - parent);
        let image = self.app.render_image().unwrap();
        (self.app.stats(), self.app.cube_pixels().unwrap(), image)
    }
}

#[test]
fn relit_and_recomposited_faces_match_full_captures_without_their_geometry_pass() {
    // The lamp (range 1.5) on the floor six units out from bubble 0; the ball far
    // below the floor, then five units along +x of bubble 0.
    let (east, north) = (Vec3::new(6.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -6.0));
    let away = Vec3::new(0.0, -40.0, 0.0);
    let frame = |time, lamp, intensity, ball| Frame {
        time,
        lamp,
        intensity,
        ball,
    };
    let frames = [
        frame(3.0, east, 4.0, away),               // first: every face in full
        frame(3.0, east, 4.0, away),               // nothing but the bubbles
        frame(3.0, east, 9.0, away),               // the lamp brighter
        frame(3.0, north, 9.0, away),              // the lamp moved
        frame(3.25, north, 9.0, away),             // the bubbles wobbled
        frame(3.25, north, 9.0, east * 5.0 / 6.0), // the ball moved into view
    ];
    for backend in BACKENDS {
        let ctx = context(backend);
        let (mut kept, mut full) = (Twin::new(&ctx, true), Twin::new(&ctx, false));
        let mut counts = Vec::new();
        let mut cubes = Vec::new();
        for (k, &f) in frames.iter().enumerate() {
            let (s, cube, image) = kept.render(f);
            cubes.push(cube.clone());
            let (t, cube_full, image_full) = full.render(f);
            counts.push((
                s.cube_faces,
                s.faces_geometry,
                s.faces_relit,
                s.faces_recomposited,
            ));
            assert_eq!(
                s.cube_faces, t.cube_faces,
                "{backend:?} frame {k}: same faces due"
            );
            assert_eq!(
                t.faces_geometry, t.cube_faces,
                "{backend:?} frame {k}: without relight every face has its G-buffer pass"
            );
            assert!(
                cube == cube_full,
                "{backend:?} frame {k}: a kept G-buffer must give the full capture's faces"
            );
            assert!(
                image == image_full,
                "{backend:?} frame {k}: and the same image"
            );
        }
        println!(
            "relight {backend:?}: per frame (faces, with a G-buffer pass, re-lit, re-composited) \
             {counts:?}"
        );
        // The test sees what it claims: the lamp's changes show in the maps.
        assert!(
            cubes[2] != cubes[1] && cubes[3] != cubes[2],
            "{backend:?}: the lamp lights nothing seen"
        );
        let geometry = |k: usize| counts[k].1;
        assert_eq!(
            counts[0].1,
            counts[0].0 / 2,
            "{backend:?}: the first frame fills each map, then composites the bubbles in"
        );
        for k in 1..5 {
            assert_eq!(
                geometry(k),
                0,
                "{backend:?} frame {k}: no geometry changed: {counts:?}"
            );
        }
        assert!(
            counts[1].3 > 0 && counts[1].2 == 0,
            "{backend:?}: bubbles alone: re-composited: {counts:?}"
        );
        assert!(
            counts[2].2 >= 2,
            "{backend:?}: the brighter lamp re-lights a face of each probe: {counts:?}"
        );
        assert!(
            counts[3].2 >= 4,
            "{backend:?}: the moved lamp re-lights where it left and where it went: {counts:?}"
        );
        assert!(
            counts[4].3 > 0 && counts[4].2 == 0,
            "{backend:?}: wobbling bubbles: re-composited: {counts:?}"
        );
        assert!(
            geometry(5) > 0 && geometry(5) < counts[5].0,
            "{backend:?}: the ball's faces in full, the rest kept: {counts:?}"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}
