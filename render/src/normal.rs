//! Normal perturbation (§8.6, normal.cpp `Perturb_Normal`). The normal is taken into
//! pattern space through the pattern's transforms (`Warp_Normal`), perturbed there and
//! brought back (`UnWarp_Normal`). Three ways to perturb: a `normal_map` blends the
//! perturbations of two sub-normals; the normal-only patterns (bumps, dents, wrinkles,
//! ripples, waves, quilted, facets) add their own vector (`noise_normals`); every other
//! pattern is sampled at four points of a small tetrahedron around the warped hit point
//! and, through an optional `slope_map`, tilts the normal by `-5 · amount · value` along
//! each tetrahedron direction. A layer under patterned textures is perturbed in their
//! pattern space: the normal is turned through their transforms first and back after
//! ([`TextureWarp`], trace.cpp's `warps` list).

use crate::math::{Transform, Vec3};
use crate::noise_normals;
use crate::noise_patterns::NoiseContext;
use crate::patterns::{self, single, BlendPick, Lookup, PatternFn};
use crate::surface_patterns;
use crate::unsupported::{self, Feature};
use lang::ast::{self, NormalMap, Pattern};
use lang::diag::Diagnostic;
use std::sync::Arc;

/// The sampling tetrahedron (unit vectors).
const PYRAMID: [Vec3; 4] = [
    Vec3::new(0.942809041, -0.333333333, 0.0),
    Vec3::new(-0.471404521, -0.333333333, 0.816496581),
    Vec3::new(-0.471404521, -0.333333333, -0.816496581),
    Vec3::new(0.0, 1.0, 0.0),
];
/// Default `accuracy`.
const DELTA: f64 = 0.02;

/// The transforms of the patterned textures (also `texture { uv_mapping … }`) above a
/// layer stack, composed in the order the shader met them. Only their linear part turns
/// normals, and since every step is normalised, one composed transform turns them the
/// same way as the chain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureWarp(Transform);

impl TextureWarp {
    /// One patterned texture's transforms (texture → pattern space, in the order
    /// `Warp_Normal` applies them); `None` when together they do not turn normals.
    pub fn of(transforms: impl Iterator<Item = Transform>) -> Option<TextureWarp> {
        let t = transforms.fold(Transform::IDENTITY, |acc, t| acc.then(&t));
        let turns = (0..3).any(|i| (0..3).any(|j| t.m[i][j] != f64::from(u8::from(i == j))));
        turns.then_some(TextureWarp(t))
    }

    /// `outer` followed by `inner` (a texture met below the ones `outer` holds).
    pub fn then(outer: Option<TextureWarp>, inner: Option<&TextureWarp>) -> Option<TextureWarp> {
        match (outer, inner) {
            (Some(o), Some(i)) => Some(TextureWarp(o.0.then(&i.0))),
            (o, None) => o,
            (None, Some(i)) => Some(*i),
        }
    }
}

#[derive(Clone, Debug)]
enum Map {
    None,
    /// `slope_map` entries.
    Slopes(Vec<(f64, [f64; 2])>),
    /// `normal_map` entries (single-precision values); `None` leaves the normal as is.
    Normals(Vec<(f64, Option<NormalFn>)>),
}

#[derive(Clone, Debug)]
pub struct NormalFn {
    lookup: Lookup,
    /// The AST pattern, for the normal-only perturbations.
    pattern: Pattern,
    /// Single precision, as POV-Ray keeps it.
    amount: f64,
    /// `accuracy`: the size of the sampling tetrahedron.
    delta: f64,
    map: Map,
    /// Block-level `uv_mapping`: looked up at the hit's (u, v, 0), not the given point.
    at_uv: bool,
    /// `no_bump_scale`: the normal keeps the length the pattern's transforms give it, so
    /// the same bumps tilt it less where the pattern is scaled down.
    keep_length: bool,
}

