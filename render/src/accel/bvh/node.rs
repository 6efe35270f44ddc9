//! The BVH's node layout and its box test. A node holds its two children's boxes in
//! `f32`, rounded outward from the exact `f64` boxes so that the stored box always
//! contains the true one, and the test runs in `f64` on those (exactly widened) values:
//! a ray that meets an item's true box always passes every node box above it.

use crate::math::{Aabb, Ray};

/// A child reference: an inner node (`count == 0`, `index` is the node) or a leaf
/// (`count` items from position `index` of the leaf order).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Child {
    pub index: u32,
    pub count: u32,
}

impl Child {
    pub fn is_leaf(self) -> bool {
        self.count > 0
    }
}

/// A box in `f32`: `b[0]` is the low corner, `b[1]` the high one. The fourth lane of
/// each is always zero: four lanes make the union two vector instructions (the
/// builder's binning halved its instruction count so).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Box32 {
    pub b: [[f32; 4]; 2],
}

impl Box32 {
    pub const EMPTY: Box32 = Box32 {
        b: [
            [f32::INFINITY, f32::INFINITY, f32::INFINITY, 0.0],
            [f32::NEG_INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY, 0.0],
        ],
    };

    /// The smallest `f32` box containing `a`.
    pub fn outward(a: &Aabb) -> Box32 {
        let lo = [down(a.min.x), down(a.min.y), down(a.min.z), 0.0];
        let hi = [up(a.max.x), up(a.max.y), up(a.max.z), 0.0];
        Box32 { b: [lo, hi] }
    }

    /// The point `p` as a box.
    pub fn point(p: [f32; 4]) -> Box32 {
        Box32 { b: [p, p] }
    }

    /// Twice the centre (fourth lane zero).
    #[inline]
    pub fn centre2(&self) -> [f32; 4] {
        std::array::from_fn(|a| self.b[0][a] + self.b[1][a])
    }

    /// The union; a NaN plane in `o` is ignored. Written as comparisons rather than
    /// `f32::min`, whose NaN handling costs more than the comparison itself.
    #[inline]
    pub fn union(&self, o: &Box32) -> Box32 {
        let mut u = *self;
        for a in 0..4 {
            let (lo, hi) = (o.b[0][a], o.b[1][a]);
            u.b[0][a] = if lo < u.b[0][a] { lo } else { u.b[0][a] };
            u.b[1][a] = if hi > u.b[1][a] { hi } else { u.b[1][a] };
        }
        u
    }

    /// Twice the centre on `axis` (the builder only compares centroids, so the halving
    /// is left out).
    #[inline]
    pub fn centroid2(&self, axis: usize) -> f32 {
        self.b[0][axis] + self.b[1][axis]
    }

    /// Half the surface area; zero for an empty box.
    pub fn half_area(&self) -> f32 {
        let d = [0, 1, 2].map(|a| (self.b[1][a] - self.b[0][a]).max(0.0));
        d[0] * d[1] + d[1] * d[2] + d[2] * d[0]
    }
}

/// The largest `f32` not above `x`.
fn down(x: f64) -> f32 {
    let f = x as f32;
    if f as f64 > x {
        f.next_down()
    } else {
        f
    }
}

/// The smallest `f32` not below `x`.
fn up(x: f64) -> f32 {
    let f = x as f32;
    if (f as f64) < x {
        f.next_up()
    } else {
        f
    }
}

/// An inner node: its children's boxes, stored axis by axis so that both children's
/// planes on one axis sit side by side, and the children themselves. 64 bytes, one
/// cache line.
#[repr(C, align(64))]
#[derive(Clone, Copy, Debug)]
pub struct Node {
    /// `planes[0][axis][child]` low, `planes[1][axis][child]` high.
    planes: [[[f32; 2]; 3]; 2],
    pub children: [Child; 2],
}

impl Node {
    pub fn new(boxes: [&Box32; 2], children: [Child; 2]) -> Node {
        let planes = std::array::from_fn(|side| {
            std::array::from_fn(|axis| [boxes[0].b[side][axis], boxes[1].b[side][axis]])
        });
        Node { planes, children }
    }

