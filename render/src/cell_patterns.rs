//! POV-Ray 3.7's random-cell patterns (pattern.cpp): `cells` and `crackle`. Both give
//! each unit cube of space a repeatable random value or feature point, found by hashing
//! the cube through the noise permutation into a fixed table of 32768 random numbers
//! (POV-Ray's `PatternRands`: a Mersenne Twister with its default seed, scaled to [0, 1)).

use crate::math::Vec3;
use lang::ast::Crackle;
use lang::noise::noise;
use std::sync::OnceLock;

const RANDS: usize = 32768;
const EPSILON: f64 = 1e-10;

/// The shared table of random numbers.
fn rands() -> &'static [f64] {
    static TABLE: OnceLock<Vec<f64>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut mt = Mt19937::new(5489);
        (0..RANDS)
            .map(|_| mt.next() as f64 / 4294967296.0)
            .collect()
    })
}

fn rand(i: usize) -> f64 {
    rands()[i % RANDS]
}

/// The 32-bit Mersenne Twister (MT19937).
struct Mt19937 {
    state: [u32; 624],
    index: usize,
}

impl Mt19937 {
    fn new(seed: u32) -> Mt19937 {
        let mut state = [0u32; 624];
        state[0] = seed;
        for i in 1..624 {
            let prev = state[i - 1];
            state[i] = 1812433253u32
                .wrapping_mul(prev ^ (prev >> 30))
                .wrapping_add(i as u32);
        }
        Mt19937 { state, index: 624 }
    }

    fn twist(&mut self) {
        for i in 0..624 {
            let y = (self.state[i] & 0x8000_0000) | (self.state[(i + 1) % 624] & 0x7fff_ffff);
            let mut v = self.state[(i + 397) % 624] ^ (y >> 1);
            if y & 1 == 1 {
                v ^= 0x9908_b0df;
            }
            self.state[i] = v;
        }
        self.index = 0;
    }

    fn next(&mut self) -> u32 {
        if self.index >= 624 {
            self.twist();
        }
        let mut y = self.state[self.index];
        self.index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }
}

/// POV-Ray's `Hash3d`: a cube's coordinates (low 12 bits each) through the permutation.
fn hash3d(x: i32, y: i32, z: i32) -> usize {
    hash3d_in(lang::noise::hash_table(), x, y, z)
}

fn hash3d_in(h: &[u16; 4096], x: i32, y: i32, z: i32) -> usize {
    let a = h[(x & 0xFFF) as usize] as usize;
    let b = h[a ^ (y & 0xFFF) as usize] as usize;
    h[b ^ (z & 0xFFF) as usize] as usize
}

/// `cells`: one random value per unit cube (cubes are offset by 1e-10, as POV-Ray does).
pub fn cells(p: Vec3) -> f64 {
    let cell = |v: f64| (v + EPSILON).floor() as i32;
    rand(hash3d(cell(p.x), cell(p.y), cell(p.z))).min(1.0)
}

/// The three random numbers POV-Ray draws for unit cube (x, y, z), each in [0, 1).
pub fn cube_randoms(x: i32, y: i32, z: i32) -> Vec3 {
    let seed = hash3d(x, y, z);
    Vec3::new(rand(seed), rand(seed + 1), rand(seed + 2))
}

/// The feature point of unit cube (x, y, z).
fn feature_point(x: i32, y: i32, z: i32) -> Vec3 {
    Vec3::new(x as f64, y as f64, z as f64) + cube_randoms(x, y, z)
}

/// [`feature_point`] with the tables already fetched (the crackle search's inner loop).
fn feature_point_in(h: &[u16; 4096], r: &[f64], x: i32, y: i32, z: i32) -> Vec3 {
    let seed = hash3d_in(h, x, y, z);
    let at = |i: usize| r[i % RANDS];
    Vec3::new(x as f64, y as f64, z as f64) + Vec3::new(at(seed), at(seed + 1), at(seed + 2))
}

/// The 81 neighbour cubes crackle searches: offsets of at most 2 on each axis with at
/// most one axis at 2, in POV-Ray's order (x, then y, then z, from −2 up).
fn neighbours() -> &'static [[i32; 3]] {
    static TABLE: OnceLock<Vec<[i32; 3]>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let r = -2..=2;
        let mut t = Vec::with_capacity(81);
        for x in r.clone() {
            for y in r.clone() {
                for z in r.clone() {
                    let twos = [x, y, z].iter().filter(|c: &&i32| c.abs() == 2).count();
                    if twos <= 1 {
                        t.push([x, y, z]);
                    }
                }
            }
        }
        t
    })
}

/// [`neighbours`] nearest first, each with its place in POV-Ray's order (which breaks
/// ties between equally near feature points). Near cubes first make the bound of
/// [`nearest_three`] tight early, so that most far cubes are never hashed.
fn neighbours_nearest_first() -> &'static [([i32; 3], u8)] {
    static TABLE: OnceLock<Vec<([i32; 3], u8)>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t: Vec<_> = neighbours()
            .iter()
            .zip(0u8..)
            .map(|(&o, i)| (o, i))
            .collect();
        t.sort_by_key(|(o, _)| o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
        t
    })
}

