//! Dynamic cube maps: the scene rendered with 90° cameras from one point, each
//! composite written straight into one face (a render target with that face attached)
//! — what the 2014 report did by hand, six passes a map — or all faces in one layered
//! pass ([`CaptureMode::Layered`]): one instanced draw per node covers every face, each
//! instance routed to its face by `gl_Layer`. Both give the same image.
//!
//! A *relightable* capture ([`CubeCapture::relightable`], layered) keeps its own
//! G-buffer and light accumulation between captures, so that a face whose geometry did
//! not change is re-lit, or only re-composited, instead of rendered again
//! ([`CubeCapture::capture_stages`]; relightable probes, as several engines ship them).
//! One with lookup maps ([`CubeCapture::with_lookup_maps`]) also keeps, in three more
//! cube maps, the surface its lights lit ([`LookupMaps`]), so that whoever samples the
//! map can light that surface again with the lights as they are now and correct a stale
//! face for their change since its capture.

use super::deferred::LayeredStages;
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
use glow::HasContext;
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

/// How much of a face's capture a relightable capture redoes, least first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Refresh {
    /// The composite and what is drawn after it (its geometry and lights unchanged).
    Composite,
    /// The light pass and the composite on the kept G-buffer (its geometry unchanged).
    Relight,
    /// Everything, G-buffer first.
    Full,
}

/// The surface a capture's point lights lit, one cube map each, mipmapped with the
/// capture (`shaders/framework/deferred_composite.fs`, `LOOKUP_MAPS`). Sky texels are zero in all
/// three, so a mip level averages the surface alone.
pub struct LookupMaps {
    /// RGBA8: albedo, and specular strength in alpha.
    pub albedo: Rc<CubeMap>,
    /// RGBA16F: the world normal, and a coverage of 1 in alpha.
    pub normal: Rc<CubeMap>,
    /// RGBA16F: the radiance without the point lights (ambient, emissive, sky), and in
    /// alpha the distance from the capture's centre times the coverage.
    pub unlit: Rc<CubeMap>,
}

/// The lookup maps and the targets that composite into the radiance and them: one per
/// face (six passes) and one layered.
struct Lookup {
    maps: LookupMaps,
    faces: Vec<RenderTarget>,
    layered: RenderTarget,
}

