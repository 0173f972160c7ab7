//! Turns spanned values into checked settings, and spans into line and column.

use super::checks::{check_integer, check_number, short_number};
use super::spec::{FilmSpec, S};
use super::SceneError;
use crate::render::film::FilmSettings;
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
