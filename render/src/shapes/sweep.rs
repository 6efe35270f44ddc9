//! `sphere_sweep`: the surface swept by a sphere whose centre and radius follow a linear,
//! Catmull-Rom (`cubic_spline`) or B-spline path, as POV-Ray 3.7 draws it (sphsweep.cpp).
//! Each segment is a family of spheres c(u), r(u) for u in [0, 1]; a ray meets its
//! envelope where both F(t, u) = |o + t d − c(u)|² − r(u)² and ∂F/∂u vanish, which
//! eliminates t to a polynomial in u (degree 2, or 10 for the splines). The spheres at
//! the segment ends and the segments' end caps are intersected too, every crossing is
//! sorted along the ray, and only those that enter or leave the whole sweep are kept.

use super::LocalHits;
use crate::math::polysolve::{self, MAX_DISTANCE};
use crate::math::sturm::MAX_ORDER;
use crate::math::{Aabb, Ray, Vec3};
use lang::ast::{self, SphereSweepKind};
use std::cell::RefCell;

const EPSILON: f64 = 1e-10;
/// Below this |∂B/∂u| a linear segment's crossing is taken from its sphere at u instead.
const ZERO_TOLERANCE: f64 = 1e-4;

const CATMULL_ROM: [[f64; 4]; 4] = [
    [0.0, 1.0, 0.0, 0.0],
    [-0.5, 0.0, 0.5, 0.0],
    [1.0, -2.5, 2.0, -0.5],
    [-0.5, 1.5, -1.5, 0.5],
];
const B_SPLINE: [[f64; 4]; 4] = [
    [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0, 0.0],
    [-3.0 / 6.0, 0.0, 3.0 / 6.0, 0.0],
    [3.0 / 6.0, -6.0 / 6.0, 3.0 / 6.0, 0.0],
    [-1.0 / 6.0, 3.0 / 6.0, -3.0 / 6.0, 1.0 / 6.0],
];

/// One segment: centre and radius as polynomials in u (ascending, 2 or 4 terms), and
/// at each end the sphere and the derivatives that bound its cap.
#[derive(Clone, Debug)]
struct Segment {
    centre: [Vec3; 4],
    radius: [f64; 4],
    terms: usize,
    ends: [(Vec3, f64); 2],
    centre_deriv: [Vec3; 2],
    radius_deriv: [f64; 2],
}

/// A crossing: distance along the object-space ray and outward normal.
#[derive(Clone, Copy, Debug)]
struct Crossing {
    t: f64,
    normal: Vec3,
}

thread_local! {
    static SCRATCH: RefCell<Vec<Crossing>> = const { RefCell::new(Vec::new()) };
}

#[derive(Clone, Debug)]
pub struct SphereSweep {
    spheres: Vec<(Vec3, f64)>,
    segments: Vec<Segment>,
    tolerance: f64,
    bounds: Aabb,
}

/// An ascending polynomial (up to degree 10).
type Poly = [f64; 11];

fn mul(a: &Poly, b: &Poly) -> Poly {
    let mut out = [0.0; 11];
    for (i, &x) in a.iter().enumerate().filter(|(_, x)| **x != 0.0) {
        for (j, &y) in b.iter().enumerate().take(11 - i) {
            out[i + j] += x * y;
        }
    }
    out
}

fn derivative(a: &Poly) -> Poly {
    let mut out = [0.0; 11];
    for k in 1..11 {
        out[k - 1] = k as f64 * a[k];
    }
    out
}

fn eval(a: &[f64], u: f64) -> f64 {
    a.iter().rev().fold(0.0, |acc, &c| acc * u + c)
}

impl Segment {
    fn new(centre: [Vec3; 4], radius: [f64; 4], terms: usize) -> Segment {
        let end_centre = centre[..terms].iter().fold(Vec3::ZERO, |a, &c| a + c);
        let end_radius: f64 = radius[..terms].iter().sum();
        let deriv = (1..terms).fold(Vec3::ZERO, |a, i| a + centre[i] * i as f64);
        let rderiv: f64 = (1..terms).map(|i| i as f64 * radius[i]).sum();
        Segment {
            centre,
            radius,
            terms,
            ends: [(centre[0], radius[0]), (end_centre, end_radius)],
            centre_deriv: [centre[1], deriv],
            radius_deriv: [radius[1], rderiv],
        }
    }

