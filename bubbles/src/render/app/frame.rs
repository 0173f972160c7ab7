//! One frame of [`BubblesApp`], as a frame graph: choose each bubble's tessellation,
//! plan the reflections, declare the passes with what they read and write, and run what
//! the graph keeps. The report of what ran comes from the run.
//!
//! ```text
//! first fill probe p ─┐                                   (empty maps, no bubbles)
//! bind reflections ───┤
//! capture probe p ────┼─ bind reflections ─┐              (due faces; others up to date)
//! gbuffer ── lights ── composite ──────────┴─ bubbles ── tonemap ──▶ output
//!                                              (with FXAA: tonemap ── antialias ──▶ output)
//! ```

use super::*;
use crate::render::tessellation::{projected_radius, SHELL_LOD};
use framework::render::frame_graph::kinds::{
    GBuffer, Hdr, Output as OutputImage, Reflection, Scene as SceneData,
};
use framework::render::{Antialias, FrameGraph, Fxaa, Handle};

/// The bubbles' `Reflection` uniforms, pointed at complete maps.
struct BoundMaps;

/// A frame's graph: its passes run on the app.
type Graph = FrameGraph<'static, BubblesApp, Error>;

/// Where a tone map writes.
#[derive(Clone, Copy)]
enum Destination {
    /// The frame's output.
    Output(Output),
    /// The backdrop image (the frame without bubbles).
    Backdrop,
    /// The image the anti-aliasing pass reads.
    Tonemapped,
}

impl BubblesApp {
    /// Captures `faces` of probe `p` (a pass of the frame graph).
    fn capture_probe(&mut self, p: usize, faces: &[CubeFace], bubbles: bool) -> Result<(), Error> {
        let (reflections, mut ctx) = self.surroundings();
        reflections.capture_probe(&mut ctx, p, faces, bubbles)
    }

    /// Each bubble's (in view, radius on screen in pixels).
    pub(super) fn screen_sizes(&self, view: &CameraView) -> Vec<(bool, f32)> {
        let frustum = view.frustum();
        let (fov, _) = self
            .stage
            .world
            .camera(self.stage.camera)
            .map_or((1.0, 0.0), |c| match c.projection {
                framework::Projection::Perspective { fov_y, .. } => (fov_y, 0.0),
                _ => (1.0, 0.0),
            });
        let focal = self.images.size.1 as f32 / 2.0 / (fov / 2.0).tan();
        self.bubbles
            .list
            .iter()
            .map(|b| {
                let c = self.stage.world.world_position(b.node);
                let r = b.bound_radius();
                let radius_px = projected_radius(focal, r, c.length());
                (frustum.intersects_sphere(c, r), radius_px)
            })
            .collect()
    }

    /// From the next frame on, shades only what of the output is seen, `region` (`x, y,
    /// width, height` in pixels from the bottom left), for the part of a window its
    /// panel covers: the main view's passes leave the rest as it was, but for the few
    /// pixels around the region FXAA reads. The region is then what a whole frame shows
    /// there, bit for bit (a GL test); the captures are whole. `None` (the default): all
    /// of it.
    pub fn shade_only(&mut self, region: Option<Region>) {
        self.images.seen = region;
    }

    /// Renders one frame at the current time into `output`.
    pub fn render(&mut self, output: Output) -> Result<(), Error> {
        self.gpu.renderer.reset_stats();
        self.stage.frame_index += 1;
        self.log.stats = FrameStats::default();
        let view =
            CameraView::from_camera(&self.stage.world, self.stage.camera).expect("camera node");
        let sizes = self.screen_sizes(&view);
        self.choose_tessellation()?;
        let (reflections, mut ctx) = self.surroundings();
        if ctx.scene.reflections.invalidates() {
            reflections.invalidate_faces(&mut ctx);
        }
        reflections.record_lamps(&ctx)?;
        let probes = reflections.plan(&mut ctx, &sizes)?;
        reflections.wobble_for_faces(&mut ctx, &probes)?;
        let graph = self.declare_frame(view, output, probes)?;
        let report = self.execute(graph)?;
        self.log.stats.draw_calls = self.gpu.renderer.stats().draw_calls;
        self.log.stats.view_draws = self.gpu.renderer.stats().view_draws;
        // What the next frame's capture budget is a share of (`capture_cost.rs`).
        self.reflections.main_view_draws =
            self.log.stats.view_draws - self.log.stats.capture_view_draws;
        self.log.stats.passes_run = report.ran.len() as u32;
        self.log.stats.passes_skipped = report.skipped.len() as u32;
        self.log.report = report;
        Ok(())
    }

