//! Surface shading (§1.2–§1.4, §2.2): the layer loop with ambient, emission, diffuse,
//! phong, specular and iridescence per light, the filter/transmit bookkeeping, then the
//! transmitted ray (with interior fade) and the reflections of every layer.

use crate::colour::Rgb;
use crate::explain::{LightOutcome, TermKind};
use crate::interior;
use crate::lighting::Light;
use crate::material::Layer;
use crate::math::{Ray, Vec3};
use crate::normal::TextureWarp;
use crate::shapes::Hit;
use crate::surface_patterns::{self, HitGuard, SurfaceHit};
use crate::trace::{Bounce, RayState, TraceColour, Tracer, EPSILON};
use lang::ast::{Colour, Finish, Reflection};
use std::ops::Range;

/// Layers beyond this many are not shaded (their weight is negligible in practice).
const MAX_LAYERS: usize = 16;

/// What a layer leaves for the reflection pass (POV-Ray's WNRX list).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct LayerReflection {
    weight: f64,
    normal: Vec3,
    reflec: Rgb,
    inv_exponent: f64,
    layer: usize,
}

/// The surface as seen by one ray.
struct Surface<'a> {
    point: Vec3,
    /// Geometric normal, flipped for `inverse` and then towards the ray.
    raw: Vec3,
    double_illuminate: bool,
    interior: u32,
    /// The leaf's light-group light set, and whether the scene's lights skip it.
    light_set: u32,
    no_global_lights: bool,
    /// Distance the ray travelled to get here (for interior fade).
    depth: f64,
    layers: &'a [Layer],
    /// Where the layers' pigments and normals are looked up (the hit point, or for a
    /// patterned texture the point its pattern warped).
    tex_point: Vec3,
    /// The patterned textures' transforms the layers' normals turn through.
    warp: Option<TextureWarp>,
    ray: &'a Ray,
}

/// The layer being lit: its pigment colour, the attenuation `1 − f − t`, its index and
/// the filter of the layers above (the last two only for `explain`).
struct LitLayer {
    colour: Rgb,
    att: f64,
    index: usize,
    filter: Rgb,
}

/// What the layer loop leaves behind.
struct LayerPass {
    colour: Rgb,
    /// Product of the layers' `C·f + t`: what light coming through is multiplied by.
    filter: Rgb,
    /// `min(1, |grey(filter)|)`.
    trans: f64,
    /// Where this pass's reflections sit in the tracer's stack (`Tracer::reflections`).
    reflections: Range<usize>,
    /// The top layer's (perturbed) normal, used for refraction.
    top_normal: Vec3,
}

impl<'w> Tracer<'w> {
    /// ComputeTextureColour + ComputeLightedTexture for a hit.
    pub(crate) fn shade(&mut self, hit: &Hit<'w>, ray: &Ray, st: &RayState) -> TraceColour {
        let leaf = hit.leaf;
        let (raw, back) = hit.facing_normal(ray.dir);
        let _surface = HitGuard::enter(SurfaceHit {
            point: hit.point,
            normal: raw,
            ray_dir: ray.dir,
        });
        let pieces = self.world.pieces(hit, back);
        let mut total = TraceColour {
            rgb: Rgb::BLACK,
            t: 0.0,
        };
        for piece in pieces.as_slice() {
            let s = Surface {
                point: hit.point,
                raw,
                double_illuminate: leaf.double_illuminate,
                interior: leaf.interior,
                light_set: leaf.light_set,
                no_global_lights: leaf.no_global_lights,
                depth: hit.t,
                layers: piece.layers,
                tex_point: piece.point,
                warp: piece.warp,
                ray,
            };
            if pieces.as_slice().len() == 1 {
                return self.shade_surface(&s, ray, st);
            }
            // A blended patterned texture: the average of each texture's shaded colour.
            let c = self.shade_surface(&s, ray, st);
            total.rgb += c.rgb * piece.weight;
            total.t += c.t * piece.weight;
        }
        total
    }

