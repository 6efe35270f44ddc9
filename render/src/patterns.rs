//! Pattern functions (§8.3, §8.5): a point in pattern space → a raw value, plus the
//! shared frequency/phase/wave pipeline. Discrete patterns return cell indices.

use crate::density_file::DensityData;
use crate::math::{Transform, Vec3};
use crate::noise_patterns::{self, NoiseContext};
use crate::pigment::Pigment;
use crate::shapes::node::Node;
use crate::{fractal_patterns, noise_normals, pavement, surface_patterns, tiling, warp};
use lang::ast::{Fractal, Pattern, PatternModifiers, Slope, Warp, Wave};
use lang::diag::Diagnostic;
use lang::function::Function;
use std::sync::Arc;

/// A pattern the renderer can evaluate.
#[derive(Clone, Debug)]
pub enum PatternFn {
    Checker,
    Hexagon,
    Brick {
        size: Vec3,
        mortar: f64,
    },
    Gradient(Vec3),
    Square,
    Triangular,
    Cubic,
    Planar,
    Spherical,
    Cylindrical,
    Boxed,
    Onion,
    Radial,
    Leopard,
    Quilted {
        control0: f64,
        control1: f64,
    },
    /// `pigment_pattern`: the grey value of a pigment.
    PigmentPattern(Box<Pigment>),
    /// `average`: no value of its own; its users average their map entries.
    Average,
    /// `mandel`, `julia` and `magnet` (`fractal_patterns`).
    Fractal(Fractal),
    /// `image_map`, `bump_map` and `image_pattern`: the image and its mapping. As a value
    /// (`image_pattern`) its grey or alpha value.
    Image(Arc<crate::image_map::ImageLookup>),
    /// `tiling N` (`tiling`).
    Tiling(u32),
    /// `pavement` with its options (`pavement`).
    Pavement(pavement::PavementFn),
    /// `slope` and `aoi`, which read the surface being shaded (`surface_patterns`).
    Slope(Slope),
    Aoi,
    /// `object { … }`: 1 inside the object, 0 outside.
    Object(Arc<Node>),
    /// `density_file`: the voxels and the interpolation.
    DensityFile(Arc<DensityData>, i32),
    /// `function { … }`: a user function of x, y, z run on lang's function VM.
    Function(Arc<Function>),
    /// The noise and random-cell patterns of `noise_patterns` (bozo, granite, wood,
    /// marble, spirals, crackle, ripples …), kept as the AST has them.
    Noise(Pattern),
}

impl PatternFn {
    /// The evaluable form of an AST pattern; `None` for solid colours and unsupported
    /// patterns.
    pub fn of(p: &Pattern) -> Option<PatternFn> {
        Some(match p {
            Pattern::Checker => PatternFn::Checker,
            Pattern::Hexagon => PatternFn::Hexagon,
            // POV-Ray stores the mortar 2e-10 smaller than written, in single precision
            // (which for most values rounds the 2e-10 away again).
            Pattern::Brick { size, mortar } => PatternFn::Brick {
                size: *size,
                mortar: single(*mortar - 2e-10),
            },
            Pattern::Gradient(v) => PatternFn::Gradient(v.normalize()),
            Pattern::Square => PatternFn::Square,
            Pattern::Triangular => PatternFn::Triangular,
            Pattern::Cubic => PatternFn::Cubic,
            Pattern::Planar => PatternFn::Planar,
            Pattern::Spherical => PatternFn::Spherical,
            Pattern::Cylindrical => PatternFn::Cylindrical,
            Pattern::Boxed => PatternFn::Boxed,
            Pattern::Onion => PatternFn::Onion,
            Pattern::Radial => PatternFn::Radial,
            Pattern::Leopard => PatternFn::Leopard,
            Pattern::Quilted { control0, control1 } => PatternFn::Quilted {
                control0: single(*control0),
                control1: single(*control1),
            },
            Pattern::Fractal(f) => PatternFn::Fractal(*f),
            Pattern::Average => PatternFn::Average,
            Pattern::Function(f) => PatternFn::Function(Arc::clone(f)),
            Pattern::Tiling(n) => PatternFn::Tiling(*n),
            Pattern::Pavement(pv) => PatternFn::Pavement(pavement::PavementFn::new(pv)?),
            Pattern::Slope(sl) => PatternFn::Slope(*sl),
            Pattern::Aoi => PatternFn::Aoi,
            Pattern::Bozo
            | Pattern::Spotted
            | Pattern::Bumps
            | Pattern::Dents
            | Pattern::Granite
            | Pattern::Wrinkles
            | Pattern::Agate { .. }
            | Pattern::Marble
            | Pattern::Wood
            | Pattern::Spiral1 { .. }
            | Pattern::Spiral2 { .. }
            | Pattern::Cells
            | Pattern::Crackle(_)
            | Pattern::Ripples
            | Pattern::Waves
            // Normal-only: its perturbation is in `noise_normals`; as a value it is 0.
            | Pattern::Facets { .. } => PatternFn::Noise(p.clone()),
            // Solid colours, and the patterns the renderer does not evaluate yet.
            _ => return None,
        })
    }

