//! `cylinder { P1, P2, R [open] }`, intersected in a local frame whose z axis runs from
//! P1 to P2; closed by end caps unless `open`.

use super::{frame, LocalHits};
use crate::math::{roots, Aabb, Ray, Vec3};

const DEPTH_TOLERANCE: f64 = 1e-6;

#[derive(Clone, Debug)]
pub struct Cylinder {
    base: Vec3,
    axes: (Vec3, Vec3, Vec3),
    length: f64,
    radius: f64,
    open: bool,
    cap: Vec3,
}

impl Cylinder {
    pub fn new(base: Vec3, cap: Vec3, radius: f64, open: bool) -> Cylinder {
        Cylinder {
            base,
            axes: frame(cap - base),
            length: (cap - base).length(),
            radius: radius.abs(),
            open,
            cap,
        }
    }

    fn to_local(&self, p: Vec3) -> Vec3 {
        let (u, v, w) = self.axes;
        let d = p - self.base;
        Vec3::new(d.dot(u), d.dot(v), d.dot(w))
    }
    fn dir_to_local(&self, d: Vec3) -> Vec3 {
        let (u, v, w) = self.axes;
        Vec3::new(d.dot(u), d.dot(v), d.dot(w))
    }
    fn to_world_dir(&self, d: Vec3) -> Vec3 {
        let (u, v, w) = self.axes;
        u * d.x + v * d.y + w * d.z
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let o = self.to_local(ray.origin);
        let d = self.dir_to_local(ray.dir);
        let r2 = self.radius * self.radius;
        let mut r = [0.0; 2];
        let n = roots::quadratic(
            d.x * d.x + d.y * d.y,
            2.0 * (o.x * d.x + o.y * d.y),
            o.x * o.x + o.y * o.y - r2,
            &mut r,
        );
        let mut found = [(0.0, Vec3::ZERO); 4];
        let mut count = 0;
        for &t in &r[..n] {
            let z = o.z + t * d.z;
            if t > DEPTH_TOLERANCE && z >= 0.0 && z <= self.length {
                let p = o + d * t;
                found[count] = (t, Vec3::new(p.x, p.y, 0.0));
                count += 1;
            }
        }
        if !self.open && d.z.abs() > 1e-10 {
            for (z, nz) in [(0.0, -1.0), (self.length, 1.0)] {
                let t = (z - o.z) / d.z;
                let p = o + d * t;
                if t > DEPTH_TOLERANCE && p.x * p.x + p.y * p.y <= r2 {
                    found[count] = (t, Vec3::new(0.0, 0.0, nz));
                    count += 1;
                }
            }
        }
        let found = &mut found[..count];
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        for &(t, n) in found.iter() {
            out.push(t, self.to_world_dir(n));
        }
    }

    pub fn inside(&self, p: Vec3) -> bool {
        let l = self.to_local(p);
        l.z > 0.0 && l.z < self.length && l.x * l.x + l.y * l.y < self.radius * self.radius
    }

    pub fn bounds(&self) -> Aabb {
        let r = Vec3::splat(self.radius);
        Aabb::new(self.base.min(self.cap) - r, self.base.max(self.cap) + r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_and_cap_hits() {
        let c = Cylinder::new(Vec3::ZERO, Vec3::new(0.0, 2.0, 0.0), 1.0, false);
        let mut h = LocalHits::default();
        c.intersect(&Ray::new(Vec3::new(0.0, 1.0, -5.0), Vec3::Z), &mut h);
        assert_eq!(h.len, 2);
        assert!((h.t[0] - 4.0).abs() < 1e-12);
        assert!((h.n[0] - -Vec3::Z).length() < 1e-12);
        let mut h = LocalHits::default();
        c.intersect(&Ray::new(Vec3::new(0.5, 5.0, 0.0), -Vec3::Y), &mut h);
        assert_eq!(h.len, 2);
        assert!((h.t[0] - 3.0).abs() < 1e-12 && (h.n[0] - Vec3::Y).length() < 1e-12);
        let open = Cylinder::new(Vec3::ZERO, Vec3::new(0.0, 2.0, 0.0), 1.0, true);
        let mut h = LocalHits::default();
        open.intersect(&Ray::new(Vec3::new(0.5, 5.0, 0.0), -Vec3::Y), &mut h);
        assert_eq!(h.len, 0);
        assert!(c.inside(Vec3::new(0.0, 1.0, 0.0)));
    }
}
