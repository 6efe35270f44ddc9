//! Building the BVH top-down with the surface area heuristic over 16 centroid bins per
//! axis. Items are copied once into compact `f32` records (outward-rounded boxes) that
//! are partitioned in place, so each level costs one binning pass and one partition
//! pass over its items: O(n log n) with no refolding of boxes, since both children's
//! boxes come out of those passes. The first pass over all items, the binning of large
//! nodes and large subtrees run in parallel; the node array is laid out in depth-first
//! order whatever the thread count, so the tree is the same.

use super::node::{Box32, Child, Node};
use crate::math::Aabb;
use rayon::prelude::*;

const BINS: usize = 16;
/// Most items in a leaf; smaller leaves are made when the heuristic prefers them.
const MAX_LEAF: usize = 4;
/// Cost of testing a node's box relative to testing an item.
const TRAVERSAL_COST: f32 = 1.0;
/// Below this depth splits follow the heuristic; past it, they halve the items, which
/// bounds the depth of any tree by [`MAX_DEPTH`].
const SAH_DEPTH: usize = 64;
/// Deepest inner node of any tree: median splits of at most 2^32 items reach leaves of
/// [`MAX_LEAF`] within 31 levels.
pub const MAX_DEPTH: usize = SAH_DEPTH + 32;
/// Subtrees with this many items, in the top [`PARALLEL_DEPTH`] levels, are built on
/// their own thread: up to 16 tasks keep two to eight threads busy, while deeper
/// parallel levels would only add copies of the subtrees' nodes (see [`append`]).
const PARALLEL: usize = 4096;
const PARALLEL_DEPTH: usize = 4;
/// Items per task of the first pass over all items and of parallel binning.
const CHUNK: usize = 4096;
/// Nodes with this many items are binned in parallel: only the top levels of big trees,
/// where fewer subtrees than threads are being built.
const PARALLEL_BINNING: usize = 64 * 1024;

#[derive(Clone, Copy)]
struct Prim {
    bounds: Box32,
    id: u32,
}

/// The boxes of a node's items and of their (doubled) centroids.
#[derive(Clone, Copy)]
struct Span {
    bounds: Box32,
    centroids: Box32,
}

impl Span {
    const EMPTY: Span = Span {
        bounds: Box32::EMPTY,
        centroids: Box32::EMPTY,
    };

    #[inline]
    fn add(&mut self, p: &Prim) {
        self.bounds = self.bounds.union(&p.bounds);
        self.centroids = self.centroids.union(&Box32::point(p.bounds.centre2()));
    }

    fn of(prims: &[Prim]) -> Span {
        let mut s = Span::EMPTY;
        prims.iter().for_each(|p| s.add(p));
        s
    }

    /// The axis along which the centroids spread furthest.
    fn widest_axis(&self) -> usize {
        let c = &self.centroids.b;
        (0..3)
            .max_by(|&a, &b| (c[1][a] - c[0][a]).total_cmp(&(c[1][b] - c[0][b])))
            .unwrap_or(0)
    }

    fn merge(mut self, o: Span) -> Span {
        self.bounds = self.bounds.union(&o.bounds);
        self.centroids = self.centroids.union(&o.centroids);
        self
    }
}

/// A built tree: inner nodes, the root, the items in leaf order (leaves refer to
/// positions in it) and the exact bounds of all items.
pub struct Built {
    pub nodes: Vec<Node>,
    pub root: Child,
    pub order: Vec<u32>,
    pub bounds: Aabb,
}

/// Builds over `n` items, item `i` with bounds `bounds_of(i)`.
pub fn build(n: usize, bounds_of: impl Fn(usize) -> Aabb + Sync) -> Built {
    let mut prims = vec![
        Prim {
            bounds: Box32::EMPTY,
            id: 0,
        };
        n
    ];
    // One pass makes the records and measures them: each item's box is computed once
    // (for a mesh, three vertex lookups) and the records are read while still in cache.
    // Unions are exact, so any reduction order gives the same boxes.
    let (bounds, span) = prims
        .par_chunks_mut(CHUNK)
        .enumerate()
        .map(|(c, chunk)| {
            let (mut exact, mut span) = (Aabb::EMPTY, Span::EMPTY);
            for (k, p) in chunk.iter_mut().enumerate() {
                let i = c * CHUNK + k;
                let b = bounds_of(i);
                *p = Prim {
                    bounds: Box32::outward(&b),
                    id: i as u32,
                };
                exact = exact.union(&b);
                span.add(p);
            }
            (exact, span)
        })
        .reduce(
            || (Aabb::EMPTY, Span::EMPTY),
            |a, b| (a.0.union(&b.0), a.1.merge(b.1)),
        );
    let mut nodes = Vec::with_capacity(n / 2);
    let (root, depth) = subtree(&mut prims, 0, &span, 0, &mut nodes);
    assert!(depth <= MAX_DEPTH, "BVH depth {depth} past its bound");
    nodes.shrink_to_fit();
    Built {
        nodes,
        root,
        order: prims.iter().map(|p| p.id).collect(),
        bounds,
    }
}

