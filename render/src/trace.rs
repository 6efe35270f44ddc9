//! Ray recursion (§2.3–§2.6, §5): trace-level and ADC bailout, nearest hit, the
//! background for escaping rays, fog over every segment, and the reflected and refracted child rays with the
//! interior bookkeeping. Surface shading itself is in the `shading` module.

use crate::colour::Rgb;
use crate::explain::{Crossing, End, HitInfo, Recorder};
use crate::fog::MISS_DEPTH;
use crate::interior::InteriorList;
use crate::lighting::Light;
use crate::math::{Ray, Vec3};
use crate::shapes::Hit;
use crate::stats::{RayKind, Stats};
use crate::world::{Blocker, Visibility, World};
use lang::ast::Finish;

/// Every ray ignores hits closer than this (POV-Ray's `MIN_ISECT_DEPTH`).
pub const MIN_ISECT_DEPTH: f64 = 1e-4;
pub(crate) const EPSILON: f64 = 1e-10;

/// A traced colour: RGB plus the transmit channel that becomes alpha.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TraceColour {
    pub rgb: Rgb,
    pub t: f64,
}

/// What a ray carries besides its geometry.
#[derive(Clone, Copy, Debug)]
pub struct RayState {
    /// Trace level of the surface that spawned this ray (0 for primary rays).
    pub level: u32,
    /// ADC weight.
    pub weight: f64,
    pub vis: Visibility,
    pub interiors: InteriorList,
    /// Escaping rays give transparency (primary and refracted rays with `+UA`).
    pub alpha_bg: bool,
}

/// Where a child ray leaves a surface: the finish that spawned it, the point, the
/// (layer) normal it is mirrored or bent about, the raw geometric normal facing the
/// incoming ray, and its ADC weight.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bounce<'a> {
    pub finish: &'a Finish,
    pub point: Vec3,
    pub normal: Vec3,
    pub raw: Vec3,
    pub weight: f64,
}

/// Per-worker tracing context: the world, statistics and reusable scratch space.
pub struct Tracer<'w> {
    pub world: &'w World,
    pub stats: Stats,
    pub(crate) scratch: Vec<Hit<'w>>,
    /// Area-light sample cache (§9.6), reused between shading points.
    pub(crate) area_cache: Vec<Option<Rgb>>,
    /// The surfaces along the shadow ray being followed, reused between shadow rays.
    pub(crate) blockers: Vec<Blocker<'w>>,
    /// The reflections each shading pass in progress still has to trace, innermost last:
    /// a stack rather than a per-pass array, so shading neither clears nor copies one.
    pub(crate) reflections: Vec<crate::shading::LayerReflection>,
    /// Set only by `explain`: notes every ray of one pixel.
    pub(crate) recorder: Option<Box<Recorder>>,
}

