//! `lathe`: a 2-D spline (x = radius, y = height) turned about the y axis. For each
//! segment the ray's distance from the axis is equated with the spline's radius at the
//! height where the ray is, giving a polynomial in the spline parameter w of twice the
//! spline's degree (POV-Ray's formulation, solved with its solver dispatch). Segments the
//! ray cannot reach (by their height and radius ranges) are skipped, which only saves
//! work: POV-Ray does the same with its bounding cylinders.

use super::spline2d::{self, Segment};
use super::LocalHits;
use crate::math::polysolve;
use crate::math::sturm::MAX_ORDER;
use crate::math::{Aabb, Ray, Vec3};
use lang::ast::{self, SplineKind};

/// POV-Ray's lathe `DEPTH_TOLERANCE`, and its `EPSILON`.
const DEPTH_TOLERANCE: f64 = 1e-4;
const EPSILON: f64 = 1e-10;

/// One segment with its ranges of radius (`r`) and height (`h`).
#[derive(Clone, Debug)]
struct Piece {
    seg: Segment,
    r: (f64, f64),
    h: (f64, f64),
}

#[derive(Clone, Debug)]
pub struct Lathe {
    kind: SplineKind,
    pieces: Vec<Piece>,
    radius: (f64, f64),
    height: (f64, f64),
    sturm: bool,
}

