//! `pigment { … }` and `normal { … }`: the pattern (see `pattern`), its colour list or
//! blend map (see `maps`), and the generic pattern modifiers: wave shape, frequency and
//! phase, classic turbulence, `warp {}` blocks kept in order with the transforms between
//! them, `noise_generator`, and a normal's amount and accuracy.

use super::super::tokens::{
    allow_float, close, comma, eat_ident, open, peek_keyword, skip_item, starts_colour,
    starts_expression, NestGuard,
};
use super::super::transform::parse_transform_item;
use super::maps;
use super::pattern::{finish_pavement, parse_pattern_keyword, parse_pattern_option};
use super::warp::{clamp_octaves, default_turbulence, parse_warp};
use crate::ast::{
    Colour, Normal, NormalMap, Pattern, PatternModifiers, Pigment, PigmentEntry, Texture,
    TexturePattern, Turbulence, Warp, Wave,
};
use crate::math::Transform;
use crate::parser::{PResult, Parser, TokenKind, Value};
use crate::source::Span;

pub use super::maps::{parse_colour_map, parse_pigment_map};

/// Which statement a pattern belongs to: they differ in what lists and maps may hold.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Pigment,
    Normal,
    Texture,
}

/// A pattern being parsed; a normal may have no pattern at all.
struct Work {
    pattern: Option<Pattern>,
    list: Vec<PigmentEntry>,
    map: Vec<(f64, PigmentEntry)>,
    normal_map: NormalMap,
    textures: Vec<Vec<Texture>>,
    texture_map: Vec<(f64, Vec<Texture>)>,
    modifiers: PatternModifiers,
    transform: Transform,
    amount: f64,
    accuracy: f64,
    no_bump_scale: bool,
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
            normal_map: NormalMap::None,
            textures: Vec::new(),
            texture_map: Vec::new(),
            modifiers: pg.modifiers,
            transform: pg.transform,
            amount: 0.0,
            accuracy: 0.02,
            no_bump_scale: false,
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
        let (pattern, n) = match n {
            Some(n) => (Some(n.pattern.clone()), n),
            None => (None, Normal::default()),
        };
        Work {
            pattern,
            list: Vec::new(),
            map: Vec::new(),
            normal_map: n.map,
            textures: Vec::new(),
            texture_map: Vec::new(),
            modifiers: n.modifiers,
            transform: n.transform,
            amount: n.amount,
            accuracy: n.accuracy,
            no_bump_scale: n.no_bump_scale,
            solid_here: false,
        }
    }
    /// A normal without a pattern is kept (as `Pattern::Solid`, no perturbation) so that
    /// `#default { normal { bump_size A } }` still hands its amount to later normals.
    fn into_normal(self) -> Option<Normal> {
        let pattern = self.pattern.unwrap_or(Pattern::Solid(Colour::BLACK));
        let mut n = Normal {
            pattern,
            amount: self.amount,
            modifiers: self.modifiers,
            transform: self.transform,
            map: self.normal_map,
            accuracy: self.accuracy,
            no_bump_scale: false,
        };
        if self.no_bump_scale {
            mark_normal_no_bump_scale(&mut n);
        }
        Some(n)
    }
    fn into_texture_pattern(self) -> Option<TexturePattern> {
        let mut tp = TexturePattern {
            pattern: self.pattern?,
            list: self.textures,
            map: self.texture_map,
            modifiers: self.modifiers,
            transform: self.transform,
        };
        if self.no_bump_scale {
            let entries = tp.list.iter_mut().chain(tp.map.iter_mut().map(|(_, l)| l));
            entries.for_each(|l| mark_no_bump_scale(l));
        }
        Some(tp)
    }
    fn is_unsupported(&self) -> bool {
        matches!(self.pattern, Some(Pattern::Unsupported { .. }))
    }
    /// A warp goes after the transforms written so far (POV-Ray keeps them in one list).
    fn push_warp(&mut self, warp: Warp) {
        if !self.transform.is_identity() {
            let t = std::mem::replace(&mut self.transform, Transform::IDENTITY);
            self.modifiers.warps.push(Warp::Transform(t));
        }
        self.modifiers.warps.push(warp);
    }
}

