//! Materials: an object's compiled texture (layers, top layer first, or a patterned
//! texture picking or blending other textures), its optional interior texture, and
//! whether it is fully opaque (opaque objects block shadow rays without evaluating their
//! pigment). A patterned texture resolves at a point into a few weighted [`Piece`]s,
//! each a layer stack with the (warped) point its pigments and normals are looked up
//! at, and the patterned textures' transforms its normals turn through; the shader
//! shades each and averages the colours (trace.cpp `ComputeOneTextureColour`).

use crate::math::Vec3;
use crate::noise_patterns::NoiseContext;
use crate::normal::{NormalFn, TextureWarp};
use crate::patterns::{self, BlendPick, Lookup, PatternFn};
use crate::pigment::Pigment;
use crate::surface_patterns;
use crate::unsupported::{self, Feature};
use lang::ast::{self, Finish};
use lang::diag::Diagnostic;
use std::sync::Arc;

#[derive(Clone, Debug)]
pub struct Layer {
    pub pigment: Pigment,
    pub normal: Option<NormalFn>,
    pub finish: Finish,
}

/// A texture: a plain layer stack or a pattern over other textures.
#[derive(Clone, Debug)]
enum Node {
    Plain(Vec<Layer>),
    Patterned(Box<Patterned>),
    /// `texture { uv_mapping … }`: the inner texture at the hit's (u, v, 0).
    UvMapped(Box<UvMapped>),
}

#[derive(Clone, Debug)]
struct UvMapped {
    inner: Node,
    /// The uv-mapped texture's transforms move no point but still turn the normals
    /// below it.
    warp: Option<TextureWarp>,
}

#[derive(Clone, Debug)]
struct Patterned {
    lookup: Lookup,
    /// Blend-map entries (single-precision values); list patterns use 0, 1, 2 ….
    entries: Vec<(f64, Node)>,
    /// `material_map`: the image picks an entry by its number (`ImageLookup::material`)
    /// rather than through the blend map.
    by_number: bool,
    /// How `lookup`'s transforms turn the normals of the textures below.
    warp: Option<TextureWarp>,
}

/// Most pieces a patterned texture resolves into; deeper blends merge into the last.
pub const MAX_PIECES: usize = 8;

/// One layer stack of a resolved texture, its weight, its texture-space point, and the
/// transforms its layers' normals are perturbed under.
#[derive(Clone, Copy, Debug)]
pub struct Piece<'a> {
    pub layers: &'a [Layer],
    pub weight: f64,
    pub point: Vec3,
    pub warp: Option<TextureWarp>,
}

impl Piece<'_> {
    /// `layer`'s normal at this piece for unit normal `n` (`n` itself without one).
    pub fn normal(&self, layer: &Layer, n: Vec3) -> Vec3 {
        layer
            .normal
            .as_ref()
            .map_or(n, |nf| nf.perturb_under(self.warp.as_ref(), n, self.point))
    }
}

/// The resolved texture at a point (allocation-free).
#[derive(Clone, Copy, Debug)]
pub struct Pieces<'a> {
    items: [Piece<'a>; MAX_PIECES],
    len: usize,
}

impl Default for Pieces<'_> {
    fn default() -> Self {
        Pieces::new()
    }
}

impl<'a> Pieces<'a> {
    fn new() -> Pieces<'a> {
        let empty = Piece {
            layers: &[],
            weight: 0.0,
            point: Vec3::ZERO,
            warp: None,
        };
        Pieces {
            items: [empty; MAX_PIECES],
            len: 0,
        }
    }

    fn push(&mut self, piece: Piece<'a>) {
        if self.len < MAX_PIECES {
            self.items[self.len] = piece;
            self.len += 1;
        } else {
            self.items[MAX_PIECES - 1].weight += piece.weight;
        }
    }

    pub fn as_slice(&self) -> &[Piece<'a>] {
        &self.items[..self.len]
    }
}

