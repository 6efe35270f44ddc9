//! `mesh { … }` and `mesh2 { … }`, read into a union of triangles and smooth triangles
//! (the AST has no mesh shape): per-triangle textures become the children's textures, the
//! mesh's own texture is inherited by the others. Dropped on the way, with one warning
//! each: `uv_vectors`/`uv_indices` (no UV mapping yet), `inside_vector` (a union of
//! triangles has no inside), and the second and third texture of a triangle.

use super::objects::{new_object, parse_object_mods};
use super::texture::parse_texture;
use super::tokens::{close, comma, eat_ident, expected, open, parse_int, starts_expression};
use crate::ast::{CsgOp, Object, Shape, Texture};
use crate::math::Vec3;
use crate::parser::{PResult, Parser, Value};
use crate::source::Span;

/// POV-Ray keeps mesh vertices and normals in single precision.
fn single(v: Vec3) -> Vec3 {
    Vec3::new(v.x as f32 as f64, v.y as f32 as f64, v.z as f32 as f64)
}

/// The triangle `a b c` of a mesh, smooth when it has normals that are not all equal, or
/// `None` when it is degenerate (POV-Ray never intersects those).
fn mesh_triangle(v: [Vec3; 3], n: Option<[Vec3; 3]>) -> Option<Shape> {
    let [a, b, c] = v.map(single);
    if (b - a).cross(c - a).length() == 0.0 {
        return None;
    }
    let equal = |n: &[Vec3; 3]| {
        let (d1, d2) = (n[0] - n[1], n[0] - n[2]);
        d1.dot(d1) <= 1e-10 && d2.dot(d2) <= 1e-10
    };
    Some(match n {
        Some(n) if !equal(&n) => {
            let [na, nb, nc] = n.map(|m| single(m).normalize());
            Shape::SmoothTriangle {
                a,
                na,
                b,
                nb,
                c,
                nc,
            }
        }
        _ => Shape::Triangle { a, b, c },
    })
}

fn child(shape: Shape, texture: Option<Texture>, span: Span) -> Object {
    let mut o = new_object(shape, span);
    o.texture.extend(texture);
    o
}

fn union(children: Vec<Object>, span: Span) -> Object {
    new_object(
        Shape::Csg {
            op: CsgOp::Union,
            children,
        },
        span,
    )
}

/// Mesh normals may not be zero: POV-Ray makes them <1,0,0> with one warning.
fn nonzero_normal(p: &mut Parser, n: Vec3, span: Span, mesh: &str) -> Vec3 {
    if n.abs().max_component() >= 1e-10 {
        return n;
    }
    let msg = format!("Normal vector in {mesh} cannot be zero - changing it to <1,0,0>.");
    p.warn(msg, span);
    Vec3::X
}

/// `mesh { triangle{…} smooth_triangle{…} … [inside_vector V] modifiers }` (keyword and
/// `{` consumed).
pub fn parse_mesh(p: &mut Parser, span: Span) -> PResult<Object> {
    let mut children = Vec::new();
    loop {
        let tspan = p.peek()?.span;
        if p.eat_keyword("triangle")? {
            children.extend(parse_mesh_face(p, false, tspan)?);
        } else if p.eat_keyword("smooth_triangle")? {
            children.extend(parse_mesh_face(p, true, tspan)?);
        } else if p.eat_keyword("inside_vector")? {
            p.parse_vector()?;
            p.warn(
                "'inside_vector' is not supported yet; the mesh has no inside.",
                tspan,
            );
        } else {
            break;
        }
    }
    let mut obj = union(children, span);
    parse_object_mods(p, &mut obj, "mesh")?;
    Ok(obj)
}

/// One `triangle { a, b, c … }` or `smooth_triangle { a, na, … }` inside a mesh, with its
/// optional `uv_vectors` and `texture { Ident }` / `texture_list { A B C }`.
fn parse_mesh_face(p: &mut Parser, smooth: bool, span: Span) -> PResult<Option<Object>> {
    let kw = if smooth {
        "smooth_triangle"
    } else {
        "triangle"
    };
    open(p, kw)?;
    let mut v = [Vec3::ZERO; 3];
    let mut n = [Vec3::ZERO; 3];
    for i in 0..3 {
        if i > 0 {
            comma(p)?;
        }
        v[i] = p.parse_vector()?;
        if smooth {
            comma(p)?;
            let at = p.peek()?.span;
            let raw = p.parse_vector()?;
            n[i] = nonzero_normal(p, raw, at, "mesh");
        }
    }
    if p.eat_keyword("uv_vectors")? {
        for i in 0..3 {
            if i > 0 {
                comma(p)?;
            }
            p.parse_vector()?;
        }
        p.warn("'uv_vectors' are not supported yet; ignored.", span);
    }
    let texture = parse_mesh_texture(p, span)?;
    close(p, kw)?;
    let shape = mesh_triangle(v, smooth.then_some(n));
    Ok(shape.map(|s| child(s, texture, span)))
}

