//! Back-to-front order of the bubbles (report §2.1: alpha blending does not commute, so
//! translucent bubbles must be drawn from the furthest to the nearest).
//!
//! The key is the *power distance* of the eye to each sphere, `|c − e|² − r²` (the
//! squared length of a tangent from the eye). For disjoint spheres with the eye outside
//! them it orders them exactly: if sphere A hides part of sphere B, A's power distance
//! is smaller. Sorting by centre distance alone fails for a large far bubble next to a
//! small near one. The sort is stable and NaN-safe (`total_cmp`), so equal keys keep
//! their order from frame to frame and nothing flickers.
//!
//! Intersecting bubbles: each bubble is drawn whole, so no order is right everywhere.
//! Power distance orders two intersecting spheres by the side of their *radical plane*
//! (the plane through the circle where they meet) the eye is on: the sphere on the eye's
//! side is drawn last. That is exact for the parts outside the lens where they overlap,
//! and the order changes only when the eye crosses the plane — continuously, without
//! flicker.

use glam::Vec3;

/// The power distance of `eye` to the sphere (`center`, `radius`).
pub fn power_distance(eye: Vec3, center: Vec3, radius: f32) -> f32 {
    (center - eye).length_squared() - radius * radius
}

/// Indices of `spheres` from the furthest to the nearest as seen from `eye`.
pub fn back_to_front(eye: Vec3, spheres: &[(Vec3, f32)]) -> Vec<usize> {
    // A NaN key (bad input) becomes +∞: drawn first, so whatever is valid covers it.
    let keys: Vec<f32> = spheres
        .iter()
        .map(|&(c, r)| power_distance(eye, c, r))
        .map(|k| if k.is_nan() { f32::INFINITY } else { k })
        .collect();
    let mut order: Vec<usize> = (0..spheres.len()).collect();
    order.sort_by(|&a, &b| keys[b].total_cmp(&keys[a]));
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_bubble_just_behind_a_big_ones_rim_is_drawn_first() {
        // A big bubble, and a small one just behind its silhouette: partly hidden by
        // the big one, yet with its centre nearer the eye than the big one's centre.
        let eye = Vec3::ZERO;
        let big = (Vec3::new(0.0, 0.0, -10.0), 6.0f32);
        let dir = Vec3::new(36f32.to_radians().sin(), 0.0, -36f32.to_radians().cos());
        // Where the ray along `dir` leaves the big sphere.
        let b = dir.dot(big.0);
        let exit = b + (b * b - big.0.length_squared() + big.1 * big.1).sqrt();
        let centre = dir * (exit + 0.3);
        let radius = 0.5 * ((centre - big.0).length() - big.1);
        let small = (centre, radius);
        assert!(radius > 0.0, "disjoint");
        assert!(
            centre.length() < big.0.length(),
            "centre order would draw the big one first"
        );
        assert_eq!(
            back_to_front(eye, &[big, small]),
            vec![1, 0],
            "power order draws the hidden small one first"
        );
    }

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }
    }

    /// The nearest hit of the ray `eye + t·dir` with a sphere, if any.
    fn hit(eye: Vec3, dir: Vec3, (c, r): (Vec3, f32)) -> Option<f32> {
        let b = dir.dot(c - eye);
        let disc = b * b - (c - eye).length_squared() + r * r;
        (disc >= 0.0).then(|| b - disc.sqrt())
    }

    /// Brute force: does `a` hide part of `b` from `eye`? Cast rays through the region
    /// where their discs overlap on screen.
    fn hides(eye: Vec3, a: (Vec3, f32), b: (Vec3, f32)) -> bool {
        let (da, db) = ((a.0 - eye).normalize(), (b.0 - eye).normalize());
        (0..=512).any(|k| {
            let dir = da.lerp(db, k as f32 / 512.0).normalize();
            matches!((hit(eye, dir, a), hit(eye, dir, b)), (Some(ta), Some(tb)) if ta < tb)
        })
    }

    fn violations(eye: Vec3, spheres: &[(Vec3, f32)], order: &[usize]) -> usize {
        let rank: Vec<usize> = {
            let mut r = vec![0; order.len()];
            for (pos, &i) in order.iter().enumerate() {
                r[i] = pos;
            }
            r
        };
        let mut bad = 0;
        for i in 0..spheres.len() {
            for j in 0..spheres.len() {
                // If i hides j, j must be drawn before i.
                if i != j && hides(eye, spheres[i], spheres[j]) && rank[j] > rank[i] {
                    bad += 1;
                }
            }
        }
        bad
    }

    #[test]
    fn exact_for_disjoint_spheres_against_brute_force_visibility() {
        let mut rng = Rng(0x1234_5678_9abc_def1);
        let (mut ours, mut by_centre, mut layouts) = (0, 0, 0);
        while layouts < 300 {
            // Adversarial: a big sphere with a small one just behind its rim (where centre
            // distance fails), then more big and small spheres crowded in front of the eye.
            let big = (
                Vec3::new(
                    rng.next() * 4.0 - 2.0,
                    rng.next() * 4.0 - 2.0,
                    -8.0 - rng.next() * 6.0,
                ),
                2.0 + 3.0 * rng.next(),
            );
            let angle = (big.1 / big.0.length()).asin() * (0.9 + 0.08 * rng.next());
            let axis = big.0.normalize();
            let side = axis.cross(Vec3::Y).normalize();
            let dir = (axis * angle.cos() + side * angle.sin()).normalize();
            let b = dir.dot(big.0);
            let exit = b
                + (b * b - big.0.length_squared() + big.1 * big.1)
                    .max(0.0)
                    .sqrt();
            let centre = dir * (exit + 0.05 + 0.3 * rng.next());
            let small = (centre, 0.45 * ((centre - big.0).length() - big.1));
            let mut spheres: Vec<(Vec3, f32)> = vec![big];
            if small.1 > 0.01 {
                spheres.push(small);
            }
            for _ in 0..12 {
                let big = rng.next() < 0.25;
                let r = if big {
                    1.0 + 3.0 * rng.next()
                } else {
                    0.05 + 0.4 * rng.next()
                };
                let c = Vec3::new(
                    rng.next() * 12.0 - 6.0,
                    rng.next() * 12.0 - 6.0,
                    -2.0 - rng.next() * 14.0,
                );
                if spheres.iter().all(|&(o, ro)| (o - c).length() > ro + r) && c.length() > r {
                    spheres.push((c, r));
                }
            }
            layouts += 1;
            let eye = Vec3::ZERO;
            ours += violations(eye, &spheres, &back_to_front(eye, &spheres));
            let mut centre: Vec<usize> = (0..spheres.len()).collect();
            centre.sort_by(|&a, &b| spheres[b].0.length().total_cmp(&spheres[a].0.length()));
            by_centre += violations(eye, &spheres, &centre);
        }
        println!("stress ordering: {layouts} adversarial layouts, power distance {ours} mis-ordered pairs, centre distance {by_centre}");
        assert_eq!(ours, 0, "power distance mis-ordered {ours} occluding pairs");
        assert!(
            by_centre > 0,
            "the layouts are adversarial: centre distance fails {by_centre} times"
        );
    }

    #[test]
    fn intersecting_spheres_are_ordered_by_the_radical_plane() {
        let mut rng = Rng(42);
        for _ in 0..1000 {
            let a = (
                Vec3::new(rng.next(), rng.next(), rng.next()) * 4.0,
                0.5 + rng.next(),
            );
            let b = (
                a.0 + Vec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5).normalize()
                    * a.1,
                0.5 + rng.next(),
            );
            let eye = Vec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * 30.0;
            // The radical plane n·x = k with n = 2(b − a); the eye is on a's side when
            // n·eye < k.
            let n = 2.0 * (b.0 - a.0);
            let k = b.0.length_squared() - b.1 * b.1 - a.0.length_squared() + a.1 * a.1;
            let side = n.dot(eye) - k;
            if side.abs() < 1e-2 {
                continue;
            }
            let order = back_to_front(eye, &[a, b]);
            let a_last = order == vec![1, 0];
            assert_eq!(
                a_last,
                side < 0.0,
                "the sphere on the eye's side of the radical plane is drawn last"
            );
        }
    }

    #[test]
    fn stable_and_nan_safe() {
        let eye = Vec3::ZERO;
        let s = [(Vec3::new(0.0, 0.0, -3.0), 1.0); 4];
        assert_eq!(back_to_front(eye, &s), vec![0, 1, 2, 3]);
        let with_nan = [
            (Vec3::new(0.0, 0.0, -3.0), 1.0),
            (Vec3::splat(f32::NAN), 1.0),
            (Vec3::new(0.0, 0.0, -9.0), 1.0),
        ];
        assert_eq!(back_to_front(eye, &with_nan), vec![1, 2, 0]);
    }
}
