//! Scene files: TOML with the schema below. Every field is optional; missing ones take
//! the defaults shown. Unknown keys and invalid values are errors that name the file,
//! line, column and field.
//!
//! ```toml
//! [render]
//! width = 640              # pixels, 1 ..= 16384
//! height = 360
//! mode = "final"           # radial | noise | cubemap | final | underwater
//! time = 4.0               # seconds; the last rendered frame is at this time
//! frames = 1               # frames simulated (1/60 s apart), ending at `time`
//! noise = "webgl-noise"    # webgl-noise | mcewan2011
//! cube_size = 128          # cube-map face size of each bubble's reflection
//! exposure = 1.0
//! reflect_bubbles = true   # whether captures include the other bubbles
//! world_offset = [0, 0, 0] # moves the whole scene (tests precision far from the origin)
//! memory_budget = "2GiB"   # GPU memory the frame may plan to use (KiB, MiB or GiB)
//!
//! [reflections]            # how the cube maps are kept up to date (reflections.rs)
//! preset = "every-frame"   # every-frame | reference | off | adaptive
//! face_size = 128          # overrides render.cube_size; 1 ..= 4096
//! face_by_screen = false   # face size from the bubble's size on screen
//! interval = 1             # capture each cube map every n-th frame
//! budget_faces = 0         # at most this many faces per frame (0: no limit)
//! priority = "round-robin" # round-robin | screen-size
//! share_distance = 0.0     # bubbles closer than this share one cube map
//! lod_by_screen = false    # sphere tessellation from size on screen
//! capture = "six-passes"  # or layered: all faces in one pass, same image (adaptive's default)
//! error_budget = 0.004     # adaptive only: allowed mean error from stale reflections
//!
//! [environment]
//! courtyard = true         # the framework's demo environment
//! animated = true          # its objects and lights move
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
//! ```

use crate::mode::RenderMode;
use crate::noise::NoiseVariant;
use crate::reflections::{Policy, Priority, ReflectionSettings};
use framework::render::CaptureMode;
use glam::Vec3;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// The largest wobble amplitude, as a fraction of the radius; larger values are clamped.
pub const MAX_WOBBLE: f32 = 0.5;

/// Files larger than this are refused (the read stops one byte past it).
pub const MAX_SCENE_BYTES: u64 = 1 << 20;

/// The ranges of validated values: one home for each, used by scene files and the
/// command line alike (inclusive bounds).
pub mod limits {
    /// Image width and height, pixels.
    pub const IMAGE_SIZE: (i64, i64) = (1, 16384);
    /// Frames simulated by one run.
    pub const FRAMES: (i64, i64) = (1, 100_000);
    /// Time of the last frame, seconds.
    pub const TIME: (f64, f64) = (0.0, 1e9);
    /// Cube-map face size, texels.
    pub const CUBE_SIZE: (i64, i64) = (1, 4096);
    /// `world_offset` components.
    pub const WORLD_OFFSET: f64 = 1e12;
    /// The memory budget, bytes: 16 MiB to 1 TiB.
    pub const MEMORY_BUDGET: (u64, u64) = (16 << 20, 1 << 40);
    /// The default memory budget: 2 GiB.
    pub const DEFAULT_MEMORY_BUDGET: u64 = 2 << 30;
}

/// `x` as a `u32` when it lies in `lo ..= hi`, else the reason.
pub fn check_integer(x: i64, (lo, hi): (i64, i64)) -> Result<u32, String> {
    if x < lo || x > hi {
        return Err(format!("{x} is out of range {lo} ..= {hi}"));
    }
    Ok(x as u32)
}

/// `x` when it is finite and lies in `lo ..= hi`, else the reason.
pub fn check_number(x: f64, (lo, hi): (f64, f64)) -> Result<f64, String> {
    if !x.is_finite() || x < lo || x > hi {
        return Err(format!("{} is out of range {lo} ..= {hi}", short_number(x)));
    }
    Ok(x)
}

