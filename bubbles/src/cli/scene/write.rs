//! A scene written back as a scene file: what the window's **Save** writes, and what the
//! panel's edits go through (`cli/panel/`), so that a value the panel sets is checked by
//! the same parser, with the same ranges, as one typed into a file.
//!
//! Every setting is written out, the reflections as their resolved parts (a preset
//! changed by the panel is no longer the preset), so `parse(write(scene))` is the scene
//! again — a test holds every shipped scene to it. Paths are written relative to the
//! folder the file goes to when they are inside it, else absolute.

use super::scatter::Scatter;
use super::{BubbleSettings, Scene};
use crate::reflections::settings::{FaceBubbles, FaceSize, Freshness, Schedule, Surface};
use framework::render::CaptureMode;
use glam::Vec3;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// A float as TOML writes it: the shortest text that reads back as the same value,
/// always with a point or an exponent (so it is a float, not an integer).
fn float(x: f32) -> String {
    format!("{x:?}")
}

fn vector(v: Vec3) -> String {
    format!("[{}, {}, {}]", float(v.x), float(v.y), float(v.z))
}

/// A TOML basic string.
fn string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// `path` as the file in `folder` should name it.
fn relative_to(path: &Path, folder: &Path) -> String {
    let absolute = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    let (path, folder) = (absolute(path), absolute(folder));
    let shown: PathBuf = path
        .strip_prefix(&folder)
        .map(Path::to_path_buf)
        .unwrap_or(path);
    string(&shown.to_string_lossy())
}

/// `scene` as the text of a scene file that will live in `folder`.
pub fn to_toml(scene: &Scene, folder: &Path) -> String {
    let mut t = String::new();
    let r = &scene.render;
    let _ = writeln!(
        t,
        "# Saved by bubbles; every setting written out.\n\n[render]"
    );
    let _ = writeln!(t, "width = {}\nheight = {}", r.width, r.height);
    let _ = writeln!(t, "mode = {}", string(r.mode.name()));
    let _ = writeln!(t, "time = {:?}\nframes = {}", r.time, r.frames);
    let _ = writeln!(t, "noise = {}", string(&r.noise.to_string()));
    let _ = writeln!(t, "cube_size = {}", r.cube_size);
    let _ = writeln!(t, "exposure = {}", float(r.exposure));
    let _ = writeln!(t, "reflect_bubbles = {}", r.reflect_bubbles);
    let [x, y, z] = r.world_offset;
    let _ = writeln!(t, "world_offset = [{x:?}, {y:?}, {z:?}]");
    let budget_kib = r.memory_budget as f64 / 1024.0;
    let _ = writeln!(t, "memory_budget = \"{budget_kib}KiB\"");
    if let Some(a) = r.antialias {
        let _ = writeln!(t, "antialias = {}", string(a.name()));
    }
    write_reflections(&mut t, scene);
    let _ = writeln!(t, "\n[environment]");
    let _ = writeln!(
        t,
        "courtyard = {}\nanimated = {}",
        scene.courtyard, scene.animated
    );
    let _ = writeln!(
        t,
        "movers = {}\nlamps = {}",
        scene.extras.movers, scene.extras.lamps
    );
    if let Some(h) = &scene.hdri {
        let _ = writeln!(t, "hdri = {}", relative_to(&h.path, folder));
        let s = &h.settings;
        let _ = writeln!(t, "rotation_deg = {}", float(s.rotation_deg));
        let _ = writeln!(t, "exposure = {}", float(s.exposure));
        let _ = writeln!(t, "intensity = {}", float(s.intensity));
    }
    let c = &scene.camera;
    let _ = writeln!(t, "\n[camera]");
    let _ = writeln!(
        t,
        "position = {}\ntarget = {}",
        vector(c.position),
        vector(c.target)
    );
    let _ = writeln!(t, "fov_y_deg = {}", float(c.fov_y_deg));
    let _ = writeln!(t, "near = {}\nfar = {}", float(c.near), float(c.far));
    for l in &scene.lights {
        let _ = writeln!(t, "\n[[light]]");
        let _ = writeln!(
            t,
            "position = {}\ncolor = {}",
            vector(l.position),
            vector(l.color)
        );
        let _ = writeln!(
            t,
            "intensity = {}\nradius = {}",
            float(l.intensity),
            float(l.radius)
        );
    }
    for m in &scene.models {
        let _ = writeln!(t, "\n[[model]]\npath = {}", relative_to(&m.path, folder));
        let _ = writeln!(t, "position = {}", vector(m.position));
        let _ = writeln!(t, "rotation_deg = {}", vector(m.rotation_deg));
        let _ = writeln!(t, "scale = {}\ncolor = {}", float(m.scale), vector(m.color));
        if let Some(v) = &m.variant {
            let _ = writeln!(t, "variant = {}", string(v));
        }
    }
    let (listed, scatter) = split_scattered(scene);
    for b in listed {
        let _ = writeln!(t, "\n[[bubble]]");
        let _ = writeln!(
            t,
            "center = {}\nradius = {}",
            vector(b.center),
            float(b.radius)
        );
        let _ = writeln!(t, "wobble_amplitude = {}", float(b.wobble_amplitude));
        let _ = writeln!(t, "wobble_frequency = {}", float(b.wobble_frequency));
        let _ = writeln!(t, "wobble_speed = {}", float(b.wobble_speed));
        let _ = writeln!(t, "drift = {}", vector(b.drift));
        let _ = writeln!(
            t,
            "noise_weight = {}\nseed = {}",
            float(b.noise_weight),
            b.seed
        );
        let f = &b.film;
        let _ = writeln!(
            t,
            "film = {{ top_nm = {}, bottom_nm = {}, swirl = {}, drain_s = {} }}",
            float(f.top_nm),
            float(f.bottom_nm),
            float(f.swirl),
            float(f.drain_s)
        );
    }
    if let Some(s) = scatter {
        let _ = writeln!(t, "\n[bubbles]\ncount = {}\nseed = {}", s.count, s.seed);
        let [lo, hi] = s.region;
        let _ = writeln!(
            t,
            "region_min = {}\nregion_max = {}",
            vector(lo),
            vector(hi)
        );
        let [r0, r1] = s.radius;
        let _ = writeln!(t, "radius = [{}, {}]", float(r0), float(r1));
    }
    t
}

