//! Turns spanned values into checked settings, and spans into line and column.

use super::checks::{check_integer, check_number, short_number};
use super::spec::{FilmSpec, ReflectionSpec, S};
use super::{limits, SceneError};
use crate::reflections::settings::{Policy, Priority, ReflectionSettings};
use crate::render::film::FilmSettings;
use framework::render::CaptureMode;
use glam::Vec3;
use std::path::Path;

/// Turns spans into line/column and values into checked settings.
pub(super) struct Checker<'a> {
    pub(super) file: &'a Path,
    pub(super) text: &'a str,
}

impl Checker<'_> {
    pub(super) fn error_at(&self, offset: Option<usize>, message: String) -> SceneError {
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
    /// The file `name` names, relative to the scene file's folder; it must exist.
    pub(super) fn existing_file(
        &self,
        name: &S<String>,
        field: &str,
    ) -> Result<std::path::PathBuf, SceneError> {
        let folder = self.file.parent().unwrap_or(Path::new("."));
        let path = folder.join(name.get_ref());
        if path.is_file() {
            Ok(path)
        } else {
            Err(self.error_at(
                Some(name.span().start),
                format!("{field}: {} is not a file", path.display()),
            ))
        }
    }

    pub(super) fn number(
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
    pub(super) fn positive(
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

    pub(super) fn integer(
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

    pub(super) fn vector(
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

pub(super) fn reflection_settings(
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
    if let Some(b) = &r.budget_share {
        if !matches!(s.policy, Policy::Adaptive { .. }) {
            return Err(c.error_at(
                Some(b.span().start),
                "reflections.budget_share: only the adaptive preset has a capture budget".into(),
            ));
        }
        let share = c.number(&r.budget_share, "reflections.budget_share", 0.0, 0.0, 100.0)?;
        s.budget_share = share as f32;
    }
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
    // The on/off knobs: a key left out keeps the preset's value.
    for (key, knob) in [
        (r.lod_by_screen, &mut s.lod_by_screen),
        (r.pixel_normals, &mut s.pixel_normals),
        (r.exact_surface, &mut s.exact_surface),
        (r.invalidation, &mut s.invalidation),
        (r.parallax_correction, &mut s.parallax_correction),
        (r.relight, &mut s.relight),
        (r.lamp_correction, &mut s.lamp_correction),
        (r.wobble_once, &mut s.wobble_once),
        (r.face_bubbles_as_mesh, &mut s.face_bubbles_as_mesh),
    ] {
        if let Some(v) = key {
            *knob = v;
        }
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

/// The `film = { … }` of a bubble, each field defaulted and range-checked.
pub(super) fn film_settings(
    c: &Checker,
    f: Option<&FilmSpec>,
    field: &str,
) -> Result<FilmSettings, SceneError> {
    let d = FilmSettings::default();
    let Some(f) = f else { return Ok(d) };
    let name = |n: &str| format!("{field}.{n}");
    Ok(FilmSettings {
        top_nm: c.number(&f.top_nm, &name("top_nm"), d.top_nm as f64, 0.0, 1500.0)? as f32,
        bottom_nm: c.number(
            &f.bottom_nm,
            &name("bottom_nm"),
            d.bottom_nm as f64,
            0.0,
            1500.0,
        )? as f32,
        swirl: c.number(&f.swirl, &name("swirl"), d.swirl as f64, 0.0, 1.0)? as f32,
        drain_s: c.positive(&f.drain_s, &name("drain_s"), d.drain_s as f64, 1e9)? as f32,
    })
}