fn as_texture(v: &Value) -> Option<Texture> {
    match v {
        Value::Texture(t) => t.first().cloned(),
        _ => None,
    }
}

/// `texture { TexIdent }` or `texture_list { A, B, C }` (only the first one is kept).
fn parse_mesh_texture(p: &mut Parser, span: Span) -> PResult<Option<Texture>> {
    let list = if p.eat_keyword("texture")? {
        false
    } else if p.eat_keyword("texture_list")? {
        true
    } else {
        return Ok(None);
    };
    let context = if list { "texture_list" } else { "texture" };
    open(p, context)?;
    let mut first = None;
    for i in 0..if list { 3 } else { 1 } {
        if i > 0 {
            comma(p)?;
        }
        let Some(t) = eat_ident(p, as_texture)? else {
            return Err(expected(p, "texture identifier")?);
        };
        first.get_or_insert(t);
    }
    if list {
        p.warn(
            "Interpolated 'texture_list' textures are not supported yet; the first is used.",
            span,
        );
    }
    close(p, context)?;
    Ok(first)
}

/// What `mesh2` has read before its faces.
#[derive(Default)]
struct Mesh2Data {
    vertices: Vec<Vec3>,
    normals: Vec<Vec3>,
    textures: Vec<Texture>,
    uv_count: usize,
}

/// `mesh2 { vertex_vectors{…} [normal_vectors{…}] [uv_vectors{…}] [texture_list{…}]
/// face_indices{…} [uv_indices{…}] [normal_indices{…}] [inside_vector V] modifiers }`
/// (keyword and `{` consumed).
pub fn parse_mesh2(p: &mut Parser, span: Span) -> PResult<Object> {
    let data = parse_mesh2_lists(p, span)?;
    p.expect_keyword("face_indices")?;
    let faces = parse_index_block(
        p,
        "face_indices",
        data.vertices.len(),
        Some(data.textures.len()),
    )?;
    let mut normal_idx = None;
    loop {
        let at = p.peek()?.span;
        if p.eat_keyword("uv_indices")? {
            parse_index_block(p, "uv_indices", data.uv_count.max(1), None)?;
            p.warn("'uv_indices' are not supported yet; ignored.", at);
        } else if p.eat_keyword("normal_indices")? {
            let idx = parse_index_block(p, "normal_indices", data.normals.len(), None)?;
            normal_idx = Some(idx.into_iter().map(|(i, _)| i).collect::<Vec<_>>());
        } else {
            break;
        }
    }
    if p.peek_is_keyword("inside_vector")? {
        let at = p.next()?.span;
        p.parse_vector()?;
        p.warn(
            "'inside_vector' is not supported yet; the mesh has no inside.",
            at,
        );
    }
    let same_count = data.normals.len() == data.vertices.len();
    let normal_idx = match normal_idx {
        Some(n) => n,
        None if same_count => faces.iter().map(|&(f, _)| f).collect(),
        None if data.normals.is_empty() => Vec::new(),
        None => return Err(p.error("Missing normal_indicies section in mesh2.", span)),
    };
    let mut children = Vec::with_capacity(faces.len());
    for (i, &(f, tex)) in faces.iter().enumerate() {
        let v = f.map(|k| data.vertices[k]);
        let n = normal_idx.get(i).map(|ni| ni.map(|k| data.normals[k]));
        if let Some(shape) = mesh_triangle(v, n) {
            children.push(child(shape, tex.map(|t| data.textures[t].clone()), span));
        }
    }
    let mut obj = union(children, span);
    parse_object_mods(p, &mut obj, "mesh2")?;
    Ok(obj)
}