/// Builds the subtree over `prims` (leaf positions from `first`) into `out`; returns
/// its root and the depth of its deepest inner node below this one.
fn subtree(
    prims: &mut [Prim],
    first: usize,
    span: &Span,
    depth: usize,
    out: &mut Vec<Node>,
) -> (Child, usize) {
    let Some((mid, spans)) = split(prims, span, depth) else {
        let leaf = Child {
            index: first as u32,
            count: prims.len() as u32,
        };
        return (leaf, 0);
    };
    let slot = out.len();
    out.push(Node::new([&span.bounds; 2], [Child::default(); 2]));
    let n = prims.len();
    let (l, r) = prims.split_at_mut(mid);
    let ((lc, ld), (rc, rd)) = if n >= PARALLEL && depth < PARALLEL_DEPTH {
        // The left half goes straight into `out`, the right one into an array of its
        // own appended after it: the same depth-first layout as the serial build.
        let ((lc, ld), (rv, rc, rd)) = rayon::join(
            || subtree(l, first, &spans[0], depth + 1, out),
            || {
                let mut v = Vec::with_capacity(r.len() / 2);
                let (c, d) = subtree(r, first + mid, &spans[1], depth + 1, &mut v);
                (v, c, d)
            },
        );
        ((lc, ld), (append(out, rv, rc), rd))
    } else {
        let left = subtree(l, first, &spans[0], depth + 1, out);
        (left, subtree(r, first + mid, &spans[1], depth + 1, out))
    };
    let (children, depths) = ([lc, rc], [ld, rd]);
    out[slot] = Node::new([&spans[0].bounds, &spans[1].bounds], children);
    let root = Child {
        index: slot as u32,
        count: 0,
    };
    (root, 1 + depths[0].max(depths[1]))
}

/// Appends a subtree built in its own array, renumbering its nodes; returns its root.
fn append(out: &mut Vec<Node>, nodes: Vec<Node>, root: Child) -> Child {
    let by = out.len() as u32;
    out.extend(nodes.iter().map(|n| n.shifted(by)));
    if root.is_leaf() {
        root
    } else {
        Child {
            index: root.index + by,
            count: 0,
        }
    }
}

/// Reorders `prims` into two non-empty halves; returns where the right one starts and
/// both halves' spans, or `None` for a leaf.
fn split(prims: &mut [Prim], span: &Span, depth: usize) -> Option<(usize, [Span; 2])> {
    let n = prims.len();
    if n <= 1 {
        return None;
    }
    if depth < SAH_DEPTH {
        if let Some(cut) = best_cut(prims, span) {
            let area = span.bounds.half_area();
            if n <= MAX_LEAF && n as f32 * area <= TRAVERSAL_COST * area + cut.cost {
                return None;
            }
            return Some(partition(prims, &cut));
        }
    }
    if n <= MAX_LEAF {
        return None;
    }
    Some(halve(prims, span))
}

/// A plane between centroid bins: items in bins below `bin` go left.
struct Cut {
    axis: usize,
    bin: usize,
    lo: f32,
    scale: f32,
    cost: f32,
}

impl Cut {
    /// Whether `p`'s bin is below the cut's: the same answer as comparing [`bin_of`]'s
    /// index, since truncating a position that is not negative leaves it below the
    /// whole number `bin` exactly when it was below it; a NaN goes left, as it lands in
    /// bin 0. Without the float-to-integer conversion the partition pass took a third
    /// fewer instructions.
    #[inline]
    fn goes_left(&self, p: &Prim) -> bool {
        let x = (p.bounds.centroid2(self.axis) - self.lo) * self.scale;
        x < self.bin as f32 || x.is_nan()
    }
}

/// The bin of (doubled) centroid `c`: its position `(c - lo) * scale`, which is not
/// negative, truncated and clamped to the last bin; a NaN centroid (an empty box) lands
/// in bin 0. Clamped in `f32` first, so the conversion to an integer needs no range
/// handling beyond `i32`'s.
#[inline]
fn bin_of(c: f32, lo: f32, scale: f32, bins: usize) -> usize {
    let x = (c - lo) * scale;
    let last = (bins - 1) as f32;
    // Written so that a NaN stays one: converted, it becomes 0.
    let x = if x >= last { last } else { x };
    (x as i32).max(0) as usize
}

