//! Dynamic cube maps: the scene rendered with 90° cameras from one point, each
//! composite written straight into one face (a render target with that face attached)
//! — what the 2014 report did by hand, six passes a map — or all faces in one layered
//! pass ([`CaptureMode::Layered`]): one instanced draw per node covers every face, each
//! instance routed to its face by `gl_Layer`. Both give the same image.
//!
//! A *relightable* capture ([`CubeCapture::relightable`], layered) keeps its own
//! G-buffer between captures, so that a face whose geometry did not change is re-lit, or
//! only re-composited, instead of rendered again
//! ([`CubeCapture::capture_stages`]; relightable probes, as several engines ship them).
//! One with lookup maps ([`CubeCapture::with_lookup_maps`]) also keeps, in three more
//! cube maps, the surface its lights lit ([`LookupMaps`]), so that whoever samples the
//! map can light that surface again with the lights as they are now and correct a stale
//! face for their change since its capture.

mod cross;
mod lookup_maps;
mod relight;

use super::DownsampleTargets;
use super::{
    CameraView, ClearAction, DeferredRenderer, FrameTargets, LayeredViews, Renderer, Views,
};
use crate::resources::{
    Attachment, CubeFace, CubeMap, DepthAttachment, RenderTarget, RenderTargetDesc, TextureFormat,
};
use crate::scene::{NodeId, World};
use crate::{Gl, Result};
use glam::Vec3;
use lookup_maps::Lookup;
pub use lookup_maps::LookupMaps;
pub use relight::Refresh;
use std::cell::RefCell;
use std::rc::Rc;

/// How [`CubeCapture::capture_faces`] renders the faces it is given.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum CaptureMode {
    /// One deferred pass per face (the report's way).
    #[default]
    SixPasses,
    /// All the faces in one pass per stage through layered targets. Needs
    /// `GL_ARB_shader_viewport_layer_array` (`Capabilities::viewport_layer_array`);
    /// without it the layered shader variants fail to compile, with the driver's error.
    Layered,
}

impl CaptureMode {
    /// Both modes.
    pub const ALL: [CaptureMode; 2] = [CaptureMode::SixPasses, CaptureMode::Layered];

    /// The name used in scene files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            CaptureMode::SixPasses => "six-passes",
            CaptureMode::Layered => "layered",
        }
    }
}

impl std::str::FromStr for CaptureMode {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        CaptureMode::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown capture mode '{}' (expected six-passes or layered)",
                    crate::input_file::excerpt(s)
                )
            })
    }
}

/// One render target per face attaching that face of each of `maps` (of one size), with
/// `depth`; `label` ends each target's name.
pub(super) fn face_targets(
    gl: &Gl,
    maps: &[&Rc<CubeMap>],
    depth: DepthAttachment,
    label: &str,
) -> Result<Vec<RenderTarget>> {
    let size = maps[0].size();
    CubeFace::ALL
        .iter()
        .map(|&face| {
            RenderTarget::new(
                gl,
                RenderTargetDesc {
                    name: format!("cube {size} face {}{label}", face.label()),
                    colors: maps
                        .iter()
                        .map(|&c| Attachment::CubeFace(c.clone(), face))
                        .collect(),
                    depth: depth.clone(),
                },
            )
        })
        .collect()
}

/// A renderable cube map and one render target per face.
pub struct CubeCapture {
    cube: Rc<CubeMap>,
    faces: Vec<RenderTarget>,
    /// A mipmapped capture's mip levels: the radiance's, and the lookup maps' with it,
    /// rebuilt in one layered pass a level after every capture.
    mips: Option<DownsampleTargets>,
    /// A relightable capture's own layered G-buffer.
    kept: Option<FrameTargets>,
    /// Its lookup maps ([`CubeCapture::with_lookup_maps`]).
    lookup: Option<Lookup>,
    /// The whole cube map with the layered G-buffer depth of its size, made on the first
    /// layered capture (and again if the deferred renderer replaced that depth).
    layered: RefCell<Option<RenderTarget>>,
}

