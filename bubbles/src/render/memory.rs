//! GPU memory, estimated before it is allocated, against a budget.
//!
//! llvmpipe keeps "GPU" memory in the process's own RAM, and a valid scene can ask for
//! far more than a machine has (28 000 bubbles with a 128² cube map each is 28 GiB; a
//! 16384×8192 image needs 4 GiB of render targets). So before anything is made, the app
//! adds up what the frame will create — every render target, cube map and mip level,
//! from the formats the deferred pipeline uses — and refuses with the estimate, the
//! budget and the knob to turn when it does not fit. Probes that grow later (face size
//! by screen size) are checked again when they grow, and stay at their size if the
//! growth would not fit. The driver's size limits are checked here too, by name.

use crate::cli::scene::Scene;
use crate::Error;
use framework::Capabilities;

/// Bytes per pixel of one view's targets: G-buffer RGBA8 + RGBA16F + 32-bit float
/// depth, HDR colour RGBA16F (the lights are shaded in the composite: no target).
pub const VIEW_BYTES_PER_PIXEL: u64 = 4 + 8 + 4 + 8;

/// Bytes per pixel that every view and capture adds in a scene with models: the
/// G-buffer's third target (RGBA16F emission and metalness) and the stencil that marks
/// each pixel's kind of surface (32-bit float depth with 8-bit stencil is stored in 8
/// bytes, not 4).
pub const MATERIAL_BYTES_PER_PIXEL: u64 = 8 + 4;

/// Bytes per pixel of the main view's 8-bit output image and its read-back copy.
pub const OUTPUT_BYTES_PER_PIXEL: u64 = 4 + 4;

/// Bytes per texel of a reflection cube map (RGBA16F).
pub const CUBE_BYTES_PER_TEXEL: u64 = 8;

/// Bytes per texel of a probe's lookup maps for the lamp correction, mipmapped like
/// its cube map: albedo RGBA8, normal RGBA16F, unlit radiance and distance RGBA16F.
pub const LOOKUP_BYTES_PER_TEXEL: u64 = 4 + 8 + 8;

/// A probe's lookup maps at `size`² with their mip levels.
pub fn lookup_maps_bytes(size: u32) -> u64 {
    6 * mip_chain_texels(size) * LOOKUP_BYTES_PER_TEXEL
}

/// Texels of one face with its whole mip chain.
pub fn mip_chain_texels(size: u32) -> u64 {
    let mut s = size as u64;
    let mut n = 0;
    while s > 0 {
        n += s * s;
        s /= 2;
    }
    n
}

/// A mipmapped cube map of `size`² faces.
pub fn cube_map_bytes(size: u32) -> u64 {
    6 * mip_chain_texels(size) * CUBE_BYTES_PER_TEXEL
}

/// The deferred targets of captures at `size`² (one set per face size; six layers of
/// each for layered capture).
pub fn capture_targets_bytes(size: u32, layered: bool) -> u64 {
    let layers = if layered { 6 } else { 1 };
    layers * (size as u64).pow(2) * VIEW_BYTES_PER_PIXEL
}

/// Bytes per texel of a relightable probe's own targets: G-buffer RGBA8 + RGBA16F + 32-bit
/// float depth — six layers, kept with the probe.
pub const KEPT_BYTES_PER_TEXEL: u64 = 4 + 8 + 4;

/// A relightable probe's kept G-buffer at `size`² (six layers).
pub fn kept_targets_bytes(size: u32) -> u64 {
    6 * (size as u64).pow(2) * KEPT_BYTES_PER_TEXEL
}

/// A list of what a frame will allocate, with the budget it must fit.
#[derive(Clone, Debug, Default)]
pub struct MemoryEstimate {
    /// (what, bytes), in the order added.
    pub items: Vec<(String, u64)>,
    /// Of their total, the content's ([`MemoryEstimate::add_content`]).
    content: u64,
    /// The environment cube's face size, once added.
    environment_face: Option<u32>,
}

pub use framework::content_budget::human;

impl MemoryEstimate {
    /// The sum.
    pub fn total(&self) -> u64 {
        self.items.iter().map(|(_, b)| b).sum()
    }