impl NormalFn {
    /// `None` for a normal without a pattern, and (with a warning) for patterns the
    /// renderer cannot evaluate.
    pub fn compile(
        n: &ast::Normal,
        noise: &Arc<NoiseContext>,
        warnings: &mut Vec<Diagnostic>,
    ) -> Option<NormalFn> {
        if let Pattern::Solid(_) = n.pattern {
            return None;
        }
        if let Pattern::UvMapping = n.pattern {
            // Its one entry, unwarped by the outer normal's transforms (as POV-Ray).
            let NormalMap::Normals(entries) = &n.map else {
                return None;
            };
            let mut inner = NormalFn::compile(&entries.first()?.1, noise, warnings)?;
            inner.at_uv = true;
            return Some(inner);
        }
        let Some(lookup) = Lookup::new(&n.pattern, &n.modifiers, &n.transform, noise, warnings)
        else {
            warnings.push(unsupported::warning(
                Feature::NormalPattern(&patterns::keyword(&n.pattern)),
                patterns::span(&n.pattern),
            ));
            return None;
        };
        let map = match &n.map {
            NormalMap::None => Map::None,
            NormalMap::Slopes(s) => Map::Slopes(s.clone()),
            NormalMap::Normals(entries) => Map::Normals(
                entries
                    .iter()
                    .map(|(v, sub)| (single(*v), NormalFn::compile(sub, noise, warnings)))
                    .collect(),
            ),
        };
        let accuracy = if n.accuracy > 0.0 { n.accuracy } else { DELTA };
        Some(NormalFn {
            lookup,
            pattern: n.pattern.clone(),
            amount: single(n.amount),
            delta: single(accuracy),
            map,
            at_uv: false,
            keep_length: n.no_bump_scale,
        })
    }

    /// The perturbed unit normal at texture-space point `p` for unit normal `n`.
    pub fn perturb(&self, n: Vec3, p: Vec3) -> Vec3 {
        let np = self.perturb_unscaled(n, p);
        if self.keep_length {
            np.normalize()
        } else {
            np
        }
    }

    /// POV-Ray's `Perturb_Normal`: turned into pattern space, perturbed there and turned
    /// back, normalised on the way in and out unless `no_bump_scale` (then the caller
    /// normalises the result, as the shader does).
    fn perturb_unscaled(&self, n: Vec3, p: Vec3) -> Vec3 {
        let p = if self.at_uv {
            surface_patterns::uv_or(p)
        } else {
            p
        };
        let q = self.lookup.point(p);
        let mut nt = self.rescaled(n);
        for t in self.lookup.inverse_transforms() {
            nt = t.normal(nt);
        }
        let np = self.perturb_pattern_space(self.rescaled(nt), q);
        let mut nw = self.rescaled(np);
        for t in self.lookup.inverse_transforms().rev() {
            nw = t.inverse().normal(nw);
        }
        if matches!(self.map, Map::Normals(_)) {
            // A normal_map's blend is always normalised at the end.
            return nw.normalize();
        }
        self.rescaled(nw)
    }

    /// `n` normalised, unless `no_bump_scale` keeps its length.
    fn rescaled(&self, n: Vec3) -> Vec3 {
        if self.keep_length {
            n
        } else {
            n.normalize()
        }
    }

    /// [`NormalFn::perturb`] for a layer under patterned textures whose transforms are
    /// `warp`: perturbed in their space and turned back.
    pub fn perturb_under(&self, warp: Option<&TextureWarp>, n: Vec3, p: Vec3) -> Vec3 {
        let Some(TextureWarp(t)) = warp else {
            return self.perturb(n, p);
        };
        let np = self.perturb(t.normal(n).normalize(), p);
        t.inverse().normal(np).normalize()
    }

    fn perturb_pattern_space(&self, n: Vec3, q: Vec3) -> Vec3 {
        if let Map::Normals(entries) = &self.map {
            if let PatternFn::Average = self.lookup.pattern {
                // Do_Average_Normals: the weighted mean of each entry's perturbed normal.
                let weights = patterns::average_weights(entries.iter().map(|(v, _)| *v));
                return weights.zip(entries).fold(Vec3::ZERO, |acc, (w, (_, e))| {
                    acc + e.as_ref().map_or(n, |f| f.perturb(n, q)) * w
                });
            }
            return self.blend_normals(entries, n, q);
        }
        if let (Pattern::BumpMap(_), PatternFn::Image(img)) = (&self.pattern, &self.lookup.pattern)
        {
            return img.bump(q, n, self.amount);
        }
        let special = noise_normals::perturb(
            &self.pattern,
            q,
            n,
            self.amount,
            &self.lookup.modifiers,
            self.lookup.noise(),
        );
        if let Some(v) = special {
            return v;
        }
        let slopes = match &self.map {
            Map::Slopes(s) => &s[..],
            _ => &[],
        };
        // POV-Ray's fudge factor, compensated for a non-default accuracy.
        let scale = self.amount * -5.0 * DELTA / self.delta;
        let mut np = n;
        for v in PYRAMID {
            let value = self.lookup.value(q + v * self.delta);
            np += v * (noise_normals::slope_map(value, slopes) * scale);
        }
        np
    }