#[derive(Clone, Debug)]
pub struct Material {
    front: Node,
    /// Used when the ray hits the back of the surface.
    back: Option<Node>,
    pub opaque: bool,
    /// Some texture in it has a block-level `uv_mapping`: the shader must declare the
    /// hit's (u, v, 0) (`surface_patterns::set_uv`) before resolving it.
    pub uses_uv: bool,
}

impl Material {
    /// The default texture: black pigment, default finish.
    pub fn default_texture() -> Vec<ast::Texture> {
        vec![ast::Texture {
            pigment: ast::Pigment::solid(ast::Colour::BLACK),
            normal: None,
            finish: Finish::default(),
            pattern: None,
        }]
    }

    pub fn compile(
        texture: &[ast::Texture],
        interior: Option<&[ast::Texture]>,
        noise: &Arc<NoiseContext>,
        warnings: &mut Vec<Diagnostic>,
    ) -> Material {
        let front = compile_node(texture, noise, warnings);
        let back = interior.map(|t| compile_node(t, noise, warnings));
        let opaque = front.is_opaque() && back.as_ref().is_none_or(Node::is_opaque);
        let uses_uv = crate::uv_mapping::textures_use_uv(texture)
            || interior.is_some_and(crate::uv_mapping::textures_use_uv);
        Material {
            front,
            back,
            opaque,
            uses_uv,
        }
    }

    fn node(&self, back: bool) -> &Node {
        match (&self.back, back) {
            (Some(inner), true) => inner,
            _ => &self.front,
        }
    }

    /// The texture seen from the front (`back == false`) or the back of the surface at
    /// world point `p`.
    pub fn pieces(&self, p: Vec3, back: bool) -> Pieces<'_> {
        let mut out = Pieces::new();
        self.node(back).resolve(p, 1.0, &mut None, &mut out);
        out
    }

    /// The layers seen from the front or the `back` when they are the same everywhere
    /// (no pattern chooses between textures): [`Material::pieces`] is then one piece of
    /// weight 1 with these layers.
    pub fn plain_layers(&self, back: bool) -> Option<&[Layer]> {
        match self.node(back) {
            Node::Plain(layers) => Some(layers),
            _ => None,
        }
    }

    /// Adds this material's pieces at `p`, scaled by `weight`, to `out` (for objects that
    /// blend several materials).
    pub fn add_pieces<'a>(&'a self, p: Vec3, back: bool, weight: f64, out: &mut Pieces<'a>) {
        self.node(back).resolve(p, weight, &mut None, out);
    }
}

impl Node {
    fn is_opaque(&self) -> bool {
        match self {
            Node::Plain(layers) => layers.iter().all(|l| l.pigment.is_opaque()),
            Node::Patterned(pt) => pt.entries.iter().all(|(_, n)| n.is_opaque()),
            Node::UvMapped(uv) => uv.inner.is_opaque(),
        }
    }

    /// Adds the pieces of this texture at `p` to `out`. `warp` holds the transforms of
    /// the patterned textures met so far, which the normals below turn through. As in
    /// POV-Ray, whose list of them only ever grows while one texture is resolved, a
    /// texture met in one entry stays in it for the entries resolved after.
    fn resolve<'a>(
        &'a self,
        p: Vec3,
        weight: f64,
        warp: &mut Option<TextureWarp>,
        out: &mut Pieces<'a>,
    ) {
        let pt = match self {
            Node::Plain(layers) => {
                return out.push(Piece {
                    layers,
                    weight,
                    point: p,
                    warp: *warp,
                })
            }
            Node::Patterned(pt) => pt,
            Node::UvMapped(uv) => {
                *warp = TextureWarp::then(*warp, uv.warp.as_ref());
                return uv
                    .inner
                    .resolve(surface_patterns::uv_or(p), weight, warp, out);
            }
        };
        *warp = TextureWarp::then(*warp, pt.warp.as_ref());
        let q = pt.lookup.point(p);
        if let (true, PatternFn::Image(img)) = (pt.by_number, &pt.lookup.pattern) {
            let i = img.material(q, pt.entries.len());
            return pt.entries[i].1.resolve(q, weight, warp, out);
        }
        if let PatternFn::Average = pt.lookup.pattern {
            let weights = patterns::average_weights(pt.entries.iter().map(|(v, _)| *v));
            for (w, (_, node)) in weights.zip(&pt.entries) {
                node.resolve(q, weight * w, warp, out);
            }
            return;
        }
        match patterns::search_blend_map(&pt.entries, pt.lookup.value(q)) {
            None => {}
            Some(BlendPick::One(i)) => pt.entries[i].1.resolve(q, weight, warp, out),
            Some(BlendPick::Two { prev, cur, f }) => {
                pt.entries[cur].1.resolve(q, weight * f, warp, out);
                pt.entries[prev].1.resolve(q, weight * (1.0 - f), warp, out);
            }
        }
    }
}

