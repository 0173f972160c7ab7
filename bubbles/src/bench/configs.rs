//! What the benchmark runs: its seeded scene and its rows, a table of data — each row a
//! preset and the `[reflections]` keys it changes (read by the scene file's own
//! resolver, so a row is exactly what a scene file with those keys renders), and the
//! question it answers.

use super::{BenchOptions, Config};
use crate::cli::scene::scatter::Scatter;
use crate::cli::scene::{self, Scene};
use crate::render::mode::RenderMode;
use crate::Error;
use framework::render::Antialias;

/// The seeded benchmark scene: `n` bubbles seeded in the middle of the courtyard, sizes
/// shrinking as their number grows so they fit, the courtyard animated.
pub fn bench_scene(n: usize) -> Result<Scene, Error> {
    let mut s = scene::load_default()?;
    s.render.mode = RenderMode::Final;
    s.animated = true;
    let shrink = (16.0 / n.max(1) as f32).cbrt().min(1.5);
    let scatter = Scatter {
        count: n as u32,
        seed: 0,
        region: Scatter::COURTYARD,
        radius: Scatter::RADII.map(|r| r * shrink),
    };
    s.bubbles = scatter.bubbles(0);
    s.scatter = Some(scatter);
    Ok(s)
}

/// How a row looks: the reference's look (scored), a cost row that changes it, or the
/// scene without its bubbles (the floor).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Look {
    /// The reference's: `final`, no anti-aliasing.
    Reference,
    /// The physical film.
    Physical,
    /// With FXAA.
    Fxaa,
    /// The bubbles removed.
    NoBubbles,
}

/// One row: (name, preset, `[reflections]` keys, look, the question it answers). In the
/// keys, `{reference_face}` is the reference's face size.
type RowSpec = (&'static str, &'static str, &'static str, Look, &'static str);

/// The rows. The first four are the anchors every report needs; the rest answer the
/// questions of `docs/reflections.md`, one knob each against `seed` (the report's
/// scheme) or against `adaptive` (the default).
pub const ROWS: [RowSpec; 23] = [
    (
        "reference",
        "reference",
        "faces.size = {reference_face}",
        Look::Reference,
        "the truth: every face every frame, the exact surface, large faces",
    ),
    (
        "no-bubbles",
        "off",
        "",
        Look::NoBubbles,
        "the frame without its bubbles: the floor every row is measured against",
    ),
    (
        "seed",
        "every-frame",
        "",
        Look::Reference,
        "the report's scheme",
    ),
    (
        "no-reflections",
        "off",
        "",
        Look::Reference,
        "maps captured once: what live reflections cost",
    ),
    ("adaptive", "adaptive", "", Look::Reference, "the default"),
    (
        "face-256",
        "every-frame",
        "faces.size = 256",
        Look::Reference,
        "what larger faces buy in the report's scheme",
    ),
    (
        "interval-4",
        "every-frame",
        "schedule.interval = 4",
        Look::Reference,
        "the report's cure: every map every 4th frame",
    ),
    (
        "budget-6",
        "every-frame",
        "schedule.budget_faces = 6",
        Look::Reference,
        "the report's cure: a few faces a frame",
    ),
    (
        "share-1.5",
        "every-frame",
        "share_distance = 1.5",
        Look::Reference,
        "the report's cure: one map for bubbles close together",
    ),
    (
        "seed-exact-surface",
        "every-frame",
        "surface.kind = \"exact\"",
        Look::Reference,
        "how much of the report's error is its mesh",
    ),
    (
        "seed-layered",
        "every-frame",
        "capture = \"layered\"",
        Look::Reference,
        "one layered pass a map: the same image, what it saves",
    ),
    (
        "adaptive-mesh-surface",
        "adaptive",
        "surface.kind = \"mesh\"",
        Look::Reference,
        "what the exact surface costs and buys in the default",
    ),
    (
        "adaptive-expiry",
        "adaptive",
        "freshness.invalidation = false",
        Look::Reference,
        "what invalidation buys over expiry",
    ),
    (
        "adaptive-no-relight",
        "adaptive",
        "freshness.relight = false",
        Look::Reference,
        "re-lighting kept G-buffers: the same image, what it saves",
    ),
    (
        "adaptive-no-parallax",
        "adaptive",
        "corrections.parallax = false",
        Look::Reference,
        "what the parallax correction buys",
    ),
    (
        "adaptive-no-lamp-correction",
        "adaptive",
        "corrections.lamps = false",
        Look::Reference,
        "what the lamp correction buys",
    ),
    (
        "adaptive-exact-in-faces",
        "adaptive",
        "surface.in_faces = \"exact\"",
        Look::Reference,
        "what drawing bubbles into faces as meshes saves and loses",
    ),
    (
        "adaptive-budget-0.2",
        "adaptive",
        "schedule.budget_share = 0.2",
        Look::Reference,
        "the window's least capture budget (its frame-time target's floor)",
    ),
    (
        "adaptive-budget-0.5",
        "adaptive",
        "schedule.budget_share = 0.5",
        Look::Reference,
        "a smaller capture budget",
    ),
    (
        "adaptive-budget-0.9",
        "adaptive",
        "schedule.budget_share = 0.9",
        Look::Reference,
        "a larger capture budget",
    ),
    (
        "adaptive-unlimited",
        "adaptive",
        "schedule.error_budget = 0\nschedule.budget_share = 0",
        Look::Reference,
        "every stale face every frame: the default without staleness",
    ),
    (
        "adaptive-physical",
        "adaptive",
        "",
        Look::Physical,
        "what the physical film costs",
    ),
    (
        "adaptive-fxaa",
        "adaptive",
        "",
        Look::Fxaa,
        "what FXAA costs",
    ),
];

/// The rows a run without `--configs` has: the anchors, and the default without
/// staleness (what its schedule leaves on the table). The other rows, one knob each,
/// run on request (`--configs all` or by name): all 22 rows on both scenes at 640×360
/// take over an hour on this project's machine, these about a third of it.
pub const DEFAULT_ROWS: [&str; 6] = [
    "reference",
    "no-bubbles",
    "seed",
    "no-reflections",
    "adaptive",
    "adaptive-unlimited",
];

/// The rows as configurations, read through the scene file's resolver.
pub fn configs(o: &BenchOptions) -> Vec<Config> {
    ROWS.iter()
        .map(|&(name, preset, keys, look, question)| {
            let keys = keys.replace("{reference_face}", &o.reference_face.to_string());
            let text = format!(
                "[render]\ncube_size = {}\n[reflections]\npreset = \"{preset}\"\n{keys}\n",
                o.seed_face
            );
            let file = format!("bench row {name}");
            let scene = scene::parse(&text, std::path::Path::new(&file))
                .unwrap_or_else(|e| panic!("the bench's own row: {e}"));
            let mut c = Config::new(name, scene.reflections);
            c.question = question;
            match look {
                Look::Reference => {}
                Look::Physical => c.mode = RenderMode::Physical,
                Look::Fxaa => c.antialias = Antialias::Fxaa,
                Look::NoBubbles => c.bubbles = false,
            }
            c
        })
        .collect()
}
