//! Pigments: a compiled [`lang::ast::Pigment`] evaluated at a world point to a
//! five-channel colour (§8). Discrete patterns pick from their colour list (with
//! POV-Ray's default colours); continuous ones go through the pattern pipeline and the
//! colour map (§8.4).

use crate::math::Vec3;
use crate::noise_patterns::NoiseContext;
use crate::patterns::{self, BlendPick, Lookup, PatternFn};
use crate::surface_patterns;
use crate::unsupported::{self, Feature};
use lang::ast::{self, Colour, FractalKind, Pattern, PigmentEntry};
use lang::diag::Diagnostic;
use std::sync::Arc;

#[derive(Clone, Debug)]
enum Kind {
    Solid(Colour),
    Pattern(Box<Lookup>),
    /// A pattern the renderer cannot evaluate: always its fallback colour.
    Fallback(Colour),
    /// `image_map`: the image's own colours (its lookup holds `PatternFn::Image`).
    ImageMap(Box<Lookup>),
}

#[derive(Clone, Debug)]
enum Entry {
    Colour(Colour),
    Pigment(Box<Pigment>),
}

impl Entry {
    fn eval(&self, p: Vec3) -> Colour {
        match self {
            Entry::Colour(c) => *c,
            Entry::Pigment(pg) => pg.eval(p),
        }
    }
}

/// A pigment ready for evaluation.
#[derive(Clone, Debug)]
pub struct Pigment {
    kind: Kind,
    list: Vec<Entry>,
    /// Map values rounded to f32 as POV-Ray stores them.
    map: Vec<(f64, Entry)>,
    /// Block-level `uv_mapping`: looked up at the hit's (u, v, 0), not the given point.
    at_uv: bool,
}

/// Default colour maps of continuous patterns without one (pigment.cpp); others use
/// black → white.
fn default_map(kind: &Kind) -> Vec<(f64, Entry)> {
    let pattern = match kind {
        Kind::Pattern(l) => Some(&l.pattern),
        _ => None,
    };
    let entries: &[(f64, [f64; 3])] = match pattern {
        Some(PatternFn::Noise(Pattern::Wood)) => {
            &[(0.6, [0.666, 0.312, 0.2]), (0.6, [0.4, 0.1333, 0.066])]
        }
        Some(PatternFn::Noise(Pattern::Bozo)) => &[
            (0.4, [1.0, 1.0, 1.0]),
            (0.4, [0.0, 1.0, 0.0]),
            (0.6, [0.0, 1.0, 0.0]),
            (0.6, [0.0, 0.0, 1.0]),
            (0.8, [0.0, 0.0, 1.0]),
            (0.8, [1.0, 0.0, 0.0]),
        ],
        Some(PatternFn::Noise(Pattern::Agate { .. })) => &[
            (0.0, [1.0, 1.0, 1.0]),
            (0.5, [0.95, 0.75, 0.5]),
            (0.5, [0.9, 0.7, 0.5]),
            (0.6, [0.9, 0.7, 0.4]),
            (0.6, [1.0, 0.7, 0.4]),
            (1.0, [0.6, 0.3, 0.0]),
        ],
        Some(PatternFn::Noise(Pattern::Marble)) => &[
            (0.0, [0.9, 0.8, 0.8]),
            (0.9, [0.9, 0.08, 0.08]),
            (0.9, [0.0, 0.0, 0.0]),
        ],
        Some(PatternFn::Fractal(f)) if f.kind == FractalKind::Mandel && f.exponent == 2 => &[
            (0.001, [0.0, 0.0, 0.0]),
            (0.001, [0.0, 1.0, 1.0]),
            (0.012, [1.0, 1.0, 0.0]),
            (0.015, [1.0, 0.0, 1.0]),
            (0.1, [0.0, 1.0, 1.0]),
        ],
        Some(PatternFn::Radial) => &[
            (0.0, [0.0, 1.0, 1.0]),
            (0.333, [1.0, 1.0, 0.0]),
            (0.666, [1.0, 0.0, 1.0]),
            (1.0, [0.0, 1.0, 1.0]),
        ],
        _ => &[(0.0, [0.0; 3]), (1.0, [1.0; 3])],
    };
    entries
        .iter()
        .map(|&(v, [r, g, b])| (patterns::single(v), Entry::Colour(Colour::rgb(r, g, b))))
        .collect()
}