/// A crackle distance raised to the metric (squared for 2, plain for 1).
fn metric_sum(d: Vec3, metric: f64) -> f64 {
    if metric == 2.0 {
        d.dot(d)
    } else if metric == 1.0 {
        d.x.abs() + d.y.abs() + d.z.abs()
    } else {
        d.x.abs().powf(metric) + d.y.abs().powf(metric) + d.z.abs().powf(metric)
    }
}

/// Undoes `metric_sum`'s power.
fn metric_root(v: f64, metric: f64) -> f64 {
    if metric == 2.0 {
        v.sqrt()
    } else if metric == 1.0 {
        v
    } else {
        v.powf(1.0 / metric)
    }
}

/// For the cubes at offsets −2..=2 from `cube` on one axis, the smallest term
/// `metric_sum` can get on that axis from coordinate `v` to a point of that cube. A
/// feature point's coordinate k + r rounds into [k, k + 1], and rounding is monotonic,
/// so the computed term is never below this one; `None` where no such bound is known.
fn axis_bounds(v: f64, cube: i32, metric: f64) -> Option<[f64; 5]> {
    if metric != 2.0 && metric != 1.0 {
        return None;
    }
    Some(std::array::from_fn(|i| {
        let k = cube.wrapping_add(i as i32 - 2) as f64;
        let gap = if v < k {
            k - v
        } else if v > k + 1.0 {
            v - (k + 1.0)
        } else {
            0.0
        };
        if metric == 2.0 {
            gap * gap
        } else {
            gap
        }
    }))
}

/// The 3×3×3 block around the point's cube, which [`neighbours_nearest_first`] lists first.
const INNER_CUBES: usize = 27;

/// A floor for every cube outside the 3×3×3 block: each has an offset of ±2 on some axis
/// and, the other terms being at least 0, its sum is at least that axis's term.
fn outer_floor(bx: &[f64; 5], by: &[f64; 5], bz: &[f64; 5]) -> f64 {
    [bx, by, bz]
        .iter()
        .map(|b| b[0].min(b[4]))
        .fold(f64::INFINITY, f64::min)
}

/// The three smallest metric sums to the feature points around `p`, and which point is
/// the nearest (ties go to the first in POV-Ray's order, as there). Cubes that cannot
/// hold a point nearer than those found so far (the nearest with `nearest_only`, else
/// the third) are skipped: the result is the same as searching all 81.
fn nearest_three(p: Vec3, metric: f64, nearest_only: bool) -> ([f64; 3], Vec3) {
    let cube = |v: f64| (v - EPSILON).floor() as i32;
    let (fx, fy, fz) = (cube(p.x), cube(p.y), cube(p.z));
    let bounds = axis_bounds(p.x, fx, metric)
        .zip(axis_bounds(p.y, fy, metric))
        .zip(axis_bounds(p.z, fz, metric));
    let (h, r) = (lang::noise::hash_table(), rands());
    let mut best = [f64::INFINITY; 3];
    let (mut nearest, mut nearest_rank) = (Vec3::ZERO, u8::MAX);
    for (i, &(o, rank)) in neighbours_nearest_first().iter().enumerate() {
        if let Some(((bx, by), bz)) = &bounds {
            let limit = if nearest_only { best[0] } else { best[2] };
            // After the 3×3×3 block every cube is two away on some axis: one test for all.
            if i == INNER_CUBES && outer_floor(bx, by, bz) > limit {
                break;
            }
            let floor = bx[(o[0] + 2) as usize] + by[(o[1] + 2) as usize] + bz[(o[2] + 2) as usize];
            if floor > limit {
                continue;
            }
        }
        let (x, y, z) = (
            fx.wrapping_add(o[0]),
            fy.wrapping_add(o[1]),
            fz.wrapping_add(o[2]),
        );
        let q = feature_point_in(h, r, x, y, z);
        let s = metric_sum(q - p, metric);
        if s < best[0] || (s == best[0] && rank < nearest_rank) {
            (nearest, nearest_rank) = (q, rank);
        }
        if s < best[0] {
            best = [s, best[0], best[1]];
        } else if s < best[1] {
            best = [best[0], s, best[1]];
        } else if s < best[2] {
            best[2] = s;
        }
    }
    (best, nearest)
}

