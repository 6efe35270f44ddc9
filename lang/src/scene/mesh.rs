//! `mesh { … }` and `mesh2 { … }`, read into [`ast::Mesh`]: shared vertex and normal
//! arrays with indexed faces, the faces' uv coordinates, and the per-face textures.
//! Dropped on the way, with one warning each: the second and third texture of a face.

use super::objects::{new_object, parse_object_mods};
use super::texture::parse_texture;
use super::tokens::{close, comma, eat_ident, expected, is_float_start, open, parse_int};
use crate::ast::{Mesh, MeshData, MeshFace, MeshUv, Object, Shape, Texture, NO_INDEX};
use crate::math::Vec3;
use crate::parser::{PResult, Parser, TokenKind, Value};
use crate::source::Span;
use std::collections::HashMap;
use std::rc::Rc;
use std::sync::Arc;

/// POV-Ray keeps mesh vertices and normals in single precision.
fn single(v: Vec3) -> Vec3 {
    Vec3::new(v.x as f32 as f64, v.y as f32 as f64, v.z as f32 as f64)
}

/// Three normals that are all the same make a flat face.
fn all_equal(n: [Vec3; 3]) -> bool {
    let (d1, d2) = (n[0] - n[1], n[0] - n[2]);
    d1.dot(d1) <= 1e-10 && d2.dot(d2) <= 1e-10
}

/// The mesh being read: its arrays, faces and textures.
#[derive(Default)]
struct MeshBuilder {
    data: MeshData,
    textures: Vec<Texture>,
    /// Texture identifiers already in `textures`, with the value they had (its `Debug`
    /// form), so that faces naming the same texture share one entry.
    named: HashMap<Rc<str>, (u32, String)>,
    inside_vector: Option<Vec3>,
    /// The faces' uv indices, one entry per face kept (POV-Ray's default is <0, 0>).
    uv: MeshUv,
    /// Whether any uv vector was given (else the mesh keeps none).
    has_uv: bool,
}

impl MeshBuilder {
    /// Adds a face over existing vertices (and normals), unless it is degenerate: POV-Ray
    /// never intersects those. `normals` are dropped when all three are equal.
    fn face(&mut self, vertices: [u32; 3], normals: Option<[u32; 3]>, texture: u32) {
        let [a, b, c] = vertices.map(|i| self.data.vertices[i as usize]);
        if (b - a).cross(c - a).length() == 0.0 {
            return;
        }
        let smooth = normals.filter(|n| !all_equal(n.map(|i| self.data.normals[i as usize])));
        self.data.faces.push(MeshFace {
            vertices,
            normals: smooth.unwrap_or([NO_INDEX; 3]),
            texture,
        });
    }

    fn vertex(&mut self, v: Vec3) -> u32 {
        self.data.vertices.push(single(v));
        self.data.vertices.len() as u32 - 1
    }

    /// `n` must not be zero.
    fn normal(&mut self, n: Vec3) -> u32 {
        self.data.normals.push(single(n).normalize());
        self.data.normals.len() as u32 - 1
    }

    /// The index of a texture named `name` (None: written out, never shared).
    fn texture(&mut self, name: Option<Rc<str>>, t: Texture) -> u32 {
        let next = self.textures.len() as u32;
        let Some(name) = name else {
            self.textures.push(t);
            return next;
        };
        let shown = format!("{t:?}");
        if let Some((i, seen)) = self.named.get(&name) {
            if *seen == shown {
                return *i;
            }
        }
        self.named.insert(name, (next, shown));
        self.textures.push(t);
        next
    }

    fn finish(self, p: &mut Parser, kw: &str, span: Span) -> PResult<Object> {
        let mesh = Mesh {
            data: Arc::new(self.data),
            textures: self.textures,
            inside_vector: self.inside_vector,
            uv: self.has_uv.then(|| Arc::new(self.uv)),
        };
        let mut obj = new_object(Shape::Mesh(Box::new(mesh)), span);
        parse_object_mods(p, &mut obj, kw)?;
        Ok(obj)
    }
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
    let mut mesh = MeshBuilder::default();
    loop {
        let tspan = p.peek()?.span;
        if p.eat_keyword("triangle")? {
            parse_mesh_face(p, &mut mesh, false, tspan)?;
        } else if p.eat_keyword("smooth_triangle")? {
            parse_mesh_face(p, &mut mesh, true, tspan)?;
        } else if p.eat_keyword("inside_vector")? {
            mesh.inside_vector = Some(p.parse_vector()?);
        } else {
            break;
        }
    }
    if mesh.data.faces.is_empty() && mesh.data.vertices.is_empty() {
        return Err(p.error("No triangles in triangle mesh.", span));
    }
    mesh.finish(p, "mesh", span)
}

