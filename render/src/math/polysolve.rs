//! POV-Ray's polynomial dispatch for ray–surface equations (`Solve_Polynomial`): tiny
//! leading coefficients are dropped, a root at the ray origin is divided out, degrees
//! two to four use closed forms (trigonometric cubic, resolvent-cubic quartic) with
//! POV-Ray's acceptance tolerances unless `sturm` is asked for or the quartic's
//! coefficients span too many magnitudes, and higher degrees go to [`sturm`]. Roots are
//! not sorted; the Sturm path only reports roots in `(0, MAX_DISTANCE]` as POV-Ray does.

use super::sturm::{self, MAX_ORDER};

/// Leading coefficients below this magnitude are treated as zero.
const SMALL_ENOUGH: f64 = 1e-10;
/// The far end of the Sturm search (POV-Ray's `MAX_DISTANCE`).
pub const MAX_DISTANCE: f64 = 1e7;
/// A quartic whose largest coefficient exceeds a non-zero one by this factor is solved
/// with Sturm sequences instead (the closed form loses too much precision).
const DIFFICULT_RATIO: f64 = 1e12;

/// Real roots of `c[0] tⁿ + … + c[n]` (n ≤ [`MAX_ORDER`]) written to `out`; returns the
/// count. `epsilon > 0` enables the origin-root elimination: when the constant term is
/// that small relative to the linear one, t = 0 is a root the caller does not want.
pub fn solve(c: &[f64], use_sturm: bool, epsilon: f64, out: &mut [f64; MAX_ORDER]) -> usize {
    let skip = c
        .iter()
        .take(c.len().saturating_sub(1))
        .take_while(|k| k.abs() < SMALL_ENOUGH)
        .count();
    let c = &c[skip..];
    let n = c.len().saturating_sub(1);
    let origin_root =
        epsilon > 0.0 && n >= 3 && c[n - 1] != 0.0 && (c[n] / c[n - 1]).abs() < epsilon;
    match n {
        0 => 0,
        1 => {
            out[0] = -c[1] / c[0];
            1
        }
        2 => quadratic(c, out),
        3 if origin_root => quadratic(&c[..3], out),
        3 if use_sturm => sturm_roots(c, out),
        3 => cubic(c, out),
        4 if origin_root && use_sturm => sturm_roots(&c[..4], out),
        4 if origin_root => cubic(&c[..4], out),
        4 if use_sturm || difficult(c) => sturm_roots(c, out),
        4 => quartic(c, out),
        // POV-Ray computes the eliminated form here too but then overwrites it.
        _ => sturm_roots(c, out),
    }
}

fn sturm_roots(c: &[f64], out: &mut [f64; MAX_ORDER]) -> usize {
    sturm::roots_in(c, 0.0, MAX_DISTANCE, out)
}

/// POV-Ray's test for a badly scaled quartic. It tracks the "biggest" coefficient with
/// its sign (a quirk kept for fidelity), then compares every non-zero one against it.
fn difficult(c: &[f64]) -> bool {
    let mut biggest = 0.0_f64;
    for &k in c {
        if k.abs() > biggest {
            biggest = k;
        }
    }
    biggest != 0.0
        && c.iter()
            .any(|&k| k != 0.0 && (biggest / k).abs() > DIFFICULT_RATIO)
}

/// `c[0] t² + c[1] t + c[2]`; a discriminant within 1e-10 of zero gives one (double) root.
fn quadratic(c: &[f64], out: &mut [f64; MAX_ORDER]) -> usize {
    let (a, b) = (c[0], -c[1]);
    if a == 0.0 {
        if b == 0.0 {
            return 0;
        }
        out[0] = c[2] / b;
        return 1;
    }
    let (b, k) = (b / a, c[2] / a);
    let d = b * b - 4.0 * k;
    if d.abs() < SMALL_ENOUGH {
        out[0] = 0.5 * b;
        return 1;
    }
    if d < 0.0 {
        return 0;
    }
    let s = d.sqrt();
    out[0] = 0.5 * (b + s);
    out[1] = 0.5 * (b - s);
    2
}

/// The cubic by Viète's trigonometric form (three real roots) or Cardano's (one);
/// the first root written is the one the quartic solver builds on.
fn cubic(c: &[f64], out: &mut [f64; MAX_ORDER]) -> usize {
    if c[0] == 0.0 {
        return quadratic(&c[1..], out);
    }
    let (a1, a2, a3) = (c[1] / c[0], c[2] / c[0], c[3] / c[0]);
    let q = (a1 * a1 - 3.0 * a2) / 9.0;
    let r = (2.0 * a1 * a1 * a1 - 9.0 * a1 * a2 + 27.0 * a3) / 54.0;
    let q3 = q * q * q;
    let shift = a1 / 3.0;
    if q3 - r * r >= 0.0 {
        let theta = (r / q3.sqrt()).clamp(-1.0, 1.0).acos() / 3.0;
        let m = -2.0 * q.sqrt();
        let third = 2.0 * std::f64::consts::PI / 3.0;
        for (i, slot) in out.iter_mut().take(3).enumerate() {
            *slot = m * (theta + third * i as f64).cos() - shift;
        }
        return 3;
    }
    let s = ((r * r - q3).sqrt() + r.abs()).cbrt();
    let magnitude = s + q / s;
    out[0] = if r < 0.0 { magnitude } else { -magnitude } - shift;
    1
}

