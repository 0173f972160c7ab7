//! The bubble's sphere meshes, and which one a bubble gets where it is drawn.
//!
//! A bubble is drawn into the main view and into the cube faces of every other bubble's
//! probe; in a 64² face it may be four texels across while it fills a fifth of the main
//! view. A bubble wobbled as a mesh into this frame's faces gets the coarsest mesh whose
//! silhouette stays within an eighth of a texel of that face (`face_meshes.rs`). On
//! llvmpipe a capture's time went mostly to the other bubbles' triangles (the main
//! view's 96×48 mesh drawn into six faces, twice), so this is what makes drawing
//! bubbles into each other's reflections affordable. (Half a texel instead: 4 %
//! off the default frame at 640×360, and the bench's bubble-pixel error up by 0.0006
//! seeded, 0.0002 busy; not taken.)
//!
//! With the exact surface the main view draws no sphere at all but the polygon around
//! the bubble's silhouette (`render/silhouette.rs`); a mesh is then only a shell that
//! the ray cast starts from where a polygon is not drawn (bubbles drawn into faces with
//! the exact surface, and a tessellation forced to show the shell's), and the image is
//! the same on every shell (a GL test), so the shell is always the coarsest sphere,
//! [`SHELL_LOD`]. Triangles are what llvmpipe pays for: it shades a triangle's
//! fragments in blocks, so the blocks along each edge run the ray cast once for each
//! triangle they touch; the default frame at 640×360 was about a fifth faster with the
//! 12×6 shell than with shells tessellated by screen size, its image within 1 level,
//! and the window's bubble pass 0.75× with the polygon instead of the 12×6 shell.

use crate::render::bubble::shell_radius;
use framework::{shapes, Gl, VertexArray};
use std::rc::Rc;

/// Tessellations of the bubble sphere, coarse to fine: (segments around, rings).
pub const LODS: [(u32, u32); 4] = [(12, 6), (24, 12), (48, 24), (96, 48)];
/// The tessellation used when it is not chosen by size (the report's mesh).
pub const DEFAULT_LOD: usize = 2;
/// The exact surface's shell, in the main view and in faces: the coarsest.
pub const SHELL_LOD: usize = 0;
/// The finest.
pub const FINEST_LOD: usize = LODS.len() - 1;

/// The coarsest level whose silhouette error stays under an eighth of a pixel for a
/// sphere `radius_px` pixels across (radius) in the image it is drawn into.
///
/// A circle of radius r drawn with n segments is off by r·(1 − cos(π/n)) ≈ r·π²/(2n²):
/// n ≥ 2π√r keeps that at r·π²/(2·4π²·r) = 1/8 px. The wobble and the shading need the
/// margin.
pub fn lod_for_radius(radius_px: f32) -> usize {
    if radius_px.is_nan() || radius_px <= 0.0 {
        return 0;
    }
    let wanted = std::f32::consts::TAU * radius_px.min(1e6).sqrt();
    LODS.iter()
        .position(|&(segments, _)| segments as f32 >= wanted)
        .unwrap_or(FINEST_LOD)
}

/// The radius in pixels of a sphere of radius `r` whose centre is `d` from the eye, in
/// an image of focal length `focal` pixels (its silhouette cone's tangent, times the
/// focal length); infinite when the eye is inside it.
pub fn projected_radius(focal: f32, r: f32, d: f32) -> f32 {
    if d <= r {
        f32::INFINITY
    } else {
        focal * r / (d * d - r * r).sqrt()
    }
}

/// The sphere at every level of [`LODS`], made once, and the polygon the main view
/// draws a bubble with the exact surface as (`render/silhouette.rs`).
pub struct Tessellations {
    meshes: Vec<Rc<VertexArray>>,
    silhouette: VertexArray,
    /// Each level's triangle indices (a wobbled copy is drawn with them).
    indices: Vec<Vec<u32>>,
}

impl Tessellations {
    /// Uploads every level.
    pub fn new(gl: &Gl) -> framework::Result<Self> {
        let spheres: Vec<_> = LODS
            .iter()
            .map(|&(segments, rings)| shapes::sphere(1.0, segments, rings))
            .collect();
        let meshes = spheres
            .iter()
            .map(|m| VertexArray::from_mesh(gl, m).map(Rc::new))
            .collect::<framework::Result<Vec<_>>>()?;
        let indices = spheres.into_iter().map(|m| m.indices).collect();
        Ok(Tessellations {
            meshes,
            silhouette: crate::render::silhouette::mesh(gl)?,
            indices,
        })
    }

    /// The polygon the main view draws a bubble with the exact surface as.
    pub fn silhouette(&self) -> &VertexArray {
        &self.silhouette
    }

    /// An empty vertex array for a wobbled copy of `lod` (position and normal per
    /// vertex, the level's triangles), for `Renderer::transform_vertices` to fill.
    pub fn wobble_target(&self, gl: &Gl, lod: usize) -> framework::Result<VertexArray> {
        let lod = lod.min(FINEST_LOD);
        let vertices = self.meshes[lod].vertex_count() as usize;
        VertexArray::for_feedback(
            gl,
            &[3, 3],
            vertices,
            &self.indices[lod],
            framework::resources::Primitive::Triangles,
        )
    }

    /// The mesh of `lod`.
    pub fn mesh(&self, lod: usize) -> &Rc<VertexArray> {
        &self.meshes[lod.min(FINEST_LOD)]
    }

    /// The exact surface's shell radius (in radii) for `lod` and a wobble amplitude.
    pub fn shell(lod: usize, wobble_amplitude: f32) -> f32 {
        let (segments, rings) = LODS[lod.min(FINEST_LOD)];
        shell_radius(segments, rings, wobble_amplitude)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_level_grows_with_size_and_stays_in_range() {
        assert_eq!(lod_for_radius(0.0), 0);
        assert_eq!(lod_for_radius(f32::NAN), 0, "NaN is no size");
        assert_eq!(lod_for_radius(f32::INFINITY), FINEST_LOD);
        let mut last = 0;
        for r in [0.5, 2.0, 4.0, 10.0, 30.0, 100.0, 1000.0] {
            let lod = lod_for_radius(r);
            assert!(lod >= last, "{r} px: {lod} < {last}");
            // The eighth-of-a-pixel bound holds wherever a level is fine enough for it.
            let n = LODS[lod].0 as f32;
            let error = r * (1.0 - (std::f32::consts::PI / n).cos());
            assert!(
                error <= 0.126 || lod == FINEST_LOD,
                "{r} px: {error} px off"
            );
            last = lod;
        }
        // A bubble four texels across in a face gets the coarsest mesh.
        assert_eq!(lod_for_radius(2.0), 0);
    }

    #[test]
    fn projected_radius_is_the_silhouette_cone() {
        let r = projected_radius(100.0, 1.0, 2.0);
        assert!((r - 100.0 / 3f32.sqrt()).abs() < 1e-4, "{r}");
        assert_eq!(projected_radius(100.0, 1.0, 0.5), f32::INFINITY);
    }
}
