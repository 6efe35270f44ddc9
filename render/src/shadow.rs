//! Shadow rays (§1.6, §9.6): how much of a light reaches a point. Opaque blockers stop
//! it; transparent ones tint it by Π(C·f + t) (with fake caustics and interior fade) and
//! the ray continues from the blocker, straight (no refraction). Area lights average
//! their grid hierarchically.

use crate::colour::Rgb;
use crate::interior::{self, InteriorList};
use crate::lighting::{AreaGrid, Light, LightRay};
use crate::material::Material;
use crate::math::{Ray, Vec3};
use crate::shapes::{Geometry, Hit};
use crate::stats::RayKind;
use crate::surface_patterns::{HitGuard, SurfaceHit};
use crate::trace::{RayState, TraceColour, Tracer};
use crate::world::{Blocker, Reach, Visibility};
use lang::ast::{Colour, Interior};

/// Shadow rays ignore blockers this close to the surface or to the light.
const SHADOW_TOLERANCE: f64 = 1e-3;

impl<'w> Tracer<'w> {
    /// TraceShadowRay: `colour` (the attenuated light colour) as it arrives at `p`.
    pub(crate) fn shadow_filter(
        &mut self,
        light: &Light,
        p: Vec3,
        lray: &LightRay,
        colour: Rgb,
        st: &RayState,
    ) -> Rgb {
        if st.level > self.world.settings.max_trace_level {
            return Rgb::BLACK;
        }
        match &light.area {
            Some(grid) if grid.size1 > 1 || grid.size2 > 1 => {
                let grid = grid.facing(lray.dir);
                self.area_shadow(light, &grid, p, colour, st)
            }
            _ => self.point_shadow(p, lray, colour, st.interiors, light.media_attenuation),
        }
    }

    /// TracePointLightShadowRay; with `fog`, each segment the ray crosses outside solid
    /// objects is dimmed by the fog (ComputeShadowMedia). The blockers come from one
    /// search of the scene where it allows ([`World::blockers`]).
    fn point_shadow(
        &mut self,
        p: Vec3,
        lray: &LightRay,
        colour: Rgb,
        interiors: InteriorList,
        fog: bool,
    ) -> Rgb {
        let mut seg = Segment {
            ray: Ray::new(p, lray.dir),
            depth: lray.depth,
            colour,
            interiors,
            fog,
        };
        let mut blockers = std::mem::take(&mut self.blockers);
        let range = (SHADOW_TOLERANCE, lray.depth - SHADOW_TOLERANCE);
        let world = self.world;
        let reach = world.blockers(
            &seg.ray,
            range,
            &mut self.stats,
            &mut self.scratch,
            &mut blockers,
        );
        let c = match reach {
            Reach::Stepwise => self.shadow_steps(&mut seg),
            _ => self.walk(&blockers, reach, &mut seg),
        };
        self.blockers = blockers;
        c
    }