/// One `triangle { a, b, c … }` or `smooth_triangle { a, na, … }` inside a mesh, with its
/// optional `uv_vectors` and `texture { Ident }` / `texture_list { A B C }`.
fn parse_mesh_face(
    p: &mut Parser,
    mesh: &mut MeshBuilder,
    smooth: bool,
    span: Span,
) -> PResult<()> {
    let kw = if smooth {
        "smooth_triangle"
    } else {
        "triangle"
    };
    open(p, kw)?;
    let mut v = [0; 3];
    let mut n = [0; 3];
    for i in 0..3 {
        if i > 0 {
            comma(p)?;
        }
        v[i] = mesh.vertex(p.parse_vector()?);
        if smooth {
            comma(p)?;
            let at = p.peek()?.span;
            let raw = p.parse_vector()?;
            n[i] = mesh.normal(nonzero_normal(p, raw, at, "mesh"));
        }
    }
    let uv = parse_triangle_uv(p)?;
    let texture = parse_mesh_texture(p, mesh, span)?;
    close(p, kw)?;
    let before = mesh.data.faces.len();
    mesh.face(v, smooth.then_some(n), texture);
    if mesh.data.faces.len() > before {
        mesh.has_uv |= uv.is_some();
        let first = mesh.uv.vectors.len() as u32;
        mesh.uv.vectors.extend(uv.unwrap_or_default());
        mesh.uv.faces.push([first, first + 1, first + 2]);
    }
    Ok(())
}

/// A mesh triangle's optional `uv_vectors A, B, C`.
fn parse_triangle_uv(p: &mut Parser) -> PResult<Option<[[f64; 2]; 3]>> {
    if !p.eat_keyword("uv_vectors")? {
        return Ok(None);
    }
    let mut uv = [[0.0; 2]; 3];
    for (i, item) in uv.iter_mut().enumerate() {
        if i > 0 {
            comma(p)?;
        }
        let v = p.parse_vector()?;
        *item = [v.x, v.y];
    }
    Ok(Some(uv))
}

fn as_texture(v: &Value) -> Option<Texture> {
    match v {
        Value::Texture(t) => t.first().cloned(),
        _ => None,
    }
}

/// A texture identifier, with its name when faces may share it (not an array element).
fn texture_ident(p: &mut Parser) -> PResult<Option<(Option<Rc<str>>, Texture)>> {
    let name = match &p.peek()?.kind {
        TokenKind::Ident(n) => Some(n.clone()),
        _ => None,
    };
    let shared = name.filter(|n| !matches!(p.ident_value(n), Some(Value::Array(_))));
    Ok(eat_ident(p, as_texture)?.map(|t| (shared, t)))
}

/// `texture { TexIdent }` or `texture_list { A, B, C }` (only the first one is kept): the
/// index of the face's texture, [`NO_INDEX`] when it has none.
fn parse_mesh_texture(p: &mut Parser, mesh: &mut MeshBuilder, span: Span) -> PResult<u32> {
    let list = if p.eat_keyword("texture")? {
        false
    } else if p.eat_keyword("texture_list")? {
        true
    } else {
        return Ok(NO_INDEX);
    };
    let context = if list { "texture_list" } else { "texture" };
    open(p, context)?;
    let mut first = None;
    for i in 0..if list { 3 } else { 1 } {
        if i > 0 {
            comma(p)?;
        }
        let Some((name, t)) = texture_ident(p)? else {
            return Err(expected(p, "texture identifier")?);
        };
        first.get_or_insert((name, t));
    }
    if list {
        p.warn(
            "Interpolated 'texture_list' textures are not supported yet; the first is used.",
            span,
        );
    }
    close(p, context)?;
    Ok(first.map_or(NO_INDEX, |(name, t)| mesh.texture(name, t)))
}

