//! CSG (§6.1): union keeps every child surface; merge keeps a child's surface only
//! outside all other children; intersection keeps it only inside all others. Difference
//! arrives as an intersection with inverted later children. `inverse` is applied by
//! De Morgan: an inverted union is an intersection of inverted children, an inverted
//! intersection a merge of inverted children.

use super::node::{retain_from, Hit, Node};
use crate::math::{Aabb, Ray, Vec3};
use crate::stats::{ShapeKind, Stats};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgKind {
    Union,
    Merge,
    Intersection,
}

#[derive(Clone, Debug)]
pub struct Csg {
    pub kind: CsgKind,
    pub children: Vec<Node>,
    pub clip: Vec<Node>,
    pub bounds: Aabb,
}

impl Csg {
    pub fn new(kind: CsgKind, children: Vec<Node>) -> Csg {
        let bounds = match kind {
            CsgKind::Intersection => children
                .iter()
                .fold(Aabb::INFINITE, |b, c| b.intersection(&c.bounds())),
            _ => children
                .iter()
                .fold(Aabb::EMPTY, |b, c| b.union(&c.bounds())),
        };
        Csg {
            kind,
            children,
            clip: Vec::new(),
            bounds,
        }
    }

    pub fn hits<'w>(&'w self, ray: &Ray, stats: &mut Stats, out: &mut Vec<Hit<'w>>) {
        if self.bounds.is_empty() || !self.bounds.hit(ray, f64::INFINITY) {
            return;
        }
        let start = out.len();
        for (i, child) in self.children.iter().enumerate() {
            let from = out.len();
            child.hits(ray, stats, out);
            let others = || {
                self.children
                    .iter()
                    .enumerate()
                    .filter(move |&(j, _)| j != i)
            };
            match self.kind {
                CsgKind::Union => {}
                CsgKind::Merge => {
                    retain_from(out, from, |h| !others().any(|(_, c)| c.inside(h.point)))
                }
                CsgKind::Intersection => {
                    retain_from(out, from, |h| others().all(|(_, c)| c.inside(h.point)))
                }
            }
        }
        if !self.clip.is_empty() {
            retain_from(out, start, |h| self.clip.iter().all(|c| c.inside(h.point)));
        }
        stats.count_test(ShapeKind::Csg, out.len() > start);
    }

    pub fn inside(&self, p: Vec3) -> bool {
        let inside = match self.kind {
            CsgKind::Union | CsgKind::Merge => self.children.iter().any(|c| c.inside(p)),
            CsgKind::Intersection => self.children.iter().all(|c| c.inside(p)),
        };
        inside && self.clip.iter().all(|c| c.inside(p))
    }

    pub(crate) fn inverted(self) -> Csg {
        let kind = match self.kind {
            CsgKind::Union | CsgKind::Merge => CsgKind::Intersection,
            CsgKind::Intersection => CsgKind::Merge,
        };
        let children = self.children.into_iter().map(Node::invert).collect();
        let mut c = Csg::new(kind, children);
        c.clip = self.clip;
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::node::Leaf;
    use crate::shapes::sphere::Sphere;
    use crate::shapes::Geometry;

    fn ball(x: f64) -> Node {
        let g = Geometry::Sphere(Sphere {
            centre: Vec3::new(x, 0.0, 0.0),
            radius: 1.0,
        });
        Node::Leaf(Box::new(Leaf::new(g, None, 0, 0)))
    }

    fn distances(kind: CsgKind, children: Vec<Node>) -> Vec<f64> {
        let csg = Csg::new(kind, children);
        let mut out = Vec::new();
        csg.hits(
            &Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X),
            &mut Stats::default(),
            &mut out,
        );
        let mut t: Vec<f64> = out.iter().map(|h| (h.t * 1e9).round() / 1e9).collect();
        t.sort_by(f64::total_cmp);
        t
    }

    #[test]
    fn union_merge_intersection_difference() {
        assert_eq!(
            distances(CsgKind::Union, vec![ball(0.0), ball(1.0)]),
            [9.0, 10.0, 11.0, 12.0]
        );
        assert_eq!(
            distances(CsgKind::Merge, vec![ball(0.0), ball(1.0)]),
            [9.0, 12.0]
        );
        assert_eq!(
            distances(CsgKind::Intersection, vec![ball(0.0), ball(1.0)]),
            [10.0, 11.0]
        );
        let diff = vec![ball(0.0), ball(1.0).invert()];
        assert_eq!(distances(CsgKind::Intersection, diff), [9.0, 10.0]);
    }

    #[test]
    fn inverted_union_is_inside_nowhere_near_children() {
        let inv = Node::Csg(Csg::new(CsgKind::Union, vec![ball(0.0), ball(3.0)])).invert();
        assert!(!inv.inside(Vec3::ZERO));
        assert!(inv.inside(Vec3::new(1.5, 0.0, 0.0)));
    }
}
