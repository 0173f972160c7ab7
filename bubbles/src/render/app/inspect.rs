//! What the command line, the benchmark and the tests read off a [`BubblesApp`]: the
//! world, the last frame's counts and report, float targets and cube maps for checks,
//! and the rendered image; and the helpers that render a run of frames.

use super::*;
use crate::render::pass_timer::PassTime;

impl BubblesApp {
    /// The world.
    pub fn world_ref(&self) -> &World {
        &self.stage.world
    }

    /// The world (to move the camera, say).
    pub fn world_mut(&mut self) -> &mut World {
        &mut self.stage.world
    }

    /// The camera node.
    pub fn camera(&self) -> NodeId {
        self.stage.camera
    }

    /// The bubbles.
    pub fn bubbles(&self) -> &[Bubble] {
        &self.bubbles.list
    }

    /// What the last frame did.
    pub fn stats(&self) -> FrameStats {
        self.log.stats
    }

    /// The frame graph's report of the last frame: which passes ran, which were skipped.
    pub fn frame_report(&self) -> &FrameReport {
        &self.log.report
    }

    /// How cube maps are captured this run (six passes where layering is unsupported).
    pub fn capture_mode(&self) -> CaptureMode {
        self.scene.reflections.capture
    }

    /// The effective reflection settings (the scene's, less what the driver cannot do).
    pub fn reflections(&self) -> &ReflectionSettings {
        &self.scene.reflections
    }

    /// The last frame's HDR colour (RGBA `f32`, bottom row first), for checks.
    pub fn hdr_pixels(&mut self) -> Result<Vec<f32>, Error> {
        let (w, h) = self.images.size;
        Ok(self.gpu.deferred.frame(w, h)?.hdr().read_rgba_f32(0)?)
    }

    /// Every face of every probe's cube map (RGBA `f32`), for checks.
    pub fn cube_pixels(&self) -> Result<Vec<f32>, Error> {
        let mut all = Vec::new();
        for probe in &self.reflections.probes {
            for face in CubeFace::ALL {
                all.extend(probe.capture.face_target(face).read_rgba_f32(0)?);
            }
        }
        Ok(all)
    }

    /// The face size of each probe's cube map now.
    pub fn probe_sizes(&self) -> Vec<u32> {
        self.reflections.probes.iter().map(Probe::size).collect()
    }

    /// How many cube maps there are (fewer than bubbles when they share).
    pub fn probe_count(&self) -> usize {
        self.reflections.probes.len()
    }

    /// How many bubbles touch the camera's view frustum.
    pub fn bubbles_in_view(&self) -> usize {
        let view =
            CameraView::from_camera(&self.stage.world, self.stage.camera).expect("camera node");
        let frustum = view.frustum();
        self.bubbles
            .list
            .iter()
            .filter(|b| {
                frustum.intersects_sphere(self.stage.world.world_position(b.node), b.bound_radius())
            })
            .count()
    }

    /// Draws each bubble in one draw with culling off (the report's way, its far side
    /// able to cover its near side) or back faces then front faces (the fix).
    pub fn set_sidedness(&mut self, sidedness: Sidedness) {
        self.bubbles.sidedness = sidedness;
    }

    /// Draws every bubble in the main view with the sphere of tessellation level `lod`
    /// (`render::tessellation::LODS`), or, with `None`, as the settings choose. Shows
    /// what the mesh does to the image: the report's surface follows it, the exact
    /// surface does not (`bubbles/tests/exact_surface.rs`).
    pub fn force_tessellation(&mut self, lod: Option<usize>) {
        self.bubbles.forced_lod = lod;
    }

    /// The program the main view's bubbles are drawn with, and what it is specialised
    /// for.
    pub fn bubble_program(&self) -> (&ShaderProgram, super::BubbleVariant) {
        let p = &self.bubbles.pipelines;
        (&p.program, p.variant)
    }

    /// What the app planned to allocate at start (the frame's targets and the content),
    /// checked against the memory budget.
    pub fn memory_estimate(&self) -> &crate::render::memory::MemoryEstimate {
        &self.memory
    }

    /// Render targets the deferred pipeline holds now (G-buffers, light and HDR targets).
    pub fn allocated_targets(&self) -> usize {
        self.gpu.deferred.allocated_targets()
    }

    /// The frame's size in pixels.
    pub fn size(&self) -> (u32, u32) {
        self.images.size
    }

    /// Targets the deferred pipeline has made so far (one set per resolution).
    pub fn targets_created(&self) -> u32 {
        self.gpu.deferred.targets_created()
    }

    /// Waits until GL has finished all work (for timing).
    pub fn finish(&self) {
        self.gpu.renderer.finish()
    }

