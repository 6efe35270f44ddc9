//! Colour syntax (brief §2.1): the optional `color`/`colour` keyword, `rgb rgbf rgbt rgbft`
//! and their `srgb` forms, colour expressions, and `red green blue filter transmit`
//! overrides after any of them.

use super::expr::Num;
use super::{PResult, Parser};
use crate::ast::Colour;
use crate::lexer::TokenKind;
use crate::source::Span;

/// sRGB transfer function, decoded to linear.
fn srgb_to_linear(v: f64) -> f64 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// Which channels a colour statement keeps.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Channels {
    /// Filter and transmit too (pigments, maps).
    All,
    /// RGB only (light colours, `ambient`, …): a bare expression is read as three terms, so
    /// `ambient 0.1` is grey with nothing dropped, and filter or transmit that would be
    /// dropped draws POV-Ray's warning.
    Rgb,
}

pub(super) fn parse_colour(p: &mut Parser, channels: Channels) -> PResult<Colour> {
    let at = p.peek()?.span;
    let _ = p.eat_keyword("color")? || p.eat_keyword("colour")?;
    let rgb_only = channels == Channels::Rgb;
    let mut c = match p.peek()?.kind {
        TokenKind::Keyword(k) if k.starts_with("rgb") || k.starts_with("srgb") => {
            let c = rgb_form(p, k)?;
            if rgb_only {
                warn_dropped(p, k.trim_start_matches('s'), &c, at);
            }
            c
        }
        TokenKind::Keyword("red" | "green" | "blue" | "filter" | "transmit") => [0.0; 5],
        _ => bare_expression(p, channels, at)?,
    };
    while let TokenKind::Keyword(k @ ("red" | "green" | "blue" | "filter" | "transmit")) =
        p.peek()?.kind
    {
        let at = p.next()?.span;
        let i = ["red", "green", "blue", "filter", "transmit"]
            .iter()
            .position(|&w| w == k)
            .expect("matched above");
        c[i] = p.parse_float()?;
        if rgb_only && i >= 3 {
            warn_dropped(p, k, &c, at);
        }
    }
    Ok(Colour::from_array(c))
}

/// A colour written as a plain expression (`0.5`, `<1,0,0>`, `Red`, `Red*0.5`).
fn bare_expression(p: &mut Parser, channels: Channels, at: Span) -> PResult<[f64; 5]> {
    let v: Num = p.parse_numeric()?;
    if channels == Channels::All {
        return Ok(v.promote(5).c);
    }
    if v.n == 2 {
        let msg = "RGB color expression expected but float or vector expression found.";
        return Err(p.error(msg, at));
    }
    let c = if v.n == 1 { v.promote(3).c } else { v.c };
    warn_dropped(p, "", &c, at);
    Ok(c)
}

/// POV-Ray's warning when an RGB-only colour carries filter or transmit. `form` is how the
/// colour was written: `rgbf`/`filter` and `rgbt`/`transmit` name one channel, `rgbft` and a
/// bare expression both.
fn warn_dropped(p: &mut Parser, form: &str, c: &[f64; 5], at: Span) {
    let (what, dropped) = match form {
        "rgb" => return,
        "rgbf" | "filter" => ("filter component", c[3] != 0.0),
        "rgbt" | "transmit" => ("transmit component", c[4] != 0.0),
        _ => ("filter and transmit components", c[3] != 0.0 || c[4] != 0.0),
    };
    if dropped {
        let msg =
            format!("Expected pure RGB color expression, unexpected {what} will have no effect.");
        p.warn(msg, at);
    }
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

    fn rgb_warnings(src: &str) -> Vec<String> {
        let out = crate::parse_str("t.pov", src, &Default::default());
        assert!(out.scene.is_some(), "{:?}", out.diagnostics);
        out.diagnostics
            .into_iter()
            .map(|d| d.message)
            .filter(|m| m.starts_with("Expected pure RGB"))
            .collect()
    }

    #[test]
    fn rgb_only_colours_read_a_float_as_three_terms() {
        let quiet = "#declare C = rgb <1, 0.5, 0>;
            global_settings { ambient_light 1 }
            light_source { 0, 1 }
            light_source { 0, C*0.5 }
            sphere { 0, 1 finish { ambient 0.1 } }";
        assert!(rgb_warnings(quiet).is_empty());
        let src = "light_source { 0, rgbf <1, 1, 1, 0.5> }
            light_source { 0, rgbt <1, 1, 1, 0.5> }
            light_source { 0, rgbft 0.5 }
            light_source { 0, rgb 1 transmit 0.2 }
            light_source { 0, <1, 1, 1, 0, 0.5> }";
        let warned = rgb_warnings(src);
        let tails: Vec<&str> = warned
            .iter()
            .map(|m| m.trim_start_matches("Expected pure RGB color expression, unexpected "))
            .collect();
        assert_eq!(
            tails,
            [
                "filter component will have no effect.",
                "transmit component will have no effect.",
                "filter and transmit components will have no effect.",
                "transmit component will have no effect.",
                "filter and transmit components will have no effect.",
            ]
        );
    }

    #[test]
    fn rgb_only_colours_reject_two_terms() {
        let out = crate::parse_str("t.pov", "light_source { 0, <1, 1> }", &Default::default());
        let msg = &out.diagnostics.last().expect("an error").message;
        assert!(msg.starts_with("RGB color expression expected"), "{msg}");
    }
}