    /// `|w(u)|² − r(u)²` where w(u) = `base` − Σₖ≥₁ cₖ uᵏ (ascending).
    fn distance_poly(&self, base: Vec3) -> Poly {
        let w = |i: usize| if i == 0 { base } else { -self.centre[i] };
        let mut out = [0.0; 11];
        for i in 0..self.terms {
            for j in 0..self.terms {
                out[i + j] += w(i).dot(w(j)) - self.radius[i] * self.radius[j];
            }
        }
        out
    }

    fn centre_at(&self, u: f64) -> Vec3 {
        (0..self.terms).fold(Vec3::ZERO, |a, i| a + self.centre[i] * u.powi(i as i32))
    }

    fn radius_at(&self, u: f64) -> f64 {
        eval(&self.radius[..self.terms], u)
    }

    /// The envelope's roots in u ∈ [0, 1] along the unit ray `o + t d`, with the polynomials
    /// B(u) (F's t coefficient) and G(u) (its constant term).
    fn envelope_roots(
        &self,
        o: Vec3,
        d: Vec3,
        roots: &mut [f64; MAX_ORDER],
    ) -> (usize, Poly, Poly) {
        let g = self.distance_poly(o - self.centre[0]);
        let mut b = [0.0; 11];
        b[0] = 2.0 * d.dot(o - self.centre[0]);
        for (i, slot) in b.iter_mut().enumerate().take(self.terms).skip(1) {
            *slot = -2.0 * d.dot(self.centre[i]);
        }
        let (gd, bd) = (derivative(&g), derivative(&b));
        // G'² − G' B' B + B'² G = 0: F = t² + B t + G with t = −G'/B'.
        let gg = mul(&gd, &gd);
        let gbb = mul(&mul(&gd, &bd), &b);
        let bbg = mul(&mul(&bd, &bd), &g);
        let degree = if self.terms == 2 { 2 } else { 10 };
        let mut desc = [0.0; 11];
        for k in 0..=degree {
            desc[degree - k] = gg[k] - gbb[k] + bbg[k];
        }
        let n = if degree == 2 {
            polysolve::solve(&desc[..3], true, 1e-10, roots)
        } else {
            bezier_01(&desc[..11], roots)
        };
        let mut kept = 0;
        for i in 0..n {
            if (0.0..=1.0).contains(&roots[i]) {
                roots[kept] = roots[i];
                kept += 1;
            }
        }
        (kept, b, g)
    }
}

/// POV-Ray's quick test before solving a sweep polynomial (descending coefficients) on
/// [0, 1]: scaled forward differences (its Bernstein coefficients) that all share one
/// sign mean no root there.
fn bezier_01(c: &[f64], roots: &mut [f64; MAX_ORDER]) -> usize {
    const LCM6: [f64; 7] = [60.0, 10.0, 4.0, 3.0, 4.0, 10.0, 60.0];
    const LCM10: [f64; 11] = [
        2520.0, 252.0, 56.0, 21.0, 12.0, 10.0, 12.0, 21.0, 56.0, 252.0, 2520.0,
    ];
    let degree = c.len() - 1;
    let lcm: &[f64] = if degree == 6 { &LCM6 } else { &LCM10 };
    let mut d = [0.0; 11];
    for i in 0..=degree {
        d[i] = c[i] * lcm[i];
    }
    let (mut non_negative, mut non_positive) = (true, true);
    for i in 0..=degree {
        non_negative &= d[degree - i] >= 0.0;
        non_positive &= d[degree - i] <= 0.0;
        if !(non_negative || non_positive) {
            return solve_unit(c, roots);
        }
        for j in 0..degree - i {
            d[j] += d[j + 1];
        }
    }
    0
}

/// The roots of a sweep polynomial of high degree that matter, those in [0, 1]. POV-Ray
/// searches the whole positive axis with Sturm sequences and keeps these; searching
/// [0, 1] alone finds the same roots but keeps the sequence's sign counts well
/// conditioned (out to POV-Ray's far limit, a degree-10 sequence can lose a root near 0).
fn solve_unit(c: &[f64], roots: &mut [f64; MAX_ORDER]) -> usize {
    let skip = c[..c.len() - 1]
        .iter()
        .take_while(|k| k.abs() < 1e-10)
        .count();
    let c = &c[skip..];
    if c.len() <= 5 {
        return polysolve::solve(c, true, 1e-10, roots);
    }
    crate::math::sturm::roots_in(c, 0.0, 1.0, roots)
}