/// `mesh2 { vertex_vectors{…} [normal_vectors{…}] [uv_vectors{…}] [texture_list{…}]
/// face_indices{…} [uv_indices{…}] [normal_indices{…}] [inside_vector V] modifiers }`
/// (keyword and `{` consumed).
pub fn parse_mesh2(p: &mut Parser, span: Span) -> PResult<Object> {
    let mut mesh = MeshBuilder::default();
    let uv_count = parse_mesh2_lists(p, &mut mesh, span)?;
    p.expect_keyword("face_indices")?;
    let (vertices, textures) = (mesh.data.vertices.len(), mesh.textures.len());
    let faces = parse_index_block(p, "face_indices", vertices, Some(textures))?;
    let mut normal_idx = None;
    let mut uv_idx = None;
    loop {
        let at = p.peek()?.span;
        if p.eat_keyword("uv_indices")? {
            let idx = parse_index_block(p, "uv_indices", uv_count.max(1), None)?;
            if idx.len() != faces.len() {
                let msg = "Number of uv indices must equal number of faces.";
                return Err(p.error(msg, at));
            }
            uv_idx = Some(idx.into_iter().map(|(i, _)| i).collect::<Vec<_>>());
        } else if p.eat_keyword("normal_indices")? {
            let normals = mesh.data.normals.len();
            let idx = parse_index_block(p, "normal_indices", normals, None)?;
            normal_idx = Some(idx.into_iter().map(|(i, _)| i).collect::<Vec<_>>());
        } else {
            break;
        }
    }
    if p.eat_keyword("inside_vector")? {
        mesh.inside_vector = Some(p.parse_vector()?);
    }
    let normals = mesh.data.normals.len();
    let normal_idx = match normal_idx {
        Some(n) => n,
        None if normals == vertices => faces.iter().map(|&(f, _)| f).collect(),
        None if normals == 0 => Vec::new(),
        None => return Err(p.error("Missing normal_indicies section in mesh2.", span)),
    };
    let uv_idx = match uv_idx {
        Some(uv) => uv,
        None if uv_count == vertices => faces.iter().map(|&(f, _)| f).collect(),
        None if uv_count <= 1 => vec![[0; 3]; faces.len()],
        None => return Err(p.error("Missing uv_indicies section in mesh2.", span)),
    };
    if uv_count == 0 {
        mesh.uv.vectors.push([0.0; 2]);
    }
    mesh.data.faces.reserve(faces.len());
    for (i, &(f, tex)) in faces.iter().enumerate() {
        let before = mesh.data.faces.len();
        mesh.face(f, normal_idx.get(i).copied(), tex);
        if mesh.data.faces.len() > before {
            mesh.uv.faces.push(uv_idx[i]);
        }
    }
    mesh.finish(p, "mesh2", span)
}

