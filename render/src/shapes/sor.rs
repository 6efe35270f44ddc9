//! `sor`: a surface of revolution about the y axis whose squared radius is, between the
//! heights of consecutive points, a cubic in y fitted (as POV-Ray fits it) to the two
//! points' radii and to slopes taken from their neighbours. Along a ray, r² − f(y) is a
//! cubic in the distance, solved with POV-Ray's solver dispatch; unless `open`, discs
//! close the base and the cap.

use super::LocalHits;
use crate::math::polysolve;
use crate::math::sturm::MAX_ORDER;
use crate::math::{Aabb, Ray, Vec3};
use lang::ast;

/// POV-Ray's sor `DEPTH_TOLERANCE`, and its `EPSILON` (below which a coefficient is 0).
const DEPTH_TOLERANCE: f64 = 1e-4;
const EPSILON: f64 = 1e-10;

/// The `uv_mapping` slot of a hit on the base disc, and on the cap disc; a hit on the
/// curve keeps its segment's index there.
pub const BASE: f64 = -1.0;
pub const CAP: f64 = -2.0;

/// r²(y) = a y³ + b y² + c y + d for y in `h`, radius within `r`.
#[derive(Clone, Copy, Debug)]
struct Piece {
    k: [f64; 4],
    h: (f64, f64),
    r: (f64, f64),
}

impl Piece {
    fn r2(&self, y: f64) -> f64 {
        ((self.k[0] * y + self.k[1]) * y + self.k[2]) * y + self.k[3]
    }
    fn slope(&self, y: f64) -> f64 {
        (3.0 * self.k[0] * y + 2.0 * self.k[1]) * y + self.k[2]
    }
}

#[derive(Clone, Debug)]
pub struct Sor {
    pieces: Vec<Piece>,
    radius: f64,
    height: (f64, f64),
    /// Squared radii of the closing discs (`None` when `open`).
    discs: Option<(f64, f64)>,
    sturm: bool,
}

impl Sor {
    /// `None` when fewer than four points or a singular fit (the parser reports those).
    pub fn new(s: &ast::Sor) -> Option<Sor> {
        let pieces: Vec<Piece> = s.points.windows(4).map(fit).collect::<Option<_>>()?;
        let first = pieces.first()?;
        let last = pieces.last()?;
        let height = (
            pieces.iter().map(|p| p.h.0).fold(f64::INFINITY, f64::min),
            pieces
                .iter()
                .map(|p| p.h.1)
                .fold(f64::NEG_INFINITY, f64::max),
        );
        let radius = pieces.iter().map(|p| p.r.1).fold(0.0, f64::max);
        let discs = (!s.open).then(|| (first.r2(first.h.0).max(0.0), last.r2(last.h.1).max(0.0)));
        Some(Sor {
            pieces,
            radius,
            height,
            discs,
            sturm: s.sturm,
        })
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let (p, d) = (ray.origin, ray.dir);
        let r2 = self.radius;
        if (d.y >= 0.0 && p.y > self.height.1)
            || (d.y <= 0.0 && p.y < self.height.0)
            || (d.x >= 0.0 && p.x > r2)
            || (d.x <= 0.0 && p.x < -r2)
        {
            return;
        }
        let a = d.x * d.x + d.z * d.z;
        let cross = (p.x * d.z - p.z * d.x).abs();
        if (if a > 0.0 { cross / a.sqrt() } else { cross }) > r2 {
            return;
        }
        self.intersect_discs(ray, out);
        let mut push = |k: f64, n: Vec3, segment: usize| {
            if out.in_world_range(k, DEPTH_TOLERANCE) {
                out.push_uv(k, n, [segment as f64, 0.0]);
            }
        };
        let (dy, py) = (d.y, p.y);
        for (i, piece) in self.pieces.iter().enumerate() {
            if !reaches_heights(py, dy, piece.h) {
                continue;
            }
            let [ka, kb, kc, kd] = piece.k;
            let cubic = [
                ka * dy * dy * dy,
                dy * dy * (3.0 * ka * py + kb) - a,
                dy * (py * (3.0 * ka * py + 2.0 * kb) + kc) - 2.0 * (p.x * d.x + p.z * d.z),
                py * (py * (ka * py + kb) + kc) + kd - p.x * p.x - p.z * p.z,
            ];
            let mut roots = [0.0; MAX_ORDER];
            let count = polysolve::solve(&cubic, self.sturm, 0.0, &mut roots);
            for &k in &roots[..count] {
                let h = py + k * dy;
                if h >= piece.h.0 && h <= piece.h.1 {
                    let q = ray.at(k);
                    push(k, Vec3::new(q.x, -0.5 * piece.slope(q.y), q.z), i);
                }
            }
        }
    }

