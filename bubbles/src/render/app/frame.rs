//! One frame of [`BubblesApp`]: plan (level of detail, which faces are due), capture
//! the reflections the plan keeps, then the main view and the output.

use super::*;

impl BubblesApp {
    /// Whether nothing the reflections show changes over time: a still courtyard,
    /// bubbles that neither float nor (when they reflect each other) wobble.
    fn scene_is_static(&self) -> bool {
        let courtyard_moves = self.scene.courtyard && self.scene.animated;
        let bubbles_move = self.scene.bubbles.iter().any(|b| {
            b.drift != Vec3::ZERO
                || (self.scene.render.reflect_bubbles
                    && b.wobble_amplitude > 0.0
                    && b.wobble_speed > 0.0)
        });
        !courtyard_moves && !bubbles_move
    }

    /// Each bubble's (in view, radius on screen in pixels).
    fn screen_sizes(&self, view: &CameraView) -> Vec<(bool, f32)> {
        let frustum = view.frustum();
        let (fov, _) = self
            .world
            .camera(self.camera)
            .map_or((1.0, 0.0), |c| match c.projection {
                framework::Projection::Perspective { fov_y, .. } => (fov_y, 0.0),
                _ => (1.0, 0.0),
            });
        let focal = self.size.1 as f32 / 2.0 / (fov / 2.0).tan();
        self.bubbles
            .iter()
            .map(|b| {
                let c = self.world.world_position(b.node);
                let r = b.bound_radius();
                let d = c.length();
                let radius_px = if d <= r {
                    f32::INFINITY
                } else {
                    focal * r / (d * d - r * r).sqrt()
                };
                (frustum.intersects_sphere(c, r), radius_px)
            })
            .collect()
    }

    /// Renders one frame at the current time into `output`, in four steps: choose each
    /// bubble's tessellation, plan (which passes run, which cube faces are due), capture
    /// the reflections the plan keeps, then draw the main view and tone map it.
    pub fn render(&mut self, output: Output) -> Result<(), Error> {
        self.renderer.reset_stats();
        self.frame_index += 1;
        let mut stats = FrameStats::default();
        let view = CameraView::from_camera(&self.world, self.camera).expect("camera node");
        let sizes = self.screen_sizes(&view);
        self.choose_tessellation(&sizes);
        let (plan, captures) = self.plan_frame(&view, &sizes);
        self.capture_reflections(&captures, &sizes, &mut stats)?;
        self.draw_main_view(&view, output, &mut stats)?;
        stats.draw_calls = self.renderer.stats().draw_calls;
        let report = plan.report();
        stats.passes_run = report.ran.len() as u32;
        stats.passes_skipped = report.skipped.len() as u32;
        self.plan_report = report;
        self.stats = stats;
        Ok(())
    }

    /// Gives each bubble its sphere mesh: by its size on screen, or one for all.
    fn choose_tessellation(&mut self, sizes: &[(bool, f32)]) {
        for (b, &(_, radius_px)) in self.bubbles.iter().zip(sizes) {
            let lod = if self.scene.reflections.lod_by_screen {
                // Silhouette error of n segments ≈ r·π²/(2n²) pixels: n ≥ 2π√r keeps it
                // under an eighth of a pixel (the wobble and shading need the margin).
                let wanted = std::f32::consts::TAU * radius_px.min(1e6).sqrt();
                LODS.iter()
                    .position(|&(seg, _)| seg as f32 >= wanted)
                    .unwrap_or(LODS.len() - 1)
            } else if self.scene.reflections.fine_tessellation {
                LODS.len() - 1
            } else {
                DEFAULT_LOD
            };
            if let Some(g) = self.world.geometry_mut(b.node) {
                g.vertex_array = self.lods[lod].clone();
            }
        }
    }

