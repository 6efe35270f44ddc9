//! `julia_fractal`: a 3D slice of a 4D Julia set, traced as POV-Ray 3.7 traces it. The
//! ray is clipped to the bounding sphere, then marched in steps of the distance
//! estimate (never less than 1/`precision`) until a step changes insideness; the
//! crossing is polished by bisection down to `Fractal_Tolerance`, and the normal comes
//! from the orbit of the point just inside. The iteration rules are in
//! [`super::hypercomplex`].

use super::hypercomplex::{Rule, Q};
use super::LocalHits;
use crate::math::{Aabb, Ray, Vec3};
use std::cell::RefCell;

const TOLERANCE: f64 = 1e-7;

thread_local! {
    static ORBIT: RefCell<Vec<Q>> = const { RefCell::new(Vec::new()) };
}

#[derive(Clone, Debug)]
pub struct Julia {
    rule: Rule,
    c: Q,
    iterations: usize,
    /// The smallest march step: 1/`precision`.
    step: f64,
    slice: Q,
    slice_dist: f64,
    exit: f64,
    radius: f64,
    /// In CSG every crossing counts; elsewhere POV-Ray stops at the first (which a
    /// shadow ray from the surface then ignores as too close: no self-shadowing).
    all_hits: bool,
}

impl Julia {
    /// `None` for a function the chosen algebra does not support.
    pub fn new(j: &lang::ast::JuliaFractal) -> Option<Julia> {
        let rule = Rule::new(j.hypercomplex, j.function)?;
        let (radius, exit) = if rule.is_quaternion() {
            let len = j.parameter.iter().map(|v| v * v).sum::<f64>().sqrt();
            let r = (1.0 + len + TOLERANCE).min(2.0);
            (r, r * r + TOLERANCE)
        } else {
            (4.0, 16.0)
        };
        Some(Julia {
            rule,
            c: j.parameter,
            iterations: j.max_iteration.max(1) as usize,
            step: 1.0 / j.precision,
            slice: j.slice.0,
            slice_dist: j.slice.1,
            exit,
            radius,
            all_hits: false,
        })
    }

    pub fn keep_all_hits(&mut self) {
        self.all_hits = true;
    }

    /// The 4D point of the slice over `p`. POV-Ray's inside test for the function
    /// rules reads y in place of z (the distance estimate does not).
    fn lift(&self, p: Vec3, inside_test: bool) -> Q {
        let z = if inside_test && matches!(self.rule, Rule::HyperFunction(_)) {
            p.y
        } else {
            p.z
        };
        let s = self.slice;
        let w = (self.slice_dist - s[0] * p.x - s[1] * p.y - s[2] * z) / s[3];
        [p.x, p.y, z, w]
    }

    fn bounded(&self, p: Vec3, orbit: &mut [Q]) -> bool {
        self.rule
            .iterate(self.lift(p, true), self.c, self.exit, orbit)
            .is_ok()
    }

    /// Insideness at `p` and the distance the march may advance from it.
    fn probe(&self, p: Vec3, dir: Vec3, orbit: &mut [Q]) -> (bool, f64) {
        match self
            .rule
            .iterate(self.lift(p, false), self.c, self.exit, orbit)
        {
            Ok(()) => (true, self.step),
            Err(escape) => (false, self.rule.distance(orbit, escape, dir, self.step)),
        }
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let Some((near, far)) =
            crate::math::ray::sphere_chord(ray.origin, ray.dir, Vec3::ZERO, self.radius)
        else {
            return;
        };
        if far < TOLERANCE {
            return;
        }
        ORBIT.with(|o| {
            let mut orbit = o.borrow_mut();
            orbit.resize(self.iterations + 1, [0.0; 4]);
            self.march(ray, near.max(TOLERANCE), far, &mut orbit, out);
        });
    }