    /// The base and cap discs of a closed sor.
    fn intersect_discs(&self, ray: &Ray, out: &mut LocalHits) {
        let Some((base, cap)) = self.discs else {
            return;
        };
        let (p, d) = (ray.origin, ray.dir);
        if d.y.abs() <= EPSILON {
            return;
        }
        for (r2, y, n, which) in [
            (base, self.height.0, -Vec3::Y, BASE),
            (cap, self.height.1, Vec3::Y, CAP),
        ] {
            if r2 <= DEPTH_TOLERANCE {
                continue;
            }
            let k = (y - p.y) / d.y;
            let (u, v) = (p.x + k * d.x, p.z + k * d.z);
            if u * u + v * v <= r2 && out.in_world_range(k, DEPTH_TOLERANCE) {
                out.push_uv(k, n, [which, 0.0]);
            }
        }
    }

    /// Inside when within the radius the first segment covering the height gives.
    pub fn inside(&self, p: Vec3) -> bool {
        if p.y < self.height.0 || p.y > self.height.1 {
            return false;
        }
        let r2 = p.x * p.x + p.z * p.z;
        if r2 > self.radius * self.radius {
            return false;
        }
        self.pieces
            .iter()
            .find(|pc| p.y >= pc.h.0 && p.y <= pc.h.1)
            .is_some_and(|pc| r2 <= pc.r2(p.y))
    }

    /// The `uv_mapping` v of object-space point `p` on the part `which` (a segment's
    /// index, [`BASE`] or [`CAP`]): on the curve the segments share 0..1 equally, each
    /// by height; the discs, as in POV-Ray, run from -1 at the axis to 0 at the rim
    /// (base) and from 2 to 1 (cap).
    pub fn uv_v(&self, p: Vec3, which: f64) -> f64 {
        let r = (p.x * p.x + p.z * p.z).sqrt();
        let (base, cap) = self.discs.unwrap_or((0.0, 0.0));
        if which == BASE {
            return r / base.sqrt() - 1.0;
        }
        if which == CAP {
            return 2.0 - r / cap.sqrt();
        }
        let n = self.pieces.len() as f64;
        let i = which.max(0.0) as usize;
        let Some(piece) = self.pieces.get(i) else {
            return 0.0;
        };
        let (h0, h1) = piece.h;
        ((p.y - h0) / (h1 - h0) + i as f64) / n
    }

    pub fn bounds(&self) -> Aabb {
        let r = self.radius;
        Aabb::new(
            Vec3::new(-r, self.height.0, -r),
            Vec3::new(r, self.height.1, r),
        )
    }
}

/// Whether a ray from height `py` along `dy` can be at a height in `h` for t > 0.
fn reaches_heights(py: f64, dy: f64, h: (f64, f64)) -> bool {
    let margin = 1e-7 * (1.0 + h.0.abs().max(h.1.abs()));
    !((dy >= 0.0 && py > h.1 + margin) || (dy <= 0.0 && py < h.0 - margin))
}

/// The cubic r²(y) through points 1 and 2 of `w`, with slopes d(r²)/dy = 2 r dr/dy where
/// dr/dy is the chord slope from the point before to the point after.
fn fit(w: &[[f64; 2]]) -> Option<Piece> {
    let [p0, p1, p2, p3] = [w[0], w[1], w[2], w[3]];
    let rhs = [
        p1[0] * p1[0],
        p2[0] * p2[0],
        2.0 * p1[0] * (p2[0] - p0[0]) / (p2[1] - p0[1]),
        2.0 * p2[0] * (p3[0] - p1[0]) / (p3[1] - p1[1]),
    ];
    let row = |y: f64| [y * y * y, y * y, y, 1.0];
    let slope = |y: f64| [3.0 * y * y, 2.0 * y, 1.0, 0.0];
    let m = [row(p1[1]), row(p2[1]), slope(p1[1]), slope(p2[1])];
    let k = solve4(m, rhs)?.map(|c| if c.abs() < EPSILON { 0.0 } else { c });
    let h = (p1[1], p2[1]);
    let mut piece = Piece {
        k,
        h,
        r: (p1[0].min(p2[0]), p1[0].max(p2[0])),
    };
    // Widen the radius range to r² extremes inside the segment.
    let mut roots = [0.0; MAX_ORDER];
    let deriv = [3.0 * k[0], 2.0 * k[1], k[2]];
    let n = polysolve::solve(&deriv, false, 0.0, &mut roots);
    for &y in roots[..n].iter().filter(|&&y| y >= h.0 && y <= h.1) {
        let r = piece.r2(y).sqrt();
        piece.r = (piece.r.0.min(r), piece.r.1.max(r));
    }
    Some(piece)
}

