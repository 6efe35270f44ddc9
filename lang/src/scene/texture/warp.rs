//! `warp { … }` blocks of patterns: turbulence, repeat, black_hole, cylindrical, spherical,
//! toroidal, planar and cubic warps, with POV-Ray's defaults and parameter checks
//! (parstxtr.cpp `Parse_Warp`, `Check_BH_Parameters`).

use super::super::tokens::{close, comma, open, starts_expression};
use crate::ast::{BlackHole, MappingWarp, Turbulence, Warp};
use crate::math::Vec3;
use crate::parser::{PResult, Parser};
use crate::source::Span;

/// `warp { … }` (keyword consumed).
pub fn parse_warp(p: &mut Parser) -> PResult<Warp> {
    open(p, "warp")?;
    let span = p.peek()?.span;
    let warp = if p.eat_keyword("turbulence")? {
        Warp::Turbulence(parse_turbulence_warp(p)?)
    } else if p.eat_keyword("repeat")? {
        parse_repeat(p, span)?
    } else if p.eat_keyword("black_hole")? {
        Warp::BlackHole(parse_black_hole(p)?)
    } else if p.eat_keyword("cylindrical")? {
        parse_mapping(p, MappingWarp::Cylindrical)?
    } else if p.eat_keyword("spherical")? {
        parse_mapping(p, MappingWarp::Spherical)?
    } else if p.eat_keyword("toroidal")? {
        parse_mapping(p, MappingWarp::Toroidal)?
    } else if p.eat_keyword("planar")? {
        parse_planar(p)?
    } else if p.eat_keyword("cubic")? {
        Warp::Cubic
    } else {
        return Err(super::super::tokens::expected(p, "warp type")?);
    };
    close(p, "warp")?;
    Ok(warp)
}

/// POV-Ray's turbulence defaults.
pub fn default_turbulence() -> Turbulence {
    Turbulence {
        amount: Vec3::ZERO,
        octaves: 6,
        omega: 0.5,
        lambda: 2.0,
    }
}

/// Octaves are clamped to 1..=10 (POV-Ray avoids domain errors that way).
pub fn clamp_octaves(v: f64) -> u32 {
    v.clamp(1.0, 10.0) as u32
}

fn parse_turbulence_warp(p: &mut Parser) -> PResult<Turbulence> {
    let mut t = Turbulence {
        amount: p.parse_vector()?,
        ..default_turbulence()
    };
    loop {
        if p.eat_keyword("octaves")? {
            t.octaves = clamp_octaves(p.parse_float()?);
        } else if p.eat_keyword("omega")? {
            t.omega = p.parse_float()?;
        } else if p.eat_keyword("lambda")? {
            t.lambda = p.parse_float()?;
        } else {
            return Ok(t);
        }
    }
}

fn parse_repeat(p: &mut Parser, span: Span) -> PResult<Warp> {
    let v = p.parse_vector()?;
    let axes: Vec<usize> = (0..3).filter(|&i| v[i] != 0.0).collect();
    let axis = match axes[..] {
        [a] => a,
        [] => return Err(p.error("No axis specified in repeat.", span)),
        _ => return Err(p.error("Can only repeat along 1 axis.", span)),
    };
    let (mut offset, mut flip) = (Vec3::ZERO, Vec3::splat(1.0));
    loop {
        if p.eat_keyword("offset")? {
            offset = p.parse_vector()?;
        } else if p.eat_keyword("flip")? {
            let f = p.parse_vector()?;
            let sign = |c: f64| if c != 0.0 { -1.0 } else { 1.0 };
            flip = Vec3::new(sign(f.x), sign(f.y), sign(f.z));
        } else {
            break;
        }
    }
    Ok(Warp::Repeat {
        axis,
        width: v[axis],
        offset,
        flip,
    })
}

fn parse_black_hole(p: &mut Parser) -> PResult<BlackHole> {
    let center = p.parse_vector()?;
    comma(p)?;
    let mut bh = BlackHole {
        center,
        radius: p.parse_float()?,
        strength: 1.0,
        falloff: 2.0,
        inverse: false,
        kind: 0,
        repeat: None,
        uncertainty: None,
    };
    loop {
        let span = p.peek()?.span;
        if p.eat_keyword("strength")? {
            bh.strength = p.parse_float()?;
        } else if p.eat_keyword("falloff")? {
            bh.falloff = p.parse_float()?;
        } else if p.eat_keyword("inverse")? {
            bh.inverse = true;
        } else if p.eat_keyword("type")? {
            bh.kind = p.parse_float()? as i32;
        } else if p.eat_keyword("repeat")? {
            bh.repeat = Some(p.parse_vector()?);
            check_black_hole(p, &mut bh, span);
        } else if p.eat_keyword("turbulence")? {
            bh.uncertainty = Some(p.parse_vector()?);
            check_black_hole(p, &mut bh, span);
        } else {
            return Ok(bh);
        }
    }
}

/// POV-Ray's `Check_BH_Parameters`: with a repeat, each repeating axis keeps the hole
/// inside its cell (centre at least one radius in, cell at least centre + radius +
/// uncertainty wide); a cell narrower than 1e-10 stops repeating along that axis.
fn check_black_hole(p: &mut Parser, bh: &mut BlackHole, span: Span) {
    let Some(mut repeat) = bh.repeat else {
        return;
    };
    let uncertainty = bh.uncertainty.unwrap_or(Vec3::ZERO);
    let mut center = bh.center.to_array();
    let mut cell = repeat.to_array();
    for (i, name) in ["X", "Y", "Z"].iter().enumerate() {
        if cell[i] <= 0.0 {
            continue;
        }
        center[i] = center[i].max(bh.radius);
        let min = center[i] + bh.radius + uncertainty[i];
        if cell[i] < min {
            cell[i] = min;
            p.warn(
                format!("Black Hole repeat vector {name} too small ; increased to {min}"),
                span,
            );
        }
        if cell[i] < 1e-10 {
            p.warn(
                format!("Black Hole repeat vector {name} is less than 0.000000 ; ignored"),
                span,
            );
            cell[i] = 0.0;
        }
    }
    repeat = Vec3::from_array(cell);
    bh.center = Vec3::from_array(center);
    bh.repeat = Some(repeat);
}

fn parse_mapping(p: &mut Parser, kind: MappingWarp) -> PResult<Warp> {
    let (mut orientation, mut dist_exp, mut major_radius) = (Vec3::Z, 0.0, 1.0);
    loop {
        if p.eat_keyword("orientation")? {
            orientation = p.parse_vector()?.normalize();
        } else if p.eat_keyword("dist_exp")? {
            dist_exp = p.parse_float()?;
        } else if kind == MappingWarp::Toroidal && p.eat_keyword("major_radius")? {
            major_radius = p.parse_float()?;
        } else {
            break;
        }
    }
    Ok(Warp::Mapping {
        kind,
        orientation,
        dist_exp,
        major_radius,
    })
}

/// `planar [V, offset]`.
fn parse_planar(p: &mut Parser) -> PResult<Warp> {
    if !starts_expression(p)? {
        return Ok(Warp::Planar {
            orientation: Vec3::Z,
            offset: 0.0,
        });
    }
    let orientation = p.parse_vector()?.normalize();
    comma(p)?;
    let offset = p.parse_float()?;
    Ok(Warp::Planar {
        orientation,
        offset,
    })
}
