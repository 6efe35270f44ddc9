//! The BVH as traversed: the builder's binary tree collapsed into nodes of up to four
//! children whose `f32` boxes sit lane by lane, so that one pass of vector arithmetic
//! tests all four, and the ray prepared for that test in `f32` with every rounding
//! taken outward (the origin rounded to each side, the inverse direction shrunk for
//! entries and widened for exits). A box the exact ray meets before the limit is never
//! missed, and an entry distance is never above the exact one, so the traversal finds
//! the same hits as an exact one, whatever the order it visits them in.

use super::node::{down, up, Box32, Child, Node};
use crate::math::Ray;

/// Children of a node.
pub const WIDTH: usize = 4;

/// A lane without a child: node 0 is the root, never anyone's child. Its box is empty,
/// so no ray enters it.
const NONE: Child = Child { index: 0, count: 0 };

/// Up to [`WIDTH`] children and their boxes: `planes[side][axis][lane]`, side 0 the
/// low planes, 1 the high ones. 128 bytes, two cache lines.
#[repr(C, align(64))]
#[derive(Clone, Copy, Debug)]
pub struct Wide {
    planes: [[[f32; WIDTH]; 3]; 2],
    pub children: [Child; WIDTH],
}

impl Wide {
    fn new(lanes: &[(Box32, Child)]) -> Wide {
        let mut node = Wide {
            planes: [[[f32::INFINITY; WIDTH]; 3], [[f32::NEG_INFINITY; WIDTH]; 3]],
            children: [NONE; WIDTH],
        };
        for (k, (b, c)) in lanes.iter().enumerate() {
            for axis in 0..3 {
                node.planes[0][axis][k] = b.b[0][axis];
                node.planes[1][axis][k] = b.b[1][axis];
            }
            node.children[k] = *c;
        }
        node
    }

    /// How many lanes hold a child.
    #[inline]
    pub fn len(&self) -> u32 {
        self.children.iter().map(|&c| u32::from(c != NONE)).sum()
    }

    /// Each lane's entry distance into its box and a mask of the lanes whose box the
    /// ray meets before `limit` (bit `k` for lane `k`): four lanes in one vector.
    #[cfg(all(target_arch = "x86_64", target_feature = "sse"))]
    #[inline(always)]
    pub fn hit(&self, r: &SlabRay, limit: f32) -> ([f32; WIDTH], u32) {
        // SAFETY: these intrinsics take no pointers and need only SSE, which the cfg
        // above guarantees is enabled for the whole build. (Written out because the
        // lane-by-lane form stayed scalar: 150 instructions a node instead of 30.)
        unsafe { self.hit_sse(r, limit) }
    }

    #[cfg(all(target_arch = "x86_64", target_feature = "sse"))]
    #[inline(always)]
    unsafe fn hit_sse(&self, r: &SlabRay, limit: f32) -> ([f32; WIDTH], u32) {
        use std::arch::x86_64::*;
        let load = |v: &[f32; WIDTH]| _mm_set_ps(v[3], v[2], v[1], v[0]);
        let mut t0 = _mm_setzero_ps();
        let mut t1 = _mm_set1_ps(limit);
        for a in 0..3 {
            let near = load(&self.planes[r.near[a]][a]);
            let far = load(&self.planes[r.near[a] ^ 1][a]);
            let tn = _mm_mul_ps(
                _mm_sub_ps(near, _mm_set1_ps(r.o_near[a])),
                _mm_set1_ps(r.i_near[a]),
            );
            let tf = _mm_mul_ps(
                _mm_sub_ps(far, _mm_set1_ps(r.o_far[a])),
                _mm_set1_ps(r.i_far[a]),
            );
            // Where an operand is NaN these give the second one: the bound stays.
            t0 = _mm_max_ps(tn, t0);
            t1 = _mm_min_ps(tf, t1);
        }
        let mask = _mm_movemask_ps(_mm_cmple_ps(t0, t1)) as u32;
        let lane = |v: __m128| _mm_cvtss_f32(v);
        let t = [
            lane(t0),
            lane(_mm_shuffle_ps::<0b01_01_01_01>(t0, t0)),
            lane(_mm_shuffle_ps::<0b10_10_10_10>(t0, t0)),
            lane(_mm_shuffle_ps::<0b11_11_11_11>(t0, t0)),
        ];
        (t, mask)
    }

