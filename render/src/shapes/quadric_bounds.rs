//! The bounding box of a clipped quadric, as POV-Ray computes it when it reads
//! `clipped_by` on a quadric: a quadric in normal form (no mixed terms) is bounded
//! across its axis by its own extent (a cylinder's radius, a cone's or hyperboloid's
//! radius at the clip box's ends, a paraboloid's opening) and along it by the clip box.
//! A clipped infinite cylinder thus ends where its clip's box ends, since rays that
//! miss this box never test it.

use super::node::{Leaf, Node};
use super::quadric::Quadric;
use super::Geometry;
use crate::math::aabb::{Aabb, BOUND_HUGE};
use crate::math::Vec3;

/// POV-Ray's `CRITICAL_LENGTH`: boxes longer than this are not worth having.
const CRITICAL_LENGTH: f64 = 1.0e6;
/// POV-Ray's `EPSILON` below which a coefficient counts as zero.
const ZERO: f64 = 1e-10;

/// The world bounds of quadric leaf `l` restricted by `clips`, or `None` when `l` is
/// not a quadric.
pub fn clipped_quadric_bounds(l: &Leaf, clips: &[Node]) -> Option<Aabb> {
    let Geometry::Quadric(q) = &l.geom else {
        return None;
    };
    let world = clips
        .iter()
        .fold(Aabb::INFINITE, |b, c| b.intersection(&clip_box(c)));
    let Some(t) = &l.transform else {
        return Some(bounds_in(q, world));
    };
    // The quadric's coefficients are in object space: bound it there and carry the box
    // back (exact for translations and scales, a looser box under rotation).
    let local = world.transformed(&t.inverse());
    Some(bounds_in(q, local).transformed(t))
}

/// What a clip contributes: its bounds, or for an axis-aligned plane its half-space.
fn clip_box(c: &Node) -> Aabb {
    let Node::Leaf(l) = c else {
        return c.bounds();
    };
    match (&l.geom, &l.transform, l.inverse) {
        (Geometry::Plane(p), None, false) => half_space(p.normal, p.distance),
        _ => l.bounds,
    }
}

/// The box of `n·p <= d` when `n` is along an axis; infinite otherwise.
fn half_space(n: Vec3, d: f64) -> Aabb {
    let mut b = Aabb::INFINITE;
    let n = n.to_array();
    for k in 0..3 {
        let (i, j) = others(k);
        if n[i].abs() < ZERO && n[j].abs() < ZERO && n[k] != 0.0 {
            let at = d / n[k];
            let (mut lo, mut hi) = (b.min.to_array(), b.max.to_array());
            if n[k] > 0.0 {
                hi[k] = at;
            } else {
                lo[k] = at;
            }
            b = Aabb::new(Vec3::from_array(lo), Vec3::from_array(hi));
        }
    }
    b
}

fn others(k: usize) -> (usize, usize) {
    ((k + 1) % 3, (k + 2) % 3)
}

/// The quadric's box inside `clip` (both in the quadric's space).
fn bounds_in(q: &Quadric, clip: Aabb) -> Aabb {
    let clean = |v: f64| if v.abs() < ZERO { 0.0 } else { v };
    let mixed = q.mixed.to_array().map(clean);
    if mixed.iter().any(|&m| m != 0.0) {
        return clip;
    }
    let mut sq = q.squares.to_array().map(clean);
    let mut lin = q.linear.to_array().map(|v| clean(v / 2.0));
    let mut j = clean(q.constant);
    let shift = centre(&sq, &mut lin, &mut j);
    if sq[0] < 0.0 {
        sq = sq.map(|v| -v);
        lin = lin.map(|v| -v);
        j = -j;
    }
    let lo = (clip.min - shift).to_array();
    let hi = (clip.max - shift).to_array();
    let mut own = Extent::unbounded();
    own.normal_form(&sq, &lin, j, &lo, &hi);
    let min = Vec3::from_array(own.min).max(Vec3::from_array(lo));
    let max = Vec3::from_array(own.max).min(Vec3::from_array(hi));
    let b = Aabb::new(min + shift, max + shift);
    let d = b.max - b.min;
    if d.x > CRITICAL_LENGTH || d.y > CRITICAL_LENGTH || d.z > CRITICAL_LENGTH {
        return Aabb::INFINITE;
    }
    b
}

