//! `torus { R, r }`: centred at the origin, ring in the XZ plane. The quartic is solved
//! from a start point moved close to the torus, which keeps its coefficients small.

use super::LocalHits;
use crate::math::{roots, Aabb, Ray, Vec3};

/// POV-Ray's torus `DEPTH_TOLERANCE` (object space).
const DEPTH_TOLERANCE: f64 = 1e-4;

#[derive(Clone, Debug)]
pub struct Torus {
    pub major: f64,
    pub minor: f64,
}

impl Torus {
    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let (big, small) = (self.major, self.minor.abs());
        let reach = big.abs() + small;
        // Closest approach to the centre; a ray passing farther away cannot hit.
        let tc = -ray.origin.dot(ray.dir);
        let closest = ray.at(tc);
        if closest.dot(closest) > reach * reach {
            return;
        }
        let shift = (tc - reach).max(0.0);
        let p = ray.at(shift);
        let d = ray.dir;
        let r2 = big * big;
        let h = 2.0 * p.dot(d);
        let k = p.dot(p) + r2 - small * small;
        let coeffs = [
            1.0,
            2.0 * h,
            h * h + 2.0 * k - 4.0 * r2 * (d.x * d.x + d.z * d.z),
            2.0 * h * k - 8.0 * r2 * (p.x * d.x + p.z * d.z),
            k * k - 4.0 * r2 * (p.x * p.x + p.z * p.z),
        ];
        let mut r = [0.0; roots::MAX_DEGREE];
        let span = 4.0 * reach;
        let n = roots::poly_roots(&coeffs, -span, span, &mut r);
        for &s in &r[..n] {
            let t = s + shift;
            if t > DEPTH_TOLERANCE {
                out.push(t, self.normal_at(ray.at(t)));
            }
        }
    }

    fn normal_at(&self, p: Vec3) -> Vec3 {
        let ring = Vec3::new(p.x, 0.0, p.z).normalize() * self.major;
        p - ring
    }

    pub fn inside(&self, p: Vec3) -> bool {
        let q = (p.x * p.x + p.z * p.z).sqrt() - self.major;
        q * q + p.y * p.y <= self.minor * self.minor
    }

    pub fn bounds(&self) -> Aabb {
        let r = self.major.abs() + self.minor.abs();
        Aabb::new(
            Vec3::new(-r, -self.minor.abs(), -r),
            Vec3::new(r, self.minor.abs(), r),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ray_through_the_ring_hits_four_times() {
        let t = Torus {
            major: 2.0,
            minor: 0.5,
        };
        let mut h = LocalHits::default();
        t.intersect(&Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X), &mut h);
        assert_eq!(h.len, 4);
        for (got, want) in h.t.iter().zip([7.5, 8.5, 11.5, 12.5]) {
            assert!((got - want).abs() < 1e-7, "{got}");
        }
        assert!((h.n[0].normalize() - -Vec3::X).length() < 1e-9);
        assert!(t.inside(Vec3::new(2.0, 0.0, 0.0)) && !t.inside(Vec3::ZERO));
    }

    #[test]
    fn ray_through_the_hole_misses() {
        let t = Torus {
            major: 2.0,
            minor: 0.5,
        };
        let mut h = LocalHits::default();
        t.intersect(&Ray::new(Vec3::new(0.0, 10.0, 0.0), -Vec3::Y), &mut h);
        assert_eq!(h.len, 0);
    }
}