    /// Gives each bubble its sphere mesh, for the main view and for faces that draw it
    /// as a shell: with the exact surface the coarsest shell (`tessellation.rs`), else
    /// the one mesh all bubbles share (faces that draw wobbled meshes choose by size in
    /// the face: `face_meshes.rs`).
    fn choose_tessellation(&mut self) -> Result<(), Error> {
        let exact = self.scene.reflections.exact_surface();
        for b in &self.bubbles.list {
            let lod = match (self.bubbles.forced_lod, exact) {
                (Some(lod), _) => lod,
                (None, true) => SHELL_LOD,
                (None, false) => DEFAULT_LOD,
            };
            let shell = Tessellations::shell(lod, b.settings.wobble_amplitude);
            let Some(g) = self.stage.world.geometry_mut(b.node) else {
                continue;
            };
            g.uniforms.set("ShellRadius", shell);
            g.vertex_array = self.bubbles.meshes.mesh(lod).clone();
        }
        Ok(())
    }

    /// The frame's passes. Each pass's execute captures what it needs by value; the
    /// targets it draws into are made here, so a pass only draws.
    fn declare_frame(
        &mut self,
        view: CameraView,
        output: Output,
        probes: Vec<ProbePlan>,
    ) -> Result<Graph, Error> {
        let mut g = FrameGraph::new();
        let scene = g.import::<SceneData>("scene");
        let (bound, reflections) = self.declare_reflections(&mut g, scene, &probes);
        let clip = self.clip();
        let (frame, hdr) = self.declare_main_view(&mut g, scene, view, clip)?;
        let f = frame.clone();
        let with_bubbles = g.add_pass(
            "bubbles",
            |b| {
                b.read(bound);
                for &r in &reflections {
                    b.read(r);
                }
                b.read(hdr);
                b.write(hdr)
            },
            move |app: &mut BubblesApp| {
                app.clipped(clip, |app| app.draw_main_bubbles(&view, f.ensure_hdr()?))
            },
        );
        self.declare_output(&mut g, with_bubbles, output, frame)?;
        Ok(g)
    }

    /// The region the main view's passes shade: what [`shade_only`] said is seen, and
    /// around it as far as FXAA reads, so that what is seen is what a whole frame shows.
    ///
    /// [`shade_only`]: BubblesApp::shade_only
    fn clip(&self) -> Option<Region> {
        let (x, y, w, h) = self.images.seen?;
        let reach = match self.antialias() {
            Antialias::Fxaa => framework::render::FXAA_REACH,
            Antialias::None => 0,
        };
        let (width, height) = self.images.size;
        let (x0, y0) = (x.saturating_sub(reach), y.saturating_sub(reach));
        let x1 = x.saturating_add(w).saturating_add(reach).min(width);
        let y1 = y.saturating_add(h).saturating_add(reach).min(height);
        Some((x0, y0, x1.saturating_sub(x0), y1.saturating_sub(y0)))
    }

    /// Runs a main-view pass limited to `clip`; the passes after it are whole again.
    fn clipped(
        &mut self,
        clip: Option<Region>,
        pass: impl FnOnce(&mut Self) -> Result<(), Error>,
    ) -> Result<(), Error> {
        self.gpu.renderer.clip_passes(clip);
        let done = pass(self);
        self.gpu.renderer.clip_passes(None);
        done
    }

