//! The GLSL preprocessor of the shader loader: `#include "file"` and `#line`.
//!
//! Shader files do not start with `#version`; the loader writes `#version 330 core`
//! and the `#define` prefix first, then the file. Each `#include "name"` is resolved
//! relative to the including file's folder and replaced by that file's text between
//! `#line` directives, so the compiler's line numbers point into the right file.
//!
//! GLSL's `#line N S` takes a source-string *number* S, not a name, and Mesa 22 reports
//! S = 0 whatever the directive said. So the file is also encoded in the line number:
//! line `L` of file `k` (the index into [`PreprocessedSource::files`]) is numbered
//! `k · LINE_STRIDE + L`. [`PreprocessedSource::locate`] decodes a compiler log back
//! into file and line, whichever of the two the driver kept.
//!
//! Every file is included at most once per shader (as with `#pragma once`), so include
//! cycles and diamonds are harmless.

use super::source_dir::{normalize, SourceDir};
use crate::{Error, Result};
use std::path::{Path, PathBuf};

/// Line numbers of file `k` start at `k · LINE_STRIDE + 1` (files are shorter).
pub const LINE_STRIDE: u32 = 100_000;

/// A shader source with its includes resolved.
#[derive(Clone, Debug)]
pub struct PreprocessedSource {
    /// The text handed to the compiler.
    pub text: String,
    /// The files (as messages show them), indexed by the `#line` source-string
    /// numbers in `text`.
    pub files: Vec<PathBuf>,
}

/// The first error in a compiler log, with its file and line resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct LogLocation {
    /// The file the error is in.
    pub file: PathBuf,
    /// Its 1-based line (0 if the log named none).
    pub line: u32,
    /// The message text.
    pub message: String,
}

/// Reads `rel` from `dir`, resolving includes, and prefixes `#version 330 core` and
/// `header`.
pub fn preprocess(dir: &SourceDir, rel: &Path, header: &str) -> Result<PreprocessedSource> {
    let mut out = PreprocessedSource {
        text: String::new(),
        files: Vec::new(),
    };
    out.text.push_str("#version 330 core\n");
    out.text.push_str(header);
    if !header.is_empty() && !header.ends_with('\n') {
        out.text.push('\n');
    }
    let mut seen = Vec::new();
    expand(dir, &normalize(rel), &mut out, &mut seen, None)?;
    Ok(out)
}

fn expand(
    dir: &SourceDir,
    rel: &Path,
    out: &mut PreprocessedSource,
    seen: &mut Vec<PathBuf>,
    from: Option<(&Path, u32)>,
) -> Result<()> {
    if seen.iter().any(|s| s == rel) {
        return Ok(());
    }
    let path = dir.display_path(rel);
    let text = dir.read_text(rel).map_err(|e| match from {
        Some((file, line)) => Error::ShaderSource {
            file: file.to_path_buf(),
            line,
            message: format!("cannot include \"{}\": {e}", rel.display()),
        },
        None => e,
    })?;
    let path = path.as_path();
    let index = out.files.len();
    seen.push(rel.to_path_buf());
    out.files.push(path.to_path_buf());
    let first_line = index as u32 * LINE_STRIDE;
    out.text
        .push_str(&format!("#line {} {index}\n", first_line + 1));
    for (n, line) in text.lines().enumerate() {
        let number = n as u32 + 1;
        let directive = line.trim_start();
        if let Some(rest) = directive.strip_prefix("#include") {
            let name = parse_include(rest).ok_or_else(|| Error::ShaderSource {
                file: path.to_path_buf(),
                line: number,
                message: format!(
                    "malformed include '{}': expected #include \"file\"",
                    line.trim()
                ),
            })?;
            let folder = rel.parent().unwrap_or(Path::new(""));
            expand(
                dir,
                &normalize(&folder.join(name)),
                out,
                seen,
                Some((path, number)),
            )?;
            out.text
                .push_str(&format!("#line {} {index}\n", first_line + number + 1));
        } else if directive.starts_with("#version") {
            return Err(Error::ShaderSource {
                file: path.to_path_buf(),
                line: number,
                message: "remove #version: the loader writes '#version 330 core' itself".into(),
            });
        } else {
            out.text.push_str(line);
            out.text.push('\n');
        }
    }
    Ok(())
}

fn parse_include(rest: &str) -> Option<&str> {
    let rest = rest.trim();
    let inner = rest.strip_prefix('"')?;
    let end = inner.find('"')?;
    if !inner[end + 1..].trim().is_empty() || end == 0 {
        return None;
    }
    Some(&inner[..end])
}

impl PreprocessedSource {
    /// Finds the first error in a compiler `log` and maps its source-string number to a
    /// file. Understands Mesa's `S:L(C): error: …` and NVIDIA's `S(L) : error …`.
    pub fn locate(&self, log: &str) -> LogLocation {
        let fallback = LogLocation {
            file: self.files.first().cloned().unwrap_or_default(),
            line: 0,
            message: log
                .lines()
                .next()
                .unwrap_or("unknown error")
                .trim()
                .to_string(),
        };
        let error_line = log
            .lines()
            .find(|l| l.contains("error"))
            .or_else(|| log.lines().next());
        let Some(text) = error_line else {
            return fallback;
        };
        match parse_location(text) {
            Some((source, line, message)) => {
                let (index, line) = decode(source, line);
                LogLocation {
                    file: self
                        .files
                        .get(index)
                        .cloned()
                        .unwrap_or_else(|| fallback.file.clone()),
                    line,
                    message: message.trim().to_string(),
                }
            }
            None => LogLocation {
                message: text.trim().to_string(),
                ..fallback
            },
        }
    }

