//! Tangents for normal-mapped meshes that store none: MikkTSpace (Mikkelsen 2008),
//! the frame glTF 2.0 names for the case and the one baking tools write normal maps in,
//! through `bevy_mikktspace`. Generated on the texture coordinates with v up (the
//! file's v flipped), the orientation the G-buffer samples the maps in, so the stored
//! bitangent `cross(n, t) · w` points up the image as a tangent-space map's green does.

use crate::resources::Mesh;
use glam::{Vec3, Vec4};

/// MikkTSpace's tangents for `mesh` (a triangle list with normals and texture
/// coordinates), one per vertex. A vertex the algorithm gives none (a degenerate
/// triangle with no neighbour) gets a tangent perpendicular to its normal.
pub fn mikktspace_tangents(mesh: &Mesh) -> Vec<Vec4> {
    let mut faces = Faces {
        mesh,
        tangents: vec![None; mesh.positions.len()],
    };
    // Its error type has no values: generation cannot fail.
    let _ = bevy_mikktspace::generate_tangents(&mut faces);
    faces
        .tangents
        .iter()
        .zip(&mesh.normals)
        .map(|(t, &n)| t.unwrap_or_else(|| n.any_orthonormal_vector().extend(1.0)))
        .collect()
}

struct Faces<'a> {
    mesh: &'a Mesh,
    /// Per vertex; a vertex shared by faces gets the value of the last face that sets it
    /// (MikkTSpace gives shared vertices of one smoothing group the same one).
    tangents: Vec<Option<Vec4>>,
}

impl Faces<'_> {
    fn vertex(&self, face: usize, vert: usize) -> usize {
        self.mesh.indices[face * 3 + vert] as usize
    }
}

impl bevy_mikktspace::Geometry for Faces<'_> {
    fn num_faces(&self) -> usize {
        self.mesh.indices.len() / 3
    }

    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }

    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.mesh.positions[self.vertex(face, vert)].to_array()
    }

    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.mesh.normals[self.vertex(face, vert)].to_array()
    }

    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        let uv = self.mesh.texcoords[self.vertex(face, vert)];
        [uv.x, 1.0 - uv.y]
    }

    fn set_tangent(
        &mut self,
        tangent_space: Option<bevy_mikktspace::TangentSpace>,
        face: usize,
        vert: usize,
    ) {
        let v = self.vertex(face, vert);
        if let Some(t) = tangent_space {
            let [x, y, z, w] = t.tangent_encoded();
            let t = Vec3::new(x, y, z);
            if t.is_finite() && t.length_squared() > 0.0 {
                self.tangents[v] = Some(t.normalize().extend(w));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;

    #[test]
    fn a_quad_facing_z_gets_u_as_tangent_and_v_up_as_bitangent() {
        // A quad in the XY plane, u along +X, the file's v growing down (-Y): the
        // tangent is +X and cross(n, t) * w is +Y, up the image.
        let mesh = Mesh {
            positions: vec![
                Vec3::new(0.0, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            normals: vec![Vec3::Z; 4],
            texcoords: vec![
                Vec2::new(0.0, 1.0),
                Vec2::new(1.0, 1.0),
                Vec2::new(1.0, 0.0),
                Vec2::new(0.0, 0.0),
            ],
            tangents: Vec::new(),
            indices: vec![0, 1, 2, 0, 2, 3],
        };
        for t in mikktspace_tangents(&mesh) {
            assert!((t.truncate() - Vec3::X).length() < 1e-5, "{t}");
            let b = Vec3::Z.cross(t.truncate()) * t.w;
            assert!((b - Vec3::Y).length() < 1e-5, "{b}");
        }
    }
}
