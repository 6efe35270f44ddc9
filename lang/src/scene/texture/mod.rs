//! Surface and volume appearance: `texture { … }` (plain and layered), `material`,
//! `interior`, and the default texture every statement starts from. Pigments and normals
//! live in `pigment`, finishes in `finish`.

pub(super) mod finish;
pub(crate) mod image;
mod maps;
pub(super) mod media;
mod pattern;
#[cfg(test)]
mod pattern_tests;
pub(super) mod pigment;
mod slope;
pub(super) mod warp;

use super::tokens::{close, eat_ident, open, peek_keyword, NestGuard};
use super::transform::parse_transform_item;
use crate::ast::{Interior, Material, Pattern, PatternModifiers, Texture, TexturePattern};
use crate::math::Transform;
use crate::parser::{PResult, Parser, Value};

/// The texture every `texture {}` (and every untextured object) starts from: the
/// interpreter's current `#default` texture.
pub fn default_texture(p: &Parser) -> Texture {
    p.defaults.clone()
}

/// Applies `t` to every layer's pattern transforms (`Transform_Textures`). Pigments inside
/// lists and maps are looked up at their parent's texture-space point, so they keep theirs.
pub fn transform_textures(layers: &mut [Texture], t: &Transform) {
    for layer in layers {
        layer.pigment.transform = layer.pigment.transform.then(t);
        if let Some(n) = &mut layer.normal {
            n.transform = n.transform.then(t);
        }
        if let Some(tp) = &mut layer.pattern {
            tp.transform = tp.transform.then(t);
        }
    }
}

/// `Link_Textures`: `new` (top first) goes on top of `old`.
pub fn link_textures(old: &mut Vec<Texture>, mut new: Vec<Texture>) {
    new.append(old);
    *old = new;
}

/// `texture { … }` (the keyword consumed): the layers it defines, top first.
pub fn parse_texture(p: &mut Parser) -> PResult<Vec<Texture>> {
    open(p, "texture")?;
    let layers = parse_texture_body(p)?;
    close(p, "texture")?;
    Ok(layers)
}

/// The inside of a texture, also the body of a `texture_map` entry.
pub(super) fn parse_texture_body(p: &mut Parser) -> PResult<Vec<Texture>> {
    let _nesting = NestGuard::enter(p)?;
    let (mut layers, mut modified) = match eat_ident(p, as_texture)? {
        Some(t) => (t, true),
        None => (vec![default_texture(p)], false),
    };
    modified |= parse_pnf_idents(p, &mut layers[0])?;
    let mut no_bump_scale = false;
    while parse_texture_item(p, &mut layers, &mut no_bump_scale)? {
        modified = true;
    }
    if no_bump_scale {
        pigment::mark_no_bump_scale(&mut layers);
    }
    if modified {
        return Ok(layers);
    }
    if let Some(tp) = pigment::parse_texture_pattern(p)? {
        layers[0].pattern = Some(Box::new(tp));
    } else if p.peek_is_keyword("tiles")? {
        layers[0].pattern = Some(Box::new(parse_tiles(p)?));
        while let Some(t) = parse_transform_item(p)? {
            transform_textures(&mut layers, &t);
        }
    } else if p.peek_is_keyword("material_map")? {
        let (pattern, list) = image::parse_material_map(p)?;
        layers[0].pattern = Some(Box::new(TexturePattern {
            pattern,
            list,
            map: Vec::new(),
            modifiers: PatternModifiers::default(),
            transform: Transform::IDENTITY,
        }));
        while let Some(t) = parse_transform_item(p)? {
            transform_textures(&mut layers, &t);
        }
    }
    Ok(layers)
}

/// `tiles { texture {…}… tile2 texture {…}… }` (keyword next): POV-Ray's old spelling of
/// a checker of two textures. The first tile is the checker's second entry, as POV-Ray
/// keeps it for compatibility.
fn parse_tiles(p: &mut Parser) -> PResult<TexturePattern> {
    let span = p.next()?.span;
    open(p, "tiles")?;
    let mut tiles = [Vec::new(), Vec::new()];
    for (i, tile) in [1, 0].into_iter().enumerate() {
        if i == 1 {
            p.expect_keyword("tile2")?;
        }
        while p.eat_keyword("texture")? {
            let layers = parse_texture(p)?;
            link_textures(&mut tiles[tile], layers);
        }
    }
    close(p, "tiles")?;
    if tiles[1].is_empty() {
        return Err(p.error("First texture missing from tiles", span));
    }
    Ok(TexturePattern {
        pattern: Pattern::Checker,
        list: tiles.into(),
        map: Vec::new(),
        modifiers: PatternModifiers::default(),
        transform: Transform::IDENTITY,
    })
}

fn as_texture(v: &Value) -> Option<Vec<Texture>> {
    match v {
        Value::Texture(t) if !t.is_empty() => Some(t.clone()),
        _ => None,
    }
}

