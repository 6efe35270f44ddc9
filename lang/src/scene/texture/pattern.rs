//! Pattern keywords and the options that belong to one pattern (`agate_turb`, crackle's
//! `form`, a fractal's `exterior`, pavement's `number_of_sides`, …), with POV-Ray's checks
//! of which option goes with which pattern (parstxtr.cpp `Parse_Pattern`).

use super::super::tokens::{close, comma, open};
use crate::ast::{Colour, Crackle, Fractal, FractalKind, Pattern, Pavement, Wave};
use crate::math::Vec3;
use crate::parser::{PResult, Parser, Value};
use crate::source::Span;

/// Patterns the grammar accepts but the AST does not model: kept as `Pattern::Unsupported`.
pub(super) const UNSUPPORTED: &[&str] = &["bump_map", "image_map", "image_pattern"];

/// What a pattern keyword sets besides the pattern itself.
pub(super) struct Start {
    pub pattern: Pattern,
    /// Default colours of a pattern that picks from a list (`checker A, B`); `None` for
    /// patterns that take a map.
    pub list: Option<&'static [Colour]>,
    /// POV-Ray turns frequency off for list patterns and quilted.
    pub no_frequency: bool,
    /// marble, wood and the spirals default to a triangle wave.
    pub wave: Option<Wave>,
    /// agate always carries a classic turbulence (for its octaves, omega and lambda).
    pub needs_turbulence: bool,
    /// `object { OBJ A, B }`: the list is inside the pattern's braces, closed after it.
    pub close_after_list: bool,
}

impl Start {
    fn plain(pattern: Pattern) -> Start {
        Start {
            pattern,
            list: None,
            no_frequency: false,
            wave: None,
            needs_turbulence: false,
            close_after_list: false,
        }
    }
    fn listed(pattern: Pattern) -> Start {
        Start {
            list: Some(pattern.default_list()),
            no_frequency: true,
            ..Start::plain(pattern)
        }
    }
    fn triangle(pattern: Pattern) -> Start {
        Start {
            wave: Some(Wave::Triangle),
            ..Start::plain(pattern)
        }
    }
}

/// The pattern started by keyword `kw` (not yet consumed), or `None` if `kw` is no
/// pattern keyword. `current` is the pattern being modified (brick keeps its size).
pub(super) fn parse_pattern_keyword(
    p: &mut Parser,
    kw: &str,
    current: &Option<Pattern>,
    in_normal: bool,
) -> PResult<Option<Start>> {
    let span = p.peek()?.span;
    if !is_pattern_keyword(kw) {
        return Ok(None);
    }
    if kw == "function" {
        return Ok(Some(Start::plain(parse_function_pattern(p, span)?)));
    }
    p.next()?;
    let start = match kw {
        "checker" => Start::listed(Pattern::Checker),
        "hexagon" => Start::listed(Pattern::Hexagon),
        "brick" => Start::listed(brick_or_default(current)),
        "square" => Start::listed(Pattern::Square),
        "triangular" => Start::listed(Pattern::Triangular),
        "cubic" => Start::listed(Pattern::Cubic),
        "gradient" => Start::plain(Pattern::Gradient(p.parse_vector()?.normalize())),
        "marble" => Start::triangle(Pattern::Marble),
        "wood" => Start::triangle(Pattern::Wood),
        "spiral1" => Start::triangle(Pattern::Spiral1 {
            arms: parse_arms(p)?,
        }),
        "spiral2" => Start::triangle(Pattern::Spiral2 {
            arms: parse_arms(p)?,
        }),
        "agate" => Start {
            needs_turbulence: true,
            ..Start::plain(Pattern::Agate { turb_scale: 1.0 })
        },
        "quilted" => Start {
            no_frequency: true,
            ..Start::plain(Pattern::Quilted {
                control0: 1.0,
                control1: 1.0,
            })
        },
        "facets" if !in_normal => {
            return Err(p.error(
                "Keyword 'facets' can only be used in a normal statement.",
                span,
            ))
        }
        "mandel" | "julia" | "magnet" => Start::plain(Pattern::Fractal(parse_fractal(p, kw)?)),
        "tiling" => Start::plain(Pattern::Tiling(parse_tiling(p, span)?)),
        "density_file" => Start::plain(parse_density_file(p, span)?),
        "object" => Start {
            close_after_list: true,
            ..Start::listed(parse_object_pattern(p, span)?)
        },
        "slope" => Start::plain(super::slope::parse_slope(p, span)?),
        "pigment_pattern" => {
            // A fresh pigment (not the default one), as POV-Ray's Create_Pigment.
            open(p, "pigment_pattern")?;
            let base = crate::ast::Pigment::solid(Colour::BLACK);
            let pigment = super::pigment::parse_pigment_body(p, base)?;
            close(p, "pigment_pattern")?;
            Start::plain(Pattern::PigmentPattern(Box::new(pigment)))
        }
        _ => Start::plain(simple_pattern(kw).unwrap_or_else(|| Pattern::Unsupported {
            keyword: kw.to_string(),
            span: Some(span),
        })),
    };
    Ok(Some(start))
}

