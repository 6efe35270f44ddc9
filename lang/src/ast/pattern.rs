//! Patterns: what a pigment, normal or patterned texture evaluates (`Pattern` and the
//! parameters of its kinds), and the modifiers every pattern shares: wave shaping,
//! turbulence and warps (`PatternModifiers`).

use super::{Colour, ImageMap, Object, Pigment};
use crate::function::Function;
use crate::math::{Transform, Vec3};
use crate::source::Span;
use std::path::PathBuf;
use std::sync::Arc;

/// A pattern's identity and its own parameters. Wave shaping, turbulence and warps are in
const BLUE: Colour = Colour::rgb(0.0, 0.0, 1.0);
const GREEN: Colour = Colour::rgb(0.0, 1.0, 0.0);
const RED: Colour = Colour::rgb(1.0, 0.0, 0.0);
const MORTAR: Colour = Colour::rgb(0.5, 0.5, 0.5);
const BRICK: Colour = Colour::rgb(0.6, 0.15, 0.15);
/// POV-Ray's default list of triangular and cubic; square takes the first four.
const SIX: [Colour; 6] = [
    RED,
    GREEN,
    BLUE,
    Colour::rgb(1.0, 1.0, 0.0),
    Colour::rgb(0.0, 1.0, 1.0),
    Colour::rgb(1.0, 0.0, 1.0),
];

impl Pattern {
    /// POV-Ray's default colours of a pattern that picks by index (pigment.cpp); empty for
    /// every other pattern. A list written in the scene overrides them entry by entry.
    pub fn default_list(&self) -> &'static [Colour] {
        match self {
            Pattern::Checker | Pattern::Object(_) => &[BLUE, GREEN],
            Pattern::Hexagon => &[BLUE, GREEN, RED],
            Pattern::Brick { .. } => &[MORTAR, BRICK],
            Pattern::Square => &SIX[..4],
            Pattern::Triangular | Pattern::Cubic => &SIX,
            _ => &[],
        }
    }
}

/// `PatternModifiers`.
#[derive(Clone, Debug)]
pub enum Pattern {
    Solid(Colour),
    Checker,
    Hexagon,
    /// `mortar` as written (POV-Ray stores it less 2e-10).
    Brick {
        size: Vec3,
        mortar: f64,
    },
    Gradient(Vec3),
    /// A pattern the interpreter parsed but the AST has no form for yet.
    Unsupported {
        keyword: String,
        span: Option<Span>,
    },
    /// `agate [agate_turb F]` (default 1). Agate always has a classic turbulence
    /// (`PatternModifiers::turbulence`), whose octaves/omega/lambda it uses itself.
    Agate {
        turb_scale: f64,
    },
    Aoi,
    /// `average`: the weighted mean of the map's pigments, normals or textures (weights
    /// are the entry values).
    Average,
    Boxed,
    Bozo,
    Bumps,
    Cells,
    Crackle(Crackle),
    /// Six-valued discrete pattern (values 0..=5).
    Cubic,
    Cylindrical,
    Dents,
    /// Normal-only: `facets [coords F] [size F] [metric V]` (metric keeps its x).
    Facets {
        coords: f64,
        size: f64,
        metric: f64,
    },
    Granite,
    /// `mandel`, `julia` and `magnet` fractals.
    Fractal(Fractal),
    Leopard,
    Marble,
    Onion,
    /// `pavement` with its options as written (already range-reduced as POV-Ray does).
    Pavement(Pavement),
    /// `pigment_pattern { PIGMENT }`: the grey value of the pigment's colour.
    PigmentPattern(Box<Pigment>),
    Planar,
    /// `quilted [control0 F] [control1 F]` (both default 1).
    Quilted {
        control0: f64,
        control1: f64,
    },
    Radial,
    Ripples,
    Spherical,
    /// `spiral1 ARMS` (stored as POV-Ray's `short`).
    Spiral1 {
        arms: i32,
    },
    Spiral2 {
        arms: i32,
    },
    Spotted,
    /// Four-valued discrete pattern (values 0..=3).
    Square,
    /// `tiling N`, N in 1..=27.
    Tiling(u32),
    /// Six-valued discrete pattern (values 0..=5).
    Triangular,
    Waves,
    Wood,
    Wrinkles,
    /// `image_map { … }`: a pigment whose colours are the image's.
    ImageMap(Box<ImageMap>),
    /// `bump_map { … }`: a normal from the image's heights.
    BumpMap(Box<ImageMap>),
    /// `image_pattern { … }`: the image's grey (or alpha) value as a pattern.
    ImagePattern(Box<ImageMap>),
    /// `texture { material_map { … texture {…}… } }`: the image's palette index (or grey
    /// level) picks one of the textures, the pattern's list.
    MaterialMap(Box<ImageMap>),
    /// `function { EXPR }`: a user function of x, y, z; values above 1 wrap (fmod 1).
    Function(Arc<Function>),
    /// `object { OBJECT A, B }`: 1 inside the object, 0 outside (picks from the list).
    Object(Box<Object>),
    /// `slope V` or `slope { [point_at] V [, LO, HI] [altitude A [, LO, HI]] }`, already
    /// reduced as POV-Ray's parser does.
    Slope(Slope),
    /// `density_file df3 "FILE" [interpolate N]`: the file as the parser found it (the
    /// renderer reads it) and the interpolation (0 none, 1 trilinear, else tricubic).
    DensityFile {
        path: PathBuf,
        interpolate: i32,
    },
    /// `uv_mapping BODY` inside a pigment, normal or texture: the block's single entry
    /// (`Pigment::list[0]`, `NormalMap::Normals[0]` or `TexturePattern::list[0]`, which
    /// took the rest of the block, transforms included) is looked up at the hit's
    /// surface point (u, v, 0). This block's own transform and modifiers are unused, so
    /// transforms applied to it later (an object's) do not move the entry.
    UvMapping,
}