impl CubeCapture {
    /// A cube map of `size`² faces in `format` (RGBA16F keeps reflections in HDR).
    pub fn new(gl: &Gl, size: u32, format: TextureFormat) -> Result<Self> {
        Self::build(gl, size, format, None)
    }

    /// Like [`CubeCapture::new`], with every face target also attaching `depth` — pass
    /// the deferred G-buffer depth of this size (`DeferredRenderer::frame(size, size)`),
    /// so that forward passes drawn after each face's composite (translucent bubbles)
    /// are depth-tested against that face's scene.
    pub fn with_depth(
        gl: &Gl,
        size: u32,
        format: TextureFormat,
        depth: Attachment,
    ) -> Result<Self> {
        Self::build(gl, size, format, Some(depth))
    }

    /// Like [`CubeCapture::with_depth`], with a mip chain that
    /// [`CubeCapture::capture_faces`] rebuilds after every capture.
    pub fn mipmapped_with_depth(
        gl: &Gl,
        size: u32,
        format: TextureFormat,
        depth: Attachment,
    ) -> Result<Self> {
        let cube = Rc::new(CubeMap::empty_mipmapped(gl, size, format)?);
        Self::around(gl, cube, Some(depth), true)
    }

    fn build(gl: &Gl, size: u32, format: TextureFormat, depth: Option<Attachment>) -> Result<Self> {
        let cube = Rc::new(CubeMap::empty(gl, size, format)?);
        Self::around(gl, cube, depth, false)
    }

    pub(super) fn around(
        gl: &Gl,
        cube: Rc<CubeMap>,
        depth: Option<Attachment>,
        mipmapped: bool,
    ) -> Result<Self> {
        let depth = depth.map_or(DepthAttachment::None, DepthAttachment::Shared);
        let faces = face_targets(gl, &[&cube], depth, "")?;
        let mips = match mipmapped {
            true => Some(DownsampleTargets::new(gl, vec![cube.clone()])?),
            false => None,
        };
        Ok(CubeCapture {
            cube,
            faces,
            mips,
            kept: None,
            lookup: None,
            layered: RefCell::new(None),
        })
    }

    /// The cube map, to sample.
    pub fn cube_map(&self) -> &Rc<CubeMap> {
        &self.cube
    }

    /// The render target of one face (e.g. to read it back).
    pub fn face_target(&self, face: CubeFace) -> &RenderTarget {
        &self.faces[face.index()]
    }

    /// Fills every face with one colour (a cube map is undefined until rendered).
    pub fn clear(&self, r: &mut Renderer, color: glam::Vec4) {
        for face in &self.faces {
            r.begin_pass(face, ClearAction::color(color));
            r.end_pass();
        }
    }