/// The vertex, normal, uv and texture lists, in any order, before `face_indices`.
fn parse_mesh2_lists(p: &mut Parser, span: Span) -> PResult<Mesh2Data> {
    let mut d = Mesh2Data::default();
    loop {
        let at = p.peek()?.span;
        if p.eat_keyword("vertex_vectors")? {
            d.vertices = parse_vector_list(p, "vertex_vectors", |_, v| Ok(v))?;
            if d.vertices.is_empty() {
                return Err(p.error("No vertices in triangle mesh.", at));
            }
        } else if p.eat_keyword("normal_vectors")? {
            d.normals = parse_vector_list(p, "normal_vectors", |p, v| {
                Ok(nonzero_normal(p, v, at, "mesh2").normalize())
            })?;
        } else if p.eat_keyword("uv_vectors")? {
            d.uv_count = parse_vector_list(p, "uv_vectors", |_, v| Ok(v))?.len();
            p.warn("'uv_vectors' are not supported yet; ignored.", at);
        } else if p.eat_keyword("texture_list")? {
            d.textures = parse_texture_list(p)?;
        } else {
            break;
        }
    }
    if d.vertices.is_empty() {
        return Err(p.error("Vertex vectors not found in mesh2", span));
    }
    Ok(d)
}

/// `{ n, item, item, … }` with `n` vectors, each mapped by `f`.
fn parse_vector_list(
    p: &mut Parser,
    context: &str,
    f: impl Fn(&mut Parser, Vec3) -> PResult<Vec3>,
) -> PResult<Vec<Vec3>> {
    open(p, context)?;
    let n = parse_int(p)?.max(0) as usize;
    comma(p)?;
    let mut list = Vec::with_capacity(n.min(1 << 20));
    for _ in 0..n {
        let v = p.parse_vector()?;
        list.push(f(p, v)?);
        comma(p)?;
    }
    close(p, context)?;
    Ok(list)
}

/// `texture_list { n, texture{…}, … }`.
fn parse_texture_list(p: &mut Parser) -> PResult<Vec<Texture>> {
    open(p, "texture_list")?;
    let n = parse_int(p)?.max(0) as usize;
    comma(p)?;
    let mut list = Vec::with_capacity(n.min(1 << 16));
    for _ in 0..n {
        p.expect_keyword("texture")?;
        list.extend(parse_texture(p)?.into_iter().next());
        comma(p)?;
    }
    close(p, "texture_list")?;
    Ok(list)
}

/// `{ n, <a,b,c> [, t [, t2, t3]], … }`: indices below `limit`; faces (`textures` is the
/// length of the texture list) may carry texture indices, of which the first is kept.
fn parse_index_block(
    p: &mut Parser,
    context: &str,
    limit: usize,
    textures: Option<usize>,
) -> PResult<Vec<([usize; 3], Option<usize>)>> {
    let faces = textures.is_some();
    open(p, context)?;
    let span = p.peek()?.span;
    let n = parse_int(p)?.max(0) as usize;
    if faces && n == 0 {
        return Err(p.error("No triangles in triangle mesh.", span));
    }
    comma(p)?;
    let mut list = Vec::with_capacity(n.min(1 << 20));
    for _ in 0..n {
        let at = p.peek()?.span;
        let v = p.parse_vector()?;
        comma(p)?;
        let idx = [v.x, v.y, v.z].map(|c| c as i64);
        if idx.iter().any(|&i| i < 0 || i as usize >= limit) {
            return Err(p.error(format!("Mesh index out of range in '{context}'."), at));
        }
        let tex = match textures {
            Some(count) => parse_face_textures(p, count, at)?,
            None => None,
        };
        list.push((idx.map(|i| i as usize), tex));
    }
    close(p, context)?;
    Ok(list)
}

/// Up to three texture indices after a face.
fn parse_face_textures(p: &mut Parser, count: usize, at: Span) -> PResult<Option<usize>> {
    let mut first = None;
    for k in 0..3 {
        if !starts_expression(p)? || p.peek_is_punct("<")? {
            break;
        }
        let t = parse_int(p)?;
        comma(p)?;
        if t < 0 || t as usize >= count {
            return Err(p.error("Texture index out of range in mesh2.", at));
        }
        if k == 1 {
            p.warn(
                "Interpolated mesh2 textures are not supported yet; the first is used.",
                at,
            );
        }
        first.get_or_insert(t as usize);
    }
    Ok(first)
}