    /// From now on, every frame also tone maps its image without the bubbles (before
    /// they are drawn) into a backdrop image: [`BubblesApp::read_backdrop`]. The pixels
    /// where a frame and its backdrop differ are the bubbles' own.
    pub fn keep_backdrop(&mut self) {
        self.images.wants_backdrop = true;
    }

    /// The last frame without its bubbles (after [`BubblesApp::keep_backdrop`]).
    pub fn read_backdrop(&self) -> Result<image::RgbaImage, Error> {
        let backdrop =
            self.images.backdrop.as_ref().ok_or_else(|| {
                Error::Input("no backdrop: call keep_backdrop, then render".into())
            })?;
        Ok(backdrop.read_rgba8(0)?)
    }

    /// From now on, time every pass, by the wall clock between `glFinish`es and by GL
    /// timer queries (`pass_timer.rs`; the finishes serialise each frame, so use it for
    /// a breakdown, not for frame times).
    pub fn time_passes(&mut self) {
        if self.log.pass_timer.is_none() {
            self.log.pass_timer = Some(crate::render::pass_timer::PassTimer::new(
                self.gpu.renderer.gl(),
            ));
        }
    }

    /// From now on, time each capture by the wall clock between `glFinish`es
    /// (`reflections/capture_timing.rs`); [`BubblesApp::take_capture_timings`] reads them.
    pub fn time_captures(&mut self) {
        self.log.capture_timing.get_or_insert_with(Vec::new);
    }

    /// The captures timed since the last call, in order.
    pub fn take_capture_timings(
        &mut self,
    ) -> Vec<crate::reflections::capture_timing::CaptureTiming> {
        self.log
            .capture_timing
            .as_mut()
            .map_or(Vec::new(), std::mem::take)
    }

    /// Stops timing passes (frames are no longer serialised by the timer's finishes).
    pub fn stop_timing_passes(&mut self) {
        self.log.pass_timer = None;
    }

    /// The last frame's times by kind of pass (empty when not timing).
    pub fn last_pass_times(&self) -> Vec<PassTime> {
        self.log
            .pass_timer
            .as_ref()
            .map_or(Vec::new(), |t| t.last_frame().to_vec())
    }

    /// Someone else drew with the GL context (the window's panel): the renderer sets
    /// its state afresh.
    pub fn forget_gl_state(&mut self) {
        self.gpu.renderer.forget_state();
    }

    /// Mean times per frame of each kind of pass, since [`BubblesApp::time_passes`].
    pub fn pass_times(&self) -> Vec<PassTime> {
        self.log
            .pass_timer
            .as_ref()
            .map_or(Vec::new(), |t| t.per_frame())
    }

    /// Reads back the image target of the last `render(Output::Image)`.
    pub fn read_image(&self) -> Result<image::RgbaImage, Error> {
        let image = self
            .images
            .image
            .as_ref()
            .ok_or_else(|| Error::Input("no image rendered yet".into()))?;
        Ok(image.read_rgba8(0)?)
    }

    /// Renders into the image target and reads it back (top row first).
    pub fn render_image(&mut self) -> Result<image::RgbaImage, Error> {
        self.render(Output::Image)?;
        Ok(self
            .images
            .image
            .as_ref()
            .expect("rendered")
            .read_rgba8(0)?)
    }

    /// Simulates `frames` frames 1/60 s apart ending at `end_time` and returns the last.
    pub fn simulate(&mut self, frames: u32, end_time: f64) -> Result<image::RgbaImage, Error> {
        self.simulate_with(frames, end_time, |_| {})
    }

    /// [`BubblesApp::simulate`], calling `progress` with the app after each frame.
    pub fn simulate_with(
        &mut self,
        frames: u32,
        end_time: f64,
        mut progress: impl FnMut(&mut BubblesApp),
    ) -> Result<image::RgbaImage, Error> {
        self.simulate_each(frames, end_time, |app, _| {
            progress(app);
            Ok(())
        })?;
        self.read_image()
    }

    /// Simulates `frames` frames 1/60 s apart ending at `end_time`, each into the image
    /// target, calling `each` with the app and the frame's index (from 0) after it;
    /// the first error `each` returns ends the run.
    pub fn simulate_each(
        &mut self,
        frames: u32,
        end_time: f64,
        mut each: impl FnMut(&mut BubblesApp, u32) -> Result<(), Error>,
    ) -> Result<(), Error> {
        let frames = frames.max(1);
        for k in 0..frames {
            self.set_time(end_time - (frames - 1 - k) as f64 / 60.0);
            self.render(Output::Image)?;
            each(self, k)?;
        }
        Ok(())
    }
}
