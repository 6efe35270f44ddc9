//! The scene grammar: objects, textures, camera, lights and settings, built into the AST on
//! top of the interpreter's token API (`crate::parser::Parser`).
//!
//! CONTRACT (with the interpreter): the interpreter calls `parse_scene` for the top level and
//! `parse_declared_item` for the right-hand side of `#declare`/`#local` when it starts with a
//! scene keyword.
//!
//! Modules: `objects` (primitives and object modifiers), `csg` (CSG and tree operations),
//! `texture` (texture, pigment, normal, finish, interior, material), `camera`, `light`,
//! `transform`, `settings` (global_settings, background, sky_sphere), `illumination`
//! (radiosity, photons and subsurface blocks), `atmosphere` (fog, rainbow), `light_group`,
//! `post` (what POV-Ray
//! does when a top-level object is complete), `tokens` (shared token helpers).

mod atmosphere;
mod blob;
mod camera;
mod csg;
mod height_field;
mod illumination;
mod julia;
mod lathe;
mod light;
mod light_group;
mod mesh;
mod objects;
mod patches;
mod poly;
mod polygon;
mod post;
mod prism;
mod settings;
mod superellipsoid;
mod surfaces;
mod texture;
mod tokens;
mod transform;

use crate::ast::{Camera, Colour, GlobalSettings, Normal, Scene, Shape};
use crate::parser::{PResult, Parser, Value};
use tokens::{expected, parse_int, peek_keyword};

/// Parses top-level scene statements until end of input.
pub fn parse_scene(p: &mut Parser) -> PResult<Scene> {
    let mut scene = Scene {
        camera: Camera::default(),
        lights: Vec::new(),
        objects: Vec::new(),
        global: GlobalSettings::default(),
        background: Colour::rgbft(0.0, 0.0, 0.0, 0.0, 1.0),
        sky_sphere: None,
        atmosphere: Default::default(),
        language_version: 3.7,
        version_set: false,
    };
    let mut state = TopLevel::default();
    texture::media::reset_interior_media();
    let parsed = parse_statements(p, &mut scene, &mut state);
    scene.atmosphere.interior_media = texture::media::take_interior_media();
    parsed?;
    if scene.objects.is_empty() && scene.lights.is_empty() {
        let span = p.peek()?.span;
        p.warn("No objects in scene.", span);
    }
    scene.language_version = p.language_version();
    scene.version_set = p.version_set();
    // Each `#version` picks the noise generator until one is set explicitly: the
    // original one before 3.5, so the version in force at the end decides.
    if scene.version_set && !state.settings.noise_generator && scene.language_version < 3.5 {
        scene.global.noise_generator = 1;
    }
    Ok(scene)
}

fn parse_statements(p: &mut Parser, scene: &mut Scene, state: &mut TopLevel) -> PResult<()> {
    while parse_statement(p, scene, state)? {}
    Ok(())
}

/// What the top level remembers between statements.
#[derive(Default)]
struct TopLevel {
    had_camera: bool,
    settings: settings::SettingsSeen,
}

/// One top-level statement; `false` at end of input.
fn parse_statement(p: &mut Parser, scene: &mut Scene, state: &mut TopLevel) -> PResult<bool> {
    let tok = p.peek()?.clone();
    let span = tok.span;
    if tok.kind == crate::parser::TokenKind::Eof {
        return Ok(false);
    }
    match peek_keyword(p)? {
        Some("camera") => {
            p.next()?;
            if state.had_camera {
                p.warn(
                    "More than one camera in scene. Ignoring previous camera(s).",
                    span,
                );
            }
            state.had_camera = true;
            scene.camera = camera::parse_camera(p, span)?;
        }
        Some("global_settings") => {
            p.next()?;
            settings::parse_global_settings(p, &mut scene.global, &mut state.settings)?;
            if state.settings.noise_generator {
                p.noise_generator = Some(scene.global.noise_generator);
            }
        }
        Some("background") => {
            p.next()?;
            scene.background = settings::parse_background(p)?;
        }
        Some("max_trace_level") => {
            p.next()?;
            p.warn(
                "'max_trace_level' should be in global_settings block. Future versions may not \
                 support 'max_trace_level' outside global_settings.",
                span,
            );
            scene.global.max_trace_level = parse_int(p)?.clamp(1, 256) as u32;
        }
        Some("max_intersections") => {
            p.next()?;
            settings::parse_max_intersections(p, span)?;
        }
        Some("default") => {
            p.next()?;
            p.parse_default_body()?;
        }
        Some("sky_sphere") => {
            p.next()?;
            let sky = settings::parse_sky_sphere(p, span)?;
            if scene.sky_sphere.is_some() {
                p.warn("Only one sky-sphere allowed (last one will be used).", span);
            }
            scene.sky_sphere = Some(sky);
        }
        Some("fog") => {
            p.next()?;
            scene.atmosphere.fogs.push(atmosphere::parse_fog(p, span)?);
        }
        Some("rainbow") => {
            p.next()?;
            let bow = atmosphere::parse_rainbow(p, span)?;
            scene.atmosphere.rainbows.push(bow);
        }
        Some("media") => {
            p.next()?;
            let m = texture::media::parse_media(p, span)?;
            scene.atmosphere.media.push(m);
        }
        _ => {
            let Some(obj) = objects::parse_object(p)? else {
                return Err(expected(p, "object or directive")?);
            };
            post::add_top_level(p, obj, &mut scene.objects, &mut scene.lights);
        }
    }
    Ok(true)
}

