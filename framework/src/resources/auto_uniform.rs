//! RenderChimp's automatic uniforms: a program that declares one of these names gets it
//! set on every draw, computed from the node and the camera.
//!
//! Bases: `World`, `View`, `Projection`, `ViewProjection`, `WorldView`,
//! `WorldViewProjection`; each also with the suffix `Inverse`, `Transpose` or
//! `InverseTranspose` (e.g. `WorldInverseTranspose`, the normal matrix); all `mat4`.
//! Plus `ViewPosition` (`vec3`, the camera's world position).

use glam::{Mat4, Vec3};

/// What an automatic uniform is computed from: the node's world matrix and the view's
/// matrices and eye (the renderer fills it from a camera view).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AutoInputs {
    /// The node's world matrix.
    pub world: Mat4,
    /// World → view.
    pub view: Mat4,
    /// View → clip.
    pub projection: Mat4,
    /// The eye's world position.
    pub eye: Vec3,
}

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

    /// The value for a node and view.
    pub fn value(self, at: &AutoInputs) -> AutoValue {
        if self.0 == 24 {
            return AutoValue::Vec3(at.eye);
        }
        let base = match self.0 / 4 {
            0 => at.world,
            1 => at.view,
            2 => at.projection,
            3 => at.projection * at.view,
            4 => at.view * at.world,
            _ => at.projection * at.view * at.world,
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
        let eye = Vec3::new(0.0, 0.0, 10.0);
        let view = Mat4::look_at_rh(eye, Vec3::ZERO, Vec3::Y);
        let projection = Mat4::perspective_rh(1.0, 1.0, 100.0, 0.1);
        let at = AutoInputs {
            world,
            view,
            projection,
            eye,
        };
        let find = |n: &str| *AutoUniform::ALL.iter().find(|a| a.name() == n).unwrap();
        let AutoValue::Mat4(wvp) = find("WorldViewProjection").value(&at) else {
            panic!()
        };
        assert!(wvp.abs_diff_eq(projection * view * world, 1e-6));
        let AutoValue::Mat4(inv) = find("WorldViewInverse").value(&at) else {
            panic!()
        };
        assert!((inv * view * world).abs_diff_eq(Mat4::IDENTITY, 1e-5));
        assert_eq!(
            find("ViewPosition").value(&at),
            AutoValue::Vec3(Vec3::new(0.0, 0.0, 10.0))
        );
    }
}
