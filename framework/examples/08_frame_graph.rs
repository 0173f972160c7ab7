//! Lesson 8 — the frame graph: a frame declared as passes, culled, then run.
//!
//! `cargo run --release -p framework --example 08_frame_graph -- --out graph.png`
//!
//! New here: [`FrameGraph`]. Each pass says what it reads and what it writes (typed
//! handles: a `Handle<GBuffer>` cannot be handed to a pass that wants `Handle<Hdr>`),
//! and gives a closure that draws. Compiling the graph walks back from what the frame
//! presents: a pass runs only when something that is presented needs what it writes,
//! and it is not up to date. Here lesson 4's frame is declared with two passes more — a
//! view of the normals that nothing presents, and a probe whose map is still valid — and
//! the report says what ran and why the others did not. This is how the bubbles' frame
//! skips a capture whose faces are valid, or reflections in a mode that samples none (`bubbles/src/render/app/frame.rs`).

mod common;

use clap::Parser;
use common::little_scene::LittleScene;
use common::{exit_on_error, Args};
use framework::render::frame_graph::kinds::{GBuffer, Hdr, Output, Reflection};
use framework::render::{ClearAction, FrameGraph, FrameTargets, Views};
use framework::{CameraView, DeferredRenderer, RenderTarget, Renderer, World};
use std::rc::Rc;

fn main() {
    env_logger::init();
    exit_on_error(run(Args::parse()));
}

/// What the passes draw with: the context every execute closure receives.
struct Frame {
    renderer: Renderer,
    deferred: DeferredRenderer,
    world: World,
    view: CameraView,
    targets: Rc<FrameTargets>,
    image: RenderTarget,
}

type Graph = FrameGraph<'static, Frame, framework::Error>;

fn run(args: Args) -> framework::Result<()> {
    let (out, context) = common::start(&args)?;
    let gl = context.gl();
    let mut scene = LittleScene::new(gl, args.aspect())?;
    scene.update(2.0);
    let view = CameraView::from_camera(&scene.world, scene.camera).expect("a camera node");
    let mut deferred = DeferredRenderer::new(gl, &framework::shader_dir())?;
    let targets = deferred.frame(args.width, args.height)?;
    targets.ensure_hdr()?;
    let lights = deferred.visible_lights(&scene.world, Views::One(&view), args.size());
    let mut frame = Frame {
        renderer: Renderer::new(&context)?,
        deferred,
        world: scene.world,
        view,
        targets,
        image: common::image_target(gl, args.size(), false)?,
    };

    // Declare: each pass's setup names what it reads and writes; nothing is drawn yet.
    let mut g = Graph::new();
    let scene_data = g.import::<framework::render::frame_graph::kinds::Scene>("scene");
    let gbuffer = g.add_pass(
        "gbuffer",
        |b| {
            b.read(scene_data);
            b.create::<GBuffer>("gbuffer")
        },
        |f: &mut Frame| {
            let views = Views::One(&f.view);
            f.deferred
                .gbuffer_pass(&mut f.renderer, &f.world, views, &[], &f.targets)
        },
    );
    // A view of the normals for debugging: nothing presents it, so it is culled.
    g.add_pass(
        "normals view",
        |b| {
            b.read(gbuffer);
            b.create::<Output>("normals")
        },
        |_: &mut Frame| unreachable!("culled: nothing reads its output"),
    );
    // A probe whose map is still valid: its output from an earlier frame stands.
    let probe = g.add_pass(
        "sky probe",
        |b| {
            b.read(scene_data);
            b.up_to_date();
            b.create::<Reflection>("sky map")
        },
        |_: &mut Frame| unreachable!("culled: up to date"),
    );
    let hdr = g.add_pass(
        "composite",
        |b| {
            b.read(gbuffer);
            b.create::<Hdr>("hdr")
        },
        move |f: &mut Frame| {
            let views = Views::One(&f.view);
            let out = f.targets.ensure_hdr()?;
            f.deferred
                .composite_pass(&mut f.renderer, views, &f.targets, &lights, out)
        },
    );
    g.add_pass(
        "tonemap",
        |b| {
            b.read(hdr);
            b.read(probe);
            let image = b.create::<Output>("image");
            b.present(image)
        },
        |f: &mut Frame| {
            f.renderer.begin_pass(&f.image, ClearAction::LOAD);
            let hdr = f.targets.hdr().color_texture(0).expect("an HDR colour");
            f.deferred.tonemap(&mut f.renderer, hdr)?;
            f.renderer.end_pass();
            Ok(())
        },
    );

    // Cull and run: the report is written by the run itself.
    let report = g.execute(&mut frame)?;
    println!("ran: {}", report.ran.join(", "));
    for (name, why) in &report.skipped {
        println!("culled: {name} ({why:?})");
    }
    common::finish(&out, &frame.image, &context)
}
