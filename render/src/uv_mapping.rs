//! `uv_mapping`: the surface coordinates POV-Ray gives each shape (`UVCoord`), at which
//! a uv-mapped object's textures, and block-level `uv_mapping` items, are looked up as
//! the point (u, v, 0); and which textures hold a block-level `uv_mapping` (a pigment,
//! normal or texture `{ uv_mapping … }`) and so need that point at every hit.
//!
//! Some coordinates depend on what only the intersection knows; the shape leaves it in
//! the hit's `uv` slot ([`crate::shapes::LocalHits::uv`]):
//! * mesh, bicubic_patch, parametric: the final (u, v);
//! * lathe: `segment + w`, w the spline parameter of the hit;
//! * sor: the segment index, or [`crate::shapes::sor::BASE`] / [`crate::shapes::sor::CAP`] for the closing discs.
//!
//! Shapes without coordinates of their own give the world point's (x, y), as POV-Ray's
//! default `UVCoord` does.

use crate::math::Vec3;
use crate::shapes::{Geometry, Hit};
use lang::ast::{self, NormalMap, Pattern, PigmentEntry};
use std::f64::consts::{PI, TAU};

/// POV-Ray's `EPSILON`: nearer the axis than this (squared), a point has longitude 0.
const EPSILON: f64 = 1e-10;

/// The texture point (u, v, 0) of `hit`.
pub fn uv_point(hit: &Hit) -> Vec3 {
    let leaf = hit.leaf;
    let p = hit.point;
    let local = leaf.transform.as_ref().map_or(p, |t| t.inv_point(p));
    let (u, v) = match &leaf.geom {
        Geometry::Sphere(s) => sphere(local - s.centre),
        Geometry::Box(b) => {
            let (d, size) = (local - b.min, b.max - b.min);
            cube(Vec3::new(d.x / size.x, d.y / size.y, d.z / size.z))
        }
        Geometry::Torus(t) => torus(local, t.major),
        Geometry::Ovus(o) => sphere(local - Vec3::new(0.0, o.top_radius() / 2.0, 0.0)),
        Geometry::Lathe(l) => (around(local), l.uv_v(hit.uv[0])),
        Geometry::Sor(s) => (around(local), s.uv_v(local, hit.uv[0])),
        Geometry::Mesh(_) | Geometry::BicubicPatch(_) | Geometry::Parametric(_) => {
            (hit.uv[0], hit.uv[1])
        }
        _ => (p.x, p.y),
    };
    Vec3::new(u, v, 0.0)
}

/// Whether a block-level `uv_mapping` appears anywhere in `layers`.
pub fn textures_use_uv(layers: &[ast::Texture]) -> bool {
    layers.iter().any(|t| {
        pigment_uses_uv(&t.pigment)
            || t.normal.as_ref().is_some_and(normal_uses_uv)
            || t.pattern.as_deref().is_some_and(|tp| {
                pattern_uses_uv(&tp.pattern)
                    || tp.list.iter().any(|l| textures_use_uv(l))
                    || tp.map.iter().any(|(_, l)| textures_use_uv(l))
            })
    })
}

fn pattern_uses_uv(p: &Pattern) -> bool {
    match p {
        Pattern::UvMapping => true,
        Pattern::PigmentPattern(pg) => pigment_uses_uv(pg),
        _ => false,
    }
}

fn pigment_uses_uv(pg: &ast::Pigment) -> bool {
    let entry = |e: &PigmentEntry| matches!(e, PigmentEntry::Pigment(p) if pigment_uses_uv(p));
    pattern_uses_uv(&pg.pattern)
        || pg.list.iter().any(entry)
        || pg.map.iter().any(|(_, e)| entry(e))
}

fn normal_uses_uv(n: &ast::Normal) -> bool {
    pattern_uses_uv(&n.pattern)
        || matches!(&n.map, NormalMap::Normals(m) if m.iter().any(|(_, n)| normal_uses_uv(n)))
}

/// Longitude from +x (turning towards +z) and latitude from the south pole, both 0..1.
fn sphere(d: Vec3) -> (f64, f64) {
    let len = d.length();
    if len == 0.0 {
        return (0.0, 0.0);
    }
    let (x, y, z) = (d.x / len, d.y / len, d.z / len);
    let phi = 0.5 + y.asin() / PI;
    let theta = if x * x + z * z > EPSILON {
        longitude(x, z)
    } else {
        0.0
    };
    (theta, phi)
}