    /// This node with its inner children's indices moved up by `by` (when a subtree
    /// built on its own is appended to the node array).
    pub fn shifted(mut self, by: u32) -> Node {
        for c in &mut self.children {
            if !c.is_leaf() {
                c.index += by;
            }
        }
        self
    }

    /// The entry distance of the ray into each child's box before `limit`, `None` for
    /// a child it misses.
    #[inline(always)]
    pub fn hit(&self, r: &SlabRay, limit: f64) -> [Option<f64>; 2] {
        let mut t0 = [0.0f64; 2];
        let mut t1 = [limit; 2];
        for a in 0..3 {
            let near = &self.planes[r.near[a]][a];
            let far = &self.planes[1 - r.near[a]][a];
            for c in 0..2 {
                let tn = (near[c] as f64 - r.origin[a]) * r.inv_dir[a];
                let tf = (far[c] as f64 - r.origin[a]) * r.inv_dir[a];
                // Written so that a NaN (origin on a plane, ray parallel to it: inside
                // that slab) leaves the bound alone.
                t0[c] = if tn > t0[c] { tn } else { t0[c] };
                t1[c] = if tf < t1[c] { tf } else { t1[c] };
            }
        }
        [0, 1].map(|c| (t0[c] <= t1[c]).then_some(t0[c]))
    }
}

/// The ray as the box test wants it: which side of each slab it enters by.
#[derive(Clone, Copy, Debug)]
pub struct SlabRay {
    origin: [f64; 3],
    inv_dir: [f64; 3],
    /// 0 when the ray enters slab `axis` through its low plane, 1 through its high one.
    near: [usize; 3],
}

impl SlabRay {
    pub fn new(ray: &Ray) -> SlabRay {
        let inv = ray.inv_dir;
        SlabRay {
            origin: ray.origin.to_array(),
            inv_dir: inv.to_array(),
            near: [inv.x, inv.y, inv.z].map(|i| usize::from(i.is_sign_negative())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;

    #[test]
    fn outward_rounding_contains_the_box() {
        let a = Aabb::new(Vec3::new(0.1, -0.3, 1e-9), Vec3::new(0.7, 1.0 / 3.0, 1e300));
        let b = Box32::outward(&a);
        for axis in 0..3 {
            assert!((b.b[0][axis] as f64) <= a.min[axis]);
            assert!((b.b[1][axis] as f64) >= a.max[axis]);
        }
        assert_eq!(b.b[1][2], f32::INFINITY);
        assert_eq!(std::mem::size_of::<Node>(), 64);
    }

    #[test]
    fn node_test_agrees_with_the_exact_slab_test() {
        let boxes = [
            Aabb::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0)),
            Aabb::new(Vec3::new(2.0, 0.0, 0.0), Vec3::new(2.0, 1.0, 1.0)),
        ];
        let node = Node::new(
            [&Box32::outward(&boxes[0]), &Box32::outward(&boxes[1])],
            [Child::default(); 2],
        );
        let rays = [
            Ray::new(Vec3::new(-1.0, 0.5, 0.5), Vec3::X),
            Ray::new(Vec3::new(-1.0, 0.0, 0.5), Vec3::X), // along a face plane
            Ray::new(Vec3::new(3.0, 0.5, 0.5), -Vec3::X),
            Ray::new(Vec3::new(0.5, 2.0, 0.5), Vec3::new(0.0, -1.0, 0.0)),
            Ray::new(Vec3::new(0.5, 5.0, 0.5), Vec3::Z),
        ];
        for ray in &rays {
            for limit in [f64::INFINITY, 1.5, 0.2] {
                let got = node.hit(&SlabRay::new(ray), limit);
                for c in 0..2 {
                    let want = boxes[c].span(ray, limit).map(|s| s.0);
                    assert_eq!(got[c], want, "{ray:?} limit {limit} child {c}");
                }
            }
        }
    }
}
