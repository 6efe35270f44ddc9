//! Fog along a ray segment (POV-Ray 3.7's `ComputeFog`): constant fog (`fog_type 1`) and
//! ground fog (`fog_type 2`, denser below `fog_offset` and thinning with height over
//! `fog_alt`), optionally modulated by turbulence. Several fogs combine: their
//! transmittances multiply and their colours add, each weighted by what it absorbs.

use crate::colour::Rgb;
use crate::math::{Ray, Vec3};
use crate::trace::{TraceColour, EPSILON};
use lang::ast::{self, Colour};
use lang::noise::{turbulence, Octaves};

const GROUND_FOG: i64 = 2;
/// How far a ray that hits nothing is taken to go (POV-Ray's `BOUND_HUGE`): ground fog
/// seen upwards then keeps a finite transmittance, as in POV-Ray.
pub const MISS_DEPTH: f64 = 2.0e10;

/// The fogs over one ray segment: what is behind them is seen multiplied by `through`,
/// and they add `added` of their own colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogEffect {
    pub through: Rgb,
    pub added: Rgb,
}

impl FogEffect {
    pub fn apply(&self, c: TraceColour) -> TraceColour {
        TraceColour {
            rgb: self.added + self.through * c.rgb,
            t: c.t * self.through.grey(),
        }
    }
}

/// One fog, ready for tracing.
#[derive(Clone, Debug)]
struct FogLayer {
    ground: bool,
    distance: f64,
    colour: Colour,
    offset: f64,
    alt: f64,
    up: Vec3,
    /// Turbulence scale per axis, octave parameters and depth.
    turbulence: Option<(Vec3, Octaves)>,
    turb_depth: f64,
}

/// Every fog of the scene (those with distance 0 have no effect and are dropped).
#[derive(Clone, Debug, Default)]
pub struct Fogs {
    layers: Vec<FogLayer>,
    noise_generator: u32,
}

