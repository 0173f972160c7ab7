//! Building a [`BubblesApp`] from its scene, step by step and in this order: check
//! that it fits (the driver's limits, the memory budget); build the stage (the
//! courtyard, the models, the lights, the camera); fit the settings to the driver and
//! the world, so that the app holds only what runs; load the GPU side and the bubbles'
//! program; add the bubbles; make their probes.

use super::draw::{new_capture, set_lookup_maps};
use super::models;
use super::parts::{BubbleSet, Gpu, Stage};
use super::{
    film_table_texture, load_bubble_program, load_shipped_gradient, load_wobble_program,
    BubblePipelines, BubbleVariant, Sidedness, BUBBLE_PASS,
};
use crate::cli::scene::Scene;
use crate::reflections::lamp_history::LampHistory;
use crate::reflections::probe::Probe;
use crate::reflections::settings::{Freshness, MAX_CORRECTED_LAMPS};
use crate::reflections::state::Reflections;
use crate::render::bubble::Bubble;
use crate::render::look::Look;
use crate::render::memory::{self, MemoryEstimate};
use crate::render::tessellation::{Tessellations, DEFAULT_LOD};
use crate::Error;
use courtyard::Courtyard;
use framework::content_budget::{ContentBudget, ContentLimits};
use framework::image_io::HdrImage;
use framework::render::CaptureMode;
use framework::scene::Light;
use framework::{
    Camera, Capabilities, DeferredRenderer, Geometry, GlContext, Renderer, SourceDir, World,
};
use glam::{DVec3, Vec3};
use std::rc::Rc;

/// Refuses a scene the driver cannot hold or the memory budget does not cover, before
/// anything is allocated; returns the estimate so far (the frame's targets and maps)
/// and the decoded panorama (its size is part of the estimate).
pub(super) fn planned_memory(
    context: &GlContext,
    scene: &Scene,
) -> Result<(MemoryEstimate, Option<HdrImage>), Error> {
    memory::check_limits(scene, context.caps())?;
    let probe_count = crate::reflections::settings::share_groups(
        &scene.bubbles.iter().map(|b| b.center).collect::<Vec<_>>(),
        scene.reflections.share_distance,
    )
    .len();
    let layered = scene.reflections.capture == CaptureMode::Layered;
    let panorama = match &scene.hdri {
        Some(hdri) => Some(framework::image_io::load_hdr_panorama(&hdri.path)?),
        None => None,
    };
    let mut estimate = MemoryEstimate::first_frame(scene, probe_count, layered);
    if let Some(p) = &panorama {
        estimate = estimate.with_environment(p.width, p.height);
    }
    let estimate = estimate.with_image_lighting(scene);
    estimate.check(scene.render.memory_budget, &scene.file)?;
    Ok((estimate, panorama))
}

/// The world with the courtyard, the models (charged against what the frame leaves of
/// the budget, and added to `estimate`), the scene's lights and the camera.
pub(super) fn stage(
    context: &GlContext,
    scene: &Scene,
    shader_dir: &SourceDir,
    estimate: &mut MemoryEstimate,
) -> Result<Stage, Error> {
    let gl = context.gl();
    let mut world = World::new();
    let root = world.root();
    let offset = DVec3::from_array(scene.render.world_offset);
    let environment_root = world.add_group("courtyard origin", root);
    let environment = match scene.courtyard {
        true => Some(Courtyard::build_with(
            gl,
            &mut world,
            environment_root,
            shader_dir,
            scene.extras,
        )?),
        false => None,
    };
    let mut content = ContentBudget::with_spent(scene.render.memory_budget, estimate.total())
        .with_limits(ContentLimits::of(context.caps()));
    models::add_models(
        gl,
        &mut world,
        environment_root,
        shader_dir,
        &scene.models,
        &mut content,
        scene.lights.len(),
    )?;
    estimate.add_content(&content);
    let mut lights = Vec::new();
    for (i, l) in scene.lights.iter().enumerate() {
        let light = Light {
            color: l.color,
            intensity: l.intensity,
            radius: l.radius,
        };
        let id = world.add_light(&format!("scene light {i}"), root, light);
        lights.push((id, offset + l.position.as_dvec3()));
    }
    let c = scene.camera;
    let (w, h) = (scene.render.width, scene.render.height);
    let camera = Camera::perspective(c.fov_y_deg.to_radians(), w as f32 / h as f32, c.near, c.far);
    let camera = world.add_camera("camera", root, camera);
    let up = if (c.target - c.position).normalize().y.abs() > 0.999 {
        Vec3::Z
    } else {
        Vec3::Y
    };
    // The camera node stays at the origin; the eye lives in f64 (`eye`).
    world
        .transform_mut(camera)
        .look_at(c.target - c.position, up);
    Ok(Stage {
        time: scene.render.time,
        world,
        environment,
        environment_root,
        lights,
        camera,
        eye: offset + c.position.as_dvec3(),
        frame_index: 0,
    })
}

