//! Output files that never destroy what is at their path.
//!
//! Every file the programs write goes through here, in two steps:
//!
//! 1. [`OutputFile::check`] — *before any work* — looks at what is at the path and
//!    refuses anything that is not a regular file or absent (a device, a FIFO, a socket,
//!    a folder), a missing or read-only folder, and a file we may not write. A symbolic
//!    link is **followed**: its target is written and the link stays a link (as `cp`
//!    and shell redirection do); a link to nothing is refused.
//! 2. [`OutputFile::stage`] writes the bytes to a temporary file *in the target's
//!    folder* (so the final rename is atomic), with the existing file's permissions and
//!    owner; [`Staged::commit`] renames it over the path. A command with several
//!    outputs stages them all first and commits them together ([`commit_all`]): when
//!    one fails, the staged others are deleted and no output is half-written.
//!
//! Temporary names are short and fixed in length (`.out-XXXXXXXX.tmp`), not derived
//! from the file name, so any name the file system accepts can be written. A signal
//! that ends the program (Ctrl-C, `kill`) runs no destructor, so the temporary files
//! alive at that moment are also listed here, and [`clean_up_on_signal`] removes them
//! before the program exits.

use crate::{Error, Result};
use std::fs::{Metadata, Permissions};
use std::io::Write;
use std::os::unix::fs::{FileTypeExt, MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The temporary files staged and not yet committed or dropped.
static STAGED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Installs a handler of SIGINT, SIGTERM and SIGHUP that deletes every staged
/// temporary file and exits with status 130: an interrupted program leaves its
/// outputs as they were, with nothing beside them. Call once, early in `main`.
pub fn clean_up_on_signal() -> Result<()> {
    ctrlc::set_handler(|| {
        let staged = staged_list();
        for path in staged.iter() {
            let _ = std::fs::remove_file(path);
        }
        // No destructor may run now: the main thread is still drawing.
        unsafe { libc::_exit(130) }
    })
    .map_err(|e| Error::Invalid {
        what: "signal handler".into(),
        reason: e.to_string(),
    })
}

/// A temporary file listed in [`STAGED`] while it exists.
///
/// The list's lock is held from before the file is made until it is listed, and from
/// before it is renamed or deleted until it is no longer listed: the signal handler takes
/// the same lock, so it never runs between the two and misses a file (a `kill` landing
/// just after the file appeared left it behind, now and then).
struct Temporary(Option<tempfile::NamedTempFile>);

fn staged_list() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    STAGED.lock().unwrap_or_else(|e| e.into_inner())
}

impl Temporary {
    /// Makes the file with `make` and lists it, as one step for the signal handler.
    fn create(
        make: impl FnOnce() -> std::io::Result<tempfile::NamedTempFile>,
    ) -> std::io::Result<Self> {
        let mut staged = staged_list();
        let file = make()?;
        staged.push(file.path().to_path_buf());
        Ok(Temporary(Some(file)))
    }

    fn file(&mut self) -> &mut tempfile::NamedTempFile {
        self.0.as_mut().expect("present until taken")
    }

    /// Hands the file to `rename` (which moves it into place, or fails and drops it,
    /// which deletes it) and unlists it, as one step for the signal handler.
    fn rename<T>(mut self, rename: impl FnOnce(tempfile::NamedTempFile) -> T) -> T {
        let mut staged = staged_list();
        let file = self.0.take().expect("present until taken");
        let path = file.path().to_path_buf();
        let done = rename(file);
        staged.retain(|p| *p != path);
        done
    }
}

impl Drop for Temporary {
    fn drop(&mut self) {
        if let Some(file) = self.0.take() {
            let mut staged = staged_list();
            let path = file.path().to_path_buf();
            drop(file); // deletes it
            staged.retain(|p| *p != path);
        }
    }
}

/// A path checked for writing. Cheap to keep until the output is ready.
#[derive(Debug, Clone)]
pub struct OutputFile {
    /// The path as the user gave it (for messages).
    requested: PathBuf,
    /// Where the bytes go: the path itself, or a symbolic link's target.
    target: PathBuf,
    /// The regular file there now, if any: its permissions and owner are kept.
    existing: Option<Metadata>,
}

/// What kind of thing is at a path, in words, when it is not a regular file.
pub(crate) fn kind_of(meta: &Metadata) -> Option<&'static str> {
    let t = meta.file_type();
    if t.is_file() {
        None
    } else if t.is_dir() {
        Some("a folder")
    } else if t.is_fifo() {
        Some("a named pipe (FIFO)")
    } else if t.is_char_device() {
        Some("a character device")
    } else if t.is_block_device() {
        Some("a block device")
    } else if t.is_socket() {
        Some("a socket")
    } else {
        Some("not a regular file")
    }
}