impl Pattern {
    /// The pattern's keyword, for messages.
    pub fn keyword(&self) -> &str {
        match self {
            Pattern::Solid(_) => "color",
            Pattern::Checker => "checker",
            Pattern::Hexagon => "hexagon",
            Pattern::Brick { .. } => "brick",
            Pattern::Gradient(_) => "gradient",
            Pattern::Unsupported { keyword, .. } => keyword,
            Pattern::Agate { .. } => "agate",
            Pattern::Aoi => "aoi",
            Pattern::Average => "average",
            Pattern::Boxed => "boxed",
            Pattern::Bozo => "bozo",
            Pattern::Bumps => "bumps",
            Pattern::Cells => "cells",
            Pattern::Crackle(_) => "crackle",
            Pattern::Cubic => "cubic",
            Pattern::Cylindrical => "cylindrical",
            Pattern::Dents => "dents",
            Pattern::Facets { .. } => "facets",
            Pattern::Granite => "granite",
            Pattern::Fractal(f) => f.kind.keyword(),
            Pattern::Leopard => "leopard",
            Pattern::Marble => "marble",
            Pattern::Onion => "onion",
            Pattern::Pavement(_) => "pavement",
            Pattern::PigmentPattern(_) => "pigment_pattern",
            Pattern::Planar => "planar",
            Pattern::Quilted { .. } => "quilted",
            Pattern::Radial => "radial",
            Pattern::Ripples => "ripples",
            Pattern::Spherical => "spherical",
            Pattern::Spiral1 { .. } => "spiral1",
            Pattern::Spiral2 { .. } => "spiral2",
            Pattern::Spotted => "spotted",
            Pattern::Square => "square",
            Pattern::Tiling(_) => "tiling",
            Pattern::Triangular => "triangular",
            Pattern::Waves => "waves",
            Pattern::Wood => "wood",
            Pattern::Wrinkles => "wrinkles",
            Pattern::ImageMap(_) => "image_map",
            Pattern::BumpMap(_) => "bump_map",
            Pattern::ImagePattern(_) => "image_pattern",
            Pattern::MaterialMap(_) => "material_map",
            Pattern::Function(_) => "function",
            Pattern::DensityFile { .. } => "density_file",
            Pattern::Slope(_) => "slope",
            Pattern::Object(_) => "object",
            Pattern::UvMapping => "uv_mapping",
        }
    }
}

/// The `slope` pattern after POV-Ray's parsing: `direction` (unit, or the point itself
/// with `point_at`) and `altitude` (unit or zero); `slope_len` + `altitude_len` = 1 are
/// their weights; the ranges are `(low, high − low)`, `(0, 0)` when not given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slope {
    pub direction: Vec3,
    pub point_at: bool,
    pub slope_range: (f64, f64),
    pub altitude: Vec3,
    pub altitude_range: (f64, f64),
    pub slope_len: f64,
    pub altitude_len: f64,
}

/// `crackle [form V] [metric V] [offset F] [solid]`; metric keeps only its x.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crackle {
    pub form: Vec3,
    pub metric: f64,
    pub offset: f64,
    pub solid: bool,
}