    /// Whether the value is a cell index (picks from a list) rather than a map position.
    pub fn is_discrete(&self) -> bool {
        matches!(
            self,
            PatternFn::Checker
                | PatternFn::Object(_)
                | PatternFn::Hexagon
                | PatternFn::Brick { .. }
                | PatternFn::Square
                | PatternFn::Triangular
                | PatternFn::Cubic
        )
    }

    /// Whether the pattern applies the classic turbulence itself (marble, wood, …), so
    /// the lookup point must not be displaced by it first.
    fn handles_turbulence(&self) -> bool {
        matches!(self, PatternFn::Noise(p) if noise_patterns::handles_turbulence(p))
    }

    /// The pattern value at pattern-space point `q` (Evaluate_TPat): discrete patterns
    /// give their cell index as is; continuous ones go through frequency, phase and wave.
    pub fn value(&self, q: Vec3, m: &PatternModifiers, ctx: &NoiseContext) -> f64 {
        let raw = match self {
            PatternFn::Checker => return checker(q),
            PatternFn::Object(node) => return f64::from(u8::from(node.inside(q))),
            PatternFn::Hexagon => return hexagon(q),
            PatternFn::Brick { size, mortar } => return brick(q, *size, *mortar),
            PatternFn::Square => return square(q),
            PatternFn::Triangular => return triangular(q),
            PatternFn::Cubic => return cubic(q),
            PatternFn::Gradient(axis) => gradient(q, *axis),
            PatternFn::Planar => clip_density(q.y.abs()),
            PatternFn::Spherical => clip_density(q.length()),
            PatternFn::Cylindrical => clip_density((q.x * q.x + q.z * q.z).sqrt()),
            PatternFn::Boxed => clip_density(q.x.abs().max(q.y.abs()).max(q.z.abs())),
            PatternFn::Onion => q.length() % 1.0,
            PatternFn::Radial => radial(q),
            PatternFn::Leopard => {
                let s = (q.x.sin() + q.y.sin() + q.z.sin()) / 3.0;
                s * s
            }
            PatternFn::Quilted { control0, control1 } => quilted(q, *control0, *control1),
            PatternFn::Average => 0.0,
            PatternFn::PigmentPattern(pg) => {
                let c = pg.eval(q);
                0.297 * c.r + 0.589 * c.g + 0.114 * c.b
            }
            PatternFn::Fractal(f) => fractal_patterns::value(f, q),
            PatternFn::Function(f) => function_value(f, q, ctx),
            PatternFn::Tiling(n) => tiling::value(*n, q),
            PatternFn::Pavement(pv) => pv.value(q.x, q.z),
            PatternFn::Slope(sl) => surface_patterns::slope(sl, q),
            PatternFn::Aoi => surface_patterns::aoi(),
            PatternFn::DensityFile(d, interpolate) => d.value(q, *interpolate),
            PatternFn::Noise(p) => noise_patterns::value(p, q, m, ctx).unwrap_or(0.0),
            PatternFn::Image(img) => img.value(q),
        };
        shape(raw, m.frequency, m.phase, m.wave)
    }
}

/// A pattern with where it is looked up: the inverse of its transform, then its warps
/// and turbulence (Warp_EPoint), shared by pigments, normals and patterned textures.
#[derive(Clone, Debug)]
pub struct Lookup {
    pub pattern: PatternFn,
    pub modifiers: PatternModifiers,
    /// Texture space → pattern space; `None` for the identity.
    inverse: Option<Transform>,
    noise: Arc<NoiseContext>,
}

