//! Which cube faces to capture this frame: the reflection policy as a pure function.
//!
//! The frame hands in what it knows of each probe ([`ProbeView`]: whether its bubbles
//! are seen and sample reflections, how large they are on screen, each face's age and
//! whether it already shows the current scene); [`due_faces`] answers with the faces
//! to capture, after the per-frame budget. No GL, no world: unit-tested below.
//!
//! The adaptive policy ranks stale faces by what they cost the frame's error over time.
//! A face of a probe whose bubbles cover a share `w` of all the bubbles' pixels on
//! screen adds about `w / 6 · BUBBLE_STALENESS_ERROR · age` to the mean error over those
//! pixels (a sphere's reflection spreads its pixels over the six faces about evenly).
//! Refreshing a face every `P` frames at cost `c` keeps it `P / 2` frames stale on
//! average for `c / P` a frame; the refresh periods that give the least total error
//! for a given cost per frame are `P ∝ √(c / w)` (minimise `Σ w P / 2` with
//! `Σ c / P` fixed). A schedule reaches them by capturing, each frame, the faces
//! highest in `age · √(w / c)`: a face comes up when its age reaches a common multiple
//! of its own `√(c / w)`. (Capturing by the error a face removes this frame,
//! `w · age / c`, would refresh in proportion to `w / c` and over-serve the large
//! bubbles; with equal costs this index is radius × age.)
//! A probe's stale faces go together (a layered capture draws them in one pass), ranked
//! by the same index over them; probes are taken in that order while the expected
//! error left is over the error budget and the frame's capture budget lasts
//! (`budget_share` of the main view's estimated cost, `capture_cost.rs`).

use super::capture_cost::{capture_ms, CaptureLoad};
use super::settings::{ReflectionSettings, Schedule, BUBBLE_STALENESS_ERROR};

/// One face that may be captured this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaceCandidate {
    /// The probe.
    pub probe: usize,
    /// The face index (GL order).
    pub face: usize,
    /// Frames since it was captured (`u32::MAX`: never).
    pub age: u32,
}

/// One probe as the schedule sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeView {
    /// Whether any of its bubbles is in view in a mode that samples reflections.
    pub needed: bool,
    /// The largest radius on screen of its bubbles, pixels.
    pub radius_px: f32,
    /// The fraction of the screen its bubbles cover (0..1).
    pub coverage: f32,
    /// The face size it will be captured at.
    pub face_size: u32,
    /// Other bubbles' views its capture will draw per face
    /// (`Probe::predicted_bubble_views_per_face`).
    pub bubble_views_per_face: f32,
    /// Lights that reach it (each shaded at every texel of its faces).
    pub lights: u32,
    /// Frames since each face was captured (`u32::MAX`: never).
    pub age: [u32; 6],
    /// Whether each face already shows the scene as it is now.
    pub current: [bool; 6],
}

impl ProbeView {
    /// What its capture draws, as the cost model prices it.
    pub fn load(&self) -> CaptureLoad {
        CaptureLoad {
            face_size: self.face_size,
            bubble_views_per_face: self.bubble_views_per_face,
            lights: self.lights,
        }
    }
}

/// What the adaptive captures of a frame may spend: a share of the main view's
/// estimated cost, capped (in the window) by what a frame-time target leaves
/// (`frame_pacing.rs`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameBudget {
    /// The main view's estimated cost, ms (`capture_cost::main_view_ms`).
    pub main_view_ms: f32,
    /// The most the captures may cost, ms (infinite: not paced).
    pub cap_ms: f32,
}

