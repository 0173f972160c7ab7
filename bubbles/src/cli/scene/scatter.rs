//! `[bubbles]`: many bubbles without listing each — a count, a seed, a box to put them
//! in and a range of radii. The bench's seeded scene is one such scatter.
//!
//! Each bubble's centre and radius come from a hash of its index and the seed, so a
//! scene is the same on every run and machine, and adding bubbles keeps the first ones
//! where they were. The other fields are the `[[bubble]]` defaults; noise seeds follow
//! the listed bubbles' (the n-th scattered bubble after k listed ones has seed k + n).

use super::BubbleSettings;
use glam::Vec3;

/// How `[bubbles]` places its bubbles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scatter {
    /// How many.
    pub count: u32,
    /// The hash's seed: another seed, another arrangement.
    pub seed: u32,
    /// The box the centres lie in (its corners, min then max).
    pub region: [Vec3; 2],
    /// The radii, uniformly between these.
    pub radius: [f32; 2],
}

impl Scatter {
    /// The bench's box: the middle of the courtyard, clear of its walls and floor.
    pub const COURTYARD: [Vec3; 2] = [Vec3::new(-3.5, 0.6, -3.0), Vec3::new(3.5, 3.4, 3.0)];
    /// The bench's radii at 16 bubbles.
    pub const RADII: [f32; 2] = [0.25, 0.8];

    /// The bubbles, the first with noise seed `first_seed`.
    pub fn bubbles(&self, first_seed: u32) -> Vec<BubbleSettings> {
        let [lo, hi] = self.region;
        let k = |c: u64| c ^ ((self.seed as u64) << 8);
        (0..self.count as usize)
            .map(|i| {
                let u = Vec3::new(unit(i, k(1)), unit(i, k(2)), unit(i, k(3)));
                let [r0, r1] = self.radius;
                BubbleSettings::at(
                    lo + u * (hi - lo),
                    r0 + (r1 - r0) * unit(i, k(4)),
                    first_seed.wrapping_add(i as u32),
                )
            })
            .collect()
    }
}

/// A well-mixed hash of (index, key) to [0, 1).
fn unit(i: usize, k: u64) -> f32 {
    let mut x =
        (i as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ k.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x ^= x >> 31;
    x = x.wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^= x >> 29;
    (x >> 40) as f32 / (1u64 << 24) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scatter(count: u32, seed: u32) -> Scatter {
        Scatter {
            count,
            seed,
            region: Scatter::COURTYARD,
            radius: [0.1, 0.3],
        }
    }

    #[test]
    fn bubbles_lie_in_the_box_at_radii_in_the_range() {
        let list = scatter(500, 3).bubbles(2);
        assert_eq!(list.len(), 500);
        let [lo, hi] = Scatter::COURTYARD;
        for (i, b) in list.iter().enumerate() {
            assert!(
                b.center.cmpge(lo).all() && b.center.cmple(hi).all(),
                "{:?}",
                b.center
            );
            assert!((0.1..=0.3).contains(&b.radius), "{}", b.radius);
            assert_eq!(b.seed, 2 + i as u32);
        }
        // Spread over the box, not bunched: every eighth of it holds some.
        let mut octants = [0; 8];
        for b in &list {
            let m = (b.center - lo) / (hi - lo);
            let o = (m.x > 0.5) as usize + 2 * (m.y > 0.5) as usize + 4 * (m.z > 0.5) as usize;
            octants[o] += 1;
        }
        assert!(octants.iter().all(|&n| n > 30), "{octants:?}");
    }

    #[test]
    fn the_same_seed_gives_the_same_bubbles_and_more_keep_the_first() {
        let a = scatter(40, 7).bubbles(0);
        assert_eq!(a, scatter(40, 7).bubbles(0));
        assert_eq!(a[..], scatter(60, 7).bubbles(0)[..40]);
        let other = scatter(40, 8).bubbles(0);
        assert!(a.iter().zip(&other).all(|(p, q)| p.center != q.center));
    }
}
