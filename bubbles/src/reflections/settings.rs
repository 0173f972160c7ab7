//! How reflections are kept up to date: one value, nested so that a combination the
//! code cannot run cannot be written down either.
//!
//! * [`Schedule`] — when faces are captured: once, every n-th frame (with a face budget:
//!   the report's section 4), or from an error budget within a share of the frame.
//! * [`FaceSize`] — a fixed face size, or one from the bubble's size on screen.
//! * [`Surface`] — the bubble as its wobbled mesh (the report's), or the true wobbled
//!   surface found per pixel; only the latter has a choice of how other bubbles are
//!   drawn into the cube faces.
//! * [`Freshness`] — a face out of date as soon as the scene moves, or valid until
//!   something it sees changes; only the latter can re-light a face on its kept
//!   G-buffer.
//! * [`Corrections`] — what a stale or lent map is corrected for.
//!
//! The presets ([`ReflectionSettings::preset`]) are the named points; a scene file's
//! `[reflections]` tables and the command line change one from there
//! (`cli/scene/reflection_keys.rs`), checked by the same rules.

use framework::render::CaptureMode;
use glam::Vec3;
use std::fmt;

/// When faces are captured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Schedule {
    /// Once, never again (the performance floor of live reflections: a static map).
    Once,
    /// Every probe every `interval`-th frame (probes staggered), at most `budget_faces`
    /// faces a frame (0: no limit), the least recently captured first.
    Fixed {
        /// Capture each map every n-th frame.
        interval: u32,
        /// At most this many faces a frame (0: no limit).
        budget_faces: u32,
    },
    /// From an error budget: each frame the probes whose stale faces cost the most
    /// error over time per unit of capture cost are captured (`schedule.rs`), until the
    /// expected error left is within `error_budget` or the frame's captures cost
    /// `budget_share` of its main view (both as `capture_cost.rs` estimates them).
    Adaptive {
        /// The allowed mean error from stale reflections over the bubbles' pixels
        /// (ꟻLIP units, the bench's bubble-pixel mean), as the staleness model
        /// ([`BUBBLE_STALENESS_ERROR`]) expects it.
        error_budget: f32,
        /// The share of the main view's estimated cost the captures may take (0: no
        /// limit).
        budget_share: f32,
    },
}

/// How large a probe's faces are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaceSize {
    /// Every face this size, texels.
    Fixed(u32),
    /// From the probe's largest bubble on screen: [`TEXELS_PER_RADIUS`] texels per
    /// pixel of radius, [`SMALL_FACE_TEXELS_PER_RADIUS`] for faces up to
    /// [`SMALL_FACE`]², as a power of two from [`MIN_FACE`] to `max`.
    ByScreen {
        /// The largest face, texels.
        max: u32,
    },
}

/// How a bubble's surface is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Surface {
    /// The wobbled sphere mesh (48×24), shaded with its interpolated vertex normals:
    /// the report's way. The outline is the mesh's.
    Mesh,
    /// The true wobbled surface found at each pixel by a ray cast from a shell mesh
    /// around it (`shaders/bubbles/common/surface_hit.glsl`): the outline, the rim and the
    /// normals are those of the surface at any tessellation, so the shells are
    /// tessellated by the bubble's size on screen.
    Exact {
        /// How the other bubbles are drawn into a cube face.
        in_faces: FaceBubbles,
    },
}

/// How a cube face draws the other bubbles, with the exact surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaceBubbles {
    /// As the main view draws them: the exact surface.
    Exact,
    /// As their mesh wobbled once a frame (transform feedback) with its vertex
    /// normals, by a program specialised for it: a bubble seen in another's reflection
    /// is a few texels across, seen through a film that reflects a few per cent.
    WobbledMesh,
}

/// Which captured faces are still valid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Freshness {
    /// Every face is out of date as soon as the scene is animated.
    Expiry,
    /// A face stays valid until something it sees changes — a node's bounds or a
    /// light's range entering its frustum, or its probe moving (`invalidation.rs`).
    Invalidation {
        /// A face whose geometry did not change is re-lit (a light that reaches it
        /// changed) or only re-composited on the G-buffer its probe keeps, instead of
        /// captured again (`CubeCapture::relightable`). Needs layered capture.
        relight: bool,
    },
}

/// What a map captured elsewhere or earlier is corrected for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Corrections {
    /// The parallax between where a map was captured (a stale map of a bubble that has
    /// moved, or a neighbour's lent while its own fills) and where it is looked up,
    /// against a box proxy of the courtyard (`shaders/bubbles/common/parallax.glsl`).
    pub parallax: bool,
    /// The lamps' change since a face was captured: each capture keeps the surface its
    /// lamps lit, and the bubble lights it with the lamps of now and of then
    /// (`shaders/bubbles/common/lamp_correction.glsl`). At most [`MAX_CORRECTED_LAMPS`]
    /// lights; with more, the app leaves it off and says so.
    pub lamps: bool,
}

