//! A bounding volume hierarchy: binary, built with the surface area heuristic
//! ([`build`]), with each node holding its children's outward-rounded `f32` boxes in one
//! cache line ([`node`]), traversed nearest child first with a shrinking distance limit.
//! [`Tree`] is the bare hierarchy whose leaves are ranges of a leaf order the caller
//! lays its own data out in (meshes keep their triangles so); [`Bvh`] adds the items'
//! exact boxes, tested before an item is visited, for the top-level objects.

mod build;
mod node;

use self::build::MAX_DEPTH;
pub use self::node::SlabRay;
use self::node::{Child, Node};
use super::BoxTests;
use crate::math::{Aabb, Ray};
use std::ops::Range;

/// Entries of the traversal stack: one per level at most, and the builder bounds the
/// depth, so it never fills.
const STACK: usize = MAX_DEPTH + 1;

#[derive(Clone, Debug)]
pub struct Tree {
    nodes: Vec<Node>,
    root: Child,
    /// The exact union of the items' boxes, tested first.
    bounds: Aabb,
}

impl Default for Tree {
    fn default() -> Tree {
        Tree {
            nodes: Vec::new(),
            root: Child::default(),
            bounds: Aabb::EMPTY,
        }
    }
}

impl Tree {
    /// Builds over `n` items, item `i` with bounds `bounds_of(i)`; returns the tree and
    /// the leaf order: leaf position `k` holds item `order[k]`.
    pub fn build(n: usize, bounds_of: impl Fn(usize) -> Aabb + Sync) -> (Tree, Vec<u32>) {
        if n == 0 {
            return (Tree::default(), Vec::new());
        }
        let b = build::build(n, bounds_of);
        let tree = Tree {
            nodes: b.nodes,
            root: b.root,
            bounds: b.bounds,
        };
        (tree, b.order)
    }

    /// The union of the items' boxes.
    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// Calls `leaf(positions, limit, boxes)` for every leaf whose box the ray `r` (made
    /// from `ray`) meets before `limit`, nearer subtrees first; `leaf` returns the new
    /// limit (the nearest hit so far), which is also returned. Kept out of line: inlined
    /// into `Mesh::intersect`, the node test lost its vector form and the primary-ray
    /// benchmark took 16% more instructions.
    #[inline(never)]
    pub fn traverse(
        &self,
        ray: &Ray,
        r: &SlabRay,
        mut limit: f64,
        boxes: &mut BoxTests,
        mut leaf: impl FnMut(Range<usize>, f64, &mut BoxTests) -> f64,
    ) -> f64 {
        if !self.root.is_leaf() && self.nodes.is_empty() {
            return limit;
        }
        if !boxes.hit(&self.bounds, ray, limit) {
            return limit;
        }
        let mut stack = [(Child::default(), 0.0f64); STACK];
        let mut top = 0;
        let mut cur = self.root;
        loop {
            if cur.is_leaf() {
                let first = cur.index as usize;
                limit = leaf(first..first + cur.count as usize, limit, boxes);
            } else {
                let node = &self.nodes[cur.index as usize];
                let [c0, c1] = node.children;
                match count_hits(boxes, node.hit(r, limit)) {
                    [Some(t0), Some(t1)] => {
                        let (near, far) = if t0 <= t1 {
                            (c0, (c1, t1))
                        } else {
                            (c1, (c0, t0))
                        };
                        stack[top] = far;
                        top += 1;
                        cur = near;
                        continue;
                    }
                    [Some(_), None] => {
                        cur = c0;
                        continue;
                    }
                    [None, Some(_)] => {
                        cur = c1;
                        continue;
                    }
                    [None, None] => {}
                }
            }
            // Pop the nearest pending subtree the shrunken limit still reaches.
            loop {
                if top == 0 {
                    return limit;
                }
                top -= 1;
                let (child, entry) = stack[top];
                if entry <= limit {
                    cur = child;
                    break;
                }
            }
        }
    }
}

