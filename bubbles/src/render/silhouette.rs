//! What a bubble with the exact surface is drawn as in the main view: a hexagon around
//! its silhouette, not a sphere mesh.
//!
//! With the exact surface every pixel finds the wobbled surface along its own ray
//! (`shaders/bubbles/common/surface_hit.glsl`), so the primitive drawn only decides which
//! pixels run that search. The 12×6 shell it used to be drew 60-odd triangles a wall
//! and reached 14 % beyond the surface's radius; llvmpipe shades a triangle in blocks of
//! pixels, so the blocks along every one of its edges ran the shader once for each
//! triangle they touch. A hexagon circumscribing the silhouette cone of the sphere the
//! wobble stays inside has four triangles a wall and covers that sphere's disc with a
//! tenth to spare: the main view's bubble pass took 0.75× as long in the window's look
//! at 640×360 and 0.66× in the seeded scene, the image within a few levels at a few
//! rim pixels (docs/notebook.md, "twelfth pass").
//!
//! The hexagon lies in the plane through the sphere's point nearest the eye,
//! perpendicular to the line of sight to its centre: in front of the whole bubble along
//! every ray, so the depth test against the opaque scene rejects only pixels whose
//! scene is nearer than all of it, and the fragment stage tests its hit's own depth for
//! the rest (`bubble.fs`, against a copy of the depth made before the bubbles are
//! drawn). It depends on the eye alone, not on where the view looks.
//! Where that plane would reach the near plane (the eye inside or next to the bubble)
//! the bubble is drawn as a rectangle just beyond the near plane over the whole view.
//!
//! The mesh has both windings of each triangle, so that each of the two passes of a
//! bubble (back faces, the far wall; front faces, the near wall) draws it once.

use framework::resources::Mesh;
use framework::{CameraView, Gl, VertexArray};
use glam::{Mat4, Vec3, Vec4};

/// The polygon's corners (`SilhouetteCorner` in `bubble.vs`).
pub const CORNERS: usize = 6;

/// How much further out than the surface's bounding sphere the hexagon's inscribed
/// circle lies: a margin for rounding, so that no pixel whose ray meets the sphere falls
/// outside.
const MARGIN: f32 = 1.002;

/// The mesh: [`CORNERS`] vertices, which `bubble.vs` places by their index, and a fan
/// of triangles over them in both windings.
pub fn mesh(gl: &Gl) -> framework::Result<VertexArray> {
    let mut m = Mesh::default();
    for k in 0..CORNERS {
        // Placed by the vertex stage; the attributes only make the vertices exist.
        m.positions.push(Vec3::new(k as f32, 0.0, 0.0));
        m.normals.push(Vec3::Z);
        m.texcoords.push(glam::Vec2::ZERO);
    }
    let n = CORNERS as u32;
    for k in 1..n - 1 {
        m.indices.extend_from_slice(&[0, k, k + 1]);
    }
    for k in 1..n - 1 {
        m.indices.extend_from_slice(&[0, k + 1, k]);
    }
    VertexArray::from_mesh(gl, &m)
}

/// The corners, in world space (relative to the eye, as everything), of the polygon a
/// sphere of `radius` at `centre` is drawn as from `view` (which must be a perspective
/// view): the hexagon when the eye is well outside it, else the rectangle over the
/// whole view. `None` for a view that is not a perspective one or for values that are
/// not finite (then the bubble's shell is drawn instead).
pub fn corners(view: &CameraView, centre: Vec3, radius: f32) -> Option<[Vec3; CORNERS]> {
    let near = perspective_near(&view.projection)?;
    let eye = view.position;
    let hexagon = hexagon(eye, centre, radius * MARGIN);
    let in_front = |c: &[Vec3; CORNERS]| {
        let vp = view.view_projection();
        c.iter()
            .all(|&p| (vp * p.extend(1.0)).w > 1.5 * near && p.is_finite())
    };
    match hexagon {
        Some(c) if in_front(&c) => Some(c),
        _ => whole_view(view),
    }
}

