//! The file's shape as serde reads it: every field optional and spanned, so the checker
//! can say where a value was.

use crate::physics::noise::NoiseVariant;
use crate::render::mode::RenderMode;
use serde::Deserialize;
use toml::Spanned;

pub(super) type S<T> = Spanned<T>;

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct FileSpec {
    pub(super) render: Option<RenderSpec>,
    pub(super) reflections: Option<super::reflection_keys::ReflectionSpec>,
    pub(super) environment: Option<EnvironmentSpec>,
    pub(super) camera: Option<CameraSpec>,
    #[serde(default)]
    pub(super) light: Vec<LightSpec>,
    #[serde(default)]
    pub(super) bubble: Vec<BubbleSpec>,
    pub(super) bubbles: Option<ScatterSpec>,
    #[serde(default)]
    pub(super) model: Vec<ModelSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ModelSpec {
    pub(super) path: S<String>,
    pub(super) position: Option<S<Vec<f64>>>,
    pub(super) rotation_deg: Option<S<Vec<f64>>>,
    pub(super) scale: Option<S<f64>>,
    pub(super) color: Option<S<Vec<f64>>>,
    pub(super) variant: Option<S<String>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RenderSpec {
    pub(super) width: Option<S<i64>>,
    pub(super) height: Option<S<i64>>,
    pub(super) mode: Option<RenderMode>,
    pub(super) time: Option<S<f64>>,
    pub(super) frames: Option<S<i64>>,
    pub(super) noise: Option<NoiseVariant>,
    pub(super) cube_size: Option<S<i64>>,
    pub(super) exposure: Option<S<f64>>,
    pub(super) reflect_bubbles: Option<bool>,
    pub(super) world_offset: Option<S<Vec<f64>>>,
    pub(super) memory_budget: Option<S<String>>,
    pub(super) antialias: Option<S<String>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct EnvironmentSpec {
    pub(super) courtyard: Option<bool>,
    pub(super) animated: Option<bool>,
    pub(super) movers: Option<S<i64>>,
    pub(super) lamps: Option<S<i64>>,
    pub(super) hdri: Option<S<String>>,
    pub(super) rotation_deg: Option<S<f64>>,
    pub(super) exposure: Option<S<f64>>,
    pub(super) intensity: Option<S<f64>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct CameraSpec {
    pub(super) position: Option<S<Vec<f64>>>,
    pub(super) target: Option<S<Vec<f64>>>,
    pub(super) fov_y_deg: Option<S<f64>>,
    pub(super) near: Option<S<f64>>,
    pub(super) far: Option<S<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct LightSpec {
    pub(super) position: S<Vec<f64>>,
    pub(super) color: Option<S<Vec<f64>>>,
    pub(super) intensity: Option<S<f64>>,
    pub(super) radius: Option<S<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct BubbleSpec {
    pub(super) center: S<Vec<f64>>,
    pub(super) radius: S<f64>,
    pub(super) wobble_amplitude: Option<S<f64>>,
    pub(super) wobble_frequency: Option<S<f64>>,
    pub(super) wobble_speed: Option<S<f64>>,
    pub(super) drift: Option<S<Vec<f64>>>,
    pub(super) noise_weight: Option<S<f64>>,
    pub(super) seed: Option<S<i64>>,
    pub(super) film: Option<FilmSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ScatterSpec {
    pub(super) count: S<i64>,
    pub(super) seed: Option<S<i64>>,
    pub(super) region_min: Option<S<Vec<f64>>>,
    pub(super) region_max: Option<S<Vec<f64>>>,
    pub(super) radius: Option<S<Vec<f64>>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct FilmSpec {
    pub(super) top_nm: Option<S<f64>>,
    pub(super) bottom_nm: Option<S<f64>>,
    pub(super) swirl: Option<S<f64>>,
    pub(super) drain_s: Option<S<f64>>,
}
