//! `cone { P1, R1, P2, R2 [open] }`: a frustum in a local frame whose z axis runs from
//! P1 to P2, radius varying linearly; end caps unless `open`.

use super::{frame, LocalHits};
use crate::math::{roots, Aabb, Ray, Vec3};

const DEPTH_TOLERANCE: f64 = 1e-6;

#[derive(Clone, Debug)]
pub struct Cone {
    base: Vec3,
    cap: Vec3,
    axes: (Vec3, Vec3, Vec3),
    length: f64,
    r1: f64,
    r2: f64,
    open: bool,
}

impl Cone {
    pub fn new(base: Vec3, r1: f64, cap: Vec3, r2: f64, open: bool) -> Cone {
        Cone {
            base,
            cap,
            axes: frame(cap - base),
            length: (cap - base).length(),
            r1: r1.abs(),
            r2: r2.abs(),
            open,
        }
    }

    fn local(&self, d: Vec3) -> Vec3 {
        let (u, v, w) = self.axes;
        Vec3::new(d.dot(u), d.dot(v), d.dot(w))
    }
    fn world(&self, d: Vec3) -> Vec3 {
        let (u, v, w) = self.axes;
        u * d.x + v * d.y + w * d.z
    }
    fn radius_at(&self, z: f64) -> f64 {
        self.r1 + (self.r2 - self.r1) * z / self.length
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        if self.length <= 0.0 {
            return;
        }
        let o = self.local(ray.origin - self.base);
        let d = self.local(ray.dir);
        let k = (self.r2 - self.r1) / self.length;
        let ro = self.r1 + k * o.z;
        let a = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
        let b = 2.0 * (o.x * d.x + o.y * d.y - k * ro * d.z);
        let c = o.x * o.x + o.y * o.y - ro * ro;
        let mut r = [0.0; 2];
        let n = roots::quadratic(a, b, c, &mut r);
        let mut found = [(0.0, Vec3::ZERO); 4];
        let mut count = 0;
        for &t in &r[..n] {
            let p = o + d * t;
            if t > DEPTH_TOLERANCE && p.z >= 0.0 && p.z <= self.length {
                found[count] = (t, Vec3::new(p.x, p.y, -k * self.radius_at(p.z)));
                count += 1;
            }
        }
        if !self.open && d.z.abs() > 1e-10 {
            for (z, rad, nz) in [(0.0, self.r1, -1.0), (self.length, self.r2, 1.0)] {
                let t = (z - o.z) / d.z;
                let p = o + d * t;
                if t > DEPTH_TOLERANCE && p.x * p.x + p.y * p.y <= rad * rad {
                    found[count] = (t, Vec3::new(0.0, 0.0, nz));
                    count += 1;
                }
            }
        }
        let found = &mut found[..count];
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        for &(t, n) in found.iter() {
            out.push(t, self.world(n));
        }
    }

    pub fn inside(&self, p: Vec3) -> bool {
        let l = self.local(p - self.base);
        if l.z <= 0.0 || l.z >= self.length {
            return false;
        }
        let r = self.radius_at(l.z);
        l.x * l.x + l.y * l.y < r * r
    }

    pub fn bounds(&self) -> Aabb {
        let r = Vec3::splat(self.r1.max(self.r2));
        Aabb::new(self.base.min(self.cap) - r, self.base.max(self.cap) + r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frustum_side_radius_interpolates() {
        let c = Cone::new(Vec3::ZERO, 2.0, Vec3::new(0.0, 2.0, 0.0), 0.0, false);
        let mut h = LocalHits::default();
        c.intersect(&Ray::new(Vec3::new(0.0, 1.0, -5.0), Vec3::Z), &mut h);
        assert_eq!(h.len, 2);
        assert!((h.t[0] - 4.0).abs() < 1e-9, "{}", h.t[0]);
        assert!(c.inside(Vec3::new(0.0, 0.5, 0.0)));
        assert!(!c.inside(Vec3::new(1.5, 1.0, 0.0)));
    }
}
