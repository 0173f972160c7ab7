//! Back-to-front order of the bubbles (report §2.1: alpha blending does not commute, so
//! translucent bubbles must be drawn from the furthest to the nearest).
//!
//! The key is the *power distance* of the eye to each sphere, `|c − e|² − r²` (the
//! squared length of a tangent from the eye). For disjoint spheres with the eye outside
//! them it orders them exactly: if sphere A hides part of sphere B, A's power distance
//! is smaller. Sorting by centre distance alone fails for a large far bubble next to a
//! small near one. The sort is stable and NaN-safe (`total_cmp`), so equal keys keep
//! their order from frame to frame and nothing flickers.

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