/// The `{ … }` after `function { pattern` or `function { pigment`: a pigment started
/// afresh (not from the default texture), as POV-Ray's function parser does.
pub fn parse_function_pigment(p: &mut Parser) -> PResult<crate::ast::Pigment> {
    let base = crate::ast::Pigment::solid(crate::ast::Colour::BLACK);
    texture::pigment::parse_pigment(p, base)
}

/// Parses a scene item (`sphere {…}`, `texture {…}`, `pigment {…}`, `finish {…}`,
/// `camera {…}`, `light_source {…}`, `transform {…}`, `color_map {…}`, …) as a value, when
/// the next token starts one. Returns `None` (consuming nothing) otherwise.
pub fn parse_declared_item(p: &mut Parser) -> PResult<Option<Value>> {
    let Some(kw) = peek_keyword(p)? else {
        return Ok(None);
    };
    if objects::starts_object(p)? {
        let Some(obj) = objects::parse_object(p)? else {
            return Ok(None);
        };
        return Ok(Some(match obj.shape {
            Shape::Light(l) => Value::Light(l),
            _ => Value::Object(Box::new(obj)),
        }));
    }
    let span = p.peek()?.span;
    let value = match kw {
        "texture" => {
            p.next()?;
            Value::Texture(texture::parse_declared_texture(p)?)
        }
        "pigment" => {
            p.next()?;
            let base = texture::default_texture(p).pigment;
            Value::Pigment(Box::new(texture::pigment::parse_pigment(p, base)?))
        }
        "normal" => {
            p.next()?;
            let base = texture::default_texture(p).normal;
            let n = texture::pigment::parse_normal(p, base)?;
            Value::Normal(Box::new(n.unwrap_or_else(flat_normal)))
        }
        "finish" => {
            p.next()?;
            let mut f = texture::default_texture(p).finish;
            texture::finish::parse_finish(p, &mut f)?;
            Value::Finish(Box::new(f))
        }
        "interior" => {
            p.next()?;
            let mut i = crate::ast::Interior::default();
            texture::parse_interior(p, &mut i)?;
            Value::Interior(Box::new(i))
        }
        "camera" => {
            p.next()?;
            Value::Camera(Box::new(camera::parse_camera(p, span)?))
        }
        "transform" => {
            p.next()?;
            Value::Transform(Box::new(transform::parse_transform_block(p)?))
        }
        "color_map" | "colour_map" => {
            p.next()?;
            Value::ColourMap(texture::pigment::parse_colour_map(p)?)
        }
        "pigment_map" => {
            // Travels as a colour-map value: both are lists of pigment entries.
            p.next()?;
            Value::ColourMap(texture::pigment::parse_pigment_map(p)?)
        }
        "material" => {
            p.next()?;
            texture::parse_declared_material(p)?
        }
        "sky_sphere" => {
            p.next()?;
            Value::SkySphere(Box::new(settings::parse_sky_sphere(p, span)?))
        }
        "fog" => {
            p.next()?;
            Value::Fog(Box::new(atmosphere::parse_fog(p, span)?))
        }
        "rainbow" => {
            p.next()?;
            Value::Rainbow(Box::new(atmosphere::parse_rainbow(p, span)?))
        }
        "media" => {
            p.next()?;
            Value::Media(Box::new(texture::media::parse_media(p, span)?))
        }
        "density" => {
            p.next()?;
            Value::Density(Box::new(texture::media::parse_density(p)?))
        }
        _ => return Ok(None),
    };
    Ok(Some(value))
}

/// `normal {}` without a pattern: a constant pattern, i.e. no perturbation.
fn flat_normal() -> Normal {
    Normal {
        amount: 0.0,
        ..Normal::default()
    }
}

/// Parses `src` for unit tests, failing on any error.
#[cfg(test)]
pub(crate) fn test_scene(src: &str) -> Scene {
    let out = crate::parse_str("t.pov", src, &Default::default());
    match out.scene {
        Some(s) => s,
        None => panic!("{:?}", out.diagnostics.last().map(|d| &d.message)),
    }
}

/// The shape of the first object of `src`, for unit tests.
#[cfg(test)]
pub(crate) fn test_shape(src: &str) -> crate::ast::Shape {
    test_scene(src).objects[0].shape.clone()
}

/// The last diagnostic of `src`, which must fail to parse, for unit tests.
#[cfg(test)]
pub(crate) fn test_error(src: &str) -> String {
    let out = crate::parse_str("t.pov", src, &Default::default());
    assert!(out.scene.is_none(), "{src} parsed");
    out.diagnostics
        .last()
        .expect("a diagnostic")
        .message
        .clone()
}
