//! Rendering on targets kept from an earlier render (a reflection probe's): a view
//! redoes only the stages its change needs — everything, or the composite alone (which
//! lights it) — and the composite that also writes a probe's lookup maps.

use super::{DeferredRenderer, FrameTargets};
use crate::render::LayeredViews;
use crate::render::{Renderer, Views};
use crate::resources::RenderTarget;
use crate::scene::{NodeId, World};
use crate::Result;

/// Which views of a layered render redo which stage, on targets kept from earlier renders
/// ([`DeferredRenderer::kept_layered_frame`], e.g. one reflection probe's): a view
/// whose geometry is unchanged keeps its G-buffer layer and redoes the composite, which
/// lights it — because its lights changed (re-lit) or because what is drawn after the
/// composite changed (re-composited; the two are told apart for the statistics, at the
/// same cost). Each set should contain the one before.
#[derive(Clone, Copy)]
pub struct LayeredStages<'a> {
    /// Views that redo everything, G-buffer first.
    pub geometry: &'a LayeredViews,
    /// Views whose lights changed (the re-lit ones and `geometry`).
    pub lighting: &'a LayeredViews,
    /// Views composited (all of them).
    pub composite: &'a LayeredViews,
    /// `Some(target)`: the composite writes `target` instead of `out`: the HDR colour
    /// and then a probe's three lookup maps ([`super::LookupMaps`],
    /// `shaders/framework/deferred_composite.fs` with `LOOKUP_MAPS`).
    pub lookup: Option<&'a RenderTarget>,
}

impl DeferredRenderer {
    /// The stages each view needs, on targets kept from earlier renders (`frame`, from
    /// [`DeferredRenderer::kept_layered_frame`]), into `out` (a layered HDR target with
    /// `frame`'s depth). Gives each view the image [`DeferredRenderer::render_scene_layered`]
    /// would, provided what a view skips is unchanged since its last render: its
    /// geometry.
    pub fn render_layered_stages(
        &mut self,
        r: &mut Renderer,
        world: &World,
        stages: LayeredStages,
        exclude: &[NodeId],
        frame: &FrameTargets,
        out: &RenderTarget,
    ) -> Result<()> {
        if !stages.geometry.is_empty() {
            self.gbuffer_pass(r, world, Views::Layered(stages.geometry), exclude, frame)?;
        }
        if !stages.composite.is_empty() {
            let views = Views::Layered(stages.composite);
            let lights = self.visible_lights(world, views, frame.size);
            match stages.lookup {
                Some(lookup) => self.composite_with(r, views, frame, &lights, lookup, true)?,
                None => self.composite_pass(r, views, frame, &lights, out)?,
            }
            self.stats.relit += (stages.lighting.len() - stages.geometry.len()) as u32;
            self.stats.recomposited += (stages.composite.len() - stages.lighting.len()) as u32;
        }
        Ok(())
    }

    /// Renders the lit scene seen from `views` into `out`, whose attachments are the HDR
    /// colour and then a reflection probe's three lookup maps ([`super::LookupMaps`]),
    /// all of the views' size (layered for [`Views::Layered`]): the same image as
    /// [`DeferredRenderer::render_scene`], and the surface its lights lit.
    pub fn render_scene_with_lookup_maps(
        &mut self,
        r: &mut Renderer,
        world: &World,
        views: Views,
        exclude: &[NodeId],
        out: &RenderTarget,
    ) -> Result<()> {
        let frame = match views {
            Views::One(_) => self.frame(out.width(), out.height())?,
            Views::Layered(_) => self.layered_frame(out.width(), out.height())?,
        };
        self.gbuffer_pass(r, world, views, exclude, &frame)?;
        let lights = self.visible_lights(world, views, frame.size);
        self.composite_with(r, views, &frame, &lights, out, true)
    }
}