    fn add(&mut self, what: String, bytes: u64) {
        self.items.push((what, bytes));
    }

    /// Adds the G-buffer's third target over `pixels` when `scene` has models.
    fn add_material(&mut self, scene: &Scene, what: &str, pixels: u64) {
        if !scene.models.is_empty() {
            self.add(
                format!("{what}: the models' material target and stencil"),
                pixels * MATERIAL_BYTES_PER_PIXEL,
            );
        }
    }

    /// Adds what loading the content was charged (`framework::content_budget`).
    pub fn add_content(&mut self, content: &framework::content_budget::ContentBudget) {
        for (what, bytes) in content.items() {
            self.items.push((what.clone(), *bytes));
            self.content += bytes;
        }
    }

    /// Bytes of content (models, their textures) in the estimate.
    pub fn content(&self) -> u64 {
        self.content
    }

    /// What the first frame of `scene` allocates: the main view's targets and output,
    /// every probe's cube map at its first size, and the capture targets of that size.
    pub fn first_frame(scene: &Scene, probes: usize, layered: bool) -> Self {
        let (w, h) = (scene.render.width as u64, scene.render.height as u64);
        let r = &scene.reflections;
        let first = r.first_face();
        let mut e = MemoryEstimate::default();
        e.add(
            format!("main view {w}x{h} (G-buffer, HDR, output)"),
            w * h * (VIEW_BYTES_PER_PIXEL + OUTPUT_BYTES_PER_PIXEL),
        );
        e.add_material(scene, "main view", w * h);
        if r.exact_surface() {
            // The copy of the depth the bubbles drawn as their silhouettes test their hits
            // against (`render/app/frame.rs`), in the G-buffer depth's format.
            let bytes = if scene.models.is_empty() { 4 } else { 8 };
            e.add(
                "main view's depth copy (the bubbles' hits)".into(),
                w * h * bytes,
            );
        }
        // Each bubble's wobbled copy of its mesh for the cube faces: position and normal
        // per vertex, (segments + 1) × (rings + 1) vertices, at the level of the
        // bubble's size in a face — finer than the default 48×24 only where it spans
        // over 58 texels of radius (a few bubbles next to a large probe), so the default
        // level is counted for it.
        let vertices = |lod: usize| {
            let (segments, rings) = crate::render::tessellation::LODS[lod];
            ((segments + 1) * (rings + 1)) as u64
        };
        let n = scene.bubbles.len() as u64;
        if r.face_bubbles_as_mesh() {
            let bytes = n * vertices(crate::render::tessellation::DEFAULT_LOD) * 24;
            e.add(format!("{n} wobbled meshes for the cube faces"), bytes);
        }
        if scene.render.antialias == Some(framework::render::Antialias::Fxaa) {
            e.add(format!("anti-aliasing input {w}x{h}"), w * h * 4);
        }
        if probes > 0 {
            e.add(
                format!("{probes} cube maps at {first}² with mip levels"),
                probes as u64 * cube_map_bytes(first),
            );
            if r.corrections.lamps {
                e.add(
                    format!("{probes} lookup maps at {first}² (lamp correction)"),
                    probes as u64 * lookup_maps_bytes(first),
                );
            }
            let texels = 6 * (first as u64).pow(2);
            if r.relights() {
                e.add(
                    format!("{probes} kept G-buffers at {first}² (relight)"),
                    probes as u64 * kept_targets_bytes(first),
                );
                e.add_material(scene, "kept G-buffers", probes as u64 * texels);
            } else {
                e.add(
                    format!("capture targets at {first}²"),
                    capture_targets_bytes(first, layered),
                );
                let layers = if layered { 6 } else { 1 };
                e.add_material(scene, "capture targets", layers * (first as u64).pow(2));
            }
        }
        e
    }

    /// Adds an environment made from a `width`×`height` panorama: the RGBA32F panorama
    /// and its mipmapped RGBA16F cube map (`framework::render::environment`).
    pub fn with_environment(mut self, width: u32, height: u32) -> Self {
        let face = framework::render::environment::face_size_for(width);
        self.environment_face = Some(face);
        self.add(
            format!("HDR panorama {width}x{height} and its {face}² cube map"),
            width as u64 * height as u64 * 16 + cube_map_bytes(face),
        );
        self
    }

