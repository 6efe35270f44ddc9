//! The scene AST: what the interpreter hands the renderer once every directive, macro and
//! expression has been evaluated. Values are final (numbers, not expressions), transforms are
//! already composed in POV-Ray's order, and CSG children and textures already carry the
//! transforms written after them. The renderer never needs to know how a value was spelt.

use crate::math::{Transform, Vec3};
use crate::source::Span;

mod atmosphere;
mod blob;
mod image;
mod mesh;
mod pattern;
mod surfaces;
mod sweep;

pub use mesh::{Mesh, MeshData, MeshFace, MeshUv, NO_INDEX};

pub use blob::{Blob, BlobComponent, BlobShape};
pub use surfaces::{
    BicubicPatch, Container, Isosurface, JuliaFractal, JuliaFunction, Parametric, ShapeFunction,
    SphereSweep, SphereSweepKind, Text,
};

pub use atmosphere::{
    Atmosphere, Charset, Fog, LightPhotons, Media, MediaId, ObjectLighting, ObjectPhotons, Photons,
    Radiosity, Rainbow, Scattering, Subsurface,
};

pub use image::{
    GammaCurve, HeightField, ImageFile, ImageFormat, ImageGamma, ImageMap, ImageSource, ImageUse,
    PaletteEdit,
};
pub use pattern::{
    BlackHole, Crackle, Fractal, FractalKind, MappingWarp, Pattern, PatternModifiers, Pavement,
    Slope, Turbulence, Warp, Wave,
};
pub use sweep::{same_point, Lathe, Prism, Sor, SplineKind, SweepKind};

/// A colour with POV-Ray's five channels: red, green, blue, filter, transmit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Colour {
    pub r: f64,
    pub g: f64,
    pub b: f64,
    pub f: f64,
    pub t: f64,
}

impl Colour {
    pub const BLACK: Colour = Colour::rgb(0.0, 0.0, 0.0);
    pub const WHITE: Colour = Colour::rgb(1.0, 1.0, 1.0);

    pub const fn rgb(r: f64, g: f64, b: f64) -> Colour {
        Colour {
            r,
            g,
            b,
            f: 0.0,
            t: 0.0,
        }
    }
    pub const fn rgbft(r: f64, g: f64, b: f64, f: f64, t: f64) -> Colour {
        Colour { r, g, b, f, t }
    }
    pub fn gray(v: f64) -> Colour {
        Colour::rgb(v, v, v)
    }
    pub fn to_array(self) -> [f64; 5] {
        [self.r, self.g, self.b, self.f, self.t]
    }
    pub fn from_array(a: [f64; 5]) -> Colour {
        Colour::rgbft(a[0], a[1], a[2], a[3], a[4])
    }
    /// POV-Ray's luminance weights (`.gray`, ADC tests).
    pub fn grey(self) -> f64 {
        0.297 * self.r + 0.589 * self.g + 0.114 * self.b
    }
}

/// The whole scene after parsing.
#[derive(Clone, Debug)]
pub struct Scene {
    pub camera: Camera,
    pub lights: Vec<Light>,
    pub objects: Vec<Object>,
    pub global: GlobalSettings,
    /// `background { C }`, kept as written (five channels); default `<0,0,0,0,1>`.
    pub background: Colour,
    /// The last `sky_sphere { … }` of the scene, if any.
    pub sky_sphere: Option<SkySphere>,
    /// Fogs, rainbows and media (atmospheric and interior).
    pub atmosphere: Atmosphere,
    /// The language version in force at the end of parsing (3.7 → 3.7).
    pub language_version: f64,
    /// Whether any `#version` directive was seen. Without one POV-Ray renders as 3.62:
    /// no gamma handling and the legacy transparency formula.
    pub version_set: bool,
}

impl Scene {
    /// POV-Ray's `EffectiveLanguageVersion`, ×100 (370, 362, …).
    pub fn effective_version(&self) -> u32 {
        if self.version_set {
            (self.language_version * 100.0 + 0.5) as u32
        } else {
            362
        }
    }
}

/// `sky_sphere { pigment {…} … [emission C] [transforms] }`.
#[derive(Clone, Debug)]
pub struct SkySphere {
    /// As written: the **last** one is the outermost layer. Each keeps its own transform.
    pub pigments: Vec<Pigment>,
    /// RGB, default white.
    pub emission: Colour,
    /// The sky sphere's own transforms; the ray direction goes through its inverse before
    /// the pigments' own transforms.
    pub transform: Transform,
}

