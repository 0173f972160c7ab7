//! Memory that loading content may use, charged *before* each allocation.
//!
//! A small file can ask for a great deal: an OBJ of three vertices and 33 million
//! `f 1 2 3` lines, a 375 KB PNG that decodes to 11000² texels, a glTF whose million
//! nodes each draw the same mesh. The loaders count what a file will make from what it
//! declares — header dimensions, accessor counts, face lines, node counts — and charge
//! that here before reading or decoding it; the first charge past the budget is an error
//! naming the file, what it asked for and the budget. So a file either fits or costs
//! nothing but the time to count it.
//!
//! llvmpipe keeps "GPU" memory in the process's own RAM, so a charge covers both the
//! CPU copies a load makes and what the driver keeps (`BYTES_PER_*` below, measured
//! against peak RSS by `bubbles/tests/content_memory.rs`). Not charged: the
//! rasteriser's working memory while it bins a frame's triangles, which depends on how
//! many pixels and tiles they cover, not on what was uploaded (llvmpipe bounds it per
//! flushed scene, except within one draw: a single mesh of a million large, overlapping
//! triangles takes about a gigabyte while it is drawn).

use crate::{Error, Result};
use std::path::Path;

/// Bytes one model vertex costs while loading and on the GPU: position, normal,
/// texture coordinate and tangent in the loader's mesh (48), the interleaved upload
/// copy (48) and the driver's buffer (48), and room for a generated normal's sums.
pub const BYTES_PER_VERTEX: u64 = 176;

/// Bytes one index costs: the loader's `u32`, the driver's copy, and a parser's own.
pub const BYTES_PER_INDEX: u64 = 12;

/// Bytes one texel of a model texture costs: the decoder's image (up to 4), its RGBA8
/// copy (4) and the driver's RGBA8 texture with its mip levels (4 × 4/3).
pub const BYTES_PER_TEXEL: u64 = 14;

/// Bytes one scene-graph node costs (its transform, name, uniforms and the loader's
/// record of it).
pub const BYTES_PER_NODE: u64 = 1024;

/// Bytes one drawn mesh instance costs besides its node: llvmpipe's record of each draw
/// in a frame (measured: 100 000 draws of one triangle take about 100 MB more in a
/// frame of layered captures than in one without).
pub const BYTES_PER_DRAW: u64 = 1024;

/// What the driver and the program allow a file to ask for, besides memory: part of
/// a [`ContentBudget`].
#[derive(Clone, Copy, Debug)]
pub struct ContentLimits {
    /// The largest texture side (`GL_MAX_TEXTURE_SIZE`) and the renderer's name, for
    /// the message.
    pub max_texture_size: u32,
    /// The most point lights one file may bring.
    pub max_lights: usize,
}

impl ContentLimits {
    /// The limits of the current context.
    pub fn of(caps: &crate::Capabilities) -> Self {
        ContentLimits {
            max_texture_size: caps.max_texture_size,
            max_lights: MAX_FILE_LIGHTS,
        }
    }
}

/// The most point lights the scene file and the models together may bring: each costs a
/// draw in every view it touches, in the main view and every capture.
pub const MAX_FILE_LIGHTS: usize = 256;

/// A budget that loads are charged against, the limits they are held to, and the list
/// of what was charged.
#[derive(Clone, Debug)]
pub struct ContentBudget {
    limit: u64,
    spent: u64,
    items: Vec<(String, u64)>,
    /// The driver's and the program's limits.
    pub limits: ContentLimits,
}

/// Limits of no driver in particular (16384² textures, the GL 4.5 minimum), for tools
/// and tests.
pub const DEFAULT_LIMITS: ContentLimits = ContentLimits {
    max_texture_size: 16384,
    max_lights: MAX_FILE_LIGHTS,
};

impl ContentBudget {
    /// A budget of `limit` bytes.
    pub fn new(limit: u64) -> Self {
        Self::with_spent(limit, 0)
    }

    /// A budget of `limit` bytes of which `spent` are already planned (the frame's own
    /// targets): loads may use the rest.
    pub fn with_spent(limit: u64, spent: u64) -> Self {
        ContentBudget {
            limit,
            spent,
            items: Vec::new(),
            limits: DEFAULT_LIMITS,
        }
    }

    /// The same budget, holding loads to `limits`.
    pub fn with_limits(mut self, limits: ContentLimits) -> Self {
        self.limits = limits;
        self
    }

    /// No limit (tools and tests that only want the counts).
    pub fn unlimited() -> Self {
        Self::new(u64::MAX)
    }

    /// Charges `bytes` for `what` made from `file`, or refuses when they do not fit in
    /// what is left; a refused charge changes nothing.
    pub fn charge(&mut self, file: &Path, what: &str, bytes: u64) -> Result<()> {
        let left = self.limit.saturating_sub(self.spent);
        if bytes > left {
            return Err(Error::Input {
                path: file.to_path_buf(),
                reason: format!(
                    "{what} needs an estimated {}, more than the {} left of the memory budget \
                     of {} (raise --memory-budget)",
                    human(bytes),
                    human(left),
                    human(self.limit)
                ),
            });
        }
        self.spent += bytes;
        self.items
            .push((format!("{}: {what}", file.display()), bytes));
        Ok(())
    }

    /// [`ContentBudget::charge`] of `count` items of `each` bytes, with the product
    /// computed without overflow (a count near 2⁶² is refused, not wrapped).
    pub fn charge_each(&mut self, file: &Path, what: &str, count: u64, each: u64) -> Result<()> {
        self.charge(file, what, count.saturating_mul(each))
    }

    /// Bytes spent so far (with those planned before the first charge).
    pub fn spent(&self) -> u64 {
        self.spent
    }

    /// What was charged, in order: (file and what, bytes).
    pub fn items(&self) -> &[(String, u64)] {
        &self.items
    }
}

/// `bytes` in the largest binary unit that keeps it ≥ 1.
pub fn human(bytes: u64) -> String {
    let b = bytes as f64;
    if b >= (1u64 << 30) as f64 {
        format!("{:.2} GiB", b / (1u64 << 30) as f64)
    } else if b >= (1u64 << 20) as f64 {
        format!("{:.1} MiB", b / (1u64 << 20) as f64)
    } else {
        format!("{:.0} KiB", b / 1024.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_charge_past_the_budget_is_refused_and_changes_nothing() {
        let mut b = ContentBudget::new(1000);
        b.charge(Path::new("a.obj"), "vertices", 600).unwrap();
        let e = b
            .charge_each(Path::new("b.png"), "texels", 1 << 62, 14)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("b.png: texels needs an estimated"), "{e}");
        assert!(e.contains("--memory-budget"), "{e}");
        assert_eq!(b.spent(), 600);
        b.charge(Path::new("c.obj"), "indices", 400).unwrap();
        assert_eq!(b.items().len(), 2);
        assert!(b.charge(Path::new("c.obj"), "one more", 1).is_err());
    }
}
