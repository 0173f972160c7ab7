//! How the deferred composite draws its lights: by rectangles, each drawn with the
//! lights that reach it, summed in the shader, so a pixel reads the G-buffer and writes
//! its colour once for its whole shading, not once a light (or once for the lights and
//! again for the composite: the light pass that came before, docs/notebook.md).
//!
//! One view is cut into tiles of [`TILE`] pixels; each tile gets the lights whose
//! rectangle overlaps it, and runs of tiles in a row with the same lights are one draw.
//! Every tile is drawn, lit or not: the composite covers the view. A layered draw (a
//! cube capture's six views in one pass) shares its uniforms between views, so there
//! the first batch is the first lights over every whole view. A draw holds at most
//! [`MAX_LIGHTS`] (the shader's arrays); the lights beyond are further batches over the
//! same rectangles (a layered draw's: the union of theirs in each view) that only add
//! their light, by the blend.

use super::light_culling::VisibleLight;

/// The most lights one draw shades: also the length of `common/point_lights.glsl`'s
/// arrays (its `MAX_LIGHTS`, defined from this when the program is built).
pub const MAX_LIGHTS: usize = 16;

/// The side of a tile, in pixels. The light pass's GPU time on the bench's busy scene
/// (10 lights, 320×180, llvmpipe): 16 px 9.1–9.7 ms (a draw's overhead), 32 px 5.9,
/// 64 px 5.7–5.9, one tile the screen 7.2–9.2; a draw a light, before: 15.3.
pub const TILE: i32 = 64;

/// A pixel rectangle `(x, y, width, height)`.
pub type Rect = (i32, i32, i32, i32);

/// One draw of the composite: `lights` (indices into the visible lights) over `rects`
/// (the views it touches, each with its rectangle). `adds`: the draw only adds these
/// lights to what an earlier batch over the same pixels composited.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LightBatch {
    pub lights: Vec<usize>,
    pub rects: Vec<(usize, Rect)>,
    pub adds: bool,
}

/// The batches for one view of `size` pixels (every light's rectangle is its first),
/// covering the view.
pub fn tiled(lights: &[VisibleLight], size: (u32, u32)) -> Vec<LightBatch> {
    let rects: Vec<Rect> = lights.iter().map(|l| l.rects[0].1).collect();
    tiles_of(&rects, size)
}

/// [`tiled`] on the lights' rectangles alone.
fn tiles_of(rects: &[Rect], size: (u32, u32)) -> Vec<LightBatch> {
    let (w, h) = (size.0 as i32, size.1 as i32);
    let mut batches = Vec::new();
    for ty in (0..h).step_by(TILE as usize) {
        let th = TILE.min(h - ty);
        // The current run of tiles with the same lights: its first x and its lights.
        let mut run: Option<(i32, Vec<usize>)> = None;
        for x in (0..w).step_by(TILE as usize) {
            let tile = (x, ty, TILE.min(w - x), th);
            let here: Vec<usize> = (0..rects.len())
                .filter(|&i| overlaps(rects[i], tile))
                .collect();
            if run.as_ref().is_some_and(|(_, l)| *l != here) {
                let (x0, l) = run.take().expect("a run");
                push_chunks(&mut batches, &l, &[(0, (x0, ty, x - x0, th))]);
            }
            if run.is_none() {
                run = Some((x, here));
            }
        }
        if let Some((x0, l)) = run {
            push_chunks(&mut batches, &l, &[(0, (x0, ty, w - x0, th))]);
        }
    }
    batches
}

/// The batches for a layered draw of `views` views of `size` pixels: the first
/// [`MAX_LIGHTS`] lights over every whole view, then the rest in order, each view's
/// rectangle the union of the rectangles of the batch's lights there.
pub fn layered(lights: &[VisibleLight], views: usize, size: (u32, u32)) -> Vec<LightBatch> {
    let whole = (0, 0, size.0 as i32, size.1 as i32);
    let first = lights.len().min(MAX_LIGHTS);
    let mut batches = vec![LightBatch {
        lights: (0..first).collect(),
        rects: (0..views).map(|v| (v, whole)).collect(),
        adds: false,
    }];
    let rest: Vec<usize> = (first..lights.len()).collect();
    for chunk in rest.chunks(MAX_LIGHTS) {
        let mut rects: Vec<(usize, Rect)> = Vec::new();
        for &i in chunk {
            for &(view, rect) in &lights[i].rects {
                match rects.iter_mut().find(|(v, _)| *v == view) {
                    Some((_, r)) => *r = union(*r, rect),
                    None => rects.push((view, rect)),
                }
            }
        }
        rects.sort_by_key(|&(v, _)| v);
        batches.push(LightBatch {
            lights: chunk.to_vec(),
            rects,
            adds: true,
        });
    }
    batches
}

/// One batch over `rects` for the first [`MAX_LIGHTS`] of `lights` (none: unlit), and
/// one that adds each further [`MAX_LIGHTS`].
fn push_chunks(batches: &mut Vec<LightBatch>, lights: &[usize], rects: &[(usize, Rect)]) {
    let first = lights.len().min(MAX_LIGHTS);
    batches.push(LightBatch {
        lights: lights[..first].to_vec(),
        rects: rects.to_vec(),
        adds: false,
    });
    for chunk in lights[first..].chunks(MAX_LIGHTS) {
        batches.push(LightBatch {
            lights: chunk.to_vec(),
            rects: rects.to_vec(),
            adds: true,
        });
    }
}

