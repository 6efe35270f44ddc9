//! A bounding volume hierarchy: binary, built with the surface area heuristic
//! ([`build`]), then collapsed into nodes of four children tested together in `f32`
//! with outward rounding ([`wide`]), traversed nearest child first with a shrinking
//! distance limit. [`Tree`] is the bare hierarchy whose leaves are ranges of a leaf
//! order the caller lays its own data out in (meshes keep their triangles so); [`Bvh`]
//! adds the items' exact boxes, tested before an item is visited, for the top-level
//! objects.

mod build;
mod node;
mod wide;

use self::build::MAX_DEPTH;
use self::node::Child;
pub use self::wide::SlabRay;
use self::wide::{limit32, Wide, WIDTH};
use super::BoxTests;
use crate::math::{Aabb, Ray};
use std::ops::Range;

/// Traversal stack entries that cover the trees of ordinary scenes (a million-triangle
/// mesh needs about forty).
const SHORT_STACK: usize = 64;
/// Entries any tree can need: a visit leaves at most `WIDTH - 1` lanes pending, and a
/// wide node spans at least one level of the binary tree, whose depth the builder bounds.
const LONG_STACK: usize = (WIDTH - 1) * (MAX_DEPTH + 1);

#[derive(Clone, Debug)]
pub struct Tree {
    nodes: Vec<Wide>,
    root: Child,
    /// The most entries the traversal stack holds at once.
    stack: usize,
    /// The exact union of the items' boxes, tested first.
    bounds: Aabb,
}

impl Default for Tree {
    fn default() -> Tree {
        Tree {
            nodes: Vec::new(),
            root: Child::default(),
            stack: 0,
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
        let mut tree = Tree {
            nodes: Vec::new(),
            root: b.root,
            stack: 0,
            bounds: b.bounds,
        };
        if !b.root.is_leaf() {
            let wide = wide::collapse(&b.nodes, b.root);
            assert!(
                wide.stack <= LONG_STACK,
                "BVH stack {} past its bound",
                wide.stack
            );
            tree.nodes = wide.nodes;
            tree.stack = wide.stack;
            tree.root = Child { index: 0, count: 0 };
        }
        (tree, b.order)
    }

    /// The union of the items' boxes.
    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// Calls `leaf(positions, limit, boxes)` for every leaf whose box the ray `r` (made
    /// from `ray`) meets before `limit`, nearer subtrees first; `leaf` returns the new
    /// limit (the nearest hit so far), which is also returned.
    #[inline]
    pub fn traverse(
        &self,
        ray: &Ray,
        r: &SlabRay,
        limit: f64,
        boxes: &mut BoxTests,
        leaf: impl FnMut(Range<usize>, f64, &mut BoxTests) -> f64,
    ) -> f64 {
        if !self.root.is_leaf() && self.nodes.is_empty() {
            return limit;
        }
        if !boxes.hit(&self.bounds, ray, limit) {
            return limit;
        }
        if self.stack <= SHORT_STACK {
            self.walk::<SHORT_STACK>(r, limit, boxes, leaf)
        } else {
            self.walk::<LONG_STACK>(r, limit, boxes, leaf)
        }
    }

    /// [`Tree::traverse`] below the bounds test with a stack of `N` entries. Kept out
    /// of line: inlined into `Mesh::intersect`, the node test lost its vector form.
    #[inline(never)]
    fn walk<const N: usize>(
        &self,
        r: &SlabRay,
        mut limit: f64,
        boxes: &mut BoxTests,
        mut leaf: impl FnMut(Range<usize>, f64, &mut BoxTests) -> f64,
    ) -> f64 {
        let mut stack = [(Child::default(), 0.0f32); N];
        let mut top = 0;
        let mut cur = self.root;
        let mut limit32 = limit32(limit);
        loop {
            if cur.is_leaf() {
                let first = cur.index as usize;
                let l = leaf(first..first + cur.count as usize, limit, boxes);
                if l != limit {
                    limit = l;
                    limit32 = self::limit32(l);
                }
            } else {
                let node = &self.nodes[cur.index as usize];
                let (t, mask) = node.hit(r, limit32);
                boxes.tested += u64::from(node.len());
                boxes.passed += u64::from(mask.count_ones());
                if mask != 0 {
                    let lanes = Lanes {
                        t: &t,
                        children: &node.children,
                    };
                    let (near, pending) = lanes.order(mask, &mut stack[top..]);
                    top += pending;
                    cur = near;
                    continue;
                }
            }
            // Pop the nearest pending subtree the shrunken limit still reaches.
            loop {
                if top == 0 {
                    return limit;
                }
                top -= 1;
                let (child, entry) = stack[top];
                if entry <= limit32 {
                    cur = child;
                    break;
                }
            }
        }
    }
}

/// The lanes of a node the ray entered, with their entry distances.
struct Lanes<'a> {
    t: &'a [f32; WIDTH],
    children: &'a [Child; WIDTH],
}

impl Lanes<'_> {
    /// Of the lanes in `mask` (not empty), returns the nearest and pushes the others
    /// onto `stack` farthest first, returning how many. One and two hits, the common
    /// cases, skip the sort.
    #[inline(always)]
    fn order(&self, mask: u32, stack: &mut [(Child, f32)]) -> (Child, usize) {
        let lane = |k: u32| (self.children[k as usize], self.t[k as usize]);
        let mut m = mask;
        let first = lane(m.trailing_zeros());
        m &= m - 1;
        if m == 0 {
            return (first.0, 0);
        }
        let second = lane(m.trailing_zeros());
        m &= m - 1;
        if m == 0 {
            let (near, far) = if first.1 <= second.1 {
                (first, second)
            } else {
                (second, first)
            };
            stack[0] = far;
            return (near.0, 1);
        }
        let mut hits = [first, second, first, first];
        if hits[0].1 < hits[1].1 {
            hits.swap(0, 1);
        }
        let mut n = 2;
        while m != 0 {
            let hit = lane(m.trailing_zeros());
            m &= m - 1;
            let mut j = n;
            while j > 0 && hits[j - 1].1 < hit.1 {
                hits[j] = hits[j - 1];
                j -= 1;
            }
            hits[j] = hit;
            n += 1;
        }
        stack[..n - 1].copy_from_slice(&hits[..n - 1]);
        (hits[n - 1].0, n - 1)
    }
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