impl Lookup {
    /// `None` for solid colours and patterns the renderer cannot evaluate (the caller
    /// words that warning); limits the renderer imposes add theirs to `warnings`.
    pub fn new(
        pattern: &Pattern,
        modifiers: &PatternModifiers,
        transform: &Transform,
        noise: &Arc<NoiseContext>,
        warnings: &mut Vec<Diagnostic>,
    ) -> Option<Lookup> {
        if let Pattern::Fractal(f) = pattern {
            if f.iterations > fractal_patterns::MAX_ITERATIONS {
                warnings.push(Diagnostic::warning(
                    format!(
                        "{} iterations are limited to {} by the renderer",
                        f.kind.keyword(),
                        fractal_patterns::MAX_ITERATIONS
                    ),
                    None,
                ));
            }
        }
        let pattern = match pattern {
            Pattern::PigmentPattern(pg) => {
                PatternFn::PigmentPattern(Box::new(Pigment::compile(pg, noise, warnings)))
            }
            Pattern::ImageMap(m)
            | Pattern::BumpMap(m)
            | Pattern::ImagePattern(m)
            | Pattern::MaterialMap(m) => image_pattern(m, noise, warnings)?,
            Pattern::Object(obj) => match crate::world::object_node(obj) {
                Some(node) => PatternFn::Object(Arc::new(node)),
                // The object's own warning says why; the caller words the pattern's.
                None => return None,
            },
            Pattern::DensityFile { path, interpolate } => match DensityData::read(path) {
                Ok(d) => PatternFn::DensityFile(Arc::new(d), *interpolate),
                Err(e) => {
                    warnings.push(Diagnostic::warning(e, None));
                    return None;
                }
            },
            _ => PatternFn::of(pattern)?,
        };
        Some(Lookup {
            pattern,
            modifiers: modifiers.clone(),
            inverse: (!transform.is_identity()).then(|| transform.inverse()),
            noise: Arc::clone(noise),
        })
    }

    /// The warped pattern-space point for texture-space point `p`.
    pub fn point(&self, p: Vec3) -> Vec3 {
        let q = self.inverse.as_ref().map_or(p, |t| t.point(p));
        if self.modifiers.warps.is_empty() && self.modifiers.turbulence.is_none() {
            return q;
        }
        warp::pattern_point(q, &self.modifiers, self.pattern.handles_turbulence())
    }

    /// The pattern value at an already warped point.
    pub fn value(&self, q: Vec3) -> f64 {
        self.pattern.value(q, &self.modifiers, &self.noise)
    }

    pub fn noise(&self) -> &NoiseContext {
        &self.noise
    }

    /// The pattern's own transforms (texture → pattern space), for normals: the warps'
    /// transforms in written order, then the final one. POV-Ray's `Warp_Normal` walks
    /// them in that order.
    pub fn inverse_transforms(&self) -> impl DoubleEndedIterator<Item = Transform> + '_ {
        let between = self.modifiers.warps.iter().filter_map(|w| match w {
            Warp::Transform(t) => Some(t.inverse()),
            _ => None,
        });
        between.chain(self.inverse)
    }
}

/// The image of an image_map, bump_map or image_pattern; `None` (with the reason in
/// `warnings`) when it cannot be read.
fn image_pattern(
    m: &lang::ast::ImageMap,
    noise: &NoiseContext,
    warnings: &mut Vec<Diagnostic>,
) -> Option<PatternFn> {
    let mut notes = Vec::new();
    // A `function W, H { }` image sees the scene's noise generator.
    let ctx = lang::function::Context {
        noise_generator: noise.scene_generator,
    };
    let made = crate::image_map::ImageLookup::new(m, &ctx, &mut notes);
    for n in notes {
        warnings.push(Diagnostic::warning(n, m.span));
    }
    match made {
        Ok(l) => Some(PatternFn::Image(Arc::new(l))),
        Err(e) => {
            warnings.push(Diagnostic::warning(
                format!("Cannot read image {e}"),
                m.span,
            ));
            None
        }
    }
}

