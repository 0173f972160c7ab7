//! How the light pass draws its lights: in batches, each one rectangle a view that one
//! draw shades with every light of the batch in a loop, so a pixel reads the G-buffer
//! and writes the accumulation once for all the lights that reach it, not once a light.
//!
//! One view is cut into tiles of [`TILE`] pixels; each tile gets the lights whose
//! rectangle overlaps it, runs of tiles in a row with the same lights are one draw, and
//! a tile no light reaches is not drawn. A layered draw (a cube capture's six views in
//! one pass) shares its uniforms between views, so there a batch is the lights in order,
//! each view's rectangle the union of theirs. A batch holds at most [`MAX_LIGHTS`] (the
//! shader's array); more lights are more batches, added by the blend.

use super::light_culling::VisibleLight;

/// The most lights one draw shades: also the length of `deferred_light.fs`'s arrays
/// (its `MAX_LIGHTS`, defined from this when the program is built).
pub const MAX_LIGHTS: usize = 16;

/// The side of a tile, in pixels. The light pass's GPU time on the bench's busy scene
/// (10 lights, 320×180, llvmpipe): 16 px 9.1–9.7 ms (a draw's overhead), 32 px 5.9,
/// 64 px 5.7–5.9, one tile the screen 7.2–9.2; a draw a light, before: 15.3.
pub const TILE: i32 = 64;

/// A pixel rectangle `(x, y, width, height)`.
pub type Rect = (i32, i32, i32, i32);

/// One draw of the light pass: `lights` (indices into the visible lights) over `rects`
/// (the views it touches, each with its rectangle).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LightBatch {
    pub lights: Vec<usize>,
    pub rects: Vec<(usize, Rect)>,
}

/// The batches for one view of `size` pixels (every light's rectangle is its first).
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
            if run.is_none() && !here.is_empty() {
                run = Some((x, here));
            }
        }
        if let Some((x0, l)) = run {
            push_chunks(&mut batches, &l, &[(0, (x0, ty, w - x0, th))]);
        }
    }
    batches
}

/// The batches for a layered draw: the lights in order, [`MAX_LIGHTS`] at a time, each
/// view's rectangle the union of the rectangles of the batch's lights there.
pub fn layered(lights: &[VisibleLight]) -> Vec<LightBatch> {
    let mut batches = Vec::new();
    let indices: Vec<usize> = (0..lights.len()).collect();
    for chunk in indices.chunks(MAX_LIGHTS) {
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
        });
    }
    batches
}

fn push_chunks(batches: &mut Vec<LightBatch>, lights: &[usize], rects: &[(usize, Rect)]) {
    for chunk in lights.chunks(MAX_LIGHTS) {
        batches.push(LightBatch {
            lights: chunk.to_vec(),
            rects: rects.to_vec(),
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

    /// Every pixel of the screen, the lights whose rectangle holds it, by the batches.
    fn coverage(batches: &[LightBatch], size: (u32, u32)) -> Vec<Vec<usize>> {
        let mut seen = vec![Vec::new(); (size.0 * size.1) as usize];
        for b in batches {
            let (_, (x, y, w, h)) = b.rects[0];
            for py in y..y + h {
                for px in x..x + w {
                    seen[(py as u32 * size.0 + px as u32) as usize].extend(&b.lights);
                }
            }
        }
        for s in &mut seen {
            s.sort();
        }
        seen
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
        let seen = coverage(&batches, size);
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
    fn no_light_no_draw_and_many_lights_are_split_into_batches() {
        assert!(tiles_of(&[], (64, 64)).is_empty());
        let many: Vec<Rect> = vec![(0, 0, 8, 8); MAX_LIGHTS + 3];
        let batches = tiles_of(&many, (64, 64));
        assert_eq!(batches.len(), 2);
        assert_eq!(batches[0].lights.len(), MAX_LIGHTS);
        assert_eq!(batches[1].lights.len(), 3);
        assert_eq!(batches[0].rects, vec![(0, (0, 0, TILE, TILE))]);
    }
}
