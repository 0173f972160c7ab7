//! One resolved settings value per run: the defaults, then the scene file, then the
//! command line, merged here and nowhere else, with the scene file's rules.
//!
//! The command line passes raw values ([`Overrides`]); each is checked with the same
//! range ([`crate::cli::scene::limits`]) and the same parser as the scene-file field it
//! replaces, so `--time 1e308` is refused exactly as `time = 1e308` is, and the message
//! names the flag.

use crate::cli::scene::{self, check_integer, check_number, limits, Scene};
use crate::physics::noise::NoiseVariant;
use crate::reflections::settings::{Freshness, ReflectionSettings};
use crate::render::mode::RenderMode;
use crate::Error;
use framework::render::{Antialias, CaptureMode};
use std::path::Path;

/// Values given on the command line; `None` keeps the scene file's value.
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    /// `--mode`.
    pub mode: Option<RenderMode>,
    /// `--width`.
    pub width: Option<i64>,
    /// `--height`.
    pub height: Option<i64>,
    /// `--time`.
    pub time: Option<f64>,
    /// `--frames`.
    pub frames: Option<i64>,
    /// `--noise`.
    pub noise: Option<NoiseVariant>,
    /// `--reflections`: a preset name.
    pub reflections: Option<String>,
    /// `--capture`.
    pub capture: Option<CaptureMode>,
    /// `--antialias`.
    pub antialias: Option<Antialias>,
    /// `--world-offset`.
    pub world_offset: Option<[f64; 3]>,
    /// `--memory-budget`, as written (`2GiB`).
    pub memory_budget: Option<String>,
}

fn flag_error(flag: &str, reason: String) -> Error {
    Error::Input(format!("--{flag}: {reason}"))
}

/// Loads the scene at `path` (the shipped default scene when `None`) and applies
/// `overrides`. When neither the file nor the command line chooses a reflections
/// preset, `default_preset` is used (the demo's adaptive policy; headless rendering
/// keeps the report's every-frame scheme).
pub fn resolve(
    path: Option<&Path>,
    overrides: &Overrides,
    default_preset: &str,
) -> Result<Scene, Error> {
    let mut s = match path {
        Some(p) => scene::load(p)?,
        None => scene::load_default()?,
    };
    if let Some(m) = overrides.mode {
        s.render.mode = m;
    }
    if let Some(w) = overrides.width {
        s.render.width =
            check_integer(w, limits::IMAGE_SIZE).map_err(|m| flag_error("width", m))?;
    }
    if let Some(h) = overrides.height {
        s.render.height =
            check_integer(h, limits::IMAGE_SIZE).map_err(|m| flag_error("height", m))?;
    }
    if let Some(t) = overrides.time {
        s.render.time = check_number(t, limits::TIME).map_err(|m| flag_error("time", m))?;
    }
    if let Some(f) = overrides.frames {
        s.render.frames = check_integer(f, limits::FRAMES).map_err(|m| flag_error("frames", m))?;
    }
    if let Some(n) = overrides.noise {
        s.render.noise = n;
    }
    if let Some(o) = overrides.world_offset {
        if let Some(x) = o
            .iter()
            .find(|x| !x.is_finite() || x.abs() > limits::WORLD_OFFSET)
        {
            return Err(flag_error(
                "world-offset",
                format!(
                    "component {} is not a finite number within ±{}",
                    scene::short_number(*x),
                    scene::short_number(limits::WORLD_OFFSET)
                ),
            ));
        }
        s.render.world_offset = o;
    }
    if let Some(m) = &overrides.memory_budget {
        s.render.memory_budget =
            scene::parse_memory_size(m).map_err(|r| flag_error("memory-budget", r))?;
    }
    let preset = match (&overrides.reflections, s.reflections_from_file) {
        (Some(name), _) => Some(name.as_str()),
        (None, false) => Some(default_preset),
        (None, true) => None,
    };
    if let Some(name) = preset {
        // A preset from the command line replaces the file's whole table (a default
        // preset only stands in for a table the file does not have); `--capture` below
        // is applied after either.
        s.reflections = ReflectionSettings::preset(name, s.render.cube_size)
            .map_err(|m| flag_error("reflections", m))?;
    }
    if let Some(c) = overrides.capture {
        s.reflections.capture = c;
        // The kept G-buffers re-lighting needs are layered: with six passes a face is
        // captured in full (the same image).
        if c == CaptureMode::SixPasses && s.reflections.relights() {
            s.reflections.freshness = Freshness::Invalidation { relight: false };
        }
    }
    if let Some(a) = overrides.antialias {
        s.render.antialias = Some(a);
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(o: Overrides) -> Result<Scene, Error> {
        resolve(None, &o, "every-frame")
    }

    #[test]
    fn the_command_line_follows_the_scene_files_rules() {
        let cases: [(Overrides, &str); 6] = [
            (
                Overrides {
                    frames: Some(0),
                    ..Default::default()
                },
                "--frames: 0 is out of range 1 ..= 100000",
            ),
            (
                Overrides {
                    frames: Some(4_294_967_295),
                    ..Default::default()
                },
                "--frames: 4294967295",
            ),
            (
                Overrides {
                    time: Some(1e308),
                    ..Default::default()
                },
                "--time: 1e308 is out of range",
            ),
            (
                Overrides {
                    width: Some(0),
                    ..Default::default()
                },
                "--width: 0 is out of range 1 ..= 16384",
            ),
            (
                Overrides {
                    memory_budget: Some("lots".into()),
                    ..Default::default()
                },
                "--memory-budget: 'lots' is not a size",
            ),
            (
                Overrides {
                    reflections: Some("x".repeat(100_000)),
                    ..Default::default()
                },
                "more characters",
            ),
        ];
        for (o, expected) in cases {
            let e = with(o).unwrap_err().to_string();
            assert!(e.contains(expected), "{e}");
            assert!(e.len() < 300, "message too long: {} bytes", e.len());
        }
        let s = with(Overrides {
            frames: Some(3),
            memory_budget: Some("512MiB".into()),
            ..Default::default()
        })
        .unwrap();
        assert_eq!((s.render.frames, s.render.memory_budget), (3, 512 << 20));
    }

    #[test]
    fn presets_resolve_once() {
        let demo = resolve(None, &Overrides::default(), "adaptive").unwrap();
        assert_eq!(
            demo.reflections,
            ReflectionSettings::preset("adaptive", 128).unwrap()
        );
        let six = resolve(
            None,
            &Overrides {
                capture: Some(CaptureMode::SixPasses),
                ..Default::default()
            },
            "adaptive",
        )
        .unwrap();
        assert_eq!(six.reflections.capture, CaptureMode::SixPasses);
    }
}
