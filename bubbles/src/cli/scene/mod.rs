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
//! ```
//!
//! Over 400 lines because the schema above is the file's documentation and the loader
//! that checks it field by field follows it in the same order (its tests: `tests.rs`).

use crate::physics::noise::NoiseVariant;
use crate::reflections::settings::ReflectionSettings;
use crate::render::film::FilmSettings;
use crate::render::mode::RenderMode;
use framework::render::environment::EnvironmentSettings;
use framework::render::Antialias;
use glam::Vec3;
use std::path::{Path, PathBuf};

pub use crate::render::bubble::MAX_WOBBLE;
pub use framework::content_budget::MAX_FILE_LIGHTS;

/// Files larger than this are refused (the read stops one byte past it).
pub const MAX_SCENE_BYTES: u64 = 1 << 20;
mod checker;
mod checks;
mod messages;
mod reflection_keys;
mod spec;

use checker::{film_settings, Checker};
pub use checks::{check_integer, check_number, limits, parse_memory_size, short_number};
use messages::{field_at, shorten_quoted, table_at, with_suggestion};
use reflection_keys::reflection_settings;
use spec::FileSpec;

/// A scene-file error: where and what.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError {
    /// The file.
    pub file: PathBuf,
    /// 1-based line (0 if unknown).
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// What is wrong, naming the field.
    pub message: String,
}

impl std::fmt::Display for SceneError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self.line {
            0 => write!(f, "{}: {}", self.file.display(), self.message),
            _ => write!(
                f,
                "{}:{}:{}: {}",
                self.file.display(),
                self.line,
                self.column,
                self.message
            ),
        }
    }
}

impl std::error::Error for SceneError {}

/// Validated render settings.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderSettings {
    /// Image width.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// The render mode.
    pub mode: RenderMode,
    /// Time of the last frame, seconds.
    pub time: f64,
    /// Frames to simulate.
    pub frames: u32,
    /// The noise function.
    pub noise: NoiseVariant,
    /// Cube-map face size.
    pub cube_size: u32,
    /// Exposure before tone mapping.
    pub exposure: f32,
    /// Whether bubbles appear in each other's reflections.
    pub reflect_bubbles: bool,
    /// Where the whole scene is moved in the world (camera, lights, bubbles,
    /// courtyard); positions stay exact because rendering is camera-relative.
    pub world_offset: [f64; 3],
    /// The GPU memory, bytes, that the frame may plan to allocate (checked before any
    /// allocation; see `crate::render::memory`).
    pub memory_budget: u64,
    /// Anti-aliasing of the output; `None` when the file leaves it to the program (the
    /// window demo uses FXAA, headless rendering none, so figures and goldens are the
    /// port's).
    pub antialias: Option<Antialias>,
}

/// Validated camera settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraSettings {
    /// The eye.
    pub position: Vec3,
    /// The point looked at.
    pub target: Vec3,
    /// Vertical field of view, degrees.
    pub fov_y_deg: f32,
    /// Near plane.
    pub near: f32,
    /// Far plane.
    pub far: f32,
}

/// An extra point light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSettings {
    /// World position.
    pub position: Vec3,
    /// Linear RGB.
    pub color: Vec3,
    /// Scale on the colour.
    pub intensity: f32,
    /// Falloff radius.
    pub radius: f32,
}

/// One bubble.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BubbleSettings {
    /// Rest position of the centre.
    pub center: Vec3,
    /// Radius.
    pub radius: f32,
    /// Wobble amplitude, fraction of the radius.
    pub wobble_amplitude: f32,
    /// Wobble noise frequency.
    pub wobble_frequency: f32,
    /// Wobble phase speed, radians per second.
    pub wobble_speed: f32,
    /// Floating motion amplitude per axis.
    pub drift: Vec3,
    /// Weight of the noise colour component.
    pub noise_weight: f32,
    /// Noise seed.
    pub seed: u32,
    /// The physical mode's film.
    pub film: FilmSettings,
}