    /// One layer stack's colour at a hit: layers, transmitted ray and reflections.
    fn shade_surface(&mut self, s: &Surface, ray: &Ray, st: &RayState) -> TraceColour {
        if s.layers.is_empty() {
            return TraceColour {
                rgb: Rgb::BLACK,
                t: 0.0,
            };
        }
        let pass = self.shade_layers(s, st);
        let mut colour = pass.colour;
        let (mut t, mut tir) = (0.0, false);
        if pass.trans > self.world.settings.adc_bailout {
            let (rgb, transmit, was_tir) = self.transmit(s, &pass, st);
            self.note(|r| r.term(TermKind::Transmitted, rgb));
            colour += rgb;
            t = transmit;
            tir = was_tir;
        }
        for i in pass.reflections.clone() {
            let r = self.reflections[i];
            // After total internal reflection the top normal's reflection is already in.
            let same_normal = (pass.top_normal - r.normal).abs().max_component() <= EPSILON;
            if (tir && same_normal) || r.reflec.is_zero() {
                continue;
            }
            let b = Bounce {
                finish: &s.layers[r.layer].finish,
                point: s.point,
                normal: r.normal,
                raw: s.raw,
                weight: r.weight,
            };
            let rc = self.reflect(&b, ray, st);
            let added = if r.inv_exponent != 1.0 {
                r.reflec * rc.zip(Rgb::splat(r.inv_exponent), f64::powf)
            } else {
                r.reflec * rc
            };
            self.note(|n| n.term(TermKind::Reflected { layer: r.layer }, added));
            colour += added;
        }
        self.reflections.truncate(pass.reflections.start);
        TraceColour { rgb: colour, t }
    }

    /// The layer loop, top layer first, while enough light gets through the layers above.
    fn shade_layers(&mut self, s: &Surface, st: &RayState) -> LayerPass {
        let settings = &self.world.settings;
        let (adc, ambient_light) = (settings.adc_bailout, settings.ambient_light);
        let legacy = settings.version < 370;
        let mut pass = LayerPass {
            colour: Rgb::BLACK,
            filter: Rgb::WHITE,
            trans: 1.0,
            reflections: self.reflections.len()..self.reflections.len(),
            top_normal: s.raw,
        };
        for (k, layer) in s.layers.iter().enumerate().take(MAX_LAYERS) {
            if pass.trans <= adc {
                break;
            }
            let n = match &layer.normal {
                Some(nf) => {
                    let n = nf.perturb_under(s.warp.as_ref(), s.raw, s.tex_point);
                    surface_patterns::perturbed(n);
                    n
                }
                None => s.raw,
            };
            if k == 0 {
                pass.top_normal = n;
            }
            let c = layer.pigment.eval(s.tex_point);
            let f = &layer.finish;
            let ior = if f.reflection.fresnel {
                self.relative_ior(st, s.interior)
            } else {
                1.0
            };
            let (reflec, w) = reflectivity(
                &f.reflection,
                st.weight * pass.trans,
                -s.ray.dir.dot(n),
                ior,
                &c,
            );
            self.reflections.push(LayerReflection {
                weight: w,
                normal: n,
                reflec,
                inv_exponent: f.reflection.inv_exponent,
                layer: k,
            });
            pass.reflections.end = self.reflections.len();
            let att = if legacy {
                1.0 - (c.f * c.r.max(c.g).max(c.b) + c.t)
            } else {
                1.0 - c.f - c.t
            };
            let crgb = Rgb::of(&c);
            let glow = crgb * Rgb::of(&f.ambient) * ambient_light * att
                + crgb * Rgb::of(&f.emission) * att;
            let filter = pass.filter;
            self.note(|r| r.term(TermKind::Ambient { layer: k }, glow * filter));
            let mut tmp = glow;
            if f.diffuse != 0.0 || f.diffuse_back != 0.0 || f.specular != 0.0 || f.phong != 0.0 {
                let lit = LitLayer {
                    colour: crgb,
                    att,
                    index: k,
                    filter,
                };
                tmp += self.diffuse_lights(f, s, n, &lit, st);
            }
            pass.colour += tmp * pass.filter;
            pass.filter *= crgb * c.f + Rgb::splat(c.t);
            if f.conserve_energy {
                pass.filter *= reflec.map(|r| (1.0 - r).min(1.0));
            }
            pass.trans = pass.filter.grey().abs().min(1.0);
        }
        pass
    }

    /// The transmitted light (§2.3–§2.5): colour added, transmit for alpha, and whether
    /// total internal reflection happened (then the light is not filtered).
    fn transmit(&mut self, s: &Surface, pass: &LayerPass, st: &RayState) -> (Rgb, f64, bool) {
        let b = Bounce {
            finish: &s.layers[0].finish,
            point: s.point,
            normal: pass.top_normal,
            raw: s.raw,
            weight: st.weight * pass.filter.max_abs_component(),
        };
        let (rfr, tir) = self.refract(&b, s.interior, s.ray, st);
        let int = &self.world.interiors[s.interior as usize];
        let mut att = Rgb::splat(int.refraction);
        if st.interiors.contains(s.interior) {
            att *= interior::fade(int, s.depth, false);
        }
        if tir {
            (att * rfr.rgb, 0.0, true)
        } else {
            (
                att * rfr.rgb * pass.filter,
                att.grey() * rfr.t * pass.trans,
                false,
            )
        }
    }

