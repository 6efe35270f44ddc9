//! `parametric { function {x(u,v)}, function {y(u,v)}, function {z(u,v)} <u1,v1>, <u2,v2> }`:
//! the surface traced as POV-Ray 3.7 traces it. The (u, v) rectangle is subdivided,
//! longer side first; for each piece, `max_gradient` bounds each coordinate function
//! from its corner values, and the piece is dropped when the ray's slabs through
//! those bounds miss each other, the container span or the nearest hit so far. A piece
//! smaller than `accuracy` gives a hit at its near slab. `precompute` stores the bounds
//! of the first levels. There is no inside, and the normal is the cross product of
//! forward differences in u and v.

use super::fn_stack::with_stack;
use super::isosurface::{box_span, sphere_span};
use super::LocalHits;
use crate::math::{Aabb, Ray, Vec3};
use lang::ast::Container;
use lang::function::Function;
use std::sync::Arc;

const EPSILON: f64 = 1e-10;
/// The cap on sector numbers (which index the precomputed bounds).
const MAX_SECTOR: u64 = 10_000_000;
/// POV-Ray's subdivision stack holds 32 pieces; a deeper one is taken as small enough.
const STACK: usize = 32;

type Uv = [f64; 2];

#[derive(Clone, Debug)]
pub struct Parametric {
    functions: [Arc<Function>; 3],
    u_range: (f64, f64),
    v_range: (f64, f64),
    container: Container,
    max_gradient: f64,
    accuracy: f64,
    /// Per coordinate, the precomputed (low, high) bounds by sector number.
    precomputed: [Option<Vec<(f64, f64)>>; 3],
}

/// One piece of the (u, v) rectangle waiting to be examined.
#[derive(Clone, Copy, Default)]
struct Piece {
    lo: Uv,
    hi: Uv,
    sector: u64,
}

impl Parametric {
    pub fn new(p: &lang::ast::Parametric, functions: [Arc<Function>; 3]) -> Parametric {
        let mut par = Parametric {
            functions,
            u_range: p.u_range,
            v_range: p.v_range,
            container: p.contained_by,
            max_gradient: p.max_gradient,
            accuracy: p.accuracy,
            precomputed: [None, None, None],
        };
        if let Some((depth, axes)) = p.precompute {
            if (1..=20).contains(&depth) {
                par.precompute(depth, axes);
            }
        }
        par
    }

    fn eval(&self, k: usize, uv: Uv, stack: &mut Vec<f64>) -> f64 {
        self.functions[k].eval(&uv, stack)
    }

    /// Bounds of coordinate `k` over the piece `[lo, hi]`: the corner values (less the
    /// accuracy, as POV-Ray has it) widened by what `max_gradient` allows along each
    /// edge, then across.
    fn interval(&self, k: usize, lo: Uv, hi: Uv, stack: &mut Vec<f64>) -> (f64, f64) {
        let a = self.accuracy;
        let f00 = self.eval(k, lo, stack) - a;
        let f01 = self.eval(k, [lo[0], hi[1]], stack) - a;
        let f10 = self.eval(k, [hi[0], lo[1]], stack) - a;
        let f11 = self.eval(k, hi, stack) - a;
        let g = self.max_gradient;
        let (dv, du) = (hi[1] - lo[1], hi[0] - lo[0]);
        let (min0, max0) = widen(dv, f00, f01, g);
        let (min1, max1) = widen(dv, f10, f11, g);
        (widen(du, min0, min1, g).0, widen(du, max0, max1, g).1)
    }

    fn precompute(&mut self, depth: u32, axes: [bool; 3]) {
        let count = 1usize << depth;
        let last = 1u64 << (depth - 1);
        let mut tables: [Option<Vec<(f64, f64)>>; 3] =
            axes.map(|on| on.then(|| vec![(0.0, 0.0); count]));
        let lo = [self.u_range.0, self.v_range.0];
        let hi = [self.u_range.1, self.v_range.1];
        with_stack(|s| self.fill(1, last, lo, hi, &mut tables, s));
        self.precomputed = tables;
    }