/// `x` as written in messages: plain, or in scientific notation when plain would be long
/// (`1e308`, not 309 digits; `1e-7`, not `0.0000001`).
pub fn short_number(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e10 || x.abs() < 1e-4) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A byte count written with a binary unit: `512MiB`, `2GiB`, `1.5 GiB`, `65536KiB`
/// (also `K`, `M`, `G`), within [`limits::MEMORY_BUDGET`].
pub fn parse_memory_size(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let split = t
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(t.len());
    let (number, unit) = t.split_at(split);
    let scale: u64 = match unit.trim() {
        "KiB" | "K" => 1 << 10,
        "MiB" | "M" => 1 << 20,
        "GiB" | "G" => 1 << 30,
        _ => {
            return Err(format!(
                "'{}' is not a size: write a number and KiB, MiB or GiB (e.g. 2GiB)",
                framework::input_file::excerpt(text)
            ))
        }
    };
    let n: f64 = number.parse().map_err(|_| {
        format!(
            "'{}' is not a size: write a number and KiB, MiB or GiB (e.g. 2GiB)",
            framework::input_file::excerpt(text)
        )
    })?;
    let bytes = n * scale as f64;
    let (lo, hi) = limits::MEMORY_BUDGET;
    if !bytes.is_finite() || bytes < lo as f64 || bytes > hi as f64 {
        return Err(format!("{} is out of range 16MiB ..= 1024GiB", t));
    }
    Ok(bytes as u64)
}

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
    /// allocation; see `crate::memory`).
    pub memory_budget: u64,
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
}

