//! `bicubic_patch`: a Bézier patch of 4×4 control points, drawn as POV-Ray 3.7 draws it
//! (bezier.cpp): subdivided (de Casteljau halving) until a piece is flat within
//! `flatness` or `u_steps`/`v_steps` levels deep, each piece then intersected as the two
//! triangles of its corners with the patch's true normals interpolated across them.
//! Type 0 subdivides along every ray; type 1 builds the tree once. POV-Ray applies the
//! object's transforms to the control points (flatness is measured in the world), so
//! the world builder gives this shape its points already transformed.

use super::LocalHits;
use crate::math::{Aabb, Ray, Vec3};
use lang::ast;

const BEZIER_EPSILON: f64 = 1e-10;
const BEZIER_TOLERANCE: f64 = 1e-5;
const EPSILON: f64 = 1e-10;

type Patch = [[Vec3; 4]; 4];

/// A piece of the patch: its corners' parameter ranges.
#[derive(Clone, Copy, Debug)]
struct Range {
    u0: f64,
    u1: f64,
    v0: f64,
    v1: f64,
}

/// Up to four sub-pieces with their parameter ranges.
struct Children {
    items: [(Patch, Range); 4],
    len: usize,
}

impl Children {
    fn two(a: (Patch, Range), b: (Patch, Range)) -> Children {
        Children {
            items: [a, b, a, b],
            len: 2,
        }
    }

    fn as_slice(&self) -> &[(Patch, Range)] {
        &self.items[..self.len]
    }
}

#[derive(Clone, Debug)]
enum Node {
    Interior {
        centre: Vec3,
        r2: f64,
        children: Vec<Node>,
    },
    Leaf {
        centre: Vec3,
        r2: f64,
        corners: [Vec3; 4],
        range: Range,
    },
}

#[derive(Clone, Debug)]
pub struct BicubicPatch {
    points: Patch,
    flatness: f64,
    u_steps: u32,
    v_steps: u32,
    /// Type 1's precomputed subdivision.
    tree: Option<Node>,
    /// `uv_vectors`: the texture coordinates of the corners (0,0), (0,1), (1,1), (1,0)
    /// in (u, v).
    uv_vectors: [[f64; 2]; 4],
    bounds: Aabb,
}

fn half(a: Vec3, b: Vec3) -> Vec3 {
    (a + b) * 0.5
}

/// de Casteljau halving of four points.
fn split4(p: [Vec3; 4]) -> ([Vec3; 4], [Vec3; 4]) {
    let l1 = half(p[0], p[1]);
    let mid = half(p[1], p[2]);
    let r2 = half(p[2], p[3]);
    let l2 = half(l1, mid);
    let r1 = half(mid, r2);
    let c = half(l2, r1);
    ([p[0], l1, l2, c], [c, r1, r2, p[3]])
}

/// Halves along the first index (`u`).
fn split_u(p: &Patch) -> (Patch, Patch) {
    let (mut a, mut b) = ([[Vec3::ZERO; 4]; 4], [[Vec3::ZERO; 4]; 4]);
    for j in 0..4 {
        let (l, r) = split4([p[0][j], p[1][j], p[2][j], p[3][j]]);
        for i in 0..4 {
            a[i][j] = l[i];
            b[i][j] = r[i];
        }
    }
    (a, b)
}

/// Halves along the second index (`v`).
fn split_v(p: &Patch) -> (Patch, Patch) {
    let (mut a, mut b) = ([[Vec3::ZERO; 4]; 4], [[Vec3::ZERO; 4]; 4]);
    for i in 0..4 {
        (a[i], b[i]) = split4(p[i]);
    }
    (a, b)
}

/// Centre of the control points and the largest squared distance from it.
fn bounding_sphere(p: &Patch) -> (Vec3, f64) {
    let (mut x, mut y, mut z) = (0.0, 0.0, 0.0);
    for q in p.iter().flatten() {
        x += q.x;
        y += q.y;
        z += q.z;
    }
    let c = Vec3::new(x / 16.0, y / 16.0, z / 16.0);
    let r2 = p
        .iter()
        .flatten()
        .map(|q| (*q - c).dot(*q - c))
        .fold(0.0, f64::max);
    (c, r2)
}