/// A model in the scene (`[[model]]`).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelSettings {
    /// The `.obj` file, resolved against the scene file's folder.
    pub path: PathBuf,
    /// Where its origin goes.
    pub position: Vec3,
    /// Euler angles, degrees, applied x then y then z.
    pub rotation_deg: Vec3,
    /// Uniform scale.
    pub scale: f32,
    /// Diffuse colour of parts without a material colour.
    pub color: Vec3,
    /// A glTF `KHR_materials_variants` variant to draw.
    pub variant: Option<String>,
}

/// An HDR panorama environment (`[environment] hdri = …`).
#[derive(Clone, Debug, PartialEq)]
pub struct Hdri {
    /// The `.hdr` file, resolved against the scene file's folder.
    pub path: PathBuf,
    /// Rotation, exposure, intensity.
    pub settings: EnvironmentSettings,
}

/// A whole validated scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Where it came from (for messages).
    pub file: PathBuf,
    /// Render settings.
    pub render: RenderSettings,
    /// Whether the courtyard is present.
    pub courtyard: bool,
    /// Whether the courtyard moves.
    pub animated: bool,
    /// Extra moving objects and lamps in the courtyard.
    pub extras: courtyard::Extras,
    /// An HDR panorama for the sky, and how it is placed.
    pub hdri: Option<Hdri>,
    /// Models placed in the scene.
    pub models: Vec<ModelSettings>,
    /// The camera.
    pub camera: CameraSettings,
    /// Extra lights.
    pub lights: Vec<LightSettings>,
    /// The bubbles.
    pub bubbles: Vec<BubbleSettings>,
    /// How reflections are kept up to date.
    pub reflections: ReflectionSettings,
    /// Whether the file had a `[reflections]` table (else the program picks: the demo
    /// uses the adaptive policy, headless rendering the report's scheme).
    pub reflections_from_file: bool,
    /// Whether the file set `render.mode` (else the program picks: the window demo
    /// starts in `physical`, headless rendering in `final`).
    pub mode_from_file: bool,
}