/// The hexagon circumscribing the cone from `eye` tangent to the sphere of `radius` at
/// `centre`, in the plane perpendicular to the cone's axis through the sphere's point
/// nearest the eye; `None` when the eye is inside the sphere.
fn hexagon(eye: Vec3, centre: Vec3, radius: f32) -> Option<[Vec3; CORNERS]> {
    let to_centre = centre - eye;
    let d = to_centre.length();
    // Also refuses a NaN distance or radius.
    if d.partial_cmp(&radius) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let axis = to_centre / d;
    let (u, w) = axis.any_orthonormal_pair();
    let t = d - radius;
    // The cone's radius at distance t along its axis, and a circumscribed hexagon's
    // corner distance from its middle.
    let cone = t * radius / (d * d - radius * radius).sqrt();
    let corner = cone / (std::f32::consts::PI / CORNERS as f32).cos();
    let middle = eye + axis * t;
    Some(std::array::from_fn(|k| {
        let a = std::f32::consts::TAU * k as f32 / CORNERS as f32;
        middle + corner * (a.cos() * u + a.sin() * w)
    }))
}

/// A rectangle a little beyond the near plane, a little larger than the view, as six
/// corners (the last three the same point: the fan's last two triangles are empty).
fn whole_view(view: &CameraView) -> Option<[Vec3; CORNERS]> {
    let inverse = view.view_projection().inverse();
    // Reversed-Z: NDC depth 1 is the near plane (framework/src/depth.rs), in either
    // clip convention; 0.99 is just beyond it.
    let at = |x: f32, y: f32| {
        let p = inverse * Vec4::new(x, y, 0.99, 1.0);
        p.truncate() / p.w
    };
    let s = 1.05;
    let (a, b, c, d) = (at(-s, -s), at(s, -s), at(s, s), at(-s, s));
    let r = [a, b, c, d, d, d];
    r.iter().all(|p| p.is_finite()).then_some(r)
}

