//! The ranges of validated values, one home for each, and the checks that scene files
//! and the command line share (`crate::cli::settings` applies them to flags).

/// The ranges of validated values (inclusive bounds).
pub mod limits {
    /// Image width and height, pixels.
    pub const IMAGE_SIZE: (i64, i64) = (1, 16384);
    /// Bubbles in a scene, listed and scattered together.
    pub const BUBBLES: (i64, i64) = (1, 100_000);
    /// Frames simulated by one run.
    pub const FRAMES: (i64, i64) = (1, 100_000);
    /// Time of the last frame, seconds.
    pub const TIME: (f64, f64) = (0.0, 1e9);
    /// Cube-map face size, texels.
    pub const CUBE_SIZE: (i64, i64) = (1, 4096);
    /// `world_offset` components.
    pub const WORLD_OFFSET: f64 = 1e12;
    /// The memory budget, bytes: 16 MiB to 1 TiB.
    pub const MEMORY_BUDGET: (u64, u64) = (16 << 20, 1 << 40);
    /// The default memory budget: 2 GiB.
    pub const DEFAULT_MEMORY_BUDGET: u64 = 2 << 30;
}

/// `x` as a `u32` when it lies in `lo ..= hi`, else the reason.
pub fn check_integer(x: i64, (lo, hi): (i64, i64)) -> Result<u32, String> {
    if x < lo || x > hi {
        return Err(format!("{x} is out of range {lo} ..= {hi}"));
    }
    Ok(x as u32)
}

/// `x` when it is finite and lies in `lo ..= hi`, else the reason.
pub fn check_number(x: f64, (lo, hi): (f64, f64)) -> Result<f64, String> {
    if !x.is_finite() || x < lo || x > hi {
        return Err(format!("{} is out of range {lo} ..= {hi}", short_number(x)));
    }
    Ok(x)
}

/// `x` as written in messages: plain, or in scientific notation when plain would be long
/// (`1e308`, not 309 digits; `1e-7`, not `0.0000001`).
pub fn short_number(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e10 || x.abs() < 1e-4) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A byte count written with a binary unit: `512MiB`, `2GiB`, `1.5 GiB`, `65536KiB`
/// (also `K`, `M`, `G`), within [`limits::MEMORY_BUDGET`].
pub fn parse_memory_size(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let split = t
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(t.len());
    let (number, unit) = t.split_at(split);
    let scale: u64 = match unit.trim() {
        "KiB" | "K" => 1 << 10,
        "MiB" | "M" => 1 << 20,
        "GiB" | "G" => 1 << 30,
        _ => {
            return Err(format!(
                "'{}' is not a size: write a number and KiB, MiB or GiB (e.g. 2GiB)",
                framework::input_file::excerpt(text)
            ))
        }
    };
    let n: f64 = number.parse().map_err(|_| {
        format!(
            "'{}' is not a size: write a number and KiB, MiB or GiB (e.g. 2GiB)",
            framework::input_file::excerpt(text)
        )
    })?;
    let bytes = n * scale as f64;
    let (lo, hi) = limits::MEMORY_BUDGET;
    if !bytes.is_finite() || bytes < lo as f64 || bytes > hi as f64 {
        return Err(format!("{} is out of range 16MiB ..= 1024GiB", t));
    }
    Ok(bytes as u64)
}