    /// The captures: first fills of empty maps (without bubbles), then the due faces of
    /// every probe, each followed by the bubbles' maps bound to what is complete.
    fn declare_reflections(
        &self,
        g: &mut Graph,
        scene: Handle<SceneData>,
        probes: &[ProbePlan],
    ) -> (Handle<BoundMaps>, Vec<Handle<Reflection>>) {
        let reflect_bubbles = self.scene.render.reflect_bubbles;
        let mut fills = vec![None; probes.len()];
        for p in (0..probes.len()).filter(|&p| probes[p].first_fill) {
            fills[p] = Some(g.add_pass(
                format!("first fill probe {p}"),
                |b| {
                    b.read(scene);
                    b.create::<Reflection>(&format!("reflection {p}"))
                },
                move |app: &mut BubblesApp| app.capture_probe(p, &CubeFace::ALL, false),
            ));
        }
        let filled: Vec<Handle<Reflection>> = fills.iter().flatten().copied().collect();
        let bound_after_fills = (!filled.is_empty()).then(|| bind_reflections(g, &filled));
        let mut reflections = Vec::new();
        for (p, plan) in probes.iter().enumerate() {
            let faces = plan.faces.clone();
            let up_to_date = plan.needed && faces.is_empty();
            let reflection = g.add_pass(
                format!("capture probe {p}"),
                |b| {
                    b.read(scene);
                    if let Some(bound) = bound_after_fills {
                        b.read(bound);
                    }
                    match fills[p] {
                        Some(filled) => b.write(filled),
                        None => {
                            if up_to_date {
                                b.up_to_date();
                            }
                            b.create::<Reflection>(&format!("reflection {p}"))
                        }
                    }
                },
                move |app: &mut BubblesApp| app.capture_probe(p, &faces, reflect_bubbles),
            );
            if plan.needed {
                reflections.push(reflection);
            }
        }

        (bind_reflections(g, &reflections), reflections)
    }

    /// The main view's deferred passes (G-buffer, the lit composite into the frame's HDR
    /// target) and, when kept, its image without bubbles.
    fn declare_main_view(
        &mut self,
        g: &mut Graph,
        scene: Handle<SceneData>,
        view: CameraView,
        clip: Option<Region>,
    ) -> Result<(Rc<FrameTargets>, Handle<Hdr>), Error> {
        let frame = self
            .gpu
            .deferred
            .frame(self.images.size.0, self.images.size.1)?;
        frame.ensure_hdr()?;
        let lights = self.gpu.deferred.visible_lights(
            &self.stage.world,
            Views::One(&view),
            self.images.size,
        );
        let f = frame.clone();
        let gbuffer = g.add_pass(
            "gbuffer",
            |b| {
                b.read(scene);
                b.create::<GBuffer>("gbuffer")
            },
            move |app: &mut BubblesApp| {
                app.clipped(clip, |app| {
                    let views = Views::One(&view);
                    Ok(app.gpu.deferred.gbuffer_pass(
                        &mut app.gpu.renderer,
                        &app.stage.world,
                        views,
                        &[],
                        &f,
                    )?)
                })
            },
        );
        let f = frame.clone();
        let hdr = g.add_pass(
            "composite",
            |b| {
                b.read(gbuffer);
                b.create::<Hdr>("hdr")
            },
            move |app: &mut BubblesApp| {
                app.clipped(clip, |app| {
                    let out = f.ensure_hdr()?;
                    let views = Views::One(&view);
                    Ok(app.gpu.deferred.composite_pass(
                        &mut app.gpu.renderer,
                        views,
                        &f,
                        &lights,
                        out,
                    )?)
                })
            },
        );
        if self.images.wants_backdrop {
            if self.images.backdrop.is_none() {
                self.images.backdrop = Some(self.rgba8_target("backdrop")?);
            }
            // The frame without bubbles, tone mapped before the bubbles are drawn over
            // it: the benchmark's mask of the bubbles' pixels.
            let f = frame.clone();
            g.add_pass(
                "tonemap backdrop",
                |b| {
                    b.read(hdr);
                    let image = b.create::<OutputImage>("backdrop");
                    b.present(image)
                },
                move |app: &mut BubblesApp| app.tonemap_into(Destination::Backdrop, &f),
            );
        }
        Ok((frame, hdr))
    }

