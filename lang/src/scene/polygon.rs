//! `polygon { n, p1, …, pn }`. The AST has no polygon shape, so a polygon made of one
//! simple (not self-intersecting) outline is cut into triangles, which cover exactly the
//! area POV-Ray's even-odd test fills; polygons with several outlines (holes) or a
//! crossing outline stay `Shape::Unsupported`. Points that do not span a plane make a
//! degenerate polygon, which POV-Ray silently ignores: it becomes an empty union.

use super::objects::{new_object, parse_object_mods};
use super::tokens::{comma, parse_int};
use crate::ast::{CsgOp, Object, Shape};
use crate::math::Vec3;
use crate::parser::{PResult, Parser};
use crate::source::Span;

const EPSILON: f64 = 1e-10;

/// `polygon { n, points… modifiers }` (keyword and `{` consumed).
pub fn parse_polygon(p: &mut Parser, span: Span) -> PResult<Object> {
    let n = parse_int(p)?;
    if n < 3 {
        return Err(p.error("Polygon needs at least three points.", span));
    }
    let mut points = Vec::with_capacity((n as usize).min(1 << 20));
    for _ in 0..n {
        comma(p)?;
        points.push(p.parse_vector()?);
    }
    let outlines = split_outlines(p, &points, span);
    let shape = match plane_of(&points) {
        None => Shape::Csg {
            op: CsgOp::Union,
            children: Vec::new(),
        },
        Some(plane) => match triangulate(&outlines, &plane) {
            Some(tris) => {
                let children = tris.into_iter().map(|[a, b, c]| triangle(a, b, c, span));
                Shape::Csg {
                    op: CsgOp::Union,
                    children: children.collect(),
                }
            }
            None => Shape::Unsupported {
                keyword: "polygon".into(),
            },
        },
    };
    let mut obj = new_object(shape, span);
    parse_object_mods(p, &mut obj, "polygon")?;
    Ok(obj)
}

fn triangle(a: Vec3, b: Vec3, c: Vec3, span: Span) -> Object {
    new_object(Shape::Triangle { a, b, c }, span)
}

/// Splits the point list into outlines: an outline ends at the point that repeats its
/// first one (within 1e-10 per axis); an unclosed last outline is closed with a warning.
/// The repeated points are left out.
fn split_outlines(p: &mut Parser, points: &[Vec3], span: Span) -> Vec<Vec<Vec3>> {
    let same = |a: Vec3, b: Vec3| (a - b).abs().max_component() < EPSILON;
    let mut outlines = Vec::new();
    let mut current = vec![points[0]];
    let mut i = 1;
    while i < points.len() {
        if same(points[i], current[0]) {
            outlines.push(std::mem::take(&mut current));
            i += 1;
            if i < points.len() {
                current.push(points[i]);
            }
        } else {
            current.push(points[i]);
        }
        i += 1;
    }
    if !current.is_empty() {
        p.warn("Polygon not closed. Closing it.", span);
        outlines.push(current);
    }
    outlines
}

/// The polygon's plane as POV-Ray finds it: origin at the first point, `u` towards the
/// first distinct point, `w` the normal; `None` when the points are collinear or not
/// coplanar.
struct Plane {
    origin: Vec3,
    u: Vec3,
    v: Vec3,
}

fn plane_of(points: &[Vec3]) -> Option<Plane> {
    let o = points[0];
    let i = (1..points.len()).find(|&i| (points[i] - o).dot(points[i] - o) > EPSILON)?;
    let u = points[i] - o;
    let w = points[i + 1..]
        .iter()
        .map(|&q| u.cross(q - o))
        .find(|w| w.dot(*w) > EPSILON)?;
    let w = w.normalize();
    if points.iter().any(|&q| (q - o).dot(w).abs() > EPSILON) {
        return None;
    }
    let u = u.normalize();
    Some(Plane {
        origin: o,
        u,
        v: w.cross(u),
    })
}

impl Plane {
    fn project(&self, q: Vec3) -> (f64, f64) {
        let d = q - self.origin;
        (d.dot(self.u), d.dot(self.v))
    }
}