    /// Follows the shadow ray across `blockers` (nearest first) as the search restarted
    /// at each blocker would: a surface within the tolerance of the last one crossed is
    /// skipped, and distances count from that one.
    fn walk(&mut self, blockers: &[Blocker<'w>], reach: Reach, seg: &mut Segment) -> Rgb {
        let mut crossed = 0.0;
        for b in blockers {
            let mut hit = b.hit;
            hit.t -= crossed;
            if hit.t < SHADOW_TOLERANCE {
                continue;
            }
            self.stats.count_ray(RayKind::Shadow);
            crossed = b.hit.t;
            if let Some(c) = self.cross(&hit, seg) {
                return c;
            }
        }
        if reach == Reach::ToOpaque {
            // The opaque surface lay within the tolerance of the blocker before it, so
            // what is beyond it was not collected.
            return self.shadow_steps(seg);
        }
        self.stats.count_ray(RayKind::Shadow);
        self.last_segment(seg)
    }

    /// The shadow ray searched blocker by blocker, each search starting at the last one.
    fn shadow_steps(&mut self, seg: &mut Segment) -> Rgb {
        loop {
            self.stats.count_ray(RayKind::Shadow);
            let world = self.world;
            let Some(hit) = world.closest(
                &seg.ray,
                SHADOW_TOLERANCE,
                seg.depth - SHADOW_TOLERANCE,
                Visibility::Shadow,
                &mut self.stats,
                &mut self.scratch,
            ) else {
                return self.last_segment(seg);
            };
            if let Some(c) = self.cross(&hit, seg) {
                return c;
            }
        }
    }

    /// Crosses the blocker at `hit` (distance from the segment's start): the fog up to it
    /// and its filter. The light that arrives if it stops the ray, else `None` with the
    /// segment now starting at the blocker.
    fn cross(&self, hit: &Hit<'w>, seg: &mut Segment) -> Option<Rgb> {
        if seg.fog {
            seg.colour = self.fog_segment(&seg.ray, hit.t, seg.colour, &seg.interiors);
        }
        seg.colour = self.blocker_filter(hit, &seg.ray, seg.colour, &mut seg.interiors);
        if seg.colour.is_zero() {
            let opaque = self.world.materials[hit.material as usize].opaque;
            return Some(if opaque { Rgb::BLACK } else { seg.colour });
        }
        seg.depth -= hit.t;
        seg.ray.origin = hit.point;
        None
    }

    /// The light after the last segment, from the last blocker to the light.
    fn last_segment(&self, seg: &Segment) -> Rgb {
        if seg.fog && seg.depth > SHADOW_TOLERANCE {
            return self.fog_segment(&seg.ray, seg.depth, seg.colour, &seg.interiors);
        }
        seg.colour
    }

    /// `colour` after `depth` units of shadow ray through the fogs, if the ray is in
    /// hollow objects only.
    fn fog_segment(&self, ray: &Ray, depth: f64, colour: Rgb, interiors: &InteriorList) -> Rgb {
        let world = self.world;
        if world.fogs.is_empty() || !world.is_hollow(interiors) {
            return colour;
        }
        let c = TraceColour {
            rgb: colour,
            t: 0.0,
        };
        world.fogs.apply(ray, depth, c, true).rgb
    }

    /// ComputeShadowColour/ComputeShadowTexture for one blocker; also steps the shadow
    /// ray's interior list across the blocker's surface.
    fn blocker_filter(
        &self,
        hit: &Hit<'w>,
        ray: &Ray,
        colour: Rgb,
        interiors: &mut InteriorList,
    ) -> Rgb {
        let world = self.world;
        let material = &world.materials[hit.material as usize];
        let id = hit.leaf.interior;
        let filtered = if material.opaque {
            Rgb::BLACK
        } else {
            let int = &world.interiors[id as usize];
            let mut tmp = match world.shadow_filters[hit.material as usize] {
                // Without fake caustics or a blob's blend of textures, a texture that is
                // the same everywhere lets the same through everywhere.
                Some(f) if int.caustics == 0.0 && !matches!(hit.leaf.geom, Geometry::Blob(_)) => f,
                _ => self.texture_filter(hit, ray, int),
            };
            if interiors.contains(id) {
                tmp *= interior::fade(int, hit.t, true);
            }
            colour * tmp
        };
        if interiors.is_empty() || !interiors.remove(id) {
            interiors.push(id);
        }
        filtered
    }

    /// What the texture at the blocker `hit` lets through.
    fn texture_filter(&self, hit: &Hit<'w>, ray: &Ray, int: &Interior) -> Rgb {
        let (n, back) = hit.facing_normal(ray.dir);
        let _surface = HitGuard::enter(SurfaceHit {
            point: hit.point,
            normal: n,
            ray_dir: ray.dir,
        });
        // A blended patterned texture lets through the weighted mean of what each of
        // its textures lets through.
        let mut tmp = Rgb::BLACK;
        for piece in self.world.pieces(hit, back).as_slice() {
            let mut through = Rgb::WHITE;
            for layer in piece.layers {
                through = layer_filter(through, &layer.pigment.eval(piece.point));
                if int.caustics != 0.0 {
                    // Fake caustics follow the layer's perturbed normal (of the side
                    // facing back along the shadow ray), as POV-Ray's do.
                    let ln = piece.normal(layer, n);
                    through = through * (1.0 + ln.dot(ray.dir).abs().powf(int.caustics * 45.0));
                }
            }
            tmp += through * piece.weight;
        }
        tmp
    }

    /// TraceAreaLightShadowRay: hierarchical average over the unjittered grid.
    fn area_shadow(
        &mut self,
        light: &Light,
        grid: &AreaGrid,
        p: Vec3,
        colour: Rgb,
        st: &RayState,
    ) -> Rgb {
        let n = (grid.size1 * grid.size2) as usize;
        let mut cache = std::mem::take(&mut self.area_cache);
        cache.clear();
        cache.resize(n, None);
        let mut job = AreaJob {
            light,
            grid,
            p,
            colour,
            interiors: st.interiors,
            cache,
        };
        let c = self.area_subset(&mut job, (0, 0, grid.size1 - 1, grid.size2 - 1), 0);
        self.area_cache = job.cache;
        c
    }

    fn area_sample(&mut self, job: &mut AreaJob, u: u32, v: u32) -> Rgb {
        let i = (u * job.grid.size2 + v) as usize;
        if let Some(c) = job.cache[i] {
            return c;
        }
        let lray = job.light.ray_from(job.p, job.grid.offset(u, v));
        let fog = job.light.media_attenuation;
        let c = self.point_shadow(job.p, &lray, job.colour, job.interiors, fog);
        job.cache[i] = Some(c);
        c
    }

    fn area_subset(
        &mut self,
        job: &mut AreaJob,
        (u1, v1, u2, v2): (u32, u32, u32, u32),
        level: u32,
    ) -> Rgb {
        let corners = [(u1, v1), (u2, v1), (u1, v2), (u2, v2)];
        let mut s = [Rgb::BLACK; 4];
        for (k, &(u, v)) in corners.iter().enumerate() {
            s[k] = self.area_sample(job, u, v);
        }
        if u2 - u1 > 1 || v2 - v1 > 1 {
            let differ = |a: Rgb, b: Rgb| a.sum_abs_diff(b) > 0.1;
            if level < job.grid.adaptive
                || differ(s[0], s[1])
                || differ(s[1], s[3])
                || differ(s[3], s[2])
                || differ(s[2], s[0])
            {
                let (ul, uh) = ((u1 + u2) / 2, (u1 + u2).div_ceil(2));
                let (vl, vh) = ((v1 + v2) / 2, (v1 + v2).div_ceil(2));
                let quads = [
                    (u1, v1, ul, vl),
                    (uh, v1, u2, vl),
                    (u1, vh, ul, v2),
                    (uh, vh, u2, v2),
                ];
                for (k, q) in quads.into_iter().enumerate() {
                    s[k] = self.area_subset(job, q, level + 1);
                }
            }
        }
        (s[0] + s[1] + s[2] + s[3]) * 0.25
    }
}

/// `through` after one more texture layer of colour `c`: Π(C·f + t).
fn layer_filter(through: Rgb, c: &Colour) -> Rgb {
    through * (Rgb::of(c) * c.f + Rgb::splat(c.t))
}

/// What `material` lets through to shadow rays when that is the same everywhere on it
/// and on both sides, worked out as [`Tracer::texture_filter`] would (one piece of
/// weight 1): the world keeps it per material.
pub(crate) fn constant_filter(material: &Material) -> Option<Rgb> {
    if material.uses_uv {
        // Resolving its texture declares the hit's uv, which the general path keeps.
        return None;
    }
    let filter = |back: bool| -> Option<Rgb> {
        let mut through = Rgb::WHITE;
        for layer in material.plain_layers(back)? {
            through = layer_filter(through, &layer.pigment.solid()?);
        }
        let mut tmp = Rgb::BLACK;
        tmp += through * 1.0;
        Some(tmp)
    };
    let front = filter(false)?;
    (filter(true)? == front).then_some(front)
}

/// The part of a shadow ray still to follow: from its start (the last blocker crossed)
/// `depth` units to the light, carrying the light's colour so far.
struct Segment {
    ray: Ray,
    depth: f64,
    colour: Rgb,
    interiors: InteriorList,
    fog: bool,
}

/// One area-light shadow evaluation in progress.
struct AreaJob<'a> {
    light: &'a Light,
    grid: &'a AreaGrid,
    p: Vec3,
    colour: Rgb,
    interiors: InteriorList,
    cache: Vec<Option<Rgb>>,
}