fn sphere_admits(ray: &Ray, c: Vec3, r2: f64) -> bool {
    let v = c - ray.origin;
    let dist1 = v.dot(v);
    if dist1 < r2 {
        return true;
    }
    let along = v.dot(ray.dir);
    let along2 = along * along;
    along2 > 0.0 && dist1 - along2 <= r2 + BEZIER_EPSILON
}

fn long_enough(a: Vec3, b: Vec3) -> bool {
    (a - b).length().abs() >= EPSILON
}

/// The plane through three points (unit normal, offset), if they span one.
fn plane(v1: Vec3, v2: Vec3, v3: Vec3) -> Option<(Vec3, f64)> {
    let (a, b) = (v1 - v2, v3 - v2);
    let n = a.cross(b);
    let len2 = n.dot(n);
    if len2 <= BEZIER_EPSILON * a.dot(a) * b.dot(b) {
        return None;
    }
    let n = n * (1.0 / len2.sqrt());
    Some((n, -n.dot(v1)))
}

/// POV-Ray's flatness: the largest distance of a control point from the plane of three
/// distinct corners; `None` when no three corners are distinct.
fn flatness(p: &Patch) -> Option<f64> {
    let v0 = p[0][0];
    let (v1, v2) = if !long_enough(v0, p[0][3]) {
        let v1 = p[3][3];
        let v2 = p[3][0];
        (long_enough(v0, v1) && long_enough(v1, v2)).then_some((v1, v2))?
    } else {
        let (v1, v2) = (p[0][3], p[3][0]);
        long_enough(v1, v2).then_some((v1, v2))?
    };
    let (n, d) = plane(v0, v1, v2)?;
    let len = n.length();
    Some(
        p.iter()
            .flatten()
            .map(|q| {
                if len.abs() < EPSILON {
                    0.0
                } else {
                    ((q.dot(n) + d) / len).abs()
                }
            })
            .fold(0.0, f64::max),
    )
}

/// The patch's unit normal at (u, v) (x where it degenerates).
fn normal_at(cp: &Patch, u: f64, v: f64) -> Vec3 {
    const C: [f64; 4] = [1.0, 3.0, 3.0, 1.0];
    let (mut pu, mut qu, mut du, mut dqu) = ([1.0; 4], [1.0; 4], [0.0; 4], [0.0; 4]);
    let (mut pv, mut qv, mut dv, mut dqv) = ([1.0; 4], [1.0; 4], [0.0; 4], [0.0; 4]);
    for i in 1..4 {
        pu[i] = pu[i - 1] * u;
        qu[i] = qu[i - 1] * (1.0 - u);
        pv[i] = pv[i - 1] * v;
        qv[i] = qv[i - 1] * (1.0 - v);
        du[i] = i as f64 * pu[i - 1];
        dqu[i] = -(i as f64) * qu[i - 1];
        dv[i] = i as f64 * pv[i - 1];
        dqv[i] = -(i as f64) * qv[i - 1];
    }
    let (mut su, mut sv) = (Vec3::ZERO, Vec3::ZERO);
    for i in 0..4 {
        for j in 0..4 {
            let c = C[i] * C[j];
            let ut = pu[i] * qu[3 - i];
            let vt = pv[j] * qv[3 - j];
            su += cp[i][j] * (c * vt * (du[i] * qu[3 - i] + pu[i] * dqu[3 - i]));
            sv += cp[i][j] * (c * ut * (dv[j] * qv[3 - j] + pv[j] * dqv[3 - j]));
        }
    }
    let n = su.cross(sv);
    let t = n.dot(n);
    if t > BEZIER_EPSILON * su.dot(su) * sv.dot(sv) {
        n * (1.0 / t.sqrt())
    } else {
        Vec3::X
    }
}

