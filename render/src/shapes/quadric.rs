//! `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }`: the second-degree surface
//! `A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0`, inside where the
//! left side is ≤ 0. Unbounded: only `clipped_by`/`bounded_by` limit it.

use super::LocalHits;
use crate::math::{polysolve::MAX_DISTANCE, Ray, Vec3};

/// POV-Ray's quadric `DEPTH_TOLERANCE`.
const DEPTH_TOLERANCE: f64 = 1e-6;

#[derive(Clone, Debug)]
pub struct Quadric {
    /// Coefficients of x², y², z².
    pub squares: Vec3,
    /// Coefficients of xy, xz, yz.
    pub mixed: Vec3,
    /// Coefficients of x, y, z.
    pub linear: Vec3,
    pub constant: f64,
}

impl Quadric {
    /// The symmetric form applied to `u` and `v`: f's second-degree part is `form(p, p)`.
    fn form(&self, u: Vec3, v: Vec3) -> f64 {
        let (s, m) = (self.squares, self.mixed);
        s.x * u.x * v.x
            + s.y * u.y * v.y
            + s.z * u.z * v.z
            + 0.5 * m.x * (u.x * v.y + u.y * v.x)
            + 0.5 * m.y * (u.x * v.z + u.z * v.x)
            + 0.5 * m.z * (u.y * v.z + u.z * v.y)
    }

    pub fn value(&self, p: Vec3) -> f64 {
        self.form(p, p) + self.linear.dot(p) + self.constant
    }

    /// Roots of f(o + t d) = a t² + 2 b t + c; a tangent ray (zero discriminant) misses,
    /// as in POV-Ray.
    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let (o, d) = (ray.origin, ray.dir);
        let a = self.form(d, d);
        let b = self.form(o, d) + 0.5 * self.linear.dot(d);
        let c = self.value(o);
        let mut roots = [MAX_DISTANCE; 2];
        if a != 0.0 {
            let disc = b * b - a * c;
            if disc <= 0.0 {
                return;
            }
            let s = disc.sqrt();
            roots = [(-b - s) / a, (-b + s) / a];
            if roots[0] > roots[1] {
                roots.swap(0, 1);
            }
        } else if b != 0.0 {
            roots[0] = -0.5 * c / b;
        } else {
            return;
        }
        for t in roots {
            if t > DEPTH_TOLERANCE && t < MAX_DISTANCE {
                out.push(t, self.gradient(ray.at(t)));
            }
        }
    }

    /// The gradient; POV-Ray falls back to +x where it vanishes.
    fn gradient(&self, p: Vec3) -> Vec3 {
        let (s, m, l) = (self.squares, self.mixed, self.linear);
        let g = Vec3::new(
            2.0 * s.x * p.x + m.x * p.y + m.y * p.z + l.x,
            m.x * p.x + 2.0 * s.y * p.y + m.z * p.z + l.y,
            m.y * p.x + m.z * p.y + 2.0 * s.z * p.z + l.z,
        );
        if g.length() == 0.0 {
            Vec3::X
        } else {
            g
        }
    }

    pub fn inside(&self, p: Vec3) -> bool {
        self.value(p) <= 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::sphere::Sphere;

    fn unit_sphere() -> Quadric {
        Quadric {
            squares: Vec3::splat(1.0),
            mixed: Vec3::ZERO,
            linear: Vec3::ZERO,
            constant: -1.0,
        }
    }

    #[test]
    fn sphere_as_quadric_matches_sphere() {
        let q = unit_sphere();
        let s = Sphere {
            centre: Vec3::ZERO,
            radius: 1.0,
        };
        let rays = [
            Ray::new(Vec3::new(0.3, -0.2, -5.0), Vec3::new(0.0, 0.05, 1.0)),
            Ray::new(Vec3::new(0.1, 0.2, 0.3), Vec3::new(1.0, 2.0, -0.5)),
            Ray::new(Vec3::new(-4.0, 3.0, 1.0), Vec3::new(1.0, -0.7, -0.2)),
        ];
        for ray in rays {
            let (mut hq, mut hs) = (LocalHits::default(), LocalHits::default());
            q.intersect(&ray, &mut hq);
            s.intersect(&ray, &mut hs);
            assert_eq!(hq.len, hs.len);
            for i in 0..hq.len {
                assert!((hq.t[i] - hs.t[i]).abs() < 1e-9);
                assert!((hq.n[i].normalize() - hs.n[i].normalize()).length() < 1e-9);
            }
        }
        assert!(q.inside(Vec3::splat(0.5)) && !q.inside(Vec3::X * 1.01));
    }

    #[test]
    fn plane_and_cylinder_forms() {
        // x - 2 = 0 has no second-degree part: one root, on the linear path.
        let plane = Quadric {
            squares: Vec3::ZERO,
            mixed: Vec3::ZERO,
            linear: Vec3::X,
            constant: -2.0,
        };
        let mut h = LocalHits::default();
        plane.intersect(&Ray::new(Vec3::ZERO, Vec3::X), &mut h);
        assert_eq!(h.len, 1);
        assert!((h.t[0] - 2.0).abs() < 1e-12);
        // x² + z² = 1 (a cylinder along y), hit from outside and missed along its axis.
        let cyl = Quadric {
            squares: Vec3::new(1.0, 0.0, 1.0),
            mixed: Vec3::ZERO,
            linear: Vec3::ZERO,
            constant: -1.0,
        };
        let mut h = LocalHits::default();
        cyl.intersect(&Ray::new(Vec3::new(-3.0, 5.0, 0.0), Vec3::X), &mut h);
        assert_eq!(h.len, 2);
        assert!((h.t[0] - 2.0).abs() < 1e-12 && (h.t[1] - 4.0).abs() < 1e-12);
        let mut h = LocalHits::default();
        cyl.intersect(&Ray::new(Vec3::new(0.0, -3.0, 0.0), Vec3::Y), &mut h);
        assert_eq!(h.len, 0);
    }

    #[test]
    fn mixed_terms_rotate_the_surface() {
        // xy = 1: a hyperbola sheet; the ray along x+y from the origin meets it at √2.
        let q = Quadric {
            squares: Vec3::ZERO,
            mixed: Vec3::new(1.0, 0.0, 0.0),
            linear: Vec3::ZERO,
            constant: -1.0,
        };
        let mut h = LocalHits::default();
        q.intersect(&Ray::new(Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0)), &mut h);
        assert_eq!(h.len, 1);
        assert!((h.t[0] - 2f64.sqrt()).abs() < 1e-12);
        assert!((h.n[0].normalize() - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-12);
    }
}
