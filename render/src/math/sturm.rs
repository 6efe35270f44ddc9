//! Real roots of polynomials of any supported order by Sturm sequences: the sequence
//! counts the distinct real roots in an interval, bisection isolates each one, and a
//! safeguarded Newton step refines it. This is the solver behind `sturm` and every
//! polynomial above degree four. Everything lives in fixed-size arrays (no allocation).

use super::roots;

/// Highest polynomial order POV-Ray accepts (`poly { 35, … }`).
pub const MAX_ORDER: usize = 35;

/// Coefficients below this (after normalising) count as zero, as in POV-Ray's solver.
const SMALL_ENOUGH: f64 = 1e-10;
/// Relative interval width at which bisection stops.
const REL_ERROR: f64 = 1e-12;
/// Bisection depth limit; from 1e7 down to 1e-12 relative takes about 65 halvings.
const MAX_DEPTH: u32 = 100;

/// A polynomial with ascending coefficients (`c[k]` multiplies tᵏ).
#[derive(Clone, Copy)]
struct Poly {
    c: [f64; MAX_ORDER + 1],
    deg: usize,
}

impl Poly {
    const ZERO: Poly = Poly {
        c: [0.0; MAX_ORDER + 1],
        deg: 0,
    };

    fn eval(&self, t: f64) -> f64 {
        self.c[..=self.deg]
            .iter()
            .rev()
            .fold(0.0, |acc, &k| acc * t + k)
    }

    fn scale(&mut self, f: f64) {
        for k in &mut self.c[..=self.deg] {
            *k *= f;
        }
    }
}

/// The Sturm sequence p₀ = p, p₁ = p′, pᵢ₊₁ = −(pᵢ₋₁ mod pᵢ), each scaled to a unit
/// leading coefficient magnitude (scaling by a positive factor keeps the sign counts).
struct Sequence {
    polys: [Poly; MAX_ORDER + 1],
    len: usize,
}

impl Sequence {
    fn new(desc: &[f64]) -> Sequence {
        let n = desc.len() - 1;
        let mut polys = [Poly::ZERO; MAX_ORDER + 1];
        polys[0].deg = n;
        for (k, &c) in desc.iter().rev().enumerate() {
            polys[0].c[k] = c;
        }
        polys[0].scale(1.0 / desc[0].abs());
        polys[1].deg = n - 1;
        for k in 1..=n {
            polys[1].c[k - 1] = polys[0].c[k] * k as f64;
        }
        polys[1].scale(1.0 / (n as f64 * polys[0].c[n]).abs());
        let mut len = 2;
        while len <= n && polys[len - 1].deg > 0 {
            let Some(r) = neg_remainder(&polys[len - 2], &polys[len - 1]) else {
                break;
            };
            polys[len] = r;
            len += 1;
        }
        Sequence { polys, len }
    }

    /// Sign changes along the sequence at `t`, zeros skipped.
    fn changes(&self, t: f64) -> u32 {
        let mut count = 0;
        let mut last = 0.0;
        for p in &self.polys[..self.len] {
            let v = p.eval(t);
            if v != 0.0 {
                if last != 0.0 && (v < 0.0) != (last < 0.0) {
                    count += 1;
                }
                last = v;
            }
        }
        count
    }
}

/// −(u mod v), scaled to a unit leading magnitude; `None` when the remainder vanishes
/// (then v is the greatest common divisor and the sequence ends).
fn neg_remainder(u: &Poly, v: &Poly) -> Option<Poly> {
    let mut r = *u;
    let lead = v.c[v.deg];
    let mut k = u.deg;
    while k >= v.deg {
        let q = r.c[k] / lead;
        for j in 0..=v.deg {
            r.c[k - v.deg + j] -= q * v.c[j];
        }
        r.c[k] = 0.0;
        if k == 0 {
            break;
        }
        k -= 1;
    }
    let mut deg = v.deg.checked_sub(1)?;
    while deg > 0 && r.c[deg].abs() < SMALL_ENOUGH {
        r.c[deg] = 0.0;
        deg -= 1;
    }
    if r.c[deg].abs() < SMALL_ENOUGH {
        return None;
    }
    r.deg = deg;
    let f = -1.0 / r.c[deg].abs();
    r.scale(f);
    for k in &mut r.c[deg + 1..] {
        *k = 0.0;
    }
    Some(r)
}

