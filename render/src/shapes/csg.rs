//! CSG (§6.1): union keeps every child surface; merge keeps a child's surface only
//! outside all other children; intersection keeps it only inside all others. Difference
//! arrives as an intersection with inverted later children. `inverse` is applied by
//! De Morgan: an inverted union is an intersection of inverted children, an inverted
//! intersection a merge of inverted children.

use super::node::{retain_from, Hit, Node, Region};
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
    /// Where the whole node's inside test can vary.
    pub region: Region,
    /// Each child's [`Node::region`], in child order.
    regions: Vec<Region>,
}

/// The children a ray comes near, in child order; `None` past [`NEAR_CAPACITY`].
struct Near {
    index: [u32; NEAR_CAPACITY],
    len: usize,
}

/// Rays meeting more children's regions than this test every child (still correct,
/// only slower); a fixed array keeps the per-ray work allocation-free.
const NEAR_CAPACITY: usize = 48;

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
        let regions = children.iter().map(Node::region).collect();
        let mut csg = Csg {
            kind,
            children,
            clip: Vec::new(),
            bounds,
            region: Region::ANYWHERE,
            regions,
        };
        csg.region = csg.clipped_region();
        csg
    }

    /// Beyond all children's regions every child is constant, so this node is too;
    /// clipping keeps a constant "outside" but makes "inside" vary.
    pub(crate) fn clipped_region(&self) -> Region {
        let bounds = self
            .regions
            .iter()
            .fold(Aabb::EMPTY, |b, r| b.union(&r.bounds));
        let outside = self.combine(self.regions.iter().map(|r| r.outside));
        if (outside && !self.clip.is_empty()) || bounds.is_empty() {
            return Region::ANYWHERE;
        }
        Region { bounds, outside }
    }

    /// This node's inside from its children's.
    fn combine(&self, mut inside: impl Iterator<Item = bool>) -> bool {
        match self.kind {
            CsgKind::Union | CsgKind::Merge => inside.any(|b| b),
            CsgKind::Intersection => inside.all(|b| b),
        }
    }

    /// The children whose inside may vary along `ray`. `Err(())` when a child the ray
    /// stays away from already rules out every hit (outside a child of an intersection,
    /// inside a child of a merge); `Ok(None)` when too many are near to list.
    fn near(&self, ray: &Ray) -> Result<Option<Near>, ()> {
        let mut near = Near {
            index: [0; NEAR_CAPACITY],
            len: 0,
        };
        let mut overflow = false;
        for (i, r) in self.regions.iter().enumerate() {
            if r.touched_by(ray) {
                if near.len == NEAR_CAPACITY {
                    overflow = true;
                } else {
                    near.index[near.len] = i as u32;
                    near.len += 1;
                }
                continue;
            }
            let excludes = match self.kind {
                CsgKind::Union => false,
                CsgKind::Merge => r.outside,
                CsgKind::Intersection => !r.outside,
            };
            if excludes {
                return Err(());
            }
        }
        Ok((!overflow).then_some(near))
    }

    pub fn hits<'w>(&'w self, ray: &Ray, stats: &mut Stats, out: &mut Vec<Hit<'w>>) {
        if self.bounds.is_empty() || !self.bounds.hit(ray, f64::INFINITY) {
            return;
        }
        let start = out.len();
        match self.near(ray) {
            Err(()) => {}
            Ok(Some(near)) => {
                let near = near.index[..near.len].iter().copied();
                self.hits_among(near, ray, stats, out)
            }
            Ok(None) => self.hits_among(0..self.children.len() as u32, ray, stats, out),
        }
        if !self.clip.is_empty() {
            retain_from(out, start, |h| self.clip.iter().all(|c| c.inside(h.point)));
        }
        stats.count_test(ShapeKind::Csg, out.len() > start);
    }

    /// The hits of children `near` (in child order), each kept or not by inside tests
    /// against the other near children: the rest are constant along the ray, and
    /// [`Csg::near`] found them harmless.
    fn hits_among<'w>(
        &'w self,
        near: impl Iterator<Item = u32> + Clone,
        ray: &Ray,
        stats: &mut Stats,
        out: &mut Vec<Hit<'w>>,
    ) {
        for i in near.clone() {
            let from = out.len();
            self.children[i as usize].hits(ray, stats, out);
            if out.len() == from {
                continue;
            }
            let others = || {
                near.clone()
                    .filter(move |&j| j != i)
                    .map(|j| &self.children[j as usize])
            };
            match self.kind {
                CsgKind::Union => {}
                CsgKind::Merge => retain_from(out, from, |h| !others().any(|c| c.inside(h.point))),
                CsgKind::Intersection => {
                    retain_from(out, from, |h| others().all(|c| c.inside(h.point)))
                }
            }
        }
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