/// Gaussian elimination with partial pivoting; `None` when singular or not finite.
fn solve4(mut m: [[f64; 4]; 4], mut b: [f64; 4]) -> Option<[f64; 4]> {
    for col in 0..4 {
        let pivot = (col..4).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[pivot][col] == 0.0 || m[pivot][col].is_nan() {
            return None;
        }
        m.swap(col, pivot);
        b.swap(col, pivot);
        let (top, rest) = m.split_at_mut(col + 1);
        let pivot_row = top[col];
        for (r, row) in rest.iter_mut().enumerate() {
            let f = row[col] / pivot_row[col];
            for (x, &p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *x -= f * p;
            }
            b[col + 1 + r] -= f * b[col];
        }
    }
    let mut x = [0.0; 4];
    for r in (0..4).rev() {
        let s: f64 = (r + 1..4).map(|c| m[r][c] * x[c]).sum();
        x[r] = (b[r] - s) / m[r][r];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sor(points: &[[f64; 2]], open: bool) -> Sor {
        Sor::new(&ast::Sor {
            points: points.to_vec(),
            open,
            sturm: false,
        })
        .unwrap()
    }

    #[test]
    fn straight_points_give_a_cylinder_with_caps() {
        let s = sor(&[[1.0, -1.0], [1.0, 0.0], [1.0, 2.0], [1.0, 3.0]], false);
        assert!(s.pieces[0].k[..3].iter().all(|&c| c == 0.0));
        let mut h = LocalHits::default();
        s.intersect(&Ray::new(Vec3::new(-5.0, 1.0, 0.0), Vec3::X), &mut h);
        assert_eq!(h.len, 2);
        assert!((h.t[0] - 4.0).abs() < 1e-9 || (h.t[1] - 4.0).abs() < 1e-9);
        let mut h = LocalHits::default();
        s.intersect(&Ray::new(Vec3::new(0.2, 5.0, 0.0), -Vec3::Y), &mut h);
        assert_eq!(h.len, 2, "{h:?}");
        assert!(s.inside(Vec3::new(0.5, 1.0, 0.5)) && !s.inside(Vec3::new(0.0, 2.5, 0.0)));
        let open = sor(&[[1.0, -1.0], [1.0, 0.0], [1.0, 2.0], [1.0, 3.0]], true);
        let mut h = LocalHits::default();
        open.intersect(&Ray::new(Vec3::new(0.2, 5.0, 0.0), -Vec3::Y), &mut h);
        assert_eq!(h.len, 0);
    }

    #[test]
    fn fitted_cubic_passes_through_its_points() {
        let pts = [[0.5, 0.0], [1.0, 1.0], [0.5, 2.0], [1.5, 3.0], [0.2, 4.0]];
        let s = sor(&pts, false);
        for (piece, w) in s.pieces.iter().zip(pts.windows(4)) {
            assert!((piece.r2(w[1][1]) - w[1][0] * w[1][0]).abs() < 1e-9);
            assert!((piece.r2(w[2][1]) - w[2][0] * w[2][0]).abs() < 1e-9);
        }
        assert!(s.radius >= 1.0);
    }

    #[test]
    fn uv_v_shares_the_segments_and_rings_the_discs() {
        // Radius 1 from y = 0 to 2 and on to 3: two segments.
        let s = sor(
            &[[1.0, -1.0], [1.0, 0.0], [1.0, 2.0], [1.0, 3.0], [1.0, 4.0]],
            false,
        );
        let mut h = LocalHits::default();
        s.intersect(&Ray::new(Vec3::new(-5.0, 2.5, 0.0), Vec3::X), &mut h);
        assert!(
            h.len == 2 && h.uv[..2].iter().all(|uv| uv[0] == 1.0),
            "{h:?}"
        );
        assert!((s.uv_v(Vec3::new(1.0, 1.0, 0.0), 0.0) - 0.25).abs() < 1e-12);
        assert!((s.uv_v(Vec3::new(0.0, 2.5, 1.0), 1.0) - 0.75).abs() < 1e-12);
        let mut h = LocalHits::default();
        s.intersect(&Ray::new(Vec3::new(0.5, 5.0, 0.0), -Vec3::Y), &mut h);
        let mut which: Vec<f64> = h.uv[..h.len].iter().map(|uv| uv[0]).collect();
        which.sort_by(f64::total_cmp);
        assert_eq!(which, [CAP, BASE]);
        assert!((s.uv_v(Vec3::new(0.5, 0.0, 0.0), BASE) + 0.5).abs() < 1e-12);
        assert!((s.uv_v(Vec3::new(0.0, 3.0, 0.25), CAP) - 1.75).abs() < 1e-12);
    }
}
