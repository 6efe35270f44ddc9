//! The patterns that depend on the surface rather than only the point: `slope` (the
//! normal's direction, and optionally the altitude) and `aoi` (the angle between the
//! normal and the ray). POV-Ray hands its intersection record down every pattern call;
//! here the shader declares the surface being shaded with [`HitGuard`] for the duration
//! of the shading, so that the evaluation API of every other pattern stays as it is.
//! Outside a hit (sky sphere, media) both patterns are 0, as in POV-Ray. The guard also
//! carries the hit's surface point (u, v, 0) for block-level `uv_mapping`, once the
//! world has worked it out ([`set_uv`]).

use crate::math::Vec3;
use lang::ast::Slope;
use std::cell::Cell;

/// What POV-Ray's slope and aoi read from the intersection: the world point, the raw
/// normal turned towards the ray, and the ray direction.
#[derive(Clone, Copy, Debug)]
pub struct SurfaceHit {
    pub point: Vec3,
    pub normal: Vec3,
    pub ray_dir: Vec3,
}

thread_local! {
    static HIT: Cell<Option<SurfaceHit>> = const { Cell::new(None) };
    static UV: Cell<Option<Vec3>> = const { Cell::new(None) };
}

/// Declares the surface being shaded until dropped (then the previous one, if a nested
/// ray was shading another surface, is back).
pub struct HitGuard {
    previous: Option<SurfaceHit>,
    previous_uv: Option<Vec3>,
}

impl HitGuard {
    pub fn enter(hit: SurfaceHit) -> HitGuard {
        HitGuard {
            previous: HIT.with(|h| h.replace(Some(hit))),
            previous_uv: UV.with(|u| u.replace(None)),
        }
    }
}

impl Drop for HitGuard {
    fn drop(&mut self) {
        HIT.with(|h| h.set(self.previous));
        UV.with(|u| u.set(self.previous_uv));
    }
}

/// Declares the surface point (u, v, 0) of the hit being shaded, for the rest of its
/// guard (set only when its textures need it: working it out costs).
pub fn set_uv(uv: Vec3) {
    UV.with(|u| u.set(Some(uv)));
}

/// Where a block-level `uv_mapping` item is looked up: the hit's (u, v, 0), or `p`
/// outside a hit (a pigment function, the sky), where POV-Ray refuses to render.
pub fn uv_or(p: Vec3) -> Vec3 {
    UV.with(Cell::get).unwrap_or(p)
}

/// A layer's perturbed normal replaces the normal the surface patterns see, for that
/// layer and the ones after it (POV-Ray's `Perturb_Normal` stores it in the
/// intersection); the guard still restores the outer surface when dropped.
pub fn perturbed(normal: Vec3) {
    HIT.with(|h| {
        if let Some(hit) = h.get() {
            h.set(Some(SurfaceHit { normal, ..hit }));
        }
    });
}

fn current() -> Option<SurfaceHit> {
    HIT.with(Cell::get)
}

/// POV-Ray's `EPSILON`.
const EPSILON: f64 = 1e-10;

/// `aoi`: the angle between normal and ray over π (the normal faces the ray, so 0.5..1).
pub fn aoi() -> f64 {
    let Some(hit) = current() else {
        return 0.0;
    };
    let cos = hit.normal.normalize().dot(hit.ray_dir.normalize());
    cos.clamp(-1.0, 1.0).acos() / std::f64::consts::PI
}

/// One of the axes, ±1 based (1 = +x … -3 = -z), when `v` is exactly that unit vector:
/// POV-Ray then reads the component instead of taking a dot product.
fn axis_of(v: Vec3) -> Option<(usize, f64)> {
    let c = v.to_array();
    (0..3).find_map(|i| match c[i] {
        1.0 => Some((i, 1.0)),
        -1.0 => Some((i, -1.0)),
        _ => None,
    })
}

fn project(v: Vec3, onto: Vec3) -> f64 {
    match axis_of(onto) {
        Some((i, sign)) => sign * v.to_array()[i],
        None => v.dot(onto),
    }
}

/// Wraps into [0, 1) except that values at (or, with altitude, just above) 1 stay
/// just below it rather than wrapping to 0.
fn wrap(v: f64, exact_one_only: bool) -> f64 {
    let at_one = if exact_one_only {
        v == 1.0
    } else {
        v - 1.0 < EPSILON && v >= 1.0
    };
    if at_one {
        v - EPSILON
    } else if v < 0.0 {
        1.0 + v % 1.0
    } else {
        v % 1.0
    }
}

/// `slope` at pattern point `q`.
pub fn slope(s: &Slope, q: Vec3) -> f64 {
    let Some(hit) = current() else {
        return 0.0;
    };
    let along = if s.point_at {
        hit.normal.dot((s.direction - hit.point).normalize())
    } else {
        project(hit.normal, s.direction)
    };
    let mut value = (along.clamp(-1.0, 1.0).asin() / std::f64::consts::PI * 2.0 + 1.0) * 0.5;
    if s.slope_range.1 != 0.0 {
        value = (value - s.slope_range.0) / s.slope_range.1;
    }
    if s.altitude_len == 0.0 {
        return wrap(value, true);
    }
    let mut height = project(q, s.altitude);
    if s.altitude_range.1 != 0.0 {
        height = (height - s.altitude_range.0) / s.altitude_range.1;
    }
    wrap(s.slope_len * value + s.altitude_len * height, false)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn up_slope() -> Slope {
        Slope {
            direction: Vec3::Y,
            point_at: false,
            slope_range: (0.0, 0.0),
            altitude: Vec3::ZERO,
            altitude_range: (0.0, 0.0),
            slope_len: 1.0,
            altitude_len: 0.0,
        }
    }

    #[test]
    fn the_guard_scopes_the_hit_uv() {
        let p = Vec3::new(3.0, 4.0, 5.0);
        assert_eq!(uv_or(p), p);
        let hit = SurfaceHit {
            point: p,
            normal: Vec3::Y,
            ray_dir: -Vec3::Y,
        };
        let _outer = HitGuard::enter(hit);
        set_uv(Vec3::new(0.25, 0.5, 0.0));
        {
            let _inner = HitGuard::enter(hit);
            assert_eq!(uv_or(p), p, "a nested hit starts without one");
        }
        assert_eq!(uv_or(p), Vec3::new(0.25, 0.5, 0.0));
    }

    #[test]
    fn without_a_hit_both_are_zero() {
        assert_eq!(aoi(), 0.0);
        assert_eq!(slope(&up_slope(), Vec3::ZERO), 0.0);
    }

    #[test]
    fn slope_follows_the_normal_and_the_guard_restores() {
        let hit = |normal| SurfaceHit {
            point: Vec3::ZERO,
            normal,
            ray_dir: -Vec3::Y,
        };
        {
            let _outer = HitGuard::enter(hit(Vec3::X));
            assert!((slope(&up_slope(), Vec3::ZERO) - 0.5).abs() < 1e-12);
            {
                let _inner = HitGuard::enter(hit(Vec3::Y));
                // Facing straight up: 1, kept just below it.
                assert_eq!(slope(&up_slope(), Vec3::ZERO), 1.0 - EPSILON);
                assert!((aoi() - 1.0).abs() < 1e-12);
            }
            assert!((slope(&up_slope(), Vec3::ZERO) - 0.5).abs() < 1e-12);
        }
        assert_eq!(aoi(), 0.0);
    }
}