#[inline(always)]
fn count_hits(boxes: &mut BoxTests, hits: [Option<f64>; 2]) -> [Option<f64>; 2] {
    boxes.tested += 2;
    for h in &hits {
        if h.is_some() {
            boxes.passed += 1;
        }
    }
    hits
}

/// A [`Tree`] over items with exact boxes, each box tested before its item is visited.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    tree: Tree,
    /// Items in leaf order, with their boxes.
    items: Vec<u32>,
    item_bounds: Vec<Aabb>,
}

impl Bvh {
    /// Builds over item `i` with bounds `bounds[i]`.
    pub fn build(bounds: &[Aabb]) -> Bvh {
        let (tree, items) = Tree::build(bounds.len(), |i| bounds[i]);
        let item_bounds = items.iter().map(|&i| bounds[i as usize]).collect();
        Bvh {
            tree,
            items,
            item_bounds,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Calls `visit(item, limit)` for every item whose box the ray meets before `limit`;
    /// `visit` returns the new limit (the nearest hit so far).
    pub fn traverse(
        &self,
        ray: &Ray,
        limit: f64,
        boxes: &mut BoxTests,
        mut visit: impl FnMut(u32, f64) -> f64,
    ) -> f64 {
        let r = SlabRay::new(ray);
        self.tree
            .traverse(ray, &r, limit, boxes, |leaf, mut limit, boxes| {
                for k in leaf {
                    if boxes.hit(&self.item_bounds[k], ray, limit) {
                        limit = visit(self.items[k], limit);
                    }
                }
                limit
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;

    fn seen(bvh: &Bvh, ray: &Ray, limit: f64) -> Vec<u32> {
        let mut seen = Vec::new();
        bvh.traverse(ray, limit, &mut BoxTests::default(), |i, l| {
            seen.push(i);
            l
        });
        seen.sort();
        seen
    }

    #[test]
    fn finds_every_box_on_the_ray_and_prunes_by_limit() {
        let boxes: Vec<Aabb> = (0..50)
            .map(|i| {
                let c = Vec3::new(i as f64 * 3.0, (i % 5) as f64 * 3.0, 0.0);
                Aabb::new(c - Vec3::splat(1.0), c + Vec3::splat(1.0))
            })
            .collect();
        let bvh = Bvh::build(&boxes);
        let ray = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X);
        let expect: Vec<u32> = (0..50).filter(|i| i % 5 == 0).collect();
        assert_eq!(seen(&bvh, &ray, f64::INFINITY), expect);
        assert_eq!(seen(&bvh, &ray, 12.0), [0]);
    }

    #[test]
    fn one_item_and_no_items() {
        let one = Bvh::build(&[Aabb::new(Vec3::ZERO, Vec3::splat(1.0))]);
        let ray = Ray::new(Vec3::new(0.5, 0.5, -1.0), Vec3::Z);
        assert_eq!(seen(&one, &ray, f64::INFINITY), [0]);
        let none = Bvh::build(&[]);
        assert!(none.is_empty());
        assert_eq!(seen(&none, &ray, f64::INFINITY), Vec::<u32>::new());
    }

    /// A tree as deep as the builder allows still finds every box: the stack holds.
    #[test]
    fn the_deepest_trees_lose_nothing() {
        let boxes: Vec<Aabb> = (0..400)
            .map(|i| {
                let x = 1.2f64.powi(i) * 1e-12;
                Aabb::new(Vec3::splat(x), Vec3::splat(x * 1.01))
            })
            .collect();
        let bvh = Bvh::build(&boxes);
        // Along the diagonal every box is on the ray.
        let ray = Ray::new(Vec3::splat(-1.0), Vec3::splat(1.0));
        assert_eq!(
            seen(&bvh, &ray, f64::INFINITY),
            (0..400).collect::<Vec<u32>>()
        );
    }
}