    /// Precomputes sector `n` (and its children up to sector `last`).
    fn fill(
        &self,
        n: u64,
        last: u64,
        lo: Uv,
        hi: Uv,
        t: &mut [Option<Vec<(f64, f64)>>; 3],
        s: &mut Vec<f64>,
    ) {
        if n >= last {
            for (k, table) in t.iter_mut().enumerate() {
                if let Some(table) = table {
                    table[n as usize] = self.interval(k, lo, hi, s);
                }
            }
            return;
        }
        let ((lo_a, hi_a), (lo_b, hi_b)) = halves(lo, hi, split_axis(lo, hi));
        self.fill(2 * n, last, lo_a, hi_a, t, s);
        self.fill(2 * n + 1, last, lo_b, hi_b, t, s);
        for table in t.iter_mut().flatten() {
            let (a, b) = (table[2 * n as usize], table[2 * n as usize + 1]);
            table[n as usize] = (a.0.min(b.0), a.1.max(b.1));
        }
    }

    fn bounds_of(&self, k: usize, piece: &Piece, s: &mut Vec<f64>) -> (f64, f64) {
        match &self.precomputed[k] {
            Some(t) if (piece.sector as usize) < t.len() && piece.sector > 0 => {
                t[piece.sector as usize]
            }
            _ => self.interval(k, piece.lo, piece.hi, s),
        }
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let scale = out.per_world;
        let (o, d) = (ray.origin, ray.dir * scale);
        let span = match self.container {
            Container::Box { min, max } => box_span(o, d, min, max).map(|(a, b, _, _)| (a, b)),
            Container::Sphere { center, radius } => {
                sphere_span(ray, center, radius).map(|(a, b)| (a / scale, b / scale))
            }
        };
        let Some((mut near, far)) = span else {
            return;
        };
        if near == far {
            near = 0.0;
        }
        near += 4.0 * self.accuracy;
        if near > far {
            return;
        }
        let found = with_stack(|s| self.search(o, d, (near, far), s));
        if let Some((t, uv)) = found {
            let n = with_stack(|s| self.normal(uv, s));
            out.push_uv(t * scale, n, uv);
        }
    }

    /// The nearest hit in world distance within `(near, far)`, with its (u, v).
    fn search(
        &self,
        p: Vec3,
        d: Vec3,
        (near, far): (f64, f64),
        s: &mut Vec<f64>,
    ) -> Option<(f64, Uv)> {
        let mut stack = [Piece::default(); STACK];
        stack[0] = Piece {
            lo: [self.u_range.0, self.v_range.0],
            hi: [self.u_range.1, self.v_range.1],
            sector: 1,
        };
        let mut top = 1;
        let mut best: Option<(f64, Uv)> = None;
        while top > 0 {
            let piece = stack[top - 1];
            let axis = split_axis(piece.lo, piece.hi);
            let mut len = piece.hi[axis] - piece.lo[axis];
            let limit = best.map_or(f64::INFINITY, |b| b.0);
            let Some((entry, slab_len)) = self.slabs(p, d, (near, far), limit, &piece, s) else {
                top -= 1;
                continue;
            };
            len = len.min(slab_len);
            if len < self.accuracy || top == STACK {
                if entry < limit && entry > near {
                    best = Some((entry, piece.lo));
                }
                top -= 1;
                continue;
            }
            let sector = (piece.sector * 2).min(MAX_SECTOR);
            let ((lo_a, hi_a), (lo_b, hi_b)) = halves(piece.lo, piece.hi, axis);
            stack[top - 1] = Piece {
                lo: lo_b,
                hi: hi_b,
                sector: sector + 1,
            };
            stack[top] = Piece {
                lo: lo_a,
                hi: hi_a,
                sector,
            };
            top += 1;
        }
        best.filter(|b| b.0 < far)
    }

    /// The ray's slabs through the piece's x, y and z bounds, tested against each other,
    /// the container span and the nearest hit so far: the distance of the last slab's
    /// entry and the longest slab, or `None` to drop the piece.
    fn slabs(
        &self,
        p: Vec3,
        d: Vec3,
        (near, far): (f64, f64),
        limit: f64,
        piece: &Piece,
        s: &mut Vec<f64>,
    ) -> Option<(f64, f64)> {
        let mut entry = 0.0;
        let mut longest = 0.0f64;
        let mut seen: [Option<(f64, f64)>; 2] = [None, None];
        for k in 0..3 {
            let (lo, hi) = self.bounds_of(k, piece, s);
            if d[k].abs() < EPSILON {
                if hi < p[k] || lo > p[k] {
                    return None;
                }
                continue;
            }
            let (a, b) = ((hi - p[k]) / d[k], (lo - p[k]) / d[k]);
            let (t0, t1) = if a > b { (b, a) } else { (a, b) };
            if t0 > far || t1 < near {
                return None;
            }
            entry = t0;
            if entry > limit {
                return None;
            }
            if seen[..k.min(2)]
                .iter()
                .flatten()
                .any(|&(s0, s1)| t0 > s1 || t1 < s0)
            {
                return None;
            }
            if k < 2 {
                seen[k] = Some((t0, t1));
            }
            longest = longest.max(t1 - t0);
        }
        Some((entry, longest))
    }