/// `texture { PigmentIdent NormalIdent FinishIdent … }`, the old shorthand.
fn parse_pnf_idents(p: &mut Parser, layer: &mut Texture) -> PResult<bool> {
    let mut any = false;
    loop {
        let Some(v) = eat_ident(p, |v| match v {
            Value::Pigment(_) | Value::Normal(_) | Value::Finish(_) => Some(v.clone()),
            _ => None,
        })?
        else {
            return Ok(any);
        };
        match v {
            Value::Pigment(pg) => layer.pigment = *pg,
            Value::Normal(n) => layer.normal = Some(*n),
            Value::Finish(f) => layer.finish = *f,
            _ => {}
        }
        any = true;
    }
}

/// `pigment`, `normal`, `finish` or a transform inside `texture {}`; they modify the top
/// layer, transforms move every layer.
fn parse_texture_item(
    p: &mut Parser,
    layers: &mut [Texture],
    no_bump_scale: &mut bool,
) -> PResult<bool> {
    if let Some(t) = parse_transform_item(p)? {
        transform_textures(layers, &t);
        return Ok(true);
    }
    if p.eat_keyword("no_bump_scale")? {
        *no_bump_scale = true;
        return Ok(true);
    }
    parse_pnf_block(p, &mut layers[0])
}

/// `pigment {…}`, `normal {…}` or `finish {…}` modifying `layer`, if one is next.
pub fn parse_pnf_block(p: &mut Parser, layer: &mut Texture) -> PResult<bool> {
    match peek_keyword(p)? {
        Some("pigment") => {
            p.next()?;
            layer.pigment = pigment::parse_pigment(p, layer.pigment.clone())?;
        }
        Some("normal") => {
            p.next()?;
            let base = layer.normal.clone().or_else(|| default_texture(p).normal);
            layer.normal = pigment::parse_normal(p, base)?;
        }
        Some("finish") => {
            p.next()?;
            finish::parse_finish(p, &mut layer.finish)?;
        }
        _ => return Ok(false),
    }
    Ok(true)
}

/// `interior { [Ident] … }` (the keyword consumed), modifying `interior`.
pub fn parse_interior(p: &mut Parser, interior: &mut Interior) -> PResult<()> {
    open(p, "interior")?;
    if let Some(i) = eat_ident(p, |v| match v {
        Value::Interior(i) => Some(**i),
        _ => None,
    })? {
        *interior = i;
    }
    while let Some(kw) = peek_keyword(p)? {
        let span = p.peek()?.span;
        match kw {
            "ior" | "dispersion" | "caustics" | "fade_distance" | "fade_power" | "refraction"
            | "dispersion_samples" => {
                p.next()?;
                let v = p.parse_float()?;
                set_interior_float(p, interior, kw, v, span)?;
            }
            "fade_colour" | "fade_color" => {
                p.next()?;
                interior.fade_colour = p.parse_rgb_colour()?;
            }
            "media" => {
                p.next()?;
                media::add_interior_media(p, &mut interior.media, span)?;
            }
            _ => break,
        }
    }
    close(p, "interior")
}

fn set_interior_float(
    p: &mut Parser,
    interior: &mut Interior,
    kw: &str,
    v: f64,
    span: crate::source::Span,
) -> PResult<()> {
    match kw {
        "ior" => interior.ior = v,
        "dispersion" => interior.dispersion = v,
        "caustics" => interior.caustics = v,
        "fade_distance" => interior.fade_distance = v,
        "fade_power" => interior.fade_power = v,
        "refraction" => {
            p.warn(
                "Refraction value unnecessary to turn on refraction. To attenuate, the fade_power \
                 and fade_distance keywords should be specified in 'interior{...}' statement.",
                span,
            );
            interior.refraction = v;
        }
        _ => {
            if v < 2.0 {
                return Err(p.error("Dispersion samples minimum is 2.", span));
            }
            interior.dispersion_samples = v as u32;
        }
    }
    Ok(())
}

/// What `material { … }` acts on: an object's textures and interior.
pub struct MaterialTarget<'a> {
    pub texture: &'a mut Vec<Texture>,
    pub interior_texture: &'a mut Option<Vec<Texture>>,
    pub interior: &'a mut Interior,
}

/// `material { [Ident] texture{…} interior_texture{…} interior{…} transforms }` (keyword
/// consumed).
pub fn parse_material(p: &mut Parser, m: MaterialTarget) -> PResult<()> {
    open(p, "material")?;
    let declared = eat_ident(p, |v| match v {
        Value::Material(m) => Some((**m).clone()),
        _ => None,
    })?;
    if let Some(id) = declared {
        link_textures(m.texture, id.texture);
        if let Some(it) = id.interior_texture {
            link_textures(m.interior_texture.get_or_insert_with(Vec::new), it);
        }
        *m.interior = id.interior;
    }
    loop {
        if let Some(t) = parse_transform_item(p)? {
            transform_textures(m.texture, &t);
            continue;
        }
        match peek_keyword(p)? {
            Some("texture") => {
                p.next()?;
                let layers = parse_texture(p)?;
                link_textures(m.texture, layers);
            }
            Some("interior_texture") => {
                p.next()?;
                let layers = parse_texture(p)?;
                link_textures(m.interior_texture.get_or_insert_with(Vec::new), layers);
            }
            Some("interior") => {
                p.next()?;
                parse_interior(p, m.interior)?;
            }
            _ => break,
        }
    }
    close(p, "material")
}

