//! `pigment { … }` and `normal { … }`: the pattern (solid colour, checker, hexagon, brick,
//! gradient, or a pattern kept as unsupported), its colour list or `color_map`/`pigment_map`,
//! and the pattern modifiers (wave shape, turbulence, transforms).

use super::super::tokens::{
    allow_float, close, comma, eat_ident, open, peek_keyword, skip_block_with_warning, skip_item,
    starts_colour, starts_expression, NestGuard,
};
use super::super::transform::parse_transform_item;
use crate::ast::{
    Colour, Normal, Pattern, PatternModifiers, Pigment, PigmentEntry, Turbulence, Wave,
};
use crate::math::{Transform, Vec3};
use crate::parser::{PResult, Parser, TokenKind, Value};
use crate::source::Span;

/// Patterns the grammar accepts but the AST does not model: kept as `Pattern::Unsupported`.
const OTHER_PATTERNS: &[&str] = &[
    "agate",
    "aoi",
    "average",
    "boxed",
    "bozo",
    "bump_map",
    "bumps",
    "cells",
    "crackle",
    "cubic",
    "cylindrical",
    "density_file",
    "dents",
    "facets",
    "function",
    "granite",
    "image_map",
    "image_pattern",
    "julia",
    "leopard",
    "magnet",
    "mandel",
    "marble",
    "object",
    "onion",
    "pavement",
    "pigment_pattern",
    "planar",
    "quilted",
    "radial",
    "ripples",
    "slope",
    "spherical",
    "spiral1",
    "spiral2",
    "spotted",
    "square",
    "tiling",
    "triangular",
    "uv_mapping",
    "waves",
    "wood",
    "wrinkles",
];

/// Which statement a pattern belongs to: they differ in what lists and maps may hold.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Pigment,
    Normal,
}

/// A pattern being parsed; a normal may have no pattern at all.
struct Work {
    pattern: Option<Pattern>,
    list: Vec<PigmentEntry>,
    map: Vec<(f64, PigmentEntry)>,
    modifiers: PatternModifiers,
    transform: Transform,
    amount: f64,
    /// The solid colour was written in this block (a default or inherited one may still
    /// take a map, as POV-Ray's "no pattern" does).
    solid_here: bool,
}

impl Work {
    fn from_pigment(pg: Pigment) -> Work {
        Work {
            pattern: Some(pg.pattern),
            list: pg.list,
            map: pg.map,
            modifiers: pg.modifiers,
            transform: pg.transform,
            amount: 0.0,
            solid_here: false,
        }
    }
    fn into_pigment(self) -> Pigment {
        Pigment {
            pattern: self.pattern.unwrap_or(Pattern::Solid(Colour::BLACK)),
            list: self.list,
            map: self.map,
            modifiers: self.modifiers,
            transform: self.transform,
        }
    }
    fn from_normal(n: Option<Normal>) -> Work {
        match n {
            Some(n) => Work {
                pattern: Some(n.pattern),
                list: Vec::new(),
                map: Vec::new(),
                modifiers: n.modifiers,
                transform: n.transform,
                amount: n.amount,
                solid_here: false,
            },
            None => Work {
                pattern: None,
                list: Vec::new(),
                map: Vec::new(),
                modifiers: PatternModifiers::default(),
                transform: Transform::IDENTITY,
                amount: 0.5,
                solid_here: false,
            },
        }
    }
    fn is_unsupported(&self) -> bool {
        matches!(self.pattern, Some(Pattern::Unsupported { .. }))
    }
}

/// `pigment { … }` (keyword consumed), starting from `base`.
pub fn parse_pigment(p: &mut Parser, base: Pigment) -> PResult<Pigment> {
    open(p, "pigment")?;
    let pg = parse_pigment_body(p, base)?;
    close(p, "pigment")?;
    Ok(pg)
}