impl<'w> Tracer<'w> {
    pub fn new(world: &'w World) -> Tracer<'w> {
        Tracer {
            world,
            stats: Stats::default(),
            scratch: Vec::new(),
            area_cache: Vec::new(),
            blockers: Vec::new(),
            reflections: Vec::new(),
            recorder: None,
        }
    }

    /// Traces a camera ray.
    pub fn primary(&mut self, ray: &Ray, alpha: bool) -> TraceColour {
        let interiors = if self.world.camera.moving_origin() {
            self.world.interiors_at(ray.origin)
        } else {
            InteriorList::from_ids(&self.world.camera_interiors)
        };
        let st = RayState {
            level: 0,
            weight: 1.0,
            vis: Visibility::Image,
            interiors,
            alpha_bg: alpha,
        };
        self.trace(ray, &st, RayKind::Primary, false)
    }

    /// TraceRay: black at the level limit or below the ADC weight; otherwise the shaded
    /// nearest surface or the background. A `continued` ray (pass-through with unchanged
    /// ior) does not raise the trace level.
    pub(crate) fn trace(
        &mut self,
        ray: &Ray,
        st: &RayState,
        kind: RayKind,
        continued: bool,
    ) -> TraceColour {
        if let Some(r) = self.recorder.as_mut() {
            r.begin(kind, ray, st);
        }
        let c = self.trace_ray(ray, st, kind, continued);
        if let Some(r) = self.recorder.as_mut() {
            r.end(c);
        }
        c
    }

    fn trace_ray(
        &mut self,
        ray: &Ray,
        st: &RayState,
        kind: RayKind,
        continued: bool,
    ) -> TraceColour {
        self.stats.count_ray(kind);
        let s = &self.world.settings;
        if st.level >= s.max_trace_level || st.weight < s.adc_bailout {
            self.stats.bailouts += 1;
            let why = if st.level >= s.max_trace_level {
                End::MaxTraceLevel
            } else {
                End::AdcBailout
            };
            self.note(|r| r.stop(why));
            return TraceColour::default();
        }
        let world = self.world;
        let hit = world.closest(
            ray,
            MIN_ISECT_DEPTH,
            f64::INFINITY,
            st.vis,
            &mut self.stats,
            &mut self.scratch,
        );
        let inner = RayState {
            level: if continued { st.level } else { st.level + 1 },
            ..*st
        };
        let depth = hit.as_ref().map_or(MISS_DEPTH, |h| h.t);
        let c = match hit {
            Some(h) => {
                self.note(|r| r.hit(HitInfo::of(&h, ray)));
                self.shade(&h, ray, &inner)
            }
            None => {
                let bg = world.sky.colour(ray.dir, st.alpha_bg);
                self.note(|r| r.escaped(bg.rgb));
                bg
            }
        };
        if world.fogs.is_empty() || !world.is_hollow(&st.interiors) {
            return c;
        }
        let fog = world.fogs.effect(ray, depth, false);
        self.note(|r| r.fog(fog));
        fog.apply(c)
    }

    /// Runs `f` on the `explain` recorder, if there is one.
    #[inline]
    pub(crate) fn note(&mut self, f: impl FnOnce(&mut Recorder)) {
        if let Some(r) = self.recorder.as_mut() {
            f(r);
        }
    }

    /// ComputeReflection: mirror `ray` about `n`, fixed up against the raw normal so it
    /// never dives below the geometric surface.
    pub(crate) fn reflect(&mut self, b: &Bounce, ray: &Ray, st: &RayState) -> Rgb {
        let (n, raw) = (b.normal, b.raw);
        let d = ray.dir;
        let mut r = d + n * (-2.0 * d.dot(n));
        let along_raw = r.dot(raw);
        if along_raw < 0.0 {
            if r.dot(n) < 0.0 {
                r = d + raw * (-2.0 * d.dot(raw));
            } else {
                r += raw * (-2.0 * along_raw);
            }
        }
        let nray = Ray::new(b.point, r);
        let child = RayState {
            weight: b.weight,
            vis: Visibility::Reflection,
            alpha_bg: false,
            ..*st
        };
        let c = self.trace(&nray, &child, RayKind::Reflected, false).rgb;
        if b.finish.irid > 0.0 {
            c * self.irid_factor(b.finish, nray.dir, d, n, b.point)
        } else {
            c
        }
    }

    /// ComputeRefraction: the transmitted colour and whether total internal reflection
    /// happened. `interior` is the hit object's interior id; `b.normal` is the top layer's.
    pub(crate) fn refract(
        &mut self,
        b: &Bounce,
        interior: u32,
        ray: &Ray,
        st: &RayState,
    ) -> (TraceColour, bool) {
        let (p, n) = (b.point, b.normal);
        let interiors = &self.world.interiors;
        let ior_of = |id: u32| interiors[id as usize].ior;
        let own = ior_of(interior);
        let mut list = st.interiors;
        // (ior before, ior after, entering) as the ray crosses this surface.
        let (from, to, entering) = match list.last() {
            None => {
                list.push(interior);
                (1.0, own, true)
            }
            Some(last) if last == interior => {
                list.remove(interior);
                (own, list.last().map_or(1.0, ior_of), false)
            }
            Some(last) => {
                if list.remove(interior) {
                    (1.0, 1.0, false)
                } else {
                    list.push(interior);
                    (ior_of(last), own, true)
                }
            }
        };
        let eta = from / to;
        let child = RayState {
            weight: b.weight,
            interiors: list,
            ..*st
        };
        let crossing = Crossing {
            entering,
            ior_from: from,
            ior_to: to,
        };
        if (eta - 1.0).abs() < EPSILON {
            self.note(|r| r.crossing(crossing));
            let nray = Ray { origin: p, ..*ray };
            return (self.trace(&nray, &child, RayKind::Refracted, true), false);
        }
        let mut c = ray.dir.dot(n);
        let local = if c <= 0.0 {
            c = -c;
            n
        } else {
            -n
        };
        let k = 1.0 + eta * eta * (c * c - 1.0);
        if k < 0.0 {
            self.note(|r| r.stop(End::TotalInternalReflection));
            let rgb = self.reflect(b, ray, st);
            return (TraceColour { rgb, t: 0.0 }, true);
        }
        let dir = ray.dir * eta + local * (eta * c - k.sqrt());
        let nray = Ray::new(p, dir);
        self.note(|r| r.crossing(crossing));
        (self.trace(&nray, &child, RayKind::Refracted, false), false)
    }

    /// ComputeIridColour's per-channel factor at world point `p`; irid turbulence
    /// scales the film thickness by 1 ± turbulence through noise at `p`.
    pub(crate) fn irid_factor(&self, finish: &Finish, l: Vec3, eye: Vec3, n: Vec3, p: Vec3) -> Rgb {
        let mut thickness = finish.irid_thickness;
        if finish.irid_turbulence != 0.0 {
            // POV-Ray's fixed octaves for this turbulence.
            let octaves = lang::noise::Octaves {
                octaves: 5,
                omega: 0.5,
                lambda: 2.0,
            };
            let noise = lang::noise::turbulence(p, &octaves, self.world.settings.noise_generator);
            thickness *= 1.0 + (2.0 * noise - 1.0) * finish.irid_turbulence;
        }
        let phase = std::f64::consts::TAU * thickness * (n.dot(l).abs() + n.dot(eye).abs());
        let wl = self.world.settings.irid_wavelength;
        wl.map(|w| 1.0 + finish.irid * (phase / w).cos())
    }

    pub(crate) fn lights(&self) -> &'w [Light] {
        &self.world.lights
    }
}