    /// The log with every `S:L(C)` / `S(L)` prefix rewritten to `file:L`.
    pub fn rewrite_log(&self, log: &str) -> String {
        log.lines()
            .map(|l| match parse_location(l) {
                Some((s, line, msg)) => {
                    let (index, line) = decode(s, line);
                    match self.files.get(index) {
                        Some(f) => format!("{}:{line}: {}", f.display(), msg.trim()),
                        None => l.to_string(),
                    }
                }
                None => l.to_string(),
            })
            .collect::<Vec<_>>()
            .join("\n")
    }
}

/// The file index and in-file line of a reported (source, line): the line number
/// carries the file (see [`LINE_STRIDE`]); the source number is used if the line does not.
fn decode(source: usize, line: u32) -> (usize, u32) {
    if line > LINE_STRIDE {
        ((line / LINE_STRIDE) as usize, line % LINE_STRIDE)
    } else {
        (source, line)
    }
}

/// Parses `S:L(C): msg` (Mesa) or `S(L) : msg` (NVIDIA) into (S, L, msg).
fn parse_location(text: &str) -> Option<(usize, u32, &str)> {
    let digits = |s: &str| s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len());
    let t = text.trim_start();
    let n = digits(t);
    if n == 0 {
        return None;
    }
    let source: usize = t[..n].parse().ok()?;
    let rest = &t[n..];
    if let Some(rest) = rest.strip_prefix(':') {
        let m = digits(rest);
        let line: u32 = rest[..m].parse().ok()?;
        let after = &rest[m..];
        let after = match after.strip_prefix('(') {
            Some(a) => &a[a.find(')')? + 1..],
            None => after,
        };
        Some((source, line, after.strip_prefix(':').unwrap_or(after)))
    } else if let Some(rest) = rest.strip_prefix('(') {
        let m = digits(rest);
        let line: u32 = rest[..m].parse().ok()?;
        let after = rest[m..].strip_prefix(')')?.trim_start();
        Some((source, line, after.strip_prefix(':').unwrap_or(after)))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(files: &[(&str, &str)]) -> PathBuf {
        let base = std::env::temp_dir().join(format!(
            "pp-{}-{}",
            std::process::id(),
            files.iter().map(|f| f.0.len() + f.1.len()).sum::<usize>()
        ));
        let _ = std::fs::remove_dir_all(&base);
        for (name, text) in files {
            let p = base.join(name);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, text).unwrap();
        }
        base
    }

    #[test]
    fn include_is_wrapped_in_line_directives() {
        let d = dir(&[
            ("main.fs", "a\n#include \"lib/x.glsl\"\nb\n"),
            ("lib/x.glsl", "x1\nx2\n"),
        ]);
        let p = preprocess(&SourceDir::disk(&d), Path::new("main.fs"), "#define K 1").unwrap();
        let expected =
            "#version 330 core\n#define K 1\n#line 1 0\na\n#line 100001 1\nx1\nx2\n#line 3 0\nb\n";
        assert_eq!(p.text, expected);
        assert_eq!(p.files.len(), 2);
        assert!(p.files[1].ends_with("lib/x.glsl"));
    }

    #[test]
    fn includes_resolve_relative_to_the_including_file_and_only_once() {
        let d = dir(&[
            ("m.fs", "#include \"a/one.glsl\"\n#include \"a/two.glsl\"\n"),
            ("a/one.glsl", "#include \"two.glsl\"\none\n"),
            ("a/two.glsl", "#include \"one.glsl\"\ntwo\n"),
        ]);
        let p = preprocess(&SourceDir::disk(&d), Path::new("m.fs"), "").unwrap();
        assert_eq!(p.text.matches("one\n").count(), 1);
        assert_eq!(p.text.matches("two\n").count(), 1);
        assert_eq!(p.files.len(), 3);
    }

    #[test]
    fn missing_include_names_file_and_line() {
        let d = dir(&[("bad.vs", "x\ny\n#include \"nope.glsl\"\n")]);
        let e = preprocess(&SourceDir::disk(&d), Path::new("bad.vs"), "")
            .unwrap_err()
            .to_string();
        assert!(e.contains("bad.vs:3:"), "{e}");
        assert!(e.contains("nope.glsl"), "{e}");
    }

    #[test]
    fn malformed_include_and_version_are_errors() {
        let d = dir(&[
            ("m1.fs", "#include <x.glsl>\n"),
            ("m2.fs", "\n#version 450\n"),
        ]);
        let e = preprocess(&SourceDir::disk(&d), Path::new("m1.fs"), "")
            .unwrap_err()
            .to_string();
        assert!(e.contains("m1.fs:1:") && e.contains("malformed"), "{e}");
        let e = preprocess(&SourceDir::disk(&d), Path::new("m2.fs"), "")
            .unwrap_err()
            .to_string();
        assert!(e.contains("m2.fs:2:") && e.contains("#version"), "{e}");
    }

    #[test]
    fn compiler_logs_map_to_files() {
        let p = PreprocessedSource {
            text: String::new(),
            files: vec!["main.fs".into(), "noise.glsl".into()],
        };
        let mesa = "1:17(12): error: `foo' undeclared\n0:3(1): error: x";
        // Mesa 22 drops the source number; the line number still carries the file.
        let mesa22 = "0:100017(12): error: `foo' undeclared";
        assert_eq!(p.locate(mesa22), p.locate(mesa));
        assert_eq!(
            p.locate(mesa),
            LogLocation {
                file: "noise.glsl".into(),
                line: 17,
                message: "error: `foo' undeclared".into()
            }
        );
        let nv = "1(4) : error C1008: undefined variable";
        let l = p.locate(nv);
        assert_eq!((l.file, l.line), ("noise.glsl".into(), 4));
        assert!(p.rewrite_log(mesa).starts_with("noise.glsl:17: error"));
    }
}