impl Lathe {
    /// `None` for a lathe without segments.
    pub fn new(l: &ast::Lathe) -> Option<Lathe> {
        let n = spline2d::span(l.spline);
        let pieces: Vec<Piece> = l
            .segment_starts()
            .filter(|&i| i + n <= l.points.len())
            .map(|i| {
                let p = &l.points[i..i + n];
                let seg = Segment::new(l.spline, p);
                Piece {
                    seg,
                    r: seg.range(l.spline, p, 0),
                    h: seg.range(l.spline, p, 1),
                }
            })
            .collect();
        let fold = |f: fn(&Piece) -> (f64, f64)| {
            pieces
                .iter()
                .map(f)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |a, b| {
                    (a.0.min(b.0), a.1.max(b.1))
                })
        };
        let (radius, height) = (fold(|p| p.r), fold(|p| p.h));
        (!pieces.is_empty()).then_some(Lathe {
            kind: l.spline,
            radius,
            height,
            pieces,
            sturm: l.sturm,
        })
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let (p, d) = (ray.origin, ray.dir);
        let r2 = self.radius.1;
        if (d.y >= 0.0 && p.y > self.height.1)
            || (d.y <= 0.0 && p.y < self.height.0)
            || (d.x >= 0.0 && p.x > r2)
            || (d.x <= 0.0 && p.x < -r2)
        {
            return;
        }
        let ray2 = RayTerms::new(ray);
        if ray2.axis_distance > r2 {
            return;
        }
        for (i, piece) in self.pieces.iter().enumerate() {
            if !ray2.may_reach(piece) {
                continue;
            }
            let eqn = self.equation(&piece.seg, &ray2);
            let mut roots = [0.0; MAX_ORDER];
            let sturm = self.sturm && self.kind != SplineKind::Linear;
            let count = polysolve::solve(&eqn, sturm, 0.0, &mut roots);
            for &w in roots[..count].iter().filter(|w| (0.0..=1.0).contains(*w)) {
                self.push_hits(piece, (i, w), ray, &ray2, out);
            }
        }
    }

    /// `(x(k)² + z(k)²) = fr(w)²` with `y(k) = fw(w)` eliminated, as a polynomial in w
    /// (highest power first): `Dy²·fr(w)² = r·(fw(w) − Py)² + 2·Dy·m·(fw(w) − Py) +
    /// Dy²·(Px² + Pz²)`, rearranged to `r·(fw−Py)² + 2 Dy m (fw−Py) + Dy² (ρ² − fr²) = 0`.
    fn equation(&self, s: &Segment, t: &RayTerms) -> Vec6 {
        let (a, b, c) = (s.a, s.b, s.c);
        let dw = s.d[1] - t.py;
        let (r, m, dy2) = (t.r, t.m, t.dy2);
        let k = 2.0 * t.dy * m;
        let c6 = [
            a[1] * a[1] * r - a[0] * a[0] * dy2,
            2.0 * (a[1] * b[1] * r - a[0] * b[0] * dy2),
            (2.0 * a[1] * c[1] + b[1] * b[1]) * r - (2.0 * a[0] * c[0] + b[0] * b[0]) * dy2,
            2.0 * ((a[1] * dw + b[1] * c[1]) * r - (a[0] * s.d[0] + b[0] * c[0]) * dy2) + a[1] * k,
            (2.0 * b[1] * dw + c[1] * c[1]) * r + b[1] * k
                - (2.0 * b[0] * s.d[0] + c[0] * c[0]) * dy2,
            2.0 * (c[1] * (dw * r + t.dy * m) - c[0] * s.d[0] * dy2),
            dw * (dw * r + k) + dy2 * (t.rho2 - s.d[0] * s.d[0]),
        ];
        let degree = match self.kind {
            SplineKind::Linear => 2,
            SplineKind::Quadratic => 4,
            SplineKind::Cubic | SplineKind::Bezier => 6,
        };
        Vec6 {
            c: c6,
            from: 6 - degree,
        }
    }

    /// The distances where the ray meets segment `i` at parameter w: by the height when
    /// the ray is not horizontal, else by the radius (two crossings). Each keeps i + w
    /// for `uv_mapping`.
    fn push_hits(
        &self,
        piece: &Piece,
        (i, w): (usize, f64),
        ray: &Ray,
        t: &RayTerms,
        out: &mut LocalHits,
    ) {
        let s = &piece.seg;
        let along = i as f64 + w;
        let mut push = |k: f64| {
            if out.in_world_range(k, DEPTH_TOLERANCE) {
                out.push_uv(k, normal(s, w, ray.at(k)), [along, 0.0]);
            }
        };
        if t.dy.abs() > EPSILON {
            push((s.at(w, 1) - t.py) / t.dy);
            return;
        }
        let radius = s.at(w, 0);
        let mut roots = [0.0; MAX_ORDER];
        let quad = [t.r, 2.0 * t.m, t.rho2 - radius * radius];
        let count = polysolve::solve(&quad, false, 0.0, &mut roots);
        roots[..count].iter().for_each(|&k| push(k));
    }

    /// Even-odd count of the outline crossings to the right of the point's radius, at
    /// its height.
    pub fn inside(&self, p: Vec3) -> bool {
        if p.y < self.height.0 || p.y > self.height.1 {
            return false;
        }
        let r = (p.x * p.x + p.z * p.z).sqrt();
        if r < self.radius.0 || r > self.radius.1 {
            return false;
        }
        let mut crossings = 0;
        for piece in &self.pieces {
            if p.y < piece.h.0 - EPSILON || p.y > piece.h.1 + EPSILON {
                continue;
            }
            let s = &piece.seg;
            let cubic = [s.a[1], s.b[1], s.c[1], s.d[1] - p.y];
            let mut roots = [0.0; MAX_ORDER];
            let count = polysolve::solve(&cubic, self.sturm, 0.0, &mut roots);
            crossings += roots[..count]
                .iter()
                .filter(|&&w| (0.0..=1.0).contains(&w) && s.at(w, 0) - r >= 0.0)
                .count();
        }
        crossings % 2 == 1
    }

    /// The `uv_mapping` v of a hit at `along` (segment index plus spline parameter):
    /// the segments share 0..1 equally.
    pub fn uv_v(&self, along: f64) -> f64 {
        (along / self.pieces.len() as f64).min(1.0)
    }

    pub fn bounds(&self) -> Aabb {
        let r = self.radius.1;
        Aabb::new(
            Vec3::new(-r, self.height.0, -r),
            Vec3::new(r, self.height.1, r),
        )
    }
}

