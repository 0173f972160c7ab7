//! Scene files: TOML with the schema below. Every field is optional; missing ones take
//! the defaults shown. Unknown keys and invalid values are errors that name the file,
//! line, column and field.
//!
//! ```toml
//! [render]
//! width = 640              # pixels, 1 ..= 16384
//! height = 360
//! mode = "final"           # radial | noise | cubemap | final | underwater | physical
//! time = 4.0               # seconds; the last rendered frame is at this time
//! frames = 1               # frames simulated (1/60 s apart), ending at `time`
//! noise = "webgl-noise"    # webgl-noise | mcewan2011
//! cube_size = 128          # cube-map face size of each bubble's reflection
//! exposure = 1.0
//! reflect_bubbles = true   # whether captures include the other bubbles
//! world_offset = [0, 0, 0] # moves the whole scene (tests precision far from the origin)
//! memory_budget = "2GiB"   # GPU memory the frame may plan to use (KiB, MiB or GiB)
//! antialias = "fxaa"       # none | fxaa (default: fxaa in the window, none headless)
//!
//! [reflections]            # how the cube maps are kept up to date: a preset and the
//! preset = "every-frame"   # sub-tables that change it (every key: reflection_keys.rs)
//!
//! [environment]
//! courtyard = true         # the framework's demo environment
//! animated = true          # its objects and lights move
//! movers = 0               # extra moving objects in the courtyard (0 ..= 256)
//! lamps = 0                # extra moving coloured lights (0 ..= 256)
//! hdri = "sky.hdr"         # an equirectangular Radiance HDR panorama as the sky, relative
//!                          # to this file (none: the procedural sky)
//! rotation_deg = 0.0       # the panorama turned about +Y
//! exposure = 0.0           # its radiance × 2^exposure (−20 ..= 20)
//! intensity = 1.0          # … × intensity (> 0)
//!
//! [camera]
//! position = [0.0, 1.9, 6.8]
//! target = [0.0, 1.7, 0.0]
//! fov_y_deg = 55.0         # 1 ..= 170
//! near = 0.05
//! far = 100.0
//!
//! [[light]]                # extra point lights (the courtyard has its own)
//! position = [0.0, 3.0, 0.0]
//! color = [1.0, 1.0, 1.0]
//! intensity = 10.0
//! radius = 10.0
//!
//! [[model]]                # an OBJ or glTF 2.0 (.gltf, .glb) model (any number)
//! path = "ogre.obj"        # relative to this file
//! position = [0.0, 0.0, 0.0]
//! rotation_deg = [0.0, 0.0, 0.0]  # about x, then y, then z
//! scale = 1.0              # > 0
//! color = [0.8, 0.8, 0.8]  # where the file's material gives none
//! variant = "beach"        # glTF: a KHR_materials_variants variant
//!
//! [[bubble]]
//! center = [0.0, 1.6, 0.0]
//! radius = 0.7             # scene units, > 0
//! wobble_amplitude = 0.04  # fraction of the radius, 0 ..= 10; above 0.5 it is clamped
//!                          # to 0.5 (a deeper dent would turn the sphere inside out)
//! wobble_frequency = 1.3   # noise frequency on the unit sphere
//! wobble_speed = 1.7       # radians per second
//! drift = [0.15, 0.25, 0.15]  # amplitude of the floating motion, scene units
//! noise_weight = 0.45      # weight of the noise colour against the radial colour
//! seed = 0                 # noise seed (default: the bubble's index)
//! film = { top_nm = 180, bottom_nm = 900, swirl = 0.35, drain_s = 120 }
//!                          # the physical mode's draining film (render/film.rs): new
//!                          # thickness at top and bottom (0 ..= 1500 nm), swirl depth
//!                          # (0 ..= 1), drainage time scale (s, > 0); each optional
//!
//! [bubbles]                # many bubbles without listing each, after the [[bubble]]s
//! count = 40               # 1 ..= 100 000, listed ones included
//! seed = 0                 # another seed, another arrangement (0 ..= 2³² − 1)
//! region_min = [-3.5, 0.6, -3.0]  # the box the centres lie in (default: the courtyard's
//! region_max = [3.5, 3.4, 3.0]    # middle, as the bench's seeded scene)
//! radius = [0.25, 0.8]     # smallest and largest radius; the rest are [[bubble]] defaults
//! ```
//!
//! The sections are checked field by field in this order (`sections.rs`,
//! `reflection_keys.rs`); what they become is `types.rs`; the tests are `tests.rs` and
//! `bubbles/tests/bad_input.rs`.

use std::path::Path;

pub use crate::render::bubble::MAX_WOBBLE;
pub use framework::content_budget::MAX_FILE_LIGHTS;

