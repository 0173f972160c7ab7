//! The physical mode's inputs that change with time: each bubble's film (its profile,
//! how far it has drained, where its swirls have turned to), its shape's standing waves
//! (`physics/shape_modes.rs`) and the lights whose glints the films reflect. Set every frame whatever the mode, so switching mode needs nothing.

use super::*;

/// Lights a bubble glints with, at most (the shader's `MAX_GLINTS`).
pub const MAX_GLINTS: usize = 8;

/// Solid angle of the sky's sun disc (`shaders/framework/common/sky.glsl`: cos > 0.9997, about
/// 1.4° across), steradians: the sun's irradiance is its radiance times this.
const SUN_SOLID_ANGLE: f32 = 2.0 * std::f32::consts::PI * (1.0 - 0.999_72);

impl BubblesApp {
    /// Sets each bubble's film uniforms for `time`.
    pub(super) fn place_films(&mut self, time: f64) {
        let modal = self.bubbles.mode == RenderMode::Physical;
        for b in &self.bubbles.list {
            let f = b.settings.film;
            let turns = f.swirl_turns(time, b.settings.seed);
            if let Some(g) = self.stage.world.geometry_mut(b.node) {
                // The shape is a soap bubble's in this mode (wobble.glsl's ModalShape).
                g.uniforms
                    .set("ModalShape", modal)
                    .set("ShapeModes", b.shape_waves(time).to_vec());
                g.uniforms
                    .set("FilmTopNm", f.top_nm)
                    .set("FilmBottomNm", f.bottom_nm)
                    .set("FilmSwirl", f.swirl)
                    .set("FilmThinning", f.thinning(time))
                    .set("SwirlTurns", glam::Vec4::from_array(turns));
            }
        }
    }

    /// Picks the lights the films glint with: the sun, and the `MAX_GLINTS` lamps
    /// brightest at the bubbles' centre (positions are eye-relative, as everything the
    /// GPU sees).
    pub(super) fn place_glints(&mut self) {
        let centres: Vec<Vec3> = self
            .bubbles
            .list
            .iter()
            .map(|b| self.stage.world.world_position(b.node))
            .collect();
        let middle = centres.iter().copied().sum::<Vec3>() / centres.len().max(1) as f32;
        let mut lamps: Vec<(f32, Vec3, Vec3, f32)> = self
            .stage
            .world
            .lights()
            .map(|(_, l, at)| {
                let reach = l.intensity * l.attenuation((at - middle).length());
                (reach, at, l.color * l.intensity, l.radius)
            })
            .filter(|l| l.0 > 0.0)
            .collect();
        lamps.sort_by(|a, b| b.0.total_cmp(&a.0));
        lamps.truncate(MAX_GLINTS);
        let p = &self.bubbles.program;
        let sky = &self.gpu.deferred.sky;
        p.set_uniform("SunDirection", sky.sun_direction.normalize());
        p.set_uniform("SunIrradiance", sky.sun_color * SUN_SOLID_ANGLE);
        p.set_uniform("GlintCount", lamps.len() as i32);
        // Arrays are always full length (unused entries are never read).
        let pad = |f: fn(&(f32, Vec3, Vec3, f32)) -> Vec3| {
            let mut v: Vec<Vec3> = lamps.iter().map(f).collect();
            v.resize(MAX_GLINTS, Vec3::ZERO);
            v
        };
        p.set_uniform("GlintPosition", pad(|l| l.1));
        p.set_uniform("GlintIntensity", pad(|l| l.2));
        let mut radii: Vec<f32> = lamps.iter().map(|l| l.3).collect();
        radii.resize(MAX_GLINTS, 1.0);
        p.set_uniform("GlintRadius", radii);
    }
}
