//! Colour syntax (brief §2.1): the optional `color`/`colour` keyword, `rgb rgbf rgbt rgbft`
//! and their `srgb` forms, colour expressions, and `red green blue filter transmit`
//! overrides after any of them.

use super::expr::Num;
use super::{PResult, Parser};
use crate::ast::Colour;
use crate::lexer::TokenKind;

/// The keywords that start a colour (used by `#declare` to recognise colour values).
pub(crate) const COLOUR_STARTS: [&str; 15] = [
    "color", "colour", "rgb", "rgbf", "rgbt", "rgbft", "srgb", "srgbf", "srgbt", "srgbft", "red",
    "green", "blue", "filter", "transmit",
];

/// sRGB transfer function, decoded to linear.
fn srgb_to_linear(v: f64) -> f64 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

pub(super) fn parse_colour(p: &mut Parser) -> PResult<Colour> {
    let _ = p.eat_keyword("color")? || p.eat_keyword("colour")?;
    let mut c = match p.peek()?.kind {
        TokenKind::Keyword(k) if k.starts_with("rgb") || k.starts_with("srgb") => rgb_form(p, k)?,
        TokenKind::Keyword("red" | "green" | "blue" | "filter" | "transmit") => [0.0; 5],
        _ => p.parse_numeric()?.promote(5).c,
    };
    while let TokenKind::Keyword(k @ ("red" | "green" | "blue" | "filter" | "transmit")) =
        p.peek()?.kind
    {
        p.next()?;
        let i = ["red", "green", "blue", "filter", "transmit"]
            .iter()
            .position(|&w| w == k);
        c[i.expect("matched above")] = p.parse_float()?;
    }
    Ok(Colour::from_array(c))
}

/// `rgb V`, `rgbf V`, `rgbt V`, `rgbft V` and the `srgb…` forms.
fn rgb_form(p: &mut Parser, kw: &'static str) -> PResult<[f64; 5]> {
    let at = p.next()?.span;
    let srgb = kw.starts_with('s');
    let terms = match kw.trim_start_matches('s') {
        "rgb" => 3,
        "rgbf" | "rgbt" => 4,
        _ => 5,
    };
    let v: Num = p.parse_numeric()?;
    if v.n > terms {
        p.warn(format!("Suspicious expression after {kw}."), at);
    }
    let mut c = v.promote(terms.max(v.n)).c;
    if kw.ends_with("rgbt") {
        // The fourth term is transmit; a fifth one is dropped.
        c[4] = c[3];
        c[3] = 0.0;
    }
    if srgb {
        c[..3].iter_mut().for_each(|x| *x = srgb_to_linear(*x));
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_decoding_is_the_standard_curve() {
        assert!((srgb_to_linear(0.5) - 0.214_041).abs() < 1e-6);
        assert_eq!(srgb_to_linear(0.0), 0.0);
    }
}