/// The curve's tangent turned about the axis: radial part dy/dw, axial part −dr/dw.
fn normal(s: &Segment, w: f64, p: Vec3) -> Vec3 {
    let r2 = p.x * p.x + p.z * p.z;
    if r2 <= EPSILON {
        return Vec3::Y;
    }
    let (dr, dh) = (s.slope(w, 0), s.slope(w, 1));
    Vec3::new(dh * p.x, -dr * r2.sqrt(), dh * p.z)
}

/// Ray terms every segment shares.
struct RayTerms {
    py: f64,
    dy: f64,
    dy2: f64,
    /// Dx² + Dz².
    r: f64,
    /// Dx Px + Dz Pz.
    m: f64,
    /// Px² + Pz².
    rho2: f64,
    /// The ray's closest approach to the y axis.
    axis_distance: f64,
    /// The ray's parameter range (clamped to t ≥ 0) inside a height slab is found from
    /// these.
    ray: Ray,
}

impl RayTerms {
    fn new(ray: &Ray) -> RayTerms {
        let (p, d) = (ray.origin, ray.dir);
        let r = d.x * d.x + d.z * d.z;
        let cross = (p.x * d.z - p.z * d.x).abs();
        RayTerms {
            py: p.y,
            dy: d.y,
            dy2: d.y * d.y,
            r,
            m: d.x * p.x + d.z * p.z,
            rho2: p.x * p.x + p.z * p.z,
            axis_distance: if r > 0.0 { cross / r.sqrt() } else { cross },
            ray: *ray,
        }
    }

    /// Whether the ray passes through the piece's ring of heights and radii at t ≥ 0
    /// (with a margin, so that culling never removes a root the solver would find).
    fn may_reach(&self, piece: &Piece) -> bool {
        let margin = 1e-7 * (1.0 + piece.h.1.abs().max(piece.h.0.abs()));
        let (lo, hi) = (piece.h.0 - margin, piece.h.1 + margin);
        let (t0, t1) = if self.dy.abs() > EPSILON {
            let (a, b) = ((lo - self.py) / self.dy, (hi - self.py) / self.dy);
            (a.min(b).max(0.0), a.max(b))
        } else if self.py >= lo && self.py <= hi {
            (0.0, f64::INFINITY)
        } else {
            return false;
        };
        if t1 < 0.0 {
            return false;
        }
        // Squared axis distance r t² + 2 m t + ρ², smallest on [t0, t1].
        let t = if self.r > 0.0 {
            (-self.m / self.r).clamp(t0, t1)
        } else {
            t0
        };
        let t = if t.is_finite() { t } else { t0 };
        let q = self.ray.at(t);
        let rmax = piece.r.0.abs().max(piece.r.1.abs()) + margin;
        q.x * q.x + q.z * q.z <= rmax * rmax
    }
}

/// Up to seven coefficients, highest power first, of which `c[from..]` are in use.
struct Vec6 {
    c: [f64; 7],
    from: usize,
}

impl std::ops::Deref for Vec6 {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.c[self.from..]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lathe(spline: SplineKind, points: &[[f64; 2]]) -> Lathe {
        Lathe::new(&ast::Lathe {
            spline,
            points: points.to_vec(),
            sturm: false,
        })
        .unwrap()
    }

    fn hits(l: &Lathe, o: Vec3, d: Vec3) -> Vec<f64> {
        let mut h = LocalHits::default();
        l.intersect(&Ray::new(o, d), &mut h);
        let mut t = h.t[..h.len].to_vec();
        t.sort_by(f64::total_cmp);
        t
    }