/// `Intersect_Sphere` of the sweep: both crossings, unless the sphere is wholly behind
/// an origin outside it.
fn sphere_crossings(o: Vec3, d: Vec3, centre: Vec3, radius: f64) -> Option<[Crossing; 2]> {
    let (near, far) = crate::math::ray::sphere_chord(o, d, centre, radius)?;
    let at = |t: f64| Crossing {
        t,
        normal: (o + d * t - centre) * (1.0 / radius),
    };
    Some([at(near), at(far)])
}

fn within(t: f64) -> bool {
    t > -MAX_DISTANCE && t < MAX_DISTANCE
}

impl SphereSweep {
    pub fn new(s: &ast::SphereSweep) -> Option<SphereSweep> {
        let m = &s.spheres;
        let segments: Vec<Segment> = match s.kind {
            SphereSweepKind::Linear => m
                .windows(2)
                .map(|w| {
                    let (c, r) = (
                        [w[0].0, w[1].0 - w[0].0, Vec3::ZERO, Vec3::ZERO],
                        [w[0].1, w[1].1 - w[0].1, 0.0, 0.0],
                    );
                    Segment::new(c, r, 2)
                })
                .collect(),
            SphereSweepKind::CubicSpline | SphereSweepKind::BSpline => {
                let basis = if s.kind == SphereSweepKind::BSpline {
                    &B_SPLINE
                } else {
                    &CATMULL_ROM
                };
                m.windows(4)
                    .map(|w| {
                        let mut c = [Vec3::ZERO; 4];
                        let mut r = [0.0; 4];
                        for k in 0..4 {
                            c[k] = w[0].0 * basis[k][0];
                            r[k] = w[0].1 * basis[k][0];
                            for (j, sph) in w.iter().enumerate().skip(1) {
                                c[k] += sph.0 * basis[k][j];
                                r[k] += basis[k][j] * sph.1;
                            }
                        }
                        Segment::new(c, r, 4)
                    })
                    .collect()
            }
        };
        let last = segments.last()?;
        let mut spheres: Vec<_> = segments.iter().map(|g| g.ends[0]).collect();
        spheres.push(last.ends[1]);
        let grow = if s.kind == SphereSweepKind::CubicSpline {
            2.0
        } else {
            1.0
        };
        let (mut lo, mut hi) = (Vec3::splat(f64::INFINITY), Vec3::splat(f64::NEG_INFINITY));
        for &(c, r) in m {
            lo = lo.min(c - Vec3::splat(grow * r));
            hi = hi.max(c + Vec3::splat(grow * r));
        }
        Some(SphereSweep {
            spheres,
            segments,
            tolerance: s.tolerance,
            bounds: Aabb::new(lo, hi),
        })
    }

    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        SCRATCH.with(|s| {
            let all = &mut *s.borrow_mut();
            all.clear();
            self.crossings(ray.origin, ray.dir, all);
            all.sort_by(|a, b| a.t.total_cmp(&b.t));
            keep_boundary(all, ray.dir);
            for c in all.iter().filter(|c| c.t > self.tolerance) {
                out.push(c.t, c.normal);
            }
        });
    }

    /// Every crossing of the single spheres and of the segments, in POV-Ray's order.
    fn crossings(&self, o: Vec3, d: Vec3, all: &mut Vec<Crossing>) {
        for &(c, r) in &self.spheres {
            if let Some(pair) = sphere_crossings(o, d, c, r) {
                all.extend(pair.into_iter().filter(|c| within(c.t)));
            }
        }
        for seg in &self.segments {
            self.segment_crossings(seg, o, d, all);
        }
    }

    fn segment_crossings(&self, seg: &Segment, o: Vec3, d: Vec3, all: &mut Vec<Crossing>) {
        // The end caps: the plane of each end's characteristic circle, inside its sphere.
        for end in 0..2 {
            let axis = seg.centre_deriv[end];
            let along = d.dot(axis);
            if along.abs() <= EPSILON {
                continue;
            }
            let (c, r) = seg.ends[end];
            let t = -((o - c).dot(axis) + r * seg.radius_deriv[end]) / along;
            let p = o + d * t;
            if within(t) && (p - c).dot(p - c) < r * r {
                let n = if end == 0 { -axis } else { axis };
                all.push(Crossing {
                    t,
                    normal: n.normalize(),
                });
            }
        }
        let mut roots = [0.0; MAX_ORDER];
        let (n, b, g) = seg.envelope_roots(o, d, &mut roots);
        for &u in &roots[..n] {
            let slope = eval(&derivative(&b), u);
            if seg.terms == 2 && slope.abs() > ZERO_TOLERANCE {
                let t = -eval(&derivative(&g), u) / slope;
                if within(t) {
                    let p = o + d * t;
                    all.push(Crossing {
                        t,
                        normal: (p - seg.centre_at(u)).normalize(),
                    });
                }
            } else if let Some(pair) = sphere_crossings(o, d, seg.centre_at(u), seg.radius_at(u)) {
                all.extend(pair);
            }
        }
    }

    /// POV-Ray's inside test: some sphere of some segment passes through the point.
    pub fn inside(&self, p: Vec3) -> bool {
        self.segments.iter().any(|seg| {
            let f = seg.distance_poly(p - seg.centre[0]);
            let degree = 2 * (seg.terms - 1);
            let mut desc = [0.0; 11];
            for k in 0..=degree {
                desc[degree - k] = f[k];
            }
            let mut roots = [0.0; MAX_ORDER];
            let n = if degree == 2 {
                polysolve::solve(&desc[..3], true, 1e-10, &mut roots)
            } else {
                bezier_01(&desc[..7], &mut roots)
            };
            roots[..n].iter().any(|u| (0.0..=1.0).contains(u))
        })
    }
}

