//! The surfaces of revolution: `lathe { [spline] N, <r, y>… }` and
//! `sor { N, <r, y>… [open] }` (POV-Ray's `Parse_Lathe` and `Parse_Sor`, with their
//! checks and messages), the 2-D point lists they share with `prism`, and the `sturm`
//! flag of the swept shapes.

use super::objects::{new_object, parse_object_mods};
use super::tokens::{comma, parse_int};
use crate::ast::{Lathe, Shape, Sor, SplineKind};
use crate::parser::{PResult, Parser};
use crate::source::Span;

/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1e-10;

/// `lathe { … }` (keyword and `{` consumed), modifiers included.
pub fn parse_lathe(p: &mut Parser, span: Span) -> PResult<crate::ast::Object> {
    let spline = parse_spline_kind(p)?.unwrap_or_default();
    let at = p.peek()?.span;
    let n = parse_int(p)?;
    let (min, message) = match spline {
        SplineKind::Linear => (
            2,
            "Lathe with linear splines must have at least two points.",
        ),
        SplineKind::Quadratic => (
            3,
            "Lathe with quadratic splines must have at least three points.",
        ),
        // POV-Ray's own wording, "Prism" included.
        SplineKind::Cubic => (
            4,
            "Prism with cubic splines must have at least four points.",
        ),
        SplineKind::Bezier => (
            4,
            "Lathe with Bezier splines must have four points per segment.",
        ),
    };
    if n < min || (spline == SplineKind::Bezier && n % 4 != 0) {
        return Err(p.error(message, at));
    }
    let points = parse_uv_points(p, n, |i, pt| {
        let inner = i > 0 && i + 1 < n as usize;
        (inner && pt[0] < 0.0).then_some("Incorrect point in lathe.")
    })?;
    let shape = Shape::Lathe(Lathe {
        spline,
        points,
        sturm: false,
    });
    finish(p, shape, span, "lathe")
}

/// `sor { … }` (keyword and `{` consumed), modifiers included.
pub fn parse_sor(p: &mut Parser, span: Span) -> PResult<crate::ast::Object> {
    let at = p.peek()?.span;
    let n = parse_int(p)?;
    if n < 4 {
        return Err(p.error("Surface of revolution must have at least four points.", at));
    }
    let mut last_height = f64::NEG_INFINITY;
    let points = parse_uv_points(p, n, |i, pt| {
        let rising = i <= 1 || i + 1 >= n as usize || pt[1] > last_height;
        last_height = pt[1];
        (pt[0] < 0.0 || !rising).then_some("Incorrect point in surface of revolution.")
    })?;
    // Each segment inverts a matrix built from the heights around it.
    let flat = |a: &[f64; 2], b: &[f64; 2]| (b[1] - a[1]).abs() < EPSILON;
    if (0..points.len() - 3)
        .any(|i| flat(&points[i], &points[i + 2]) || flat(&points[i + 1], &points[i + 3]))
    {
        return Err(p.error("Incorrect point in surface of revolution.", span));
    }
    let open = p.eat_keyword("open")?;
    let shape = Shape::Sor(Sor {
        points,
        open,
        sturm: false,
    });
    finish(p, shape, span, "sor")
}

fn finish(p: &mut Parser, shape: Shape, span: Span, kw: &str) -> PResult<crate::ast::Object> {
    let mut obj = new_object(shape, span);
    parse_object_mods(p, &mut obj, kw)?;
    Ok(obj)
}

/// One of `linear_spline`, `quadratic_spline`, `cubic_spline`, `bezier_spline`, if next.
pub(super) fn parse_spline_kind(p: &mut Parser) -> PResult<Option<SplineKind>> {
    for (kw, kind) in [
        ("linear_spline", SplineKind::Linear),
        ("quadratic_spline", SplineKind::Quadratic),
        ("cubic_spline", SplineKind::Cubic),
        ("bezier_spline", SplineKind::Bezier),
    ] {
        if p.eat_keyword(kw)? {
            return Ok(Some(kind));
        }
    }
    Ok(None)
}