thread_local! {
    /// Scratch value stack of the function VM, reused so evaluation does not allocate.
    static FUNCTION_STACK: std::cell::RefCell<Vec<f64>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// `function_pattern`: the function at (x, y, z), values above 1 reduced modulo 1
/// (values below 0 are left to the shaping step).
fn function_value(f: &Function, q: Vec3, noise: &NoiseContext) -> f64 {
    // The scene's noise generator reaches the function's own patterns and f_noise3d.
    let ctx = lang::function::Context {
        noise_generator: noise.scene_generator,
    };
    let args = [q.x, q.y, q.z];
    let v = FUNCTION_STACK.with(|s| match s.try_borrow_mut() {
        Ok(mut stack) => f.eval_with(&ctx, &args, &mut stack),
        // A function evaluated from inside another's evaluation gets its own stack.
        Err(_) => f.eval_with(&ctx, &args, &mut Vec::new()),
    });
    if v > 1.0 {
        v % 1.0
    } else {
        v
    }
}

/// Where a value falls in a blend map (Search_Blend_Map): on one entry, or between two
/// neighbours with `f` the weight of the upper one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BlendPick {
    One(usize),
    Two { prev: usize, cur: usize, f: f64 },
}

/// Looks `v` up in `map` (sorted as written): at or above the last value the last entry,
/// otherwise the first entry whose value is ≥ `v`, blended with its predecessor unless
/// `v` hits it exactly. `None` for an empty map.
pub fn search_blend_map<T>(map: &[(f64, T)], v: f64) -> Option<BlendPick> {
    let last = map.len().checked_sub(1)?;
    if v >= map[last].0 {
        return Some(BlendPick::One(last));
    }
    let cur = map
        .iter()
        .position(|(value, _)| *value >= v)
        .unwrap_or(last);
    if cur == 0 || map[cur].0 == v {
        return Some(BlendPick::One(cur));
    }
    let (pv, cv) = (map[cur - 1].0, map[cur].0);
    let f = (v - pv) / (cv - pv);
    Some(BlendPick::Two {
        prev: cur - 1,
        cur,
        f,
    })
}

/// The weights of an `average` map: each entry value over their single-precision sum
/// (POV-Ray sums them in single precision); all 0 when they sum to 0.
pub fn average_weights(values: impl Iterator<Item = f64> + Clone) -> impl Iterator<Item = f64> {
    let total = values.clone().fold(0.0f32, |t, v| t + v as f32) as f64;
    values.map(move |v| if total == 0.0 { 0.0 } else { v / total })
}

/// POV-Ray keeps many pattern parameters in single precision (`SNGL`): frequency, phase,
/// poly_wave exponent, quilted controls, agate_turb, omega, lambda, a normal's amount and
/// accuracy, and blend-map values. Rounding to it is needed for exact results.
pub fn single(v: f64) -> f64 {
    v as f32 as f64
}

/// `quilted` in a pigment: the cushion-scaled offset from the cell centre, averaged.
fn quilted(q: Vec3, c0: f64, c1: f64) -> f64 {
    let cell = |v: f64| v - v.floor() - 0.5;
    let d = Vec3::new(cell(q.x), cell(q.y), cell(q.z));
    let d = d * noise_normals::quilt_cubic(d.length(), c0, c1);
    (d.x.abs() + d.y.abs() + d.z.abs()) / 3.0
}

/// POV-Ray's `EPSILON`, added before `floor` so boundary points belong to the upper cell.
const EPSILON: f64 = 1e-10;

/// `checker`: parity of the unit cell, 0 or 1.
pub fn checker(p: Vec3) -> f64 {
    let sum = (p.x + EPSILON).floor() + (p.y + EPSILON).floor() + (p.z + EPSILON).floor();
    (sum as i64 & 1) as f64
}

/// `gradient V` with unit V: the projection, wrapped above 1.
pub fn gradient(p: Vec3, axis: Vec3) -> f64 {
    let v = p.dot(axis);
    if v > 1.0 {
        v % 1.0
    } else {
        v
    }
}

/// Fractional part in [0, 1) after truncation toward zero, as POV-Ray's brick code does.
fn frac_pos(v: f64) -> f64 {
    let f = v - v.trunc();
    if f < 0.0 {
        f + 1.0
    } else {
        f
    }
}