/// Moves the quadric's centre to the origin where it has one (updating the half linear
/// terms `lin` and the constant `j`) and returns the shift.
fn centre(sq: &[f64; 3], lin: &mut [f64; 3], j: &mut f64) -> Vec3 {
    if lin.iter().all(|&v| v == 0.0) {
        return Vec3::ZERO;
    }
    let mut t = [0.0; 3];
    for k in 0..3 {
        t[k] = if sq[k] != 0.0 {
            -lin[k] / sq[k]
        } else if lin[k] != 0.0 {
            *j / (2.0 * lin[k])
        } else {
            0.0
        };
    }
    for k in 0..3 {
        lin[k] += sq[k] * t[k];
    }
    for k in 0..3 {
        *j -= t[k] * (sq[k] * t[k] + 2.0 * lin[k]);
    }
    Vec3::from_array(t)
}

/// A box being narrowed axis by axis.
struct Extent {
    min: [f64; 3],
    max: [f64; 3],
}

impl Extent {
    fn unbounded() -> Extent {
        Extent {
            min: [-BOUND_HUGE / 2.0; 3],
            max: [BOUND_HUGE / 2.0; 3],
        }
    }

    fn across(&mut self, axis: usize, r: f64) {
        self.min[axis] = -r;
        self.max[axis] = r;
    }

    /// The extent of `sq·p² + 2 lin·p + j = 0` (with `sq[0] >= 0`), given the clip box's
    /// ends `lo`, `hi` along each axis: ellipsoids, cylinders, cones, hyperboloids and
    /// paraboloids; other quadrics stay unbounded.
    fn normal_form(&mut self, sq: &[f64; 3], lin: &[f64; 3], j: f64, lo: &[f64; 3], hi: &[f64; 3]) {
        let [a, e, h] = *sq;
        if a > 0.0 && e > 0.0 && h > 0.0 && j < 0.0 {
            for (k, s) in sq.iter().enumerate() {
                self.across(k, (-j / s).sqrt());
            }
        }
        for k in 0..3 {
            let (i, l) = others(k);
            // A cylinder along k.
            if sq[k] == 0.0 && sq[i] > 0.0 && sq[l] > 0.0 && j < 0.0 {
                self.across(i, (-j / sq[i]).sqrt());
                self.across(l, (-j / sq[l]).sqrt());
            }
        }
        self.cones_and_hyperboloids(sq, j, lo, hi);
        self.paraboloids(sq, lin, j, lo, hi);
    }

    /// Radii across axis `k` at its two clip ends, the larger of each pair kept.
    fn across_at_ends(
        &mut self,
        k: usize,
        lo: &[f64; 3],
        hi: &[f64; 3],
        r: impl Fn(f64, usize) -> f64,
    ) {
        let (i, l) = others(k);
        self.across(i, r(lo[k], i).max(r(hi[k], i)));
        self.across(l, r(lo[k], l).max(r(hi[k], l)));
    }

    fn cones_and_hyperboloids(&mut self, sq: &[f64; 3], j: f64, lo: &[f64; 3], hi: &[f64; 3]) {
        let [a, e, h] = *sq;
        // Cones x² / a² ... = 0 along the axis whose sign differs from the others'.
        let cone_axis = match (e < 0.0, h < 0.0) {
            _ if a <= 0.0 || e == 0.0 || h == 0.0 || j != 0.0 => None,
            (true, true) => Some(0),
            (true, false) => Some(1),
            (false, true) => Some(2),
            (false, false) => None,
        };
        if let Some(k) = cone_axis {
            let scale = |v: f64, i: usize| (v * (sq[k] / sq[i]).abs().sqrt()).abs();
            self.across_at_ends(k, lo, hi, scale);
        }
        // Hyperboloids, with POV-Ray's unit constant in the radius.
        if a > 0.0 && e < 0.0 && h < 0.0 && j > 0.0 {
            self.across_at_ends(0, lo, hi, |x, i| (-(1.0 + a * x * x) / sq[i]).sqrt());
        }
        if a > 0.0 && e < 0.0 && h > 0.0 && j < 0.0 {
            self.across_at_ends(1, lo, hi, |y, i| ((1.0 - e * y * y) / sq[i]).sqrt());
        }
        if a > 0.0 && e > 0.0 && h < 0.0 && j < 0.0 {
            self.across_at_ends(2, lo, hi, |z, i| ((1.0 - h * z * z) / sq[i]).sqrt());
        }
    }

