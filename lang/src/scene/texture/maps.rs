//! Blend maps of patterns: `color_map`, `pigment_map`, `normal_map` and `slope_map`
//! (parstxtr.cpp `Parse_Colour_Map`, `Parse_Blend_Map`). Entries stay in written order.

use super::super::tokens::{
    allow_float, close, comma, eat_ident, open, starts_colour, starts_expression,
};
use crate::ast::{Normal, PigmentEntry, Texture};
use crate::parser::{PResult, Parser, Value};

/// A declared `color_map` or `pigment_map` (both travel as `Value::ColourMap`).
fn eat_map_ident(p: &mut Parser) -> PResult<Option<Vec<(f64, PigmentEntry)>>> {
    eat_ident(p, |v| match v {
        Value::ColourMap(m) => Some(m.clone()),
        _ => None,
    })
}

/// `color_map { [Ident] [v colour] … }` (keyword consumed).
pub fn parse_colour_map(p: &mut Parser) -> PResult<Vec<(f64, PigmentEntry)>> {
    open(p, "color_map")?;
    if let Some(map) = eat_map_ident(p)? {
        close(p, "color_map")?;
        return Ok(map);
    }
    let mut map = Vec::new();
    while p.eat_punct("[")? {
        let v = p.parse_float()?;
        comma(p)?;
        if starts_colour(p)? || !starts_expression(p)? {
            map.push((v, PigmentEntry::Colour(p.parse_colour()?)));
        } else {
            parse_old_colour_entry(p, &mut map, v)?;
        }
        p.expect_punct("]")?;
    }
    if map.is_empty() {
        let span = p.peek()?.span;
        return Err(p.error("Must have at least one color in color map.", span));
    }
    close(p, "color_map")?;
    Ok(map)
}

/// The old two-colour entry `[v1 v2 colour c1 colour c2]`.
fn parse_old_colour_entry(
    p: &mut Parser,
    map: &mut Vec<(f64, PigmentEntry)>,
    v1: f64,
) -> PResult<()> {
    let v2 = p.parse_float()?;
    let c1 = p.parse_colour()?;
    let c2 = p.parse_colour()?;
    map.push((v1, PigmentEntry::Colour(c1)));
    map.push((v2, PigmentEntry::Colour(c2)));
    Ok(())
}

/// `pigment_map { [Ident] [v PIGMENT_BODY] … }` (keyword consumed).
pub fn parse_pigment_map(p: &mut Parser) -> PResult<Vec<(f64, PigmentEntry)>> {
    open(p, "pigment_map")?;
    if let Some(map) = eat_map_ident(p)? {
        close(p, "pigment_map")?;
        return Ok(map);
    }
    let mut map = Vec::new();
    while p.eat_punct("[")? {
        // `average` maps may leave out the weight (1 by default).
        let v = allow_float(p, 1.0)?;
        comma(p)?;
        let base = super::default_texture(p).pigment;
        let pg = super::pigment::parse_pigment_body(p, base)?;
        map.push((v, PigmentEntry::Pigment(Box::new(pg))));
        p.expect_punct("]")?;
    }
    close(p, "pigment_map")?;
    Ok(map)
}

/// `normal_map { [v NORMAL_BODY] … }` (keyword consumed). An entry without a pattern is
/// a flat normal.
pub fn parse_normal_map(p: &mut Parser) -> PResult<Vec<(f64, Normal)>> {
    open(p, "normal_map")?;
    let mut map = Vec::new();
    while p.eat_punct("[")? {
        let v = allow_float(p, 1.0)?;
        comma(p)?;
        let base = super::default_texture(p).normal;
        let n = super::pigment::parse_normal_body(p, base)?;
        let flat = Normal {
            amount: 0.0,
            ..Normal::default()
        };
        map.push((v, n.unwrap_or(flat)));
        p.expect_punct("]")?;
    }
    close(p, "normal_map")?;
    Ok(map)
}

/// `slope_map { [v <height, slope>] … }` (keyword consumed).
pub fn parse_slope_map(p: &mut Parser) -> PResult<Vec<(f64, [f64; 2])>> {
    open(p, "slope_map")?;
    let mut map = Vec::new();
    while p.eat_punct("[")? {
        let v = p.parse_float()?;
        comma(p)?;
        let hs = p.parse_vector()?;
        map.push((v, [hs.x, hs.y]));
        p.expect_punct("]")?;
    }
    close(p, "slope_map")?;
    Ok(map)
}

/// `texture_map { [v TEXTURE_BODY] … }` (keyword consumed).
pub fn parse_texture_map(p: &mut Parser) -> PResult<Vec<(f64, Vec<Texture>)>> {
    open(p, "texture_map")?;
    let mut map = Vec::new();
    while p.eat_punct("[")? {
        // `average` maps may leave out the weight (1 by default).
        let v = allow_float(p, 1.0)?;
        comma(p)?;
        map.push((v, super::parse_texture_body(p)?));
        p.expect_punct("]")?;
    }
    close(p, "texture_map")?;
    Ok(map)
}
