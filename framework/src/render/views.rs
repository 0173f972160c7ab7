//! What a draw is seen from: one view, or several views drawn at once into the layers
//! of a layered target (a single-pass cube capture).
//!
//! A layered draw is one instanced draw: instance `i` is seen by view `i` and written to
//! layer `Layers[i]` by `gl_Layer` from the vertex shader. Each node is drawn only for
//! the views whose frustum it touches, so culling stays per view.

use super::CameraView;
use crate::resources::{CubeFace, MAX_VIEWS};
use crate::scene::Frustum;
use glam::Vec3;

/// Up to [`MAX_VIEWS`] views, each with the layer it renders into.
#[derive(Clone, Debug)]
pub struct LayeredViews {
    views: Vec<CameraView>,
    layers: Vec<i32>,
    frustums: Vec<Frustum>,
}

impl LayeredViews {
    /// Views with their target layers.
    ///
    /// # Panics
    /// With more than [`MAX_VIEWS`] views (the shaders' arrays hold that many).
    pub fn new(entries: impl IntoIterator<Item = (u32, CameraView)>) -> Self {
        let (layers, views): (Vec<i32>, Vec<CameraView>) = entries
            .into_iter()
            .map(|(layer, view)| (layer as i32, view))
            .unzip();
        assert!(
            views.len() <= MAX_VIEWS,
            "{} views; a layered draw takes at most {MAX_VIEWS}",
            views.len()
        );
        let frustums = views.iter().map(CameraView::frustum).collect();
        LayeredViews {
            views,
            layers,
            frustums,
        }
    }

    /// The 90° views of `faces` of a cube map centred at `eye`, each into the layer of
    /// its face (the layer order of a layered cube-map attachment).
    pub fn cube(eye: Vec3, faces: &[CubeFace], near: f32, far: f32) -> Self {
        Self::new(
            faces
                .iter()
                .map(|&f| (f.index() as u32, CameraView::cube_face(eye, f, near, far))),
        )
    }

    /// The views, in instance order.
    pub fn views(&self) -> &[CameraView] {
        &self.views
    }
    /// The layer of each view.
    pub fn layers(&self) -> &[i32] {
        &self.layers
    }
    /// How many views.
    pub fn len(&self) -> usize {
        self.views.len()
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.views.is_empty()
    }

    /// The views for which `keep(i)` holds, with their layers.
    pub fn filter(&self, mut keep: impl FnMut(usize) -> bool) -> LayeredViews {
        let kept: Vec<usize> = (0..self.len()).filter(|&i| keep(i)).collect();
        LayeredViews {
            views: kept.iter().map(|&i| self.views[i]).collect(),
            layers: kept.iter().map(|&i| self.layers[i]).collect(),
            frustums: kept.iter().map(|&i| self.frustums[i]).collect(),
        }
    }

    /// The views whose frustum touches the sphere.
    pub fn seeing_sphere(&self, center: Vec3, radius: f32) -> LayeredViews {
        self.filter(|i| self.frustums[i].intersects_sphere(center, radius))
    }

    /// How many views' frustums touch the sphere (`seeing_sphere` without making them).
    pub fn count_seeing_sphere(&self, center: Vec3, radius: f32) -> usize {
        self.frustums
            .iter()
            .filter(|f| f.intersects_sphere(center, radius))
            .count()
    }
}

/// One view or a layered set: what the renderer's draws and the deferred pipeline take.
#[derive(Clone, Copy, Debug)]
pub enum Views<'a> {
    /// One view, into the bound (non-layered) target.
    One(&'a CameraView),
    /// Several views, one instance each, into the layers of the bound layered target.
    Layered(&'a LayeredViews),
}

impl Views<'_> {
    /// How many views.
    pub fn len(&self) -> usize {
        match self {
            Views::One(_) => 1,
            Views::Layered(l) => l.len(),
        }
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// View `i`.
    pub fn view(&self, i: usize) -> &CameraView {
        match self {
            Views::One(v) => v,
            Views::Layered(l) => &l.views[i],
        }
    }
    /// The eye of the first view (the views of a cube capture share it).
    pub fn position(&self) -> Vec3 {
        self.view(0).position
    }
}