    /// Declares the frame's passes and what they read, asks the schedule which faces
    /// are due, and culls: returns the plan and, per probe whose capture runs, its faces.
    fn plan_frame(
        &mut self,
        view: &CameraView,
        sizes: &[(bool, f32)],
    ) -> (FramePlan, Vec<(usize, Vec<CubeFace>)>) {
        let samples = self.mode.samples_reflections();
        let scene_static = self.scene_is_static();
        let screen_area = (self.size.0 * self.size.1) as f32;
        let probes: Vec<ProbeView> = self
            .probes
            .iter()
            .map(|probe| ProbeView {
                needed: samples && probe.members.iter().any(|&i| sizes[i].0),
                radius_px: probe.largest_radius_px(sizes),
                coverage: probe
                    .members
                    .iter()
                    .map(|&i| std::f32::consts::PI * sizes[i].1.min(1e4).powi(2) / screen_area)
                    .sum::<f32>()
                    .min(1.0),
                age: CubeFace::ALL.map(|f| probe.age(f, self.frame_index)),
                current: CubeFace::ALL.map(|f| probe.face_current(f, self.time, scene_static)),
            })
            .collect();
        let chosen = due_faces(&self.scene.reflections, self.frame_index, &probes);

        let mut plan = FramePlan::new();
        let names: Vec<String> = (0..self.probes.len())
            .map(|p| format!("reflection {p}"))
            .collect();
        let mut capture_pass = Vec::new();
        for (p, name) in names.iter().enumerate() {
            let id = plan.pass(&format!("capture probe {p}"), &["scene"], &[name]);
            if probes[p].needed && !chosen.iter().any(|c| c.probe == p) {
                plan.mark_up_to_date(id);
            }
            capture_pass.push(id);
        }
        let lights_visible = self.deferred.lights_in_view(&self.world, view, self.size) > 0;
        plan.pass("gbuffer", &["scene"], &["gbuffer"]);
        plan.pass("lights", &["gbuffer"], &["light"]);
        let composite_reads: &[&str] = if lights_visible {
            &["gbuffer", "light"]
        } else {
            &["gbuffer"]
        };
        plan.pass("composite", composite_reads, &["hdr"]);
        let mut bubble_reads: Vec<&str> = vec!["hdr"];
        bubble_reads.extend(
            names
                .iter()
                .zip(&probes)
                .filter(|(_, probe)| probe.needed)
                .map(|(n, _)| n.as_str()),
        );
        plan.pass("bubbles", &bubble_reads, &["hdr with bubbles"]);
        plan.pass("tonemap", &["hdr with bubbles"], &["output"]);
        plan.cull(&["output"]);

        let captures = (0..self.probes.len())
            .filter(|&p| plan.runs(capture_pass[p]))
            .map(|p| {
                let faces = chosen
                    .iter()
                    .filter(|c| c.probe == p)
                    .map(|c| CubeFace::ALL[c.face])
                    .collect();
                (p, faces)
            })
            .collect();
        (plan, captures)
    }

    /// Runs the captures the plan kept, each probe at the face size it needs now.
    fn capture_reflections(
        &mut self,
        captures: &[(usize, Vec<CubeFace>)],
        sizes: &[(bool, f32)],
        stats: &mut FrameStats,
    ) -> Result<(), Error> {
        let mut faces_of = Vec::new();
        for (p, faces) in captures {
            let (p, mut faces) = (*p, faces.clone());
            let radius_px = self.probes[p].largest_radius_px(sizes);
            self.fit_probe_size(p, self.scene.reflections.face_size_for(radius_px))?;
            if self.probes[p].has_empty_faces()
                && (self.scene.reflections.budget_faces == 0
                    || self.probes.iter().all(|q| !q.complete()))
            {
                // Unlimited (or nothing to borrow from yet): fill the whole map now.
                faces = CubeFace::ALL.to_vec();
            }
            faces_of.push((p, faces));
        }
        self.assign_maps();
        let reflect_bubbles = self.scene.render.reflect_bubbles;
        if self.scene.reflections.budget_faces == 0 && reflect_bubbles {
            // Bootstrap: probes still empty are first filled without bubbles, so no
            // capture below shows a bubble whose map is missing.
            for &(p, _) in &faces_of {
                if self.probes[p].has_empty_faces() {
                    self.capture_probe(p, &CubeFace::ALL, false, stats)?;
                }
            }
            self.assign_maps();
        }
        for (p, faces) in &faces_of {
            self.capture_probe(*p, faces, reflect_bubbles, stats)?;
        }
        self.assign_maps();
        Ok(())
    }

    /// The main view: G-buffer, lights, composite into HDR, the bubbles far to near,
    /// then the tone map into `output`.
    fn draw_main_view(
        &mut self,
        view: &CameraView,
        output: Output,
        stats: &mut FrameStats,
    ) -> Result<(), Error> {
        let frame = self.deferred.render_scene(
            &mut self.renderer,
            &self.world,
            view,
            &[],
            None,
            self.size,
        )?;
        self.renderer.set_render_target(frame.hdr());
        stats.bubble_draws += draw_bubbles(
            &mut self.renderer,
            &self.world,
            &self.bubbles,
            view,
            self.sidedness,
        )?;
        match output {
            Output::Screen(w, h) => self.renderer.set_screen(w, h),
            Output::Image => {
                if self.image.is_none() {
                    let (w, h) = self.size;
                    let gl = self.renderer.gl().clone();
                    self.image = Some(RenderTarget::with_textures(
                        &gl,
                        "bubbles output",
                        w,
                        h,
                        &[TextureFormat::Rgba8],
                        None,
                    )?);
                }
                self.renderer
                    .set_render_target(self.image.as_ref().expect("made above"));
            }
        }
        self.deferred.tonemap(
            &mut self.renderer,
            frame.hdr().color_texture(0).expect("hdr colour"),
        );
        Ok(())
    }