    /// [`Wide::hit`] lane by lane: elsewhere, and the reference the vector form is
    /// tested against.
    #[cfg(any(test, not(all(target_arch = "x86_64", target_feature = "sse"))))]
    #[inline(always)]
    pub fn hit_lanes(&self, r: &SlabRay, limit: f32) -> ([f32; WIDTH], u32) {
        let mut t0 = [0.0f32; WIDTH];
        let mut t1 = [limit; WIDTH];
        for a in 0..3 {
            let near = &self.planes[r.near[a]][a];
            let far = &self.planes[r.near[a] ^ 1][a];
            for k in 0..WIDTH {
                let tn = (near[k] - r.o_near[a]) * r.i_near[a];
                let tf = (far[k] - r.o_far[a]) * r.i_far[a];
                // Written so that a NaN (a ray parallel to the slab from one of its
                // planes: inside it) leaves the bound alone.
                t0[k] = if tn > t0[k] { tn } else { t0[k] };
                t1[k] = if tf < t1[k] { tf } else { t1[k] };
            }
        }
        let mut mask = 0;
        for k in 0..WIDTH {
            mask |= u32::from(t0[k] <= t1[k]) << k;
        }
        (t0, mask)
    }

    #[cfg(not(all(target_arch = "x86_64", target_feature = "sse")))]
    #[inline(always)]
    pub fn hit(&self, r: &SlabRay, limit: f32) -> ([f32; WIDTH], u32) {
        self.hit_lanes(r, limit)
    }
}

/// The ray as the node test wants it, per axis: which side's planes it enters by, and
/// the origin and inverse direction to use for entry and exit planes.
///
/// Why the test is conservative: with the origin rounded so that `plane - origin` is
/// nearer zero than the exact difference for entries and farther from it for exits
/// (`up`/`down` by the direction's sign), the rounded subtraction keeps the exact
/// difference's sign, and its relative error (2^-24) and the product's (2^-24) are
/// covered by scaling the inverse direction by 1 ∓ 2^-20 before its own rounding. So a
/// positive entry never comes out above the exact one and an exit not below it; a
/// negative entry only ever meets the bound zero. A zero direction gives infinite
/// inverses, for which the same formulas give the exact slab answer, or a NaN (no bound)
/// when the origin rounds onto a plane.
#[derive(Clone, Copy, Debug)]
pub struct SlabRay {
    /// 0 when the ray enters slab `axis` through its low plane, 1 through its high one.
    near: [usize; 3],
    o_near: [f32; 3],
    o_far: [f32; 3],
    i_near: [f32; 3],
    i_far: [f32; 3],
}

impl SlabRay {
    pub fn new(ray: &Ray) -> SlabRay {
        let mut r = SlabRay {
            near: [0; 3],
            o_near: [0.0; 3],
            o_far: [0.0; 3],
            i_near: [0.0; 3],
            i_far: [0.0; 3],
        };
        const SLACK: f64 = 1.0 / (1u64 << 20) as f64;
        for a in 0..3 {
            let (o, inv) = (ray.origin[a], ray.inv_dir[a]);
            let negative = inv.is_sign_negative();
            r.near[a] = usize::from(negative);
            (r.o_near[a], r.o_far[a]) = if negative {
                (down(o), up(o))
            } else {
                (up(o), down(o))
            };
            if inv.is_infinite() {
                r.i_near[a] = inv as f32;
                r.i_far[a] = inv as f32;
            } else {
                // An entry scale past f32's range would overestimate: keep it finite.
                let near = (inv * (1.0 - SLACK)) as f32;
                r.i_near[a] = near.clamp(f32::MIN, f32::MAX);
                r.i_far[a] = (inv * (1.0 + SLACK)) as f32;
            }
        }
        r
    }
}

/// The smallest `f32` limit not below `limit`.
#[inline]
pub fn limit32(limit: f64) -> f32 {
    up(limit)
}

/// A collapsed tree: its nodes (root first, each node's inner children side by side)
/// and the most entries its traversal stack can hold at once.
pub struct Collapsed {
    pub nodes: Vec<Wide>,
    pub stack: usize,
}

/// Collapses the binary tree `nodes` under inner root `root`: each wide node takes the
/// binary node's children and opens the inner one with the largest box until it has
/// [`WIDTH`] lanes or no inner lane is left.
pub fn collapse(nodes: &[Node], root: Child) -> Collapsed {
    let mut out = vec![Wide::new(&[])];
    // (binary node, wide slot, pending entries on the stack above the slot's parent)
    let mut work = vec![(root.index, 0usize, 0usize)];
    let mut stack = 0;
    while let Some((b, slot, pending)) = work.pop() {
        let (mut lanes, n) = open(nodes, b);
        let lanes = &mut lanes[..n];
        // A visit pushes all its hit lanes but one.
        let pending = pending + n - 1;
        stack = stack.max(pending);
        for lane in lanes.iter_mut() {
            if !lane.1.is_leaf() {
                let s = out.len();
                out.push(Wide::new(&[]));
                work.push((lane.1.index, s, pending));
                lane.1 = Child {
                    index: s as u32,
                    count: 0,
                };
            }
        }
        out[slot] = Wide::new(lanes);
    }
    Collapsed { nodes: out, stack }
}

