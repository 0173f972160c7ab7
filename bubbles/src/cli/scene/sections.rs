//! The sections of a scene file, each checked field by field in the order the schema
//! (`mod.rs`) lists them: a value out of range is an error at its line and column.

use super::checker::{film_settings, Checker};
use super::limits::*;
use super::scatter::Scatter;
use super::spec::{
    BubbleSpec, CameraSpec, EnvironmentSpec, LightSpec, ModelSpec, RenderSpec, ScatterSpec,
};
use super::{
    parse_memory_size, short_number, BubbleSettings, CameraSettings, Hdri, LightSettings,
    ModelSettings, RenderSettings, SceneError, MAX_FILE_LIGHTS, MAX_WOBBLE,
};
use framework::render::environment::EnvironmentSettings;
use framework::render::Antialias;
use glam::Vec3;

/// Positions and sizes beyond this are refused (far beyond any useful scene).
const COORDINATE_LIMIT: f64 = 1e7;

/// `[render]`.
pub(super) fn render(c: &Checker, render: &RenderSpec) -> Result<RenderSettings, SceneError> {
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
    Ok(RenderSettings {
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
            Some(a) => {
                Some(a.get_ref().parse::<Antialias>().map_err(|m| {
                    c.error_at(Some(a.span().start), format!("render.antialias: {m}"))
                })?)
            }
            None => None,
        },
    })
}

/// `[environment] movers` and `lamps`.
pub(super) fn extras(c: &Checker, env: &EnvironmentSpec) -> Result<courtyard::Extras, SceneError> {
    let extras_hi = courtyard::MAX_EXTRAS as i64;
    Ok(courtyard::Extras {
        movers: c.integer(&env.movers, "environment.movers", 0, 0, extras_hi)?,
        lamps: c.integer(&env.lamps, "environment.lamps", 0, 0, extras_hi)?,
    })
}

/// `[camera]`.
pub(super) fn camera(c: &Checker, camera: &CameraSpec) -> Result<CameraSettings, SceneError> {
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
    Ok(CameraSettings {
        position,
        target,
        fov_y_deg: c.number(&camera.fov_y_deg, "camera.fov_y_deg", 55.0, 1.0, 170.0)? as f32,
        near,
        far,
    })
}

/// Every `[[light]]`.
pub(super) fn lights(c: &Checker, specs: &[LightSpec]) -> Result<Vec<LightSettings>, SceneError> {
    let lights = specs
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
        let at = Some(specs[MAX_FILE_LIGHTS].position.span().start);
        return Err(c.error_at(
            at,
            format!(
                "light[{MAX_FILE_LIGHTS}]: more than the {MAX_FILE_LIGHTS} point lights the \
             scene file and its models may bring"
            ),
        ));
    }
    if let Some(i) = lights.iter().position(|l| l.color.min_element() < 0.0) {
        let at = specs[i].color.as_ref().map(|s| s.span().start);
        return Err(c.error_at(at, format!("light[{i}].color: components must be ≥ 0")));
    }
    Ok(lights)
}

/// Every `[[bubble]]`.
fn bubbles(c: &Checker, specs: &[BubbleSpec]) -> Result<Vec<BubbleSettings>, SceneError> {
    specs
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let field = |f: &str| format!("bubble[{i}].{f}");
            let drift = c.vector(&b.drift, &field("drift"), BubbleSettings::DRIFT, 1e6)?;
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
                    BubbleSettings::WOBBLE_AMPLITUDE as f64,
                    0.0,
                    10.0,
                )? as f32)
                    .min(MAX_WOBBLE),
                wobble_frequency: c.number(
                    &b.wobble_frequency,
                    &field("wobble_frequency"),
                    BubbleSettings::WOBBLE_FREQUENCY as f64,
                    0.0,
                    100.0,
                )? as f32,
                wobble_speed: c.number(
                    &b.wobble_speed,
                    &field("wobble_speed"),
                    BubbleSettings::WOBBLE_SPEED as f64,
                    0.0,
                    1000.0,
                )? as f32,
                drift,
                noise_weight: c.number(
                    &b.noise_weight,
                    &field("noise_weight"),
                    BubbleSettings::NOISE_WEIGHT as f64,
                    0.0,
                    1.0,
                )? as f32,
                seed: c.integer(&b.seed, &field("seed"), i as u32, 0, u32::MAX as i64)?,
                film: film_settings(c, b.film.as_ref(), &field("film"))?,
            })
        })
        .collect::<Result<Vec<_>, SceneError>>()
}

/// The `[[bubble]]`s, then the bubbles of `[bubbles]`: at most [`BUBBLES`] in all.
pub(super) fn all_bubbles(
    c: &Checker,
    listed: &[BubbleSpec],
    scatter: Option<&ScatterSpec>,
) -> Result<(Vec<BubbleSettings>, Option<Scatter>), SceneError> {
    let mut list = bubbles(c, listed)?;
    let Some(s) = scatter else {
        return Ok((list, None));
    };
    let room = BUBBLES.1 - list.len() as i64;
    let count = c.integer(&Some(s.count.clone()), "bubbles.count", 1, BUBBLES.0, room)?;
    let [lo, hi] = Scatter::COURTYARD;
    let region_min = c.vector(&s.region_min, "bubbles.region_min", lo, COORDINATE_LIMIT)?;
    let region_max = c.vector(&s.region_max, "bubbles.region_max", hi, COORDINATE_LIMIT)?;
    if !region_min.cmple(region_max).all() {
        let at = s.region_max.as_ref().or(s.region_min.as_ref());
        return Err(c.error_at(
            at.map(|v| v.span().start),
            "bubbles.region_max: each component must be ≥ region_min's".into(),
        ));
    }
    let radius = match &s.radius {
        None => Scatter::RADII,
        Some(r) => {
            let v = r.get_ref();
            let valid = v.len() == 2
                && v.iter().all(|x| x.is_finite() && *x > 0.0 && *x <= 1e6)
                && v[0] <= v[1];
            if !valid {
                return Err(c.error_at(
                    Some(r.span().start),
                    "bubbles.radius: expected [smallest, largest], 0 < smallest ≤ largest ≤ 1e6"
                        .into(),
                ));
            }
            [v[0] as f32, v[1] as f32]
        }
    };
    let scatter = Scatter {
        count,
        seed: c.integer(&s.seed, "bubbles.seed", 0, 0, u32::MAX as i64)?,
        region: [region_min, region_max],
        radius,
    };
    list.extend(scatter.bubbles(list.len() as u32));
    Ok((list, Some(scatter)))
}

/// Every `[[model]]`.
pub(super) fn models(c: &Checker, specs: &[ModelSpec]) -> Result<Vec<ModelSettings>, SceneError> {
    specs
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
        .collect::<Result<Vec<_>, SceneError>>()
}

/// `[environment] hdri` and how it is placed.
pub(super) fn hdri(c: &Checker, env: &EnvironmentSpec) -> Result<Option<Hdri>, SceneError> {
    Ok(match &env.hdri {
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
                    exposure: c.number(&env.exposure, "environment.exposure", 0.0, -20.0, 20.0)?
                        as f32,
                    intensity: c.positive(&env.intensity, "environment.intensity", 1.0, 1e6)?
                        as f32,
                },
            })
        }
    })
}
