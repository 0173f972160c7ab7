//! `render --out 'shot-%04d.png'`: one PNG a frame, numbered as `printf` numbers them,
//! for a video (`ffmpeg -framerate 60 -i shot-%04d.png …`, docs/usage.md).
//!
//! A name is a pattern when it holds one `%d` or `%0Nd` (N up to 9); `%%` in a pattern is
//! a literal `%`. A name without a directive is one file, whatever other `%` it has, so
//! every name that worked before still means what it did. Every frame's path is checked
//! (`OutputFile::check`) before the first frame is drawn, and two frames that would
//! land on the same path (the number wider than its field cannot, the field only pads)
//! are impossible by construction.

use crate::Error;
use std::path::{Path, PathBuf};

/// A file name with a frame number in it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FramePattern {
    /// The text before the directive, `%%` already made `%`.
    before: String,
    /// The text after it.
    after: String,
    /// The field's width, zero-padded (0: no padding).
    width: usize,
}

impl FramePattern {
    /// The pattern in `path`, or `None` for a plain file name. An error for a name with
    /// two frame numbers, or with a `%` besides its frame number that is not `%%`.
    pub fn parse(path: &Path) -> Result<Option<FramePattern>, Error> {
        let text = path.to_string_lossy();
        let bad = |why: &str| {
            Error::Input(format!(
                "--out: '{}': {why} (a frame pattern has one %d or %0Nd, and %% for a %)",
                framework::input_file::excerpt(&text)
            ))
        };
        let directives = find_directives(&text);
        match directives.len() {
            0 => return Ok(None),
            1 => {}
            _ => return Err(bad("more than one frame number")),
        }
        let (start, end, width) = directives[0];
        let literal = |s: &str| -> Result<String, Error> {
            let mut out = String::new();
            let mut chars = s.chars();
            while let Some(c) = chars.next() {
                if c == '%' {
                    match chars.next() {
                        Some('%') => out.push('%'),
                        _ => return Err(bad("a % that is neither %% nor the frame number")),
                    }
                } else {
                    out.push(c);
                }
            }
            Ok(out)
        };
        Ok(Some(FramePattern {
            before: literal(&text[..start])?,
            after: literal(&text[end..])?,
            width,
        }))
    }

    /// The path of frame `index`.
    pub fn path(&self, index: u32) -> PathBuf {
        let w = self.width;
        PathBuf::from(format!("{}{index:0w$}{}", self.before, self.after))
    }
}

/// The `%d` and `%0Nd` directives in `text`, as (start, end, width), `%%` skipped.
fn find_directives(text: &str) -> Vec<(usize, usize, usize)> {
    let bytes = text.as_bytes();
    let mut found = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] != b'%' {
            i += 1;
            continue;
        }
        if bytes.get(i + 1) == Some(&b'%') {
            i += 2;
            continue;
        }
        // %d, or %0 then one digit 1-9 then d.
        let (width, len) = match (bytes.get(i + 1), bytes.get(i + 2), bytes.get(i + 3)) {
            (Some(b'd'), _, _) => (0, 2),
            (Some(b'0'), Some(&n @ b'1'..=b'9'), Some(b'd')) => ((n - b'0') as usize, 4),
            _ => {
                i += 1;
                continue;
            }
        };
        found.push((i, i + len, width));
        i += len;
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Option<FramePattern>, Error> {
        FramePattern::parse(Path::new(s))
    }

    #[test]
    fn numbers_frames_as_printf_does() {
        let p = parse("out/shot-%04d.png").unwrap().unwrap();
        assert_eq!(p.path(0), PathBuf::from("out/shot-0000.png"));
        assert_eq!(p.path(123), PathBuf::from("out/shot-0123.png"));
        assert_eq!(p.path(12345), PathBuf::from("out/shot-12345.png"));
        let p = parse("f%d.png").unwrap().unwrap();
        assert_eq!(p.path(7), PathBuf::from("f7.png"));
        let p = parse("100%%-%03d.png").unwrap().unwrap();
        assert_eq!(p.path(5), PathBuf::from("100%-005.png"));
    }

    #[test]
    fn a_name_without_a_frame_number_is_one_file() {
        for name in ["b.png", "100%.png", "a%%b.png", "%x.png", "%5d.png"] {
            assert_eq!(parse(name).unwrap(), None, "{name}");
        }
    }

    #[test]
    fn two_numbers_or_a_stray_percent_in_a_pattern_are_refused() {
        for name in ["%d-%d.png", "%04d/%02d.png", "50%-%03d.png"] {
            let e = parse(name).unwrap_err().to_string();
            assert!(e.contains("--out") && e.contains(name), "{name}: {e}");
        }
    }
}