/// The vertex, normal, uv and texture lists, in any order, before `face_indices`; returns
/// the number of uv vectors.
fn parse_mesh2_lists(p: &mut Parser, mesh: &mut MeshBuilder, span: Span) -> PResult<usize> {
    let mut uv_count = 0;
    loop {
        let at = p.peek()?.span;
        if p.eat_keyword("vertex_vectors")? {
            let list = parse_vector_list(p, "vertex_vectors", |_, v| Ok(v))?;
            if list.is_empty() {
                return Err(p.error("No vertices in triangle mesh.", at));
            }
            mesh.data.vertices = list.into_iter().map(single).collect();
        } else if p.eat_keyword("normal_vectors")? {
            let list = parse_vector_list(p, "normal_vectors", |p, v| {
                Ok(nonzero_normal(p, v, at, "mesh2").normalize())
            })?;
            mesh.data.normals = list.into_iter().map(|n| single(n).normalize()).collect();
        } else if p.eat_keyword("uv_vectors")? {
            let list = parse_vector_list(p, "uv_vectors", |_, v| Ok(v))?;
            uv_count = list.len();
            mesh.has_uv = uv_count > 0;
            mesh.uv.vectors = list.into_iter().map(|v| [v.x, v.y]).collect();
        } else if p.eat_keyword("texture_list")? {
            mesh.textures = parse_texture_list(p)?;
        } else {
            break;
        }
    }
    if mesh.data.vertices.is_empty() {
        return Err(p.error("Vertex vectors not found in mesh2", span));
    }
    Ok(uv_count)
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
    while list.len() < n {
        let start = list.len();
        let plain = p.plain_vectors(n - start, |v, _| {
            list.push(v);
            true
        });
        if plain == 0 {
            let v = p.parse_vector()?;
            list.push(f(p, v)?);
            comma(p)?;
            continue;
        }
        for v in &mut list[start..] {
            *v = f(p, *v)?;
        }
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
) -> PResult<Vec<([u32; 3], u32)>> {
    let faces = textures.is_some();
    open(p, context)?;
    let span = p.peek()?.span;
    let n = parse_int(p)?.max(0) as usize;
    if faces && n == 0 {
        return Err(p.error("No triangles in triangle mesh.", span));
    }
    comma(p)?;
    let mut list = Vec::with_capacity(n.min(1 << 20));
    while list.len() < n {
        let plain = p.plain_vectors(n - list.len(), |v, after| {
            // A face is followed by texture indices unless a `<` or the `}` comes next
            // (neither starts a float); the interpreter reads those that are.
            let untextured =
                !faces || matches!(after.map(|t| &t.kind), Some(TokenKind::Punct("<" | "}")));
            let idx = face_index(v, limit).filter(|_| untextured);
            idx.inspect(|&idx| list.push((idx, NO_INDEX))).is_some()
        });
        if plain > 0 {
            continue;
        }
        let at = p.peek()?.span;
        let v = p.parse_vector()?;
        comma(p)?;
        let Some(idx) = face_index(v, limit) else {
            return Err(p.error(format!("Mesh index out of range in '{context}'."), at));
        };
        let tex = match textures {
            Some(count) => parse_face_textures(p, count, at)?,
            None => NO_INDEX,
        };
        list.push((idx, tex));
    }
    close(p, context)?;
    Ok(list)
}

/// The three indices of `v` (truncated, as POV-Ray does), if all are below `limit`.
fn face_index(v: Vec3, limit: usize) -> Option<[u32; 3]> {
    let idx = [v.x, v.y, v.z].map(|c| c as i64);
    let inside = idx.iter().all(|&i| i >= 0 && (i as usize) < limit);
    inside.then(|| idx.map(|i| i as u32))
}

/// Up to three texture indices after a face: the first, or [`NO_INDEX`].
fn parse_face_textures(p: &mut Parser, count: usize, at: Span) -> PResult<u32> {
    let mut first = None;
    for k in 0..3 {
        // POV-Ray's CASE_FLOAT: a vector identifier starts the next face instead.
        if !is_float_start(p)? {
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
        first.get_or_insert(t as u32);
    }
    Ok(first.unwrap_or(NO_INDEX))
}

#[cfg(test)]
mod tests {
    use crate::ast::{Shape, NO_INDEX};

    fn faces(src: &str) -> Vec<([u32; 3], u32)> {
        let s = super::super::test_scene(src);
        let Shape::Mesh(m) = &s.objects[0].shape else {
            panic!("not a mesh")
        };
        m.data
            .faces
            .iter()
            .map(|f| (f.vertices, f.texture))
            .collect()
    }

    #[test]
    fn a_vector_identifier_after_a_face_starts_the_next_face() {
        let src = "#declare F1 = <0,1,2>; #declare F2 = <1,3,2>; #declare T = 1;
            mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0>, <1,1,0> }
              texture_list { 2, texture { pigment { rgb x } } texture { pigment { rgb y } } }
              face_indices { 3, F1, F2, F1 + 0, T } }";
        assert_eq!(
            faces(src),
            [([0, 1, 2], NO_INDEX), ([1, 3, 2], NO_INDEX), ([0, 1, 2], 1)]
        );
    }

    fn uv(src: &str) -> Option<crate::ast::MeshUv> {
        let s = super::super::test_scene(src);
        let Shape::Mesh(m) = &s.objects[0].shape else {
            panic!("not a mesh")
        };
        m.uv.as_deref().cloned()
    }

    #[test]
    fn mesh_triangles_keep_their_uv_and_default_to_the_origin() {
        let got = uv("mesh { triangle { 0, x, y uv_vectors <1, 2>, <3, 4>, 5 }
                              triangle { 0, x, x*2 uv_vectors 0, 0, 0 } triangle { 0, y, z } }")
        .unwrap();
        let want = [
            [1.0, 2.0],
            [3.0, 4.0],
            [5.0, 5.0],
            [0.0, 0.0],
            [0.0, 0.0],
            [0.0, 0.0],
        ];
        assert_eq!(got.vectors, want);
        assert_eq!(got.faces, [[0, 1, 2], [3, 4, 5]]);
        assert_eq!(uv("mesh { triangle { 0, x, y } }"), None);
    }

    #[test]
    fn mesh2_uv_indices_or_the_face_indices_pick_uv_vectors() {
        let head = "mesh2 { vertex_vectors { 3, 0, x, y }";
        let by_index = uv(&format!(
            "{head} uv_vectors {{ 2, <0, 1>, <1, 0> }} face_indices {{ 1, <0, 1, 2> }}
             uv_indices {{ 1, <1, 0, 1> }} }}"
        ))
        .unwrap();
        assert_eq!(by_index.faces, [[1, 0, 1]]);
        let by_vertex = uv(&format!(
            "{head} uv_vectors {{ 3, 0, x, y }} face_indices {{ 1, <2, 1, 0> }} }}"
        ))
        .unwrap();
        assert_eq!(by_vertex.faces, [[2, 1, 0]]);
        let src = format!("{head} uv_vectors {{ 2, 0, x }} face_indices {{ 1, <0, 1, 2> }} }}");
        let out = crate::parse_str("t.pov", &src, &Default::default());
        assert!(out.scene.is_none(), "{src} parsed");
        let msg = &out.diagnostics.last().unwrap().message;
        assert!(msg.contains("Missing uv_indicies"), "{msg}");
    }

    #[test]
    fn faces_naming_one_texture_share_it_and_degenerate_faces_go() {
        let src = "#declare R = texture { pigment { rgb x } }
            mesh { triangle { 0, x, y texture { R } } triangle { 0, x, x*2 }
                   triangle { 0, y, z texture { R } } }";
        assert_eq!(faces(src), [([0, 1, 2], 0), ([6, 7, 8], 0)]);
    }
}
