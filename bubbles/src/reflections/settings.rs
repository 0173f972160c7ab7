//! Keeping the bubbles' reflections up to date at a fraction of the report's cost.
//!
//! The report's scheme is six faces of every bubble's cube map, every frame; its
//! section 4 proposes updating every n-th frame, updating only a few per frame, and
//! sharing one map between bubbles close together. Each is a knob here, plus face size
//! and tessellation chosen by the bubble's size on screen, and an `adaptive` policy that
//! spends a per-frame capture budget where it cuts the most error over the bubbles'
//! pixels (`schedule.rs`). The benchmark (`bubbles bench`) measures what each costs and
//! buys.
//!
//! A *probe* is one cube map and the bubbles that sample it (one bubble, or several
//! when shared). Each face remembers when it was last captured; a face is *due* when the
//! policy says so, and the per-frame budget chooses among the due faces.

use framework::render::CaptureMode;
use glam::Vec3;
use std::fmt;
use std::str::FromStr;

/// Which faces to capture when.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Policy {
    /// Capture once, never update (the performance floor: a static environment map).
    Off,
    /// Every probe every `interval`-th frame (staggered), within the face budget.
    Fixed,
    /// From an error budget: each frame the probes whose stale faces cost the most
    /// error over time per unit of capture cost are captured (`schedule.rs`), until the
    /// expected error left is within the budget or the frame's capture budget
    /// (`budget_share`) is spent; face size follows the bubbles' size on screen.
    Adaptive {
        /// The allowed mean error from stale reflections over the bubbles' pixels
        /// (ꟻLIP units, the bench's `flip_bubbles_mean`), as the staleness model
        /// ([`BUBBLE_STALENESS_ERROR`]) expects it.
        error_budget: f32,
    },
}

/// Which due faces the face budget of the fixed policy takes first (the adaptive policy
/// ranks by expected error per cost instead).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Priority {
    /// The least recently captured face first.
    RoundRobin,
    /// The face of the probe largest on screen first (ties: oldest).
    ScreenSize,
}