impl Pigment {
    /// Compiles `p`; unsupported patterns add a warning to `warnings`.
    pub fn compile(
        p: &ast::Pigment,
        noise: &Arc<NoiseContext>,
        warnings: &mut Vec<Diagnostic>,
    ) -> Pigment {
        if let Pattern::UvMapping = p.pattern {
            return Pigment::uv_mapped(p, noise, warnings);
        }
        let entry = |e: &PigmentEntry, w: &mut Vec<Diagnostic>| match e {
            PigmentEntry::Colour(c) => Entry::Colour(*c),
            PigmentEntry::Pigment(p) => Entry::Pigment(Box::new(Pigment::compile(p, noise, w))),
        };
        let list: Vec<Entry> = p.list.iter().map(|e| entry(e, warnings)).collect();
        let map: Vec<(f64, Entry)> = p
            .map
            .iter()
            .map(|(v, e)| (patterns::single(*v), entry(e, warnings)))
            .collect();
        let lookup = Lookup::new(&p.pattern, &p.modifiers, &p.transform, noise, warnings);
        let kind = match (&p.pattern, lookup) {
            (Pattern::Solid(c), _) => Kind::Solid(*c),
            (Pattern::ImageMap(_), Some(l)) => Kind::ImageMap(Box::new(l)),
            (_, Some(l)) => Kind::Pattern(Box::new(l)),
            (pattern, None) => {
                warnings.push(unsupported::warning(
                    Feature::PigmentPattern(&patterns::keyword(pattern)),
                    patterns::span(pattern),
                ));
                let first = p.map.first().map(|(_, e)| e).or(p.list.first());
                Kind::Fallback(first.map_or(Colour::BLACK, first_colour))
            }
        };
        let mut list = list;
        let defaults = match kind {
            Kind::Pattern(_) => p.pattern.default_list(),
            _ => &[],
        };
        for (i, c) in defaults.iter().enumerate() {
            if list.len() <= i {
                list.push(Entry::Colour(*c));
            }
        }
        let average = matches!(&kind, Kind::Pattern(l) if matches!(l.pattern, PatternFn::Average));
        let map = if map.is_empty() && !average {
            default_map(&kind)
        } else {
            map
        };
        Pigment {
            kind,
            list,
            map,
            at_uv: false,
        }
    }

    /// `pigment { uv_mapping … }`: its one entry, looked up at the hit's (u, v, 0); the
    /// outer pigment's transforms are not used (POV-Ray does not warp it).
    fn uv_mapped(
        p: &ast::Pigment,
        noise: &Arc<NoiseContext>,
        warnings: &mut Vec<Diagnostic>,
    ) -> Pigment {
        let mut inner = match p.list.first() {
            Some(PigmentEntry::Pigment(inner)) => Pigment::compile(inner, noise, warnings),
            Some(PigmentEntry::Colour(c)) => {
                Pigment::compile(&ast::Pigment::solid(*c), noise, warnings)
            }
            None => Pigment::compile(&ast::Pigment::solid(Colour::BLACK), noise, warnings),
        };
        inner.at_uv = true;
        inner
    }

    /// The colour of a pigment that is the same everywhere.
    pub fn solid(&self) -> Option<Colour> {
        match &self.kind {
            Kind::Solid(c) | Kind::Fallback(c) => Some(*c),
            _ => None,
        }
    }

    /// The colour at world point `p`.
    pub fn eval(&self, p: Vec3) -> Colour {
        let p = if self.at_uv {
            surface_patterns::uv_or(p)
        } else {
            p
        };
        match &self.kind {
            Kind::Solid(c) | Kind::Fallback(c) => *c,
            Kind::ImageMap(l) => match &l.pattern {
                PatternFn::Image(img) => img.colour(l.point(p)),
                _ => Colour::BLACK,
            },
            Kind::Pattern(l) => {
                let q = l.point(p);
                if let PatternFn::Average = l.pattern {
                    return self.average(q);
                }
                let v = l.value(q);
                if l.pattern.is_discrete() {
                    self.pick(v, q)
                } else {
                    self.blend(v, q)
                }
            }
        }
    }

    fn pick(&self, v: f64, q: Vec3) -> Colour {
        let i = (v as usize).min(self.list.len().saturating_sub(1));
        self.list.get(i).map_or(Colour::BLACK, |e| e.eval(q))
    }

    /// `average`: the weighted mean of the map's pigments (Do_Average_Pigments).
    fn average(&self, q: Vec3) -> Colour {
        let weights = patterns::average_weights(self.map.iter().map(|(v, _)| *v));
        let mut sum = [0.0; 5];
        for (w, (_, e)) in weights.zip(&self.map) {
            let c = e.eval(q).to_array();
            for i in 0..5 {
                sum[i] += c[i] * w;
            }
        }
        Colour::from_array(sum)
    }

    /// Colour-map lookup (Search_Blend_Map).
    fn blend(&self, v: f64, q: Vec3) -> Colour {
        let map = &self.map;
        match patterns::search_blend_map(map, v) {
            None => Colour::BLACK,
            Some(BlendPick::One(i)) => map[i].1.eval(q),
            Some(BlendPick::Two { prev, cur, f }) => {
                lerp(map[prev].1.eval(q), map[cur].1.eval(q), f)
            }
        }
    }

    /// Whether every colour this pigment can produce is opaque (no filter, no transmit);
    /// such objects block shadow rays outright.
    pub fn is_opaque(&self) -> bool {
        let opaque = |c: &Colour| c.f == 0.0 && c.t == 0.0;
        let entry = |e: &Entry| match e {
            Entry::Colour(c) => opaque(c),
            Entry::Pigment(p) => p.is_opaque(),
        };
        let own = match &self.kind {
            Kind::Solid(c) | Kind::Fallback(c) => opaque(c),
            Kind::ImageMap(l) => matches!(&l.pattern, PatternFn::Image(img) if img.is_opaque()),
            _ => true,
        };
        own && self.list.iter().all(entry) && self.map.iter().all(|(_, e)| entry(e))
    }
}