/// `brick`: 0 in the mortar, 1 in a brick. Rows of bricks alternate a half-brick offset
/// in x (ends) and z (faces).
pub fn brick(p: Vec3, size: Vec3, mortar: f64) -> f64 {
    let fudge = EPSILON + mortar;
    let (x, y, z) = (p.x + fudge, p.y + fudge, p.z + fudge);
    if frac_pos(y / size.y) <= mortar / size.y {
        return 0.0;
    }
    let odd_row = frac_pos(y / size.y * 0.5) <= 0.5;
    let mortar_x = mortar / size.x;
    let mortar_z = mortar / size.z;
    let end_x = if odd_row {
        frac_pos(x / size.x)
    } else {
        frac_pos(x / size.x + 0.5)
    };
    if end_x <= mortar_x {
        return 0.0;
    }
    let face_z = if odd_row {
        frac_pos(z / size.z + 0.5)
    } else {
        frac_pos(z / size.z)
    };
    if face_z <= mortar_z {
        return 0.0;
    }
    1.0
}

/// `hexagon`: tiles the XZ plane with three colours, values 0, 1, 2. The plane is cut
/// into a 6 × 6 grid of half-triangle blocks (x step 0.5, z step √3/2) in which the
/// colour depends on the block and, for the diagonal blocks, on the side of the diagonal.
pub fn hexagon(p: Vec3) -> f64 {
    const XF: f64 = 0.5;
    const ZF: f64 = 0.866025404;
    let x = p.x.abs();
    // Remap negative z without mirroring (the grid is 6 blocks = 6·√3/2 high).
    let z = if p.z < 0.0 {
        5.196152424 - p.z.abs()
    } else {
        p.z
    };
    let mut xs = x / XF;
    let mut zs = z / ZF;
    xs -= (xs / 6.0).floor() * 6.0;
    zs -= (zs / 6.0).floor() * 6.0;
    let xm = (xs.floor() as i64).rem_euclid(6);
    let zm = (zs.floor() as i64).rem_euclid(6);
    let v = match xm {
        0 | 5 => [0, 1, 1, 2, 2, 0][zm as usize],
        2 | 3 => [2, 2, 0, 0, 1, 1][zm as usize],
        _ => {
            let mut xl = xs - xm as f64;
            let zl = zs - zm as f64;
            if (xm + zm) % 2 == 1 {
                xl = 1.0 - xl;
            }
            if xl == 0.0 {
                xl = 0.0001;
            }
            if zl / xl < 1.0 {
                [0, 2, 1, 0, 2, 1][zm as usize]
            } else {
                [2, 1, 0, 2, 1, 0][zm as usize]
            }
        }
    };
    v as f64
}

/// The keyword of a pattern, for messages (`wood`, `spiral1`, …).
pub fn keyword(p: &Pattern) -> String {
    match p {
        Pattern::Tiling(n) => format!("tiling {n}"),
        _ => p.keyword().to_string(),
    }
}

/// Where a pattern was written, when the AST knows.
pub fn span(p: &Pattern) -> Option<lang::source::Span> {
    match p {
        Pattern::Unsupported { span, .. } => *span,
        Pattern::ImageMap(m)
        | Pattern::BumpMap(m)
        | Pattern::ImagePattern(m)
        | Pattern::MaterialMap(m) => m.span,
        _ => None,
    }
}

/// POV-Ray's `CLIP_DENSITY`: 1 at the centre falling to 0 at distance 1, 0 beyond
/// (and 1 for negative input).
fn clip_density(r: f64) -> f64 {
    if r < 0.0 {
        1.0
    } else if r > 1.0 {
        0.0
    } else {
        1.0 - r
    }
}

/// `radial`: the angle around the y axis as a fraction of a turn, from 0.25.
fn radial(q: Vec3) -> f64 {
    if q.x.abs() < 0.001 && q.z.abs() < 0.001 {
        0.25
    } else {
        0.25 + (q.x.atan2(q.z) + std::f64::consts::PI) / std::f64::consts::TAU
    }
}

/// `square`: four colours on unit squares of the XZ plane.
fn square(q: Vec3) -> f64 {
    let odd_x = q.x.floor() as i64 & 1 == 1;
    let odd_z = q.z.floor() as i64 & 1 == 1;
    match (odd_x, odd_z) {
        (true, true) => 2.0,
        (true, false) => 3.0,
        (false, true) => 1.0,
        (false, false) => 0.0,
    }
}