#[derive(Clone, Debug)]
pub struct GlobalSettings {
    /// `None` when the scene never set `assumed_gamma`.
    pub assumed_gamma: Option<f64>,
    /// Already clamped to 1..=256.
    pub max_trace_level: u32,
    pub adc_bailout: f64,
    pub ambient_light: Colour,
    pub irid_wavelength: Colour,
    pub noise_generator: u32,
    pub number_of_waves: u32,
    /// A `radiosity {}` block was given (its settings are not kept). POV-Ray 3.7 then
    /// ignores `ambient` at the default quality (+Q9), even without computing radiosity.
    pub radiosity: bool,
    /// The settings of the last `radiosity {}` block, if any.
    pub radiosity_settings: Option<Radiosity>,
    /// `photons {}`, if given.
    pub photons: Option<Photons>,
    /// `subsurface {}`, if given.
    pub subsurface: Option<Subsurface>,
    pub charset: Charset,
    /// `hf_gray_16`: 3.7 accepts it only as an output option and ignores it here.
    pub hf_gray_16: bool,
    pub mm_per_unit: f64,
}

impl Default for GlobalSettings {
    fn default() -> Self {
        GlobalSettings {
            assumed_gamma: None,
            max_trace_level: 5,
            adc_bailout: 1.0 / 255.0,
            ambient_light: Colour::WHITE,
            irid_wavelength: Colour::rgb(0.70, 0.52, 0.48),
            noise_generator: 2,
            number_of_waves: 10,
            radiosity: false,
            radiosity_settings: None,
            photons: None,
            subsurface: None,
            charset: Charset::default(),
            hf_gray_16: false,
            mm_per_unit: 10.0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CameraKind {
    Perspective,
    Orthographic,
    Fisheye,
    UltraWideAngle,
    Omnimax,
    Panoramic,
    Spherical,
    Cylinder(u8),
}

/// A camera with POV-Ray's fixed-order resolution already done (§4.4 of the brief):
/// `angle` and `look_at` are folded into the four vectors, and the camera's own
/// transforms are applied to them.
#[derive(Clone, Debug)]
pub struct Camera {
    pub kind: CameraKind,
    pub location: Vec3,
    pub direction: Vec3,
    pub right: Vec3,
    pub up: Vec3,
    /// Only meaningful for the non-perspective projections that take an angle.
    pub angle: Option<f64>,
    pub span: Option<Span>,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            kind: CameraKind::Perspective,
            location: Vec3::ZERO,
            direction: Vec3::Z,
            right: Vec3::new(1.33, 0.0, 0.0),
            up: Vec3::Y,
            angle: None,
            span: None,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum LightKind {
    Point,
    /// `radius` and `falloff` are the half-angles in degrees as written (POV-Ray stores their
    /// cosines); `tightness` as written.
    Spot {
        radius: f64,
        falloff: f64,
        tightness: f64,
    },
    /// `radius` and `falloff` are distances from the axis; cylinder lights are also `parallel`.
    Cylinder {
        radius: f64,
        falloff: f64,
        tightness: f64,
    },
}

#[derive(Clone, Debug)]
pub struct AreaLight {
    pub axis1: Vec3,
    pub axis2: Vec3,
    pub size1: u32,
    pub size2: u32,
    /// Adaptive subdivision level; POV-Ray's default when `adaptive` is not given is 100.
    pub adaptive: u32,
    pub jitter: bool,
    pub circular: bool,
    pub orient: bool,
}

#[derive(Clone, Debug)]
pub struct Light {
    pub location: Vec3,
    /// RGB only; filter and transmit are dropped at parse time.
    pub colour: Colour,
    pub kind: LightKind,
    pub point_at: Vec3,
    pub parallel: bool,
    /// `shadowless`: no shadow rays and no highlights.
    pub shadowless: bool,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub area: Option<AreaLight>,
    pub media_interaction: bool,
    pub media_attenuation: bool,
    /// `photons { … }` of the light, if given.
    pub photons: Option<LightPhotons>,
    /// `looks_like { obj }`, already moved to the light's location and flagged `no_shadow`.
    /// Only set on lights held in identifiers or CSG: when the scene is assembled the object
    /// is moved to `Scene::objects`, so the renderer always sees `None` here.
    pub looks_like: Option<Box<Object>>,
    pub span: Option<Span>,
}

impl Light {
    pub fn point(location: Vec3, colour: Colour) -> Light {
        Light {
            location,
            colour,
            kind: LightKind::Point,
            point_at: Vec3::Z,
            parallel: false,
            shadowless: false,
            fade_distance: 0.0,
            fade_power: 0.0,
            area: None,
            media_interaction: true,
            media_attenuation: false,
            photons: None,
            looks_like: None,
            span: None,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOp {
    Union,
    Merge,
    Intersection,
    /// Stored as an intersection whose later children are already inverted, as POV-Ray
    /// does at parse time; kept distinct only for messages and statistics.
    Difference,
}

/// Canonical shapes. Parameters are in object space; `Object::transform` maps them to the
/// world. Shapes that POV-Ray itself stores canonically (torus, …) keep their canonical form.
#[derive(Clone, Debug)]
pub enum Shape {
    Sphere {
        center: Vec3,
        radius: f64,
    },
    /// `plane { N, d }`: `normal` is unit length; the surface is `normal·P = distance`.
    Plane {
        normal: Vec3,
        distance: f64,
    },
    /// Corners sorted per axis.
    Box {
        min: Vec3,
        max: Vec3,
    },
    Cylinder {
        base: Vec3,
        cap: Vec3,
        radius: f64,
        open: bool,
    },
    Cone {
        base: Vec3,
        base_radius: f64,
        cap: Vec3,
        cap_radius: f64,
        open: bool,
    },
    Torus {
        major: f64,
        minor: f64,
        sturm: bool,
    },
    /// `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }`: the surface
    /// `A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0`; inside where
    /// the left side is ≤ 0. `a` = (A, B, C) for (x², y², z²), `b` = (D, E, F) for
    /// (xy, xz, yz), `c` = (G, H, I) for (x, y, z), `d` = J.
    Quadric {
        a: Vec3,
        b: Vec3,
        c: Vec3,
        d: f64,
    },
    /// `poly { N, <…> }`, `cubic { <…> }` (order 3), `quartic { <…> }` (order 4): the
    /// surface `Σ c·xⁱ yʲ zᵏ = 0` (i + j + k ≤ order), inside where the sum is below 1e-4.
    /// `coefficients` has (N+1)(N+2)(N+3)/6 entries in POV-Ray's order: i from N down to 0,
    /// then j from N−i down to 0, then k from N−i−j down to 0 (x⁴, x³y, x³z, x³, x²y², …, 1).
    Poly {
        order: u32,
        coefficients: Vec<f64>,
        sturm: bool,
    },
    Disc {
        center: Vec3,
        normal: Vec3,
        radius: f64,
        hole_radius: f64,
    },
    Triangle {
        a: Vec3,
        b: Vec3,
        c: Vec3,
    },
    SmoothTriangle {
        a: Vec3,
        na: Vec3,
        b: Vec3,
        nb: Vec3,
        c: Vec3,
        nc: Vec3,
    },
    /// Children are in **world space**: transforms written on the CSG are applied to every
    /// child (and its textures) at parse time, so the CSG object's own `transform` stays the
    /// identity. A child without texture has inherited the parent's (or the default) one.
    /// A degenerate `triangle` is read as an empty union.
    Csg {
        op: CsgOp,
        children: Vec<Object>,
    },
    /// `mesh` and `mesh2`.
    Mesh(Box<Mesh>),
    /// `lathe { … }`: a 2-D spline turned about the y axis.
    Lathe(Lathe),
    /// `sor { … }`: a surface of revolution, r² a cubic in y.
    Sor(Sor),
    /// `prism { … }`: a 2-D outline swept along y.
    Prism(Prism),
    /// `superellipsoid { <e, n> }`: `(|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1`.
    Superellipsoid {
        e: f64,
        n: f64,
    },
    /// `blob { … }` (see [`Blob`]).
    Blob(Box<Blob>),
    /// The shapes of `ast::surfaces` (the renderer draws the sphere sweep and the bicubic
    /// patch, and warns about the others).
    Isosurface(Box<Isosurface>),
    Parametric(Box<Parametric>),
    JuliaFractal(Box<JuliaFractal>),
    BicubicPatch(Box<BicubicPatch>),
    SphereSweep(Box<SphereSweep>),
    /// `ovus { bottom_radius, top_radius }` with `top_radius < 2 · bottom_radius` (POV-Ray
    /// replaces any other ovus by a sphere).
    Ovus {
        bottom_radius: f64,
        top_radius: f64,
    },
    Text(Box<Text>),
    /// `height_field { … }`: x and z over [0, 1], heights over [0, 1].
    HeightField(Box<HeightField>),
    /// A light source written inside a CSG or an object identifier. When the scene is
    /// assembled every such light is moved to `Scene::lights`, except the lights of a
    /// light group (`ObjectFlags::light_group`), which stay among its children.
    Light(Box<Light>),
    /// A shape the interpreter parsed but the AST has no form for yet. The renderer warns
    /// once per `keyword` and location and leaves it out.
    Unsupported {
        keyword: String,
    },
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ObjectFlags {
    /// Flips the inside test of a leaf. Never set on a CSG: `inverse` on a CSG is applied
    /// by the parser to its children and operation (De Morgan), as POV-Ray does.
    pub inverse: bool,
    pub hollow: bool,
    pub no_shadow: bool,
    pub no_image: bool,
    pub no_reflection: bool,
    pub no_radiosity: bool,
    pub double_illuminate: bool,
    /// A `light_group { … }`: a union whose `Shape::Light` children stay in it and light
    /// only the group's objects.
    pub light_group: bool,
    /// Scene lights do not light this object (`global_lights off`, a light group's
    /// default): set on a light group and on everything inside it.
    pub no_global_lights: bool,
    /// `uv_mapping`: textures are looked up at the surface's (u, v, 0) and do not follow
    /// the object's transforms.
    pub uv_mapping: bool,
}

#[derive(Clone, Debug)]
pub struct Object {
    pub shape: Shape,
    /// Object space → world.
    pub transform: Transform,
    /// Layered texture, **top layer first**. Empty only for CSG parents whose children carry
    /// their own; after post-processing every leaf has at least one layer.
    pub texture: Vec<Texture>,
    pub interior_texture: Option<Vec<Texture>>,
    /// Every object has one (POV-Ray's `Post_Process`); a CSG child that was given none
    /// (or only the default one) has the parent's.
    pub interior: Interior,
    pub flags: ObjectFlags,
    pub clipped_by: Vec<Object>,
    pub bounded_by: Vec<Object>,
    /// `photons { … }` and `radiosity { importance }`.
    pub lighting: ObjectLighting,
    /// Where the object statement starts, for diagnostics and `explain`.
    pub span: Option<Span>,
}

/// A declared `material { … }`: what `material { Ident }` puts on an object.
#[derive(Clone, Debug, Default)]
pub struct Material {
    pub texture: Vec<Texture>,
    pub interior_texture: Option<Vec<Texture>>,
    pub interior: Interior,
}

/// One texture layer.
#[derive(Clone, Debug)]
pub struct Texture {
    pub pigment: Pigment,
    pub normal: Option<Normal>,
    pub finish: Finish,
    /// A patterned texture (`texture { PATTERN … texture_map {…} }` or
    /// `texture { checker texture {…} texture {…} }`): then `pigment`, `normal` and
    /// `finish` are unused and each point takes the textures the pattern picks.
    pub pattern: Option<Box<TexturePattern>>,
}

/// The pattern of a patterned texture. As for pigments, the entries are evaluated at the
/// warped point (see `PatternModifiers`), their own transforms coming on top; each entry
/// is a layered texture, top layer first.
#[derive(Clone, Debug)]
pub struct TexturePattern {
    pub pattern: Pattern,
    /// The textures of a pattern that picks by index (`checker`, `hexagon`, `brick`, …).
    pub list: Vec<Vec<Texture>>,
    /// `texture_map { [v texture_body] … }`, sorted as written.
    pub map: Vec<(f64, Vec<Texture>)>,
    pub modifiers: PatternModifiers,
    /// Texture space → world.
    pub transform: Transform,
}

/// A pigment: a pattern with what each pattern value maps to.
#[derive(Clone, Debug)]
pub struct Pigment {
    pub pattern: Pattern,
    /// Colours of a pattern that picks by index (`checker A, B`, `hexagon A, B, C`, `brick`).
    pub list: Vec<PigmentEntry>,
    /// Colour or pigment map for continuous patterns, sorted as written. Pigments in `list`
    /// and `map` are evaluated at this pigment's texture-space point (their own transforms
    /// come on top), so transforming this pigment moves them too.
    pub map: Vec<(f64, PigmentEntry)>,
    pub modifiers: PatternModifiers,
    /// Texture space → world (pattern lookup goes through the inverse).
    pub transform: Transform,
}

impl Pigment {
    pub fn solid(c: Colour) -> Pigment {
        Pigment {
            pattern: Pattern::Solid(c),
            list: Vec::new(),
            map: Vec::new(),
            modifiers: PatternModifiers::default(),
            transform: Transform::IDENTITY,
        }
    }
}

#[derive(Clone, Debug)]
pub enum PigmentEntry {
    Colour(Colour),
    Pigment(Box<Pigment>),
}

#[derive(Clone, Debug)]
pub struct Normal {
    pub pattern: Pattern,
    pub amount: f64,
    pub modifiers: PatternModifiers,
    pub transform: Transform,
    /// `normal_map` or `slope_map`, sorted as written; `NormalMap::None` without one.
    pub map: NormalMap,
    /// `accuracy` (POV-Ray's delta of the sampling tetrahedron), default 0.02.
    pub accuracy: f64,
    /// `no_bump_scale` (on the normal, or on the texture holding it): the normal is not
    /// normalised as it is turned into and out of pattern space, so the bumps' depth
    /// follows the pattern's scale.
    pub no_bump_scale: bool,
}

impl Default for Normal {
    /// A normal with no pattern (no perturbation) and POV-Ray's defaults.
    fn default() -> Self {
        Normal {
            pattern: Pattern::Solid(Colour::BLACK),
            amount: 0.5,
            modifiers: PatternModifiers::default(),
            transform: Transform::IDENTITY,
            map: NormalMap::None,
            accuracy: 0.02,
            no_bump_scale: false,
        }
    }
}

/// What a normal pattern's value maps to.
#[derive(Clone, Debug, Default)]
pub enum NormalMap {
    #[default]
    None,
    /// `normal_map { [v normal_body] … }`: each normal is looked up at this normal's
    /// pattern-space point, as pigment maps are. A list pattern's normals
    /// (`checker normal {…} normal {…}`) are stored here too, with the cell indices
    /// 0, 1, 2 … as values, as POV-Ray does.
    Normals(Vec<(f64, Normal)>),
    /// `slope_map { [v <height, slope>] … }`.
    Slopes(Vec<(f64, [f64; 2])>),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reflection {
    pub min: Colour,
    pub max: Colour,
    pub fresnel: bool,
    pub falloff: f64,
    /// Stored as 1/exponent, as POV-Ray stores it.
    pub inv_exponent: f64,
    pub metallic: f64,
}

impl Default for Reflection {
    fn default() -> Self {
        Reflection {
            min: Colour::BLACK,
            max: Colour::BLACK,
            fresnel: false,
            falloff: 1.0,
            inv_exponent: 1.0,
            metallic: 0.0,
        }
    }
}

/// Finish with POV-Ray 3.7's defaults (§1.1 of the brief).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Finish {
    pub ambient: Colour,
    pub emission: Colour,
    pub diffuse: f64,
    pub diffuse_back: f64,
    pub brilliance: f64,
    pub phong: f64,
    pub phong_size: f64,
    pub specular: f64,
    /// As written (`roughness 0.05`); the exponent is its reciprocal, except that
    /// `roughness 0` (warned) gives exponent 0 as in POV-Ray.
    pub roughness: f64,
    pub metallic: f64,
    pub crand: f64,
    pub reflection: Reflection,
    pub conserve_energy: bool,
    pub irid: f64,
    pub irid_thickness: f64,
    pub irid_turbulence: f64,
    /// `ior`/`caustics`/`refraction` written in the finish (old syntax). The parser moves
    /// them to the object's interior when the object is complete; the renderer ignores them.
    pub legacy_ior: Option<f64>,
    pub legacy_caustics: Option<f64>,
    pub legacy_refraction: Option<f64>,
}

impl Default for Finish {
    fn default() -> Self {
        Finish {
            ambient: Colour::gray(0.1),
            emission: Colour::BLACK,
            diffuse: 0.6,
            diffuse_back: 0.0,
            brilliance: 1.0,
            phong: 0.0,
            phong_size: 40.0,
            specular: 0.0,
            roughness: 0.05,
            metallic: 0.0,
            crand: 0.0,
            reflection: Reflection::default(),
            conserve_energy: false,
            irid: 0.0,
            irid_thickness: 0.0,
            irid_turbulence: 0.0,
            legacy_ior: None,
            legacy_caustics: None,
            legacy_refraction: None,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interior {
    pub ior: f64,
    /// As written; POV-Ray's renderer uses `caustics * 45`.
    pub caustics: f64,
    pub dispersion: f64,
    pub dispersion_samples: u32,
    pub fade_distance: f64,
    pub fade_power: f64,
    pub fade_colour: Colour,
    /// Old `refraction` keyword factor.
    pub refraction: f64,
    /// `media { … }` statements, as an entry of `Atmosphere::interior_media`.
    pub media: Option<MediaId>,
}

impl Default for Interior {
    fn default() -> Self {
        Interior {
            ior: 1.0,
            caustics: 0.0,
            dispersion: 1.0,
            dispersion_samples: 7,
            fade_distance: 0.0,
            fade_power: 0.0,
            fade_colour: Colour::BLACK,
            refraction: 1.0,
            media: None,
        }
    }
}