    /// ComputeRelativeIOR, used by fresnel reflection.
    fn relative_ior(&self, st: &RayState, interior: u32) -> f64 {
        let iors = &self.world.interiors;
        let own = iors[interior as usize].ior;
        match st.interiors.last() {
            None => own,
            Some(last) if st.interiors.contains(interior) => {
                if st.interiors.len() == 1 {
                    1.0 / own
                } else {
                    iors[last as usize].ior / own
                }
            }
            Some(last) => own / iors[last as usize].ior,
        }
    }

    /// ComputeDiffuseLight: the sum over lights of diffuse, phong, specular (and irid).
    fn diffuse_lights(
        &mut self,
        f: &Finish,
        s: &Surface,
        n: Vec3,
        lit: &LitLayer,
        st: &RayState,
    ) -> Rgb {
        let mut total = Rgb::BLACK;
        let world = self.world;
        let global = if s.no_global_lights {
            &[][..]
        } else {
            self.lights()
        };
        let group = world.light_sets[s.light_set as usize]
            .iter()
            .map(|&i| &world.group_lights[i as usize]);
        for (i, light) in global.iter().chain(group).enumerate() {
            let (c, outcome) = self.one_light(light, f, s, n, lit.colour, lit.att, st);
            let kind = TermKind::Light {
                layer: lit.index,
                light: i,
                outcome,
            };
            self.note(|r| r.term(kind, c * lit.filter));
            total += c;
        }
        total
    }

    /// ComputeOneDiffuseLight.
    #[allow(clippy::too_many_arguments)]
    fn one_light(
        &mut self,
        light: &Light,
        f: &Finish,
        s: &Surface,
        n: Vec3,
        c: Rgb,
        att: f64,
        st: &RayState,
    ) -> (Rgb, LightOutcome) {
        let lray = light.ray_from(s.point, Vec3::ZERO);
        let mut lc = light.colour_at(s.point, &lray);
        if lc.is_zero() {
            return (Rgb::BLACK, LightOutcome::OutOfReach);
        }
        let mut backside = false;
        if !s.double_illuminate && n.dot(lray.dir) < EPSILON {
            if f.diffuse_back == 0.0 {
                return (Rgb::BLACK, LightOutcome::FacingAway);
            }
            backside = true;
        }
        if !light.shadowless {
            lc = self.shadow_filter(light, s.point, &lray, lc, st);
        }
        if lc.is_zero() {
            return (Rgb::BLACK, LightOutcome::Shadowed);
        }
        let mut tmp = Rgb::BLACK;
        let diffuse = if backside { f.diffuse_back } else { f.diffuse };
        if diffuse > 0.0 {
            let cos = n.dot(lray.dir);
            let base = if f.brilliance != 1.0 {
                cos.abs().powf(f.brilliance)
            } else {
                cos.abs()
            };
            tmp += c * lc * (base * diffuse * att);
        }
        if !light.shadowless && !backside {
            let tint = |lc: Rgb| {
                if f.metallic > 0.0 {
                    let fr = empirical_fresnel(n.dot(lray.dir));
                    lc * c.map(|ch| 1.0 + f.metallic * (1.0 - fr) * (ch - 1.0))
                } else {
                    lc
                }
            };
            let d = s.ray.dir;
            if f.phong > 0.0 {
                let r = d + n * (-2.0 * d.dot(n));
                let cos = r.dot(lray.dir);
                if cos > 0.0 {
                    let i = if f.phong_size < 60.0 || cos > 0.0008 {
                        f.phong * cos.powf(f.phong_size)
                    } else {
                        0.0
                    };
                    tmp += tint(lc) * i;
                }
            }
            if f.specular > 0.0 {
                let h = (-d + lray.dir) * 0.5;
                let len = h.length();
                if len > 0.0 {
                    let cos = h.dot(n) / len;
                    if cos > 0.0 {
                        let exponent = if f.roughness != 0.0 {
                            1.0 / f.roughness
                        } else {
                            0.0
                        };
                        tmp += tint(lc) * (f.specular * cos.powf(exponent));
                    }
                }
            }
        }
        if f.irid > 0.0 {
            tmp *= self.irid_factor(f, lray.dir, s.ray.dir, n, s.point);
        }
        (tmp, LightOutcome::Lit)
    }
}