impl OutputFile {
    /// Checks that `path` can be written without destroying anything. Leaves nothing
    /// behind.
    pub fn check(path: &Path) -> Result<Self> {
        let refuse = |reason: String| Error::Output {
            path: path.to_path_buf(),
            reason,
        };
        if path.as_os_str().is_empty() {
            return Err(refuse("empty output path".into()));
        }
        let target = match std::fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => match std::fs::canonicalize(path) {
                Ok(t) => t,
                Err(_) => {
                    return Err(refuse(
                        "is a symbolic link to nothing (refused: the link would be replaced)"
                            .into(),
                    ))
                }
            },
            _ => path.to_path_buf(),
        };
        let existing = match std::fs::metadata(&target) {
            Ok(m) => {
                if let Some(kind) = kind_of(&m) {
                    let via = if target != path {
                        format!(" (the target of a link: {})", target.display())
                    } else {
                        String::new()
                    };
                    return Err(refuse(format!(
                        "is {kind}{via}; only a regular file or a new name can be written"
                    )));
                }
                // Opening for writing without truncating changes nothing, and tells us
                // whether we may write it at all.
                std::fs::OpenOptions::new()
                    .write(true)
                    .open(&target)
                    .map_err(|e| refuse(format!("cannot be written: {e}")))?;
                Some(m)
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
            Err(e) => return Err(refuse(format!("cannot be examined: {e}"))),
        };
        let out = OutputFile {
            requested: path.to_path_buf(),
            target,
            existing,
        };
        let folder = out.folder();
        match std::fs::metadata(&folder) {
            Ok(m) if m.is_dir() => {}
            Ok(_) => return Err(refuse(format!("{} is not a folder", folder.display()))),
            Err(e) => return Err(refuse(format!("folder {}: {e}", folder.display()))),
        }
        // A temporary file made and dropped proves the folder accepts new files.
        out.temporary().map_err(|e| {
            refuse(format!(
                "folder {} refuses new files: {e}",
                folder.display()
            ))
        })?;
        Ok(out)
    }

    /// The path as given.
    pub fn path(&self) -> &Path {
        &self.requested
    }

    fn folder(&self) -> PathBuf {
        match self.target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        }
    }

    fn temporary(&self) -> std::io::Result<Temporary> {
        Temporary::create(|| {
            tempfile::Builder::new()
                .prefix(".out-")
                .suffix(".tmp")
                .rand_bytes(8)
                // 0666 less the umask for a new file, as any program would create it.
                .permissions(Permissions::from_mode(0o666))
                .tempfile_in(self.folder())
        })
    }

    fn io_error(&self, what: &str, e: impl std::fmt::Display) -> Error {
        Error::Output {
            path: self.requested.clone(),
            reason: format!("{what}: {e}"),
        }
    }

    /// Writes `bytes` to a temporary file beside the target, ready to be committed.
    pub fn stage(&self, bytes: &[u8]) -> Result<Staged> {
        let mut tmp = self
            .temporary()
            .map_err(|e| self.io_error("cannot create a temporary file", e))?;
        let file = tmp.file();
        file.write_all(bytes)
            .and_then(|()| file.as_file().sync_all())
            .map_err(|e| self.io_error("cannot write", e))?;
        if let Some(m) = &self.existing {
            let file = file.as_file();
            file.set_permissions(Permissions::from_mode(m.mode() & 0o7777))
                .map_err(|e| self.io_error("cannot keep the file's permissions", e))?;
            // Keeping the owner needs privilege; without it the new file is ours.
            let _ = std::os::unix::fs::fchown(file, Some(m.uid()), Some(m.gid()));
        }
        Ok(Staged {
            tmp,
            output: self.clone(),
        })
    }

    /// Stages and commits `bytes` at once.
    pub fn write(&self, bytes: &[u8]) -> Result<()> {
        self.stage(bytes)?.commit()
    }

    /// Encodes `image` as PNG and writes it.
    pub fn write_png(&self, image: &image::RgbaImage) -> Result<()> {
        self.write(&self.png_bytes(image)?)
    }

    /// Encodes `image` as PNG and stages it.
    pub fn stage_png(&self, image: &image::RgbaImage) -> Result<Staged> {
        self.stage(&self.png_bytes(image)?)
    }

    fn png_bytes(&self, image: &image::RgbaImage) -> Result<Vec<u8>> {
        let mut bytes = std::io::Cursor::new(Vec::new());
        image
            .write_to(&mut bytes, image::ImageFormat::Png)
            .map_err(|e| self.io_error("cannot encode PNG", e))?;
        Ok(bytes.into_inner())
    }
}

/// An output written to its temporary file; dropped without [`Staged::commit`], the
/// temporary file is deleted.
pub struct Staged {
    tmp: Temporary,
    output: OutputFile,
}