fn first_colour(e: &PigmentEntry) -> Colour {
    match e {
        PigmentEntry::Colour(c) => *c,
        PigmentEntry::Pigment(p) => match &p.pattern {
            Pattern::Solid(c) => *c,
            _ => p
                .map
                .first()
                .map(|(_, e)| e)
                .or(p.list.first())
                .map_or(Colour::BLACK, first_colour),
        },
    }
}

fn lerp(a: Colour, b: Colour, f: f64) -> Colour {
    let (a, b) = (a.to_array(), b.to_array());
    Colour::from_array(std::array::from_fn(|i| a[i] + f * (b[i] - a[i])))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noise() -> Arc<NoiseContext> {
        Arc::new(NoiseContext::new(2, 10))
    }

    fn compiled(pattern: Pattern, map: Vec<(f64, Colour)>) -> Pigment {
        let mut p = ast::Pigment::solid(Colour::BLACK);
        p.pattern = pattern;
        p.map = map
            .into_iter()
            .map(|(v, c)| (v, PigmentEntry::Colour(c)))
            .collect();
        Pigment::compile(&p, &noise(), &mut Vec::new())
    }

    #[test]
    fn checker_defaults_are_blue_and_green() {
        let p = compiled(Pattern::Checker, vec![]);
        assert_eq!(p.eval(Vec3::splat(0.5)), Colour::rgb(0.0, 0.0, 1.0));
        assert_eq!(p.eval(Vec3::new(1.5, 0.5, 0.5)), Colour::rgb(0.0, 1.0, 0.0));
    }

    #[test]
    fn colour_map_interpolates_and_steps() {
        let red = Colour::rgb(1.0, 0.0, 0.0);
        let green = Colour::rgb(0.0, 1.0, 0.0);
        let blue = Colour::rgb(0.0, 0.0, 1.0);
        let map = vec![
            (0.25, red),
            (0.5, green),
            (0.5, blue),
            (0.75, Colour::WHITE),
        ];
        let p = compiled(Pattern::Gradient(Vec3::X), map);
        assert_eq!(p.eval(Vec3::new(0.1, 0.0, 0.0)), red);
        let mid = p.eval(Vec3::new(0.375, 0.0, 0.0));
        assert!((mid.r - 0.5).abs() < 1e-3 && (mid.g - 0.5).abs() < 1e-3);
        let above = p.eval(Vec3::new(0.5 + 1e-3, 0.0, 0.0));
        assert!(above.b > 0.9, "{above:?}");
    }

    #[test]
    fn average_mixes_by_weight_and_pigment_pattern_uses_grey() {
        let red = Colour::rgb(1.0, 0.0, 0.0);
        let blue = Colour::rgb(0.0, 0.0, 1.0);
        let avg = compiled(Pattern::Average, vec![(1.0, red), (3.0, blue)]);
        assert_eq!(avg.eval(Vec3::ZERO), Colour::rgb(0.25, 0.0, 0.75));
        let inner = ast::Pigment::solid(Colour::rgb(1.0, 1.0, 0.0));
        let grey = compiled(
            Pattern::PigmentPattern(Box::new(inner)),
            vec![(0.0, Colour::BLACK), (1.0, Colour::WHITE)],
        );
        let c = grey.eval(Vec3::ZERO);
        assert!((c.r - 0.886).abs() < 1e-6, "{c:?}");
    }

    #[test]
    fn bozo_takes_its_own_default_map() {
        let p = compiled(Pattern::Bozo, vec![]);
        let colours: Vec<Colour> = (0..200)
            .map(|i| p.eval(Vec3::new(i as f64 * 0.173, 0.31, i as f64 * 0.071)))
            .collect();
        // White below 0.4, then green and blue bands (red only above 0.8, which is rare).
        for want in [
            Colour::WHITE,
            Colour::rgb(0.0, 1.0, 0.0),
            Colour::rgb(0.0, 0.0, 1.0),
        ] {
            assert!(colours.contains(&want), "{want:?} missing");
        }
    }

    #[test]
    fn unsupported_pattern_warns_and_uses_first_colour() {
        let mut p = ast::Pigment::solid(Colour::BLACK);
        p.pattern = Pattern::Unsupported {
            keyword: "bozo".into(),
            span: None,
        };
        p.map = vec![(0.0, PigmentEntry::Colour(Colour::rgb(0.2, 0.3, 0.4)))];
        let mut w = Vec::new();
        let c = Pigment::compile(&p, &noise(), &mut w);
        assert_eq!(w.len(), 1);
        assert!(w[0].message.contains("bozo"));
        assert_eq!(c.eval(Vec3::ZERO), Colour::rgb(0.2, 0.3, 0.4));
    }
}