/// Distinct real roots in `(lo, hi]` of the polynomial with coefficients `desc` (highest
/// degree first, leading coefficient non-zero, order ≤ [`MAX_ORDER`]), ascending; returns
/// how many of `out` were written.
pub fn roots_in(desc: &[f64], lo: f64, hi: f64, out: &mut [f64; MAX_ORDER]) -> usize {
    let n = desc.len().saturating_sub(1);
    if n == 0 || n > MAX_ORDER || desc[0] == 0.0 || desc.iter().any(|c| !c.is_finite()) {
        return 0;
    }
    let seq = Sequence::new(desc);
    let mut found = Found { out, len: 0 };
    let (at_lo, at_hi) = (seq.changes(lo), seq.changes(hi));
    isolate(&seq, desc, (lo, at_lo), (hi, at_hi), 0, &mut found);
    found.len
}

struct Found<'a> {
    out: &'a mut [f64; MAX_ORDER],
    len: usize,
}

impl Found<'_> {
    fn push(&mut self, t: f64) {
        if self.len < MAX_ORDER {
            self.out[self.len] = t;
            self.len += 1;
        }
    }
}

/// Splits `(a, b]` until each part holds one distinct root, then refines it.
fn isolate(
    seq: &Sequence,
    desc: &[f64],
    (a, at_a): (f64, u32),
    (b, at_b): (f64, u32),
    depth: u32,
    found: &mut Found,
) {
    let count = at_a.saturating_sub(at_b);
    if count == 0 {
        return;
    }
    let mid = 0.5 * (a + b);
    if count == 1 || depth >= MAX_DEPTH || narrow(a, b) {
        found.push(refine(seq, desc, (a, at_a), (b, at_b)));
        return;
    }
    let at_mid = seq.changes(mid);
    isolate(seq, desc, (a, at_a), (mid, at_mid), depth + 1, found);
    isolate(seq, desc, (mid, at_mid), (b, at_b), depth + 1, found);
}

fn narrow(a: f64, b: f64) -> bool {
    let m = 0.5 * (a + b);
    (b - a) <= REL_ERROR * m.abs().max(1.0)
}

/// The single root in `(a, b]`: Newton-safeguarded bisection when the polynomial changes
/// sign there, otherwise (a root of even multiplicity) bisection on the Sturm counts.
fn refine(seq: &Sequence, desc: &[f64], (mut a, at_a): (f64, u32), (mut b, _): (f64, u32)) -> f64 {
    let p = &seq.polys[0];
    if (p.eval(a) < 0.0) != (p.eval(b) < 0.0) {
        if let Some(r) = roots::bracketed_root(desc, a, b) {
            return r;
        }
    }
    for _ in 0..MAX_DEPTH {
        if narrow(a, b) {
            break;
        }
        let mid = 0.5 * (a + b);
        if seq.changes(mid) == at_a {
            a = mid;
        } else {
            b = mid;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve(desc: &[f64], lo: f64, hi: f64) -> Vec<f64> {
        let mut out = [0.0; MAX_ORDER];
        let n = roots_in(desc, lo, hi, &mut out);
        out[..n].to_vec()
    }

    #[test]
    fn quartic_with_four_roots() {
        let r = solve(&[1.0, -10.0, 35.0, -50.0, 24.0], 0.0, 1e7);
        assert_eq!(r.len(), 4);
        for (i, x) in r.iter().enumerate() {
            assert!((x - (i + 1) as f64).abs() < 1e-9, "{x}");
        }
    }

    #[test]
    fn double_root_is_found_once() {
        // (t - 2)² (t - 5) = t³ - 9t² + 24t - 20
        let r = solve(&[1.0, -9.0, 24.0, -20.0], 0.0, 100.0);
        assert_eq!(r.len(), 2, "{r:?}");
        assert!(
            (r[0] - 2.0).abs() < 1e-6 && (r[1] - 5.0).abs() < 1e-9,
            "{r:?}"
        );
    }

    #[test]
    fn sixth_degree_and_interval_limits() {
        // (t² - 1)(t² - 4)(t² - 9): roots ±1, ±2, ±3.
        let c = [1.0, 0.0, -14.0, 0.0, 49.0, 0.0, -36.0];
        let r = solve(&c, 0.0, 1e7);
        assert_eq!(r.len(), 3, "{r:?}");
        for (i, x) in r.iter().enumerate() {
            assert!((x - (i + 1) as f64).abs() < 1e-9, "{x}");
        }
        assert_eq!(solve(&c, -10.0, 10.0).len(), 6);
        assert!(solve(&[1.0, 0.0, 1.0], -10.0, 10.0).is_empty());
        assert!(solve(&[0.0, 1.0, 1.0], -10.0, 10.0).is_empty());
        assert!(solve(&[1.0, f64::NAN], -10.0, 10.0).is_empty());
    }
}