/// `no_bump_scale` on a layered texture: as POV-Ray hands the flag down when it finishes
/// the texture, it reaches the top layer's normal, or the entries of its pattern.
pub(super) fn mark_no_bump_scale(layers: &mut [Texture]) {
    let Some(top) = layers.first_mut() else {
        return;
    };
    if let Some(n) = &mut top.normal {
        mark_normal_no_bump_scale(n);
    }
    if let Some(tp) = &mut top.pattern {
        let entries = tp.list.iter_mut().chain(tp.map.iter_mut().map(|(_, l)| l));
        entries.for_each(|l| mark_no_bump_scale(l));
    }
}

/// The flag on a normal also holds for its `normal_map` entries.
fn mark_normal_no_bump_scale(n: &mut Normal) {
    n.no_bump_scale = true;
    if let NormalMap::Normals(entries) = &mut n.map {
        entries
            .iter_mut()
            .for_each(|(_, e)| mark_normal_no_bump_scale(e));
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
pub(super) fn parse_pigment_body(p: &mut Parser, base: Pigment) -> PResult<Pigment> {
    let _nesting = NestGuard::enter(p)?;
    let start = eat_ident(p, |v| match v {
        Value::Pigment(pg) => Some((**pg).clone()),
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
    parse_modifiers(p, &mut w, Kind::Pigment, span)?;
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
    let n = parse_normal_body(p, base)?;
    close(p, "normal")?;
    Ok(n)
}

/// The inside of a normal, also the body of a `normal_map` entry.
pub(super) fn parse_normal_body(p: &mut Parser, base: Option<Normal>) -> PResult<Option<Normal>> {
    let _nesting = NestGuard::enter(p)?;
    let start = eat_ident(p, |v| match v {
        Value::Normal(n) => Some((**n).clone()),
        _ => None,
    })?;
    let span = p.peek()?.span;
    let mut w = Work::from_normal(start.or(base));
    parse_pattern_type(p, &mut w, Kind::Normal)?;
    comma(p)?;
    w.amount = allow_float(p, w.amount)?;
    parse_modifiers(p, &mut w, Kind::Normal, span)?;
    Ok(w.into_normal())
}

/// The pattern of a patterned texture (`texture { checker texture{…} texture{…} }`,
/// `texture { bozo texture_map {…} }`) when a pattern keyword is next; `None` otherwise.
pub(super) fn parse_texture_pattern(p: &mut Parser) -> PResult<Option<TexturePattern>> {
    let span = p.peek()?.span;
    let mut w = Work::from_normal(None);
    parse_pattern_type(p, &mut w, Kind::Texture)?;
    if w.pattern.is_none() {
        return Ok(None);
    }
    parse_modifiers(p, &mut w, Kind::Texture, span)?;
    if w.textures.is_empty() && w.texture_map.is_empty() && !w.is_unsupported() {
        return Err(p.error("Patterned texture must have texture_map.", span));
    }
    Ok(w.into_texture_pattern())
}

/// The pattern keyword or colour, which must come first.
fn parse_pattern_type(p: &mut Parser, w: &mut Work, kind: Kind) -> PResult<()> {
    let span = p.peek()?.span;
    if starts_colour(p)? {
        if kind != Kind::Pigment {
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
    if kw == "uv_mapping" {
        p.next()?;
        return parse_uv_mapped(p, w, kind);
    }
    let (in_pigment, in_normal) = (kind == Kind::Pigment, kind == Kind::Normal);
    if let Some(image) = super::image::parse_image_keyword(p, kw, in_pigment, in_normal)? {
        if let Pattern::BumpMap(m) = &image {
            w.amount = m.bump_size.unwrap_or(w.amount);
        }
        w.pattern = Some(image);
        return Ok(());
    }
    let Some(start) = parse_pattern_keyword(p, kw, &w.pattern, kind == Kind::Normal)? else {
        return Ok(());
    };
    w.pattern = Some(start.pattern);
    if start.no_frequency {
        w.modifiers.frequency = 0.0;
    }
    if let Some(wave) = start.wave {
        w.modifiers.wave = wave;
    }
    if start.needs_turbulence {
        turbulence(&mut w.modifiers);
    }
    match (start.list, kind) {
        (Some(defaults), Kind::Texture) => w.textures = parse_texture_list(p, defaults.len())?,
        (Some(defaults), Kind::Normal) => w.normal_map = parse_normal_list(p, defaults.len())?,
        (Some(defaults), Kind::Pigment) => w.list = parse_blend_list(p, defaults)?,
        (None, _) => {}
    }
    if start.close_after_list {
        close(p, "object")?;
    }
    Ok(())
}

/// `uv_mapping`: the rest of the block is the one item looked up at the surface's
/// (u, v, 0), parsed from the default pigment, normal or texture (POV-Ray's
/// `Parse_Item_Into_Blend_List`); the outer block keeps nothing else.
fn parse_uv_mapped(p: &mut Parser, w: &mut Work, kind: Kind) -> PResult<()> {
    w.pattern = Some(Pattern::UvMapping);
    let defaults = super::default_texture(p);
    match kind {
        Kind::Pigment => {
            let inner = parse_pigment_body(p, defaults.pigment)?;
            w.list = vec![PigmentEntry::Pigment(Box::new(inner))];
            w.map.clear();
        }
        Kind::Normal => {
            let inner = parse_normal_body(p, defaults.normal)?.unwrap_or_default();
            w.normal_map = NormalMap::Normals(vec![(0.0, inner)]);
        }
        Kind::Texture => w.textures = vec![super::parse_texture_body(p)?],
    }
    Ok(())
}

/// `checker texture {…} texture {…}` etc.; missing entries are the default texture.
fn parse_texture_list(p: &mut Parser, count: usize) -> PResult<Vec<Vec<Texture>>> {
    let mut list = Vec::new();
    while list.len() < count && p.eat_keyword("texture")? {
        list.push(super::parse_texture(p)?);
        comma(p)?;
    }
    while list.len() < count {
        list.push(vec![super::default_texture(p)]);
    }
    Ok(list)
}

/// `checker A, B` etc.: colours or `pigment {…}` items, missing ones from `defaults`.
fn parse_blend_list(p: &mut Parser, defaults: &[Colour]) -> PResult<Vec<PigmentEntry>> {
    let mut list = Vec::new();
    while list.len() < defaults.len() {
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
    list.extend(
        defaults[list.len()..]
            .iter()
            .map(|&c| PigmentEntry::Colour(c)),
    );
    Ok(list)
}

/// `checker normal {…} normal {…}` etc.: POV-Ray keeps them as a normal map whose entry
/// values are the cell indices 0, 1, 2 …; missing entries are flat.
fn parse_normal_list(p: &mut Parser, count: usize) -> PResult<NormalMap> {
    let mut list = Vec::new();
    while list.len() < count && p.eat_keyword("normal")? {
        let base = super::default_texture(p).normal;
        let flat = Normal {
            amount: 0.0,
            ..Normal::default()
        };
        list.push(parse_normal(p, base)?.unwrap_or(flat));
        comma(p)?;
    }
    if list.is_empty() {
        return Ok(NormalMap::None);
    }
    while list.len() < count {
        list.push(Normal {
            amount: 0.0,
            ..Normal::default()
        });
    }
    let entries = list.into_iter().enumerate().map(|(i, n)| (i as f64, n));
    Ok(NormalMap::Normals(entries.collect()))
}

/// All modifiers up to the closing brace, then POV-Ray's end-of-pattern checks.
fn parse_modifiers(p: &mut Parser, w: &mut Work, kind: Kind, span: Span) -> PResult<()> {
    while parse_modifier(p, w, kind)? {}
    if let Some(Pattern::Pavement(pv)) = &mut w.pattern {
        finish_pavement(p, pv, span)?;
    }
    Ok(())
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
    let typed = !w.is_unsupported();
    if let Some(pattern) = w.pattern.as_mut().filter(|_| typed) {
        if parse_pattern_option(p, pattern, kw)? {
            return Ok(true);
        }
    }
    parse_other_modifier(p, w, kind, kw, tok.span)
}

/// Modifiers that are neither wave, turbulence, map nor a pattern's own option.
fn parse_other_modifier(
    p: &mut Parser,
    w: &mut Work,
    kind: Kind,
    kw: &str,
    span: Span,
) -> PResult<bool> {
    match kw {
        "warp" => {
            p.next()?;
            let warp = parse_warp(p)?;
            w.push_warp(warp);
        }
        "density_map" => {
            p.next()?;
            w.map = super::media::parse_density_map(p)?;
        }
        "quick_color" | "quick_colour" => {
            p.next()?;
            p.parse_colour()?;
        }
        "bump_size" if kind == Kind::Normal => {
            p.next()?;
            w.amount = p.parse_float()?;
        }
        "accuracy" => {
            p.next()?;
            if kind != Kind::Normal {
                return Err(p.error("accuracy can only be used with normal patterns.", span));
            }
            w.accuracy = p.parse_float()?;
        }
        "noise_generator" => {
            p.next()?;
            let g = p.parse_float()? as i64;
            if !(0..=3).contains(&g) {
                return Err(p.error("Value for noise_generator must be 0, 1, 2, or 3.", span));
            }
            w.modifiers.noise_generator = g as u32;
        }
        "no_bump_scale" => {
            p.next()?;
            w.no_bump_scale = true;
        }
        _ if w.is_unsupported() => skip_item(p, "pigment")?,
        _ => return Ok(false),
    }
    Ok(true)
}

/// `color_map`, `pigment_map`, `normal_map`, `slope_map` or `texture_map`, with
/// POV-Ray's checks of where they may go.
fn parse_map(p: &mut Parser, w: &mut Work, kind: Kind, kw: &str, span: Span) -> PResult<bool> {
    let (for_kind, place) = match kw {
        "color_map" | "colour_map" | "pigment_map" => (Kind::Pigment, "pigment"),
        "normal_map" | "slope_map" => (Kind::Normal, "normal"),
        "texture_map" => (Kind::Texture, "texture"),
        _ => return Ok(false),
    };
    if for_kind != kind {
        let msg = format!("Keyword '{kw}' can only be used in a {place} statement.");
        return Err(p.error(msg, span));
    }
    if let Some(msg) = map_refused(w, kw) {
        return Err(p.error(msg, span));
    }
    p.next()?;
    match kw {
        "pigment_map" => w.map = maps::parse_pigment_map(p)?,
        "normal_map" => w.normal_map = NormalMap::Normals(maps::parse_normal_map(p)?),
        "slope_map" => w.normal_map = NormalMap::Slopes(maps::parse_slope_map(p)?),
        "texture_map" => w.texture_map = maps::parse_texture_map(p)?,
        _ => w.map = maps::parse_colour_map(p)?,
    }
    Ok(true)
}

/// POV-Ray's message when the pattern cannot take map `kw`: patterns that pick from a
/// list (or a solid colour) take none; `average` takes a `pigment_map` or `normal_map`
/// only; facets takes no `normal_map`.
fn map_refused(w: &Work, kw: &str) -> Option<&'static str> {
    const LISTED: &[&str] = &["image_map", "bump_map"];
    let listed = match &w.pattern {
        Some(
            Pattern::Checker
            | Pattern::Object(_)
            | Pattern::Hexagon
            | Pattern::Brick { .. }
            | Pattern::Square
            | Pattern::Triangular
            | Pattern::Cubic,
        ) => true,
        Some(Pattern::Solid(_)) => w.solid_here,
        Some(Pattern::ImageMap(_) | Pattern::BumpMap(_)) => true,
        Some(Pattern::Facets { .. }) => kw == "normal_map",
        Some(Pattern::Average) => matches!(kw, "color_map" | "colour_map" | "slope_map"),
        Some(Pattern::Unsupported { keyword, .. }) => LISTED.contains(&keyword.as_str()),
        _ => false,
    };
    listed.then_some(match kw {
        "pigment_map" => "Keyword 'pigment_map' cannot be used with this pigment type.",
        "normal_map" => "Keyword 'normal_map' cannot be used with this normal type.",
        "texture_map" => "Keyword 'texture_map' cannot be used with this pattern type.",
        "slope_map" => "Keyword 'slope_map' cannot be used with this normal type.",
        _ => "Cannot use color_map with this pattern type.",
    })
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
            let current = match m.wave {
                Wave::Poly(e) => e,
                _ => 1.0,
            };
            m.wave = Wave::Poly(allow_float(p, current)?);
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
        "octaves" => turbulence(m).octaves = clamp_octaves(v),
        "omega" => turbulence(m).omega = v,
        _ => turbulence(m).lambda = v,
    }
    Ok(())
}

/// POV-Ray's `Check_Turb`: the classic turbulence, created with its defaults when missing.
fn turbulence(m: &mut PatternModifiers) -> &mut Turbulence {
    m.turbulence.get_or_insert_with(default_turbulence)
}