/// `triangular`: six colours on equilateral triangles of the XZ plane (side 1).
fn triangular(q: Vec3) -> f64 {
    const SQRT3: f64 = 1.732_050_807_568_877_2;
    const SQRT3_2: f64 = 0.866_025_403_784_438_6;
    let mut xs = q.x - 3.0 * (q.x / 3.0).floor();
    let mut zs = q.z - SQRT3 * (q.z / SQRT3).floor();
    let a = xs.floor();
    xs -= a;
    let mirrored = zs >= SQRT3_2;
    if mirrored {
        zs = SQRT3 - zs;
    }
    let k = 1.0 - xs;
    let mut answer = if xs != 0.0 && k != 0.0 {
        match ((zs / xs) < SQRT3, (zs / k) < SQRT3) {
            (true, true) => 0.0,
            (false, true) => 1.0,
            (true, false) => 3.0,
            // Cannot happen below the mirror line; POV-Ray leaves it unset.
            (false, false) => 0.0,
        }
    } else {
        1.0
    };
    answer = if answer as i64 & 1 == 1 {
        (answer + 2.0 * a) % 6.0
    } else {
        (6.0 + answer - 2.0 * a) % 6.0
    };
    if mirrored {
        answer = 5.0 - answer;
    }
    answer
}

/// `cubic`: six colours for the six pyramids around the axes.
fn cubic(q: Vec3) -> f64 {
    let (ax, ay, az) = (q.x.abs(), q.y.abs(), q.z.abs());
    if q.x >= 0.0 && q.x >= ay && q.x >= az {
        0.0
    } else if q.y >= 0.0 && q.y >= ax && q.y >= az {
        1.0
    } else if q.z >= 0.0 && q.z >= ax && q.z >= ay {
        2.0
    } else if q.x < 0.0 && q.x <= -ay && q.x <= -az {
        3.0
    } else if q.y < 0.0 && q.y <= -ax && q.y <= -az {
        4.0
    } else {
        5.0
    }
}