/// How reflections are captured. Default: the report's scheme at 128² faces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReflectionSettings {
    /// When faces are captured.
    pub schedule: Schedule,
    /// How large they are.
    pub faces: FaceSize,
    /// Bubbles whose centres are closer than this share one map (0: no sharing).
    pub share_distance: f32,
    /// How the bubbles are drawn.
    pub surface: Surface,
    /// Which faces stay valid.
    pub freshness: Freshness,
    /// What stale and lent maps are corrected for.
    pub corrections: Corrections,
    /// Six passes a cube map, or one layered pass (the same image).
    pub capture: CaptureMode,
}

impl Default for ReflectionSettings {
    fn default() -> Self {
        ReflectionSettings {
            schedule: Schedule::Fixed {
                interval: 1,
                budget_faces: 0,
            },
            faces: FaceSize::Fixed(128),
            share_distance: 0.0,
            surface: Surface::Mesh,
            freshness: Freshness::Expiry,
            corrections: Corrections::default(),
            capture: CaptureMode::SixPasses,
        }
    }
}

/// Mean ꟻLIP over the bubbles' pixels that one frame of staleness of their maps adds,
/// in the animated courtyard (measured: `docs/reflections.md`, *The schedule*).
pub const BUBBLE_STALENESS_ERROR: f32 = 0.0057;
/// The adaptive preset's error budget (ꟻLIP over the bubbles' pixels).
pub const ADAPTIVE_ERROR_BUDGET: f32 = 0.004;
/// The adaptive preset's capture budget, a share of the main view's estimated cost (the
/// cost model is fitted to wall time, `capture_cost.rs`, so it is a share of time). The
/// bench (640×360, bubble-pixel mean seeded / busy): 0.5 gives 0.0168 / 0.0194, 0.6
/// 0.0160 / 0.0175, 0.9 0.0148 / 0.0162 at 1.15–1.24× the frame of 0.6 (0.5: 0.80–0.91×;
/// a run before, 0.4 gave 0.0176 / 0.0205). 0.6 is the cheapest share within the error
/// the default had when issue 27 asked for speed (0.0166 / 0.0194) on both scenes
/// (`docs/reflections.md`, *Today's results*).
pub const ADAPTIVE_BUDGET_SHARE: f32 = 0.6;
/// The most lights the lamp correction takes (the size of the bubble program's lamp
/// arrays, `LampNow` and `LampThen`: `reflections/lamp_history.rs`).
pub const MAX_CORRECTED_LAMPS: usize = 16;
/// The frames of lamps the lamp correction remembers: a face older than this is not
/// corrected (`reflections/lamp_history.rs`).
pub const LAMP_HISTORY_FRAMES: u32 = 256;
/// Smallest face size chosen by screen size.
pub const MIN_FACE: u32 = 16;
/// The largest face [`SMALL_FACE_TEXELS_PER_RADIUS`] applies to.
pub const SMALL_FACE: u32 = 32;
/// Face texels per pixel of the bubble's radius on screen: a mirror sphere of radius
/// r pixels turns its reflection by 2/r radians per pixel at its centre, and a face of
/// n texels spans π/2, so π/4 ≈ 0.79 texels per pixel of radius give a texel per pixel;
/// 2 gives a texel per pixel across the diameter.
pub const TEXELS_PER_RADIUS: f32 = 2.0;
/// The same for small faces: a small face's texel is one sample of what it sees, and
/// its aliasing is most of a small bubble's error even when fresh, while its texels are
/// cheap next to its draws (`capture_cost.rs`). A bubble of more than 4 pixels' radius
/// gets at least 32² faces.
pub const SMALL_FACE_TEXELS_PER_RADIUS: f32 = 4.0;

/// The preset names accepted by `--reflections` and `[reflections] preset`.
pub const PRESETS: [&str; 4] = ["every-frame", "reference", "off", "adaptive"];

