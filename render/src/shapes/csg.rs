//! CSG (§6.1): union keeps every child surface; merge keeps a child's surface only
//! outside all other children; intersection keeps it only inside all others. Difference
//! arrives as an intersection with inverted later children. `inverse` is applied by
//! De Morgan: an inverted union is an intersection of inverted children, an inverted
//! intersection a merge of inverted children.

use super::node::{retain_from, Hit, Node, Region};
use crate::accel::{BoxTests, Bvh};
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
    /// For many children: a hierarchy over their regions.
    tree: Option<Box<ChildTree>>,
}

/// The children with bounded regions in a BVH, so that a ray finds the few it comes
/// near without testing every child's box.
#[derive(Clone, Debug)]
struct ChildTree {
    bvh: Bvh,
    /// BVH item → child index.
    bounded: Vec<u32>,
    /// Children whose inside may vary anywhere: always near.
    unbounded: Vec<u32>,
    /// How many bounded children rule out every hit when the ray stays away from them.
    excluders: usize,
}

/// Below this many children a linear scan of their boxes is as quick as a hierarchy.
const TREE_MIN_CHILDREN: usize = 8;

/// The children a ray comes near, in child order, unless they overflow the array.
struct Near {
    index: [u32; NEAR_CAPACITY],
    len: usize,
    overflow: bool,
}

impl Default for Near {
    fn default() -> Near {
        Near {
            index: [0; NEAR_CAPACITY],
            len: 0,
            overflow: false,
        }
    }
}

impl Near {
    fn push(&mut self, i: u32) {
        if self.len == NEAR_CAPACITY {
            self.overflow = true;
        } else {
            self.index[self.len] = i;
            self.len += 1;
        }
    }
}

/// Whether a child the ray stays away from rules out every hit of a `kind` node.
fn excludes(kind: CsgKind, r: &Region) -> bool {
    match kind {
        CsgKind::Union => false,
        CsgKind::Merge => r.outside,
        CsgKind::Intersection => !r.outside,
    }
}

