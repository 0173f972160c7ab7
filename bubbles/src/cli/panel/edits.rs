//! What the panel's edits do to a scene, without a window: a preset chosen, a bubble
//! count, and the one check every edit goes through.
//!
//! An edited scene is written as a scene file and read back by the scene parser
//! ([`resolve`]), so a value the panel sets meets the same ranges, with the same
//! message, as the same value in a file or on the command line (`cli/settings.rs`): the
//! panel has no range checks of its own to drift from them.

use crate::cli::scene::scatter::Scatter;
use crate::cli::scene::{self, write, Scene};
use crate::reflections::settings::ReflectionSettings;
use std::path::Path;

/// `edited` as the scene parser reads it back: the scene the app may run, or the
/// parser's message (the field and why) for the value that was refused.
pub fn resolve(edited: &Scene) -> Result<Scene, String> {
    let folder = edited.file.parent().unwrap_or(Path::new("."));
    let text = write::to_toml(edited, folder);
    let mut scene = scene::parse(&text, &edited.file).map_err(|e| e.message)?;
    // The parse read paths against the file's folder, as written; keep them as they were.
    for (m, old) in scene.models.iter_mut().zip(&edited.models) {
        m.path = old.path.clone();
    }
    if let (Some(h), Some(old)) = (scene.hdri.as_mut(), edited.hdri.as_ref()) {
        h.path = old.path.clone();
    }
    Ok(scene)
}

/// `scene` with reflections from preset `name` at its cube size.
pub fn with_preset(scene: &Scene, name: &str) -> Result<Scene, String> {
    let mut s = scene.clone();
    s.reflections = ReflectionSettings::preset(name, s.render.cube_size)?;
    s.reflections_from_file = true;
    Ok(s)
}

/// The preset `settings` are, if they are one (at `cube_size`).
pub fn preset_of(settings: &ReflectionSettings, cube_size: u32) -> Option<&'static str> {
    crate::reflections::settings::PRESETS
        .into_iter()
        .find(|p| ReflectionSettings::preset(p, cube_size).ok().as_ref() == Some(settings))
}

/// `scene` with `count` bubbles: fewer keeps the first ones; more scatters the new ones
/// over the courtyard's middle as `[bubbles] count` does (the scene's own scatter when
/// it has one, so its first bubbles stay where they were).
pub fn with_bubble_count(scene: &Scene, count: usize) -> Scene {
    let mut s = scene.clone();
    let scattered = s
        .scatter
        .map_or(0, |c| c.count as usize)
        .min(s.bubbles.len());
    let listed = s.bubbles.len() - scattered;
    if count <= listed {
        s.bubbles.truncate(count);
        s.scatter = None;
        return s;
    }
    let scatter = Scatter {
        count: (count - listed) as u32,
        ..s.scatter.unwrap_or(Scatter {
            count: 0,
            seed: 0,
            region: Scatter::COURTYARD,
            radius: Scatter::RADII,
        })
    };
    s.bubbles.truncate(listed);
    s.bubbles.extend(scatter.bubbles(listed as u32));
    s.scatter = Some(scatter);
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn default_scene() -> Scene {
        scene::load_default().unwrap()
    }

    #[test]
    fn a_value_out_of_range_is_refused_with_the_files_message() {
        let mut s = default_scene();
        s.bubbles[1].film.top_nm = 2000.0;
        let refused = resolve(&s).unwrap_err();
        assert!(
            refused.contains("bubble[1].film.top_nm") && refused.contains("1500"),
            "{refused}"
        );
        s.bubbles[1].film.top_nm = 300.0;
        s.render.exposure = 2.5;
        let taken = resolve(&s).unwrap();
        assert_eq!(taken.bubbles[1].film.top_nm, 300.0);
        assert_eq!(taken.render.exposure, 2.5);
        s.render.exposure = -1.0;
        assert!(resolve(&s).unwrap_err().contains("render.exposure"));
    }

    #[test]
    fn presets_are_recognised_and_a_changed_knob_is_none_of_them() {
        let s = default_scene();
        let adaptive = with_preset(&s, "adaptive").unwrap();
        let size = s.render.cube_size;
        assert_eq!(preset_of(&adaptive.reflections, size), Some("adaptive"));
        let mut knob = adaptive.reflections;
        knob.corrections.lamps = false;
        assert_eq!(preset_of(&knob, size), None);
        assert!(with_preset(&s, "sometimes").is_err());
    }

    #[test]
    fn the_bubble_count_keeps_the_first_bubbles_and_scatters_the_rest() {
        let s = default_scene();
        let n = s.bubbles.len();
        let fewer = with_bubble_count(&s, 2);
        assert_eq!(fewer.bubbles, s.bubbles[..2]);
        let more = with_bubble_count(&s, 40);
        assert_eq!(more.bubbles.len(), 40);
        assert_eq!(more.bubbles[..n], s.bubbles[..]);
        assert_eq!(more.scatter.unwrap().count as usize, 40 - n);
        // Growing again keeps the scattered ones too, and the count reads back.
        let again = with_bubble_count(&more, 50);
        assert_eq!(again.bubbles[..40], more.bubbles[..]);
        assert_eq!(resolve(&again).unwrap().bubbles, again.bubbles);
        // Back below the listed bubbles: no scatter left.
        assert!(with_bubble_count(&again, 1).scatter.is_none());
    }
}