/// How reflections are captured. Defaults: the report's scheme at 128² faces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReflectionSettings {
    /// The policy.
    pub policy: Policy,
    /// Face size in texels (with `face_by_screen`, the largest allowed).
    pub face_size: u32,
    /// Choose each probe's face size from its size on screen.
    pub face_by_screen: bool,
    /// With `face_by_screen`: face texels per pixel of the bubble's radius on screen.
    /// A mirror sphere of radius r pixels turns its reflection by 2/r radians per pixel
    /// at its centre (least, toward the rim more), and a face of n texels spans π/2, so
    /// π/4 ≈ 0.79 texels per pixel of radius already give a texel per pixel. The report
    /// had no such rule; 2 (a texel per pixel across the diameter) was this project's
    /// first.
    pub face_texels_per_radius: f32,
    /// With `face_by_screen`: face texels per pixel of radius for the small faces, up
    /// to [`SMALL_FACE`]² (a probe gets the larger of the two sizes). A small face's
    /// texel is one sample of what it sees, and its aliasing — edges, the bulbs — is
    /// most of a small bubble's error even when the face is fresh; its texels are cheap
    /// next to its draws (`capture_cost.rs`). The adaptive preset's
    /// [`ADAPTIVE_SMALL_FACE_TEXELS_PER_RADIUS`]; the same as `face_texels_per_radius`
    /// (no effect) otherwise.
    pub small_face_texels_per_radius: f32,
    /// Capture each probe every n-th frame (`Fixed`).
    pub interval: u32,
    /// At most this many faces per frame (0: no limit).
    pub budget_faces: u32,
    /// Adaptive: the captures of a frame may cost at most this share of its main view,
    /// both as the cost model estimates them (`capture_cost.rs`; 0: no limit).
    pub budget_share: f32,
    /// Which faces the budget takes first.
    pub priority: Priority,
    /// Bubbles whose centres are closer than this share one cube map (0: no sharing).
    pub share_distance: f32,
    /// Choose each bubble's sphere tessellation from its size on screen.
    pub lod_by_screen: bool,
    /// Draw every bubble with the finest tessellation (the reference's quality).
    pub fine_tessellation: bool,
    /// Compute the wobbled surface's normal at each pixel instead of interpolating the
    /// mesh's vertex normals (the report's way): shading then no longer depends on the
    /// tessellation, only the silhouette does.
    pub pixel_normals: bool,
    /// Find the true wobbled surface at each pixel (a ray cast from a shell mesh around
    /// it, `shaders/bubbles/common/surface_hit.glsl`) instead of drawing the mesh as the
    /// surface: the outline, the rim and the normals are then those of the surface at
    /// any tessellation. Implies per-pixel normals.
    pub exact_surface: bool,
    /// With the mesh as the surface (no `exact_surface`): wobble each bubble's mesh once
    /// a frame into a buffer (transform feedback, `shaders/bubbles/bubble_wobble.vs`) and draw
    /// that in the main view and every cube face, instead of evaluating the noise per
    /// vertex in every draw. The same image.
    pub wobble_once: bool,
    /// In cube faces, draw the other bubbles as their mesh wobbled once a frame
    /// (transform feedback) and shaded with its vertex normals, instead of as the main
    /// view draws them (the exact surface, found per pixel). A bubble seen in another's
    /// reflection is a few texels across and is seen through a film that reflects a
    /// few per cent; the noise then leaves the per-draw vertex and fragment stages of
    /// every capture, where llvmpipe spent 70 % of a capture on it (`capture_cost.rs`).
    pub face_bubbles_as_mesh: bool,
    /// Keep a captured face until something it sees changes (a node's bounds or a
    /// light's range entering its frustum, or its probe moving), instead of treating
    /// every face as out of date once the scene is animated (`invalidation.rs`).
    pub invalidation: bool,
    /// Correct a map captured somewhere else — a stale map of a bubble that has moved
    /// since, or a neighbour's map lent while its own fills — for the parallax between
    /// the two centres, against a box proxy of the environment (Lagarde & Zanuttini
    /// 2012; `shaders/bubbles/common/parallax.glsl`). The proxy is the courtyard's walled
    /// interior; without the courtyard everything reflected is at infinity or small
    /// and nothing is corrected.
    pub parallax_correction: bool,
    /// With invalidation and layered capture: each probe keeps its G-buffer and light
    /// accumulation, and a face whose geometry did not change is re-lit (a light that
    /// reaches it changed) or only re-composited (only the bubbles drawn after the
    /// composite changed) instead of rendered again (`CubeCapture::relightable`).
    pub relight: bool,
    /// Correct a face captured some frames ago for how the lamps changed since: each
    /// capture keeps the surface its lamps lit (`CubeCapture::with_lookup_maps`), and
    /// the bubble lights it with the lamps of now and of the capture's frame and adds
    /// the difference (`shaders/bubbles/common/lamp_correction.glsl`). A fresh face is the map
    /// itself. Needs the world's lights to fit the shader's table
    /// ([`MAX_CORRECTED_LAMPS`]); with more, the app leaves it off (and says so).
    pub lamp_correction: bool,
    /// Six passes a cube map, or one layered pass (the same image; where the driver
    /// lacks `GL_ARB_shader_viewport_layer_array`, six passes are used).
    pub capture: CaptureMode,
}

impl Default for ReflectionSettings {
    fn default() -> Self {
        ReflectionSettings {
            policy: Policy::Fixed,
            face_size: 128,
            face_by_screen: false,
            face_texels_per_radius: 2.0,
            small_face_texels_per_radius: 2.0,
            interval: 1,
            budget_faces: 0,
            budget_share: 0.0,
            priority: Priority::RoundRobin,
            share_distance: 0.0,
            lod_by_screen: false,
            fine_tessellation: false,
            pixel_normals: false,
            exact_surface: false,
            wobble_once: false,
            face_bubbles_as_mesh: false,
            invalidation: false,
            parallax_correction: false,
            relight: false,
            lamp_correction: false,
            capture: CaptureMode::SixPasses,
        }
    }
}