/// Frequency, phase and wave shaping of a continuous pattern value (Evaluate_TPat).
pub fn shape(value: f64, frequency: f64, phase: f64, wave: Wave) -> f64 {
    let (frequency, phase) = (single(frequency), single(phase));
    let mut v = value;
    if frequency != 0.0 {
        v = (v * frequency + phase) % 1.00001;
    }
    if v < 0.0 {
        v -= v.floor();
    }
    match wave {
        Wave::Ramp => v,
        Wave::Sine => (1.0 + noise_patterns::cycloidal(v)) * 0.5,
        Wave::Triangle => noise_patterns::triangle_wave(v),
        Wave::Scallop => noise_patterns::cycloidal(v * 0.5).abs(),
        Wave::Cubic => v * v * (3.0 - 2.0 * v),
        Wave::Poly(e) => v.powf(single(e)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_continuous_patterns() {
        let m = PatternModifiers::default();
        let ctx = NoiseContext::new(2, 10);
        let v = |f: PatternFn, p: Vec3| f.value(p, &m, &ctx);
        assert!((v(PatternFn::Spherical, Vec3::new(0.0, 0.25, 0.0)) - 0.75).abs() < 1e-12);
        assert_eq!(v(PatternFn::Boxed, Vec3::splat(2.0)), 0.0);
        assert!((v(PatternFn::Radial, Vec3::new(0.0, 0.0, -1.0)) - 0.25).abs() < 1e-4);
        assert!((v(PatternFn::Onion, Vec3::new(1.5, 0.0, 0.0)) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn function_patterns_use_the_scene_noise_generator() {
        let opts = lang::ParseOptions {
            pattern_eval: Some(Arc::new(crate::pattern_functions::Patterns)),
            ..lang::ParseOptions::default()
        };
        let text = "#declare F = function { pattern { bozo } }
            sphere { 0, 1 pigment { function { F(x, y, z) } } }";
        let out = lang::parse_str("t.pov", text, &opts);
        let scene = out.scene.expect("parses");
        let Pattern::Function(f) = &scene.objects[0].texture[0].pigment.pattern else {
            panic!("not a function pattern")
        };
        let m = PatternModifiers::default();
        let p = Vec3::new(0.3, 1.7, -2.2);
        let at = |generator| {
            PatternFn::Function(f.clone()).value(p, &m, &NoiseContext::new(generator, 10))
        };
        let expected = |generator| {
            let ctx = lang::function::Context {
                noise_generator: generator,
            };
            f.eval_with(&ctx, &[p.x, p.y, p.z], &mut Vec::new())
        };
        assert_eq!(at(1), expected(1));
        assert_eq!(at(3), expected(3));
        assert_ne!(at(1), at(3));
    }

    #[test]
    fn discrete_tilings_cover_their_colours() {
        let count = |f: fn(Vec3) -> f64, n: usize| {
            let mut seen = vec![false; n];
            for i in 0..400 {
                let p = Vec3::new(
                    (i % 20) as f64 * 0.37 - 3.0,
                    0.0,
                    (i / 20) as f64 * 0.41 - 4.0,
                );
                seen[f(p) as usize] = true;
            }
            seen.iter().filter(|&&s| s).count()
        };
        assert_eq!(count(square, 4), 4);
        assert_eq!(count(triangular, 6), 6);
        assert_eq!(cubic(Vec3::X), 0.0);
        assert_eq!(cubic(-Vec3::Z), 5.0);
    }

    #[test]
    fn shaping_uses_single_precision_frequency_and_phase() {
        let v = shape(0.5, 0.1, 0.3, Wave::Ramp);
        let want = 0.5 * (0.1f32 as f64) + (0.3f32 as f64);
        assert_eq!(v, want);
        assert_ne!(v, 0.5 * 0.1 + 0.3);
        let poly = shape(0.5, 1.0, 0.0, Wave::Poly(1.1));
        assert_eq!(poly, 0.5f64.powf(1.1f32 as f64));
    }

    #[test]
    fn blend_map_search_steps_and_interpolates() {
        let map = [(0.25, 'r'), (0.5, 'g'), (0.5, 'b'), (0.75, 'w')];
        let pick = |v| search_blend_map(&map, v);
        assert_eq!(pick(0.1), Some(BlendPick::One(0)));
        assert_eq!(pick(0.5), Some(BlendPick::One(1)));
        assert_eq!(pick(0.9), Some(BlendPick::One(3)));
        let Some(BlendPick::Two { prev: 2, cur: 3, f }) = pick(0.625) else {
            panic!("{:?}", pick(0.625));
        };
        assert!((f - 0.5).abs() < 1e-12);
        assert_eq!(search_blend_map::<char>(&[], 0.5), None);
    }

    #[test]
    fn keywords_for_messages() {
        assert_eq!(keyword(&Pattern::Checker), "checker");
        assert_eq!(keyword(&Pattern::Gradient(Vec3::X)), "gradient");
    }

    #[test]
    fn checker_parity_and_boundaries() {
        assert_eq!(checker(Vec3::splat(0.5)), 0.0);
        assert_eq!(checker(Vec3::new(1.5, 0.5, 0.5)), 1.0);
        assert_eq!(checker(Vec3::new(-0.5, 0.5, 0.5)), 1.0);
        // a point a hair below a boundary belongs to the upper cell
        assert_eq!(checker(Vec3::new(1.0 - 1e-11, 0.5, 0.5)), 1.0);
    }

    #[test]
    fn gradient_wraps_like_pov() {
        let g = |x: f64| {
            shape(
                gradient(Vec3::new(x, 0.0, 0.0), Vec3::X),
                1.0,
                0.0,
                Wave::Ramp,
            )
        };
        assert!((g(-0.25) - 0.75).abs() < 1e-4);
        assert_eq!(g(1.0), 1.0);
        assert_eq!(g(2.0), 0.0);
    }

    #[test]
    fn brick_default_mortar_and_brick() {
        let size = Vec3::new(8.0, 3.0, 4.5);
        assert_eq!(brick(Vec3::new(4.0, 0.0, 2.0), size, 0.5), 0.0);
        assert_eq!(brick(Vec3::new(4.0, 1.5, 1.0), size, 0.5), 1.0);
        assert_eq!(brick(Vec3::new(4.0, 1.5, 2.0), size, 0.5), 0.0);
    }

    #[test]
    fn hexagon_centre_cell_is_first_colour() {
        assert_eq!(hexagon(Vec3::ZERO), 0.0);
        let values: std::collections::BTreeSet<i64> = (0..40)
            .map(|i| hexagon(Vec3::new(i as f64 * 0.23, 0.0, i as f64 * 0.17)) as i64)
            .collect();
        assert_eq!(values.into_iter().collect::<Vec<_>>(), [0, 1, 2]);
    }
}