/// The quartic by splitting it into two quadratics through one root z of its resolvent
/// cubic, with POV-Ray's tolerances for the square-root arguments.
fn quartic(c: &[f64], out: &mut [f64; MAX_ORDER]) -> usize {
    let (c1, c2, c3, c4) = (c[1] / c[0], c[2] / c[0], c[3] / c[0], c[4] / c[0]);
    let c12 = c1 * c1;
    // Depressed quartic y⁴ + p y² + q y + r with t = y − c1/4.
    let p = c2 - 0.375 * c12;
    let q = 0.125 * c12 * c1 - 0.5 * c1 * c2 + c3;
    let r = -0.01171875 * c12 * c12 + 0.0625 * c12 * c2 - 0.25 * c1 * c3 + c4;
    let mut res = [0.0; MAX_ORDER];
    let resolvent = [1.0, -0.5 * p, -r, 0.5 * r * p - 0.125 * q * q];
    if cubic(&resolvent, &mut res) == 0 {
        return 0;
    }
    let z = res[0];
    let mut d1 = 2.0 * z - p;
    if d1 < 0.0 {
        if d1 <= -SMALL_ENOUGH {
            return 0;
        }
        d1 = 0.0;
    }
    let d2 = if d1 < SMALL_ENOUGH {
        let e = z * z - r;
        if e < 0.0 {
            return 0;
        }
        e.sqrt()
    } else {
        d1 = d1.sqrt();
        0.5 * q / d1
    };
    let shift = -0.25 * c1;
    let mut n = 0;
    for (sign, disc) in [
        (-1.0, d1 * d1 - 4.0 * (z - d2)),
        (1.0, d1 * d1 - 4.0 * (z + d2)),
    ] {
        if disc == 0.0 {
            out[n] = 0.5 * sign * d1 + shift;
            n += 1;
        } else if disc > 0.0 {
            let s = disc.sqrt();
            out[n] = 0.5 * (sign * d1 + s) + shift;
            out[n + 1] = 0.5 * (sign * d1 - s) + shift;
            n += 2;
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(c: &[f64], sturm: bool, eps: f64) -> Vec<f64> {
        let mut out = [0.0; MAX_ORDER];
        let n = solve(c, sturm, eps, &mut out);
        let mut v = out[..n].to_vec();
        v.sort_by(f64::total_cmp);
        v
    }

    fn close(got: &[f64], want: &[f64], tol: f64) {
        assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < tol, "{got:?} vs {want:?}");
        }
    }

    #[test]
    fn closed_forms_match_known_roots() {
        close(&sorted(&[2.0, -6.0, 4.0], false, 0.0), &[1.0, 2.0], 1e-12);
        // (t-1)(t-2)(t-3)
        close(
            &sorted(&[1.0, -6.0, 11.0, -6.0], false, 0.0),
            &[1.0, 2.0, 3.0],
            1e-9,
        );
        // t³ + t + 10 = (t + 2)(t² - 2t + 5)
        close(&sorted(&[1.0, 0.0, 1.0, 10.0], false, 0.0), &[-2.0], 1e-9);
        let q = [1.0, -10.0, 35.0, -50.0, 24.0];
        close(&sorted(&q, false, 0.0), &[1.0, 2.0, 3.0, 4.0], 1e-7);
        close(&sorted(&q, true, 0.0), &[1.0, 2.0, 3.0, 4.0], 1e-9);
        assert!(sorted(&[1.0, 0.0, 2.0, 0.0, 5.0], false, 0.0).is_empty());
    }

    #[test]
    fn leading_zeros_and_origin_roots_are_dropped() {
        close(
            &sorted(&[1e-12, 1.0, -3.0, 2.0], false, 0.0),
            &[1.0, 2.0],
            1e-12,
        );
        // t (t-1)(t-2): the root at the origin is divided out.
        close(
            &sorted(&[1.0, -3.0, 2.0, 1e-9], false, 1e-4),
            &[1.0, 2.0],
            1e-6,
        );
    }

    #[test]
    fn badly_scaled_quartics_use_sturm() {
        assert!(difficult(&[1.0, 0.0, 0.0, 0.0, 1e-13]));
        assert!(!difficult(&[1.0, -10.0, 35.0, -50.0, 24.0]));
    }
}
