//! POV-Ray 3.7's fractal patterns (pattern.cpp): `mandel` and `julia` with exponents
//! 2 to 33, and the four `magnet` formulas. Each iterates a complex map on the point's
//! x and y until it escapes or the iteration count runs out, then turns where it stopped
//! into a value through the exterior or interior colouring type. The iteration count is
//! capped at [`MAX_ITERATIONS`] so a render always finishes.

use crate::math::Vec3;
use lang::ast::{Fractal, FractalKind};

/// More iterations than this are not computed (POV-Ray has no cap).
pub const MAX_ITERATIONS: u32 = 10_000;

/// Where an iteration ended.
enum Outcome {
    /// Escaped after `iters` steps at (a, b).
    Escaped { iters: u32, a: f64, b: f64 },
    /// Still bounded: last (a, b) and the smallest squared distance seen.
    Bounded { a: f64, b: f64, min_dist2: f64 },
}

/// The fractal's value at pattern-space point `q`.
pub fn value(f: &Fractal, q: Vec3) -> f64 {
    let n = f.iterations.min(MAX_ITERATIONS);
    // Interior type 0 is a constant, so a point known never to escape needs no orbit.
    if f.interior.0 == 0
        && f.kind == FractalKind::Mandel
        && f.exponent == 2
        && in_main_components(q.x, q.y)
    {
        return f.interior.1;
    }
    // Only interior type 1 reads the smallest |z|²; not tracking it saves a compare and
    // branch per iteration.
    let outcome = if f.interior.0 == 1 {
        iterate::<true>(f, q, n)
    } else {
        iterate::<false>(f, q, n)
    };
    match outcome {
        Outcome::Escaped { iters, a, b } => exterior(f, iters, a, b),
        Outcome::Bounded { a, b, min_dist2 } => interior(f, a, b, min_dist2),
    }
}

fn iterate<const MIN: bool>(f: &Fractal, q: Vec3, n: u32) -> Outcome {
    match f.kind {
        FractalKind::Mandel => power::<MIN>(q.x, q.y, (q.x, q.y), f.exponent, n),
        FractalKind::Julia { c } => power::<MIN>(q.x, q.y, (c[0], c[1]), f.exponent, n),
        FractalKind::Magnet { formula, julia } => magnet(q.x, q.y, formula, julia, n),
    }
}

/// How far inside a component's boundary (in its cycle's multiplier, 1 on the boundary)
/// a point must be for [`in_main_components`] to vouch for it. Rounding moves a
/// floating-point orbit by about 1e-16 a step; with the multiplier at most 1 − 1e-9 the
/// attraction keeps it within ~1e-7 of the exact one, far inside the basin.
const COMPONENT_MARGIN: f64 = 1e-9;

/// Whether c = (x, y) lies well inside the Mandelbrot set's main cardioid or its period-2
/// disc, where z ← z² + c is attracted to a fixed point or a 2-cycle and never escapes,
/// whatever the iteration count. Most interior points of a typical view are there, and
/// each would otherwise cost the full iteration count.
fn in_main_components(x: f64, y: f64) -> bool {
    let limit = (1.0 - COMPONENT_MARGIN) * (1.0 - COMPONENT_MARGIN);
    // The 2-cycle's multiplier is 4(c + 1).
    if 16.0 * ((x + 1.0) * (x + 1.0) + y * y) < limit {
        return true;
    }
    // The fixed point's multiplier is 1 − √(1 − 4c) (principal root).
    let (wr, wi) = (1.0 - 4.0 * x, -4.0 * y);
    let r = wr.hypot(wi);
    let sr = ((r + wr) * 0.5).sqrt();
    let si = ((r - wr) * 0.5).sqrt().copysign(wi);
    let (lr, li) = (1.0 - sr, -si);
    lr * lr + li * li < limit
}

/// `z ← z^e + c`, escaping beyond |z|² = 4. Exponents 2, 3 and 4 use POV-Ray's expanded
/// forms (their rounding differs from the general binomial sum).
fn power<const MIN: bool>(a0: f64, b0: f64, c: (f64, f64), exponent: u32, n: u32) -> Outcome {
    // One loop per exponent: choosing the step inside the loop cost a third of the time
    // of `mandel 10000` (animations/fractalzoom).
    match exponent {
        2 => orbit::<MIN>(a0, b0, n, |a, b, a2, b2| (a2 - b2 + c.0, 2.0 * a * b + c.1)),
        3 => orbit::<MIN>(a0, b0, n, |a, b, a2, b2| {
            (a2 * a - 3.0 * a * b2 + c.0, 3.0 * a2 * b - b2 * b + c.1)
        }),
        4 => orbit::<MIN>(a0, b0, n, |a, b, a2, b2| {
            (
                a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + c.0,
                4.0 * (a2 * a * b - a * b2 * b) + c.1,
            )
        }),
        e => orbit::<MIN>(a0, b0, n, |a, b, _, _| {
            let (na, nb) = binomial_power(a, b, e as i32);
            (na + c.0, nb + c.1)
        }),
    }
}