/// The vectors dual to `b` (rows): `x·dual[i]` is x's coordinate along `b[i]`.
fn dual(b: [Vec3; 3]) -> Option<[Vec3; 3]> {
    let det = b[0].x * b[1].y * b[2].z + b[0].y * b[1].z * b[2].x + b[0].z * b[1].x * b[2].y
        - b[0].z * b[1].y * b[2].x
        - b[0].x * b[1].z * b[2].y
        - b[0].y * b[1].x * b[2].z;
    if det.abs() < 1e-10 {
        return None;
    }
    let k = 1.0 / det;
    Some([
        b[1].cross(b[2]) * k,
        b[2].cross(b[0]) * k,
        b[0].cross(b[1]) * k,
    ])
}

impl BicubicPatch {
    /// `points` in world space (see the module note).
    pub fn new(b: &ast::BicubicPatch, points: Patch) -> BicubicPatch {
        let mut lo = Vec3::splat(f64::INFINITY);
        let mut hi = Vec3::splat(f64::NEG_INFINITY);
        for q in points.iter().flatten() {
            lo = lo.min(*q);
            hi = hi.max(*q);
        }
        let mut patch = BicubicPatch {
            points,
            flatness: b.flatness,
            u_steps: b.u_steps,
            v_steps: b.v_steps,
            tree: None,
            uv_vectors: b.uv_vectors,
            bounds: Aabb::new(lo, hi),
        };
        if b.patch_type == 1 {
            let whole = Range {
                u0: 0.0,
                u1: 1.0,
                v0: 0.0,
                v1: 1.0,
            };
            patch.tree = Some(patch.build(&points, whole, 0));
        }
        patch
    }

    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    fn flat_enough(&self, p: &Patch) -> bool {
        flatness(p).is_some_and(|d| d < self.flatness)
    }

    /// How a piece at `depth` is split: `Some((split u, split v))`, or `None` for a leaf.
    fn split(&self, p: &Patch, depth: u32) -> Option<(bool, bool)> {
        if self.flat_enough(p) {
            return None;
        }
        let (u, v) = (depth < self.u_steps, depth < self.v_steps);
        (u || v).then_some((u, v))
    }

    /// The children of a piece, in POV-Ray's order (two or four; allocation-free, for
    /// type 0's per-ray subdivision).
    fn children(p: &Patch, r: Range, (u, v): (bool, bool)) -> Children {
        let um = (r.u0 + r.u1) / 2.0;
        let vm = (r.v0 + r.v1) / 2.0;
        let lo_u = Range { u1: um, ..r };
        let hi_u = Range { u0: um, ..r };
        match (u, v) {
            (false, _) => {
                let (a, b) = split_v(p);
                Children::two((a, Range { v1: vm, ..r }), (b, Range { v0: vm, ..r }))
            }
            (true, false) => {
                let (a, b) = split_u(p);
                Children::two((a, lo_u), (b, hi_u))
            }
            (true, true) => {
                let (l, r2) = split_u(p);
                let (ll, ul) = split_v(&l);
                let (lr, ur) = split_v(&r2);
                Children {
                    items: [
                        (ll, Range { v1: vm, ..lo_u }),
                        (ul, Range { v0: vm, ..lo_u }),
                        (lr, Range { v1: vm, ..hi_u }),
                        (ur, Range { v0: vm, ..hi_u }),
                    ],
                    len: 4,
                }
            }
        }
    }

    fn build(&self, p: &Patch, r: Range, depth: u32) -> Node {
        let (centre, r2) = bounding_sphere(p);
        match self.split(p, depth) {
            None => Node::Leaf {
                centre,
                r2,
                corners: [p[0][0], p[0][3], p[3][3], p[3][0]],
                range: r,
            },
            Some(how) => Node::Interior {
                centre,
                r2,
                children: BicubicPatch::children(p, r, how)
                    .as_slice()
                    .iter()
                    .map(|(q, s)| self.build(q, *s, depth + 1))
                    .collect(),
            },
        }
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        match &self.tree {
            Some(tree) => self.walk(ray, tree, out),
            None => self.subdivide(
                ray,
                &self.points,
                Range {
                    u0: 0.0,
                    u1: 1.0,
                    v0: 0.0,
                    v1: 1.0,
                },
                0,
                out,
            ),
        }
    }