/// The near distance of a perspective projection (clip w is the view depth), from where
/// NDC depth 1 (reversed-Z's near plane) lies; `None` for any other projection.
fn perspective_near(projection: &Mat4) -> Option<f32> {
    let perspective = projection.x_axis.w == 0.0
        && projection.y_axis.w == 0.0
        && projection.z_axis.w == -1.0
        && projection.w_axis.w == 0.0;
    if !perspective {
        return None;
    }
    let p = projection.inverse() * Vec4::new(0.0, 0.0, 1.0, 1.0);
    let near = -p.z / p.w;
    (near.is_finite() && near > 0.0).then_some(near)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn view(eye: Vec3, target: Vec3) -> CameraView {
        CameraView::look_at(
            eye,
            target,
            Vec3::Y,
            55f32.to_radians(),
            16.0 / 9.0,
            0.05,
            100.0,
        )
    }

    /// NDC x, y of a world point.
    fn ndc(view: &CameraView, p: Vec3) -> glam::Vec2 {
        let c = view.view_projection() * p.extend(1.0);
        glam::Vec2::new(c.x, c.y) / c.w
    }

    /// Whether `p` lies inside the convex polygon `poly` (either winding).
    fn inside(poly: &[glam::Vec2], p: glam::Vec2) -> bool {
        let sides: Vec<f32> = (0..poly.len())
            .map(|i| {
                let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                (b - a).perp_dot(p - a)
            })
            .filter(|s| s.abs() > 1e-9)
            .collect();
        sides.iter().all(|&s| s > 0.0) || sides.iter().all(|&s| s < 0.0)
    }

    #[test]
    fn the_hexagon_covers_the_sphere_wherever_it_is_in_view() {
        let eye = Vec3::new(0.0, 1.9, 6.8);
        let v = view(eye, Vec3::new(0.0, 1.7, 0.0));
        for (centre, radius) in [
            (Vec3::new(0.0, 1.8, 0.0), 1.1),
            (Vec3::new(-3.0, 3.0, 2.0), 0.4),
            (Vec3::new(1.1, 1.0, 2.6), 0.33),
            (Vec3::new(0.3, 1.9, 5.0), 0.5),
        ] {
            let c = corners(&v, centre, radius).unwrap();
            let poly: Vec<_> = c.iter().map(|&p| ndc(&v, p)).collect();
            // Points of the sphere in every direction: each projects inside. On screen
            // (NDC with x scaled by the aspect, so that a circle stays one) the hexagon
            // hugs the sphere: its corners are within 1.35 of the sphere's farthest
            // point from the middle (a circumscribed hexagon's are at 1.155).
            let square = |p: Vec3| {
                let n = ndc(&v, p);
                glam::Vec2::new(n.x * 16.0 / 9.0, n.y)
            };
            let middle = square(centre);
            let mut extent = 0.0f32;
            for i in 0..40 {
                for j in 0..80 {
                    let (theta, phi) = (
                        std::f32::consts::PI * i as f32 / 39.0,
                        std::f32::consts::TAU * j as f32 / 80.0,
                    );
                    let dir = Vec3::new(
                        theta.sin() * phi.cos(),
                        theta.cos(),
                        theta.sin() * phi.sin(),
                    );
                    let p = centre + radius * dir;
                    assert!(inside(&poly, ndc(&v, p)), "{centre} {radius}: {p} outside");
                    extent = extent.max((square(p) - middle).length());
                }
            }
            let reach = c
                .iter()
                .map(|&p| (square(p) - middle).length())
                .fold(0.0f32, f32::max);
            assert!(reach < 1.35 * extent, "{centre}: {reach} against {extent}");
            // In front of the whole sphere along every ray: the sphere lies beyond the
            // hexagon's plane, perpendicular to the line of sight to its centre.
            let axis = (centre - eye).normalize();
            let plane = (c[0] - eye).dot(axis);
            assert!(c
                .iter()
                .all(|&p| ((p - eye).dot(axis) - plane).abs() < 1e-4));
            assert!(
                plane < (centre - eye).length() - radius,
                "{centre}: {plane}"
            );
        }
    }

    #[test]
    fn an_eye_inside_or_at_the_bubble_gets_the_whole_view() {
        let eye = Vec3::new(0.0, 1.9, 6.8);
        let v = view(eye, Vec3::new(0.0, 1.7, 0.0));
        for centre in [eye, eye + Vec3::new(0.0, 0.0, -0.52)] {
            let c = corners(&v, centre, 0.5).unwrap();
            let poly: Vec<_> = c[..4].iter().map(|&p| ndc(&v, p)).collect();
            for p in [
                glam::Vec2::new(-1.0, -1.0),
                glam::Vec2::new(1.0, 1.0),
                glam::Vec2::new(-1.0, 1.0),
                glam::Vec2::ZERO,
            ] {
                assert!(inside(&poly, p), "{centre}: {p} not covered");
            }
        }
    }

    #[test]
    fn degenerate_inputs_give_finite_corners_or_none() {
        let v = view(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
        for (centre, radius) in [
            (Vec3::new(0.0, 0.0, -5.0), 0.0),
            (Vec3::ZERO, 0.0),
            (Vec3::new(0.0, 0.0, -5.0), f32::NAN),
            (Vec3::new(f32::INFINITY, 0.0, -5.0), 1.0),
            (Vec3::new(0.0, 0.0, 1e30), 1.0),
        ] {
            if let Some(c) = corners(&v, centre, radius) {
                assert!(c.iter().all(|p| p.is_finite()), "{centre} {radius}: {c:?}");
            }
        }
        let ortho = CameraView {
            projection: Mat4::orthographic_rh(-1.0, 1.0, -1.0, 1.0, 0.1, 10.0),
            ..v
        };
        assert!(corners(&ortho, Vec3::new(0.0, 0.0, -5.0), 1.0).is_none());
    }
}
