//! Drawing bubbles far to near, two passes each, and making a probe's capture.

use super::*;
use crate::reflections::lamp_history::FaceLamps;
use crate::render::bubble::MAX_WOBBLE;
use crate::render::silhouette;
use framework::resources::{CubeMap, Uniforms};

/// A cube map of `size`² faces, cleared to black: `relightable`, with a G-buffer of its
/// own kept between captures; otherwise its targets share the deferred G-buffer depth
/// of that size. `lookup_maps`: keeping the surface its lamps lit too (for the lamp
/// correction).
pub(crate) fn new_capture(
    deferred: &mut DeferredRenderer,
    renderer: &mut Renderer,
    size: u32,
    (relightable, lookup_maps): (bool, bool),
) -> Result<CubeCapture, Error> {
    let gl = renderer.gl().clone();
    let mut capture = if relightable {
        CubeCapture::relightable(deferred, size, TextureFormat::Rgba16F)?
    } else {
        let depth = deferred
            .frame(size, size)?
            .gbuffer()
            .depth()
            .expect("G-buffer has depth")
            .clone();
        CubeCapture::mipmapped_with_depth(&gl, size, TextureFormat::Rgba16F, depth)?
    };
    if lookup_maps {
        capture = capture.with_lookup_maps(&gl)?;
    }
    capture.clear(renderer, Vec4::ZERO);
    Ok(capture)
}

/// A map's faces as the lamp correction needs them: where each was captured (relative to
/// the eye; zero for a face never captured) and the lamps of its capture.
pub(crate) struct CapturedFaces {
    pub eyes: [Vec3; 6],
    pub lamps: FaceLamps,
}

/// With `correct_lamps` (the program has the lamp correction), points a bubble's lamp
/// correction at `maps` (`None`: its map has none, and `map`, any cube map, fills the
/// samplers so each sees a texture of its type), with its faces' captures (`None`: no
/// face corrected yet).
pub(crate) fn set_lookup_maps(
    u: &mut Uniforms,
    (map, maps): (&Rc<CubeMap>, Option<&LookupMaps>),
    faces: Option<CapturedFaces>,
    correct_lamps: bool,
) {
    if !correct_lamps {
        return;
    }
    let (albedo, normal, unlit) = match maps {
        Some(m) => (&m.albedo, &m.normal, &m.unlit),
        None => (map, map, map),
    };
    let (eyes, corrected, then) = match faces {
        Some(f) => (f.eyes, f.lamps.corrected, f.lamps.then),
        None => ([Vec3::ZERO; 6], [0.0; 6], Vec::new()),
    };
    u.set("CorrectLamps", maps.is_some())
        .set("LookupAlbedo", albedo.clone())
        .set("LookupNormal", normal.clone())
        .set("LookupUnlit", unlit.clone())
        .set("ProbeEye", eyes.to_vec())
        .set("FaceCorrected", corrected.to_vec());
    if !then.is_empty() {
        u.set("LampThen", then);
    }
}

/// How the bubbles are drawn: their pipelines and which of them each bubble gets.
#[derive(Clone, Copy)]
pub(crate) struct BubbleDraw<'a> {
    pub pipelines: &'a BubblePipelines,
    pub sidedness: Sidedness,
    /// The main view's, with the lamp correction: the pipelines without it, and per
    /// bubble whether its map needs it (`Reflections::lamps_changed`).
    pub lamps: Option<(&'a BubblePipelines, &'a [bool])>,
    /// The main view's, with the exact surface: each bubble drawn as the polygon
    /// around its silhouette.
    pub silhouettes: Option<Silhouettes<'a>>,
}

/// Bubbles with the exact surface drawn as the polygon around their silhouette
/// (`render/silhouette.rs`) rather than their shell: the polygon's mesh, the view it is
/// made for, and the scene's depth, which the fragment stage tests each hit against.
#[derive(Clone, Copy)]
pub(crate) struct Silhouettes<'a> {
    pub mesh: &'a framework::VertexArray,
    pub view: &'a CameraView,
    pub depth: &'a Rc<framework::Texture>,
}

impl Silhouettes<'_> {
    /// The uniforms that draw `bubble` as its polygon (`bubble.vs`: `Silhouette`,
    /// `SilhouetteCorner`; `bubble.fs`: `SceneDepth`), or `None` where the polygon is
    /// not made (a view that is not a perspective one): the bubble's shell is drawn.
    fn uniforms(&self, world: &World, bubble: &Bubble) -> Option<Uniforms> {
        let to_world = world.world_matrix(bubble.node);
        let amplitude = bubble.settings.wobble_amplitude.clamp(0.0, MAX_WOBBLE);
        // The sphere the ray cast starts on (surface_hit.glsl's outer sphere).
        let reach = bubble.settings.radius * (1.0 + amplitude + 1e-3);
        let corners = silhouette::corners(self.view, to_world.w_axis.truncate(), reach)?;
        let to_local = to_world.inverse();
        let local: Vec<Vec3> = corners
            .iter()
            .map(|&c| to_local.transform_point3(c))
            .collect();
        let mut u = Uniforms::new();
        u.set("Silhouette", 1)
            .set("SilhouetteCorner", local)
            .set("SceneDepth", self.depth.clone());
        Some(u)
    }
}