/// The inside of a pigment, also the body of a `pigment_map` entry.
fn parse_pigment_body(p: &mut Parser, base: Pigment) -> PResult<Pigment> {
    let _nesting = NestGuard::enter(p)?;
    let start = eat_ident(p, |v| match v {
        Value::Pigment(pg) => Some(pg.clone()),
        _ => None,
    })?;
    let span = p.peek()?.span;
    let untyped = start.is_none() && is_no_pattern(&base);
    let mut w = Work::from_pigment(start.unwrap_or(base));
    let before = p.last_span();
    parse_pattern_type(p, &mut w, Kind::Pigment)?;
    if untyped && p.last_span() == before {
        p.warn("Pigment type unspecified or not 1st item.", span);
    }
    while parse_modifier(p, &mut w, Kind::Pigment)? {}
    Ok(w.into_pigment())
}

/// POV-Ray's initial default pigment has no pattern at all; it stands in for black. A
/// pigment still like it after its first item had no pattern given.
fn is_no_pattern(pg: &Pigment) -> bool {
    matches!(pg.pattern, Pattern::Solid(c) if c == Colour::BLACK)
        && pg.list.is_empty()
        && pg.map.is_empty()
        && pg.transform.is_identity()
}

/// `normal { … }` (keyword consumed), starting from `base`; `None` when no pattern was
/// ever given (no perturbation).
pub fn parse_normal(p: &mut Parser, base: Option<Normal>) -> PResult<Option<Normal>> {
    open(p, "normal")?;
    let start = eat_ident(p, |v| match v {
        Value::Normal(n) => Some(n.clone()),
        _ => None,
    })?;
    let mut w = Work::from_normal(start.or(base));
    parse_pattern_type(p, &mut w, Kind::Normal)?;
    comma(p)?;
    w.amount = allow_float(p, w.amount)?;
    while parse_modifier(p, &mut w, Kind::Normal)? {}
    close(p, "normal")?;
    Ok(w.pattern.map(|pattern| Normal {
        pattern,
        amount: w.amount,
        modifiers: w.modifiers,
        transform: w.transform,
    }))
}

/// The pattern keyword or colour, which must come first.
fn parse_pattern_type(p: &mut Parser, w: &mut Work, kind: Kind) -> PResult<()> {
    let span = p.peek()?.span;
    if starts_colour(p)? {
        if kind == Kind::Normal {
            return Err(p.error(
                "Keyword 'color' can only be used in a pigment or density statement.",
                span,
            ));
        }
        w.pattern = Some(Pattern::Solid(p.parse_colour()?));
        w.solid_here = true;
        w.list.clear();
        return Ok(());
    }
    let Some(kw) = peek_keyword(p)? else {
        return Ok(());
    };
    let (pattern, defaults): (Pattern, &[Colour]) = match kw {
        "checker" => (Pattern::Checker, &[BLUE, GREEN]),
        "hexagon" => (Pattern::Hexagon, &[BLUE, GREEN, RED]),
        "brick" => (brick_or_default(&w.pattern), &[MORTAR, BRICK]),
        "gradient" => {
            p.next()?;
            w.pattern = Some(Pattern::Gradient(p.parse_vector()?.normalize()));
            return Ok(());
        }
        _ if OTHER_PATTERNS.contains(&kw) => {
            // The renderer warns where it is used (see `ast::Pattern::Unsupported`).
            p.next()?;
            w.pattern = Some(Pattern::Unsupported {
                keyword: kw.to_string(),
                span: Some(span),
            });
            return Ok(());
        }
        _ => return Ok(()),
    };
    p.next()?;
    w.pattern = Some(pattern);
    w.list = parse_blend_list(p, defaults, kind)?;
    Ok(())
}

const BLUE: Colour = Colour::rgb(0.0, 0.0, 1.0);
const GREEN: Colour = Colour::rgb(0.0, 1.0, 0.0);
const RED: Colour = Colour::rgb(1.0, 0.0, 0.0);
const MORTAR: Colour = Colour::rgb(0.5, 0.5, 0.5);
const BRICK: Colour = Colour::rgb(0.6, 0.15, 0.15);

/// `brick` keeps the size and mortar of a brick it modifies.
fn brick_or_default(current: &Option<Pattern>) -> Pattern {
    match current {
        Some(b @ Pattern::Brick { .. }) => b.clone(),
        _ => Pattern::Brick {
            size: Vec3::new(8.0, 3.0, 4.5),
            mortar: 0.5,
        },
    }
}