    /// Adds what lights a scene's models (`framework::render::image_lighting`): the
    /// prefiltered specular map of the environment's `face`² size (the procedural sky's
    /// cube too, at 128², when there is no panorama) and the split-sum table. Nothing
    /// without models.
    pub fn with_image_lighting(mut self, scene: &Scene) -> Self {
        if scene.models.is_empty() {
            return self;
        }
        use framework::render::image_lighting::brdf_table::BRDF_TABLE_SIZE;
        let table = (BRDF_TABLE_SIZE as u64).pow(2) * 16;
        let maps = match &self.environment_face {
            Some(face) => cube_map_bytes(*face),
            None => 2 * cube_map_bytes(128),
        };
        self.add("the models' image-based lighting".into(), maps + table);
        self
    }

    /// What the app holds when its probes have these face sizes (each distinct size
    /// also has its capture targets).
    pub fn with_probes(scene: &Scene, sizes: &[u32], layered: bool) -> Self {
        let mut e = Self::first_frame(scene, 0, layered);
        let texels: u64 = sizes.iter().map(|&s| 6 * (s as u64).pow(2)).sum();
        let cubes: u64 = sizes.iter().map(|&s| cube_map_bytes(s)).sum();
        e.add(format!("{} cube maps", sizes.len()), cubes);
        if scene.reflections.corrections.lamps {
            let lookup: u64 = sizes.iter().map(|&s| lookup_maps_bytes(s)).sum();
            e.add(
                format!("{} lookup maps (lamp correction)", sizes.len()),
                lookup,
            );
        }
        if scene.reflections.relights() {
            let kept: u64 = sizes.iter().map(|&s| kept_targets_bytes(s)).sum();
            e.add(format!("{} kept G-buffers (relight)", sizes.len()), kept);
            e.add_material(scene, "kept G-buffers", texels);
            return e;
        }
        let mut distinct = sizes.to_vec();
        distinct.sort_unstable();
        distinct.dedup();
        for s in distinct {
            e.add(
                format!("capture targets at {s}²"),
                capture_targets_bytes(s, layered),
            );
            let layers = if layered { 6 } else { 1 };
            e.add_material(scene, "capture targets", layers * (s as u64).pow(2));
        }
        e
    }

    /// Refuses when the total is over `budget`, naming the largest items and the knobs.
    pub fn check(&self, budget: u64, file: &std::path::Path) -> Result<(), Error> {
        let total = self.total();
        if total <= budget {
            return Ok(());
        }
        let mut items = self.items.clone();
        items.sort_by_key(|item| std::cmp::Reverse(item.1));
        let parts: Vec<String> = items
            .iter()
            .take(3)
            .map(|(what, b)| format!("{what}: {}", human(*b)))
            .collect();
        Err(Error::Input(format!(
            "{}: the frame needs an estimated {} of GPU memory ({}), over the memory budget of {}; \
             lower --width/--height, render.cube_size or reflections.faces.size, use fewer bubbles \
             or share_distance, or raise --memory-budget",
            file.display(),
            human(total),
            parts.join(", "),
            human(budget)
        )))
    }
}