impl ReflectionSettings {
    /// A named preset: `every-frame` (the report's scheme at `face_size`), `reference`
    /// (the same at 512² with the exact surface), `off` (captured once, the exact
    /// surface) or `adaptive` (the demo's default; layered capture where the driver has
    /// it). The first three capture in six passes, as the report did.
    ///
    /// `off` draws the exact surface, as `adaptive` does: drawn as the polygon around
    /// its silhouette it costs less than the report's 48×24 mesh (whose 2 304 triangles
    /// a wall were most of that frame's bubbles on llvmpipe) and is closer to the truth,
    /// and `off` against `adaptive` is then what live reflections cost, like for like.
    pub fn preset(name: &str, face_size: u32) -> Result<Self, String> {
        let every = ReflectionSettings {
            faces: FaceSize::Fixed(face_size),
            ..Default::default()
        };
        match name {
            "every-frame" => Ok(every),
            "reference" => Ok(ReflectionSettings {
                faces: FaceSize::Fixed(512),
                surface: Surface::Exact {
                    in_faces: FaceBubbles::Exact,
                },
                ..every
            }),
            "off" => Ok(ReflectionSettings {
                schedule: Schedule::Once,
                surface: Surface::Exact {
                    in_faces: FaceBubbles::WobbledMesh,
                },
                ..every
            }),
            "adaptive" => Ok(ReflectionSettings {
                schedule: Schedule::Adaptive {
                    error_budget: ADAPTIVE_ERROR_BUDGET,
                    budget_share: ADAPTIVE_BUDGET_SHARE,
                },
                faces: FaceSize::ByScreen {
                    max: face_size.max(128),
                },
                share_distance: 0.0,
                surface: Surface::Exact {
                    in_faces: FaceBubbles::WobbledMesh,
                },
                freshness: Freshness::Invalidation { relight: true },
                corrections: Corrections {
                    parallax: true,
                    lamps: true,
                },
                capture: CaptureMode::Layered,
            }),
            other => Err(format!(
                "unknown reflections preset '{}' (expected {})",
                framework::input_file::excerpt(other),
                PRESETS.join(", ")
            )),
        }
    }

    /// The largest face size a probe may have.
    pub fn max_face(&self) -> u32 {
        match self.faces {
            FaceSize::Fixed(s) => s,
            FaceSize::ByScreen { max } => max,
        }
    }

    /// The face size a probe starts with (by screen size: the smallest, growing on its
    /// first capture).
    pub fn first_face(&self) -> u32 {
        match self.faces {
            FaceSize::Fixed(s) => s,
            FaceSize::ByScreen { .. } => MIN_FACE,
        }
    }

    /// The face size for a probe whose largest bubble has `radius_px` on screen.
    pub fn face_size_for(&self, radius_px: f32) -> u32 {
        let max = match self.faces {
            FaceSize::Fixed(s) => return s,
            FaceSize::ByScreen { max } => max,
        };
        let texels = |per_radius: f32| (per_radius * radius_px).clamp(1.0, 1e6).ceil() as u32;
        let small = texels(SMALL_FACE_TEXELS_PER_RADIUS).min(SMALL_FACE);
        let wanted = texels(TEXELS_PER_RADIUS).max(small);
        wanted
            .next_power_of_two()
            .clamp(MIN_FACE, max.max(MIN_FACE))
    }

    /// Whether a budget limits the faces of a frame (then empty maps fill over frames,
    /// their bubbles borrowing a neighbour's map meanwhile).
    pub fn limits_faces(&self) -> bool {
        match self.schedule {
            Schedule::Once => false,
            Schedule::Fixed { budget_faces, .. } => budget_faces > 0,
            Schedule::Adaptive { budget_share, .. } => budget_share > 0.0,
        }
    }

    /// Whether faces are kept until what they see changes.
    pub fn invalidates(&self) -> bool {
        matches!(self.freshness, Freshness::Invalidation { .. })
    }

    /// Whether probes keep their G-buffers and re-light.
    pub fn relights(&self) -> bool {
        self.freshness == Freshness::Invalidation { relight: true }
    }

    /// Whether the main view draws the exact surface.
    pub fn exact_surface(&self) -> bool {
        matches!(self.surface, Surface::Exact { .. })
    }

    /// Whether cube faces draw the other bubbles as meshes wobbled once a frame.
    pub fn face_bubbles_as_mesh(&self) -> bool {
        self.surface
            == Surface::Exact {
                in_faces: FaceBubbles::WobbledMesh,
            }
    }
}