/// The faces to capture this frame (frame number `frame_index`; `budget`, what the
/// adaptive policy's captures may spend), in capture order.
///
/// A face never captured is always due (first, within the budget). Otherwise only a
/// face that is not current can be due: every `interval`-th frame for the fixed policy
/// (staggered by probe, so probes take turns; its face budget then takes the least
/// recently captured), never once captured, and by expected error per cost for the
/// adaptive policy. Only probes that are needed count.
pub fn due_faces(
    settings: &ReflectionSettings,
    frame_index: u64,
    probes: &[ProbeView],
    budget: FrameBudget,
) -> Vec<FaceCandidate> {
    let (interval, budget_faces) = match settings.schedule {
        Schedule::Adaptive {
            error_budget,
            budget_share,
        } => {
            // A share of 0 asks for every stale face: no frame target holds it back.
            let budget_ms = if budget_share > 0.0 {
                (budget_share * budget.main_view_ms).min(budget.cap_ms)
            } else {
                f32::INFINITY
            };
            return by_error_per_cost(error_budget, budget_ms, probes);
        }
        Schedule::Fixed {
            interval,
            budget_faces,
        } => (Some(interval), budget_faces),
        Schedule::Once => (None, 0),
    };
    let mut due = Vec::new();
    for (p, probe) in probes.iter().enumerate() {
        if !probe.needed {
            continue;
        }
        let interval_due =
            interval.is_some_and(|n| (frame_index + p as u64).is_multiple_of(n.max(1) as u64));
        for face in 0..6 {
            let age = probe.age[face];
            if age == u32::MAX || (!probe.current[face] && interval_due) {
                due.push(candidate(p, face, probe));
            }
        }
    }
    oldest_first(due, budget_faces)
}

/// All of `due` without a budget; with one, faces never captured first (their bubbles
/// borrow a neighbour's map meanwhile), then the least recently captured, up to
/// `budget`.
pub fn oldest_first(mut due: Vec<FaceCandidate>, budget: u32) -> Vec<FaceCandidate> {
    if budget == 0 {
        return due;
    }
    due.sort_by(|a, b| {
        (b.age == u32::MAX)
            .cmp(&(a.age == u32::MAX))
            .then(b.age.cmp(&a.age))
            .then(a.probe.cmp(&b.probe))
            .then(a.face.cmp(&b.face))
    });
    due.truncate(budget as usize);
    due
}

fn candidate(p: usize, face: usize, probe: &ProbeView) -> FaceCandidate {
    FaceCandidate {
        probe: p,
        face,
        age: probe.age[face],
    }
}