    fn march(&self, ray: &Ray, mut depth: f64, far: f64, orbit: &mut [Q], out: &mut LocalHits) {
        let dir = ray.dir;
        let mut next = ray.at(depth);
        let (mut current, mut dist) = self.probe(next, dir, orbit);
        if current {
            // A ray leaving the surface: step off it first.
            next += dir * (2.0 * TOLERANCE);
            depth += 2.0 * TOLERANCE;
            if depth > far {
                return;
            }
            (current, dist) = self.probe(next, dir, orbit);
        }
        while depth < far {
            let mut ipoint;
            let (next_inside, next_dist) = loop {
                dist = dist.max(self.step);
                depth += dist;
                if depth > far {
                    return;
                }
                ipoint = next;
                next += dir * dist;
                let (inside, d) = self.probe(next, dir, orbit);
                if inside != current {
                    depth -= dist;
                    break (inside, d);
                }
                dist = d;
            };
            let mut last = false;
            while dist > TOLERANCE {
                dist *= 0.5;
                let mid = ipoint + dir * dist;
                last = self.bounded(mid, orbit);
                if last == current {
                    ipoint = mid;
                    depth += dist;
                    if depth > far {
                        return;
                    }
                }
            }
            // The normal needs the orbit of a point inside.
            if !current {
                ipoint += dir * dist;
                depth += dist;
                self.bounded(ipoint, orbit);
            } else if last != current {
                self.bounded(ipoint, orbit);
            }
            out.push(depth, self.rule.normal(orbit, self.iterations));
            if !self.all_hits || out.len == LocalHits::CAPACITY {
                return;
            }
            // The march resumes past the crossing, from where it had got to.
            dist = next_dist;
            current = next_inside;
        }
    }

    pub fn inside(&self, p: Vec3) -> bool {
        ORBIT.with(|o| {
            let mut orbit = o.borrow_mut();
            orbit.resize(self.iterations + 1, [0.0; 4]);
            self.bounded(p, &mut orbit)
        })
    }

    pub fn bounds(&self) -> Aabb {
        Aabb::new(Vec3::splat(-self.radius), Vec3::splat(self.radius))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lang::ast::{JuliaFractal, JuliaFunction};

    fn julia(c: Q, hypercomplex: bool, function: JuliaFunction) -> Julia {
        Julia::new(&JuliaFractal {
            parameter: c,
            hypercomplex,
            function,
            max_iteration: 20,
            precision: 20.0,
            slice: ([0.0, 0.0, 0.0, 1.0], 0.0),
        })
        .unwrap()
    }

    #[test]
    fn c_zero_is_the_unit_ball() {
        // z -> z^2 keeps exactly the points of norm at most 1 bounded.
        let j = julia([0.0; 4], false, JuliaFunction::Sqr);
        let mut out = LocalHits::default();
        j.intersect(&Ray::new(Vec3::new(0.0, 0.0, -3.0), Vec3::Z), &mut out);
        assert!(out.len >= 1);
        assert!((out.t[0] - 2.0).abs() < 1e-5, "{}", out.t[0]);
        assert!(out.n[0].normalize().z < -0.999, "{:?}", out.n[0]);
        assert!(j.inside(Vec3::splat(0.5)) && !j.inside(Vec3::splat(0.6)));
    }

    #[test]
    fn hypercomplex_sets_are_traced_too() {
        let j = julia([-0.2, 0.6, 0.2, 0.0], true, JuliaFunction::Sqr);
        let mut out = LocalHits::default();
        j.intersect(&Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z), &mut out);
        assert!(out.len >= 1 && out.t[0] > 3.0 && out.t[0] < 5.0);
        assert!(Julia::new(&JuliaFractal {
            function: JuliaFunction::Named("exp"),
            ..JuliaFractal {
                parameter: [0.0; 4],
                hypercomplex: false,
                function: JuliaFunction::Sqr,
                max_iteration: 20,
                precision: 20.0,
                slice: ([0.0, 0.0, 0.0, 1.0], 0.0),
            }
        })
        .is_none());
    }
}
