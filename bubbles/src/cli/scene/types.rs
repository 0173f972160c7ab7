//! What a scene file becomes: the checked settings of every section, and the error
//! that names where a file is wrong.

use crate::physics::noise::NoiseVariant;
use crate::reflections::settings::ReflectionSettings;
use crate::render::film::FilmSettings;
use crate::render::mode::RenderMode;
use framework::render::environment::EnvironmentSettings;
use framework::render::Antialias;
use glam::Vec3;
use std::path::PathBuf;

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

impl BubbleSettings {
    /// `[[bubble]] wobble_amplitude`'s default.
    pub const WOBBLE_AMPLITUDE: f32 = 0.04;
    /// `wobble_frequency`'s default.
    pub const WOBBLE_FREQUENCY: f32 = 1.3;
    /// `wobble_speed`'s default.
    pub const WOBBLE_SPEED: f32 = 1.7;
    /// `drift`'s default.
    pub const DRIFT: Vec3 = Vec3::new(0.15, 0.25, 0.15);
    /// `noise_weight`'s default.
    pub const NOISE_WEIGHT: f32 = 0.45;

    /// A bubble at `center` of `radius` with noise seed `seed`, everything else the
    /// defaults.
    pub fn at(center: Vec3, radius: f32, seed: u32) -> Self {
        BubbleSettings {
            center,
            radius,
            wobble_amplitude: Self::WOBBLE_AMPLITUDE,
            wobble_frequency: Self::WOBBLE_FREQUENCY,
            wobble_speed: Self::WOBBLE_SPEED,
            drift: Self::DRIFT,
            noise_weight: Self::NOISE_WEIGHT,
            seed,
            film: FilmSettings::default(),
        }
    }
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
    /// The bubbles: the listed ones, then the scattered ones.
    pub bubbles: Vec<BubbleSettings>,
    /// The `[bubbles]` table the last `scatter.count` of them came from, if any.
    pub scatter: Option<super::scatter::Scatter>,
    /// How reflections are kept up to date.
    pub reflections: ReflectionSettings,
    /// Whether the file had a `[reflections]` table (else the program picks: the demo
    /// uses the adaptive policy, headless rendering the report's scheme).
    pub reflections_from_file: bool,
    /// Whether the file set `render.mode` (else the program picks: the window demo
    /// starts in `physical`, headless rendering in `final`).
    pub mode_from_file: bool,
}