impl fmt::Display for ReflectionSettings {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self.schedule {
            Schedule::Once => write!(f, "once")?,
            Schedule::Fixed {
                interval,
                budget_faces,
            } => {
                write!(f, "every {interval} frame(s)")?;
                if budget_faces > 0 {
                    write!(f, ", ≤ {budget_faces} faces/frame")?;
                }
            }
            Schedule::Adaptive {
                error_budget,
                budget_share,
            } => {
                write!(f, "adaptive (error budget {error_budget}")?;
                if budget_share > 0.0 {
                    write!(
                        f,
                        ", captures ≤ {budget_share}× the main view by the cost model"
                    )?;
                }
                write!(f, ")")?;
            }
        }
        match self.faces {
            FaceSize::Fixed(s) => write!(f, ", faces {s}")?,
            FaceSize::ByScreen { max } => write!(f, ", faces by screen size up to {max}")?,
        }
        if self.share_distance > 0.0 {
            write!(f, ", shared within {}", self.share_distance)?;
        }
        match self.surface {
            Surface::Mesh => write!(f, ", mesh surface")?,
            Surface::Exact { in_faces } => {
                write!(f, ", exact surface")?;
                if in_faces == FaceBubbles::WobbledMesh {
                    write!(f, " (meshes in faces)")?;
                }
            }
        }
        match self.freshness {
            Freshness::Expiry => {}
            Freshness::Invalidation { relight } => {
                write!(f, ", invalidation")?;
                if relight {
                    write!(f, ", re-lit on kept G-buffers")?;
                }
            }
        }
        if self.corrections.parallax {
            write!(f, ", parallax-corrected")?;
        }
        if self.corrections.lamps {
            write!(f, ", lamp-corrected")?;
        }
        write!(f, ", {} capture", self.capture.name())
    }
}

/// Groups bubbles whose rest centres are closer than `distance` (greedy, in order: a
/// bubble joins the first group whose first member is near enough). Groups are made
/// once, from rest positions, so they do not change from frame to frame.
pub fn share_groups(centres: &[Vec3], distance: f32) -> Vec<Vec<usize>> {
    if distance <= 0.0 {
        // No sharing: one group each (and no N² search through the groups).
        return (0..centres.len()).map(|i| vec![i]).collect();
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (i, c) in centres.iter().enumerate() {
        match groups
            .iter_mut()
            .find(|g| (centres[g[0]] - *c).length() < distance)
        {
            Some(g) => g.push(i),
            None => groups.push(vec![i]),
        }
    }
    groups
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_and_their_names() {
        for p in PRESETS {
            ReflectionSettings::preset(p, 128).unwrap();
        }
        assert_eq!(
            ReflectionSettings::preset("reference", 64)
                .unwrap()
                .max_face(),
            512
        );
        assert!(ReflectionSettings::preset("fast", 64).is_err());
        let adaptive = ReflectionSettings::preset("adaptive", 64).unwrap();
        assert!(adaptive.relights() && adaptive.face_bubbles_as_mesh());
        assert_eq!(adaptive.max_face(), 128);
    }

    #[test]
    fn face_size_follows_screen_size() {
        let s = ReflectionSettings {
            faces: FaceSize::ByScreen { max: 256 },
            ..Default::default()
        };
        assert_eq!(s.face_size_for(3.0), MIN_FACE);
        assert_eq!(s.face_size_for(20.0), 64);
        assert_eq!(s.face_size_for(5000.0), 256);
        assert_eq!(ReflectionSettings::default().face_size_for(5000.0), 128);
    }

    #[test]
    fn small_faces_get_more_texels_per_radius_up_to_the_small_limit() {
        let adaptive = ReflectionSettings::preset("adaptive", 128).unwrap();
        // 1–4 pixels: 16² (a bubble of a few pixels shows no detail); 4–8 pixels: 32²
        // at four texels per pixel of radius (two would give 16²).
        for r in [1.0, 3.0, 4.0] {
            assert_eq!(adaptive.face_size_for(r), MIN_FACE, "radius {r}");
        }
        assert_eq!(adaptive.face_size_for(6.0), SMALL_FACE);
        // Above the small limit the rule is the rest's: 20 px → 40 → 64², not 128².
        assert_eq!(adaptive.face_size_for(20.0), 64);
        assert_eq!(adaptive.face_size_for(5000.0), 128);
    }

    #[test]
    fn only_budgets_limit_the_faces_of_a_frame() {
        assert!(ReflectionSettings::preset("adaptive", 128)
            .unwrap()
            .limits_faces());
        assert!(!ReflectionSettings::default().limits_faces());
        let faces = ReflectionSettings {
            schedule: Schedule::Fixed {
                interval: 1,
                budget_faces: 3,
            },
            ..Default::default()
        };
        assert!(faces.limits_faces());
    }

    #[test]
    fn sharing_groups_near_bubbles_only() {
        let c = [
            Vec3::ZERO,
            Vec3::new(0.5, 0.0, 0.0),
            Vec3::new(5.0, 0.0, 0.0),
            Vec3::new(5.2, 0.0, 0.0),
        ];
        assert_eq!(share_groups(&c, 1.0), vec![vec![0, 1], vec![2, 3]]);
        assert_eq!(share_groups(&c, 0.0).len(), 4);
    }
}
