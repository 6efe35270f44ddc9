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
        // sRGB values are re-encoded into the working gamma, which must be known by now.
        let Some(gamma) = p.assumed_gamma() else {
            let msg = "Cannot parse sRGB colors before assumed_gamma has been set.";
            return Err(p.error(msg, at));
        };
        c[..3]
            .iter_mut()
            .for_each(|x| *x = srgb_to_linear(*x).powf(1.0 / gamma));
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

    fn srgb_half(gamma: Option<f64>) -> Result<f64, String> {
        let file =
            crate::source::SourceFile::new("c.pov".into(), "c.pov".into(), "srgb 0.5".into());
        let mut p = Parser::new(crate::ParseOptions::default(), file);
        if let Some(g) = gamma {
            p.set_assumed_gamma(g);
        }
        p.parse_colour().map(|c| c.r).map_err(|d| d.message)
    }

    #[test]
    fn srgb_colours_go_into_the_working_gamma_once_it_is_known() {
        assert!((srgb_half(Some(1.0)).unwrap() - 0.214_041).abs() < 1e-6);
        // With assumed_gamma 2.2 the working value re-encodes the linear one.
        let g22 = srgb_half(Some(2.2)).unwrap();
        assert!((g22 - 0.214_041_f64.powf(1.0 / 2.2)).abs() < 1e-6);
        let err = srgb_half(None).unwrap_err();
        assert!(
            err.starts_with("Cannot parse sRGB colors before assumed_gamma"),
            "{err}"
        );
    }
}
