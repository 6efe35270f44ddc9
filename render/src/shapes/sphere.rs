//! `sphere { C, R }`.

use super::LocalHits;
use crate::math::{Aabb, Ray, Vec3};

/// Roots closer than this (object space) are ignored (POV-Ray's sphere `DEPTH_TOLERANCE`).
const DEPTH_TOLERANCE: f64 = 1e-6;
const EPSILON: f64 = 1e-10;

#[derive(Clone, Debug)]
pub struct Sphere {
    pub centre: Vec3,
    pub radius: f64,
}

impl Sphere {
    /// Half-chord test as POV-Ray does it: a ray leaving from outside, or one whose
    /// squared half chord is within 1e-10 of zero (tangent), misses.
    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let oc = self.centre - ray.origin;
        let r2 = self.radius * self.radius;
        let oc2 = oc.dot(oc);
        let closest = oc.dot(ray.dir);
        if oc2 >= r2 && closest < EPSILON {
            return;
        }
        let half_chord2 = r2 - oc2 + closest * closest;
        if half_chord2 <= EPSILON {
            return;
        }
        let half = half_chord2.sqrt();
        for t in [closest - half, closest + half] {
            if t > DEPTH_TOLERANCE {
                out.push(t, (ray.at(t) - self.centre) / self.radius.abs());
            }
        }
    }
    pub fn inside(&self, p: Vec3) -> bool {
        let d = p - self.centre;
        d.dot(d) < self.radius * self.radius
    }
    pub fn bounds(&self) -> Aabb {
        let r = Vec3::splat(self.radius.abs());
        Aabb::new(self.centre - r, self.centre + r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hits_front_and_back() {
        let s = Sphere {
            centre: Vec3::ZERO,
            radius: 1.0,
        };
        let mut h = LocalHits::default();
        s.intersect(&Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z), &mut h);
        assert_eq!(h.len, 2);
        assert!((h.t[0] - 4.0).abs() < 1e-12 && (h.t[1] - 6.0).abs() < 1e-12);
        assert!((h.n[0] - -Vec3::Z).length() < 1e-12);
        assert!(s.inside(Vec3::splat(0.5)) && !s.inside(Vec3::X));
    }

    #[test]
    fn tangent_rays_miss() {
        let s = Sphere {
            centre: Vec3::ZERO,
            radius: 10.0,
        };
        let mut h = LocalHits::default();
        s.intersect(&Ray::new(Vec3::new(0.0, 10.0, -50.0), Vec3::Z), &mut h);
        assert_eq!(h.len, 0);
    }
}