/// Mean ꟻLIP over the bubbles' pixels that one frame of staleness of their maps adds,
/// in the animated courtyard: a diagnostic `bubbles bench` run on the default scene
/// (maps captured only in the warm-up, 7.5 frames old on average) measured 0.0035 a
/// frame from the moving courtyard and 0.0022 from the other bubbles' wobble and drift.
/// (The policy's first model, 0.005 of *whole-image* error a frame for a bubble filling
/// the screen, was fitted to the whole image, where the other pixels dilute it.)
pub const BUBBLE_STALENESS_ERROR: f32 = 0.0057;
/// The adaptive preset's capture budget: a share of the estimated cost of the main
/// view. The bound is 1.5× the frame without live captures. In the steady-state
/// bench run of the layered mip levels (README, *Steady state*): 0.3 ran at 1.27× the
/// floor seeded and 1.23× busy for a bubble-pixel mean of 0.0175 / 0.0215; 0.4 at 1.58×
/// (spread 25 %; 1.32× in the run before) and 1.36× for 0.0163 / 0.0197. With the small
/// faces' texels doubled (`small_face_texels_per_radius`) each face costs more, and
/// one-frame checks put the busy scene at 0.0207 with 0.3 and 0.0196 with 0.35. The
/// steady-state run after it: 0.3 0.0172 / 0.0213 at 1.31× / 1.28×, 0.35 0.0166 / 0.0194
/// at 1.29× / 1.46× (the busy scene's captures cost 1.31× their estimate: it has twelve
/// lights, the model no term for them), 0.4 0.0163 / 0.0189 at 1.37× / 1.39×. 0.35 is
/// the smallest share within the error bounds on both scenes.
pub const ADAPTIVE_BUDGET_SHARE: f32 = 0.35;
/// The most lights the lamp correction takes (its table's width:
/// `app/lamp_history.rs`).
pub const MAX_CORRECTED_LAMPS: usize = 16;
/// The frames of lamps the lamp correction remembers: a face older than this is not
/// corrected (`app/lamp_history.rs`).
pub const LAMP_HISTORY_FRAMES: u32 = 256;
/// Smallest face size chosen by screen size.
pub const MIN_FACE: u32 = 16;
/// The largest face `small_face_texels_per_radius` applies to.
pub const SMALL_FACE: u32 = 32;
/// The adaptive preset's texels per pixel of radius for small faces: twice the rest's,
/// so a bubble of more than 4 pixels' radius gets at least 32² faces. One frame at the
/// bench's first timed instants (t = 2.0, 2.1, 2.18 s; 117 frames before each;
/// `docs/bench/one-frame/`): the busy scene, whose bubbles are 5–12 pixels in radius,
/// 0.0220 → 0.0207 mean at the same budget, every face fresh 0.0165 → 0.0147; the
/// seeded one 0.0179 → 0.0173. Bubbles of 4 pixels or less keep 16², so 5000 bubbles,
/// most of 1–3 pixels, start with the same memory; those over 4 pixels grow to 32² on
/// their first capture (README, *Scaling*).
pub const ADAPTIVE_SMALL_FACE_TEXELS_PER_RADIUS: f32 = 4.0;

/// The preset names accepted by `--reflections` and `[reflections] preset`.
pub const PRESETS: [&str; 4] = ["every-frame", "reference", "off", "adaptive"];

impl ReflectionSettings {
    /// A named preset: `every-frame` (the report's scheme at `face_size`), `reference`
    /// (the same at 512²), `off` (captured once) or `adaptive` (the demo's default;
    /// layered capture where the driver has it). The first three capture in six
    /// passes, as the report did.
    pub fn preset(name: &str, face_size: u32) -> Result<Self, String> {
        let every = ReflectionSettings {
            face_size,
            ..Default::default()
        };
        match name {
            "every-frame" => Ok(every),
            "reference" => Ok(ReflectionSettings {
                face_size: 512,
                pixel_normals: true,
                exact_surface: true,
                ..every
            }),
            "off" => Ok(ReflectionSettings {
                policy: Policy::Off,
                ..every
            }),
            "adaptive" => Ok(ReflectionSettings {
                policy: Policy::Adaptive {
                    error_budget: 0.004,
                },
                face_size: face_size.max(128),
                face_by_screen: true,
                small_face_texels_per_radius: ADAPTIVE_SMALL_FACE_TEXELS_PER_RADIUS,
                // Captures at most about this share of the frame without them
                // (`capture_cost.rs`), faces ranked by error over time per cost.
                budget_share: ADAPTIVE_BUDGET_SHARE,
                // The same image as six passes, and as fast or faster (`bubbles bench`).
                capture: CaptureMode::Layered,
                // The true surface found at each pixel from a shell around it: even
                // the finest mesh drawn as the surface misses the
                // wobble's ripples by 2 % of the radius (`bubbles bench`, rows
                // `seed-exact-surface` and `adaptive-0.004-mesh-surface`).
                pixel_normals: true,
                exact_surface: true,
                // The shell's tessellation no longer shows: coarse shells for small
                // bubbles save vertices (`adaptive-0.004-one-mesh`).
                lod_by_screen: true,
                // Bubbles in a reflection need not be exact
                // (`adaptive-0.004-layered-exact-in-faces`).
                face_bubbles_as_mesh: true,
                // A face nothing changed in is not captured again (`invalidation.rs`).
                invalidation: true,
                parallax_correction: true,
                // A face whose geometry did not change keeps its G-buffer.
                relight: true,
                // A stale face corrected for the lamps' motion since its capture
                // (`adaptive-0.004-layered-no-lamp-correction`).
                lamp_correction: true,
                ..every
            }),
            other => Err(format!(
                "unknown reflections preset '{}' (expected {})",
                framework::input_file::excerpt(other),
                PRESETS.join(", ")
            )),
        }
    }