/// Iterates `step(a, b, a², b²)` from (a0, b0) up to `n` times, escaping beyond
/// |z|² = 4; with `MIN` it keeps the smallest |z|² seen (for interior type 1).
#[inline(always)]
fn orbit<const MIN: bool>(
    a0: f64,
    b0: f64,
    n: u32,
    step: impl Fn(f64, f64, f64, f64) -> (f64, f64),
) -> Outcome {
    let (mut a, mut b) = (a0, b0);
    let (mut a2, mut b2) = (a * a, b * b);
    let mut min_dist2 = a2 + b2;
    for iters in 0..n {
        (a, b) = step(a, b, a2, b2);
        a2 = a * a;
        b2 = b * b;
        let dist2 = a2 + b2;
        if MIN && dist2 < min_dist2 {
            min_dist2 = dist2;
        }
        if dist2 > 4.0 {
            return Outcome::Escaped { iters, a, b };
        }
    }
    Outcome::Bounded { a, b, min_dist2 }
}

/// (a + bi)^e by the binomial theorem, term by term as POV-Ray sums it.
fn binomial_power(a: f64, b: f64, e: i32) -> (f64, f64) {
    let coeff = |k: i32| -> f64 {
        // C(e, k) with alternating signs folded in: i^k contributes (-1)^(k/2).
        let mut c = 1.0;
        for j in 0..k {
            c = c * (e - j) as f64 / (j + 1) as f64;
        }
        if (k / 2) % 2 == 1 {
            -c.round()
        } else {
            c.round()
        }
    };
    let pow = |v: f64, k: i32| v.powf(k as f64);
    let mut re = pow(a, e);
    for k in (2..=e).step_by(2) {
        re += coeff(k) * pow(a, e - k) * pow(b, k);
    }
    let mut im = 0.0;
    for k in (1..=e).step_by(2) {
        im += coeff(k) * pow(a, e - k) * pow(b, k);
    }
    (re, im)
}

/// The magnet formulas: Mandelbrot form (`julia: None`, z starts at 0, c is the point)
/// or Julia form (z starts at the point). Escape when |z|² > 10000 or z comes within
/// 0.01 of 1.
fn magnet(x: f64, y: f64, formula: u8, julia: Option<[f64; 2]>, n: u32) -> Outcome {
    let ((mut a, mut b), (cr, ci), mut min_dist2) = match julia {
        None => ((0.0, 0.0), (x, y), 10000.0),
        Some([cr, ci]) => ((x, y), (cr, ci), x * x + y * y),
    };
    let (c1r, c2r) = (cr - 1.0, cr - 2.0);
    let c1c2r = c1r * c2r - ci * ci;
    let c1c2i = (c1r + c2r) * ci;
    let (mut a2, mut b2) = (a * a, b * b);
    for iters in 0..n {
        let (t1r, t1i, t2r, t2i) = if formula == 1 {
            (
                a2 - b2 + cr - 1.0,
                2.0 * a * b + ci,
                2.0 * a + cr - 2.0,
                2.0 * b + ci,
            )
        } else {
            (
                a2 * a - 3.0 * a * b2 + 3.0 * (a * c1r - b * ci) + c1c2r,
                3.0 * a2 * b - b2 * b + 3.0 * (a * ci + b * c1r) + c1c2i,
                3.0 * (a2 - b2) + 3.0 * (a * c2r - b * ci) + c1c2r + 1.0,
                6.0 * a * b + 3.0 * (a * ci + b * c2r) + c1c2i,
            )
        };
        let t = t2r * t2r + t2i * t2i;
        a = (t1r * t2r + t1i * t2i) / t;
        b = (t1i * t2r - t1r * t2i) / t;
        // Square the quotient.
        b2 = b * b;
        b *= 2.0 * a;
        a = a * a - b2;
        a2 = a * a;
        b2 = b * b;
        let dist2 = a2 + b2;
        min_dist2 = min_dist2.min(dist2);
        let d1 = a - 1.0;
        if dist2 > 10000.0 || d1 * d1 + b2 < 1.0 / 10000.0 {
            return Outcome::Escaped { iters, a, b };
        }
    }
    Outcome::Bounded { a, b, min_dist2 }
}