/// The adaptive policy (see the module's comment), probe by probe: a probe's stale
/// faces are captured together (one layered pass draws them all, so a face more costs
/// less than a capture more), or its oldest ones where the budget has room for no
/// more. Probes with never-captured faces first, then by `√(error · age / cost)` over
/// their stale faces.
fn by_error_per_cost(
    error_budget: f32,
    budget_ms: f32,
    probes: &[ProbeView],
) -> Vec<FaceCandidate> {
    let needed = || probes.iter().enumerate().filter(|(_, v)| v.needed);
    let covered: f32 = needed().map(|(_, v)| v.coverage.max(0.0)).sum();
    let (mut spent, mut left) = (0.0, 0.0);
    let mut chosen = Vec::new();
    let mut stale = Vec::new();
    for (p, probe) in needed() {
        let share = if covered > 0.0 {
            probe.coverage.max(0.0) / covered
        } else {
            0.0
        };
        let cost = |n| capture_ms(probe.load(), n);
        let mut faces: Vec<FaceCandidate> = (0..6)
            .filter(|&f| probe.age[f] == u32::MAX || (!probe.current[f] && probe.age[f] > 0))
            .map(|f| candidate(p, f, probe))
            .collect();
        if faces.is_empty() {
            continue;
        }
        if faces.iter().any(|f| f.age == u32::MAX) {
            spent += cost(faces.len());
            chosen.extend(faces);
            continue;
        }
        // Oldest first, for when only some of them fit.
        faces.sort_by(|a, b| b.age.cmp(&a.age).then(a.face.cmp(&b.face)));
        let errors: Vec<f32> = faces
            .iter()
            .map(|f| share / 6.0 * BUBBLE_STALENESS_ERROR * f.age.min(1 << 20) as f32)
            .collect();
        let error: f32 = errors.iter().sum();
        let mean_age =
            faces.iter().map(|f| f.age.min(1 << 20) as f32).sum::<f32>() / faces.len() as f32;
        left += error;
        let index = (error * mean_age / cost(faces.len())).sqrt();
        stale.push((faces, errors, index, probe));
    }
    // Highest index first; ties by probe, so a frame is reproducible.
    stale.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0[0].probe.cmp(&b.0[0].probe)));
    for (faces, errors, _, probe) in stale {
        if left <= error_budget {
            break;
        }
        // As many of its faces as the budget has room for; a probe whose one face is
        // over the whole budget still gets it when nothing else was taken, so none
        // waits for ever; a cheaper probe further down may still fit.
        let cost = |n| capture_ms(probe.load(), n);
        let fits = (1..=faces.len())
            .rev()
            .find(|&n| spent + cost(n) <= budget_ms)
            .unwrap_or(usize::from(spent == 0.0));
        if fits == 0 {
            continue;
        }
        spent += cost(fits);
        left -= errors[..fits].iter().sum::<f32>();
        chosen.extend_from_slice(&faces[..fits]);
    }
    chosen
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A main view estimated at 50 ms: the adaptive preset's budget is a share of it.
    const MAIN_MS: FrameBudget = FrameBudget {
        main_view_ms: 50.0,
        cap_ms: f32::INFINITY,
    };

    fn probe(age: u32, current: bool) -> ProbeView {
        ProbeView {
            needed: true,
            radius_px: 40.0,
            coverage: 0.05,
            face_size: 32,
            bubble_views_per_face: 2.0,
            lights: 4,
            age: [age; 6],
            current: [current; 6],
        }
    }

    fn every_frame() -> ReflectionSettings {
        ReflectionSettings::preset("every-frame", 64).unwrap()
    }

    #[test]
    fn never_captured_faces_are_due_and_current_ones_are_not() {
        let s = every_frame();
        assert_eq!(
            due_faces(&s, 1, &[probe(u32::MAX, false)], MAIN_MS).len(),
            6
        );
        assert_eq!(
            due_faces(&s, 2, &[probe(1, false)], MAIN_MS).len(),
            6,
            "stale, every frame"
        );
        assert!(
            due_faces(&s, 2, &[probe(1, true)], MAIN_MS).is_empty(),
            "a static scene: nothing"
        );
        let hidden = ProbeView {
            needed: false,
            ..probe(u32::MAX, false)
        };
        assert!(
            due_faces(&s, 1, &[hidden], MAIN_MS).is_empty(),
            "unseen probes capture nothing"
        );
    }

    #[test]
    fn the_interval_staggers_probes_and_off_captures_once() {
        let s = ReflectionSettings {
            schedule: Schedule::Fixed {
                interval: 4,
                budget_faces: 0,
            },
            ..every_frame()
        };
        let probes = [probe(2, false); 4];
        for frame in 0..8u64 {
            let due = due_faces(&s, frame, &probes, MAIN_MS);
            assert_eq!(due.len(), 6, "one probe of four each frame");
            assert_eq!(due[0].probe as u64, (4 - frame % 4) % 4);
        }
        let off = ReflectionSettings::preset("off", 64).unwrap();
        assert_eq!(
            due_faces(&off, 5, &[probe(u32::MAX, false)], MAIN_MS).len(),
            6
        );
        assert!(due_faces(&off, 5, &[probe(3, false)], MAIN_MS).is_empty());
    }

    #[test]
    fn adaptive_takes_the_most_error_per_cost_within_the_budgets() {
        // A 7.5 ms budget: one probe of six 32² faces fits, two do not.
        let s = ReflectionSettings {
            schedule: Schedule::Adaptive {
                error_budget: 0.004,
                budget_share: 0.15,
            },
            ..ReflectionSettings::preset("adaptive", 128).unwrap()
        };
        let budget = 0.15 * MAIN_MS.main_view_ms;
        let view = |coverage, face_size, age| ProbeView {
            coverage,
            face_size,
            ..probe(age, false)
        };
        // Equal cost and age: the probe with more of the bubble pixels first, its six
        // stale faces together; the budget caps the frame.
        let (big, small) = (view(0.2, 32, 3), view(0.02, 32, 3));
        let due = due_faces(&s, 9, &[small, big], MAIN_MS);
        assert_eq!(due.len(), 6, "{due:?}");
        assert!(due.iter().all(|c| c.probe == 1), "{due:?}");
        let capture = capture_ms(view(0.2, 32, 3).load(), 6);
        assert!(
            capture <= budget && 2.0 * capture > budget,
            "{capture} of {budget}"
        );
        // Faces of one probe go together, even of different ages (oldest first).
        let mut mixed = view(0.2, 32, 3);
        mixed.age[4] = 9;
        mixed.current[2] = true;
        let due = due_faces(&s, 9, &[mixed], MAIN_MS);
        assert_eq!(
            due.iter().map(|c| c.face).collect::<Vec<_>>(),
            [4, 0, 1, 3, 5]
        );
        let due = due_faces(&s, 9, &[view(0.1, 32, 2), view(0.1, 32, 8)], MAIN_MS);
        assert_eq!(due[0].probe, 1, "older first: {due:?}");
        // The same share at four times the texels: its faces wait for the cheap ones.
        let due = due_faces(&s, 9, &[view(0.1, 64, 4), view(0.1, 16, 4)], MAIN_MS);
        assert_eq!(due[0].probe, 1, "cheaper first: {due:?}");
        // A hundred times the pixels at the same cost weighs ten times the age, not a
        // hundred: a small bubble 11 frames stale before a large one 1 frame stale.
        let due = due_faces(&s, 9, &[view(0.5, 32, 1), view(0.005, 32, 11)], MAIN_MS);
        assert_eq!(due[0].probe, 1, "√ of the share: {due:?}");
        // A probe whose capture is over the budget gets its oldest faces that fit, or
        // one when nothing else was taken: none waits for ever.
        let mut huge = view(0.6, 256, 4);
        huge.age[3] = 7;
        let due = due_faces(&s, 9, &[huge], MAIN_MS);
        assert!(capture_ms(huge.load(), 1) > budget);
        assert_eq!((due.len(), due[0].face), (1, 3), "{due:?}");
        // Within the error budget nothing is captured: one frame of staleness of a
        // probe with a hundredth of the bubble pixels.
        let nearly = [view(0.001, 32, 1), view(0.099, 32, 0)];
        let mut current = nearly;
        current[1].current = [true; 6];
        assert!(
            due_faces(&s, 9, &current, MAIN_MS).is_empty(),
            "within the budget"
        );
        // Never-captured faces come first, whatever the budget.
        let fresh = [view(0.1, 32, u32::MAX), view(0.5, 32, 30)];
        let due = due_faces(&s, 9, &fresh, MAIN_MS);
        assert!(due.iter().take(6).all(|c| c.probe == 0), "{due:?}");
    }

    #[test]
    fn a_frame_target_caps_the_share_but_not_an_unlimited_schedule() {
        let adaptive = |budget_share| ReflectionSettings {
            schedule: Schedule::Adaptive {
                error_budget: 0.0,
                budget_share,
            },
            ..ReflectionSettings::preset("adaptive", 128).unwrap()
        };
        let probes = [probe(5, false), probe(6, false), probe(7, false)];
        let one_probe = capture_ms(probes[0].load(), 6);
        let paced = FrameBudget {
            cap_ms: 1.01 * one_probe,
            ..MAIN_MS
        };
        // The share alone (60 % of 50 ms) takes every probe; the cap one of them.
        assert_eq!(due_faces(&adaptive(0.6), 9, &probes, MAIN_MS).len(), 18);
        let due = due_faces(&adaptive(0.6), 9, &probes, paced);
        assert_eq!(due.len(), 6, "{due:?}");
        // A cap above the share changes nothing; a share of 0 (every stale face) is
        // not paced.
        let loose = FrameBudget {
            cap_ms: 1e3,
            ..MAIN_MS
        };
        assert_eq!(
            due_faces(&adaptive(0.01), 9, &probes, loose),
            due_faces(&adaptive(0.01), 9, &probes, MAIN_MS)
        );
        assert_eq!(due_faces(&adaptive(0.0), 9, &probes, paced).len(), 18);
    }

    #[test]
    fn a_face_budget_takes_never_captured_then_the_oldest() {
        let f = |probe, face, age| FaceCandidate { probe, face, age };
        let due = vec![f(0, 0, 3), f(0, 1, 9), f(1, 0, u32::MAX), f(1, 1, 1)];
        assert_eq!(
            oldest_first(due.clone(), 2),
            vec![f(1, 0, u32::MAX), f(0, 1, 9)]
        );
        assert_eq!(oldest_first(due, 0).len(), 4);
    }
}