    /// The tone map into the output, through FXAA when the output is anti-aliased.
    fn declare_output(
        &mut self,
        g: &mut Graph,
        with_bubbles: Handle<Hdr>,
        output: Output,
        frame: Rc<FrameTargets>,
    ) -> Result<(), Error> {
        if matches!(output, Output::Image) && self.images.image.is_none() {
            self.images.image = Some(self.rgba8_target("bubbles output")?);
        }
        let clip = self.clip();
        if self.antialias() == Antialias::None {
            g.add_pass(
                "tonemap",
                |b| {
                    b.read(with_bubbles);
                    let image = b.create::<OutputImage>("output");
                    b.present(image)
                },
                move |app: &mut BubblesApp| {
                    app.clipped(clip, |app| {
                        app.tonemap_into(Destination::Output(output), &frame)
                    })
                },
            );
            return Ok(());
        }
        if self.images.fxaa.is_none() {
            self.images.fxaa = Some(Fxaa::new(self.gpu.renderer.gl(), &self.gpu.shader_dir)?);
        }
        if self.images.tonemapped.is_none() {
            self.images.tonemapped = Some(self.rgba8_target("tone-mapped image")?);
        }
        let tonemapped = g.add_pass(
            "tonemap",
            |b| {
                b.read(with_bubbles);
                b.create::<OutputImage>("tone-mapped")
            },
            move |app: &mut BubblesApp| {
                app.clipped(clip, |app| {
                    app.tonemap_into(Destination::Tonemapped, &frame)
                })
            },
        );
        g.add_pass(
            "antialias",
            |b| {
                b.read(tonemapped);
                let image = b.create::<OutputImage>("output");
                b.present(image)
            },
            move |app: &mut BubblesApp| app.clipped(clip, |app| app.antialias_into(output)),
        );
        Ok(())
    }

    /// An 8-bit colour target of the frame's size, for a tone-mapped image.
    fn rgba8_target(&self, name: &str) -> Result<RenderTarget, Error> {
        let (w, h) = self.images.size;
        let formats = [TextureFormat::Rgba8];
        Ok(RenderTarget::with_textures(
            self.gpu.renderer.gl(),
            name,
            w,
            h,
            &formats,
            None,
        )?)
    }

    /// Runs what the graph kept (timing each pass after [`BubblesApp::time_passes`]).
    fn execute(
        &mut self,
        graph: FrameGraph<'static, BubblesApp, Error>,
    ) -> Result<FrameReport, Error> {
        let Some(mut timer) = self.log.pass_timer.take() else {
            return graph.execute(self);
        };
        let report = graph.execute_observed(self, &mut timer);
        timer.end_frame();
        self.log.pass_timer = Some(timer);
        report
    }

    /// The bubbles far to near over the main view's HDR image.
    fn draw_main_bubbles(&mut self, view: &CameraView, hdr: &RenderTarget) -> Result<(), Error> {
        // With the exact surface, unless a tessellation is forced (to show the shell's),
        // each bubble is drawn as the polygon around its silhouette, its hits tested
        // against a copy of the depth the HDR target shares with the G-buffer.
        let exact = self.bubbles.pipelines.variant.surface == DrawnSurface::Exact;
        let silhouettes = exact && self.bubbles.forced_lod.is_none();
        let depth = match silhouettes {
            true => self.scene_depth(hdr)?,
            false => None,
        };
        let silhouettes = match &depth {
            Some(depth) => Some(Silhouettes {
                mesh: self.bubbles.meshes.silhouette(),
                view,
                depth,
            }),
            _ => None,
        };
        let how = BubbleDraw {
            silhouettes,
            pipelines: &self.bubbles.pipelines,
            sidedness: self.bubbles.sidedness,
            lamps: self
                .bubbles
                .lamps_unchanged
                .as_ref()
                .map(|p| (p, self.reflections.lamps_changed.as_slice())),
        };
        self.gpu.renderer.begin_pass(hdr, ClearAction::LOAD);
        self.log.stats.bubble_draws += draw_bubbles(
            &mut self.gpu.renderer,
            &self.stage.world,
            &self.bubbles.list,
            view,
            how,
        )?;
        self.gpu.renderer.end_pass();
        Ok(())
    }

