//! `ovus { bottom_radius, top_radius }`: an egg made of a bottom sphere (centred at the
//! origin), a top sphere (centred at y = bottom_radius) and, between them, the inner
//! "lemon" part of a spindle torus about the y axis that joins them tangentially, as
//! POV-Ray 3.7 builds it (ovus.cpp): each piece counts only in its own band of heights.

use super::LocalHits;
use crate::math::polysolve;
use crate::math::sturm::MAX_ORDER;
use crate::math::{Aabb, Ray, Vec3};

const EPSILON: f64 = 1e-10;
/// POV-Ray's ovus `ROOT_TOLERANCE`, for the torus roots and for checking them.
const ROOT_TOLERANCE: f64 = 1e-4;

#[derive(Clone, Debug)]
pub struct Ovus {
    bottom: f64,
    top: f64,
    /// Radius of the joining torus's tube, and the centre of its circle section
    /// (`horizontal` on the far side of the axis, at height `vertical`).
    connecting: f64,
    horizontal: f64,
    vertical: f64,
    /// The torus is used between these heights; the spheres below and above them.
    bottom_vertical: f64,
    top_vertical: f64,
}

impl Ovus {
    /// The ovus with `top < 2 · bottom` (the parser replaces any other by a sphere).
    pub fn new(bottom: f64, top: f64) -> Ovus {
        let (connecting, vertical, horizontal, bottom_vertical, top_vertical);
        if bottom > top {
            connecting = 2.0 * bottom;
            vertical = 2.0 * top - bottom - top * top / (2.0 * bottom);
            horizontal = (bottom * bottom - vertical * vertical).sqrt();
            bottom_vertical = -vertical;
            top_vertical = (bottom - vertical) * top / (connecting - top) + bottom;
        } else {
            connecting = 2.0 * top;
            vertical = -2.0 * top + bottom + 1.5 * top * top / bottom;
            horizontal = (top * top - (vertical - bottom).powi(2)).sqrt();
            top_vertical = 2.0 * bottom - vertical;
            bottom_vertical = -vertical * bottom / (connecting - bottom);
        }
        Ovus {
            bottom,
            top,
            connecting,
            horizontal,
            vertical,
            bottom_vertical,
            top_vertical,
        }
    }

    /// `uv_mapping` maps the ovus as a sphere about the point half this high.
    pub fn top_radius(&self) -> f64 {
        self.top
    }

    pub fn bounds(&self) -> Aabb {
        let widest = (self.connecting - self.horizontal)
            .max(self.bottom)
            .max(self.top);
        Aabb::new(
            Vec3::new(-widest, -self.bottom, -widest),
            Vec3::new(widest, self.bottom + self.top, widest),
        )
    }

    /// The two crossings of the sphere about `centre`, when the ray can meet it.
    fn sphere_depths(o: Vec3, d: Vec3, centre: Vec3, rad2: f64) -> Option<[f64; 2]> {
        let to_centre = centre - o;
        let oc2 = to_centre.dot(to_centre);
        let closest = to_centre.dot(d);
        if oc2 >= rad2 && closest <= EPSILON {
            return None;
        }
        let half2 = rad2 - oc2 + closest * closest;
        (half2 > EPSILON).then(|| {
            let half = half2.sqrt();
            [closest - half, closest + half]
        })
    }