fn overlaps(a: Rect, b: Rect) -> bool {
    a.0 < b.0 + b.2 && b.0 < a.0 + a.2 && a.1 < b.1 + b.3 && b.1 < a.1 + a.3
}

fn union(a: Rect, b: Rect) -> Rect {
    let (x0, y0) = (a.0.min(b.0), a.1.min(b.1));
    let (x1, y1) = ((a.0 + a.2).max(b.0 + b.2), (a.1 + a.3).max(b.1 + b.3));
    (x0, y0, x1 - x0, y1 - y0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pixel of the screen, the lights whose rectangle holds it, by the batches,
    /// and how many composite draws (batches that do not only add) cover it.
    fn coverage(batches: &[LightBatch], size: (u32, u32)) -> (Vec<Vec<usize>>, Vec<u32>) {
        let mut seen = vec![Vec::new(); (size.0 * size.1) as usize];
        let mut composited = vec![0; seen.len()];
        for b in batches {
            let (_, (x, y, w, h)) = b.rects[0];
            for py in y..y + h {
                for px in x..x + w {
                    let i = (py as u32 * size.0 + px as u32) as usize;
                    seen[i].extend(&b.lights);
                    composited[i] += !b.adds as u32;
                }
            }
        }
        for s in &mut seen {
            s.sort();
        }
        (seen, composited)
    }

    #[test]
    fn each_pixel_is_shaded_once_by_every_light_whose_rectangle_holds_it() {
        let size = (100, 70);
        let rects = [
            (0, 0, 100, 70),
            (10, 5, 20, 20),
            (60, 40, 40, 30),
            (33, 33, 1, 1),
        ];
        let batches = tiles_of(&rects, size);
        let (seen, composited) = coverage(&batches, size);
        assert!(
            composited.iter().all(|&c| c == 1),
            "a pixel composited twice or never"
        );
        for py in 0..70 {
            for px in 0..100 {
                let held: Vec<usize> = (0..rects.len())
                    .filter(|&i| overlaps(rects[i], (px, py, 1, 1)))
                    .collect();
                let got = &seen[(py * 100 + px) as usize];
                // A pixel gets every light that holds it, once; it may get a light whose
                // rectangle only shares its tile (the shader's range test zeroes it).
                assert!(held.iter().all(|i| got.contains(i)), "({px},{py})");
                let mut unique = got.clone();
                unique.dedup();
                assert_eq!(&unique, got, "({px},{py}) shaded twice by a light");
            }
        }
        // The full-screen light alone: one draw a tile row, not one a tile.
        let one = tiles_of(&[(0, 0, 100, 70)], size);
        assert_eq!(one.len(), 70_usize.div_ceil(TILE as usize));
    }

    #[test]
    fn no_light_one_unlit_draw_and_many_lights_are_split_into_batches() {
        let unlit = tiles_of(&[], (100, 64));
        assert_eq!(unlit.len(), 1);
        assert!(unlit[0].lights.is_empty() && !unlit[0].adds);
        assert_eq!(unlit[0].rects, vec![(0, (0, 0, 100, 64))]);
        let many: Vec<Rect> = vec![(0, 0, 8, 8); MAX_LIGHTS + 3];
        let batches = tiles_of(&many, (64, 64));
        assert_eq!(batches.len(), 2);
        assert_eq!(batches[0].lights.len(), MAX_LIGHTS);
        assert!(!batches[0].adds && batches[1].adds);
        assert_eq!(batches[1].lights.len(), 3);
        assert_eq!(batches[0].rects, vec![(0, (0, 0, TILE, TILE))]);
    }

    #[test]
    fn a_layered_draw_composites_every_whole_view_once() {
        let light = |views: &[usize]| VisibleLight {
            position: glam::Vec3::ZERO,
            light: crate::scene::Light::default(),
            rects: views.iter().map(|&v| (v, (v as i32, 2, 5, 5))).collect(),
        };
        let lights: Vec<VisibleLight> = (0..MAX_LIGHTS + 2).map(|i| light(&[i % 3])).collect();
        let batches = layered(&lights, 6, (32, 32));
        assert_eq!(batches.len(), 2);
        assert!(!batches[0].adds);
        assert_eq!(batches[0].lights, (0..MAX_LIGHTS).collect::<Vec<_>>());
        assert_eq!(
            batches[0].rects,
            (0..6).map(|v| (v, (0, 0, 32, 32))).collect::<Vec<_>>()
        );
        // The two lights beyond one draw: views 1 and 2 (lights 16 and 17), their rectangles.
        assert!(batches[1].adds);
        assert_eq!(batches[1].rects, vec![(1, (1, 2, 5, 5)), (2, (2, 2, 5, 5))]);
        assert_eq!(layered(&[], 6, (8, 8))[0].rects.len(), 6);
    }
}