/// Positions and sizes beyond this are refused (far beyond any useful scene).
const COORDINATE_LIMIT: f64 = 1e7;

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
    let render = spec.render.unwrap_or_default();
    let render_mode_set = render.mode.is_some();
    let camera = spec.camera.unwrap_or_default();
    let env = spec.environment.unwrap_or_default();

    use limits::*;
    let memory_budget = match &render.memory_budget {
        Some(m) => parse_memory_size(m.get_ref()).map_err(|reason| {
            c.error_at(
                Some(m.span().start),
                format!("render.memory_budget: {reason}"),
            )
        })?,
        None => DEFAULT_MEMORY_BUDGET,
    };
    let extras_hi = courtyard::MAX_EXTRAS as i64;
    let extras = courtyard::Extras {
        movers: c.integer(&env.movers, "environment.movers", 0, 0, extras_hi)?,
        lamps: c.integer(&env.lamps, "environment.lamps", 0, 0, extras_hi)?,
    };
    let [size_lo, size_hi] = [IMAGE_SIZE.0, IMAGE_SIZE.1];
    let render =
        RenderSettings {
            width: c.integer(&render.width, "render.width", 640, size_lo, size_hi)?,
            height: c.integer(&render.height, "render.height", 360, size_lo, size_hi)?,
            mode: render.mode.unwrap_or_default(),
            time: c.number(&render.time, "render.time", 4.0, TIME.0, TIME.1)?,
            frames: c.integer(&render.frames, "render.frames", 1, FRAMES.0, FRAMES.1)?,
            noise: render.noise.unwrap_or_default(),
            cube_size: c.integer(
                &render.cube_size,
                "render.cube_size",
                128,
                CUBE_SIZE.0,
                CUBE_SIZE.1,
            )?,
            exposure: c.positive(&render.exposure, "render.exposure", 1.0, 1e4)? as f32,
            reflect_bubbles: render.reflect_bubbles.unwrap_or(true),
            world_offset: c
                .vector(
                    &render.world_offset,
                    "render.world_offset",
                    Vec3::ZERO,
                    WORLD_OFFSET,
                )?
                .to_array()
                .map(f64::from),
            memory_budget,
            antialias: match &render.antialias {
                Some(a) => Some(a.get_ref().parse::<Antialias>().map_err(|m| {
                    c.error_at(Some(a.span().start), format!("render.antialias: {m}"))
                })?),
                None => None,
            },
        };

    let position = c.vector(
        &camera.position,
        "camera.position",
        Vec3::new(0.0, 1.9, 6.8),
        COORDINATE_LIMIT,
    )?;
    let target = c.vector(
        &camera.target,
        "camera.target",
        Vec3::new(0.0, 1.7, 0.0),
        COORDINATE_LIMIT,
    )?;
    if (target - position).length() < 1e-6 {
        let at = camera
            .target
            .as_ref()
            .or(camera.position.as_ref())
            .map(|s| s.span().start);
        return Err(c.error_at(
            at,
            "camera.target: equals camera.position, so there is no view direction".into(),
        ));
    }
    let near64 = c.positive(&camera.near, "camera.near", 0.05, 1e6)?;
    let near = near64 as f32;
    if near64 < framework::depth::MIN_NEAR as f64 {
        let at = camera.near.as_ref().map(|s| s.span().start);
        return Err(c.error_at(
            at,
            format!(
                "camera.near: {} is below {:e}, the nearest plane reversed-Z depth resolves \
                 in f32 (the eye's own precision is lost below it)",
                short_number(near64),
                framework::depth::MIN_NEAR
            ),
        ));
    }
    let far = c.positive(&camera.far, "camera.far", 100.0, 1e8)? as f32;
    if far <= near {
        let at = camera.far.as_ref().map(|s| s.span().start);
        return Err(c.error_at(
            at,
            format!("camera.far: {far} must be greater than camera.near ({near})"),
        ));
    }
    let camera = CameraSettings {
        position,
        target,
        fov_y_deg: c.number(&camera.fov_y_deg, "camera.fov_y_deg", 55.0, 1.0, 170.0)? as f32,
        near,
        far,
    };

    let lights = spec
        .light
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let field = |f: &str| format!("light[{i}].{f}");
            Ok(LightSettings {
                position: c.vector(
                    &Some(l.position.clone()),
                    &field("position"),
                    Vec3::ZERO,
                    COORDINATE_LIMIT,
                )?,
                color: c.vector(&l.color, &field("color"), Vec3::ONE, 1e3)?,
                intensity: c.number(&l.intensity, &field("intensity"), 10.0, 0.0, 1e6)? as f32,
                radius: c.positive(&l.radius, &field("radius"), 10.0, 1e6)? as f32,
            })
        })
        .collect::<Result<Vec<_>, SceneError>>()?;
    if lights.len() > MAX_FILE_LIGHTS {
        let at = Some(spec.light[MAX_FILE_LIGHTS].position.span().start);
        return Err(c.error_at(
            at,
            format!(
                "light[{MAX_FILE_LIGHTS}]: more than the {MAX_FILE_LIGHTS} point lights the \
                 scene file and its models may bring"
            ),
        ));
    }
    if let Some(i) = lights.iter().position(|l| l.color.min_element() < 0.0) {
        let at = spec.light[i].color.as_ref().map(|s| s.span().start);
        return Err(c.error_at(at, format!("light[{i}].color: components must be ≥ 0")));
    }

    let bubbles = spec
        .bubble
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let field = |f: &str| format!("bubble[{i}].{f}");
            let drift = c.vector(&b.drift, &field("drift"), Vec3::new(0.15, 0.25, 0.15), 1e6)?;
            if drift.min_element() < 0.0 {
                let at = b.drift.as_ref().map(|s| s.span().start);
                return Err(c.error_at(at, format!("{}: amplitudes must be ≥ 0", field("drift"))));
            }
            Ok(BubbleSettings {
                center: c.vector(
                    &Some(b.center.clone()),
                    &field("center"),
                    Vec3::ZERO,
                    COORDINATE_LIMIT,
                )?,
                radius: c.positive(&Some(b.radius.clone()), &field("radius"), 1.0, 1e6)? as f32,
                wobble_amplitude: (c.number(
                    &b.wobble_amplitude,
                    &field("wobble_amplitude"),
                    0.04,
                    0.0,
                    10.0,
                )? as f32)
                    .min(MAX_WOBBLE),
                wobble_frequency: c.number(
                    &b.wobble_frequency,
                    &field("wobble_frequency"),
                    1.3,
                    0.0,
                    100.0,
                )? as f32,
                wobble_speed: c.number(&b.wobble_speed, &field("wobble_speed"), 1.7, 0.0, 1000.0)?
                    as f32,
                drift,
                noise_weight: c.number(&b.noise_weight, &field("noise_weight"), 0.45, 0.0, 1.0)?
                    as f32,
                seed: c.integer(&b.seed, &field("seed"), i as u32, 0, u32::MAX as i64)?,
                film: film_settings(&c, b.film.as_ref(), &field("film"))?,
            })
        })
        .collect::<Result<Vec<_>, SceneError>>()?;

    let models = spec
        .model
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let field = |f: &str| format!("model[{i}].{f}");
            let path = c.existing_file(&m.path, &field("path"))?;
            let color = c.vector(&m.color, &field("color"), Vec3::splat(0.8), 1e3)?;
            if color.min_element() < 0.0 {
                let at = m.color.as_ref().map(|s| s.span().start);
                return Err(c.error_at(at, format!("{}: components must be ≥ 0", field("color"))));
            }
            let is_gltf = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"));
            if let Some(v) = m.variant.as_ref().filter(|_| !is_gltf) {
                return Err(c.error_at(
                    Some(v.span().start),
                    format!(
                        "{}: only glTF models have material variants, and {} is not one",
                        field("variant"),
                        path.display()
                    ),
                ));
            }
            Ok(ModelSettings {
                path,
                position: c.vector(
                    &m.position,
                    &field("position"),
                    Vec3::ZERO,
                    COORDINATE_LIMIT,
                )?,
                rotation_deg: c.vector(
                    &m.rotation_deg,
                    &field("rotation_deg"),
                    Vec3::ZERO,
                    360.0,
                )?,
                scale: c.positive(&m.scale, &field("scale"), 1.0, 1e6)? as f32,
                color,
                variant: m.variant.as_ref().map(|v| v.get_ref().clone()),
            })
        })
        .collect::<Result<Vec<_>, SceneError>>()?;
    let reflections_from_file = spec.reflections.is_some();
    let mode_from_file = render_mode_set;
    let reflections =
        reflection_settings(&c, spec.reflections.unwrap_or_default(), render.cube_size)?;

    Ok(Scene {
        reflections,
        reflections_from_file,
        mode_from_file,
        file: file.to_path_buf(),
        render,
        hdri: match &env.hdri {
            None => {
                let placed = [&env.rotation_deg, &env.exposure, &env.intensity];
                if let Some(v) = placed.into_iter().flatten().next() {
                    return Err(c.error_at(
                        Some(v.span().start),
                        "environment: rotation_deg, exposure and intensity place an hdri; \
                         there is none"
                            .into(),
                    ));
                }
                None
            }
            Some(name) => {
                let path = c.existing_file(name, "environment.hdri")?;
                Some(Hdri {
                    path,
                    settings: EnvironmentSettings {
                        rotation_deg: c.number(
                            &env.rotation_deg,
                            "environment.rotation_deg",
                            0.0,
                            -360.0,
                            360.0,
                        )? as f32,
                        exposure: c.number(
                            &env.exposure,
                            "environment.exposure",
                            0.0,
                            -20.0,
                            20.0,
                        )? as f32,
                        intensity: c.positive(&env.intensity, "environment.intensity", 1.0, 1e6)?
                            as f32,
                    },
                })
            }
        },
        models,
        courtyard: env.courtyard.unwrap_or(true),
        animated: env.animated.unwrap_or(true),
        extras,
        camera,
        lights,
        bubbles,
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