/// The cheapest cut by the surface area heuristic across the widest extent of the
/// centroids, from one binning pass (binning all three axes costs three times as much).
fn best_cut(prims: &[Prim], span: &Span) -> Option<Cut> {
    let c = &span.centroids.b;
    let axis = span.widest_axis();
    let (lo, ext) = (c[0][axis], c[1][axis] - c[0][axis]);
    if !(ext > 0.0 && ext.is_finite()) {
        return None;
    }
    // Small nodes get fewer bins: the sweep over the bins would cost more than the
    // binning (a tenth of the build's instructions went there).
    let nb = prims.len().min(BINS);
    let scale = nb as f32 / ext;
    let fill = |chunk: &[Prim]| fill_bins(chunk, axis, lo, scale, nb);
    // Bins merge exactly (unions and counts), so binning a big node's chunks in
    // parallel finds the same cut; it spares the other threads waiting on the root.
    let bins = if prims.len() >= PARALLEL_BINNING {
        prims
            .par_chunks(CHUNK)
            .map(fill)
            .reduce(|| [(Box32::EMPTY, 0); BINS], merge_bins)
    } else {
        fill(prims)
    };
    let bins = &bins[..nb];
    // Areas and counts of everything at or above each bin.
    let mut right = [(0.0f32, 0u32); BINS];
    let mut acc = (Box32::EMPTY, 0u32);
    for k in (1..nb).rev() {
        acc = (acc.0.union(&bins[k].0), acc.1 + bins[k].1);
        right[k] = (acc.0.half_area(), acc.1);
    }
    let mut best: Option<Cut> = None;
    let mut left = (Box32::EMPTY, 0u32);
    for bin in 1..nb {
        left = (left.0.union(&bins[bin - 1].0), left.1 + bins[bin - 1].1);
        let (ra, rn) = right[bin];
        if left.1 == 0 || rn == 0 {
            continue;
        }
        let cost = left.1 as f32 * left.0.half_area() + rn as f32 * ra;
        if best.as_ref().is_none_or(|b| cost < b.cost) {
            best = Some(Cut {
                axis,
                bin,
                lo,
                scale,
                cost,
            });
        }
    }
    best
}

type Bins = [(Box32, u32); BINS];

/// The box and count of the items in each of the first `nb` bins along `axis`.
fn fill_bins(prims: &[Prim], axis: usize, lo: f32, scale: f32, nb: usize) -> Bins {
    // Neighbouring items mostly share a bin; alternating between two sets of bins
    // halves the chain of dependent updates.
    let mut sets = [[(Box32::EMPTY, 0u32); BINS]; 2];
    for (k, p) in prims.iter().enumerate() {
        let bin = &mut sets[k & 1][bin_of(p.bounds.centroid2(axis), lo, scale, nb)];
        bin.0 = bin.0.union(&p.bounds);
        bin.1 += 1;
    }
    merge_bins(sets[0], sets[1])
}

fn merge_bins(a: Bins, b: Bins) -> Bins {
    std::array::from_fn(|k| (a[k].0.union(&b[k].0), a[k].1 + b[k].1))
}

/// Moves the items left of `cut` to the front, measuring both sides on the way.
fn partition(prims: &mut [Prim], cut: &Cut) -> (usize, [Span; 2]) {
    let mut spans = [Span::EMPTY; 2];
    let (mut i, mut j) = (0, prims.len());
    while i < j {
        if cut.goes_left(&prims[i]) {
            spans[0].add(&prims[i]);
            i += 1;
        } else {
            j -= 1;
            prims.swap(i, j);
            spans[1].add(&prims[j]);
        }
    }
    (i, spans)
}