    /// `normal_map`: the two entries around the pattern value each perturb the normal
    /// (at the warped point), and the results are blended linearly.
    fn blend_normals(&self, entries: &[(f64, Option<NormalFn>)], n: Vec3, q: Vec3) -> Vec3 {
        let sub = |i: usize| {
            entries[i]
                .1
                .as_ref()
                .map_or(n, |f| f.perturb_unscaled(n, q))
        };
        match patterns::search_blend_map(entries, self.lookup.value(q)) {
            None => n,
            Some(BlendPick::One(i)) => sub(i),
            Some(BlendPick::Two { prev, cur, f }) => sub(prev) * (1.0 - f) + sub(cur) * f,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Transform;
    use lang::ast::PatternModifiers;

    fn normal(pattern: Pattern, amount: f64) -> NormalFn {
        let n = ast::Normal {
            pattern,
            amount,
            modifiers: PatternModifiers::default(),
            transform: Transform::IDENTITY,
            ..Default::default()
        };
        let noise = Arc::new(NoiseContext::new(2, 10));
        NormalFn::compile(&n, &noise, &mut Vec::new()).unwrap()
    }

    #[test]
    fn constant_pattern_regions_leave_the_normal_alone() {
        // Inside a checker cell all four samples agree, so the tilt is along their sum (≈ 0).
        let f = normal(Pattern::Checker, 0.5);
        let n = f.perturb(Vec3::Y, Vec3::new(0.5, 0.5, 0.5));
        assert!((n - Vec3::Y).length() < 1e-6, "{n:?}");
    }

    #[test]
    fn gradient_tilts_against_its_direction() {
        let f = normal(Pattern::Gradient(Vec3::X), 0.5);
        let n = f.perturb(Vec3::Y, Vec3::new(0.5, 0.0, 0.0));
        assert!(n.x < -0.01 && (n.length() - 1.0).abs() < 1e-12, "{n:?}");
    }

    #[test]
    fn bumps_perturb_and_stay_unit() {
        let f = normal(Pattern::Bumps, 0.5);
        let n = f.perturb(Vec3::Y, Vec3::new(0.3, 0.2, 0.7));
        assert!((n - Vec3::Y).length() > 1e-3 && (n.length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn only_transforms_that_turn_normals_make_a_texture_warp() {
        let moved = Transform::translate(Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(TextureWarp::of(std::iter::once(moved)), None);
        let turned = Transform::rotate(Vec3::new(0.0, 0.0, 90.0));
        assert!(TextureWarp::of([moved, turned].into_iter()).is_some());
        let w = TextureWarp::of(std::iter::once(turned));
        assert_eq!(TextureWarp::then(None, w.as_ref()), w);
        assert_eq!(TextureWarp::then(w, None), w);
    }

    #[test]
    fn a_texture_warp_turns_the_perturbation_back_with_it() {
        let f = normal(Pattern::Gradient(Vec3::X), 0.5);
        let p = Vec3::new(0.5, 0.0, 0.0);
        let plain = f.perturb_under(None, Vec3::Z, p);
        assert!(plain.x < -0.01 && plain.y.abs() < 1e-6, "{plain:?}");
        // Texture space to pattern space turns x to y and y to -x, so the pattern's -x
        // tilt is the texture's +y.
        let w = TextureWarp::of(std::iter::once(Transform::rotate(Vec3::new(
            0.0, 0.0, 90.0,
        ))));
        let turned = f.perturb_under(w.as_ref(), Vec3::Z, p);
        assert!(turned.y > 0.01 && turned.x.abs() < 1e-6, "{turned:?}");
        assert!((turned.y + plain.x).abs() < 1e-6 && (turned.length() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn unsupported_patterns_warn() {
        let n = ast::Normal {
            pattern: Pattern::Unsupported {
                keyword: "image_pattern".into(),
                span: None,
            },
            amount: 0.5,
            modifiers: PatternModifiers::default(),
            transform: Transform::IDENTITY,
            ..Default::default()
        };
        let mut w = Vec::new();
        let noise = Arc::new(NoiseContext::new(2, 10));
        assert!(NormalFn::compile(&n, &noise, &mut w).is_none());
        assert!(w[0].message.contains("image_pattern"));
    }
}
