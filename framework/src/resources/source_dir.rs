//! Where shader and asset files come from: a folder on disk, or the copy of the
//! repository's `shaders/` compiled into the binary.
//!
//! The binary carries its shaders (with their includes), so a copied or `cargo
//! install`ed program runs anywhere; a folder given at run time (`FRAMEWORK_SHADERS`,
//! `--shader-dir`) replaces the embedded copy, and is read again on every reload, which
//! is how hot reloading edits works. Paths inside a source are relative and use `/`;
//! `..` is resolved lexically, so an include can reach a sibling folder.

use crate::{Error, Result};
use std::path::{Component, Path, PathBuf};

/// Files compiled into the binary: `(relative path, contents)`.
#[derive(Debug)]
pub struct EmbeddedDir {
    /// What messages call it (`embedded shaders/`).
    pub label: &'static str,
    /// The files, by relative path.
    pub files: &'static [(&'static str, &'static [u8])],
}

/// A source of files: a folder on disk, or an embedded copy.
#[derive(Clone, Debug)]
pub enum SourceDir {
    /// A folder, read afresh on every load.
    Disk(PathBuf),
    /// Files compiled into the binary.
    Embedded(&'static EmbeddedDir),
}

/// `rel` with `.` removed and `..` applied to the components before it; a `..` that
/// climbs above the root is kept (a folder on disk can include from its parent; the
/// embedded copy has no parent, so such a file is simply not found there).
pub fn normalize(rel: &Path) -> PathBuf {
    let mut out: Vec<String> = Vec::new();
    for c in rel.components() {
        match c {
            Component::Normal(s) => out.push(s.to_string_lossy().into_owned()),
            Component::ParentDir => {
                if out.last().is_some_and(|l| l != "..") {
                    out.pop();
                } else {
                    out.push("..".into());
                }
            }
            _ => {}
        }
    }
    PathBuf::from(out.join("/"))
}

impl SourceDir {
    /// A folder on disk.
    pub fn disk(dir: impl Into<PathBuf>) -> Self {
        SourceDir::Disk(dir.into())
    }

    /// The path messages show for `rel`: the real file, or `embedded shaders/rel`.
    pub fn display_path(&self, rel: &Path) -> PathBuf {
        match self {
            SourceDir::Disk(dir) => dir.join(rel),
            SourceDir::Embedded(e) => Path::new(e.label).join(normalize(rel)),
        }
    }

    /// Reads `rel` (relative to this source) as bytes.
    pub fn read(&self, rel: &Path) -> Result<Vec<u8>> {
        match self {
            SourceDir::Disk(dir) => {
                let path = dir.join(rel);
                crate::input_file::read_bounded(&path, 16 << 20, "source files")
            }
            SourceDir::Embedded(e) => {
                let key = normalize(rel);
                e.files
                    .iter()
                    .find(|(name, _)| Path::new(name) == key)
                    .map(|(_, bytes)| bytes.to_vec())
                    .ok_or_else(|| {
                        Error::io(
                            self.display_path(rel),
                            std::io::Error::new(
                                std::io::ErrorKind::NotFound,
                                "not among the embedded files",
                            ),
                        )
                    })
            }
        }
    }

    /// Reads `rel` as UTF-8 text.
    pub fn read_text(&self, rel: &Path) -> Result<String> {
        String::from_utf8(self.read(rel)?).map_err(|e| Error::Input {
            path: self.display_path(rel),
            reason: format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
        })
    }
}

include!(concat!(env!("OUT_DIR"), "/embedded_shaders.rs"));

/// The repository's `shaders/` folder as compiled into this binary.
pub fn embedded_shaders() -> SourceDir {
    SourceDir::Embedded(&EMBEDDED_SHADERS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_shaders_hold_every_file_and_resolve_parent_paths() {
        let e = embedded_shaders();
        let text = e
            .read_text(Path::new("framework/common/../../bubbles/bubble.vs"))
            .unwrap();
        assert!(text.contains("#include"));
        assert!(e
            .read(Path::new("bubbles/common/simplex_noise.glsl"))
            .is_ok());
        let missing = e.read(Path::new("nope.fs")).unwrap_err().to_string();
        assert!(missing.contains("embedded shaders/nope.fs"), "{missing}");
        assert_eq!(normalize(Path::new("a/./b/../c")), PathBuf::from("a/c"));
        assert_eq!(
            normalize(Path::new("../../x/y")),
            PathBuf::from("../../x/y")
        );
    }
}