type S<T> = Spanned<T>;

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct FileSpec {
    render: Option<RenderSpec>,
    reflections: Option<ReflectionSpec>,
    environment: Option<EnvironmentSpec>,
    camera: Option<CameraSpec>,
    #[serde(default)]
    light: Vec<LightSpec>,
    #[serde(default)]
    bubble: Vec<BubbleSpec>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RenderSpec {
    width: Option<S<i64>>,
    height: Option<S<i64>>,
    mode: Option<RenderMode>,
    time: Option<S<f64>>,
    frames: Option<S<i64>>,
    noise: Option<NoiseVariant>,
    cube_size: Option<S<i64>>,
    exposure: Option<S<f64>>,
    reflect_bubbles: Option<bool>,
    world_offset: Option<S<Vec<f64>>>,
    memory_budget: Option<S<String>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ReflectionSpec {
    preset: Option<S<String>>,
    face_size: Option<S<i64>>,
    face_by_screen: Option<bool>,
    interval: Option<S<i64>>,
    budget_faces: Option<S<i64>>,
    priority: Option<S<String>>,
    share_distance: Option<S<f64>>,
    lod_by_screen: Option<bool>,
    error_budget: Option<S<f64>>,
    capture: Option<S<String>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct EnvironmentSpec {
    courtyard: Option<bool>,
    animated: Option<bool>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct CameraSpec {
    position: Option<S<Vec<f64>>>,
    target: Option<S<Vec<f64>>>,
    fov_y_deg: Option<S<f64>>,
    near: Option<S<f64>>,
    far: Option<S<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LightSpec {
    position: S<Vec<f64>>,
    color: Option<S<Vec<f64>>>,
    intensity: Option<S<f64>>,
    radius: Option<S<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BubbleSpec {
    center: S<Vec<f64>>,
    radius: S<f64>,
    wobble_amplitude: Option<S<f64>>,
    wobble_frequency: Option<S<f64>>,
    wobble_speed: Option<S<f64>>,
    drift: Option<S<Vec<f64>>>,
    noise_weight: Option<S<f64>>,
    seed: Option<S<i64>>,
}

/// Turns spans into line/column and values into checked settings.
struct Checker<'a> {
    file: &'a Path,
    text: &'a str,
}

impl Checker<'_> {
    fn error_at(&self, offset: Option<usize>, message: String) -> SceneError {
        let (line, column) = match offset {
            Some(o) => {
                let before = &self.text[..o.min(self.text.len())];
                let line = before.matches('\n').count() + 1;
                let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
                (line, column)
            }
            None => (0, 0),
        };
        SceneError {
            file: self.file.to_path_buf(),
            line,
            column,
            message,
        }
    }

    /// A number in `range` (inclusive), or the default.
    fn number(
        &self,
        v: &Option<S<f64>>,
        field: &str,
        default: f64,
        lo: f64,
        hi: f64,
    ) -> Result<f64, SceneError> {
        let Some(v) = v else { return Ok(default) };
        check_number(*v.get_ref(), (lo, hi))
            .map_err(|m| self.error_at(Some(v.span().start), format!("{field}: {m}")))
    }

    /// A number that must be strictly positive and at most `hi`.
    fn positive(
        &self,
        v: &Option<S<f64>>,
        field: &str,
        default: f64,
        hi: f64,
    ) -> Result<f64, SceneError> {
        let Some(s) = v else { return Ok(default) };
        let x = *s.get_ref();
        if !x.is_finite() || x <= 0.0 || x > hi {
            return Err(self.error_at(
                Some(s.span().start),
                format!("{field}: {} must be > 0 and ≤ {hi}", short_number(x)),
            ));
        }
        Ok(x)
    }

    fn integer(
        &self,
        v: &Option<S<i64>>,
        field: &str,
        default: u32,
        lo: i64,
        hi: i64,
    ) -> Result<u32, SceneError> {
        let Some(v) = v else { return Ok(default) };
        check_integer(*v.get_ref(), (lo, hi))
            .map_err(|m| self.error_at(Some(v.span().start), format!("{field}: {m}")))
    }

    fn vector(
        &self,
        v: &Option<S<Vec<f64>>>,
        field: &str,
        default: Vec3,
        limit: f64,
    ) -> Result<Vec3, SceneError> {
        let Some(s) = v else { return Ok(default) };
        let a = s.get_ref();
        if a.len() != 3 {
            let message = format!("{field}: expected 3 numbers [x, y, z], got {}", a.len());
            return Err(self.error_at(Some(s.span().start), message));
        }
        if let Some(x) = a.iter().find(|x| !x.is_finite() || x.abs() > limit) {
            return Err(self.error_at(
                Some(s.span().start),
                format!(
                    "{field}: component {} is not a finite number within ±{}",
                    short_number(*x),
                    short_number(limit)
                ),
            ));
        }
        Ok(Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32))
    }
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
    let [size_lo, size_hi] = [IMAGE_SIZE.0, IMAGE_SIZE.1];
    let render = RenderSettings {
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
    if near64 < framework::render::depth::MIN_NEAR as f64 {
        let at = camera.near.as_ref().map(|s| s.span().start);
        return Err(c.error_at(
            at,
            format!(
                "camera.near: {} is below {:e}, the nearest plane reversed-Z depth resolves \
                 in f32 (the eye's own precision is lost below it)",
                short_number(near64),
                framework::render::depth::MIN_NEAR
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
            })
        })
        .collect::<Result<Vec<_>, SceneError>>()?;

    let reflections_from_file = spec.reflections.is_some();
    let reflections =
        reflection_settings(&c, spec.reflections.unwrap_or_default(), render.cube_size)?;

    Ok(Scene {
        reflections,
        reflections_from_file,
        file: file.to_path_buf(),
        render,
        courtyard: env.courtyard.unwrap_or(true),
        animated: env.animated.unwrap_or(true),
        camera,
        lights,
        bubbles,
    })
}

/// The dotted field name (`render.width`, `bubble[2].radius`) of the `key = value` line
/// that holds byte `offset`, found from the text itself (serde's type errors do not say).
fn field_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[line_start..].lines().next()?;
    let key = line.split_once('=')?.0.trim();
    if key.is_empty() || key.starts_with('[') {
        return None;
    }
    // The table: the last header before this line; arrays of tables get their index.
    let mut table = String::new();
    let mut counts = std::collections::HashMap::new();
    for l in text[..line_start].lines() {
        let l = l.trim();
        if let Some(name) = l.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
            let n = counts.entry(name.trim().to_string()).or_insert(0usize);
            table = format!("{}[{}].", name.trim(), *n);
            *n += 1;
        } else if let Some(name) = l.strip_prefix('[').and_then(|r| r.split(']').next()) {
            table = format!("{}.", name.trim());
        }
    }
    Some(format!("{table}{key}"))
}

/// The dotted name (`bubble[2]`, `camera`) of the table whose `[header]` line holds
/// byte `offset`.
fn table_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[line_start..].lines().next()?.trim();
    if let Some(name) = line.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
        let name = name.trim();
        let before = text[..line_start]
            .lines()
            .filter(|l| {
                l.trim()
                    .strip_prefix("[[")
                    .and_then(|r| r.split("]]").next())
                    .map(str::trim)
                    == Some(name)
            })
            .count();
        Some(format!("{name}[{before}]"))
    } else {
        line.strip_prefix('[')
            .and_then(|r| r.split(']').next())
            .map(|n| n.trim().to_string())
    }
}