fn compile_node(
    texture: &[ast::Texture],
    noise: &Arc<NoiseContext>,
    warnings: &mut Vec<Diagnostic>,
) -> Node {
    let default;
    let texture = if texture.is_empty() {
        default = Material::default_texture();
        &default[..]
    } else {
        texture
    };
    // A patterned texture cannot be layered, so it comes alone.
    if let Some(tp) = texture.iter().find_map(|t| t.pattern.as_deref()) {
        if let Some(node) = compile_patterned(tp, noise, warnings) {
            return node;
        }
    }
    Node::Plain(
        texture
            .iter()
            .map(|t| compile_layer(t, noise, warnings))
            .collect(),
    )
}

fn compile_patterned(
    tp: &ast::TexturePattern,
    noise: &Arc<NoiseContext>,
    warnings: &mut Vec<Diagnostic>,
) -> Option<Node> {
    if let ast::Pattern::UvMapping = tp.pattern {
        let inner = compile_node(tp.list.first()?, noise, warnings);
        let warp = TextureWarp::of(std::iter::once(tp.transform.inverse()));
        return Some(Node::UvMapped(Box::new(UvMapped { inner, warp })));
    }
    let Some(lookup) = Lookup::new(&tp.pattern, &tp.modifiers, &tp.transform, noise, warnings)
    else {
        warnings.push(unsupported::warning(
            Feature::TexturePattern(&patterns::keyword(&tp.pattern)),
            patterns::span(&tp.pattern),
        ));
        let first = tp.map.first().map(|(_, t)| t).or(tp.list.first())?;
        return Some(compile_node(first, noise, warnings));
    };
    let by_number = matches!(tp.pattern, ast::Pattern::MaterialMap(_));
    let entries: Vec<(f64, Node)> = if by_number || lookup.pattern.is_discrete() {
        tp.list
            .iter()
            .enumerate()
            .map(|(i, t)| (i as f64, compile_node(t, noise, warnings)))
            .collect()
    } else {
        tp.map
            .iter()
            .map(|(v, t)| (patterns::single(*v), compile_node(t, noise, warnings)))
            .collect()
    };
    if entries.is_empty() {
        return None;
    }
    let warp = TextureWarp::of(lookup.inverse_transforms());
    Some(Node::Patterned(Box::new(Patterned {
        lookup,
        entries,
        by_number,
        warp,
    })))
}

