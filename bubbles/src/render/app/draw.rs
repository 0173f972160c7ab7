//! Drawing bubbles far to near, two passes each, and making a probe's capture.

use super::*;

/// A cube map of `size`² faces whose targets share the deferred G-buffer depth of that
/// size, cleared to black.
pub(super) fn new_capture(
    deferred: &mut DeferredRenderer,
    renderer: &mut Renderer,
    size: u32,
) -> Result<CubeCapture, Error> {
    let gl = renderer.gl().clone();
    let depth = deferred
        .frame(size, size)?
        .gbuffer()
        .depth()
        .expect("G-buffer has depth")
        .clone();
    let capture = CubeCapture::mipmapped_with_depth(&gl, size, TextureFormat::Rgba16F, depth)?;
    capture.clear(renderer, Vec4::ZERO);
    Ok(capture)
}

/// How the bubbles are drawn: their pipelines and which of them each bubble gets.
#[derive(Clone, Copy)]
pub(super) struct BubbleDraw<'a> {
    pub pipelines: &'a BubblePipelines,
    pub sidedness: Sidedness,
}

/// Draws the bubbles seen from `view`, far to near, into the open pass. Returns the
/// draw calls made.
pub(super) fn draw_bubbles(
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
        0.0,
        how,
    )
}

/// Draws the bubbles seen from `views` (one view, or the faces of a layered capture:
/// they share the eye, so one back-to-front order serves them all), far to near, leaving
/// out those marked in `skip` and bubbles that subtend less than `min_angle` radians
/// (smaller than a texel of a cube face: they would not show, and drawing every bubble
/// into every face is N²).
pub(super) fn draw_bubbles_except(
    r: &mut Renderer,
    world: &World,
    bubbles: &[Bubble],
    views: Views,
    skip: &[bool],
    min_angle: f32,
    how: BubbleDraw,
) -> Result<u32, Error> {
    let eye = views.position();
    let spheres: Vec<(Vec3, f32)> = bubbles
        .iter()
        .map(|b| (world.world_position(b.node), b.bound_radius()))
        .collect();
    let mut draws = 0;
    let pipelines = how.pipelines.draws(how.sidedness);
    for i in back_to_front(eye, &spheres) {
        let (centre, radius) = spheres[i];
        if skip[i] || 2.0 * radius < min_angle * (centre - eye).length() {
            continue;
        }
        for pipeline in pipelines {
            r.apply_pipeline(pipeline);
            if r.draw(Draw::node(world, bubbles[i].node, views))? {
                draws += 1;
            }
        }
    }
    Ok(draws)
}