/// Adds "did you mean …?" to serde's "unknown field `x`, expected one of `a`, `b`".
fn with_suggestion(message: &str) -> String {
    let quoted = |s: &str| -> Vec<String> {
        s.split('`')
            .skip(1)
            .step_by(2)
            .map(str::to_string)
            .collect()
    };
    let Some(rest) = message.strip_prefix("unknown field ") else {
        return message.to_string();
    };
    let names = quoted(rest);
    let Some((unknown, expected)) = names.split_first() else {
        return message.to_string();
    };
    let best = expected
        .iter()
        .map(|e| (edit_distance(unknown, e), e))
        .min();
    match best {
        Some((d, e)) if d <= 2 || (d <= 3 && unknown.len() > 8) => {
            format!("{message}; did you mean `{e}`?")
        }
        _ => message.to_string(),
    }
}

/// Shortens every backtick-quoted span of a parser message to an excerpt (serde quotes
/// the offending value whole: a megabyte string would be echoed back in full).
fn shorten_quoted(message: &str) -> String {
    message
        .split('`')
        .enumerate()
        .map(|(i, part)| {
            if i % 2 == 1 {
                framework::input_file::excerpt(part)
            } else {
                part.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("`")
}

/// Levenshtein distance (small strings only).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + (ca != cb) as usize).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

fn reflection_settings(
    c: &Checker,
    r: ReflectionSpec,
    cube_size: u32,
) -> Result<ReflectionSettings, SceneError> {
    let (lo, hi) = limits::CUBE_SIZE;
    let face_size = c.integer(&r.face_size, "reflections.face_size", cube_size, lo, hi)?;
    let mut s = match &r.preset {
        Some(p) => ReflectionSettings::preset(p.get_ref(), face_size)
            .map_err(|m| c.error_at(Some(p.span().start), format!("reflections.preset: {m}")))?,
        None => ReflectionSettings {
            face_size,
            ..Default::default()
        },
    };
    if r.face_size.is_some() {
        s.face_size = face_size;
    }
    if let Some(v) = r.face_by_screen {
        s.face_by_screen = v;
    }
    s.interval = c.integer(&r.interval, "reflections.interval", s.interval, 1, 1000)?;
    s.budget_faces = c.integer(
        &r.budget_faces,
        "reflections.budget_faces",
        s.budget_faces,
        0,
        1_000_000,
    )?;
    if let Some(p) = &r.priority {
        s.priority = p
            .get_ref()
            .parse::<Priority>()
            .map_err(|m| c.error_at(Some(p.span().start), format!("reflections.priority: {m}")))?;
    }
    s.share_distance = c.number(
        &r.share_distance,
        "reflections.share_distance",
        s.share_distance as f64,
        0.0,
        1e6,
    )? as f32;
    if let Some(v) = r.lod_by_screen {
        s.lod_by_screen = v;
    }
    if let Some(mode) = &r.capture {
        s.capture = mode.get_ref().parse::<CaptureMode>().map_err(|m| {
            c.error_at(Some(mode.span().start), format!("reflections.capture: {m}"))
        })?;
    }
    if let Some(e) = &r.error_budget {
        let budget = c.positive(&Some(e.clone()), "reflections.error_budget", 0.004, 1.0)? as f32;
        match &mut s.policy {
            Policy::Adaptive { error_budget } => *error_budget = budget,
            _ => {
                return Err(c.error_at(
                    Some(e.span().start),
                    "reflections.error_budget: only the adaptive preset has an error budget".into(),
                ))
            }
        }
    }
    Ok(s)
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
    match crate::assets::on_disk(REL) {
        Some(path) => load(&path),
        None => parse(
            crate::assets::DEFAULT_SCENE,
            &crate::assets::embedded_name(REL),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> SceneError {
        parse(text, Path::new("s.toml")).unwrap_err()
    }

    #[test]
    fn empty_file_is_the_defaults() {
        let s = parse("", Path::new("e.toml")).unwrap();
        assert_eq!(
            (s.render.width, s.render.height, s.render.mode),
            (640, 360, RenderMode::Final)
        );
        assert!(s.bubbles.is_empty() && s.courtyard);
    }

    #[test]
    fn a_full_file_parses() {
        let s = parse(
            "[render]\nwidth = 200\nheight = 100\nmode = \"noise\"\ntime = 2.5\nnoise = \"mcewan2011\"\n\
             [camera]\nposition = [0, 1, 5]\ntarget = [0, 1, 0]\n\
             [[light]]\nposition = [1, 2, 3]\n\
             [[bubble]]\ncenter = [0, 1, 0]\nradius = 0.5\n[[bubble]]\ncenter = [1, 1, 0]\nradius = 0.25\nseed = 9\n",
            Path::new("f.toml"),
        )
        .unwrap();
        assert_eq!(s.render.mode, RenderMode::Noise);
        assert_eq!(s.render.noise, NoiseVariant::McEwan2011);
        assert_eq!(s.bubbles.len(), 2);
        assert_eq!((s.bubbles[0].seed, s.bubbles[1].seed), (0, 9));
        assert_eq!(s.lights[0].position, Vec3::new(1.0, 2.0, 3.0));
    }

    #[test]
    fn the_reflections_table_sets_every_knob() {
        let s = parse(
            "[reflections]\npreset = \"adaptive\"\nface_size = 64\nbudget_faces = 5\n\
             error_budget = 0.01\ncapture = \"layered\"\nshare_distance = 0.5\n",
            Path::new("f.toml"),
        )
        .unwrap();
        let r = s.reflections;
        assert!(s.reflections_from_file);
        assert_eq!(
            (r.face_size, r.budget_faces, r.share_distance),
            (64, 5, 0.5)
        );
        assert_eq!(r.policy, Policy::Adaptive { error_budget: 0.01 });
        assert_eq!(r.capture, CaptureMode::Layered);
        assert_eq!(
            parse("", Path::new("f.toml")).unwrap().reflections.capture,
            CaptureMode::SixPasses
        );
    }

    #[test]
    fn errors_name_line_column_and_field() {
        let e = err("[render]\nwidth = 200\n\n[[bubble]]\ncenter = [0, 1, 0]\nradius = -1.0\n");
        assert_eq!((e.line, e.column), (6, 10), "{e}");
        assert!(e.message.contains("bubble[0].radius"), "{e}");
        assert!(e.to_string().starts_with("s.toml:6:10: "), "{e}");

        let e = err("[render]\nwidht = 200\n");
        assert_eq!(e.line, 2, "{e}");
        assert!(e.message.contains("widht"), "{e}");

        let e = err("[render]\nmode = \"glossy\"\n");
        assert_eq!(e.line, 2, "{e}");
        assert!(e.message.contains("glossy"), "{e}");

        let e = err("[camera]\nposition = [1, 2]\n");
        assert_eq!(e.line, 2, "{e}");

        let e = err("[camera]\nposition = [0, 1, 0]\ntarget = [0, 1, 0]\n");
        assert!(e.message.contains("camera.target"), "{e}");

        let e = err("[render]\ntime = nan\n");
        assert!(e.message.contains("render.time"), "{e}");

        let e = err("[[bubble]]\ncenter = [0, 1, 0]\n");
        assert!(e.message.contains("radius"), "missing required field: {e}");

        let e = err("this is not toml");
        assert_eq!(e.line, 1, "{e}");
    }
}