    /// A copy of `hdr`'s depth (the G-buffer's, after the opaque scene), made now for
    /// the bubbles' fragment stage to sample; `None` when `hdr` has no 2D depth.
    fn scene_depth(&mut self, hdr: &RenderTarget) -> Result<Option<Rc<framework::Texture>>, Error> {
        let Some(framework::Attachment::Texture(depth)) = hdr.depth() else {
            return Ok(None);
        };
        let size = (depth.width(), depth.height());
        let fits = |t: &RenderTarget| {
            (t.width(), t.height()) == size
                && t.depth().is_some_and(|d| d.format() == depth.format())
        };
        if !self.images.scene_depth.as_ref().is_some_and(fits) {
            let gl = self.gpu.renderer.gl().clone();
            self.images.scene_depth = Some(RenderTarget::depth_only(
                &gl,
                "scene depth",
                size.0,
                size.1,
                depth.format(),
            )?);
        }
        let copy = self.images.scene_depth.as_ref().expect("made above");
        self.gpu.renderer.begin_pass(copy, ClearAction::LOAD);
        self.gpu.renderer.copy_depth_from(hdr);
        self.gpu.renderer.end_pass();
        Ok(match copy.depth() {
            Some(framework::Attachment::Texture(t)) => Some(t.clone()),
            _ => None,
        })
    }

    /// The tone map of `frame`'s HDR image into `to`.
    fn tonemap_into(&mut self, to: Destination, frame: &FrameTargets) -> Result<(), Error> {
        let target = match to {
            Destination::Output(Output::Screen(w, h)) => PassTarget::Screen(w, h),
            Destination::Output(Output::Image) => {
                PassTarget::Target(self.images.image.as_ref().expect("made when declared"))
            }
            Destination::Backdrop => {
                PassTarget::Target(self.images.backdrop.as_ref().expect("made when enabled"))
            }
            Destination::Tonemapped => {
                PassTarget::Target(self.images.tonemapped.as_ref().expect("made when declared"))
            }
        };
        self.gpu.renderer.begin_pass(target, ClearAction::LOAD);
        let hdr = frame.hdr().color_texture(0).expect("hdr colour");
        self.gpu.deferred.tonemap(&mut self.gpu.renderer, hdr)?;
        self.gpu.renderer.end_pass();
        Ok(())
    }
}

impl BubblesApp {
    /// FXAA of the tone-mapped image into `output`.
    fn antialias_into(&mut self, output: Output) -> Result<(), Error> {
        let target = match output {
            Output::Screen(w, h) => PassTarget::Screen(w, h),
            Output::Image => {
                PassTarget::Target(self.images.image.as_ref().expect("made when declared"))
            }
        };
        let ldr = self.images.tonemapped.as_ref().expect("made when declared");
        self.gpu.renderer.begin_pass(target, ClearAction::LOAD);
        let fxaa = self.images.fxaa.as_ref().expect("loaded when declared");
        fxaa.apply(&mut self.gpu.renderer, ldr)?;
        self.gpu.renderer.end_pass();
        Ok(())
    }
}

/// A pass that points each bubble at a complete map, after the captures it reads.
fn bind_reflections(g: &mut Graph, after: &[Handle<Reflection>]) -> Handle<BoundMaps> {
    g.add_pass(
        "bind reflections",
        |b| {
            for &r in after {
                b.read(r);
            }
            b.create::<BoundMaps>("bound maps")
        },
        |app: &mut BubblesApp| {
            let (reflections, mut ctx) = app.surroundings();
            reflections.assign_maps(&mut ctx);
            Ok(())
        },
    )
}
