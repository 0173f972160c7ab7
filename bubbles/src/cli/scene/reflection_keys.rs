//! The `[reflections]` tables of a scene file: a preset, then its sub-tables change it,
//! mirroring [`ReflectionSettings`]'s nesting. A key that belongs to another variant
//! than the one in effect (an interval for the adaptive policy, `in_faces` for the mesh
//! surface, `relight` without invalidation or with six-pass capture) is an error at its
//! line and column, not a value silently ignored.
//!
//! ```toml
//! [reflections]
//! preset = "every-frame"      # every-frame | reference | off | adaptive
//! capture = "six-passes"      # six-passes | layered (one pass for all faces; the same image)
//! share_distance = 0.0        # bubbles closer than this share one cube map
//!
//! [reflections.schedule]
//! policy = "fixed"            # once | fixed | adaptive
//! interval = 1                # fixed: capture each map every n-th frame, 1 ..= 1000
//! budget_faces = 0            # fixed: at most this many faces a frame (0: no limit)
//! error_budget = 0.004        # adaptive: allowed mean error over the bubbles' pixels
//! budget_share = 0.6          # adaptive: captures cost at most this share of the main view
//!
//! [reflections.faces]
//! size = 128                  # texels, 1 ..= 4096 (the largest with by_screen; default render.cube_size)
//! by_screen = false           # face size from the bubble's size on screen
//!
//! [reflections.surface]
//! kind = "mesh"               # mesh (the report's) | exact (the true surface per pixel)
//! in_faces = "exact"          # exact only: other bubbles in cube faces, exact | mesh
//!
//! [reflections.freshness]
//! invalidation = false        # keep a face until something it sees changes
//! relight = false             # with invalidation and layered capture: re-light kept G-buffers
//!
//! [reflections.corrections]
//! parallax = false            # correct moved or lent maps against the courtyard
//! lamps = false               # correct a stale face for the lamps' change (≤ 16 lights)
//! ```

