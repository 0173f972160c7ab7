//! Invalidate instead of expire (`[reflections.freshness] invalidation`): a face is captured again
//! only when something it sees changed. Counted in cube faces captured per frame, and
//! the images compared with captures of every face every frame, on both backends.

use bubbles::cli::scene::{self, Scene};
use bubbles::reflections::settings::{FaceSize, Freshness, ReflectionSettings};
use bubbles::render::app::BubblesApp;
use bubbles::render::mode::RenderMode;
use framework::HeadlessContext;
use glam::Vec3;
use integration_tests::{context, BACKENDS};

/// One still bubble in the still courtyard; every face due every frame unless valid.
fn still_scene(invalidation: bool) -> Scene {
    let mut s = scene::load_default().unwrap();
    (s.render.width, s.render.height) = (160, 90);
    s.render.mode = RenderMode::Final;
    s.animated = false;
    s.bubbles.truncate(1);
    s.bubbles[0].drift = Vec3::ZERO;
    s.reflections = ReflectionSettings {
        faces: FaceSize::Fixed(32),
        freshness: match invalidation {
            true => Freshness::Invalidation { relight: false },
            false => Freshness::Expiry,
        },
        ..Default::default()
    };
    s
}

/// Puts the courtyard's red ball `offset` from the bubble's centre (after `set_time`,
/// which puts it back on its orbit).
fn place_ball(app: &mut BubblesApp, offset: Vec3) {
    let world = app.world_mut();
    let ball = world.find("red ball").expect("the courtyard's red ball");
    let bubble = world.find("bubble 0").expect("the bubble");
    let want = world.world_position(bubble) + offset;
    let local = world.node(ball).transform().translation;
    let parent_offset = world.world_position(ball) - local;
    world
        .transform_mut(ball)
        .set_translation(want - parent_offset);
}

/// Renders frames at `time`, the ball at each of `offsets` in turn; the faces captured
/// in each frame and the last image.
fn run(
    ctx: &HeadlessContext,
    invalidation: bool,
    offsets: &[Vec3],
) -> (Vec<u32>, image::RgbaImage) {
    let mut app = BubblesApp::new(ctx, still_scene(invalidation)).unwrap();
    let mut faces = Vec::new();
    let mut image = None;
    for &offset in offsets {
        app.set_time(3.0);
        place_ball(&mut app, offset);
        image = Some(app.render_image().unwrap());
        faces.push(app.stats().cube_faces);
    }
    (faces, image.unwrap())
}

#[test]
fn only_the_faces_a_moved_object_enters_or_leaves_are_captured_again() {
    // Five units along +x (the +x face alone sees it: 3.5 units outside the other
    // faces' side planes, radius 0.6), then along -z: +x loses it, -z gains it.
    let (east, north) = (Vec3::new(5.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -5.0));
    let offsets = [east, east, east, north, north, east];
    for backend in BACKENDS {
        let ctx = context(backend);
        let (faces, image) = run(&ctx, true, &offsets);
        println!("invalidation {backend:?}: faces per frame {faces:?}");
        assert_eq!(
            faces,
            vec![12, 0, 0, 2, 0, 2],
            "{backend:?}: first the whole map (a fill without bubbles, then with them), then \
             only +x and -z as the ball moves between them"
        );
        // A fresh app captures every face of the last frame's world.
        let (_, fresh) = run(&ctx, false, &offsets[offsets.len() - 1..]);
        assert!(
            image == fresh,
            "{backend:?}: kept faces must show what a capture now would"
        );
        assert_eq!(ctx.gl_error_count(), 0, "{backend:?}");
    }
}

#[test]
fn a_still_scene_captures_each_face_once_and_a_changed_mode_captures_again() {
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, still_scene(true)).unwrap();
        let mut faces = Vec::new();
        for k in 0..4 {
            // The bubble wobbles (it is left out of its own map): nothing it sees moves.
            app.set_time(3.0 + k as f64 * 0.25);
            app.render_image().unwrap();
            faces.push(app.stats().cube_faces);
        }
        app.set_mode(RenderMode::Physical).unwrap();
        app.render_image().unwrap();
        faces.push(app.stats().cube_faces);
        assert_eq!(
            faces,
            vec![12, 0, 0, 0, 6],
            "{backend:?}: the first frame fills the map, then captures it with the bubbles"
        );
    }
}

#[test]
fn a_light_invalidates_the_faces_its_range_reaches_and_nothing_else() {
    use framework::scene::Light;
    for backend in BACKENDS {
        let ctx = context(backend);
        let mut app = BubblesApp::new(&ctx, still_scene(true)).unwrap();
        let lamp = {
            let world = app.world_mut();
            let root = world.root();
            let light = Light {
                color: Vec3::new(1.0, 0.8, 0.6),
                intensity: 4.0,
                radius: 1.0,
            };
            world.add_light("test lamp", root, light)
        };
        // Six units from the bubble, range 1: inside one face's frustum only.
        let place = |app: &mut BubblesApp, offset: Vec3, intensity: f32| {
            let world = app.world_mut();
            let at = world.world_position(world.find("bubble 0").unwrap()) + offset;
            world.transform_mut(lamp).set_translation(at);
            world.light_mut(lamp).unwrap().intensity = intensity;
        };
        let (east, north) = (Vec3::new(6.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -6.0));
        let mut faces = Vec::new();
        for (offset, intensity) in [
            (east, 4.0),
            (east, 4.0),
            (north, 4.0),
            (north, 9.0),
            (north, 9.0),
        ] {
            app.set_time(3.0);
            place(&mut app, offset, intensity);
            app.render_image().unwrap();
            faces.push(app.stats().cube_faces);
        }
        println!("invalidation by a light {backend:?}: faces per frame {faces:?}");
        assert_eq!(
            faces,
            vec![12, 0, 2, 1, 0],
            "{backend:?}: moved from +x to -z: those two faces; brighter at -z: that face"
        );
    }
}