    fn normal(&self, uv: Uv, s: &mut Vec<f64>) -> Vec3 {
        let h = self.accuracy;
        let at = |q: Uv, s: &mut Vec<f64>| {
            Vec3::new(self.eval(0, q, s), self.eval(1, q, s), self.eval(2, q, s))
        };
        let p = at(uv, s);
        let du = at([uv[0] + h, uv[1]], s) - p;
        let dv = at([uv[0], uv[1] + h], s) - p;
        du.cross(dv)
    }

    /// Parametric surfaces have no inside in POV-Ray.
    pub fn inside(&self, _p: Vec3) -> bool {
        false
    }

    pub fn bounds(&self) -> Aabb {
        match self.container {
            Container::Box { min, max } => Aabb::new(min, max),
            Container::Sphere { center, radius } => {
                Aabb::new(center - Vec3::splat(radius), center + Vec3::splat(radius))
            }
        }
    }
}

/// Bounds on a function with end values `a`, `b` over a length `dx` given its
/// gradient bound: the ends widened by what the slope left over could reach.
fn widen(dx: f64, a: f64, b: f64, gradient: f64) -> (f64, f64) {
    let dy = (a - b).abs();
    let ofs = (gradient * (dx - dy / gradient) / 2.0).max(0.0);
    (a.min(b) - ofs, a.max(b) + ofs)
}

/// v when the piece is taller in v than wide in u, else u.
fn split_axis(lo: Uv, hi: Uv) -> usize {
    usize::from(hi[1] - lo[1] > hi[0] - lo[0])
}

/// The lower and upper halves of a piece along `axis`.
fn halves(lo: Uv, hi: Uv, axis: usize) -> ((Uv, Uv), (Uv, Uv)) {
    let mid = (lo[axis] + hi[axis]) / 2.0;
    let (mut hi_a, mut lo_b) = (hi, lo);
    hi_a[axis] = mid;
    lo_b[axis] = mid;
    ((lo, hi_a), (lo_b, hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use lang::ast::Shape;

    fn parse(body: &str) -> Parametric {
        let text = format!("parametric {{ {body} }}");
        let out = lang::parse_str("p.pov", &text, &lang::ParseOptions::default());
        let scene = out.scene.expect("scene parses");
        let Shape::Parametric(p) = &scene.objects[0].shape else {
            panic!("not a parametric");
        };
        let f = p.functions.clone().map(|f| f.expect("compiles"));
        Parametric::new(p, f)
    }

    #[test]
    fn a_flat_square_is_hit_within_accuracy() {
        let plane = "function { u }, function { v }, function { 0.25 } <-0.5, -0.5>, <0.5, 0.5>";
        for p in [
            parse(plane),
            parse(&format!("{plane} precompute 6, x, y, z")),
        ] {
            let mut out = LocalHits::default();
            p.intersect(&Ray::new(Vec3::new(0.1, 0.2, -5.0), Vec3::Z), &mut out);
            assert_eq!(out.len, 1);
            assert!((out.t[0] - 5.25).abs() < 5e-3, "{}", out.t[0]);
            assert!(out.n[0].normalize().z.abs() > 0.999);
            // The hit keeps the (u, v) of the piece it was found in: near (0.1, 0.2).
            let [u, v] = out.uv[0];
            assert!((u - 0.1).abs() < 0.01 && (v - 0.2).abs() < 0.01, "{u} {v}");
            let mut miss = LocalHits::default();
            p.intersect(&Ray::new(Vec3::new(0.7, 0.2, -5.0), Vec3::Z), &mut miss);
            assert_eq!(miss.len, 0);
            assert!(!p.inside(Vec3::ZERO));
        }
    }

    #[test]
    fn widening_follows_the_gradient() {
        assert_eq!(widen(2.0, 0.0, 0.0, 1.0), (-1.0, 1.0));
        assert_eq!(widen(2.0, 0.0, 2.0, 1.0), (0.0, 2.0));
    }
}
