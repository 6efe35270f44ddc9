//! `disc { C, N, R [, H] }`: a flat annulus; its inside is the half-space behind it.

use super::{frame, LocalHits};
use crate::math::{Aabb, Ray, Vec3};

const DEPTH_TOLERANCE: f64 = 1e-6;

#[derive(Clone, Debug)]
pub struct Disc {
    centre: Vec3,
    normal: Vec3,
    radius2: f64,
    hole2: f64,
    radius: f64,
}

impl Disc {
    pub fn new(centre: Vec3, normal: Vec3, radius: f64, hole: f64) -> Disc {
        Disc {
            centre,
            normal: normal.normalize(),
            radius2: radius * radius,
            hole2: hole * hole,
            radius: radius.abs(),
        }
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let nd = self.normal.dot(ray.dir);
        if nd.abs() < 1e-10 {
            return;
        }
        let t = (self.centre - ray.origin).dot(self.normal) / nd;
        if t <= DEPTH_TOLERANCE {
            return;
        }
        let d = ray.at(t) - self.centre;
        let r2 = d.dot(d);
        if r2 <= self.radius2 && r2 >= self.hole2 {
            out.push(t, self.normal);
        }
    }
    pub fn inside(&self, p: Vec3) -> bool {
        (p - self.centre).dot(self.normal) < 0.0
    }
    pub fn bounds(&self) -> Aabb {
        let (u, v, _) = frame(self.normal);
        let ext = (u.abs() + v.abs()) * self.radius;
        Aabb::new(self.centre - ext, self.centre + ext)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn annulus() {
        let d = Disc::new(Vec3::ZERO, Vec3::Y, 2.0, 1.0);
        let mut h = LocalHits::default();
        d.intersect(&Ray::new(Vec3::new(0.0, 3.0, 0.0), -Vec3::Y), &mut h);
        assert_eq!(h.len, 0);
        d.intersect(&Ray::new(Vec3::new(1.5, 3.0, 0.0), -Vec3::Y), &mut h);
        assert_eq!(h.len, 1);
    }
}