    #[test]
    fn linear_lathe_cylinder_is_hit_on_its_wall() {
        // A tube of radius 1 from y = 0 to y = 2.
        let l = lathe(SplineKind::Linear, &[[1.0, 0.0], [1.0, 2.0]]);
        let t = hits(&l, Vec3::new(-5.0, 1.0, 0.0), Vec3::X);
        assert_eq!(t.len(), 2);
        assert!(
            (t[0] - 4.0).abs() < 1e-9 && (t[1] - 6.0).abs() < 1e-9,
            "{t:?}"
        );
        // A horizontal ray uses the radius; a slanted one the height.
        let t = hits(&l, Vec3::new(-5.0, 0.0, 0.0), Vec3::new(5.0, 1.0, 0.0));
        assert!((t[0] - (16.0f64 + 0.64).sqrt()).abs() < 1e-9, "{t:?}");
    }

    #[test]
    fn depth_tolerance_is_in_world_units() {
        let l = lathe(SplineKind::Linear, &[[1.0, 0.0], [1.0, 2.0]]);
        // The wall is 5e-4 object units ahead: a hit when object and world agree, too
        // close when a world unit spans 10 object units (the object was scaled by 0.1).
        let ray = Ray::new(Vec3::new(0.9995, 1.0, 0.0), Vec3::X);
        let mut h = LocalHits::default();
        l.intersect(&ray, &mut h);
        assert_eq!(h.len, 1);
        let mut h = LocalHits {
            per_world: 10.0,
            ..LocalHits::default()
        };
        l.intersect(&ray, &mut h);
        assert_eq!(h.len, 0);
    }

    #[test]
    fn closed_outline_has_an_inside() {
        // A square ring: radius 1 … 2, height 0 … 1.
        let pts = [[1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 0.0]];
        let l = lathe(SplineKind::Linear, &pts);
        assert!(l.inside(Vec3::new(1.5, 0.5, 0.0)));
        assert!(l.inside(Vec3::new(0.0, 0.5, -1.5)));
        assert!(!l.inside(Vec3::new(0.5, 0.5, 0.0)));
        let t = hits(&l, Vec3::new(0.0, 0.5, -5.0), Vec3::Z);
        assert_eq!(t.len(), 4, "{t:?}");
        let mut h = LocalHits::default();
        l.intersect(&Ray::new(Vec3::new(-5.0, 0.5, 0.0), Vec3::X), &mut h);
        let nearest = (0..h.len)
            .min_by(|&a, &b| h.t[a].total_cmp(&h.t[b]))
            .unwrap();
        assert!((h.n[nearest].normalize() - -Vec3::X).length() < 1e-9);
    }

    #[test]
    fn bezier_quarter_circle_matches_a_sphere() {
        // Cubic Bézier approximation of a unit quarter circle, r from 1 to 0.
        let k = 0.552_284_749_8;
        let pts = [[0.0, -1.0], [k, -1.0], [1.0, -k], [1.0, 0.0]];
        let l = lathe(SplineKind::Bezier, &pts);
        let t = hits(&l, Vec3::new(-5.0, -0.5, 0.0), Vec3::X);
        let want = 5.0 - (1.0f64 - 0.25).sqrt();
        assert!((t[0] - want).abs() < 1e-3, "{t:?}");
        for sturm in [false, true] {
            let mut s = l.clone();
            s.sturm = sturm;
            assert!(s.inside(Vec3::new(0.2, -0.5, 0.1)));
            assert!(!s.inside(Vec3::new(0.95, -0.9, 0.0)));
        }
    }

    #[test]
    fn hits_keep_segment_and_parameter_for_uv() {
        // Two tube segments: y 0..1 and 1..3. A hit at y = 2 is half way up the second.
        let l = lathe(SplineKind::Linear, &[[1.0, 0.0], [1.0, 1.0], [1.0, 3.0]]);
        let mut h = LocalHits::default();
        l.intersect(&Ray::new(Vec3::new(-5.0, 2.0, 0.0), Vec3::X), &mut h);
        assert_eq!(h.len, 2);
        assert!(
            h.uv[..2].iter().all(|uv| (uv[0] - 1.5).abs() < 1e-9),
            "{h:?}"
        );
        assert!((l.uv_v(1.5) - 0.75).abs() < 1e-12);
        assert_eq!(l.uv_v(2.5), 1.0);
    }
}