/// One render target per face attaching that face of each of `maps` (of one size), with
/// `depth`; `label` ends each target's name.
fn face_targets(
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
    /// A relightable capture's own layered G-buffer and light accumulation.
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

    fn around(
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

    /// A mipmapped cube map captured layered (only: [`CaptureMode::Layered`]) with its
    /// own G-buffer and light accumulation, kept from one capture to the next for
    /// [`CubeCapture::capture_stages`]. Costs a layered G-buffer and light target of its
    /// size (24 bytes a texel, six layers) besides the cube map.
    pub fn relightable(
        deferred: &mut DeferredRenderer,
        size: u32,
        format: TextureFormat,
    ) -> Result<Self> {
        let gl = deferred.gl().clone();
        let cube = Rc::new(CubeMap::empty_mipmapped(&gl, size, format)?);
        let mut capture = Self::around(&gl, cube, None, true)?;
        let kept = deferred.kept_layered_frame(size, size)?;
        let target = RenderTarget::new(
            &gl,
            RenderTargetDesc {
                name: format!("cube {size} layered, kept G-buffer"),
                colors: vec![Attachment::CubeLayered(capture.cube.clone())],
                depth: DepthAttachment::Shared(kept.depth().clone()),
            },
        )?;
        capture.kept = Some(kept);
        *capture.layered.borrow_mut() = Some(target);
        Ok(capture)
    }

    /// This capture with [`LookupMaps`] (any kind of capture: six passes, layered,
    /// relightable): every capture also writes the surface its lights lit. Costs 20
    /// bytes a texel more (and their mip levels); mipmapped like the radiance.
    pub fn with_lookup_maps(mut self, gl: &Gl) -> Result<Self> {
        let size = self.cube.size();
        let map = |format| {
            if self.mips.is_some() {
                CubeMap::empty_mipmapped(gl, size, format).map(Rc::new)
            } else {
                CubeMap::empty(gl, size, format).map(Rc::new)
            }
        };
        let maps = LookupMaps {
            albedo: map(TextureFormat::Rgba8)?,
            normal: map(TextureFormat::Rgba16F)?,
            unlit: map(TextureFormat::Rgba16F)?,
        };
        // The composite is a full-screen pass: its targets need no depth.
        let all = [&self.cube, &maps.albedo, &maps.normal, &maps.unlit];
        let faces = face_targets(gl, &all, DepthAttachment::None, " and lookup maps")?;
        let layered = RenderTarget::new(
            gl,
            RenderTargetDesc {
                name: format!("cube {size} layered and lookup maps"),
                colors: all
                    .iter()
                    .map(|&c| Attachment::CubeLayered(c.clone()))
                    .collect(),
                depth: DepthAttachment::None,
            },
        )?;
        if self.mips.is_some() {
            let all = all.iter().map(|&m| m.clone()).collect();
            self.mips = Some(DownsampleTargets::new(gl, all)?);
        }
        self.lookup = Some(Lookup {
            maps,
            faces,
            layered,
        });
        Ok(self)
    }

    /// The lookup maps, if it has them ([`CubeCapture::with_lookup_maps`]).
    pub fn lookup_maps(&self) -> Option<&LookupMaps> {
        self.lookup.as_ref().map(|l| &l.maps)
    }

    /// Whether this capture keeps its G-buffer ([`CubeCapture::relightable`]).
    pub fn is_relightable(&self) -> bool {
        self.kept.is_some()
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
    fn generate_face_mipmaps(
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

    /// Captures each face of `faces` redoing what its [`Refresh`] says on the kept
    /// G-buffer and light accumulation of a relightable capture, then calls `after` with
    /// all their views (forward passes are drawn again into every face captured, since the
    /// composite rewrote it). A face gets the image a full capture would give, provided
    /// what its refresh skips is unchanged since that face's last capture: the caller's
    /// invalidation decides (e.g. a face that only a light's change reaches is re-lit).
    #[allow(clippy::too_many_arguments)]
    pub fn capture_stages(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
        world: &World,
        (eye, near, far): (Vec3, f32, f32),
        exclude: &[NodeId],
        faces: &[(CubeFace, Refresh)],
        after: &mut dyn FnMut(&mut Renderer, Views),
    ) -> Result<()> {
        let Some(kept) = &self.kept else {
            return Err(crate::Error::Invalid {
                what: "cube capture".into(),
                reason: "capture_stages needs a relightable capture (CubeCapture::relightable)"
                    .into(),
            });
        };
        if faces.is_empty() {
            return Ok(());
        }
        let at_least = |least: Refresh| {
            let chosen: Vec<CubeFace> = faces
                .iter()
                .filter(|&&(_, refresh)| refresh >= least)
                .map(|&(f, _)| f)
                .collect();
            LayeredViews::cube(eye, &chosen, near, far)
        };
        let (geometry, lighting, composite) = (
            at_least(Refresh::Full),
            at_least(Refresh::Relight),
            at_least(Refresh::Composite),
        );
        let target = self.layered.borrow();
        let target = target.as_ref().expect("made with the capture");
        let stages = LayeredStages {
            geometry: &geometry,
            lighting: &lighting,
            composite: &composite,
            lookup: self.lookup.as_ref().map(|l| &l.layered),
        };
        deferred.render_layered_stages(r, world, stages, exclude, kept, target)?;
        // The forward passes into the radiance alone (dual-source blending allows one
        // draw buffer).
        r.begin_pass(target, ClearAction::LOAD);
        after(r, Views::Layered(&composite));
        r.end_pass();
        let captured: Vec<CubeFace> = faces.iter().map(|&(f, _)| f).collect();
        self.generate_face_mipmaps(deferred, r, &captured)
    }

    /// Makes the layered target (the cube map + the layered G-buffer depth of its size)
    /// unless it exists with the depth the deferred renderer has now.
    fn ensure_layered_target(&self, deferred: &mut DeferredRenderer) -> Result<()> {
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

    /// Renders all six faces.
    #[allow(clippy::too_many_arguments)]
    pub fn capture(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
        world: &World,
        eye: Vec3,
        near: f32,
        far: f32,
        exclude: &[NodeId],
    ) -> Result<()> {
        self.capture_faces(
            deferred,
            r,
            world,
            (eye, near, far),
            exclude,
            &CubeFace::ALL,
            CaptureMode::SixPasses,
            &mut |_, _| {},
        )
    }
}

impl CubeCapture {
    /// The cube map as a 4:3 horizontal cross, tone mapped: row 1 has +Y in column 2;
    /// row 2 is −X, +Z, +X, −Z; row 3 has −Y in column 2. Each face is shown in GL's
    /// texel layout (its row 0, `t = 0`, at the top), so neighbouring faces meet along
    /// their shared edges.
    pub fn cross_image(
        &self,
        deferred: &mut DeferredRenderer,
        r: &mut Renderer,
    ) -> Result<image::RgbaImage> {
        let gl = r.gl().clone();
        let s = self.cube.size();
        let hdr = RenderTarget::with_textures(
            &gl,
            "cross face hdr",
            s,
            s,
            &[TextureFormat::Rgba16F],
            None,
        )?;
        let ldr = RenderTarget::with_textures(
            &gl,
            "cross face ldr",
            s,
            s,
            &[TextureFormat::Rgba8],
            None,
        )?;
        let mut cross = image::RgbaImage::from_pixel(4 * s, 3 * s, image::Rgba([0, 0, 0, 255]));
        for face in CubeFace::ALL {
            // The tone-map pass reads a 2D texture: copy the face into one first.
            unsafe {
                let n = s as i32;
                gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.faces[face.index()].raw()));
                gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(hdr.raw()));
                gl.blit_framebuffer(
                    0,
                    0,
                    n,
                    n,
                    0,
                    0,
                    n,
                    n,
                    glow::COLOR_BUFFER_BIT,
                    glow::NEAREST,
                );
                gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            }
            r.begin_pass(&ldr, ClearAction::LOAD);
            deferred.tonemap(r, hdr.color_texture(0).expect("colour"))?;
            r.end_pass();
            // read_rgba8 gives image order (GL's top row first); flip so row 0 is t = 0.
            let image = image::imageops::flip_vertical(&ldr.read_rgba8(0)?);
            let (cx, cy) = match face {
                CubeFace::PosY => (1, 0),
                CubeFace::NegX => (0, 1),
                CubeFace::PosZ => (1, 1),
                CubeFace::PosX => (2, 1),
                CubeFace::NegZ => (3, 1),
                CubeFace::NegY => (1, 2),
            };
            image::imageops::replace(&mut cross, &image, (cx * s) as i64, (cy * s) as i64);
        }
        Ok(cross)
    }
}