/// The BVH over the bounded ones of `regions`.
fn tree(kind: CsgKind, regions: &[Region]) -> ChildTree {
    let (unbounded, finite): (Vec<u32>, Vec<u32>) =
        (0..regions.len() as u32).partition(|&i| regions[i as usize].bounds.is_unbounded());
    // An empty region is never near: it stays out of the tree but may still exclude.
    let excluders = finite
        .iter()
        .filter(|&&i| excludes(kind, &regions[i as usize]))
        .count();
    let bounded: Vec<u32> = finite
        .into_iter()
        .filter(|&i| !regions[i as usize].bounds.is_empty())
        .collect();
    let boxes: Vec<Aabb> = bounded
        .iter()
        .map(|&i| regions[i as usize].bounds)
        .collect();
    ChildTree {
        bvh: Bvh::build(&boxes),
        bounded,
        unbounded,
        excluders,
    }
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
        let regions: Vec<Region> = children.iter().map(Node::region).collect();
        let tree = (children.len() >= TREE_MIN_CHILDREN).then(|| Box::new(tree(kind, &regions)));
        let mut csg = Csg {
            kind,
            children,
            clip: Vec::new(),
            bounds,
            region: Region::ANYWHERE,
            regions,
            tree,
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
        if let Some(tree) = &self.tree {
            return self.near_in_tree(tree, ray);
        }
        let mut near = Near::default();
        for (i, r) in self.regions.iter().enumerate() {
            if r.touched_by(ray) {
                near.push(i as u32);
            } else if excludes(self.kind, r) {
                return Err(());
            }
        }
        Ok((!near.overflow).then_some(near))
    }

    /// [`Csg::near`] through the children's BVH: the near bounded children it visits,
    /// put back in child order, and an exclusion whenever an excluder was not visited.
    fn near_in_tree(&self, tree: &ChildTree, ray: &Ray) -> Result<Option<Near>, ()> {
        let mut near = Near::default();
        tree.unbounded.iter().for_each(|&i| near.push(i));
        let mut excluders = 0;
        let mut boxes = BoxTests::default();
        tree.bvh
            .traverse(ray, f64::INFINITY, &mut boxes, |item, limit| {
                let i = tree.bounded[item as usize];
                excluders += usize::from(excludes(self.kind, &self.regions[i as usize]));
                near.push(i);
                limit
            });
        if excluders < tree.excluders {
            return Err(());
        }
        if near.overflow {
            return Ok(None);
        }
        near.index[..near.len].sort_unstable();
        Ok(Some(near))
    }

    pub fn hits<'w>(&'w self, ray: &Ray, stats: &mut Stats, out: &mut Vec<Hit<'w>>) {
        if self.bounds.is_empty() || !self.bounds.hit(ray, f64::INFINITY) {
            return;
        }
        self.hits_in_bounds(ray, stats, out);
    }

    /// [`Csg::hits`] for a ray known to meet `self.bounds`.
    pub(crate) fn hits_in_bounds<'w>(
        &'w self,
        ray: &Ray,
        stats: &mut Stats,
        out: &mut Vec<Hit<'w>>,
    ) {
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

    /// Every child's hits kept by inside tests against all other children: what
    /// [`Csg::hits`] must find however it narrows the children down.
    fn brute_force(csg: &Csg, ray: &Ray) -> Vec<f64> {
        let mut t = Vec::new();
        for (i, c) in csg.children.iter().enumerate() {
            let mut own = Vec::new();
            c.hits(ray, &mut Stats::default(), &mut own);
            let others = || {
                csg.children
                    .iter()
                    .enumerate()
                    .filter(move |&(j, _)| j != i)
            };
            for h in own {
                let keep = match csg.kind {
                    CsgKind::Union => true,
                    CsgKind::Merge => !others().any(|(_, o)| o.inside(h.point)),
                    CsgKind::Intersection => others().all(|(_, o)| o.inside(h.point)),
                };
                if keep {
                    t.push(h.t);
                }
            }
        }
        t.sort_by(f64::total_cmp);
        t
    }

    #[test]
    fn many_children_through_the_tree_match_brute_force() {
        let slab = Node::Leaf(Box::new(Leaf::new(
            Geometry::Box(crate::shapes::boxes::BoxShape {
                min: Vec3::new(-5.0, -0.5, -5.0),
                max: Vec3::new(5.0, 0.5, 5.0),
            }),
            None,
            0,
            0,
        )));
        let holes = || {
            (0..30).map(|k| {
                let centre = Vec3::new(k as f64 * 0.3 - 4.5, 0.5, (k % 5) as f64 - 2.0);
                let g = Geometry::Sphere(Sphere {
                    centre,
                    radius: 0.4,
                });
                Node::Leaf(Box::new(Leaf::new(g, None, 0, 0)))
            })
        };
        let difference = std::iter::once(slab.clone())
            .chain(holes().map(Node::invert))
            .collect();
        let merged = std::iter::once(slab).chain(holes()).collect();
        let kinds = [
            (CsgKind::Intersection, difference),
            (CsgKind::Merge, merged),
        ];
        let mut seen = 0;
        for (kind, children) in kinds {
            let csg = Csg::new(kind, children);
            assert!(csg.tree.is_some());
            for k in 0..400 {
                let (x, z) = ((k % 20) as f64 * 0.5 - 5.0, (k / 20) as f64 * 0.3 - 3.0);
                let ray = Ray::new(Vec3::new(x, 3.0, z), Vec3::new(0.1, -1.0, 0.05));
                let mut out = Vec::new();
                csg.hits(&ray, &mut Stats::default(), &mut out);
                let mut t: Vec<f64> = out.iter().map(|h| h.t).collect();
                t.sort_by(f64::total_cmp);
                assert_eq!(t, brute_force(&csg, &ray), "{kind:?}, ray {k}");
                seen += t.len();
            }
        }
        assert!(seen > 500, "too few hits to mean anything: {seen}");
    }

    #[test]
    fn inverted_union_is_inside_nowhere_near_children() {
        let inv = Node::Csg(Csg::new(CsgKind::Union, vec![ball(0.0), ball(3.0)])).invert();
        assert!(!inv.inside(Vec3::ZERO));
        assert!(inv.inside(Vec3::new(1.5, 0.0, 0.0)));
    }
}