    /// Points each bubble's `Reflection` at its own probe's map when that is complete,
    /// else at the nearest complete probe's (time slicing: a map being filled is not
    /// shown), and records which bubbles have any complete map.
    fn assign_maps(&mut self) {
        let centres: Vec<Vec3> = self
            .probes
            .iter()
            .map(|p| {
                p.member_nodes
                    .iter()
                    .map(|&n| self.world.world_position(n))
                    .sum::<Vec3>()
                    / p.member_nodes.len() as f32
            })
            .collect();
        self.map_ready = vec![false; self.bubbles.len()];
        for (i, b) in self.bubbles.iter().enumerate() {
            let source = if self.probes[b.probe].complete() {
                Some(b.probe)
            } else {
                let here = self.world.world_position(b.node);
                (0..self.probes.len())
                    .filter(|&q| self.probes[q].complete())
                    .min_by(|&a, &c| {
                        (centres[a] - here)
                            .length_squared()
                            .total_cmp(&(centres[c] - here).length_squared())
                    })
            };
            let Some(q) = source else { continue };
            self.map_ready[i] = true;
            let cube = self.probes[q].capture.cube_map().clone();
            if let Some(g) = self.world.geometry_mut(b.node) {
                g.uniforms.set("Reflection", cube);
            }
        }
    }

    /// Re-creates probe `p`'s cube map when the wanted face size is at least twice
    /// larger or smaller than the current one (the factor keeps it from flip-flopping).
    fn fit_probe_size(&mut self, p: usize, wanted: u32) -> Result<(), Error> {
        let current = self.probes[p].size();
        if wanted == current || (wanted < current * 2 && wanted * 2 > current) {
            return Ok(());
        }
        if wanted > current {
            let mut sizes: Vec<u32> = self.probes.iter().map(Probe::size).collect();
            sizes[p] = wanted;
            let layered = self.scene.reflections.capture == CaptureMode::Layered;
            let need = MemoryEstimate::with_probes(&self.scene, &sizes, layered).total();
            if need > self.scene.render.memory_budget {
                if !self.warned_budget {
                    self.warned_budget = true;
                    log::warn!(
                        "{}: reflections stay smaller than wanted: growing probe {p} to {wanted}² \
                         would need {} of GPU memory, over the {} budget (--memory-budget)",
                        self.scene.file.display(),
                        memory::human(need),
                        memory::human(self.scene.render.memory_budget)
                    );
                }
                return Ok(());
            }
        }
        let capture = new_capture(&mut self.deferred, &mut self.renderer, wanted)?;
        for &node in &self.probes[p].member_nodes {
            if let Some(g) = self.world.geometry_mut(node) {
                g.uniforms.set("Reflection", capture.cube_map().clone());
            }
        }
        self.probes[p].replace_capture(capture);
        Ok(())
    }

    /// Captures `faces` of probe `p` at the centre of its bubbles, leaving them out.
    fn capture_probe(
        &mut self,
        p: usize,
        faces: &[CubeFace],
        reflect_bubbles: bool,
        stats: &mut FrameStats,
    ) -> Result<(), Error> {
        let far = self.scene.camera.far;
        let probe = &self.probes[p];
        let eye = probe
            .member_nodes
            .iter()
            .map(|&n| self.world.world_position(n))
            .sum::<Vec3>()
            / probe.member_nodes.len() as f32;
        let mut draws = 0;
        // Leave out this probe's bubbles, and bubbles with no complete map to show yet.
        let mut skip: Vec<bool> = (0..self.bubbles.len())
            .map(|i| !self.map_ready.get(i).copied().unwrap_or(false))
            .collect();
        for &m in &probe.members {
            skip[m] = true;
        }
        let texel_angle = std::f32::consts::FRAC_PI_2 / probe.size() as f32;
        let (world, bubbles, sidedness, skip) = (&self.world, &self.bubbles, self.sidedness, &skip);
        let mut drawn = Ok(());
        probe.capture.capture_faces(
            &mut self.deferred,
            &mut self.renderer,
            world,
            (eye, 0.02, far),
            &probe.member_nodes,
            faces,
            self.scene.reflections.capture,
            &mut |r, views| {
                if reflect_bubbles && drawn.is_ok() {
                    match draw_bubbles_except(
                        r,
                        world,
                        bubbles,
                        views,
                        skip,
                        texel_angle,
                        sidedness,
                    ) {
                        Ok(n) => draws += n,
                        Err(e) => drawn = Err(e),
                    }
                }
            },
        )?;
        drawn?;
        for &face in faces {
            self.probes[p].mark_captured(face, self.time, self.frame_index);
        }
        stats.cube_faces += faces.len() as u32;
        stats.bubble_draws += draws;
        Ok(())
    }
}