fn is_pattern_keyword(kw: &str) -> bool {
    const WITH_ARGUMENTS: &[&str] = &[
        "checker",
        "hexagon",
        "brick",
        "square",
        "triangular",
        "cubic",
        "gradient",
        "marble",
        "wood",
        "spiral1",
        "spiral2",
        "agate",
        "quilted",
        "facets",
        "mandel",
        "julia",
        "magnet",
        "tiling",
        "pigment_pattern",
        "function",
        "density_file",
        "slope",
        "object",
    ];
    WITH_ARGUMENTS.contains(&kw) || UNSUPPORTED.contains(&kw) || simple_pattern(kw).is_some()
}

/// Patterns without arguments or defaults of their own.
fn simple_pattern(kw: &str) -> Option<Pattern> {
    Some(match kw {
        "aoi" => Pattern::Aoi,
        "average" => Pattern::Average,
        "boxed" => Pattern::Boxed,
        "bozo" => Pattern::Bozo,
        "bumps" => Pattern::Bumps,
        "cells" => Pattern::Cells,
        "crackle" => Pattern::Crackle(Crackle::default()),
        "cylindrical" => Pattern::Cylindrical,
        "dents" => Pattern::Dents,
        "granite" => Pattern::Granite,
        "leopard" => Pattern::Leopard,
        "onion" => Pattern::Onion,
        "pavement" => Pattern::Pavement(Pavement::default()),
        "planar" => Pattern::Planar,
        "radial" => Pattern::Radial,
        "ripples" => Pattern::Ripples,
        "spherical" => Pattern::Spherical,
        "spotted" => Pattern::Spotted,
        "waves" => Pattern::Waves,
        "wrinkles" => Pattern::Wrinkles,
        "facets" => Pattern::Facets {
            coords: 0.0,
            size: 0.1,
            metric: 2.0,
        },
        _ => return None,
    })
}

/// `function { EXPR }` (keyword next). A body that needs pattern or pigment functions
/// while the parser has no pattern evaluator (`ParseOptions::pattern_eval`) leaves the
/// pattern unsupported.
fn parse_function_pattern(p: &mut Parser, span: Span) -> PResult<Pattern> {
    Ok(match p.parse_function()? {
        Value::Function(f) if f.transform.is_none() && !f.is_unevaluable() => Pattern::Function(f),
        _ => Pattern::Unsupported {
            keyword: "function".into(),
            span: Some(span),
        },
    })
}

/// `object { OBJECT` (keyword consumed; the list and `}` follow).
fn parse_object_pattern(p: &mut Parser, span: Span) -> PResult<Pattern> {
    open(p, "object")?;
    match crate::scene::objects::parse_object(p)? {
        Some(obj) => Ok(Pattern::Object(Box::new(obj))),
        None => Err(p.error("object or object identifier expected.", span)),
    }
}

/// `density_file df3 "FILE"` (keyword consumed), the file looked up like an include.
fn parse_density_file(p: &mut Parser, span: Span) -> PResult<Pattern> {
    if !p.eat_keyword("df3")? {
        let at = p.peek()?.span;
        return Err(p.error("Expected 'df3'.", at));
    }
    let name = p.parse_string()?;
    let Some((_, path)) = p.find_file(&name, &[]) else {
        return Err(p.error("Cannot read media density file.", span));
    };
    Ok(Pattern::DensityFile {
        path,
        interpolate: 0,
    })
}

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

/// A spiral's arm count, stored as a C `short`.
fn parse_arms(p: &mut Parser) -> PResult<i32> {
    Ok(p.parse_float()? as i16 as i32)
}

fn parse_tiling(p: &mut Parser, span: Span) -> PResult<u32> {
    // POV-Ray stores the number in an unsigned char before checking it.
    let n = p.parse_float()? as i64 as u8;
    if !(1..=27).contains(&n) {
        return Err(p.error("Tiling number must be between 1 and 27.", span));
    }
    Ok(n as u32)
}

