//! Procedural meshes: sphere, box, plane, cylinder, cone. All are triangle lists with
//! outward unit normals and counter-clockwise front faces, centred on the origin
//! (cylinder and cone stand on y = 0 … height).

use crate::resources::Mesh;
use glam::{Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// A UV sphere of `radius` with `segments` around (≥ 3) and `rings` from pole to pole
/// (≥ 2). Texcoord u runs around, v from the south pole (0) to the north pole (1).
pub fn sphere(radius: f32, segments: u32, rings: u32) -> Mesh {
    let segments = segments.max(3);
    let rings = rings.max(2);
    let mut m = Mesh::default();
    for r in 0..=rings {
        let v = r as f32 / rings as f32;
        // θ from the south pole (π) up to the north pole (0); exact at the poles so the
        // pole vertices coincide.
        let (sin_t, cos_t) = match r {
            0 => (0.0, -1.0),
            _ if r == rings => (0.0, 1.0),
            _ => (PI * (1.0 - v)).sin_cos(),
        };
        for s in 0..=segments {
            let u = s as f32 / segments as f32;
            let (sin_p, cos_p) = around(s, segments);
            let n = Vec3::new(sin_t * cos_p, cos_t, -sin_t * sin_p);
            m.positions.push(n * radius);
            m.normals.push(n);
            m.texcoords.push(Vec2::new(u, v));
        }
    }
    let row = segments + 1;
    for r in 0..rings {
        for s in 0..segments {
            let a = r * row + s;
            let b = a + row;
            m.indices.extend_from_slice(&[a, a + 1, b + 1, a, b + 1, b]);
        }
    }
    m
}

/// The sine and cosine of step `s` of `segments` around a circle, with the last step
/// the first one again bit for bit: sin(TAU) in f32 is 1.7e-7, not 0, and a seam whose
/// two copies of an edge differ even that little leaves pixels that neither of its
/// triangles covers (a pinhole through the mesh, seen where the seam faces the camera).
fn around(s: u32, segments: u32) -> (f32, f32) {
    if s.is_multiple_of(segments) {
        (0.0, 1.0)
    } else {
        (TAU * s as f32 / segments as f32).sin_cos()
    }
}

/// The number of triangles of [`sphere`] with these parameters.
pub fn sphere_triangles(segments: u32, rings: u32) -> u32 {
    2 * segments.max(3) * rings.max(2)
}

/// An axis-aligned box with the given full extents; each face has its own vertices.
pub fn cuboid(size: Vec3) -> Mesh {
    let h = size / 2.0;
    let mut m = Mesh::default();
    let faces = [
        (Vec3::X, Vec3::NEG_Z, Vec3::Y),
        (Vec3::NEG_X, Vec3::Z, Vec3::Y),
        (Vec3::Y, Vec3::X, Vec3::NEG_Z),
        (Vec3::NEG_Y, Vec3::X, Vec3::Z),
        (Vec3::Z, Vec3::X, Vec3::Y),
        (Vec3::NEG_Z, Vec3::NEG_X, Vec3::Y),
    ];
    for (n, u, v) in faces {
        let base = m.positions.len() as u32;
        for (du, dv) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            m.positions.push((n + u * du + v * dv) * h);
            m.normals.push(n);
            m.texcoords
                .push(Vec2::new((du + 1.0) / 2.0, (dv + 1.0) / 2.0));
        }
        m.indices
            .extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    m
}

/// A plane in y = 0 facing +Y, `width` along X by `depth` along Z, texcoords spanning
/// `0..tiles`.
pub fn plane(width: f32, depth: f32, tiles: f32) -> Mesh {
    let mut m = Mesh::default();
    for (x, z) in [(-1.0, 1.0), (1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
        m.positions
            .push(Vec3::new(x * width / 2.0, 0.0, z * depth / 2.0));
        m.normals.push(Vec3::Y);
        m.texcoords
            .push(Vec2::new((x + 1.0) / 2.0 * tiles, (1.0 - z) / 2.0 * tiles));
    }
    m.indices.extend_from_slice(&[0, 1, 2, 0, 2, 3]);
    m
}

/// A closed cylinder of `radius` from y = 0 to y = `height`.
pub fn cylinder(radius: f32, height: f32, segments: u32) -> Mesh {
    frustum_of_cone(radius, radius, height, segments)
}

/// A closed cone with its base of `radius` at y = 0 and its apex at y = `height`.
pub fn cone(radius: f32, height: f32, segments: u32) -> Mesh {
    frustum_of_cone(radius, 0.0, height, segments)
}

fn frustum_of_cone(bottom: f32, top: f32, height: f32, segments: u32) -> Mesh {
    let segments = segments.max(3);
    let mut m = Mesh::default();
    // The side normal tilts by the slope (bottom − top) / height.
    let slope = (bottom - top) / height.max(1e-6);
    for s in 0..=segments {
        let u = s as f32 / segments as f32;
        let (sin, cos) = around(s, segments);
        let dir = Vec3::new(cos, 0.0, -sin);
        let n = (dir + Vec3::Y * slope).normalize();
        for (r, y, v) in [(bottom, 0.0, 0.0), (top, height, 1.0)] {
            m.positions.push(dir * r + Vec3::Y * y);
            m.normals.push(n);
            m.texcoords.push(Vec2::new(u, v));
        }
    }
    for s in 0..segments {
        let a = 2 * s;
        m.indices
            .extend_from_slice(&[a, a + 2, a + 3, a, a + 3, a + 1]);
    }
    for (r, y, n) in [(bottom, 0.0, Vec3::NEG_Y), (top, height, Vec3::Y)] {
        if r <= 0.0 {
            continue;
        }
        let centre = m.positions.len() as u32;
        m.positions.push(Vec3::Y * y);
        m.normals.push(n);
        m.texcoords.push(Vec2::splat(0.5));
        for s in 0..=segments {
            let (sin, cos) = around(s, segments);
            m.positions.push(Vec3::new(cos * r, y, -sin * r));
            m.normals.push(n);
            m.texcoords
                .push(Vec2::new(cos * 0.5 + 0.5, sin * 0.5 + 0.5));
        }
        for s in 0..segments {
            let (a, b) = (centre + 1 + s, centre + 2 + s);
            if n.y > 0.0 {
                m.indices.extend_from_slice(&[centre, a, b]);
            } else {
                m.indices.extend_from_slice(&[centre, b, a]);
            }
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every triangle is counter-clockwise seen from outside: its geometric normal
    /// agrees with the vertex normals.
    fn assert_outward(m: &Mesh) {
        m.validate().unwrap();
        for t in m.indices.chunks(3) {
            let [a, b, c] = [t[0], t[1], t[2]].map(|i| m.positions[i as usize]);
            let g = (b - a).cross(c - a);
            if g.length() < 1e-9 {
                continue; // degenerate at a pole
            }
            let n = m.normals[t[0] as usize] + m.normals[t[1] as usize] + m.normals[t[2] as usize];
            assert!(g.dot(n) > 0.0, "inward triangle {t:?}");
        }
        for n in &m.normals {
            assert!((n.length() - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn sphere_is_round_outward_and_counted() {
        let m = sphere(2.0, 16, 8);
        assert_outward(&m);
        for p in &m.positions {
            assert!((p.length() - 2.0).abs() < 1e-5);
        }
        assert_eq!(m.indices.len() as u32 / 3, sphere_triangles(16, 8));
        assert_eq!(
            sphere(1.0, 1, 1).indices.len() as u32 / 3,
            sphere_triangles(3, 2)
        );
    }

    /// Vertices that are meant to coincide (a seam's two columns, a pole's fan) do so
    /// bit for bit: two that lie within 1e-4 of each other but differ leave pinholes
    /// between their triangles when rasterised.
    #[test]
    fn seams_close_exactly() {
        let meshes = [
            sphere(1.0, 6, 3),
            sphere(2.0, 16, 8),
            sphere(1.0, 96, 48),
            cylinder(0.5, 4.5, 20),
            cone(0.7, 1.6, 20),
        ];
        for m in &meshes {
            for (i, a) in m.positions.iter().enumerate() {
                for b in &m.positions[i + 1..] {
                    let near = a.distance(*b) < 1e-4;
                    assert!(!near || a == b, "{a} and {b} nearly coincide");
                }
            }
        }
    }

    #[test]
    fn box_plane_cylinder_cone_are_outward() {
        let b = cuboid(Vec3::new(1.0, 2.0, 3.0));
        assert_outward(&b);
        let max = b.positions.iter().fold(Vec3::ZERO, |m, p| m.max(*p));
        assert_eq!(max, Vec3::new(0.5, 1.0, 1.5));
        assert_outward(&plane(2.0, 2.0, 1.0));
        assert_outward(&cylinder(1.0, 2.0, 12));
        assert_outward(&cone(1.0, 2.0, 12));
    }
}