    /// The torus's roots that lie on the lemon part (POV-Ray keeps at most two, the
    /// first in `[0]` while it is negative).
    fn torus_depths(&self, o: Vec3, d: Vec3) -> [f64; 2] {
        let p = o - Vec3::new(0.0, self.vertical, 0.0);
        let big2 = self.horizontal * self.horizontal;
        let small2 = self.connecting * self.connecting;
        let (py2, dy2, pdy) = (p.y * p.y, d.y * d.y, p.y * d.y);
        let k1 = p.x * p.x + p.z * p.z + py2 - big2 - small2;
        let k2 = p.x * d.x + p.z * d.z + pdy;
        let c = [
            1.0,
            4.0 * k2,
            2.0 * (k1 + 2.0 * (k2 * k2 + big2 * dy2)),
            4.0 * (k2 * k1 + 2.0 * big2 * pdy),
            k1 * k1 + 4.0 * big2 * (py2 - small2),
        ];
        let mut roots = [0.0; MAX_ORDER];
        let n = polysolve::solve(&c, false, ROOT_TOLERANCE, &mut roots);
        let mut out = [-100.0; 2];
        for &t in roots[..n].iter().rev() {
            let q = o + d * t;
            if q.y <= self.bottom_vertical || q.y >= self.top_vertical {
                continue;
            }
            let h = (q.x * q.x + q.z * q.z).sqrt();
            let oc2 = (h + self.horizontal).powi(2) + (q.y - self.vertical).powi(2);
            if (oc2 - small2).abs() < ROOT_TOLERANCE {
                if out[0] < 0.0 {
                    out[0] = t;
                } else {
                    out[1] = t;
                }
            }
        }
        out
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let (o, d) = (ray.origin, ray.dir);
        let bottom = Ovus::sphere_depths(o, d, Vec3::ZERO, self.bottom * self.bottom);
        let low = |t: f64| (o + d * t).y < self.bottom_vertical;
        let mut count = 0;
        for t in bottom.into_iter().flatten() {
            count += low(t) as usize;
            if t > EPSILON && low(t) {
                out.push(t, (o + d * t) * (1.0 / self.bottom));
            }
        }
        if count > 1 {
            return;
        }
        let top_centre = Vec3::new(0.0, self.bottom, 0.0);
        let top = Ovus::sphere_depths(o, d, top_centre, self.top * self.top);
        let high = |t: f64| (o + d * t).y > self.top_vertical;
        for t in top.into_iter().flatten() {
            count += high(t) as usize;
            if t > EPSILON && high(t) {
                out.push(t, (o + d * t - top_centre) * (1.0 / self.top));
            }
        }
        if count > 1 {
            return;
        }
        for t in self.torus_depths(o, d) {
            if t > EPSILON {
                out.push(t, self.torus_normal(o + d * t));
            }
        }
    }

    fn torus_normal(&self, q: Vec3) -> Vec3 {
        let h = (q.x * q.x + q.z * q.z).sqrt();
        let k = 1.0 + self.horizontal / h;
        Vec3::new(q.x * k, q.y - self.vertical, q.z * k).normalize()
    }

    pub fn inside(&self, p: Vec3) -> bool {
        if p.dot(p) < self.bottom * self.bottom {
            return true;
        }
        let q = p - Vec3::new(0.0, self.bottom, 0.0);
        if q.dot(q) < self.top * self.top {
            return true;
        }
        if p.y <= self.bottom_vertical || p.y >= self.top_vertical {
            return false;
        }
        let h = (p.x * p.x + p.z * p.z).sqrt();
        (h + self.horizontal).powi(2) + (p.y - self.vertical).powi(2)
            < self.connecting * self.connecting
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hits(o: &Ovus, from: Vec3, dir: Vec3) -> Vec<f64> {
        let mut out = LocalHits::default();
        o.intersect(&Ray::new(from, dir), &mut out);
        let mut t = out.t[..out.len].to_vec();
        t.sort_by(f64::total_cmp);
        t
    }

    #[test]
    fn the_poles_are_the_two_spheres() {
        let o = Ovus::new(1.0, 0.6);
        assert_eq!(hits(&o, Vec3::new(0.0, -5.0, 0.0), Vec3::Y), vec![4.0, 6.6]);
        assert!(o.inside(Vec3::new(0.0, 1.5, 0.0)) && !o.inside(Vec3::new(0.0, 1.7, 0.0)));
    }

    #[test]
    fn the_waist_is_the_torus_and_the_surface_is_smooth() {
        let o = Ovus::new(1.0, 0.6);
        // Where the torus meets each sphere the two agree on the point's radius.
        for y in [o.bottom_vertical + 1e-6, o.top_vertical - 1e-6] {
            let t = hits(&o, Vec3::new(-5.0, y, 0.0), Vec3::X);
            assert_eq!(t.len(), 2, "{t:?}");
            let r = 5.0 - t[0];
            let sphere_r = if y < 0.5 {
                (1.0 - y * y).sqrt()
            } else {
                (0.36 - (y - 1.0).powi(2)).sqrt()
            };
            assert!((r - sphere_r).abs() < 1e-4, "{r} {sphere_r}");
        }
        let t = hits(&o, Vec3::new(-5.0, 0.8, 0.0), Vec3::X);
        assert!(o.inside(Vec3::new(0.0, 0.8, 0.0)));
        assert!(t.len() == 2 && t[0] > 4.0 && t[0] < 4.5, "{t:?}");
    }
}