/// Files larger than this are refused (the read stops one byte past it).
pub const MAX_SCENE_BYTES: u64 = 1 << 20;
mod checker;
mod checks;
mod messages;
mod reflection_keys;
pub mod scatter;
mod sections;
mod spec;
mod types;
pub mod write;

use checker::Checker;
pub use checks::{check_integer, check_number, limits, parse_memory_size, short_number};
use messages::{field_at, shorten_quoted, table_at, with_suggestion};
use reflection_keys::reflection_settings;
use spec::FileSpec;
pub use types::{
    BubbleSettings, CameraSettings, Hdri, LightSettings, ModelSettings, RenderSettings, Scene,
    SceneError,
};

/// Parses and validates a scene from `text`; `file` is used in messages.
pub fn parse(text: &str, file: &Path) -> Result<Scene, SceneError> {
    let c = Checker { file, text };
    let spec: FileSpec = toml::from_str(text).map_err(|e| {
        let at = e.span().map(|s| s.start);
        let mut message = shorten_quoted(&with_suggestion(e.message().trim()));
        if let Some(field) = at.and_then(|o| field_at(text, o)) {
            if !message.contains(&field) {
                message = format!("{field}: {message}");
            }
        } else if let (Some(table), Some(missing)) = (
            at.and_then(|o| table_at(text, o)),
            e.message().strip_prefix("missing field `"),
        ) {
            // serde points a missing field at its table's header: name it in full.
            let name = missing.split('`').next().unwrap_or_default();
            message = format!(
                "{table}.{}: {message}",
                framework::input_file::excerpt(name)
            );
        }
        c.error_at(at, message)
    })?;
    let render_spec = spec.render.unwrap_or_default();
    let camera = spec.camera.unwrap_or_default();
    let env = spec.environment.unwrap_or_default();
    let render = sections::render(&c, &render_spec)?;
    let reflections_from_file = spec.reflections.is_some();
    let reflections =
        reflection_settings(&c, spec.reflections.unwrap_or_default(), render.cube_size)?;
    let (bubbles, scatter) = sections::all_bubbles(&c, &spec.bubble, spec.bubbles.as_ref())?;
    Ok(Scene {
        reflections,
        reflections_from_file,
        mode_from_file: render_spec.mode.is_some(),
        file: file.to_path_buf(),
        render,
        hdri: sections::hdri(&c, &env)?,
        models: sections::models(&c, &spec.model)?,
        courtyard: env.courtyard.unwrap_or(true),
        animated: env.animated.unwrap_or(true),
        extras: sections::extras(&c, &env)?,
        camera: sections::camera(&c, &camera)?,
        lights: sections::lights(&c, &spec.light)?,
        bubbles,
        scatter,
    })
}

/// Reads, parses and validates a scene file. Refuses anything that is not a regular
/// file (a FIFO or device could block or never end), files over [`MAX_SCENE_BYTES`]
/// (whatever their reported size) and text that is not UTF-8.
pub fn load(path: &Path) -> Result<Scene, SceneError> {
    let fail = |message: String| SceneError {
        file: path.to_path_buf(),
        line: 0,
        column: 0,
        message,
    };
    let bytes =
        framework::input_file::read_bounded(path, MAX_SCENE_BYTES, "scene files").map_err(|e| {
            match e {
                framework::Error::Input { reason, .. } => fail(reason),
                other => fail(other.to_string()),
            }
        })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let offset = e.utf8_error().valid_up_to();
        let text = String::from_utf8_lossy(&e.as_bytes()[..offset]).into_owned();
        Checker {
            file: path,
            text: &text,
        }
        .error_at(Some(offset), "not UTF-8 text".into())
    })?;
    parse(&text, path)
}

/// The shipped default scene, `assets/scenes/default.toml`: the embedded copy, or the
/// file in the asset folder that replaces it.
pub fn load_default() -> Result<Scene, SceneError> {
    const REL: &str = "scenes/default.toml";
    match crate::cli::assets::on_disk(REL) {
        Some(path) => load(&path),
        None => parse(
            crate::cli::assets::DEFAULT_SCENE,
            &crate::cli::assets::embedded_name(REL),
        ),
    }
}

/// The benchmark's busy scene, `assets/scenes/bench-busy.toml` (embedded, or the file in
/// the asset folder that replaces it).
pub fn load_busy() -> Result<Scene, SceneError> {
    const REL: &str = "scenes/bench-busy.toml";
    match crate::cli::assets::on_disk(REL) {
        Some(path) => load(&path),
        None => parse(
            crate::cli::assets::BUSY_SCENE,
            &crate::cli::assets::embedded_name(REL),
        ),
    }
}

#[cfg(test)]
mod tests;