    fn walk(&self, ray: &Ray, node: &Node, out: &mut LocalHits) {
        match node {
            Node::Interior {
                centre,
                r2,
                children,
            } => {
                if sphere_admits(ray, *centre, *r2) {
                    children.iter().for_each(|c| self.walk(ray, c, out));
                }
            }
            Node::Leaf {
                centre,
                r2,
                corners,
                range,
            } => {
                if sphere_admits(ray, *centre, *r2) {
                    self.corners_hit(ray, corners, *range, out);
                }
            }
        }
    }

    /// Type 0: the same subdivision, done along the ray (pieces the ray cannot reach are
    /// not split further).
    fn subdivide(&self, ray: &Ray, p: &Patch, r: Range, depth: u32, out: &mut LocalHits) {
        let (centre, r2) = bounding_sphere(p);
        if !sphere_admits(ray, centre, r2) {
            return;
        }
        match self.split(p, depth) {
            None => self.corners_hit(ray, &[p[0][0], p[0][3], p[3][3], p[3][0]], r, out),
            Some(how) => {
                for (q, s) in BicubicPatch::children(p, r, how).as_slice() {
                    self.subdivide(ray, q, *s, depth + 1, out);
                }
            }
        }
    }

    /// A piece's two triangles: corners (u0,v0), (u0,v1), (u1,v1) and then (u0,v0),
    /// (u1,v1), (u1,v0).
    fn corners_hit(&self, ray: &Ray, c: &[Vec3; 4], r: Range, out: &mut LocalHits) {
        let first = (
            [c[0], c[1], c[2]],
            [(r.u0, r.v0), (r.u0, r.v1), (r.u1, r.v1)],
        );
        let second = (
            [c[0], c[2], c[3]],
            [(r.u0, r.v0), (r.u1, r.v1), (r.u1, r.v0)],
        );
        for (v, uv) in [first, second] {
            if let Some((t, n, at)) = self.triangle_hit(ray, v, uv) {
                out.push_uv(t, n, self.texture_uv(at));
            }
        }
    }

    /// The texture coordinates at patch parameters (u, v): `uv_vectors` blended
    /// bilinearly, with v running from the first corner to the second (so by default
    /// the texture's u is the patch's v, along each row of control points).
    fn texture_uv(&self, (u, v): (f64, f64)) -> [f64; 2] {
        let st = &self.uv_vectors;
        let lerp = |a: [f64; 2], b: [f64; 2], k: f64| [0, 1].map(|i| a[i] + k * (b[i] - a[i]));
        lerp(lerp(st[0], st[1], v), lerp(st[3], st[2], v), u)
    }