/// A C `(int)` conversion for counts that cannot be negative.
fn count(v: f64) -> u32 {
    v.max(0.0) as u32
}

fn parse_uv(p: &mut Parser) -> PResult<[f64; 2]> {
    let v = p.parse_vector()?;
    Ok([v.x, v.y])
}

/// `mandel N`, `julia <c>, N`, `magnet 1|2 mandel N`, `magnet 1|2 julia <c>, N`.
fn parse_fractal(p: &mut Parser, kw: &str) -> PResult<Fractal> {
    let kind = match kw {
        "mandel" => FractalKind::Mandel,
        "julia" => {
            let c = parse_uv(p)?;
            comma(p)?;
            FractalKind::Julia { c }
        }
        _ => parse_magnet(p)?,
    };
    Ok(Fractal {
        kind,
        iterations: count(p.parse_float()?),
        exponent: 2,
        exterior: (1, 1.0),
        interior: (0, 1.0),
    })
}

fn parse_magnet(p: &mut Parser) -> PResult<FractalKind> {
    let span = p.peek()?.span;
    let formula = p.parse_float()? as i64;
    let julia = if p.eat_keyword("julia")? {
        let c = parse_uv(p)?;
        comma(p)?;
        Some(c)
    } else if p.eat_keyword("mandel")? {
        None
    } else {
        return Err(p.error(
            "Invalid magnet pattern found. Valid types are 'mandel' and 'julia'.",
            span,
        ));
    };
    if !(1..=2).contains(&formula) {
        let which = if julia.is_some() { "julia" } else { "mandel" };
        let msg = format!("Invalid magnet-{which} pattern type found. Valid types are 1 and 2.");
        return Err(p.error(msg, span));
    }
    Ok(FractalKind::Magnet {
        formula: formula as u8,
        julia,
    })
}

/// A pattern's own option `kw` (not yet consumed) for `pattern`; `false` if `kw` is none.
/// Options written with the wrong pattern are errors, as in POV-Ray.
pub(super) fn parse_pattern_option(
    p: &mut Parser,
    pattern: &mut Pattern,
    kw: &str,
) -> PResult<bool> {
    const OPTIONS: &[&str] = &[
        "agate_turb",
        "brick_size",
        "mortar",
        "control0",
        "control1",
        "solid",
        "form",
        "metric",
        "offset",
        "exterior",
        "interior",
        "exponent",
        "coords",
        "size",
        "number_of_sides",
        "number_of_tiles",
        "pattern",
        "interpolate",
    ];
    if !OPTIONS.contains(&kw) {
        return Ok(false);
    }
    let span = p.next()?.span;
    let fits = match (kw, &mut *pattern) {
        ("agate_turb", Pattern::Agate { turb_scale }) => set(turb_scale, p.parse_float()?),
        ("brick_size", Pattern::Brick { size, .. }) => set(size, p.parse_vector()?),
        ("mortar", Pattern::Brick { mortar, .. }) => set(mortar, p.parse_float()?),
        ("control0", Pattern::Quilted { control0, .. }) => set(control0, p.parse_float()?),
        ("control1", Pattern::Quilted { control1, .. }) => set(control1, p.parse_float()?),
        ("solid", Pattern::Crackle(c)) => set(&mut c.solid, true),
        ("form", Pattern::Crackle(c)) => set(&mut c.form, p.parse_vector()?),
        ("form", Pattern::Pavement(pv)) => set(&mut pv.form, byte(p)?),
        ("metric", Pattern::Crackle(c)) => set(&mut c.metric, p.parse_vector()?.x),
        ("metric", Pattern::Facets { metric, .. }) => set(metric, p.parse_vector()?.x),
        ("offset", Pattern::Crackle(c)) => set(&mut c.offset, p.parse_float()?),
        ("coords", Pattern::Facets { coords, .. }) => set(coords, p.parse_float()?),
        ("size", Pattern::Facets { size, .. }) => set(size, p.parse_float()?),
        ("exterior" | "interior", Pattern::Pavement(pv)) => {
            let v = byte(p)?;
            set(
                if kw == "exterior" {
                    &mut pv.exterior
                } else {
                    &mut pv.interior
                },
                v,
            )
        }
        ("exterior" | "interior", Pattern::Fractal(f)) => parse_fractal_colouring(p, f, kw, span)?,
        ("exponent", Pattern::Fractal(f)) if f.kind.keyword() != "magnet" => {
            f.exponent = parse_exponent(p, f, span)?;
            true
        }
        ("number_of_sides", Pattern::Pavement(pv)) => set(&mut pv.sides, byte(p)?),
        ("number_of_tiles", Pattern::Pavement(pv)) => set(&mut pv.tiles, byte(p)?),
        ("pattern", Pattern::Pavement(pv)) => set(&mut pv.pattern, byte(p)?),
        ("interpolate", Pattern::DensityFile { interpolate, .. }) => {
            set(interpolate, p.parse_float()? as i32)
        }
        _ => false,
    };
    if !fits {
        return Err(p.error(misplaced_option(kw), span));
    }
    Ok(true)
}

