//! Reading input files in bounded time and space.
//!
//! A file's reported size says nothing for devices and pipes (`/dev/zero` and `<(yes)`
//! report 0 and never end), and opening a FIFO with no writer blocks forever. So only
//! regular files are read — checked with `stat`, which does not block — and the read
//! itself stops at the limit plus one byte, whatever the metadata said.

use crate::output_file::kind_of;
use crate::{Error, Result};
use std::io::Read;
use std::path::Path;

/// Reads all of `path`, refusing anything that is not a regular file and anything
/// larger than `limit` bytes (`what` names the kind of file in the message).
pub fn read_bounded(path: &Path, limit: u64, what: &str) -> Result<Vec<u8>> {
    let refuse = |reason: String| Error::Input {
        path: path.to_path_buf(),
        reason,
    };
    let meta = std::fs::metadata(path).map_err(|e| refuse(format!("cannot read: {e}")))?;
    if let Some(kind) = kind_of(&meta) {
        return Err(refuse(format!(
            "is {kind}; only regular files are read (a pipe or a device can block or never end)"
        )));
    }
    let too_big = || refuse(format!("is larger than the {limit} byte limit for {what}"));
    if meta.len() > limit {
        return Err(too_big());
    }
    let file = std::fs::File::open(path).map_err(|e| refuse(format!("cannot read: {e}")))?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| refuse(format!("cannot read: {e}")))?;
    if bytes.len() as u64 > limit {
        return Err(too_big());
    }
    Ok(bytes)
}

/// [`read_bounded`] for text: the bytes must be UTF-8.
pub fn read_text_bounded(path: &Path, limit: u64, what: &str) -> Result<String> {
    String::from_utf8(read_bounded(path, limit, what)?).map_err(|e| Error::Input {
        path: path.to_path_buf(),
        reason: format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
    })
}

/// Characters of user text quoted in a message; the rest is elided.
pub const EXCERPT_CHARS: usize = 40;

/// A short, escaped excerpt of user text for an error message: control characters and
/// quotes escaped, at most [`EXCERPT_CHARS`] characters, then `…(N more)`. A message
/// never echoes a megabyte of input back at the user.
pub fn excerpt(text: &str) -> String {
    let count = text.chars().count();
    let head: String = text.chars().take(EXCERPT_CHARS).collect();
    let escaped: String = head.escape_debug().collect();
    if count > EXCERPT_CHARS {
        format!("{escaped}…({} more characters)", count - EXCERPT_CHARS)
    } else {
        escaped
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excerpts_are_short_and_escaped() {
        assert_eq!(excerpt("glossy"), "glossy");
        assert_eq!(excerpt("a\nb\u{1b}"), "a\\nb\\u{1b}");
        let long = excerpt(&"x".repeat(1_000_000));
        assert!(
            long.len() < 100 && long.ends_with("(999960 more characters)"),
            "{long}"
        );
    }

    #[test]
    fn devices_and_oversized_files_are_refused_without_reading() {
        let e = read_bounded(Path::new("/dev/zero"), 10, "tests").unwrap_err();
        assert!(e.to_string().contains("character device"), "{e}");
        let dir = tempfile::tempdir().unwrap();
        let big = dir.path().join("big");
        std::fs::write(&big, [b'x'; 11]).unwrap();
        let e = read_bounded(&big, 10, "tests").unwrap_err();
        assert!(e.to_string().contains("10 byte limit"), "{e}");
        assert_eq!(read_bounded(&big, 11, "tests").unwrap().len(), 11);
        // /proc files report size 0 and still have content: the read bound holds.
        let e = read_bounded(Path::new("/proc/self/maps"), 10, "tests").unwrap_err();
        assert!(e.to_string().contains("limit"), "{e}");
    }
}