    /// Renders the faces in `faces` from `eye`, leaving out `exclude` (a bubble must not
    /// see itself), as `mode` says. After the composite, with the face (or, layered, the
    /// whole cube map) open as a pass with the G-buffer depth, `after` is called with the
    /// views just rendered, to draw forward passes into the reflection: once per face,
    /// or once for all of them when layered.
    #[allow(clippy::too_many_arguments)]
    pub fn capture_faces(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
        world: &World,
        (eye, near, far): (Vec3, f32, f32),
        exclude: &[NodeId],
        faces: &[CubeFace],
        mode: CaptureMode,
        after: &mut dyn FnMut(&mut Renderer, Views),
    ) -> Result<()> {
        if self.kept.is_some() {
            if mode != CaptureMode::Layered {
                return Err(crate::Error::Invalid {
                    what: "relightable cube capture".into(),
                    reason: "captures layered only (its kept G-buffer is a layered one)".into(),
                });
            }
            let all: Vec<(CubeFace, Refresh)> = faces.iter().map(|&f| (f, Refresh::Full)).collect();
            return self.capture_stages(deferred, r, world, (eye, near, far), exclude, &all, after);
        }
        match mode {
            CaptureMode::SixPasses => {
                for &face in faces {
                    let view = CameraView::cube_face(eye, face, near, far);
                    let target = &self.faces[face.index()];
                    match &self.lookup {
                        Some(l) => {
                            let views = Views::One(&view);
                            let out = &l.faces[face.index()];
                            deferred
                                .render_scene_with_lookup_maps(r, world, views, exclude, out)?;
                        }
                        None => {
                            deferred.render_scene(
                                r,
                                world,
                                &view,
                                exclude,
                                Some(target),
                                (0, 0),
                            )?;
                        }
                    }
                    r.begin_pass(target, ClearAction::LOAD);
                    after(r, Views::One(&view));
                    r.end_pass();
                }
            }
            CaptureMode::Layered if !faces.is_empty() => {
                let views = LayeredViews::cube(eye, faces, near, far);
                self.ensure_layered_target(deferred)?;
                let target = self.layered.borrow();
                let target = target.as_ref().expect("made above");
                match &self.lookup {
                    Some(l) => {
                        let layered = Views::Layered(&views);
                        deferred.render_scene_with_lookup_maps(
                            r, world, layered, exclude, &l.layered,
                        )?;
                    }
                    None => {
                        deferred.render_scene_layered(r, world, &views, exclude, target)?;
                    }
                }
                r.begin_pass(target, ClearAction::LOAD);
                after(r, Views::Layered(&views));
                r.end_pass();
            }
            CaptureMode::Layered => {}
        }
        self.generate_face_mipmaps(deferred, r, faces)?;
        Ok(())
    }

    /// Rebuilds the mip levels of `faces` of a mipmapped capture: of the radiance and of
    /// any lookup maps, all in one layered pass a level.
    pub(super) fn generate_face_mipmaps(
        &self,
        deferred: &DeferredRenderer,
        r: &mut Renderer,
        faces: &[CubeFace],
    ) -> Result<()> {
        match &self.mips {
            Some(mips) => deferred.cube_downsample()?.run(r, mips, faces),
            None => Ok(()),
        }
    }

    /// Makes the layered target (the cube map + the layered G-buffer depth of its size)
    /// unless it exists with the depth the deferred renderer has now.
    pub(super) fn ensure_layered_target(&self, deferred: &mut DeferredRenderer) -> Result<()> {
        let size = self.cube.size();
        let depth = deferred.layered_frame(size, size)?.depth().clone();
        let current =
            self.layered
                .borrow()
                .as_ref()
                .is_some_and(|t| match (t.depth_array(), &depth) {
                    (Some(a), Attachment::ArrayLayered(b)) => Rc::ptr_eq(a, b),
                    _ => false,
                });
        if !current {
            let target = RenderTarget::new(
                deferred.gl(),
                RenderTargetDesc {
                    name: format!("cube {size} layered"),
                    colors: vec![Attachment::CubeLayered(self.cube.clone())],
                    depth: DepthAttachment::Shared(depth),
                },
            )?;
            *self.layered.borrow_mut() = Some(target);
        }
        Ok(())
    }

    /// Renders all six faces of the scene seen from `at`, in six passes.
    pub fn capture(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
        world: &World,
        at: CaptureAt,
    ) -> Result<()> {
        self.capture_faces(
            deferred,
            r,
            world,
            (at.centre, at.near, at.far),
            at.exclude,
            &CubeFace::ALL,
            CaptureMode::SixPasses,
            &mut |_, _| {},
        )
    }
}

/// Where a cube map is captured from, and what it leaves out.
#[derive(Clone, Copy, Debug)]
pub struct CaptureAt<'a> {
    /// The point the six cameras share.
    pub centre: Vec3,
    /// Their near and far planes.
    pub near: f32,
    /// …
    pub far: f32,
    /// Nodes left out (the object whose reflection this is).
    pub exclude: &'a [NodeId],
}