/// The longitude of a point of a surface of revolution about y (0 on the axis).
fn around(p: Vec3) -> f64 {
    if p.x * p.x + p.z * p.z > EPSILON {
        longitude(p.x, p.z)
    } else {
        0.0
    }
}

/// The angle of (x, z), off the axis, from +x turning towards +z, as 0..1 (POV-Ray's
/// acos form, whose rounding differs from atan2's).
fn longitude(x: f64, z: f64) -> f64 {
    let ring = (x * x + z * z).sqrt();
    let t = if z == 0.0 {
        if x > 0.0 {
            0.0
        } else {
            PI
        }
    } else if z < 0.0 {
        TAU - (x / ring).acos()
    } else {
        (x / ring).acos()
    };
    t / TAU
}

/// POV-Ray's cube map of a box: the six faces laid out in a 4 × 3 cross, none mirrored
/// from outside. `p` is the point in the box normalised to [0, 1]³; the face is the
/// coordinate nearest a bound.
fn cube(p: Vec3) -> (f64, f64) {
    let c = p.to_array();
    let (axis, high) = (0..3)
        .flat_map(|i| [(i, false), (i, true)])
        .min_by(|&(i, hi), &(j, hj)| {
            let d = |k: usize, h: bool| if h { (1.0 - c[k]).abs() } else { c[k].abs() };
            d(i, hi).total_cmp(&d(j, hj))
        })
        .unwrap_or((2, false));
    let third = 1.0 / 3.0;
    match (axis, high) {
        (0, false) => (p.z / 4.0, third + p.y / 3.0),
        (0, true) => (3.0 / 4.0 - p.z / 4.0, third + p.y / 3.0),
        (1, false) => (1.0 / 4.0 + p.x / 4.0, p.z / 3.0),
        (1, true) => (1.0 / 4.0 + p.x / 4.0, 1.0 - p.z / 3.0),
        (2, false) => (1.0 - p.x / 4.0, third + p.y / 3.0),
        _ => (1.0 / 4.0 + p.x / 4.0, third + p.y / 3.0),
    }
}

/// Angle around the y axis (u) and around the tube (v), both 0..1.
fn torus(p: Vec3, major: f64) -> (f64, f64) {
    let u = 1.0 - (p.z.atan2(p.x) + PI) / TAU;
    let across = (p.x * p.x + p.z * p.z).sqrt() - major;
    let v = (p.y.atan2(across) + PI) / TAU;
    (u, v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_coordinates() {
        assert_eq!(sphere(Vec3::X), (0.0, 0.5));
        let (u, v) = sphere(Vec3::Z);
        assert!((u - 0.25).abs() < 1e-12 && (v - 0.5).abs() < 1e-12);
        assert!((sphere(-Vec3::Z).0 - 0.75).abs() < 1e-12);
        assert_eq!(sphere(Vec3::Y), (0.0, 1.0));
    }

    #[test]
    fn cube_faces_land_in_their_cross_cells() {
        // The -z face's centre is in the cell right of centre, the +y face's on top.
        let (u, v) = cube(Vec3::new(0.5, 0.5, 0.0));
        assert!((u - 0.875).abs() < 1e-12 && (v - 0.5).abs() < 1e-12);
        let (u, v) = cube(Vec3::new(0.5, 1.0, 0.5));
        assert!((u - 0.375).abs() < 1e-12 && (v - 5.0 / 6.0).abs() < 1e-12);
    }

    #[test]
    fn block_uv_mapping_is_found_however_deep() {
        let mut inner = ast::Pigment::solid(ast::Colour::WHITE);
        let mut t = crate::material::Material::default_texture();
        assert!(!textures_use_uv(&t));
        inner.pattern = Pattern::UvMapping;
        t[0].pigment.pattern = Pattern::Checker;
        t[0].pigment.list = vec![PigmentEntry::Pigment(Box::new(inner))];
        assert!(textures_use_uv(&t));
    }

    #[test]
    fn torus_coordinates() {
        let (u, v) = torus(Vec3::new(1.5, 0.0, 0.0), 1.0);
        assert!((u - 0.5).abs() < 1e-12 && (v - 0.5).abs() < 1e-12);
    }

    #[test]
    fn longitude_turns_from_x_towards_z() {
        assert_eq!(longitude(1.0, 0.0), 0.0);
        assert_eq!(longitude(-2.0, 0.0), 0.5);
        assert!((longitude(0.0, 3.0) - 0.25).abs() < 1e-12);
        assert!((longitude(0.0, -3.0) - 0.75).abs() < 1e-12);
        assert_eq!(around(Vec3::new(0.0, 5.0, 0.0)), 0.0);
    }
}