/// The bubbles to list, and the `[bubbles]` table that makes the rest: the scene's own
/// while its scattered bubbles are as it made them, none once one was changed.
fn split_scattered(scene: &Scene) -> (&[BubbleSettings], Option<Scatter>) {
    let all = scene.bubbles.as_slice();
    let Some(s) = scene.scatter else {
        return (all, None);
    };
    let Some(listed) = all.len().checked_sub(s.count as usize) else {
        return (all, None);
    };
    match s.bubbles(listed as u32) == all[listed..] {
        true => (&all[..listed], Some(s)),
        false => (all, None),
    }
}

/// `[reflections]` as its resolved parts, each key only where its variant takes it.
fn write_reflections(t: &mut String, scene: &Scene) {
    let s = &scene.reflections;
    let _ = writeln!(t, "\n[reflections]");
    let _ = writeln!(t, "capture = {}", string(s.capture.name()));
    let _ = writeln!(t, "share_distance = {}", float(s.share_distance));
    let _ = writeln!(t, "\n[reflections.schedule]");
    match s.schedule {
        Schedule::Once => {
            let _ = writeln!(t, "policy = \"once\"");
        }
        Schedule::Fixed {
            interval,
            budget_faces,
        } => {
            let _ = writeln!(t, "policy = \"fixed\"\ninterval = {interval}");
            let _ = writeln!(t, "budget_faces = {budget_faces}");
        }
        Schedule::Adaptive {
            error_budget,
            budget_share,
        } => {
            let _ = writeln!(t, "policy = \"adaptive\"");
            let _ = writeln!(t, "error_budget = {}", float(error_budget));
            let _ = writeln!(t, "budget_share = {}", float(budget_share));
        }
    }
    let by_screen = matches!(s.faces, FaceSize::ByScreen { .. });
    let _ = writeln!(t, "\n[reflections.faces]\nsize = {}", s.max_face());
    let _ = writeln!(t, "by_screen = {by_screen}");
    let _ = writeln!(t, "\n[reflections.surface]");
    match s.surface {
        Surface::Mesh => {
            let _ = writeln!(t, "kind = \"mesh\"");
        }
        Surface::Exact { in_faces } => {
            let in_faces = match in_faces {
                FaceBubbles::Exact => "exact",
                FaceBubbles::WobbledMesh => "mesh",
            };
            let _ = writeln!(t, "kind = \"exact\"\nin_faces = \"{in_faces}\"");
        }
    }
    let _ = writeln!(t, "\n[reflections.freshness]");
    match s.freshness {
        Freshness::Expiry => {
            let _ = writeln!(t, "invalidation = false");
        }
        Freshness::Invalidation { relight } => {
            let _ = writeln!(t, "invalidation = true");
            if s.capture == CaptureMode::Layered {
                let _ = writeln!(t, "relight = {relight}");
            }
        }
    }
    let c = s.corrections;
    let _ = writeln!(t, "\n[reflections.corrections]");
    let _ = writeln!(t, "parallax = {}\nlamps = {}", c.parallax, c.lamps);
}

#[cfg(test)]
mod tests {
    use super::super::{load, parse};
    use super::*;

    /// Every shipped scene, written and read again, is the same scene (the flags that
    /// say the file chose the mode and reflections aside: a written file chooses both).
    #[test]
    fn every_shipped_scene_reads_back_as_itself() {
        let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenes");
        let mut checked = 0;
        for entry in std::fs::read_dir(&folder).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "toml") {
                continue;
            }
            let mut scene = load(&path).unwrap();
            scene.reflections_from_file = true;
            scene.mode_from_file = true;
            let text = to_toml(&scene, &folder);
            let written = folder.join("written.toml");
            let mut again = parse(&text, &written)
                .unwrap_or_else(|e| panic!("{}: {e}\n{text}", path.display()));
            again.file = scene.file.clone();
            let canonical = |p: &Path| std::fs::canonicalize(p).unwrap();
            for (a, b) in again.models.iter_mut().zip(&scene.models) {
                assert_eq!(canonical(&a.path), canonical(&b.path));
                a.path = b.path.clone();
            }
            if let (Some(a), Some(b)) = (again.hdri.as_mut(), scene.hdri.as_ref()) {
                assert_eq!(canonical(&a.path), canonical(&b.path));
                a.path = b.path.clone();
            }
            assert_eq!(again, scene, "{}", path.display());
            checked += 1;
        }
        assert!(checked >= 5, "{checked} scenes");
    }

    #[test]
    fn strings_are_escaped_and_paths_outside_the_folder_stay_absolute() {
        assert_eq!(string("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000A\"");
        let here = Path::new(env!("CARGO_MANIFEST_DIR"));
        let inside = relative_to(&here.join("src/lib.rs"), here);
        assert_eq!(inside, "\"src/lib.rs\"");
        let outside = relative_to(&here.join("src/lib.rs"), &here.join("tests"));
        assert!(
            outside.starts_with("\"/") && outside.ends_with("src/lib.rs\""),
            "{outside}"
        );
    }
}
