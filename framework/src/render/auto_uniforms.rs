//! RenderChimp's automatic uniforms: a program that declares one of these names gets it
//! set on every draw, computed from the node and the camera.
//!
//! Bases: `World`, `View`, `Projection`, `ViewProjection`, `WorldView`,
//! `WorldViewProjection`; each also with the suffix `Inverse`, `Transpose` or
//! `InverseTranspose` (e.g. `WorldInverseTranspose`, the normal matrix); all `mat4`.
//! Plus `ViewPosition` (`vec3`, the camera's world position).

use super::CameraView;
use glam::{Mat4, Vec3};

const BASES: [&str; 6] = [
    "World",
    "View",
    "Projection",
    "ViewProjection",
    "WorldView",
    "WorldViewProjection",
];
const SUFFIXES: [&str; 4] = ["", "Inverse", "Transpose", "InverseTranspose"];

/// One automatic uniform.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AutoUniform(u8);

/// The value of an automatic uniform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AutoValue {
    /// A matrix.
    Mat4(Mat4),
    /// `ViewPosition`.
    Vec3(Vec3),
}

static NAMES: std::sync::LazyLock<Vec<String>> = std::sync::LazyLock::new(|| {
    let mut names: Vec<String> = BASES
        .iter()
        .flat_map(|b| SUFFIXES.iter().map(move |s| format!("{b}{s}")))
        .collect();
    names.push("ViewPosition".into());
    names
});

impl AutoUniform {
    /// All 25, in a fixed order.
    pub const ALL: [AutoUniform; 25] = {
        let mut all = [AutoUniform(0); 25];
        let mut i = 0;
        while i < 25 {
            all[i] = AutoUniform(i as u8);
            i += 1;
        }
        all
    };

    /// The GLSL name.
    pub fn name(self) -> &'static str {
        &NAMES[self.0 as usize]
    }

    /// The value for a node with world matrix `world`, seen by `view`.
    pub fn value(self, world: Mat4, view: &CameraView) -> AutoValue {
        if self.0 == 24 {
            return AutoValue::Vec3(view.position);
        }
        let base = match self.0 / 4 {
            0 => world,
            1 => view.view,
            2 => view.projection,
            3 => view.projection * view.view,
            4 => view.view * world,
            _ => view.projection * view.view * world,
        };
        AutoValue::Mat4(match self.0 % 4 {
            0 => base,
            1 => base.inverse(),
            2 => base.transpose(),
            _ => base.inverse().transpose(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_cover_bases_and_suffixes() {
        let names: Vec<_> = AutoUniform::ALL.iter().map(|a| a.name()).collect();
        assert_eq!(names[0], "World");
        assert!(names.contains(&"WorldInverseTranspose"));
        assert!(names.contains(&"ViewProjectionInverse"));
        assert_eq!(names[24], "ViewPosition");
        assert_eq!(
            names.iter().collect::<std::collections::HashSet<_>>().len(),
            25
        );
    }

    #[test]
    fn values_compose_in_the_right_order() {
        let world = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
        let view = CameraView::look_at(
            Vec3::new(0.0, 0.0, 10.0),
            Vec3::ZERO,
            Vec3::Y,
            1.0,
            1.0,
            0.1,
            100.0,
        );
        let find = |n: &str| *AutoUniform::ALL.iter().find(|a| a.name() == n).unwrap();
        let AutoValue::Mat4(wvp) = find("WorldViewProjection").value(world, &view) else {
            panic!()
        };
        assert!(wvp.abs_diff_eq(view.projection * view.view * world, 1e-6));
        let AutoValue::Mat4(inv) = find("WorldViewInverse").value(world, &view) else {
            panic!()
        };
        assert!((inv * view.view * world).abs_diff_eq(Mat4::IDENTITY, 1e-5));
        assert_eq!(
            find("ViewPosition").value(world, &view),
            AutoValue::Vec3(Vec3::new(0.0, 0.0, 10.0))
        );
    }
}