    /// Distance, normal and patch (u, v) of the ray's hit on a triangle of the patch
    /// whose corners have parameters `uv`.
    fn triangle_hit(
        &self,
        ray: &Ray,
        v: [Vec3; 3],
        uv: [(f64, f64); 3],
    ) -> Option<(f64, Vec3, (f64, f64))> {
        let (b0, b1) = (v[1] - v[0], v[2] - v[0]);
        let n = b0.cross(b1);
        let d = n.dot(n);
        if d <= BEZIER_EPSILON * b1.dot(b1) * b0.dot(b0) {
            return None;
        }
        let ib = dual([b0, b1, n * (1.0 / d.sqrt())])?;
        let along = ray.dir.dot(ib[2]);
        if along.abs() < BEZIER_EPSILON {
            return None;
        }
        let t = (v[0] - ray.origin).dot(ib[2]) / along;
        if t < BEZIER_TOLERANCE {
            return None;
        }
        let q = ray.origin + ray.dir * t - v[0];
        let (a, b) = (q.dot(ib[0]), q.dot(ib[1]));
        if a < 0.0 || b < 0.0 || a + b > 1.0 {
            return None;
        }
        let w = [1.0 - a - b, a, b];
        let (mut normal, mut at) = (Vec3::ZERO, (0.0, 0.0));
        for (k, &(u, vv)) in uv.iter().enumerate() {
            normal += normal_at(&self.points, u, vv) * w[k];
            at = (at.0 + u * w[k], at.1 + vv * w[k]);
        }
        let len2 = normal.dot(normal);
        let normal = if len2 > BEZIER_EPSILON {
            normal * (1.0 / len2.sqrt())
        } else {
            Vec3::X
        };
        Some((t, normal, at))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat square patch z = 0 over [0, 3]², or a bump on it.
    fn patch(kind: u32, bump: f64) -> BicubicPatch {
        let mut points = [[Vec3::ZERO; 4]; 4];
        for (i, row) in points.iter_mut().enumerate() {
            for (j, p) in row.iter_mut().enumerate() {
                let inner = (1..3).contains(&i) && (1..3).contains(&j);
                *p = Vec3::new(i as f64, j as f64, if inner { bump } else { 0.0 });
            }
        }
        let ast = ast::BicubicPatch {
            patch_type: kind,
            flatness: 0.01,
            u_steps: 3,
            v_steps: 3,
            accuracy: 0.01,
            uv_vectors: [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
            points,
        };
        BicubicPatch::new(&ast, points)
    }

    fn first(p: &BicubicPatch, o: Vec3, d: Vec3) -> Option<(f64, Vec3)> {
        let mut out = LocalHits::default();
        p.intersect(&Ray::new(o, d), &mut out);
        (0..out.len)
            .map(|i| (out.t[i], out.n[i]))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }

    #[test]
    fn flat_patch_is_its_plane() {
        for kind in [0, 1] {
            let (t, n) = first(&patch(kind, 0.0), Vec3::new(1.3, 1.7, 5.0), -Vec3::Z).unwrap();
            assert!((t - 5.0).abs() < 1e-12 && (n.z.abs() - 1.0).abs() < 1e-12);
            assert!(first(&patch(kind, 0.0), Vec3::new(3.5, 1.0, 5.0), -Vec3::Z).is_none());
        }
    }

    #[test]
    fn both_types_agree_on_a_bump() {
        let (a, b) = (patch(0, 2.0), patch(1, 2.0));
        for (x, y) in [(1.5, 1.5), (0.4, 2.2), (2.9, 0.3)] {
            let o = Vec3::new(x, y, 5.0);
            let (ta, na) = first(&a, o, -Vec3::Z).unwrap();
            let (tb, nb) = first(&b, o, -Vec3::Z).unwrap();
            assert!((ta - tb).abs() < 1e-12 && (na - nb).length() < 1e-12);
        }
        // The middle of the bump rises to 9/16 of the inner points' height... times 2.
        let (t, _) = first(&a, Vec3::new(1.5, 1.5, 5.0), -Vec3::Z).unwrap();
        assert!((5.0 - t - 0.5625 * 2.0).abs() < 0.02, "{t}");
    }

    #[test]
    fn texture_uv_runs_along_the_rows_and_blends_uv_vectors() {
        let mut p = patch(1, 0.0);
        // Default corners: the texture's u is the patch's v (along a row), v its u.
        assert_eq!(p.texture_uv((0.25, 0.75)), [0.75, 0.25]);
        p.uv_vectors = [[0.0, 0.0], [2.0, 0.0], [2.0, 4.0], [0.0, 4.0]];
        assert_eq!(p.texture_uv((0.5, 0.5)), [1.0, 2.0]);
        // The flat patch over [0, 3]² (x from the row index): a hit at x = 0.75, y = 1.5
        // is at u = 0.25, v = 0.5.
        let p = patch(1, 0.0);
        let mut out = LocalHits::default();
        p.intersect(&Ray::new(Vec3::new(0.75, 1.5, 1.0), -Vec3::Z), &mut out);
        let [u, v] = out.uv[0];
        assert!(
            out.len >= 1 && (u - 0.5).abs() < 1e-9 && (v - 0.25).abs() < 1e-9,
            "{u} {v}"
        );
    }
}