/// Splits at the median centroid on the widest axis (ties by item), for items the
/// heuristic cannot separate and for subtrees past [`SAH_DEPTH`].
fn halve(prims: &mut [Prim], span: &Span) -> (usize, [Span; 2]) {
    let axis = span.widest_axis();
    let mid = prims.len() / 2;
    prims.select_nth_unstable_by(mid, |p, q| {
        let key = |p: &Prim| p.bounds.centroid2(axis);
        key(p).total_cmp(&key(q)).then(p.id.cmp(&q.id))
    });
    (mid, [Span::of(&prims[..mid]), Span::of(&prims[mid..])])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;

    /// Levels of inner nodes below and including `c`.
    fn depth(b: &Built, c: Child) -> usize {
        if c.is_leaf() {
            return 0;
        }
        let n = &b.nodes[c.index as usize];
        1 + depth(b, n.children[0]).max(depth(b, n.children[1]))
    }

    fn unit_at(x: f64) -> Aabb {
        Aabb::new(Vec3::new(x, 0.0, 0.0), Vec3::new(x + 1.0, 1.0, 1.0))
    }

    #[test]
    fn every_item_lands_in_exactly_one_leaf() {
        let boxes: Vec<Aabb> = (0..1000).map(|i| unit_at((i * 37 % 1000) as f64)).collect();
        let b = build(boxes.len(), |i| boxes[i]);
        let mut order = b.order.clone();
        order.sort();
        assert_eq!(order, (0..1000).collect::<Vec<u32>>());
        assert_eq!(b.bounds.max.x, 1000.0);
        let mut covered = vec![0u32; 1000];
        for node in &b.nodes {
            for c in node.children.iter().filter(|c| c.is_leaf()) {
                assert!(c.count as usize <= MAX_LEAF);
                for k in c.index..c.index + c.count {
                    covered[k as usize] += 1;
                }
            }
        }
        assert!(covered.iter().all(|&k| k == 1));
    }

    #[test]
    fn degenerate_inputs_keep_the_depth_bounded() {
        // All centroids equal: the heuristic has no cut and the items are halved.
        let same = build(5000, |_| unit_at(0.0));
        let d = depth(&same, same.root);
        assert!((10..=13).contains(&d), "{d}");
        // Exponentially growing items: heuristic cuts peel off a few items at a time.
        let spread = build(400, |i| {
            let x = 1.2f64.powi(i as i32) * 1e-12;
            Aabb::new(Vec3::splat(x), Vec3::splat(x * 1.01))
        });
        let d = depth(&spread, spread.root);
        assert!(d > 32 && d <= MAX_DEPTH, "{d}");
    }

    /// The bin index and the cut test agree with truncating the position and
    /// clamping it, NaN in bin 0.
    #[test]
    fn bins_and_cuts_agree_with_truncation() {
        let xs = [
            0.0,
            0.5,
            0.999,
            1.0,
            3.0,
            14.99,
            15.0,
            15.5,
            16.0,
            1e9,
            f32::INFINITY,
        ];
        for bins in [2, 5, 16] {
            for &x in xs.iter().chain(&[f32::NAN]) {
                let want = (x as usize).min(bins - 1);
                assert_eq!(bin_of(x, 0.0, 1.0, bins), want, "{x} of {bins}");
                for bin in 1..bins {
                    let cut = Cut {
                        axis: 0,
                        bin,
                        lo: 0.0,
                        scale: 1.0,
                        cost: 0.0,
                    };
                    let p = Prim {
                        bounds: Box32::point([x / 2.0; 4]),
                        id: 0,
                    };
                    assert_eq!(cut.goes_left(&p), want < bin, "{x} at {bin} of {bins}");
                }
            }
        }
    }

    #[test]
    fn past_the_heuristic_depth_items_are_halved() {
        let mut prims: Vec<Prim> = (0..9)
            .map(|i| Prim {
                bounds: Box32::outward(&unit_at(1.5f64.powi(i))),
                id: i as u32,
            })
            .collect();
        let span = Span::of(&prims);
        let (mid, _) = split(&mut prims, &span, SAH_DEPTH - 1).unwrap();
        assert_ne!(mid, 4);
        let (mid, _) = split(&mut prims, &span, SAH_DEPTH).unwrap();
        assert_eq!(mid, 4);
        let mut left: Vec<u32> = prims[..4].iter().map(|p| p.id).collect();
        left.sort();
        assert_eq!(left, [0, 1, 2, 3]);
    }

    #[test]
    fn the_tree_does_not_depend_on_the_thread_count() {
        let boxes: Vec<Aabb> = (0..30 * PARALLEL)
            .map(|i| unit_at(((i * 7919) % 10007) as f64 * 0.3))
            .collect();
        let serial = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let one = serial.install(|| build(boxes.len(), |i| boxes[i]));
        let many = build(boxes.len(), |i| boxes[i]);
        assert_eq!(one.order, many.order);
        assert_eq!(one.nodes.len(), many.nodes.len());
        for (a, b) in one.nodes.iter().zip(&many.nodes) {
            assert_eq!(format!("{a:?}"), format!("{b:?}"));
        }
    }
}
