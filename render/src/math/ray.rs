//! A ray: origin and unit direction, with the reciprocal direction cached for slab tests.

use lang::math::{Transform, Vec3};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: Vec3,
    /// Unit length.
    pub dir: Vec3,
    /// Component-wise reciprocal of `dir` (±inf for zero components).
    pub inv_dir: Vec3,
}

impl Ray {
    /// A ray along `dir`, which is normalised here.
    pub fn new(origin: Vec3, dir: Vec3) -> Ray {
        let dir = dir.normalize();
        Ray {
            origin,
            dir,
            inv_dir: Vec3::new(1.0 / dir.x, 1.0 / dir.y, 1.0 / dir.z),
        }
    }

    pub fn at(&self, t: f64) -> Vec3 {
        self.origin + self.dir * t
    }

    /// The ray in an object's space (inverse of `t`), with its direction normalised, and the
    /// length of the unnormalised direction: object-space distance `s` is world distance
    /// `s / len`.
    pub fn to_object(&self, t: &Transform) -> (Ray, f64) {
        let d = t.inv_direction(self.dir);
        let len = d.length();
        (Ray::new(t.inv_point(self.origin), d), len)
    }
}

/// The chord of a sphere along `origin + t * dir` (`dir` unit length), as POV-Ray's
/// container and sweep tests compute it: `None` for a miss, a tangent ray, or a sphere
/// wholly behind an origin outside it. The entry may be negative.
pub fn sphere_chord(origin: Vec3, dir: Vec3, centre: Vec3, radius: f64) -> Option<(f64, f64)> {
    // The tolerance these shapes share in POV-Ray's code.
    const EPSILON: f64 = 1e-10;
    let to_centre = centre - origin;
    let oc2 = to_centre.dot(to_centre);
    let closest = to_centre.dot(dir);
    let r2 = radius * radius;
    if oc2 >= r2 && closest < EPSILON {
        return None;
    }
    let half2 = r2 - oc2 + closest * closest;
    if half2 <= EPSILON {
        return None;
    }
    let half = half2.sqrt();
    Some((closest - half, closest + half))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn object_space_distances_scale_back_to_world() {
        let t = Transform::scale(Vec3::splat(2.0));
        let r = Ray::new(Vec3::new(0.0, 0.0, -10.0), Vec3::Z);
        let (o, len) = r.to_object(&t);
        assert_eq!(o.origin, Vec3::new(0.0, 0.0, -5.0));
        assert!((len - 0.5).abs() < 1e-12);
        // object-space hit at s = 4 (z = -1) is world distance 8 (z = -2).
        assert!((r.at(4.0 / len).z + 2.0).abs() < 1e-12);
    }
}
