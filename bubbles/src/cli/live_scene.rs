//! What changes the window's scene while it runs: a file dropped onto the window, and
//! the scene file edited on disk. Each gives a whole new scene, from which the demo
//! builds its app anew; when that fails the demo keeps the app it has and prints the
//! error, so a bad file changes nothing (`demo.rs`).

use crate::cli::scene::{Hdri, ModelSettings, Scene};
use crate::Error;
use glam::Vec3;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

/// How far in front of the eye a dropped model is placed, scene units.
const DROP_DISTANCE: f32 = 3.0;

/// `scene` with the file at `path` added: a `.hdr` panorama replaces the environment
/// (the courtyard goes, the panorama is the sky and the light); a `.gltf`, `.glb` or
/// `.obj` model is placed `DROP_DISTANCE` in front of the eye. Anything else is an
/// error naming the file. The file itself is read when the app is built from the scene.
pub fn with_dropped(scene: &Scene, path: &Path, eye: Vec3, front: Vec3) -> Result<Scene, Error> {
    let extension = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let mut next = scene.clone();
    match extension.as_deref() {
        Some("hdr") => {
            next.hdri = Some(Hdri {
                path: path.to_path_buf(),
                settings: Default::default(),
            });
            next.courtyard = false;
        }
        Some("gltf" | "glb" | "obj") => next.models.push(ModelSettings {
            path: path.to_path_buf(),
            position: eye + front.normalize_or_zero() * DROP_DISTANCE,
            rotation_deg: Vec3::ZERO,
            scale: 1.0,
            color: Vec3::splat(0.8),
            variant: None,
        }),
        _ => {
            return Err(Error::Input(format!(
                "{}: not a panorama (.hdr) or a model (.gltf, .glb, .obj)",
                path.display()
            )))
        }
    }
    Ok(next)
}

/// A scene file's modification time, looked at no more than twice a second.
pub struct SceneWatch {
    path: PathBuf,
    modified: Option<SystemTime>,
    checked: Instant,
}

/// How often the file's time is looked at.
const WATCH_INTERVAL: Duration = Duration::from_millis(500);

impl SceneWatch {
    /// Watches `path`; `None` when it is no file on disk (the embedded default scene).
    pub fn new(path: &Path) -> Option<Self> {
        let modified = std::fs::metadata(path).ok()?.modified().ok();
        Some(SceneWatch {
            path: path.to_path_buf(),
            modified,
            checked: Instant::now(),
        })
    }

    /// The file, when it changed since the last time this said so.
    pub fn changed(&mut self) -> Option<&Path> {
        if self.checked.elapsed() < WATCH_INTERVAL {
            return None;
        }
        self.checked = Instant::now();
        let now = std::fs::metadata(&self.path).ok()?.modified().ok();
        if now == self.modified {
            return None;
        }
        self.modified = now;
        Some(&self.path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene() -> Scene {
        crate::cli::scene::parse(
            "[[bubble]]\ncenter = [0, 1, 0]\nradius = 0.5\n",
            Path::new("s.toml"),
        )
        .unwrap()
    }

    #[test]
    fn a_panorama_replaces_the_environment_and_a_model_lands_in_front() {
        let s = scene();
        let hdr = with_dropped(&s, Path::new("/x/sky.HDR"), Vec3::ZERO, Vec3::NEG_Z).unwrap();
        assert_eq!(hdr.hdri.as_ref().unwrap().path, Path::new("/x/sky.HDR"));
        assert!(!hdr.courtyard && hdr.bubbles == s.bubbles);
        let eye = Vec3::new(1.0, 2.0, 3.0);
        let m = with_dropped(&s, Path::new("shoe.glb"), eye, Vec3::new(0.0, 0.0, -2.0)).unwrap();
        assert_eq!(m.models.len(), 1);
        assert_eq!(m.models[0].position, Vec3::new(1.0, 2.0, 0.0));
        assert!(m.courtyard);
    }

    #[test]
    fn another_file_is_refused_by_name() {
        let e = with_dropped(&scene(), Path::new("notes.txt"), Vec3::ZERO, Vec3::Z).unwrap_err();
        assert!(e.to_string().contains("notes.txt: not a panorama"), "{e}");
        assert!(with_dropped(&scene(), Path::new("noext"), Vec3::ZERO, Vec3::Z).is_err());
    }

    #[test]
    fn the_watch_sees_a_change_of_the_file() {
        let dir = std::env::temp_dir().join(format!("bubbles-watch-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("s.toml");
        std::fs::write(&path, "").unwrap();
        let mut watch = SceneWatch::new(&path).unwrap();
        assert!(SceneWatch::new(&dir.join("absent.toml")).is_none());
        let later = SystemTime::now() + Duration::from_secs(5);
        std::fs::File::options()
            .write(true)
            .open(&path)
            .unwrap()
            .set_modified(later)
            .unwrap();
        watch.checked -= WATCH_INTERVAL;
        assert_eq!(watch.changed(), Some(path.as_path()));
        watch.checked -= WATCH_INTERVAL;
        assert_eq!(watch.changed(), None, "said once");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