    /// Whether the meshes are wobbled once a frame (`wobble_once`; with the exact
    /// surface the vertex stage computes no wobble to share).
    pub fn wobbles_once(&self) -> bool {
        self.wobble_once && !self.exact_surface
    }

    /// Whether probes keep their G-buffers and re-light (`relight` needs invalidation to
    /// know what changed, and layered capture: the kept G-buffer is a layered one).
    pub fn relights(&self) -> bool {
        self.relight && self.invalidation && self.capture == CaptureMode::Layered
    }

    /// The face size for a probe whose largest bubble has `radius_px` on screen.
    pub fn face_size_for(&self, radius_px: f32) -> u32 {
        if !self.face_by_screen {
            return self.face_size;
        }
        // `face_texels_per_radius` texels per pixel of radius, or for a small face
        // `small_face_texels_per_radius` (the larger), rounded up to a power of two.
        let texels = |per_radius: f32| (per_radius * radius_px).clamp(1.0, 1e6).ceil() as u32;
        let small = texels(self.small_face_texels_per_radius).min(SMALL_FACE);
        let wanted = texels(self.face_texels_per_radius).max(small);
        wanted
            .next_power_of_two()
            .clamp(MIN_FACE, self.face_size.max(MIN_FACE))
    }

    /// Whether a budget limits the faces of a frame (then empty maps fill over frames,
    /// their bubbles borrowing a neighbour's map meanwhile).
    pub fn limits_faces(&self) -> bool {
        self.budget_faces > 0 || (self.budget_share > 0.0 && self.policy != Policy::Fixed)
    }
}

impl fmt::Display for ReflectionSettings {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self.policy {
            Policy::Off => write!(f, "off")?,
            Policy::Fixed => write!(f, "every {} frame(s)", self.interval)?,
            Policy::Adaptive { error_budget } => {
                write!(f, "adaptive (error budget {error_budget})")?
            }
        }
        write!(
            f,
            ", faces {}{}",
            self.face_size,
            if self.face_by_screen {
                " max, by screen size"
            } else {
                ""
            }
        )?;
        if self.budget_faces > 0 {
            write!(f, ", ≤ {} faces/frame", self.budget_faces)?;
        }
        if self.budget_share > 0.0 && matches!(self.policy, Policy::Adaptive { .. }) {
            write!(
                f,
                ", captures ≤ {}× the main view (estimated)",
                self.budget_share
            )?;
        }
        if self.share_distance > 0.0 {
            write!(f, ", shared within {}", self.share_distance)?;
        }
        if self.invalidation {
            write!(f, ", invalidation")?;
        }
        if self.parallax_correction {
            write!(f, ", parallax-corrected")?;
        }
        if self.relights() {
            write!(f, ", re-lit on kept G-buffers")?;
        }
        if self.lamp_correction {
            write!(f, ", lamp-corrected")?;
        }
        if self.wobbles_once() {
            write!(f, ", wobbled once per frame")?;
        }
        if self.face_bubbles_as_mesh {
            write!(f, ", bubbles in faces as wobbled meshes")?;
        }
        if self.exact_surface {
            write!(f, ", exact surface per pixel")?;
        } else if self.pixel_normals {
            write!(f, ", normals per pixel")?;
        }
        if self.lod_by_screen {
            write!(f, ", tessellation by screen size")?;
        } else if self.fine_tessellation {
            write!(f, ", finest sphere mesh")?;
        }
        write!(f, ", {} capture", self.capture.name())
    }
}