/// Turns off what the driver or the world cannot run, and says so: the lamp correction
/// past its table's lights (and in a world without lights, where it has nothing to do),
/// layered capture (and with it re-lighting, whose kept G-buffers are layered) without
/// `GL_ARB_shader_viewport_layer_array`. The app then holds the settings in effect:
/// what it reports is what runs.
pub(super) fn fit_settings_to(scene: &mut Scene, world: &World, caps: &Capabilities) {
    let file = scene.file.display().to_string();
    let r = &mut scene.reflections;
    let lights = world.lights().count();
    if r.corrections.lamps && lights == 0 {
        // Nothing to correct, and its lookup maps would cost every capture (a light
        // added later through the API is not corrected, as past the table's lights).
        log::info!("{file}: no lights: stale maps need no lamp correction");
        r.corrections.lamps = false;
    }
    if r.corrections.lamps && lights > MAX_CORRECTED_LAMPS {
        log::warn!(
            "{file}: {lights} lights, more than the {MAX_CORRECTED_LAMPS} the lamp correction \
             takes: stale maps are not corrected for them"
        );
        r.corrections.lamps = false;
    }
    if r.capture == CaptureMode::Layered && !caps.viewport_layer_array {
        log::warn!(
            "{file}: layered capture needs GL_ARB_shader_viewport_layer_array, which {} lacks; \
             capturing cube maps in six passes (the same image)",
            caps.renderer
        );
        r.capture = CaptureMode::SixPasses;
        if r.relights() {
            r.freshness = Freshness::Invalidation { relight: false };
        }
    }
}

/// The renderer and the deferred pipeline, with the panorama as the environment.
pub(super) fn gpu(
    context: &GlContext,
    scene: &Scene,
    shader_dir: SourceDir,
    panorama: Option<&HdrImage>,
) -> Result<Gpu, Error> {
    let gl = context.gl();
    let mut renderer = Renderer::new(context)?;
    let mut deferred = DeferredRenderer::new(gl, &shader_dir)?;
    deferred.exposure = scene.render.exposure;
    if let (Some(hdri), Some(image)) = (&scene.hdri, panorama) {
        use framework::render::environment;
        let panorama = Rc::new(environment::panorama_texture(gl, image)?);
        let size = environment::face_size_for(image.width);
        deferred.environment = Some(environment::environment_cube(
            &mut renderer,
            &shader_dir,
            &panorama,
            size,
            hdri.settings,
        )?);
    }
    // Models are metallic-roughness surfaces, lit by the environment (or the sky); a
    // scene without them keeps the G-buffer and the programs it had.
    if !scene.models.is_empty() {
        use framework::render::image_lighting::ImageLighting;
        let lighting = match &deferred.environment {
            Some(map) => ImageLighting::from_environment(&mut renderer, &shader_dir, map)?,
            None => ImageLighting::from_sky(&mut renderer, &shader_dir, &deferred.sky)?,
        };
        deferred.set_image_lighting(Some(Rc::new(lighting)));
    }
    Ok(Gpu {
        renderer,
        deferred,
        shader_dir,
    })
}