    /// Paraboloids opening along axis k: bounded across by the radius at the clip ends
    /// and along k by the vertex on its closed side.
    fn paraboloids(&mut self, sq: &[f64; 3], lin: &[f64; 3], j: f64, lo: &[f64; 3], hi: &[f64; 3]) {
        for k in 0..3 {
            let (i, l) = others(k);
            let g = lin[k];
            if !(sq[k] == 0.0 && g != 0.0 && sq[i] * sq[l] > 0.0 && j == 0.0) {
                continue;
            }
            // The side of the vertex the paraboloid lies on.
            let positive = g * sq[i] < 0.0;
            let from = if positive { lo[k].max(0.0) } else { lo[k] };
            let to = if positive { hi[k] } else { hi[k].min(0.0) };
            let r = |v: f64, m: usize| (2.0 * g * v / sq[m]).abs().sqrt();
            self.across(i, r(from, i).max(r(to, i)));
            self.across(l, r(from, l).max(r(to, l)));
            if positive {
                self.min[k] = lo[k].max(0.0);
            } else {
                self.max[k] = hi[k].min(0.0);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quadric(squares: Vec3, linear: Vec3, constant: f64) -> Quadric {
        Quadric {
            squares,
            mixed: Vec3::ZERO,
            linear,
            constant,
        }
    }

    fn clip() -> Aabb {
        Aabb::new(Vec3::splat(-3.0), Vec3::new(3.0, 2.0, 3.0))
    }

    #[test]
    fn a_clipped_cylinder_is_its_radius_wide_and_its_clip_long() {
        let cyl = quadric(Vec3::new(1.0, 0.0, 1.0), Vec3::ZERO, -1.0);
        let b = bounds_in(&cyl, clip());
        assert_eq!(
            b,
            Aabb::new(Vec3::new(-1.0, -3.0, -1.0), Vec3::new(1.0, 2.0, 1.0))
        );
        // Moved by linear terms: (x - 2)² + z² = 1.
        let moved = quadric(Vec3::new(1.0, 0.0, 1.0), Vec3::new(-4.0, 0.0, 0.0), 3.0);
        let b = bounds_in(&moved, Aabb::new(Vec3::splat(-5.0), Vec3::splat(5.0)));
        assert!(
            (b.min.x - 1.0).abs() < 1e-12 && (b.max.x - 3.0).abs() < 1e-12,
            "{b:?}"
        );
        assert_eq!((b.min.y, b.max.y), (-5.0, 5.0));
    }

    #[test]
    fn a_cone_is_as_wide_as_at_its_clip_ends() {
        let cone = quadric(Vec3::new(1.0, -1.0, 1.0), Vec3::ZERO, 0.0);
        let b = bounds_in(&cone, clip());
        assert_eq!((b.min.x, b.max.x, b.max.z), (-3.0, 3.0, 3.0));
        let unclipped = bounds_in(&cone, Aabb::INFINITE);
        assert_eq!(unclipped, Aabb::INFINITE, "too long to be worth a box");
    }

    #[test]
    fn mixed_terms_leave_the_clip_box_and_planes_bound_half_spaces() {
        let mut q = quadric(Vec3::new(1.0, 0.0, 1.0), Vec3::ZERO, -1.0);
        q.mixed = Vec3::new(0.5, 0.0, 0.0);
        assert_eq!(bounds_in(&q, clip()), clip());
        let below = half_space(Vec3::Y, 2.0);
        assert_eq!((below.max.y, below.min.x), (2.0, -BOUND_HUGE / 2.0));
        let above = half_space(-Vec3::Y, 1.0);
        assert_eq!(above.min.y, -1.0);
        assert_eq!(
            half_space(Vec3::new(1.0, 1.0, 0.0).normalize(), 1.0),
            Aabb::INFINITE
        );
    }
}