/// The exterior colouring types 0–8.
fn exterior(f: &Fractal, iters: u32, a: f64, b: f64) -> f64 {
    let (kind, factor) = f.exterior;
    let modulo = |m: u32, divisor: f64| {
        if m == 0 || divisor == 0.0 {
            0.0
        } else {
            (iters % m) as f64 / divisor
        }
    };
    match kind {
        0 => factor,
        1 => iters as f64 / f.iterations.max(1) as f64,
        2 => a * factor,
        3 => b * factor,
        4 => a * a * factor,
        5 => b * b * factor,
        6 => (a * a + b * b).sqrt() * factor,
        7 => modulo(factor as u32, factor),
        8 => modulo((1.0 + factor) as u32, factor),
        _ => 0.0,
    }
}

/// The interior colouring types 0–6.
fn interior(f: &Fractal, a: f64, b: f64, min_dist2: f64) -> f64 {
    let (kind, factor) = f.interior;
    match kind {
        0 => factor,
        1 => min_dist2.sqrt() * factor,
        2 => a * factor,
        3 => b * factor,
        4 => a * a * factor,
        5 => b * b * factor,
        // POV-Ray scales only b² here.
        6 => a * a + b * b * factor,
        _ => 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fractal(kind: FractalKind, exponent: u32) -> Fractal {
        Fractal {
            kind,
            iterations: 30,
            exponent,
            exterior: (1, 1.0),
            interior: (0, 1.0),
        }
    }

    #[test]
    fn mandel_inside_and_outside() {
        let m = fractal(FractalKind::Mandel, 2);
        assert_eq!(value(&m, Vec3::ZERO), 1.0);
        // (2, 2) escapes on the first step: exterior type 1 gives 0/30.
        assert_eq!(value(&m, Vec3::new(2.0, 2.0, 0.0)), 0.0);
    }

    #[test]
    fn main_components_never_escape() {
        // A grid over the cardioid and the period-2 disc, finest near the neck at −0.75
        // where points converge slowest: every point vouched for stays bounded.
        let mut vouched = 0;
        for (x0, x1, y1) in [(-1.3, 0.3, 0.7), (-0.7503, -0.7496, 0.0003)] {
            for i in 0..=60 {
                for j in 0..=30 {
                    let x = x0 + (x1 - x0) * i as f64 / 60.0;
                    let y = y1 * j as f64 / 30.0;
                    if in_main_components(x, y) {
                        vouched += 1;
                        let orbit = power::<false>(x, y, (x, y), 2, MAX_ITERATIONS);
                        assert!(matches!(orbit, Outcome::Bounded { .. }), "({x}, {y})");
                    }
                }
            }
        }
        assert!(vouched > 1000, "{vouched}");
        // Just outside the cusp, the neck and the disc.
        for (x, y) in [(0.2501, 0.0), (-0.75, 0.001), (-1.2501, 0.0), (0.0, 0.6501)] {
            assert!(!in_main_components(x, y), "({x}, {y})");
        }
    }

    #[test]
    fn shortcut_agrees_with_the_orbit() {
        let mut m = fractal(FractalKind::Mandel, 2);
        m.interior = (0, 0.25);
        // Inside the cardioid the value is the interior factor, as the full orbit gives.
        assert_eq!(value(&m, Vec3::new(-0.1, 0.2, 0.0)), 0.25);
        m.interior = (1, 1.0);
        let min = value(&m, Vec3::new(-0.1, 0.2, 0.0));
        assert!(min > 0.0 && min < (0.01f64 + 0.04).sqrt());
    }

    #[test]
    fn binomial_power_matches_expanded_forms() {
        let (a, b) = (0.3, -0.7);
        let (re, im) = binomial_power(a, b, 3);
        assert!((re - (a * a * a - 3.0 * a * b * b)).abs() < 1e-12);
        assert!((im - (3.0 * a * a * b - b * b * b)).abs() < 1e-12);
        let (re5, im5) = binomial_power(a, b, 5);
        let z = (a * a + b * b).sqrt().powi(5);
        let phi = 5.0 * b.atan2(a);
        assert!((re5 - z * phi.cos()).abs() < 1e-12 && (im5 - z * phi.sin()).abs() < 1e-12);
    }

    #[test]
    fn iterations_are_capped() {
        let mut m = fractal(FractalKind::Julia { c: [0.0, 0.0] }, 2);
        m.iterations = u32::MAX;
        m.interior = (1, 1.0);
        // The origin never escapes; with the cap this returns instead of hanging.
        assert_eq!(value(&m, Vec3::ZERO), 0.0);
    }

    #[test]
    fn magnet_escapes_near_one() {
        let m = fractal(
            FractalKind::Magnet {
                formula: 1,
                julia: None,
            },
            2,
        );
        let v = value(&m, Vec3::new(3.0, 0.0, 0.0));
        assert!((0.0..=1.0).contains(&v));
    }
}
