//! `box { A, B }` with corners sorted per axis; the boundary counts as inside.

use super::LocalHits;
use crate::math::{Aabb, Ray, Vec3};
use lang::math::Transform;

const DEPTH_TOLERANCE: f64 = 1e-6;

#[derive(Clone, Debug)]
pub struct BoxShape {
    pub min: Vec3,
    pub max: Vec3,
}

fn axis_normal(axis: usize, sign: f64) -> Vec3 {
    match axis {
        0 => Vec3::new(sign, 0.0, 0.0),
        1 => Vec3::new(0.0, sign, 0.0),
        _ => Vec3::new(0.0, 0.0, sign),
    }
}

impl BoxShape {
    /// Moves the corners by `t` when it only scales and translates, and says whether it
    /// did. POV-Ray keeps such a box's corners in world space (a transform appears only
    /// with the first rotation or shear), so boxes whose faces meet compute the very same
    /// distances to them and the first one listed wins, without speckles.
    pub fn absorb(&mut self, t: &Transform) -> bool {
        let m = &t.m;
        let sheared = (0..3).any(|i| (0..3).any(|j| i != j && m[i][j] != 0.0));
        if sheared || (0..3).any(|i| m[i][3] != 0.0) || m[3][3] != 1.0 {
            return false;
        }
        let (a, b) = (t.point(self.min), t.point(self.max));
        self.min = a.min(b);
        self.max = a.max(b);
        true
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let mut t_near = f64::NEG_INFINITY;
        let mut t_far = f64::INFINITY;
        let (mut n_near, mut n_far) = (Vec3::ZERO, Vec3::ZERO);
        for a in 0..3 {
            let (o, d) = (ray.origin[a], ray.dir[a]);
            if d.abs() < 1e-10 {
                if o < self.min[a] || o > self.max[a] {
                    return;
                }
                continue;
            }
            let (mut t0, mut t1) = ((self.min[a] - o) / d, (self.max[a] - o) / d);
            let (mut s0, mut s1) = (-1.0, 1.0);
            if t0 > t1 {
                std::mem::swap(&mut t0, &mut t1);
                std::mem::swap(&mut s0, &mut s1);
            }
            if t0 > t_near {
                t_near = t0;
                n_near = axis_normal(a, s0);
            }
            if t1 < t_far {
                t_far = t1;
                n_far = axis_normal(a, s1);
            }
            if t_near > t_far {
                return;
            }
        }
        if t_near > DEPTH_TOLERANCE {
            out.push(t_near, n_near);
        }
        if t_far > DEPTH_TOLERANCE {
            out.push(t_far, n_far);
        }
    }
    pub fn inside(&self, p: Vec3) -> bool {
        Aabb::new(self.min, self.max).contains(p)
    }
    pub fn bounds(&self) -> Aabb {
        Aabb::new(self.min, self.max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_and_translations_move_the_corners_rotations_do_not() {
        let unit = || BoxShape {
            min: Vec3::splat(-1.0),
            max: Vec3::splat(1.0),
        };
        let mut b = unit();
        let t = Transform::scale(Vec3::new(8.0, -0.25, 8.0))
            .then(&Transform::translate(-0.25 * Vec3::Y));
        assert!(b.absorb(&t));
        assert_eq!(b.min, Vec3::new(-8.0, -0.5, -8.0));
        assert_eq!(b.max, Vec3::new(8.0, 0.0, 8.0));
        let mut r = unit();
        assert!(!r.absorb(&Transform::rotate(Vec3::new(0.0, 30.0, 0.0))));
        assert_eq!(r.max, Vec3::splat(1.0));
    }

    #[test]
    fn enters_and_leaves_through_faces() {
        let b = BoxShape {
            min: Vec3::splat(-1.0),
            max: Vec3::splat(1.0),
        };
        let mut h = LocalHits::default();
        b.intersect(&Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z), &mut h);
        assert_eq!(h.len, 2);
        assert_eq!((h.t[0], h.n[0]), (4.0, -Vec3::Z));
        assert_eq!((h.t[1], h.n[1]), (6.0, Vec3::Z));
        assert!(b.inside(Vec3::X));
    }
}
