//! Axis-aligned bounding boxes and the ray slab test.

use super::ray::Ray;
use lang::math::{Transform, Vec3};

/// POV-Ray's `BOUND_HUGE`; infinite boxes span ±half of it, as POV-Ray's do.
pub const BOUND_HUGE: f64 = 2e10;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        min: Vec3::splat(f64::INFINITY),
        max: Vec3::splat(f64::NEG_INFINITY),
    };
    pub const INFINITE: Aabb = Aabb {
        min: Vec3::splat(-BOUND_HUGE * 0.5),
        max: Vec3::splat(BOUND_HUGE * 0.5),
    };

    pub fn new(min: Vec3, max: Vec3) -> Aabb {
        Aabb { min, max }
    }
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }
    /// Too large to be worth putting in a hierarchy (planes, inverted objects…).
    pub fn is_unbounded(&self) -> bool {
        let big = BOUND_HUGE * 0.5;
        self.min.x <= -big
            || self.min.y <= -big
            || self.min.z <= -big
            || self.max.x >= big
            || self.max.y >= big
            || self.max.z >= big
    }
    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb::new(self.min.min(o.min), self.max.max(o.max))
    }
    pub fn intersection(&self, o: &Aabb) -> Aabb {
        Aabb::new(self.min.max(o.min), self.max.min(o.max))
    }
    pub fn centre(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }
    pub fn surface_area(&self) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        let d = self.max - self.min;
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }
    pub fn contains(&self, p: Vec3) -> bool {
        p.x >= self.min.x
            && p.x <= self.max.x
            && p.y >= self.min.y
            && p.y <= self.max.y
            && p.z >= self.min.z
            && p.z <= self.max.z
    }

    /// The box around this box's eight corners after `t`; unbounded boxes stay unbounded.
    pub fn transformed(&self, t: &Transform) -> Aabb {
        if self.is_empty() {
            return *self;
        }
        if self.is_unbounded() {
            return Aabb::INFINITE;
        }
        let mut out = Aabb::EMPTY;
        for i in 0..8 {
            let c = Vec3::new(
                if i & 1 == 0 { self.min.x } else { self.max.x },
                if i & 2 == 0 { self.min.y } else { self.max.y },
                if i & 4 == 0 { self.min.z } else { self.max.z },
            );
            let p = t.point(c);
            out = Aabb::new(out.min.min(p), out.max.max(p));
        }
        out
    }

    /// Whether the ray meets the box between `0` and `t_max`.
    #[inline]
    pub fn hit(&self, ray: &Ray, t_max: f64) -> bool {
        self.span(ray, t_max).is_some()
    }

    /// The part `[t0, t1]` of `[0, t_max]` in which the ray is inside the box.
    #[inline]
    pub fn span(&self, ray: &Ray, t_max: f64) -> Option<(f64, f64)> {
        let (o, inv) = (ray.origin, ray.inv_dir);
        let near = [
            (self.min.x - o.x) * inv.x,
            (self.min.y - o.y) * inv.y,
            (self.min.z - o.z) * inv.z,
        ];
        let far = [
            (self.max.x - o.x) * inv.x,
            (self.max.y - o.y) * inv.y,
            (self.max.z - o.z) * inv.z,
        ];
        // A NaN (an origin exactly on a slab plane, with a ray parallel to it) is rare:
        // the common case goes without a branch per axis.
        if near.iter().chain(&far).any(|v| v.is_nan()) {
            return self.span_on_a_plane(ray, t_max);
        }
        let lo = |a: usize| if near[a] < far[a] { near[a] } else { far[a] };
        let hi = |a: usize| if near[a] < far[a] { far[a] } else { near[a] };
        let max = |a: f64, b: f64| if a > b { a } else { b };
        let min = |a: f64, b: f64| if a < b { a } else { b };
        let t0 = max(max(0.0, lo(0)), max(lo(1), lo(2)));
        let t1 = min(min(t_max, hi(0)), min(hi(1), hi(2)));
        (t0 <= t1).then_some((t0, t1))
    }

    /// `span` axis by axis, for a ray that starts on a slab plane.
    #[cold]
    fn span_on_a_plane(&self, ray: &Ray, t_max: f64) -> Option<(f64, f64)> {
        let mut t0 = 0.0f64;
        let mut t1 = t_max;
        for a in 0..3 {
            let inv = ray.inv_dir[a];
            let mut near = (self.min[a] - ray.origin[a]) * inv;
            let mut far = (self.max[a] - ray.origin[a]) * inv;
            if near.is_nan() || far.is_nan() {
                // Parallel to the slab and on one of its planes: inside that slab.
                if ray.origin[a] < self.min[a] || ray.origin[a] > self.max[a] {
                    return None;
                }
                continue;
            }
            if near > far {
                std::mem::swap(&mut near, &mut far);
            }
            t0 = t0.max(near);
            t1 = t1.min(far);
            if t0 > t1 {
                return None;
            }
        }
        Some((t0, t1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slab_test() {
        let b = Aabb::new(Vec3::splat(-1.0), Vec3::splat(1.0));
        let r = Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
        assert!(b.hit(&r, f64::INFINITY));
        assert!(!b.hit(&r, 3.0));
        let miss = Ray::new(Vec3::new(2.0, 0.0, -5.0), Vec3::Z);
        assert!(!b.hit(&miss, f64::INFINITY));
        let on_face = Ray::new(Vec3::new(1.0, 0.0, -5.0), Vec3::Z);
        assert!(b.hit(&on_face, f64::INFINITY));
    }

    #[test]
    fn rotated_box_grows() {
        let b = Aabb::new(Vec3::splat(-1.0), Vec3::splat(1.0));
        let r = b.transformed(&Transform::rotate(Vec3::new(0.0, 45.0, 0.0)));
        assert!((r.max.x - 2f64.sqrt()).abs() < 1e-12);
    }
}