/// The lanes of the wide node standing for binary node `b`, and how many there are.
fn open(nodes: &[Node], b: u32) -> ([(Box32, Child); WIDTH], usize) {
    let node = &nodes[b as usize];
    let mut lanes = [node.child(0), node.child(1), node.child(0), node.child(0)];
    let mut n = 2;
    while n < WIDTH {
        let widest = (0..n)
            .filter(|&k| !lanes[k].1.is_leaf())
            .max_by(|&x, &y| lanes[x].0.half_area().total_cmp(&lanes[y].0.half_area()));
        let Some(k) = widest else { break };
        let inner = &nodes[lanes[k].1.index as usize];
        lanes.copy_within(k + 1..n, k + 2);
        lanes[k] = inner.child(0);
        lanes[k + 1] = inner.child(1);
        n += 1;
    }
    (lanes, n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Aabb, Vec3};

    /// Over boxes and rays chosen to stress rounding (tiny and huge, origins on planes,
    /// axis-parallel directions, signed zeros), a box the exact slab test accepts is
    /// always accepted, with an entry no farther than the exact one.
    #[test]
    fn the_node_test_never_misses_what_the_exact_test_hits() {
        let coords = [-3.0, -1e-7, -0.0, 0.0, 1.0 / 3.0, 0.1, 0.5, 1.0, 2.5, 1e6];
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut pick = |n: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % n as u64) as usize
        };
        let mut checked = 0;
        for _ in 0..20_000 {
            let mut corner = || Vec3::new(coords[pick(10)], coords[pick(10)], coords[pick(10)]);
            let (p, q) = (corner(), corner());
            let exact = Aabb::new(p.min(q), p.max(q));
            let origin = corner() * (1.0 + pick(3) as f64 * 1e-9);
            let dirs = [-1.0, -0.0, 0.0, 0.3, 1.0, 1e-12];
            let dir = Vec3::new(dirs[pick(6)], dirs[pick(6)], dirs[pick(6)]);
            if dir.length() == 0.0 {
                continue;
            }
            let ray = Ray::new(origin, dir);
            let node = Wide::new(&[(Box32::outward(&exact), Child { index: 1, count: 1 })]);
            for limit in [f64::INFINITY, 1.0, 1e-3] {
                let (t, mask) = node.hit(&SlabRay::new(&ray), limit32(limit));
                let lanes = node.hit_lanes(&SlabRay::new(&ray), limit32(limit));
                assert_eq!(mask, lanes.1, "{exact:?} {ray:?} {limit}");
                assert!((0..WIDTH).all(|k| t[k].to_bits() == lanes.0[k].to_bits()));
                assert_eq!(mask & !1, 0, "empty lanes are never hit");
                if let Some((entry, _)) = exact.span(&ray, limit) {
                    assert_eq!(mask, 1, "{exact:?} {ray:?} {limit}");
                    assert!(t[0] as f64 <= entry, "{exact:?} {ray:?} {limit}");
                    checked += 1;
                }
            }
        }
        assert!(checked > 1000, "{checked}");
    }

    #[test]
    fn collapsing_keeps_every_leaf_once() {
        let boxes: Vec<Aabb> = (0..500)
            .map(|i| {
                let c = Vec3::new((i * 37 % 101) as f64, (i % 7) as f64, 0.0);
                Aabb::new(c, c + Vec3::splat(1.0))
            })
            .collect();
        let b = super::super::build::build(boxes.len(), |i| boxes[i]);
        let wide = collapse(&b.nodes, b.root);
        let mut items = vec![0u32; boxes.len()];
        for node in &wide.nodes {
            for c in node.children.iter().filter(|c| c.is_leaf()) {
                (c.index..c.index + c.count).for_each(|k| items[k as usize] += 1);
            }
        }
        assert!(items.iter().all(|&n| n == 1));
        assert!(wide.nodes.len() < b.nodes.len());
        assert!(wide.stack >= 3 && wide.stack < 3 * 30);
    }
}
