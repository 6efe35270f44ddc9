//! `plane { N, d }`: the surface `N·P = d` with unit N; inside is the side opposite N.

use super::LocalHits;
use crate::math::{Ray, Vec3};

const DEPTH_TOLERANCE: f64 = 1e-6;

#[derive(Clone, Debug)]
pub struct Plane {
    pub normal: Vec3,
    pub distance: f64,
}

impl Plane {
    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let nd = self.normal.dot(ray.dir);
        if nd.abs() < 1e-10 {
            return;
        }
        let t = (self.distance - self.normal.dot(ray.origin)) / nd;
        if t > DEPTH_TOLERANCE {
            out.push(t, self.normal);
        }
    }
    /// False when [`Plane::intersect`] finds no hit because the ray runs along or away
    /// from the plane (the same arithmetic, so the answer agrees with it exactly).
    #[inline]
    pub fn may_hit(&self, ray: &Ray) -> bool {
        let nd = self.normal.dot(ray.dir);
        let towards = self.distance - self.normal.dot(ray.origin);
        nd.abs() >= 1e-10 && ((towards > 0.0 && nd > 0.0) || (towards < 0.0 && nd < 0.0))
    }
    pub fn inside(&self, p: Vec3) -> bool {
        self.normal.dot(p) - self.distance < 1e-10
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plane_at_distance_along_normal() {
        let p = Plane {
            normal: Vec3::Y,
            distance: 1.0,
        };
        let mut h = LocalHits::default();
        p.intersect(&Ray::new(Vec3::new(0.0, 5.0, 0.0), -Vec3::Y), &mut h);
        assert_eq!(h.len, 1);
        assert!((h.t[0] - 4.0).abs() < 1e-12);
        assert!(p.inside(Vec3::ZERO) && !p.inside(Vec3::new(0.0, 2.0, 0.0)));
    }
}
