//! Algebraic surfaces: `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }` and the polynomial
//! shapes `cubic { <20 coefficients> }`, `quartic { <35 coefficients> }` and
//! `poly { N, <(N+1)(N+2)(N+3)/6 coefficients> }` (POV-Ray's `Parse_Quadric`,
//! `Parse_Poly` and `Parse_Coeffs`), and 3.7's `polynomial { N, xyz(i,j,k):c, … }`
//! (`Parse_Polynom`), which is a `poly` given term by term. `sturm` is an object modifier,
//! read with the others.

use super::tokens::{comma, peek_keyword};
use crate::ast::Shape;
use crate::parser::{PResult, Parser};

/// The highest order POV-Ray accepts.
const MAX_ORDER: f64 = 35.0;

/// The parameters of `quadric` (keyword and `{` consumed).
pub fn parse_quadric(p: &mut Parser) -> PResult<Shape> {
    let a = p.parse_vector()?;
    comma(p)?;
    let b = p.parse_vector()?;
    comma(p)?;
    let c = p.parse_vector()?;
    comma(p)?;
    let d = p.parse_float()?;
    Ok(Shape::Quadric { a, b, c, d })
}

/// The parameters of `cubic`, `quartic` or `poly` (keyword and `{` consumed).
pub fn parse_poly(p: &mut Parser, kw: &str) -> PResult<Shape> {
    let order = match kw {
        "cubic" => 3,
        "quartic" => 4,
        _ => {
            let at = p.peek()?.span;
            let v = p.parse_float()?.trunc();
            comma(p)?;
            if !(2.0..=MAX_ORDER).contains(&v) {
                return Err(p.error("Order of poly is out of range.", at));
            }
            v as u32
        }
    };
    Ok(Shape::Poly {
        order,
        coefficients: parse_coeffs(p, order)?,
        sturm: false,
    })
}

/// `Parse_Coeffs`: exactly as many floats as the order has terms, in angle brackets, so a
/// short list fails at `>` (a float was expected) and a long one at the extra comma.
fn parse_coeffs(p: &mut Parser, order: u32) -> PResult<Vec<f64>> {
    let n = order as usize;
    let count = (n + 1) * (n + 2) * (n + 3) / 6;
    p.expect_punct("<")?;
    let mut coeffs = Vec::with_capacity(count);
    coeffs.push(p.parse_float()?);
    while coeffs.len() < count {
        comma(p)?;
        coeffs.push(p.parse_float()?);
    }
    p.expect_punct(">")?;
    Ok(coeffs)
}

/// The parameters of `polynomial` (keyword and `{` consumed): the order, then any number
/// of `xyz(i, j, k): c` terms; terms not given are zero.
pub fn parse_polynomial(p: &mut Parser) -> PResult<Shape> {
    let at = p.peek()?.span;
    let v = p.parse_float()?.trunc();
    comma(p)?;
    if !(2.0..=MAX_ORDER).contains(&v) {
        return Err(p.error("Order of polynom is out of range.", at));
    }
    let order = v as u32;
    let n = order as usize;
    let mut coefficients = vec![0.0; (n + 1) * (n + 2) * (n + 3) / 6];
    while peek_keyword(p)? == Some("xyz") {
        let at = p.next()?.span;
        p.expect_punct("(")?;
        let mut exps = [0.0; 3];
        for (i, e) in exps.iter_mut().enumerate() {
            if i > 0 {
                comma(p)?;
            }
            *e = p.parse_float()?.trunc();
        }
        p.expect_punct(")")?;
        p.expect_punct(":")?;
        let value = p.parse_float()?;
        match term_index(order, exps) {
            Some(i) => coefficients[i] = value,
            None => return Err(p.error("Coefficient of polynom is out of range.", at)),
        }
        comma(p)?;
    }
    Ok(Shape::Poly {
        order,
        coefficients,
        sturm: false,
    })
}

/// Where the term xⁱ yʲ zᵏ sits in `Shape::Poly`'s coefficient order, if it has a place:
/// the terms with a higher power of x come first, then those with a higher power of y,
/// then those with a higher power of z.
fn term_index(order: u32, exps: [f64; 3]) -> Option<usize> {
    if exps.iter().any(|e| *e < 0.0) || exps.iter().sum::<f64>() > order as f64 {
        return None;
    }
    let [x, y, z] = exps.map(|e| e as usize);
    let n = order as usize;
    let (a, b, c) = (n - x, n - x - y, n - x - y - z);
    Some(a * (a + 1) * (a + 2) / 6 + b * (b + 1) / 2 + c)
}

#[cfg(test)]
mod tests {
    use crate::ast::Shape;
    use crate::math::Vec3;
    use crate::scene::{test_error as error, test_shape as shape};

    #[test]
    fn quadric_keeps_its_four_groups() {
        let s = shape("quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, -10 scale 2 }");
        let Shape::Quadric { a, b, c, d } = s else {
            panic!("{s:?}")
        };
        assert_eq!(
            (a, b, c, d),
            (
                Vec3::new(1.0, 2.0, 3.0),
                Vec3::new(4.0, 5.0, 6.0),
                Vec3::new(7.0, 8.0, 9.0),
                -10.0
            )
        );
    }

    #[test]
    fn polys_read_their_coefficients_and_sturm() {
        let cubic: Vec<String> = (1..=20).map(|i| i.to_string()).collect();
        let s = shape(&format!("cubic {{ <{}> sturm }}", cubic.join(", ")));
        let Shape::Poly {
            order: 3,
            coefficients,
            sturm: true,
        } = s
        else {
            panic!("{s:?}")
        };
        assert_eq!(coefficients.len(), 20);
        assert_eq!(coefficients[19], 20.0);
        let s = shape("poly { 2, <1,0,0,0,1,0,0,1,0,-1> }");
        assert!(matches!(
            s,
            Shape::Poly {
                order: 2,
                sturm: false,
                ..
            }
        ));
        let zeros = vec!["0"; 35].join(",");
        let s = shape(&format!("quartic {{ <{zeros}> sturm off }}"));
        assert!(matches!(
            s,
            Shape::Poly {
                order: 4,
                sturm: false,
                ..
            }
        ));
    }

    #[test]
    fn wrong_orders_and_counts_are_pov_ray_errors() {
        assert_eq!(
            error("poly { 1, <1,2,3,4> }"),
            "Order of poly is out of range."
        );
        assert_eq!(error("poly { 36, <1> }"), "Order of poly is out of range.");
        assert!(error("poly { 5, <1,2> }").contains("Expected 'numeric expression', > found"));
        let long: Vec<String> = (1..=21).map(|i| i.to_string()).collect();
        let msg = error(&format!("cubic {{ <{}> }}", long.join(",")));
        assert!(msg.contains("Expected '>'"), "{msg}");
    }

    #[test]
    fn polynomial_places_each_term_as_poly_orders_them() {
        let s = shape("polynomial { 2, xyz(2,0,0):1, xyz(0,1,1):2 xyz(0,0,0):-1 }");
        let Shape::Poly {
            order: 2,
            coefficients,
            ..
        } = s
        else {
            panic!("{s:?}")
        };
        // x², xy, xz, x, y², yz, y, z², z, 1
        assert_eq!(
            coefficients,
            vec![1.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, -1.0]
        );
        assert_eq!(
            error("polynomial { 2, xyz(2,1,0):1 }"),
            "Coefficient of polynom is out of range."
        );
        assert_eq!(
            error("polynomial { 1, xyz(0,0,0):1 }"),
            "Order of polynom is out of range."
        );
    }
}