impl FromStr for Priority {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "round-robin" => Ok(Priority::RoundRobin),
            "screen-size" => Ok(Priority::ScreenSize),
            _ => Err(format!(
                "unknown priority '{}' (expected round-robin or screen-size)",
                framework::input_file::excerpt(s)
            )),
        }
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
        let near = groups
            .iter_mut()
            .find(|g| distance > 0.0 && (centres[g[0]] - *c).length() < distance);
        match near {
            Some(g) => g.push(i),
            None => groups.push(vec![i]),
        }
    }
    groups
}

/// One face that may be captured this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaceCandidate {
    /// The probe.
    pub probe: usize,
    /// The face index (GL order).
    pub face: usize,
    /// Frames since it was captured (`u32::MAX`: never).
    pub age: u32,
    /// The probe's radius on screen, pixels.
    pub radius_px: f32,
}

/// Picks which of the due faces to capture: all of them without a budget; with one,
/// faces never captured first (their bubbles borrow a neighbour's map meanwhile), then
/// in priority order, up to `budget`.
pub fn choose_faces(
    mut due: Vec<FaceCandidate>,
    budget: u32,
    priority: Priority,
) -> Vec<FaceCandidate> {
    if budget == 0 {
        return due;
    }
    let key = |c: &FaceCandidate| match priority {
        Priority::RoundRobin => c.age as f32,
        Priority::ScreenSize => c.radius_px.max(1e-3) * (1.0 + c.age.min(1 << 20) as f32),
    };
    due.sort_by(|a, b| {
        (b.age == u32::MAX)
            .cmp(&(a.age == u32::MAX))
            .then(key(b).total_cmp(&key(a)))
            .then(a.probe.cmp(&b.probe))
            .then(a.face.cmp(&b.face))
    });
    due.truncate(budget as usize);
    due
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
                .face_size,
            512
        );
        assert!(ReflectionSettings::preset("fast", 64).is_err());
    }

    #[test]
    fn face_size_follows_screen_size() {
        let s = ReflectionSettings {
            face_by_screen: true,
            face_size: 256,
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
        let two = ReflectionSettings {
            small_face_texels_per_radius: 2.0,
            ..adaptive
        };
        // 1–4 pixels: 16² either way (a bubble of a few pixels shows no detail).
        for r in [1.0, 3.0, 4.0] {
            assert_eq!(adaptive.face_size_for(r), MIN_FACE, "radius {r}");
        }
        // 4–8 pixels: 16² at two texels per pixel of radius, 32² at four.
        assert_eq!(two.face_size_for(6.0), 16);
        assert_eq!(adaptive.face_size_for(6.0), SMALL_FACE);
        // Above the small limit the rule is the rest's: 20 px → 40 → 64², not 128².
        assert_eq!(adaptive.face_size_for(20.0), 64);
        assert_eq!(two.face_size_for(20.0), 64);
        assert_eq!(adaptive.face_size_for(5000.0), 128);
    }

    #[test]
    fn only_budgets_limit_the_faces_of_a_frame() {
        assert!(ReflectionSettings::preset("adaptive", 128)
            .unwrap()
            .limits_faces());
        assert!(!ReflectionSettings::default().limits_faces());
        let fixed_ms = ReflectionSettings {
            budget_share: 0.5,
            ..Default::default()
        };
        assert!(
            !fixed_ms.limits_faces(),
            "the fixed policy has no cost budget"
        );
        let faces = ReflectionSettings {
            budget_faces: 3,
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

    #[test]
    fn budget_takes_never_captured_then_by_priority() {
        let f = |probe, face, age| FaceCandidate {
            probe,
            face,
            age,
            radius_px: 10.0,
        };
        let due = vec![f(0, 0, 3), f(0, 1, 9), f(1, 0, u32::MAX), f(1, 1, 1)];
        let chosen = choose_faces(due.clone(), 2, Priority::RoundRobin);
        assert_eq!(chosen, vec![f(1, 0, u32::MAX), f(0, 1, 9)]);
        assert_eq!(choose_faces(due.clone(), 0, Priority::RoundRobin).len(), 4);
        let big = FaceCandidate {
            radius_px: 100.0,
            ..f(2, 3, 1)
        };
        let mut with_big = due;
        with_big.push(big);
        let chosen = choose_faces(with_big, 2, Priority::ScreenSize);
        assert_eq!(
            chosen[1], big,
            "a big bubble's face before older faces of small ones"
        );
    }
}