/// `#declare M = material { … }` (keyword consumed).
pub fn parse_declared_material(p: &mut Parser) -> PResult<Value> {
    let mut m = Material::default();
    let target = MaterialTarget {
        texture: &mut m.texture,
        interior_texture: &mut m.interior_texture,
        interior: &mut m.interior,
    };
    parse_material(p, target)?;
    Ok(Value::Material(Box::new(m)))
}

/// A layered texture for `#declare T = texture{…} texture{…}` (keyword consumed): each
/// further `texture` goes on top.
pub fn parse_declared_texture(p: &mut Parser) -> PResult<Vec<Texture>> {
    let mut layers = parse_texture(p)?;
    while p.eat_keyword_before_directives("texture")? {
        let top = parse_texture(p)?;
        link_textures(&mut layers, top);
    }
    Ok(layers)
}

#[cfg(test)]
mod tests {
    use crate::ast::{Normal, NormalMap, Pattern, Texture};

    fn layers(src: &str) -> Vec<Texture> {
        super::super::test_scene(src).objects[0].texture.clone()
    }

    fn colours(t: &[Texture]) -> Vec<(f64, f64, f64)> {
        t.iter()
            .map(|l| match &l.pigment.pattern {
                Pattern::Solid(c) => (c.r, c.g, c.b),
                _ => panic!("not solid"),
            })
            .collect()
    }

    #[test]
    fn declared_layers_stop_before_the_next_directive() {
        let t = layers(
            "#declare T = texture { pigment { rgb 1 } } texture { pigment { rgb x } }\n\
             #declare U = texture { T }\n\
             sphere { 0, 1 texture { U } texture { pigment { rgb y } } }",
        );
        assert_eq!(
            colours(&t),
            [(0.0, 1.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 1.0)]
        );
    }

    #[test]
    fn no_bump_scale_reaches_the_top_normal_and_its_map_entries() {
        let t = layers(
            "sphere { 0, 1 texture { no_bump_scale normal { gradient x normal_map { \
             [0 bumps] [1 dents] } } } }",
        );
        let flagged = |n: &Normal| n.no_bump_scale;
        let top = t[0].normal.as_ref().unwrap();
        let NormalMap::Normals(entries) = &top.map else {
            panic!("no normal_map: {:?}", top.map);
        };
        assert!(flagged(top) && entries.iter().all(|(_, e)| flagged(e)));
        let t = layers("sphere { 0, 1 normal { bumps no_bump_scale } }");
        assert!(flagged(t[0].normal.as_ref().unwrap()));
        let t = layers("sphere { 0, 1 normal { bumps } }");
        assert!(!flagged(t[0].normal.as_ref().unwrap()));
    }

    #[test]
    fn object_pigment_and_finish_modify_the_top_layer() {
        let t = layers("sphere { 0, 1 texture { pigment { rgb x } } finish { phong 1 } }");
        assert_eq!(t.len(), 1);
        assert_eq!(t[0].finish.phong, 1.0);
        let t = layers("#default { pigment { rgb z } }\nsphere { 0, 1 finish { phong 1 } }");
        assert_eq!(colours(&t), [(0.0, 0.0, 1.0)]);
    }

    #[test]
    fn material_links_textures_and_sets_the_interior() {
        let s = super::super::test_scene(
            "#declare M = material { texture { pigment { rgb x } } interior { ior 1.5 } }\n\
             sphere { 0, 1 material { M } }",
        );
        assert_eq!(colours(&s.objects[0].texture), [(1.0, 0.0, 0.0)]);
        assert_eq!(s.objects[0].interior.ior, 1.5);
    }

    #[test]
    fn a_declared_material_is_its_own_value_type() {
        let s = super::super::test_scene(
            "#declare M = material { texture { pigment { rgb x } } }\n\
             #declare N = material { M texture { pigment { rgb y } } }\n\
             sphere { 0, 1 material { N } }",
        );
        assert_eq!(
            colours(&s.objects[0].texture),
            [(0.0, 1.0, 0.0), (1.0, 0.0, 0.0)]
        );
        let out = crate::parse_str(
            "t.pov",
            "#declare M = material { texture { pigment { rgb x } } }\nobject { M }",
            &Default::default(),
        );
        assert!(out.scene.is_none());
        let msg = &out.diagnostics.last().expect("an error").message;
        assert!(msg.contains("material identifier"), "{msg}");
    }
}
