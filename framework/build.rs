//! Embeds the repository's `shaders/` folder (every file, includes too) into the
//! framework, so binaries run without the source tree (`resources/source_dir.rs`).

use std::path::{Path, PathBuf};

fn walk(dir: &Path, files: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a readable folder entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            walk(&p, files);
        } else {
            files.push(p);
        }
    }
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shaders");
    let root = root
        .canonicalize()
        .expect("the repository's shaders/ folder");
    // A folder here makes cargo re-run this script when any file inside changes.
    println!("cargo:rerun-if-changed={}", root.display());
    let mut files = Vec::new();
    walk(&root, &mut files);
    let mut out = String::from(
        "/// The repository's `shaders/`, embedded at build time.\n\
         pub static EMBEDDED_SHADERS: EmbeddedDir = EmbeddedDir {\n    label: \"embedded shaders\",\n    files: &[\n",
    );
    for f in &files {
        let rel = f.strip_prefix(&root).expect("under shaders/");
        out.push_str(&format!(
            "        ({:?}, include_bytes!({:?})),\n",
            rel.to_string_lossy().replace('\\', "/"),
            f.display().to_string()
        ));
    }
    out.push_str("    ],\n};\n");
    let dest =
        PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("embedded_shaders.rs");
    std::fs::write(dest, out).expect("write embedded_shaders.rs");
}