impl Staged {
    /// Renames the temporary file over the target.
    pub fn commit(self) -> Result<()> {
        let output = self.output;
        self.tmp
            // A failed rename's file is dropped (deleted) inside: under the lock.
            .rename(|file| file.persist(&output.target).map(drop).map_err(|e| e.error))
            .map_err(|e| output.io_error("cannot rename into place", e))
    }

    /// Like [`Staged::commit`], but fails instead of replacing a file that appeared at
    /// the path meanwhile (screenshots never overwrite one another).
    pub fn commit_new(self) -> Result<()> {
        let output = self.output;
        self.tmp
            .rename(|file| {
                file.persist_noclobber(&output.target)
                    .map(drop)
                    .map_err(|e| e.error)
            })
            .map_err(|e| output.io_error("cannot create", e))
    }
}

/// Refuses two outputs of one command that are the same file (`--out g.png --csv
/// g.png`: the second would overwrite the first), however they are spelt.
pub fn check_distinct(outputs: &[&OutputFile]) -> Result<()> {
    let key = |o: &OutputFile| {
        let folder = std::fs::canonicalize(o.folder()).unwrap_or_else(|_| o.folder());
        folder.join(o.target.file_name().unwrap_or_default())
    };
    for (i, a) in outputs.iter().enumerate() {
        if let Some(b) = outputs[..i].iter().find(|b| key(b) == key(a)) {
            return Err(Error::Output {
                path: a.requested.clone(),
                reason: format!(
                    "is the same file as {}: one path cannot take two outputs",
                    b.requested.display()
                ),
            });
        }
    }
    Ok(())
}

/// Commits every staged output. Staging is where failures happen (space, permissions);
/// renames in one folder do not fail short of the folder vanishing.
pub fn commit_all(staged: Vec<Staged>) -> Result<()> {
    staged.into_iter().try_for_each(Staged::commit)
}

/// The first path `folder/prefix-N.ext` (N = 1, 2, …) at which nothing exists.
pub fn next_free_numbered(folder: &Path, prefix: &str, ext: &str) -> PathBuf {
    (1u64..)
        .map(|n| folder.join(format!("{prefix}-{n}.{ext}")))
        .find(|p| std::fs::symlink_metadata(p).is_err())
        .expect("an unused number below u64::MAX")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir() -> tempfile::TempDir {
        tempfile::tempdir().unwrap()
    }

    #[test]
    fn devices_pipes_and_folders_are_refused_and_left_alone() {
        for (path, kind) in [("/dev/null", "character device"), ("/tmp", "folder")] {
            let e = OutputFile::check(Path::new(path)).unwrap_err().to_string();
            assert!(e.contains(kind), "{e}");
        }
        let d = dir();
        let fifo = d.path().join("pipe");
        assert!(std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success());
        let e = OutputFile::check(&fifo).unwrap_err().to_string();
        assert!(e.contains("FIFO"), "{e}");
        assert!(std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo());
        let e = OutputFile::check(&d.path().join("no/such/x.png"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("folder"), "{e}");
    }

    #[test]
    fn a_link_is_followed_and_permissions_are_kept() {
        let d = dir();
        let real = d.path().join("real.txt");
        std::fs::write(&real, b"old").unwrap();
        std::fs::set_permissions(&real, Permissions::from_mode(0o600)).unwrap();
        let link = d.path().join("link.txt");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        OutputFile::check(&link).unwrap().write(b"new").unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(&real).unwrap(), b"new");
        assert_eq!(std::fs::metadata(&real).unwrap().mode() & 0o777, 0o600);
        let dangling = d.path().join("dangling");
        std::os::unix::fs::symlink(d.path().join("nothing"), &dangling).unwrap();
        assert!(OutputFile::check(&dangling).is_err());
    }

    #[test]
    fn long_names_work_and_nothing_is_left_behind() {
        let d = dir();
        let long = d.path().join(format!("{}.png", "n".repeat(250)));
        let out = OutputFile::check(&long).unwrap();
        let staged = out.stage(b"x").unwrap();
        drop(staged); // not committed: the temporary file goes, nothing appears
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 0);
        out.write(b"x").unwrap();
        assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 1);
    }

    #[test]
    fn numbered_names_skip_existing_files_and_commit_new_never_replaces() {
        let d = dir();
        std::fs::write(d.path().join("shot-1.png"), b"first").unwrap();
        let next = next_free_numbered(d.path(), "shot", "png");
        assert_eq!(next, d.path().join("shot-2.png"));
        let taken = d.path().join("shot-1.png");
        let staged = OutputFile::check(&taken).unwrap().stage(b"second").unwrap();
        assert!(staged.commit_new().is_err());
        assert_eq!(std::fs::read(&taken).unwrap(), b"first");
    }
}