/// `Find_Valid_Points`: walking the sorted crossings with a count of the parts the ray
/// is in (starting inside the first), a crossing stays only where it enters the first
/// part or leaves the last; the first and last crossings always stay.
fn keep_boundary(all: &mut Vec<Crossing>, d: Vec3) {
    let mut inside = 1i32;
    let mut i = 1;
    while i + 1 < all.len() {
        let keep = if all[i].normal.dot(d) < 0.0 {
            inside += 1;
            inside == 1
        } else {
            inside -= 1;
            inside == 0
        };
        if keep {
            i += 1;
        } else {
            all.remove(i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sweep(kind: SphereSweepKind, spheres: Vec<(Vec3, f64)>) -> SphereSweep {
        SphereSweep::new(&ast::SphereSweep {
            kind,
            spheres,
            tolerance: 1e-6,
        })
        .unwrap()
    }

    fn hits(s: &SphereSweep, o: Vec3, d: Vec3) -> Vec<f64> {
        let mut out = LocalHits::default();
        s.intersect(&Ray::new(o, d), &mut out);
        out.t[..out.len].to_vec()
    }

    #[test]
    fn linear_sweep_is_a_capsule_with_inner_surfaces_removed() {
        let s = sweep(
            SphereSweepKind::Linear,
            vec![(Vec3::ZERO, 1.0), (Vec3::new(4.0, 0.0, 0.0), 1.0)],
        );
        let t = hits(&s, Vec3::new(2.0, 5.0, 0.0), -Vec3::Y);
        assert_eq!(t.len(), 2, "{t:?}");
        assert!(
            (t[0] - 4.0).abs() < 1e-9 && (t[1] - 6.0).abs() < 1e-9,
            "{t:?}"
        );
        // Along the axis only the two rounded ends count.
        let t = hits(&s, Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
        assert_eq!(t.len(), 2, "{t:?}");
        assert!(
            (t[0] - 4.0).abs() < 1e-9 && (t[1] - 10.0).abs() < 1e-9,
            "{t:?}"
        );
        assert!(s.inside(Vec3::new(2.0, 0.5, 0.0)));
        assert!(!s.inside(Vec3::new(2.0, 1.5, 0.0)));
    }

    #[test]
    fn tapered_segment_follows_its_radius() {
        let s = sweep(
            SphereSweepKind::Linear,
            vec![(Vec3::ZERO, 1.0), (Vec3::new(10.0, 0.0, 0.0), 0.5)],
        );
        // The envelope of spheres whose radius shrinks slowly is nearly the radius at x.
        let t = hits(&s, Vec3::new(5.0, 5.0, 0.0), -Vec3::Y);
        assert!((5.0 - t[0] - 0.75).abs() < 0.01, "{t:?}");
    }

    #[test]
    fn b_spline_passes_near_its_control_spheres() {
        let s = sweep(
            SphereSweepKind::BSpline,
            (0..5)
                .map(|i| (Vec3::new(i as f64, 0.0, 0.0), 0.5))
                .collect(),
        );
        let t = hits(&s, Vec3::new(2.0, 5.0, 0.0), -Vec3::Y);
        assert!((t[0] - 4.5).abs() < 1e-6, "{t:?}");
        assert!(s.inside(Vec3::new(2.0, 0.0, 0.2)));
    }
}
