//! Which cube faces to capture this frame: the reflection policy as a pure function.
//!
//! The frame hands in what it knows of each probe ([`ProbeView`]: whether its bubbles
//! are seen and sample reflections, how large they are on screen, each face's age and
//! whether it already shows the current scene); [`due_faces`] answers with the faces
//! to capture, after the per-frame budget. No GL, no world: unit-tested below.

use super::reflections::{choose_faces, FaceCandidate, Policy, ReflectionSettings};

/// One probe as the schedule sees it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProbeView {
    /// Whether any of its bubbles is in view in a mode that samples reflections.
    pub needed: bool,
    /// The largest radius on screen of its bubbles, pixels.
    pub radius_px: f32,
    /// The fraction of the screen its bubbles cover (0..1).
    pub coverage: f32,
    /// Frames since each face was captured (`u32::MAX`: never).
    pub age: [u32; 6],
    /// Whether each face already shows the scene as it is now.
    pub current: [bool; 6],
}

/// The faces to capture this frame (frame number `frame_index`), in capture order.
///
/// A face never captured is always due. Otherwise a face that is not current is due
/// when the policy says: every `interval`-th frame for the fixed policy (staggered by
/// probe, so probes take turns), never when reflections are off, and when it is older
/// than the staleness the adaptive policy allows for its probe's screen coverage.
/// Only probes that are needed count; the budget then picks among the due faces.
pub fn due_faces(
    settings: &ReflectionSettings,
    frame_index: u64,
    probes: &[ProbeView],
) -> Vec<FaceCandidate> {
    let mut due = Vec::new();
    for (p, probe) in probes.iter().enumerate() {
        if !probe.needed {
            continue;
        }
        let allowed = settings.allowed_staleness(probe.coverage);
        let interval_due = match settings.policy {
            Policy::Fixed => {
                (frame_index + p as u64).is_multiple_of(settings.interval.max(1) as u64)
            }
            Policy::Off => false,
            Policy::Adaptive { .. } => true,
        };
        for face in 0..6 {
            let age = probe.age[face];
            let stale_enough = match settings.policy {
                Policy::Adaptive { .. } => age >= allowed,
                _ => interval_due,
            };
            if age == u32::MAX || (!probe.current[face] && stale_enough) {
                due.push(FaceCandidate {
                    probe: p,
                    face,
                    age,
                    radius_px: probe.radius_px,
                });
            }
        }
    }
    choose_faces(due, settings.budget_faces, settings.priority)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn probe(age: u32, current: bool) -> ProbeView {
        ProbeView {
            needed: true,
            radius_px: 40.0,
            coverage: 0.05,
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
        assert_eq!(due_faces(&s, 1, &[probe(u32::MAX, false)]).len(), 6);
        assert_eq!(
            due_faces(&s, 2, &[probe(1, false)]).len(),
            6,
            "stale, every frame"
        );
        assert!(
            due_faces(&s, 2, &[probe(1, true)]).is_empty(),
            "a static scene: nothing"
        );
        let hidden = ProbeView {
            needed: false,
            ..probe(u32::MAX, false)
        };
        assert!(
            due_faces(&s, 1, &[hidden]).is_empty(),
            "unseen probes capture nothing"
        );
    }

    #[test]
    fn the_interval_staggers_probes_and_off_captures_once() {
        let s = ReflectionSettings {
            interval: 4,
            ..every_frame()
        };
        let probes = [probe(2, false); 4];
        for frame in 0..8u64 {
            let due = due_faces(&s, frame, &probes);
            assert_eq!(due.len(), 6, "one probe of four each frame");
            assert_eq!(due[0].probe as u64, (4 - frame % 4) % 4);
        }
        let off = ReflectionSettings::preset("off", 64).unwrap();
        assert_eq!(due_faces(&off, 5, &[probe(u32::MAX, false)]).len(), 6);
        assert!(due_faces(&off, 5, &[probe(3, false)]).is_empty());
    }

    #[test]
    fn adaptive_waits_by_coverage_and_the_budget_caps_the_frame() {
        let s = ReflectionSettings::preset("adaptive", 128).unwrap();
        let big = ProbeView {
            coverage: 1.0,
            ..probe(1, false)
        };
        let small = ProbeView {
            coverage: 1e-4,
            ..probe(1, false)
        };
        let allowed_small = s.allowed_staleness(1e-4);
        assert!(allowed_small > 1);
        assert!(
            due_faces(&s, 9, &[small]).is_empty(),
            "a small bubble may go stale longer"
        );
        let due = due_faces(&s, 9, &[big, big, big]);
        assert_eq!(due.len(), s.budget_faces as usize, "at most the budget");
    }
}