use super::checker::Checker;
use super::spec::S;
use super::{limits, SceneError};
use crate::reflections::settings::{
    FaceBubbles, FaceSize, Freshness, ReflectionSettings, Schedule, Surface, ADAPTIVE_BUDGET_SHARE,
    ADAPTIVE_ERROR_BUDGET,
};
use framework::render::CaptureMode;
use serde::Deserialize;

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct ReflectionSpec {
    preset: Option<S<String>>,
    capture: Option<S<String>>,
    share_distance: Option<S<f64>>,
    schedule: Option<ScheduleSpec>,
    faces: Option<FacesSpec>,
    surface: Option<SurfaceSpec>,
    freshness: Option<FreshnessSpec>,
    corrections: Option<CorrectionsSpec>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ScheduleSpec {
    policy: Option<S<String>>,
    interval: Option<S<i64>>,
    budget_faces: Option<S<i64>>,
    error_budget: Option<S<f64>>,
    budget_share: Option<S<f64>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct FacesSpec {
    size: Option<S<i64>>,
    by_screen: Option<bool>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct SurfaceSpec {
    kind: Option<S<String>>,
    in_faces: Option<S<String>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct FreshnessSpec {
    invalidation: Option<bool>,
    relight: Option<S<bool>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct CorrectionsSpec {
    parallax: Option<bool>,
    lamps: Option<bool>,
}

/// The settings `r` asks for, from its preset (`every-frame` when none), with faces of
/// `cube_size` unless `faces.size` says otherwise.
pub(super) fn reflection_settings(
    c: &Checker,
    r: ReflectionSpec,
    cube_size: u32,
) -> Result<ReflectionSettings, SceneError> {
    let faces = r.faces.unwrap_or_default();
    let (lo, hi) = limits::CUBE_SIZE;
    let size = c.integer(&faces.size, "reflections.faces.size", cube_size, lo, hi)?;
    let mut s = match &r.preset {
        Some(p) => ReflectionSettings::preset(p.get_ref(), size)
            .map_err(|m| c.error_at(Some(p.span().start), format!("reflections.preset: {m}")))?,
        None => ReflectionSettings::preset("every-frame", size).expect("a preset"),
    };
    if faces.size.is_some() {
        s.faces = with_max(s.faces, size);
    }
    if let Some(by_screen) = faces.by_screen {
        let max = s.max_face();
        s.faces = match by_screen {
            true => FaceSize::ByScreen { max },
            false => FaceSize::Fixed(max),
        };
    }
    if let Some(spec) = r.schedule {
        s.schedule = schedule(c, spec, s.schedule)?;
    }
    s.share_distance = c.number(
        &r.share_distance,
        "reflections.share_distance",
        s.share_distance as f64,
        0.0,
        1e6,
    )? as f32;
    if let Some(spec) = r.surface {
        s.surface = surface(c, spec, s.surface)?;
    }
    if let Some(mode) = &r.capture {
        s.capture = mode.get_ref().parse::<CaptureMode>().map_err(|m| {
            c.error_at(Some(mode.span().start), format!("reflections.capture: {m}"))
        })?;
    }
    let mut relight_key = None;
    if let Some(f) = r.freshness {
        if let Some(on) = f.invalidation {
            s.freshness = match on {
                true if s.invalidates() => s.freshness,
                true => Freshness::Invalidation { relight: false },
                false => Freshness::Expiry,
            };
        }
        if let Some(relight) = f.relight {
            let Freshness::Invalidation { .. } = s.freshness else {
                return Err(c.error_at(
                    Some(relight.span().start),
                    "reflections.freshness.relight: only with invalidation = true (it \
                     re-lights the faces invalidation keeps)"
                        .into(),
                ));
            };
            s.freshness = Freshness::Invalidation {
                relight: *relight.get_ref(),
            };
            relight_key = Some(relight.span().start);
        }
    }
    if s.relights() && s.capture == CaptureMode::SixPasses {
        // The kept G-buffers are layered: asked for by name this is a contradiction; from
        // a preset whose capture the file changed, it goes with the layered capture.
        if let Some(at) = relight_key {
            return Err(c.error_at(
                Some(at),
                "reflections.freshness.relight: needs capture = \"layered\" (the kept \
                 G-buffers are layered)"
                    .into(),
            ));
        }
        s.freshness = Freshness::Invalidation { relight: false };
    }
    if let Some(k) = r.corrections {
        s.corrections.parallax = k.parallax.unwrap_or(s.corrections.parallax);
        s.corrections.lamps = k.lamps.unwrap_or(s.corrections.lamps);
    }
    Ok(s)
}

/// `faces` with its (largest) size `size`.
fn with_max(faces: FaceSize, size: u32) -> FaceSize {
    match faces {
        FaceSize::Fixed(_) => FaceSize::Fixed(size),
        FaceSize::ByScreen { .. } => FaceSize::ByScreen { max: size },
    }
}

/// `[reflections.schedule]`: a policy (its own defaults when it changes), then its keys.
fn schedule(c: &Checker, spec: ScheduleSpec, from: Schedule) -> Result<Schedule, SceneError> {
    let mut s = from;
    if let Some(p) = &spec.policy {
        s = match (p.get_ref().as_str(), from) {
            ("once", _) => Schedule::Once,
            ("fixed", Schedule::Fixed { .. }) | ("adaptive", Schedule::Adaptive { .. }) => from,
            ("fixed", _) => Schedule::Fixed {
                interval: 1,
                budget_faces: 0,
            },
            ("adaptive", _) => Schedule::Adaptive {
                error_budget: ADAPTIVE_ERROR_BUDGET,
                budget_share: ADAPTIVE_BUDGET_SHARE,
            },
            (other, _) => {
                return Err(c.error_at(
                    Some(p.span().start),
                    format!(
                        "reflections.schedule.policy: unknown policy '{}' (expected once, \
                         fixed or adaptive)",
                        framework::input_file::excerpt(other)
                    ),
                ))
            }
        };
    }
    let wrong = |key: &str, at: usize, owner: &str| {
        c.error_at(
            Some(at),
            format!("reflections.schedule.{key}: only the {owner} policy has it"),
        )
    };
    match &mut s {
        Schedule::Fixed {
            interval,
            budget_faces,
        } => {
            let name = "reflections.schedule.interval";
            *interval = c.integer(&spec.interval, name, *interval, 1, 1000)?;
            let name = "reflections.schedule.budget_faces";
            *budget_faces = c.integer(&spec.budget_faces, name, *budget_faces, 0, 1_000_000)?;
            for (key, v) in [
                ("error_budget", &spec.error_budget),
                ("budget_share", &spec.budget_share),
            ] {
                if let Some(v) = v {
                    return Err(wrong(key, v.span().start, "adaptive"));
                }
            }
        }
        Schedule::Adaptive {
            error_budget,
            budget_share,
        } => {
            let name = "reflections.schedule.error_budget";
            *error_budget =
                c.number(&spec.error_budget, name, *error_budget as f64, 0.0, 1.0)? as f32;
            let name = "reflections.schedule.budget_share";
            *budget_share =
                c.number(&spec.budget_share, name, *budget_share as f64, 0.0, 100.0)? as f32;
            for (key, v) in [
                ("interval", &spec.interval),
                ("budget_faces", &spec.budget_faces),
            ] {
                if let Some(v) = v {
                    return Err(wrong(key, v.span().start, "fixed"));
                }
            }
        }
        Schedule::Once => {
            let keys = [
                ("interval", spec.interval.as_ref().map(|v| v.span().start)),
                (
                    "budget_faces",
                    spec.budget_faces.as_ref().map(|v| v.span().start),
                ),
                (
                    "error_budget",
                    spec.error_budget.as_ref().map(|v| v.span().start),
                ),
                (
                    "budget_share",
                    spec.budget_share.as_ref().map(|v| v.span().start),
                ),
            ];
            if let Some((key, Some(at))) = keys.into_iter().find(|(_, at)| at.is_some()) {
                return Err(c.error_at(
                    Some(at),
                    format!("reflections.schedule.{key}: the once policy captures each map once"),
                ));
            }
        }
    }
    Ok(s)
}

/// `[reflections.surface]`.
fn surface(c: &Checker, spec: SurfaceSpec, from: Surface) -> Result<Surface, SceneError> {
    let mut s = from;
    if let Some(k) = &spec.kind {
        s = match (k.get_ref().as_str(), from) {
            ("mesh", _) => Surface::Mesh,
            ("exact", Surface::Exact { .. }) => from,
            ("exact", Surface::Mesh) => Surface::Exact {
                in_faces: FaceBubbles::Exact,
            },
            (other, _) => {
                return Err(c.error_at(
                    Some(k.span().start),
                    format!(
                        "reflections.surface.kind: unknown surface '{}' (expected mesh or exact)",
                        framework::input_file::excerpt(other)
                    ),
                ))
            }
        };
    }
    if let Some(f) = &spec.in_faces {
        let at = Some(f.span().start);
        let Surface::Exact { in_faces } = &mut s else {
            return Err(c.error_at(
                at,
                "reflections.surface.in_faces: only the exact surface has a choice (the mesh \
                 is drawn into faces as it is drawn in view)"
                    .into(),
            ));
        };
        *in_faces = match f.get_ref().as_str() {
            "exact" => FaceBubbles::Exact,
            "mesh" => FaceBubbles::WobbledMesh,
            other => {
                return Err(c.error_at(
                    at,
                    format!(
                        "reflections.surface.in_faces: unknown '{}' (expected exact or mesh)",
                        framework::input_file::excerpt(other)
                    ),
                ))
            }
        };
    }
    Ok(s)
}