/// Checks the sizes the scene asks for against the driver's limits, by name.
pub fn check_limits(scene: &Scene, caps: &Capabilities) -> Result<(), Error> {
    let (w, h) = (scene.render.width, scene.render.height);
    let file = scene.file.display();
    for (limit, name) in [
        (caps.max_texture_size, "GL_MAX_TEXTURE_SIZE"),
        (caps.max_renderbuffer_size, "GL_MAX_RENDERBUFFER_SIZE"),
    ] {
        if w > limit || h > limit {
            return Err(Error::Input(format!(
                "{file}: render size {w}x{h} exceeds {name} = {limit} of {}",
                caps.renderer
            )));
        }
    }
    let face = scene.reflections.max_face();
    if face > caps.max_cube_map_size {
        return Err(Error::Input(format!(
            "{file}: cube face size {face} exceeds GL_MAX_CUBE_MAP_TEXTURE_SIZE = {} of {}",
            caps.max_cube_map_size, caps.renderer
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reflections::settings::{FaceBubbles, ReflectionSettings, Surface};

    #[test]
    fn sizes_follow_the_formats() {
        assert_eq!(mip_chain_texels(4), 16 + 4 + 1);
        assert_eq!(cube_map_bytes(1), 6 * 8);
        // 128² RGBA16F cube, mipmapped: just over 1 MiB.
        assert!((cube_map_bytes(128) as f64 / (1 << 20) as f64 - 1.0).abs() < 0.34);
        assert_eq!(
            capture_targets_bytes(16, true),
            6 * capture_targets_bytes(16, false)
        );
        // The lamp correction's three maps: 20 bytes a texel against the cube's 8.
        assert_eq!(lookup_maps_bytes(32) * 8, cube_map_bytes(32) * 20);
    }

    #[test]
    fn a_huge_frame_is_refused_naming_budget_estimate_and_knobs() {
        let mut s = crate::cli::scene::load_default().unwrap();
        s.render.width = 16384;
        s.render.height = 8192;
        let e = MemoryEstimate::first_frame(&s, s.bubbles.len(), false);
        let m = e.check(2 << 30, &s.file).unwrap_err().to_string();
        for part in [
            "estimated",
            "4.01 GiB",
            "memory budget of 2.00 GiB",
            "--memory-budget",
            "main view 16384x8192",
        ] {
            assert!(m.contains(part), "{part}: {m}");
        }
        assert!(
            MemoryEstimate::first_frame(&crate::cli::scene::load_default().unwrap(), 6, false)
                .check(2 << 30, &s.file)
                .is_ok()
        );
    }

    #[test]
    fn models_add_the_material_target_and_their_lighting_and_nothing_else_does() {
        let plain = crate::cli::scene::load_default().unwrap();
        let mut with_model = plain.clone();
        with_model.models.push(crate::cli::scene::ModelSettings {
            path: "m.obj".into(),
            position: glam::Vec3::ZERO,
            rotation_deg: glam::Vec3::ZERO,
            scale: 1.0,
            color: glam::Vec3::ONE,
            variant: None,
        });
        let estimate = |s: &Scene| {
            MemoryEstimate::first_frame(s, 6, false)
                .with_image_lighting(s)
                .total()
        };
        let (w, h) = (plain.render.width as u64, plain.render.height as u64);
        let first = plain.reflections.first_face() as u64;
        let captures = if plain.reflections.relights() {
            6 * 6
        } else {
            1
        } * first
            * first;
        // Without a panorama the sky is drawn into a 128² cube, then prefiltered.
        let lighting = 2 * cube_map_bytes(128) + 32 * 32 * 16;
        let added = (w * h + captures) * MATERIAL_BYTES_PER_PIXEL + lighting;
        assert_eq!(estimate(&with_model) - estimate(&plain), added);
        assert_eq!(
            MemoryEstimate::first_frame(&plain, 6, false)
                .with_image_lighting(&plain)
                .total(),
            MemoryEstimate::first_frame(&plain, 6, false).total()
        );
    }

    #[test]
    fn the_exact_surface_adds_the_depth_copy_its_hits_are_tested_against() {
        let mut s = crate::cli::scene::load_default().unwrap();
        s.reflections = ReflectionSettings::preset("every-frame", 128).unwrap();
        let mesh = MemoryEstimate::first_frame(&s, 0, false).total();
        s.reflections.surface = Surface::Exact {
            in_faces: FaceBubbles::Exact,
        };
        let exact = MemoryEstimate::first_frame(&s, 0, false).total();
        assert_eq!(exact - mesh, 640 * 360 * 4);
    }

    #[test]
    fn the_environment_and_the_antialiasing_input_are_counted() {
        let mut s = crate::cli::scene::load_default().unwrap();
        let plain = MemoryEstimate::first_frame(&s, 0, false).total();
        s.render.antialias = Some(framework::render::Antialias::Fxaa);
        let aa = MemoryEstimate::first_frame(&s, 0, false);
        assert_eq!(aa.total() - plain, 640 * 360 * 4);
        let env = aa.clone().with_environment(1024, 512);
        assert_eq!(
            env.total() - aa.total(),
            1024 * 512 * 16 + cube_map_bytes(256)
        );
    }
}