impl BubbleDraw<'_> {
    /// The draws of bubble `i` when it has no mesh of its own for a face.
    fn main_draws(&self, i: usize) -> &[Rc<framework::Pipeline>] {
        match self.lamps {
            Some((unchanged, changed)) if !changed.get(i).copied().unwrap_or(true) => {
                unchanged.draws(self.sidedness)
            }
            _ => self.pipelines.draws(self.sidedness),
        }
    }
}

/// Drawing bubbles into a cube face of `size`² texels: bubbles under a texel are left
/// out (drawing every bubble into every face is N²). With `wobbled`
/// (`face_bubbles_as_mesh`) a bubble that has a mesh wobbled for this frame's faces is
/// drawn as that mesh, shaded with its vertex normals; otherwise as in the main view
/// (with the exact surface its shell, whose tessellation does not show).
#[derive(Clone, Copy)]
pub(crate) struct FaceDetail<'a> {
    pub size: u32,
    pub wobbled: Option<WobbledFaces<'a>>,
}

/// Per bubble, its mesh wobbled for this frame's faces, and the pipelines of the bubble
/// program specialised to draw such meshes (`shaders/bubbles/common/bubble_variant.glsl`: its choices
/// are constants, so no uniform says them).
#[derive(Clone, Copy)]
pub(crate) struct WobbledFaces<'a> {
    pub meshes: &'a [Option<LevelMesh>],
    pub pipelines: &'a BubblePipelines,
}

/// Whether a bubble of `radius` at `distance` from a face's eye is drawn into a face of
/// `size`² texels: not when it is narrower than a texel there (drawing every bubble into
/// every face is N²).
pub(crate) fn drawn_in_face(radius: f32, distance: f32, size: u32) -> bool {
    // A 90° face of `size` texels: a texel spans about (π/2) / size radians.
    2.0 * radius >= std::f32::consts::FRAC_PI_2 / size as f32 * distance
}

/// Draws the bubbles seen from `view`, far to near, into the open pass. Returns the
/// draw calls made.
pub(crate) fn draw_bubbles(
    r: &mut Renderer,
    world: &World,
    bubbles: &[Bubble],
    view: &CameraView,
    how: BubbleDraw,
) -> Result<u32, Error> {
    draw_bubbles_except(
        r,
        world,
        bubbles,
        Views::One(view),
        &vec![false; bubbles.len()],
        None,
        how,
    )
}

/// Draws the bubbles seen from `views` (one view, or the faces of a layered capture:
/// they share the eye, so one back-to-front order serves them all), far to near, leaving
/// out those marked in `skip`; into a cube face, as `face` says.
pub(crate) fn draw_bubbles_except(
    r: &mut Renderer,
    world: &World,
    bubbles: &[Bubble],
    views: Views,
    skip: &[bool],
    face: Option<FaceDetail>,
    how: BubbleDraw,
) -> Result<u32, Error> {
    let eye = views.position();
    let spheres: Vec<(Vec3, f32)> = bubbles
        .iter()
        .map(|b| (world.world_position(b.node), b.bound_radius()))
        .collect();
    let mut draws = 0;
    for i in back_to_front(eye, &spheres) {
        let (centre, radius) = spheres[i];
        let distance = (centre - eye).length();
        if skip[i] || face.is_some_and(|f| !drawn_in_face(radius, distance, f.size)) {
            continue;
        }
        let node = bubbles[i].node;
        let wobbled = face.and_then(|f| {
            let w = f.wobbled?;
            Some((w.meshes.get(i)?.as_ref()?, w.pipelines))
        });
        let pipelines = match wobbled {
            // Inside its sphere the face sees the bubble's inside alone.
            Some((_, specialised)) => {
                specialised.face_mesh_draw(distance <= bubbles[i].settings.radius)
            }
            None => how.main_draws(i),
        };
        let silhouette = match (wobbled, face, how.silhouettes) {
            (None, None, Some(s)) => s.uniforms(world, &bubbles[i]).map(|u| (s.mesh, u)),
            _ => None,
        };
        for pipeline in pipelines {
            r.apply_pipeline(pipeline);
            let draw = match (wobbled, &silhouette) {
                (Some(((_, mesh), _)), _) => Draw::node_as(world, node, mesh, views),
                (None, Some((mesh, u))) => {
                    r.apply_uniforms(u);
                    Draw::node_as(world, node, mesh, views)
                }
                (None, None) => Draw::node(world, node, views),
            };
            if r.draw(draw)? {
                draws += 1;
            }
        }
    }
    Ok(draws)
}