/// `checker A, B` etc.: colours or `pigment {…}` items, missing ones from `defaults`.
fn parse_blend_list(p: &mut Parser, defaults: &[Colour], kind: Kind) -> PResult<Vec<PigmentEntry>> {
    let mut list = Vec::new();
    while list.len() < defaults.len() {
        if kind == Kind::Normal {
            let span = p.peek()?.span;
            if !p.eat_keyword("normal")? {
                break;
            }
            skip_block_with_warning(p, "normal", span)?;
            continue;
        }
        if p.eat_keyword("pigment")? {
            let pg = parse_pigment(p, super::default_texture(p).pigment)?;
            list.push(PigmentEntry::Pigment(Box::new(pg)));
        } else if starts_expression(p)? {
            list.push(PigmentEntry::Colour(p.parse_colour()?));
        } else {
            break;
        }
        comma(p)?;
    }
    if kind == Kind::Pigment {
        list.extend(
            defaults[list.len()..]
                .iter()
                .map(|&c| PigmentEntry::Colour(c)),
        );
    }
    Ok(list)
}

/// One pattern modifier; `false` at anything else. Inside an unsupported pattern unknown
/// items are that pattern's own parameters and are skipped.
fn parse_modifier(p: &mut Parser, w: &mut Work, kind: Kind) -> PResult<bool> {
    if let Some(t) = parse_transform_item(p)? {
        w.transform = w.transform.then(&t);
        return Ok(true);
    }
    let tok = p.peek()?.clone();
    let kw = match tok.kind {
        TokenKind::Keyword(kw) => kw,
        TokenKind::Punct("}" | "]") | TokenKind::Eof => return Ok(false),
        _ if w.is_unsupported() => {
            skip_item(p, "pigment")?;
            return Ok(true);
        }
        _ => return Ok(false),
    };
    if parse_wave_or_turbulence(p, w, kw)? || parse_map(p, w, kind, kw, tok.span)? {
        return Ok(true);
    }
    let span = tok.span;
    match kw {
        "normal_map" | "texture_map" | "slope_map" | "density_map" | "warp" => {
            p.next()?;
            skip_block_with_warning(p, kw, span)?;
        }
        "quick_color" | "quick_colour" => {
            p.next()?;
            p.parse_colour()?;
        }
        "brick_size" | "mortar" => {
            p.next()?;
            parse_brick_item(p, w, kw)?;
        }
        "bump_size" if kind == Kind::Normal => {
            p.next()?;
            w.amount = p.parse_float()?;
        }
        "accuracy" | "noise_generator" => {
            p.next()?;
            p.parse_float()?;
            p.warn(
                format!("'{kw}' in a pattern is not supported yet; ignored."),
                span,
            );
        }
        "no_bump_scale" => {
            p.next()?;
        }
        _ if w.is_unsupported() => skip_item(p, "pigment")?,
        _ => return Ok(false),
    }
    Ok(true)
}

/// `color_map {…}` or `pigment_map {…}`, with POV-Ray's checks of where they may go.
fn parse_map(p: &mut Parser, w: &mut Work, kind: Kind, kw: &str, span: Span) -> PResult<bool> {
    if !matches!(kw, "color_map" | "colour_map" | "pigment_map") {
        return Ok(false);
    }
    if kind == Kind::Normal {
        let msg = format!("Keyword '{kw}' can only be used in a pigment statement.");
        return Err(p.error(msg, span));
    }
    if takes_no_map(w, kw) {
        let msg = if kw == "pigment_map" {
            "Keyword 'pigment_map' cannot be used with this pigment type."
        } else {
            "Cannot use color_map with this pattern type."
        };
        return Err(p.error(msg, span));
    }
    p.next()?;
    w.map = if kw == "pigment_map" {
        parse_pigment_map(p)?
    } else {
        parse_colour_map(p)?
    };
    Ok(true)
}