impl Default for Crackle {
    fn default() -> Self {
        Crackle {
            form: Vec3::new(-1.0, 1.0, 0.0),
            metric: 2.0,
            offset: 0.0,
            solid: false,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FractalKind {
    Mandel,
    /// `julia <re, im>, ITERATIONS`
    Julia {
        c: [f64; 2],
    },
    /// `magnet 1|2 mandel ITERATIONS` (`julia: None`) or `magnet 1|2 julia <re, im>, ITERATIONS`.
    Magnet {
        formula: u8,
        julia: Option<[f64; 2]>,
    },
}

impl FractalKind {
    pub fn keyword(&self) -> &'static str {
        match self {
            FractalKind::Mandel => "mandel",
            FractalKind::Julia { .. } => "julia",
            FractalKind::Magnet { .. } => "magnet",
        }
    }
}

/// A fractal pattern. `exponent` is 2..=33 (other values fall back to 2 with a warning,
/// as in POV-Ray); exterior/interior are `(type, factor)`, defaults `(1, 1)` and `(0, 1)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fractal {
    pub kind: FractalKind,
    pub iterations: u32,
    pub exponent: u32,
    pub exterior: (u32, f64),
    pub interior: (u32, f64),
}

/// `pavement`: defaults sides 3, tiles 1, pattern 1, exterior/interior/form 0; the parser
/// validates the combination and reduces exterior, interior and form as POV-Ray does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pavement {
    pub sides: u32,
    pub tiles: u32,
    pub pattern: u32,
    pub exterior: u32,
    pub interior: u32,
    pub form: u32,
}

impl Default for Pavement {
    fn default() -> Self {
        Pavement {
            sides: 3,
            tiles: 1,
            pattern: 1,
            exterior: 0,
            interior: 0,
            form: 0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wave {
    Ramp,
    Sine,
    Triangle,
    Scallop,
    Cubic,
    Poly(f64),
}

/// How a pattern value is shaped and where the pattern is looked up.
///
/// Lookup order for a point in the pigment's (or normal's) space: first the inverse of
/// its `transform` (the transforms written after the last warp), then `warps` from the
/// **last** to the first, then the classic `turbulence` (POV-Ray keeps it innermost,
/// wherever it was written; marble and wood apply it themselves), then the pattern.
/// Pigments in the list or map are evaluated at that final, warped point (POV-Ray's
/// `Compute_Pigment`), their own transforms and warps coming on top.
#[derive(Clone, Debug)]
pub struct PatternModifiers {
    pub frequency: f64,
    pub phase: f64,
    pub wave: Wave,
    /// Classic turbulence (`turbulence`, `octaves`, `omega`, `lambda` outside `warp {}`).
    pub turbulence: Option<Turbulence>,
    /// `warp {…}` blocks and the transforms between them, in written order. Empty when
    /// no warp was written: then every transform is in the pigment's `transform`.
    pub warps: Vec<Warp>,
    /// The pattern's own `noise_generator` (1..=3); 0 = the scene's.
    pub noise_generator: u32,
}

impl Default for PatternModifiers {
    fn default() -> Self {
        PatternModifiers {
            frequency: 1.0,
            phase: 0.0,
            wave: Wave::Ramp,
            turbulence: None,
            warps: Vec::new(),
            noise_generator: 0,
        }
    }
}

/// One pattern-space operation of `PatternModifiers::warps`.
#[derive(Clone, Debug)]
pub enum Warp {
    /// Transforms written between warps (composed while consecutive); the point goes
    /// through the inverse.
    Transform(Transform),
    /// `warp { turbulence V [octaves] [omega] [lambda] }`.
    Turbulence(Turbulence),
    /// `warp { repeat V [offset V] [flip V] }`: `axis` 0..=2, `width` its component of V,
    /// `flip` components are -1 (flip) or 1.
    Repeat {
        axis: usize,
        width: f64,
        offset: Vec3,
        flip: Vec3,
    },
    BlackHole(BlackHole),
    /// `warp { cylindrical | spherical | toroidal … }`: orientation (unit, default z),
    /// `dist_exp` (default 0) and, for toroidal, `major_radius` (default 1).
    Mapping {
        kind: MappingWarp,
        orientation: Vec3,
        dist_exp: f64,
        major_radius: f64,
    },
    /// `warp { planar [V, offset] }`: orientation unit (default z), offset default 0.
    Planar {
        orientation: Vec3,
        offset: f64,
    },
    Cubic,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MappingWarp {
    Cylindrical,
    Spherical,
    Toroidal,
}

/// `warp { black_hole C, R [strength S] [falloff F] [inverse] [type T] [repeat V]
/// [turbulence V] }`, after POV-Ray's parameter checks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlackHole {
    pub center: Vec3,
    pub radius: f64,
    pub strength: f64,
    pub falloff: f64,
    pub inverse: bool,
    pub kind: i32,
    pub repeat: Option<Vec3>,
    pub uncertainty: Option<Vec3>,
}

/// Turbulence: `amount` (the `turbulence` vector), octaves (clamped to 1..=10), omega and
/// lambda. Values are as written; POV-Ray keeps omega and lambda (like a pattern's
/// frequency, phase, poly_wave exponent, agate_turb, mortar and quilted controls, and a
/// normal's amount) in single precision, which the renderer must round to for exact
/// results.
#[derive(Clone, Debug)]
pub struct Turbulence {
    pub amount: Vec3,
    pub octaves: u32,
    pub omega: f64,
    pub lambda: f64,
}