/// The bubble program with its textures and pipelines, and the sphere meshes (no
/// bubbles yet).
pub(super) fn bubble_set(
    gl: &framework::Gl,
    scene: &Scene,
    shader_dir: &SourceDir,
) -> Result<BubbleSet, Error> {
    let look = Look::default();
    let noise = scene.render.noise;
    let lamp_correction = scene.reflections.corrections.lamps;
    let program = Rc::new(load_bubble_program(
        gl,
        shader_dir,
        noise,
        &look,
        lamp_correction,
    )?);
    let gradient = Rc::new(load_shipped_gradient(gl)?);
    let film_table = Rc::new(film_table_texture(gl)?);
    program.set_uniform("Gradient", gradient.clone());
    program.set_uniform("FilmTable", film_table.clone());
    let variant = BubbleVariant::main_view(scene, scene.render.mode);
    Ok(BubbleSet {
        list: Vec::new(),
        meshes: Tessellations::new(gl)?,
        pipelines: BubblePipelines::new(&program, variant)?,
        lamps_unchanged: BubblePipelines::lamps_unchanged(&program, variant, lamp_correction)?,
        program,
        gradient,
        film_table,
        look,
        noise,
        mode: scene.render.mode,
        sidedness: Sidedness::TwoPass,
        forced_lod: None,
    })
}

/// Adds the scene's bubbles to `world`, each drawn with `set`'s pipeline and sampling
/// the probe of its group.
pub(super) fn add_bubbles(
    world: &mut World,
    scene: &Scene,
    set: &BubbleSet,
    groups: &[Vec<usize>],
) -> Vec<Bubble> {
    let mut probe_of = vec![0; scene.bubbles.len()];
    for (p, g) in groups.iter().enumerate() {
        for &i in g {
            probe_of[i] = p;
        }
    }
    let root = world.root();
    let mut bubbles = Vec::new();
    for (i, settings) in scene.bubbles.iter().enumerate() {
        let pipeline = set.pipelines.both_sides().clone();
        let mesh = set.meshes.mesh(DEFAULT_LOD).clone();
        let mut g = Geometry::new(mesh, BUBBLE_PASS, pipeline).with_bound_radius(1.5);
        g.uniforms
            .set("WobbleAmplitude", settings.wobble_amplitude)
            .set("WobbleFrequency", settings.wobble_frequency)
            .set("NoiseWeight", settings.noise_weight);
        let node = world.add_geometry(&format!("bubble {i}"), root, g);
        world
            .transform_mut(node)
            .set_scale(Vec3::splat(settings.radius));
        bubbles.push(Bubble::new(*settings, node, probe_of[i]));
    }
    bubbles
}

/// One probe per group of bubbles, each bubble pointed at its (empty) map; the lamp
/// history and the wobble program where the settings use them.
pub(super) fn reflections(
    scene: &Scene,
    world: &mut World,
    gpu: &mut Gpu,
    bubbles: &BubbleSet,
    groups: Vec<Vec<usize>>,
) -> Result<Reflections, Error> {
    let settings = &scene.reflections;
    let gl = gpu.renderer.gl().clone();
    let kind = (settings.relights(), settings.corrections.lamps);
    let mut probes = Vec::new();
    for members in groups {
        // Sized by screen: start small, and grow on first capture if needed.
        let size = settings.first_face();
        let capture = new_capture(&mut gpu.deferred, &mut gpu.renderer, size, kind)?;
        let nodes = members.iter().map(|&i| bubbles.list[i].node).collect();
        for &i in &members {
            if let Some(g) = world.geometry_mut(bubbles.list[i].node) {
                let map = capture.cube_map();
                g.uniforms.set("Reflection", map.clone());
                let maps = (map, capture.lookup_maps());
                set_lookup_maps(&mut g.uniforms, maps, None, kind.1);
            }
        }
        probes.push(Probe::new(members, nodes, capture));
    }
    let lamp_history = match kind.1 {
        true => Some(LampHistory::new()),
        false => None,
    };
    let wobble = match settings.face_bubbles_as_mesh() {
        true => Some(Rc::new(load_wobble_program(
            &gl,
            &gpu.shader_dir,
            scene.render.noise,
        )?)),
        false => None,
    };
    Ok(Reflections {
        probes,
        lamp_history,
        wobble,
        ..Default::default()
    })
}