fn compile_layer(
    t: &ast::Texture,
    noise: &Arc<NoiseContext>,
    warnings: &mut Vec<Diagnostic>,
) -> Layer {
    if t.finish.crand > 0.0 {
        warnings.push(unsupported::warning(Feature::Crand, None));
    }
    Layer {
        pigment: Pigment::compile(&t.pigment, noise, warnings),
        normal: t
            .normal
            .as_ref()
            .and_then(|n| NormalFn::compile(n, noise, warnings)),
        finish: t.finish,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Transform;
    use lang::ast::{Colour, Pattern, PatternModifiers, TexturePattern};

    fn plain(c: Colour) -> Vec<ast::Texture> {
        let mut t = Material::default_texture();
        t[0].pigment = ast::Pigment::solid(c);
        t
    }

    fn patterned(pattern: Pattern, list: Vec<Colour>, map: Vec<(f64, Colour)>) -> Material {
        let mut t = Material::default_texture();
        t[0].pattern = Some(Box::new(TexturePattern {
            pattern,
            list: list.into_iter().map(plain).collect(),
            map: map.into_iter().map(|(v, c)| (v, plain(c))).collect(),
            modifiers: PatternModifiers::default(),
            transform: Transform::IDENTITY,
        }));
        let noise = Arc::new(NoiseContext::new(2, 10));
        Material::compile(&t, None, &noise, &mut Vec::new())
    }

    fn colour_of(piece: &Piece) -> Colour {
        piece.layers[0].pigment.eval(piece.point)
    }

    const RED: Colour = Colour::rgb(1.0, 0.0, 0.0);
    const BLUE: Colour = Colour::rgb(0.0, 0.0, 1.0);

    #[test]
    fn checker_texture_picks_one_texture_per_cell() {
        let m = patterned(Pattern::Checker, vec![RED, BLUE], vec![]);
        let a = m.pieces(Vec3::splat(0.5), false);
        let b = m.pieces(Vec3::new(1.5, 0.5, 0.5), false);
        assert_eq!(a.as_slice().len(), 1);
        assert_eq!(colour_of(&a.as_slice()[0]), RED);
        assert_eq!(colour_of(&b.as_slice()[0]), BLUE);
    }

    #[test]
    fn texture_map_blends_the_two_neighbouring_textures() {
        let m = patterned(
            Pattern::Gradient(Vec3::X),
            vec![],
            vec![(0.0, RED), (1.0, BLUE)],
        );
        let pieces = m.pieces(Vec3::new(0.25, 0.0, 0.0), false);
        let weights: Vec<(Colour, f64)> = pieces
            .as_slice()
            .iter()
            .map(|p| (colour_of(p), p.weight))
            .collect();
        assert_eq!(weights.len(), 2);
        let red = weights.iter().find(|(c, _)| *c == RED).unwrap().1;
        let blue = weights.iter().find(|(c, _)| *c == BLUE).unwrap().1;
        assert!((red - 0.75).abs() < 1e-9 && (blue - 0.25).abs() < 1e-9);
    }

    #[test]
    fn normals_below_a_patterned_texture_turn_with_it_and_the_next_entry_keeps_that() {
        let turned = Transform::rotate(Vec3::new(0.0, 0.0, 90.0));
        let pattern = |pattern, list, map, transform| {
            Some(Box::new(TexturePattern {
                pattern,
                list,
                map,
                modifiers: PatternModifiers::default(),
                transform,
            }))
        };
        let mut checker = Material::default_texture();
        checker[0].pattern = pattern(
            Pattern::Checker,
            vec![plain(RED), plain(BLUE)],
            vec![],
            turned,
        );
        let mut t = Material::default_texture();
        t[0].pattern = pattern(
            Pattern::Gradient(Vec3::X),
            vec![],
            vec![(0.0, plain(RED)), (1.0, checker)],
            Transform::IDENTITY,
        );
        let noise = Arc::new(NoiseContext::new(2, 10));
        let m = Material::compile(&t, None, &noise, &mut Vec::new());
        let warp = TextureWarp::of(std::iter::once(turned.inverse()));
        let alone = m.pieces(Vec3::ZERO, false);
        assert_eq!(alone.as_slice()[0].warp, None);
        // Between the entries the checker (upper) is resolved first, and its warp stays
        // for the plain lower entry.
        let both = m.pieces(Vec3::new(0.5, 0.25, 0.25), false);
        assert_eq!(both.as_slice().len(), 2);
        assert!(both.as_slice().iter().all(|p| p.warp == warp));
    }

    #[test]
    fn average_weights_every_entry_by_its_value() {
        let m = patterned(Pattern::Average, vec![], vec![(1.0, RED), (3.0, BLUE)]);
        let pieces = m.pieces(Vec3::ZERO, false);
        let w: Vec<f64> = pieces.as_slice().iter().map(|p| p.weight).collect();
        assert_eq!(w, [0.25, 0.75]);
    }
}