fn set<T>(slot: &mut T, v: T) -> bool {
    *slot = v;
    true
}

/// POV-Ray's `(unsigned char)` options of pavement.
fn byte(p: &mut Parser) -> PResult<u32> {
    Ok(p.parse_float()? as i64 as u8 as u32)
}

/// POV-Ray's message for an option written with a pattern it does not belong to.
fn misplaced_option(kw: &str) -> String {
    let (only_in, with) = match kw {
        "agate_turb" => (None, "non-agate"),
        "brick_size" | "mortar" => (None, "non-brick"),
        "control0" | "control1" => (None, "this pattern"),
        "solid" | "offset" => (Some("crackle"), ""),
        "form" => (Some("crackle or pavement"), ""),
        "metric" => (Some("facets or crackle"), ""),
        "exterior" | "interior" => (Some("mandel, julia, magnet or pavement"), ""),
        "exponent" => (Some("mandel or julia"), ""),
        "coords" | "size" => (Some("facets"), ""),
        "interpolate" => (None, "non-density_file"),
        _ => (Some("pavement"), ""),
    };
    match only_in {
        Some(place) => format!("Keyword '{kw}' can only be used in a {place} statement."),
        None => format!("Keyword '{kw}' cannot be used with {with}."),
    }
}

/// `exterior TYPE, FACTOR` / `interior TYPE, FACTOR` of a fractal.
fn parse_fractal_colouring(p: &mut Parser, f: &mut Fractal, kw: &str, span: Span) -> PResult<bool> {
    let kind = p.parse_float()? as i64;
    let (max, slot) = if kw == "exterior" {
        (8, &mut f.exterior)
    } else {
        (6, &mut f.interior)
    };
    if !(0..=max).contains(&kind) {
        let msg = format!("Invalid fractal pattern {kw} type. Valid types are 0 to {max}.");
        return Err(p.error(msg, span));
    }
    comma(p)?;
    *slot = (kind as u32, p.parse_float()?);
    Ok(true)
}

/// A mandel or julia exponent: 2..=33, anything else falls back to 2 with a warning.
fn parse_exponent(p: &mut Parser, f: &Fractal, span: Span) -> PResult<u32> {
    let e = p.parse_float()? as i64;
    if (2..=33).contains(&e) {
        return Ok(e as u32);
    }
    let name = f.kind.keyword();
    p.warn(
        format!(
            "Invalid {name} pattern exponent found. Supported exponents are 2 to 33.\n\
             Using default exponent 2."
        ),
        span,
    );
    Ok(2)
}

/// POV-Ray's checks once a pavement's options are all read: the tile and pattern numbers
/// must exist for the number of sides; exterior, interior and form wrap around.
pub(super) fn finish_pavement(p: &mut Parser, pv: &mut Pavement, span: Span) -> PResult<()> {
    pv.interior %= 3;
    pv.exterior %= 3;
    let (per_tile, forms): (&[u32], u32) = match pv.sides {
        3 => (&[1, 1, 1, 3, 4, 12], 3),
        4 => (&[1, 1, 2, 5, 12, 35], 4),
        6 => (&[1, 1, 3, 7, 22], 3),
        _ => return Err(p.error("number_of_sides of pavement must be 3, 4 or 6.", span)),
    };
    let max_tiles = per_tile.len() as u32;
    if pv.tiles == 0 || pv.tiles > max_tiles {
        let msg = format!("number_of_tiles of pavement must be between 1 and {max_tiles}.");
        return Err(p.error(msg, span));
    }
    if pv.pattern == 0 || pv.pattern > per_tile[pv.tiles as usize - 1] {
        let list: Vec<String> = per_tile.iter().map(u32::to_string).collect();
        let msg = format!(
            "pattern value for pavement is out of range. max per tile:({})",
            list.join(",")
        );
        return Err(p.error(msg, span));
    }
    pv.form %= forms;
    Ok(())
}