/// Ear clipping of a single simple outline; `None` for anything else.
fn triangulate(outlines: &[Vec<Vec3>], plane: &Plane) -> Option<Vec<[Vec3; 3]>> {
    let [outline] = outlines else { return None };
    let pts: Vec<(f64, f64)> = outline.iter().map(|&q| plane.project(q)).collect();
    if pts.len() < 3 || self_intersects(&pts) {
        return None;
    }
    let ccw = signed_area(&pts) > 0.0;
    let mut idx: Vec<usize> = (0..pts.len()).collect();
    let mut tris = Vec::with_capacity(pts.len() - 2);
    while idx.len() > 3 {
        let ear = (0..idx.len()).find(|&k| is_ear(&pts, &idx, k, ccw))?;
        let n = idx.len();
        let (a, b, c) = (idx[(ear + n - 1) % n], idx[ear], idx[(ear + 1) % n]);
        tris.push([outline[a], outline[b], outline[c]]);
        idx.remove(ear);
    }
    tris.push([outline[idx[0]], outline[idx[1]], outline[idx[2]]]);
    Some(tris)
}

fn cross(o: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
}

fn signed_area(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len();
    (0..n)
        .map(|i| cross((0.0, 0.0), pts[i], pts[(i + 1) % n]))
        .sum::<f64>()
        / 2.0
}

/// Whether the corner at `idx[k]` is convex and no other remaining point lies in it.
fn is_ear(pts: &[(f64, f64)], idx: &[usize], k: usize, ccw: bool) -> bool {
    let n = idx.len();
    let (a, b, c) = (
        pts[idx[(k + n - 1) % n]],
        pts[idx[k]],
        pts[idx[(k + 1) % n]],
    );
    let turn = cross(a, b, c);
    if (ccw && turn <= 0.0) || (!ccw && turn >= 0.0) {
        return false;
    }
    let inside = |q: (f64, f64)| {
        let (d1, d2, d3) = (cross(a, b, q), cross(b, c, q), cross(c, a, q));
        if ccw {
            d1 >= 0.0 && d2 >= 0.0 && d3 >= 0.0
        } else {
            d1 <= 0.0 && d2 <= 0.0 && d3 <= 0.0
        }
    };
    let corner = [idx[(k + n - 1) % n], idx[k], idx[(k + 1) % n]];
    idx.iter()
        .filter(|i| !corner.contains(i))
        .all(|&i| !inside(pts[i]))
}

/// Whether two edges that are not neighbours touch or cross.
fn self_intersects(pts: &[(f64, f64)]) -> bool {
    let n = pts.len();
    let edge = |i: usize| (pts[i], pts[(i + 1) % n]);
    (0..n).any(|i| {
        (i + 1..n).any(|j| {
            let neighbours = j == i + 1 || (i == 0 && j == n - 1);
            !neighbours && segments_meet(edge(i), edge(j))
        })
    })
}

fn segments_meet(s: ((f64, f64), (f64, f64)), t: ((f64, f64), (f64, f64))) -> bool {
    let (d1, d2) = (cross(s.0, s.1, t.0), cross(s.0, s.1, t.1));
    let (d3, d4) = (cross(t.0, t.1, s.0), cross(t.0, t.1, s.1));
    let opposite = |a: f64, b: f64| (a >= 0.0 && b <= 0.0) || (a <= 0.0 && b >= 0.0);
    opposite(d1, d2) && opposite(d3, d4)
}

#[cfg(test)]
mod tests {
    use crate::ast::Shape;
    use crate::scene::test_shape as shape;

    fn triangles(s: &Shape) -> usize {
        match s {
            Shape::Csg { children, .. } => children.len(),
            _ => panic!("not triangulated: {s:?}"),
        }
    }

    #[test]
    fn a_simple_outline_becomes_triangles() {
        let s = shape("polygon { 5, <0,0>, <2,0>, <2,2>, <0,2>, <0,0> }");
        assert_eq!(triangles(&s), 2);
        // Concave, clockwise, not closed (closed with a warning).
        let s = shape("polygon { 6, <0,0>, <0,2>, <1,1>, <2,2>, <2,0>, <1,-1> }");
        assert_eq!(triangles(&s), 4);
    }

    #[test]
    fn holes_and_crossings_stay_unsupported() {
        let holed = "polygon { 10, <0,0>, <4,0>, <4,4>, <0,4>, <0,0>, \
                     <1,1>, <2,1>, <2,2>, <1,2>, <1,1> }";
        assert!(matches!(shape(holed), Shape::Unsupported { .. }));
        let star = "polygon { 5, <0,0>, <2,2>, <2,0>, <0,2>, <0,0> }";
        assert!(matches!(shape(star), Shape::Unsupported { .. }));
    }

    #[test]
    fn points_off_the_plane_give_nothing() {
        let s = shape("polygon { 5, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,1>, <0,0,0> }");
        assert_eq!(triangles(&s), 0);
    }
}
