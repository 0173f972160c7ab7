//! Which lights a view needs: a light whose sphere of influence misses every view's
//! frustum is culled, and each one kept gets the pixel rectangle that bounds it on
//! screen, so the composite shades it only on the tiles it can reach.

use super::{CameraView, Views};
use crate::scene::{Light, World};
use glam::{Vec2, Vec3};

/// A light that touches at least one view: the light, its position, and each view it
/// touches with the pixel rectangle that bounds it there.
pub struct VisibleLight {
    pub(super) light: Light,
    pub(super) position: Vec3,
    pub(super) rects: Vec<(usize, (i32, i32, i32, i32))>,
}

/// The lights whose sphere touches at least one of the views (of pixel size `size`),
/// each with the views it touches and its pixel rectangle in each: what
/// [`super::DeferredRenderer::composite_pass`] shades, and how many (light, view) pairs
/// were culled.
pub fn visible_lights(world: &World, views: Views, size: (u32, u32)) -> (Vec<VisibleLight>, u32) {
    let mut culled = 0;
    // Built once per call, not once per light.
    let frustums: Vec<_> = (0..views.len()).map(|i| views.view(i).frustum()).collect();
    let mut visible = Vec::new();
    for (_, light, position) in world.lights() {
        let mut rects = Vec::new();
        for (i, frustum) in frustums.iter().enumerate() {
            let view = views.view(i);
            let rect = frustum
                .intersects_sphere(position, light.radius)
                .then(|| scissor_rect(view, position, light.radius, size))
                .flatten();
            match rect {
                Some(rect) => rects.push((i, rect)),
                None => culled += 1,
            }
        }
        if !rects.is_empty() {
            visible.push(VisibleLight {
                light: *light,
                position,
                rects,
            });
        }
    }
    (visible, culled)
}

/// The pixel rectangle `(x, y, w, h)` that bounds a sphere on screen, or `None` when the
/// sphere is entirely behind the eye. A sphere that reaches the near side of the eye
/// gets the whole screen (its projection is unbounded).
pub fn scissor_rect(
    view: &CameraView,
    center: Vec3,
    radius: f32,
    size: (u32, u32),
) -> Option<(i32, i32, i32, i32)> {
    let c = view.view.transform_point3(center);
    if c.z - radius > 0.0 {
        return None;
    }
    let full = Some((0, 0, size.0 as i32, size.1 as i32));
    if c.z + radius > -1e-3 {
        return full;
    }
    let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
    for i in 0..8 {
        let corner = c + Vec3::new(
            if i & 1 == 0 { -radius } else { radius },
            if i & 2 == 0 { -radius } else { radius },
            if i & 4 == 0 { -radius } else { radius },
        );
        let clip = view.projection * corner.extend(1.0);
        let ndc = clip.truncate().truncate() / clip.w;
        lo = lo.min(ndc);
        hi = hi.max(ndc);
    }
    let lo = ((lo.clamp(Vec2::NEG_ONE, Vec2::ONE) + 1.0) * 0.5)
        * Vec2::new(size.0 as f32, size.1 as f32);
    let hi = ((hi.clamp(Vec2::NEG_ONE, Vec2::ONE) + 1.0) * 0.5)
        * Vec2::new(size.0 as f32, size.1 as f32);
    let (x0, y0) = (lo.x.floor() as i32, lo.y.floor() as i32);
    let (x1, y1) = (hi.x.ceil() as i32, hi.y.ceil() as i32);
    if x1 <= x0 || y1 <= y0 {
        return None;
    }
    Some((x0, y0, x1 - x0, y1 - y0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scissor_bounds_the_projected_sphere() {
        let view = CameraView::look_at(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y, 1.2, 1.0, 0.1, 100.0);
        let size = (200, 200);
        let (x, y, w, h) = scissor_rect(&view, Vec3::new(0.0, 0.0, -10.0), 1.0, size).unwrap();
        // A centred sphere gives a centred rectangle that excludes most of the screen.
        assert!((x + w / 2 - 100).abs() <= 1 && (y + h / 2 - 100).abs() <= 1);
        assert!(w < 60 && w > 10, "{w}");
        assert_eq!(
            scissor_rect(&view, Vec3::new(0.0, 0.0, 5.0), 1.0, size),
            None,
            "behind"
        );
        assert_eq!(
            scissor_rect(&view, Vec3::new(0.0, 0.0, -0.5), 1.0, size),
            Some((0, 0, 200, 200)),
            "around the eye"
        );
    }
}