/// `crackle`: a Voronoi pattern over the random feature points. The value is
/// `form · (d1, d2, d3)` for the three nearest distances (with `offset` added), or with
/// `solid` the noise at the nearest feature point, clamped to [0, 1].
pub fn crackle(p: Vec3, c: &Crackle, generator: u32) -> f64 {
    let (mut sums, nearest) = nearest_three(p, c.metric, c.solid);
    if c.offset != 0.0 {
        let extra = if c.metric == 2.0 {
            c.offset * c.offset
        } else if c.metric == 1.0 {
            c.offset
        } else {
            c.offset.powf(c.metric)
        };
        sums = sums.map(|s| s + extra);
    }
    let v = if c.solid {
        noise(nearest, generator)
    } else {
        let d = sums.map(|s| metric_root(s, c.metric));
        c.form.x * d[0] + c.form.y * d[1] + c.form.z * d[2]
    };
    v.clamp(0.0, 1.0)
}

/// POV-Ray's `PickInCube`: the feature point of the unit cube holding `v` (cubes offset
/// by −1e-10).
fn pick_in_cube(v: Vec3) -> Vec3 {
    let cube = |c: f64| (c - EPSILON).floor() as i32;
    feature_point(cube(v.x), cube(v.y), cube(v.z))
}

/// `facets` (normal only): the nearest feature point to the normal (or, with `coords`,
/// to the point) scaled by 1/size. Without `coords` POV-Ray takes that point itself as
/// the new normal; with `coords` the normal is tilted by the noise gradient there, less
/// its component along the normal. The unity metric sums signed differences, as
/// POV-Ray does. (POV-Ray's per-thread cache of the last cube, keyed by a hash that
/// different cubes can share, is not reproduced.)
pub fn facets(q: Vec3, n: Vec3, coords: f64, size: f64, metric: f64) -> Vec3 {
    let n = n.normalize();
    let scale = if size < 1e-6 { 1e6 } else { 1.0 / size };
    let tv = if coords != 0.0 { q } else { n } * scale;
    let distance = |d: Vec3| {
        if metric == 2.0 {
            d.dot(d)
        } else if metric == 1.0 {
            d.x + d.y + d.z
        } else {
            metric_sum(d, metric)
        }
    };
    let mut nearest = Vec3::ZERO;
    let mut best = f64::INFINITY;
    for o in neighbours() {
        let add = Vec3::new(o[0] as f64, o[1] as f64, o[2] as f64);
        let c = pick_in_cube(tv + add);
        let s = distance(c - tv);
        if s < best {
            (best, nearest) = (s, c);
        }
    }
    if coords == 0.0 {
        return nearest;
    }
    let pert = lang::noise::dnoise(nearest);
    let along = n * pert.dot(n);
    n + (pert - along) * coords
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mersenne_twister_matches_the_reference_output() {
        // The 10000th output of MT19937 seeded 5489 is 4123659995 (C++ [rand.predef]).
        let mut mt = Mt19937::new(5489);
        let last = (0..10000).map(|_| mt.next()).last();
        assert_eq!(last, Some(4123659995));
    }

    #[test]
    fn crackle_searches_81_cubes() {
        assert_eq!(neighbours().len(), 81);
        assert_eq!(neighbours()[0], [-2, -1, -1]);
    }

    #[test]
    fn nearest_first_starts_with_the_inner_block() {
        let t = neighbours_nearest_first();
        assert!(t[..INNER_CUBES]
            .iter()
            .all(|(o, _)| o.iter().all(|c| c.abs() <= 1)));
        assert!(t[INNER_CUBES..]
            .iter()
            .all(|(o, _)| o.iter().any(|c| c.abs() == 2)));
    }

    /// The search of all 81 cubes in POV-Ray's order that the pruned one must match.
    fn nearest_three_exhaustive(p: Vec3, metric: f64) -> ([f64; 3], Vec3) {
        let cube = |v: f64| (v - EPSILON).floor() as i32;
        let mut best = [f64::INFINITY; 3];
        let mut nearest = Vec3::ZERO;
        for o in neighbours() {
            let q = feature_point(cube(p.x) + o[0], cube(p.y) + o[1], cube(p.z) + o[2]);
            let s = metric_sum(q - p, metric);
            if s < best[0] {
                (best, nearest) = ([s, best[0], best[1]], q);
            } else if s < best[1] {
                best = [best[0], s, best[1]];
            } else if s < best[2] {
                best[2] = s;
            }
        }
        (best, nearest)
    }

    #[test]
    fn pruned_search_matches_the_full_one() {
        let mut mt = Mt19937::new(7);
        let mut coord = || (mt.next() as f64 / 4294967296.0 - 0.5) * 40.0;
        for _ in 0..2000 {
            let p = Vec3::new(coord(), coord(), coord());
            for metric in [1.0, 2.0, 3.0] {
                let full = nearest_three_exhaustive(p, metric);
                assert_eq!(nearest_three(p, metric, false), full, "{p:?} {metric}");
                assert_eq!(nearest_three(p, metric, true).1, full.1, "{p:?} {metric}");
            }
        }
    }

    #[test]
    fn cells_are_constant_inside_a_cube() {
        let a = cells(Vec3::new(0.1, 0.2, 0.3));
        assert_eq!(a, cells(Vec3::new(0.9, 0.8, 0.7)));
        assert!((0.0..1.0).contains(&a));
    }
}