impl Fogs {
    pub fn new(fogs: &[ast::Fog], noise_generator: u32) -> Fogs {
        let layers = fogs
            .iter()
            .filter(|f| f.distance.abs() > EPSILON)
            .map(|f| FogLayer {
                ground: f.fog_type == GROUND_FOG,
                distance: f.distance,
                colour: f.colour,
                offset: f.fog_offset,
                alt: f.fog_alt,
                up: f.up,
                turbulence: f.turbulence.as_ref().map(|t| {
                    let o = Octaves {
                        octaves: t.octaves,
                        omega: t.omega,
                        lambda: t.lambda,
                    };
                    (t.amount, o)
                }),
                turb_depth: f.turb_depth,
            })
            .collect();
        Fogs {
            layers,
            noise_generator,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.layers.is_empty()
    }

    /// `c` as seen through the fogs over the first `depth` units of `ray` ([`MISS_DEPTH`]
    /// for a ray that escaped). Shadow rays (`shadow`) are only attenuated, not coloured.
    pub fn apply(&self, ray: &Ray, depth: f64, c: TraceColour, shadow: bool) -> TraceColour {
        self.effect(ray, depth, shadow).apply(c)
    }

    /// What the fogs do over the first `depth` units of `ray`, as a filter and an added
    /// colour (see [`Fogs::apply`]).
    pub fn effect(&self, ray: &Ray, depth: f64, shadow: bool) -> FogEffect {
        let mut through = Rgb::WHITE;
        let mut added = Rgb::BLACK;
        for fog in &self.layers {
            let att = self.transmittance(fog, ray, depth).max(fog.colour.t);
            let rgb = Rgb::of(&fog.colour);
            let f = fog.colour.f;
            through *= rgb.map(|ch| att * ((1.0 - f) + f * ch));
            if !shadow {
                added += rgb * (1.0 - att);
            }
        }
        FogEffect { through, added }
    }

    /// The fraction of light that crosses `width` units of `fog` along `ray`.
    fn transmittance(&self, fog: &FogLayer, ray: &Ray, width: f64) -> f64 {
        let density = if fog.ground {
            ground_density(fog, ray, width)
        } else {
            1.0
        };
        let width = self.turbulent_width(fog, ray, width);
        (-width * density / fog.distance).exp()
    }

    /// Turbulence thins the fog at the segment's middle, less so for long segments.
    fn turbulent_width(&self, fog: &FogLayer, ray: &Ray, width: f64) -> f64 {
        let Some((scale, octaves)) = &fog.turbulence else {
            return width;
        };
        let mid = (ray.origin + ray.dir * (width / 2.0)).mul_elem(*scale);
        let k = (-width / fog.distance).exp();
        let t = turbulence(mid, octaves, self.noise_generator);
        width * (1.0 - k * (t * fog.turb_depth).min(1.0))
    }
}

/// Mean density of ground fog along the segment: 1 below `fog_offset`, `1/(1+h²)` at
/// height `h` (in units of `fog_alt`) above it, integrated in closed form.
fn ground_density(fog: &FogLayer, ray: &Ray, width: f64) -> f64 {
    let height = |p: Vec3| (p.dot(fog.up) - fog.offset) / fog.alt;
    let start = height(ray.origin);
    let along = ray.dir.dot(fog.up) / fog.alt;
    let end = start + along * width;
    if start <= 0.0 {
        if end <= 0.0 {
            1.0
        } else {
            (end.atan() - start) / (end - start)
        }
    } else if end <= 0.0 {
        (start.atan() - end) / (start - end)
    } else {
        let delta = start - end;
        if delta.abs() > EPSILON {
            (start.atan() - end.atan()) / delta
        } else {
            1.0 / (start * start + 1.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fog(fog_type: i64, colour: Colour) -> ast::Fog {
        ast::Fog {
            fog_type,
            distance: 10.0,
            colour,
            fog_offset: 0.0,
            fog_alt: 1.0,
            ..ast::Fog::default()
        }
    }

    fn lit(rgb: Rgb) -> TraceColour {
        TraceColour { rgb, t: 1.0 }
    }

    #[test]
    fn constant_fog_blends_towards_its_colour() {
        let fogs = Fogs::new(&[fog(1, Colour::rgb(1.0, 0.0, 0.0))], 2);
        let ray = Ray::new(Vec3::ZERO, Vec3::Z);
        let c = fogs.apply(&ray, 10.0, lit(Rgb::new(0.0, 1.0, 0.0)), false);
        let a = (-1.0f64).exp();
        assert!((c.rgb.r - (1.0 - a)).abs() < 1e-12);
        assert!((c.rgb.g - a).abs() < 1e-12);
        let far = fogs.apply(&ray, MISS_DEPTH, lit(Rgb::WHITE), false);
        assert_eq!(far.rgb, Rgb::new(1.0, 0.0, 0.0));
        assert_eq!(far.t, 0.0);
    }

    #[test]
    fn transmit_limits_and_filter_tints() {
        let c = Colour::rgbft(0.5, 0.5, 0.0, 1.0, 0.25);
        let fogs = Fogs::new(&[fog(1, c)], 2);
        let ray = Ray::new(Vec3::ZERO, Vec3::Z);
        let out = fogs.apply(&ray, MISS_DEPTH, lit(Rgb::WHITE), false);
        // Transmittance stays at 0.25; full filter multiplies by the fog colour.
        assert!((out.rgb.r - (0.75 * 0.5 + 0.25 * 0.5)).abs() < 1e-12);
        assert!((out.rgb.b - 0.0).abs() < 1e-12);
    }

    #[test]
    fn ground_fog_is_thin_high_up() {
        let fogs = Fogs::new(&[fog(2, Colour::WHITE)], 2);
        let low = Ray::new(Vec3::new(0.0, -1.0, 0.0), Vec3::Z);
        let high = Ray::new(Vec3::new(0.0, 5.0, 0.0), Vec3::Z);
        let black = lit(Rgb::BLACK);
        let l = fogs.apply(&low, 5.0, black, false).rgb.r;
        let h = fogs.apply(&high, 5.0, black, false).rgb.r;
        assert!((l - (1.0 - (-0.5f64).exp())).abs() < 1e-12);
        assert!((h - (1.0 - (-0.5f64 / 26.0).exp())).abs() < 1e-12);
        // Shadow rays are attenuated, never coloured.
        assert_eq!(fogs.apply(&low, 5.0, black, true).rgb, Rgb::BLACK);
    }
}