/// ComputeReflectivity (+ reflection `metallic`): the layer's reflection colour at
/// incidence cosine `cos_i` (relative `ior` for fresnel) and the ADC weight for its
/// reflected ray.
fn reflectivity(r: &Reflection, weight: f64, cos_i: f64, ior: f64, pigment: &Colour) -> (Rgb, f64) {
    let (max, min) = (Rgb::of(&r.max), Rgb::of(&r.min));
    let (mut reflec, w) = if r.fresnel {
        let sqx = ior * ior + cos_i * cos_i - 1.0;
        let reflec = if sqx > 0.0 {
            let g = sqx.sqrt();
            let f = 0.5 * (g - cos_i).powi(2) / (g + cos_i).powi(2)
                * (1.0 + (cos_i * (g + cos_i) - 1.0).powi(2) / (cos_i * (g - cos_i) + 1.0).powi(2));
            let f = f.clamp(0.0, 1.0);
            max * f + min * (1.0 - f)
        } else {
            max
        };
        (reflec, weight * reflec.max_component())
    } else {
        let w = weight * max.max_component().max(min.max_component());
        let frac = if (r.falloff - 1.0).abs() > EPSILON {
            (1.0 - cos_i).powf(r.falloff)
        } else {
            1.0 - cos_i
        };
        let reflec = if frac.abs() < EPSILON {
            min
        } else if (frac - 1.0).abs() < EPSILON {
            max
        } else {
            max * frac + min * (1.0 - frac)
        };
        (reflec, w)
    };
    if r.metallic != 0.0 {
        let f = empirical_fresnel(cos_i);
        reflec *= Rgb::of(pigment).map(|c| 1.0 + r.metallic * (1.0 - f) * (c - 1.0));
    }
    (reflec, w)
}

/// POV-Ray's empirical Fresnel curve used by `metallic`, at incidence cosine `cos`.
fn empirical_fresnel(cos: f64) -> f64 {
    let x = cos.clamp(-1.0, 1.0).acos().abs() / std::f64::consts::FRAC_PI_2;
    (0.014567225 / (x - 1.12).powi(2) - 0.011612903).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refl(min: f64, max: f64) -> Reflection {
        Reflection {
            min: Colour::gray(min),
            max: Colour::gray(max),
            ..Reflection::default()
        }
    }

    #[test]
    fn plain_reflection_blends_by_one_minus_cosine_and_weights_by_the_maximum() {
        let r = refl(0.2, 0.8);
        let (c, w) = reflectivity(&r, 0.5, 0.75, 1.0, &Colour::WHITE);
        assert!((c.r - (0.25 * 0.8 + 0.75 * 0.2)).abs() < 1e-12);
        assert!((w - 0.4).abs() < 1e-12, "angle-independent ADC weight");
        let falloff = Reflection { falloff: 2.0, ..r };
        let (c, _) = reflectivity(&falloff, 1.0, 0.5, 1.0, &Colour::WHITE);
        assert!((c.r - (0.25 * 0.8 + 0.75 * 0.2)).abs() < 1e-12);
        assert_eq!(reflectivity(&r, 1.0, 1.0, 1.0, &Colour::WHITE).0.r, 0.2);
    }

    #[test]
    fn fresnel_at_normal_incidence_is_the_classic_value() {
        let r = Reflection {
            fresnel: true,
            ..refl(0.0, 1.0)
        };
        let (c, w) = reflectivity(&r, 1.0, 1.0, 1.5, &Colour::WHITE);
        assert!((c.r - 0.04).abs() < 1e-12, "{}", c.r);
        assert!((w - 0.04).abs() < 1e-12);
        // Beyond the critical angle the maximum is used.
        assert_eq!(reflectivity(&r, 1.0, 0.1, 0.5, &Colour::WHITE).0.r, 1.0);
    }

    #[test]
    fn metallic_reflection_tints_by_the_pigment() {
        let r = Reflection {
            metallic: 1.0,
            ..refl(1.0, 1.0)
        };
        let (c, _) = reflectivity(&r, 1.0, 1.0, 1.0, &Colour::rgb(1.0, 0.5, 0.0));
        let f = empirical_fresnel(1.0);
        assert!((c.g - (1.0 - (1.0 - f) * 0.5)).abs() < 1e-12);
        assert!((c.b - f).abs() < 1e-12);
    }
}