/// Patterns that pick from a list (or a solid colour) cannot take a map; `average` takes
/// a `pigment_map` but no `color_map`.
fn takes_no_map(w: &Work, map: &str) -> bool {
    const LISTED: &[&str] = &["square", "triangular", "cubic", "object", "image_map"];
    match &w.pattern {
        Some(Pattern::Checker | Pattern::Hexagon | Pattern::Brick { .. }) => true,
        Some(Pattern::Solid(_)) => w.solid_here,
        Some(Pattern::Unsupported { keyword, .. }) => {
            LISTED.contains(&keyword.as_str()) || (keyword == "average" && map != "pigment_map")
        }
        _ => false,
    }
}

fn parse_brick_item(p: &mut Parser, w: &mut Work, kw: &str) -> PResult<()> {
    let (v, f) = if kw == "brick_size" {
        (Some(p.parse_vector()?), None)
    } else {
        (None, Some(p.parse_float()?))
    };
    if let Some(Pattern::Brick { size, mortar }) = &mut w.pattern {
        *size = v.unwrap_or(*size);
        *mortar = f.unwrap_or(*mortar);
    }
    Ok(())
}

/// Wave shape, frequency, phase and classic turbulence.
fn parse_wave_or_turbulence(p: &mut Parser, w: &mut Work, kw: &str) -> PResult<bool> {
    let m = &mut w.modifiers;
    let wave = match kw {
        "ramp_wave" => Wave::Ramp,
        "sine_wave" => Wave::Sine,
        "triangle_wave" => Wave::Triangle,
        "scallop_wave" => Wave::Scallop,
        "cubic_wave" => Wave::Cubic,
        "poly_wave" => {
            p.next()?;
            m.wave = Wave::Poly(allow_float(p, 1.0)?);
            return Ok(true);
        }
        "frequency" | "phase" | "turbulence" | "octaves" | "omega" | "lambda" => {
            p.next()?;
            parse_numeric_modifier(p, m, kw)?;
            return Ok(true);
        }
        _ => return Ok(false),
    };
    p.next()?;
    m.wave = wave;
    Ok(true)
}

fn parse_numeric_modifier(p: &mut Parser, m: &mut PatternModifiers, kw: &str) -> PResult<()> {
    if kw == "turbulence" {
        let amount = p.parse_vector()?;
        turbulence(m).amount = amount;
        return Ok(());
    }
    let v = p.parse_float()?;
    match kw {
        "frequency" => m.frequency = v,
        "phase" => m.phase = v,
        "octaves" => turbulence(m).octaves = v.clamp(1.0, 10.0) as u32,
        "omega" => turbulence(m).omega = v,
        _ => turbulence(m).lambda = v,
    }
    Ok(())
}

/// POV-Ray's `Check_Turb`: the turbulence warp, created with its defaults when missing.
fn turbulence(m: &mut PatternModifiers) -> &mut Turbulence {
    m.turbulence.get_or_insert(Turbulence {
        amount: Vec3::ZERO,
        octaves: 6,
        omega: 0.5,
        lambda: 2.0,
    })
}

/// `color_map { [Ident] [v colour] … }` (keyword consumed).
pub fn parse_colour_map(p: &mut Parser) -> PResult<Vec<(f64, PigmentEntry)>> {
    open(p, "color_map")?;
    if let Some(map) = eat_ident(p, |v| match v {
        Value::ColourMap(m) => Some(m.clone()),
        _ => None,
    })? {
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

/// `pigment_map { [v PIGMENT_BODY] … }` (keyword consumed).
fn parse_pigment_map(p: &mut Parser) -> PResult<Vec<(f64, PigmentEntry)>> {
    open(p, "pigment_map")?;
    let mut map = Vec::new();
    while p.eat_punct("[")? {
        // `average` maps may leave out the weight (1 by default).
        let v = allow_float(p, 1.0)?;
        comma(p)?;
        let pg = parse_pigment_body(p, super::default_texture(p).pigment)?;
        map.push((v, PigmentEntry::Pigment(Box::new(pg))));
        p.expect_punct("]")?;
    }
    close(p, "pigment_map")?;
    Ok(map)
}