/// `n` points, each after an optional comma, read as POV-Ray's `Parse_UV_Vect` reads
/// them. `check` sees each point with its index and may name an error, reported there.
pub(super) fn parse_uv_points(
    p: &mut Parser,
    n: i64,
    mut check: impl FnMut(usize, [f64; 2]) -> Option<&'static str>,
) -> PResult<Vec<[f64; 2]>> {
    let n = n.max(0) as usize;
    let mut points = Vec::with_capacity(n.min(1 << 16));
    for i in 0..n {
        comma(p)?;
        let at = p.peek()?.span;
        let pt = parse_uv(p)?;
        if let Some(message) = check(i, pt) {
            let at = Span {
                end: p.last_span().end,
                ..at
            };
            return Err(p.error(message, at));
        }
        points.push(pt);
    }
    Ok(points)
}

/// A 2-D vector: a float fills both components; three or more components are an error.
pub(super) fn parse_uv(p: &mut Parser) -> PResult<[f64; 2]> {
    let at = p.peek()?.span;
    let v = p.parse_numeric()?;
    if v.n > 2 {
        let at = Span {
            end: p.last_span().end,
            ..at
        };
        return Err(p.error(
            "UV_Vector expected but vector or color expression found.",
            at,
        ));
    }
    let v = v.promote(2);
    Ok([v.c[0], v.c[1]])
}

/// The `sturm` modifier on a lathe, sor or prism; other shapes are left alone.
pub fn set_sturm(shape: &mut Shape, on: bool) {
    match shape {
        Shape::Lathe(l) => l.sturm = on,
        Shape::Sor(s) => s.sturm = on,
        Shape::Prism(s) => s.sturm = on,
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use crate::ast::{Shape, SplineKind};
    use crate::scene::{test_error as error, test_shape as shape};

    #[test]
    fn lathe_reads_spline_points_and_sturm() {
        let s = shape("lathe { quadratic_spline 4, <0,0>, <1,1>, 2 <1,3> sturm }");
        let Shape::Lathe(l) = s else { panic!("{s:?}") };
        assert_eq!(l.spline, SplineKind::Quadratic);
        assert_eq!(
            l.points,
            vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0], [1.0, 3.0]]
        );
        assert!(l.sturm);
        let Shape::Lathe(l) = shape("lathe { 2, <1,0>, <1,1> }") else {
            panic!()
        };
        assert_eq!((l.spline, l.sturm), (SplineKind::Linear, false));
    }

    #[test]
    fn lathe_point_counts_follow_pov_ray() {
        assert_eq!(
            error("lathe { 1, <1,0> }"),
            "Lathe with linear splines must have at least two points."
        );
        assert_eq!(
            error("lathe { cubic_spline 3, <1,0>, <1,1>, <1,2> }"),
            "Prism with cubic splines must have at least four points."
        );
        assert_eq!(
            error("lathe { bezier_spline 5, <1,0>, <1,1>, <1,2>, <1,3>, <1,4> }"),
            "Lathe with Bezier splines must have four points per segment."
        );
        assert_eq!(
            error("lathe { 3, <-1,0>, <-1,1>, <-1,2> }"),
            "Incorrect point in lathe."
        );
        assert!(error("lathe { 2, <1,0,0>, <1,1> }").contains("UV_Vector expected"));
    }

    #[test]
    fn sor_checks_heights_and_reads_open() {
        let s = shape("sor { 4, <0,0>, <1,1>, <1,2>, <0,3> open sturm }");
        let Shape::Sor(s) = s else { panic!("{s:?}") };
        assert!(s.open && s.sturm && s.points.len() == 4);
        assert_eq!(
            error("sor { 3, <0,0>, <1,1>, <1,2> }"),
            "Surface of revolution must have at least four points."
        );
        let falling = "sor { 5, <0,0>, <1,1>, <1,2>, <1,1.5>, <0,3> }";
        assert_eq!(error(falling), "Incorrect point in surface of revolution.");
        assert_eq!(
            error("sor { 4, <0,0>, <1,1>, <1,0>, <0,3> }"),
            "Incorrect point in surface of revolution."
        );
    }
}
