//! `isosurface { function {…} }`: the surface `f(x,y,z) = threshold` inside its
//! container, found as POV-Ray 3.7 finds it. The container span is searched by interval
//! subdivision: an interval is halved while its two end values do not rule out a root,
//! given `max_gradient` as a Lipschitz bound, and a root is the end of the first interval
//! shorter than `accuracy` whose far value is below the threshold. Distances along the
//! ray are in world units, as POV-Ray measures them (`accuracy` is a world length), and
//! the normal is a forward difference with step `accuracy`. The largest gradient seen is
//! kept for the warning POV-Ray prints after the render when `max_gradient` was too low
//! or needlessly high.

use super::fn_stack::with_stack;
use super::LocalHits;
use crate::math::aabb::BOUND_HUGE;
use crate::math::{Aabb, Ray, Vec3};
use lang::ast::Container;
use lang::function::Function;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

const EPSILON: f64 = 1e-10;
/// The container box's own depth tolerance.
const DEPTH_TOLERANCE: f64 = 1e-6;
/// Subdivision depth beyond which an interval is taken as short enough whatever the
/// accuracy (2^64 halvings of any span POV-Ray traces is far below f64 resolution).
const MAX_DEPTH: u32 = 64;

/// Gradients found while rendering, shared by every thread (monotone maxima and sums,
/// so the totals do not depend on the order rays are traced in).
#[derive(Debug, Default)]
struct GradientRecord {
    found: AtomicU64,
    eval_max: AtomicU64,
    eval_var: AtomicU64,
    eval_count: AtomicU64,
    eval_sum: AtomicU64,
}

/// `fetch_max` on the bits of a non-negative float (their order is the floats' order).
fn record_max(cell: &AtomicU64, v: f64) {
    if v > 0.0 {
        cell.fetch_max(v.to_bits(), Ordering::Relaxed);
    }
}

fn load(cell: &AtomicU64) -> f64 {
    f64::from_bits(cell.load(Ordering::Relaxed))
}

#[derive(Clone, Debug)]
pub struct Isosurface {
    function: Arc<Function>,
    container: Container,
    threshold: f64,
    accuracy: f64,
    max_gradient: f64,
    evaluate: Option<[f64; 3]>,
    closed: bool,
    max_trace: u32,
    record: Arc<GradientRecord>,
}

/// A container face hit (its outward normal), or `None` for the isosurface itself and
/// for the sphere container.
pub(crate) type Side = Option<Vec3>;

/// One end of an interval: distance and (signed) function value.
#[derive(Clone, Copy)]
struct Pair {
    t: f64,
    f: f64,
}

/// The state of one ray's search: POV-Ray's per-thread isosurface data.
struct Search<'a> {
    iso: &'a Isosurface,
    origin: Vec3,
    /// The object-space image of one world unit along the ray.
    dir: Vec3,
    /// Its length.
    vlength: f64,
    /// +1 or -1: the search looks for the function going below the threshold, or (after
    /// entering the inside) above it.
    sign: f64,
    max_gradient: f64,
    gradient: f64,
    stack: &'a mut Vec<f64>,
}

impl Isosurface {
    pub fn new(iso: &lang::ast::Isosurface, function: Arc<Function>) -> Isosurface {
        Isosurface {
            function,
            container: iso.contained_by,
            threshold: iso.threshold,
            accuracy: iso.accuracy,
            max_gradient: iso.max_gradient,
            evaluate: iso.evaluate,
            closed: !iso.open,
            max_trace: iso.max_trace,
            record: Arc::default(),
        }
    }

    fn eval(&self, p: Vec3, stack: &mut Vec<f64>) -> f64 {
        self.function.eval(&[p.x, p.y, p.z], stack)
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let scale = out.per_world;
        let Some((d1, d2, side1, side2)) = self.container_span(ray, scale) else {
            return;
        };
        with_stack(|stack| {
            let mut s = Search {
                iso: self,
                origin: ray.origin,
                dir: ray.dir * scale,
                vlength: scale,
                sign: 1.0,
                max_gradient: self.max_gradient,
                gradient: 0.0,
                stack,
            };
            s.run((d1.max(0.0), side1), (d2, side2), out);
            record_max(&self.record.found, s.gradient);
        });
    }

    /// The ray's span through the container in world units, with the faces it crosses.
    fn container_span(&self, ray: &Ray, scale: f64) -> Option<(f64, f64, Side, Side)> {
        match self.container {
            Container::Box { min, max } => box_span(ray.origin, ray.dir * scale, min, max),
            Container::Sphere { center, radius } => {
                let (a, b) = sphere_span(ray, center, radius)?;
                Some((a / scale, b / scale, None, None))
            }
        }
    }

    /// The object-space normal at `p`: the container's where the hit is on a face or
    /// on the sphere, otherwise the function's forward-difference gradient.
    fn normal(&self, p: Vec3, side: Side, stack: &mut Vec<f64>) -> Vec3 {
        if let Some(n) = side {
            return n;
        }
        if let Container::Sphere { center, radius } = self.container {
            let r = p - center;
            if (r.length() - radius).abs() < EPSILON {
                return r / radius;
            }
        }
        let h = self.accuracy;
        let f0 = self.eval(p, stack);
        let n = Vec3::new(
            self.eval(p + Vec3::X * h, stack) - f0,
            self.eval(p + Vec3::Y * h, stack) - f0,
            self.eval(p + Vec3::Z * h, stack) - f0,
        );
        if n == Vec3::ZERO {
            Vec3::X
        } else {
            n
        }
    }

    pub fn inside(&self, p: Vec3) -> bool {
        let in_container = match self.container {
            Container::Box { min, max } => (0..3).all(|k| p[k] >= min[k] && p[k] <= max[k]),
            Container::Sphere { center, radius } => (center - p).dot(center - p) <= radius * radius,
        };
        in_container && with_stack(|s| self.eval(p, s)) - self.threshold <= 0.0
    }

    pub fn bounds(&self) -> Aabb {
        match self.container {
            Container::Box { min, max } => Aabb::new(min, max),
            Container::Sphere { center, radius } => {
                Aabb::new(center - Vec3::splat(radius), center + Vec3::splat(radius))
            }
        }
    }

    /// POV-Ray's end-of-render message about `max_gradient` (or, with `evaluate`, about
    /// the gradients it adapted to), when the gradients found call for one.
    pub fn gradient_warning(&self) -> Option<String> {
        let r = &self.record;
        let Some(p) = self.evaluate else {
            return max_gradient_message(load(&r.found), self.max_gradient);
        };
        let (max, var) = (load(&r.eval_max), load(&r.eval_var));
        let spread = max / (max - var).max(EPSILON);
        if p[0] <= max && p[1] <= spread {
            return None;
        }
        let count = (r.eval_count.load(Ordering::Relaxed) as f64).max(1.0);
        Some(format!(
            "Evaluate found a maximum gradient of {:.3} and an average gradient of {:.3}. \
             The maximum gradient variation was {:.3}.",
            max as f32,
            (load(&r.eval_sum) / count) as f32,
            var as f32
        ))
    }

    /// Adds one root's adapted gradient to the `evaluate` statistics.
    fn record_evaluate(&self, found: f64, start: f64) {
        let r = &self.record;
        record_max(&r.eval_var, (found - start).abs());
        record_max(&r.eval_max, found);
        r.eval_count.fetch_add(1, Ordering::Relaxed);
        let _ = r
            .eval_sum
            .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |bits| {
                Some((f64::from_bits(bits) + found).to_bits())
            });
    }
}

/// The warning when the gradient `found` shows `max_gradient` too low (holes) or far
/// too high (slow), with POV-Ray's thresholds.
fn max_gradient_message(found: f64, max_gradient: f64) -> Option<String> {
    if found <= EPSILON || max_gradient <= EPSILON {
        return None;
    }
    let diff = max_gradient - found;
    let prop = (max_gradient / found).abs();
    let (found, set) = (found as f32, max_gradient as f32);
    if (prop <= 0.9 && diff <= -0.5) || ((prop <= 0.95 || diff <= -0.1) && max_gradient < 10.0) {
        Some(format!(
            "The maximum gradient found was {found:.3}, but max_gradient of the isosurface \
             was set to {set:.3}. The isosurface may contain holes! Adjust max_gradient to \
             get a proper rendering of the isosurface."
        ))
    } else if diff >= 10.0 || (prop >= 1.1 && diff >= 0.5) {
        Some(format!(
            "The maximum gradient found was {found:.3}, but max_gradient of the isosurface \
             was set to {set:.3}. Adjust max_gradient to get a faster rendering of the \
             isosurface."
        ))
    } else {
        None
    }
}

impl Search<'_> {
    /// `f - threshold` at world distance `t`, unsigned.
    fn field(&mut self, t: f64) -> f64 {
        let p = self.origin + self.dir * t;
        self.iso.eval(p, self.stack) - self.iso.threshold
    }

    fn value(&mut self, t: f64) -> f64 {
        self.sign * self.field(t)
    }

    fn push(&mut self, t: f64, side: Side, out: &mut LocalHits) {
        let p = self.origin + self.dir * t;
        let n = self.iso.normal(p, side, self.stack);
        out.push(t * self.vlength, n);
    }

    /// All_Intersections from the container entry `(d1, side1)` to its exit.
    fn run(&mut self, (mut d1, side1): (f64, Side), (d2, side2): (f64, Side), out: &mut LocalHits) {
        let acc = self.iso.accuracy;
        let first = out.len;
        let mut traced = 0;
        if self.iso.closed {
            let f = self.field(d1);
            if d1 > acc {
                // Entering where the function is already inside: the container's face.
                if f < 0.0 {
                    self.push(d1, side1, out);
                    traced += 1;
                    self.sign = -1.0;
                }
            } else {
                if f < self.max_gradient * acc * 4.0 {
                    d1 = acc * 5.0;
                    if self.field(d1) < 0.0 {
                        self.sign = -1.0;
                    }
                }
                if self.field(d2) < 0.0 {
                    self.push(d2, side2, out);
                }
            }
        }
        let tmax = d2.min(BOUND_HUGE);
        let mut tmin = d1.min(tmax);
        if tmax - tmin < acc {
            out.len = first;
            return;
        }
        // Starting on the surface (a secondary ray): step off it, into the inside if that
        // is where the ray goes.
        if tmin < acc && self.sign == 1.0 && self.field(tmin).abs() < self.max_gradient * acc * 4.0
        {
            tmin = acc * 5.0;
            if self.field(tmin) < 0.0 {
                self.sign = -1.0;
            }
        }
        while traced < self.iso.max_trace {
            let Some(t) = self.find_root(tmin, tmax) else {
                break;
            };
            self.push(t, None, out);
            tmin = t + acc * 5.0;
            if tmax - tmin < acc {
                break;
            }
            self.sign = -self.sign;
            traced += 1;
        }
    }

    /// The first root in `[t1, t2]`, adapting `max_gradient` when `evaluate` is given.
    fn find_root(&mut self, t1: f64, t2: f64) -> Option<f64> {
        let mut a = Pair {
            t: t1,
            f: self.value(t1),
        };
        if !self.iso.closed && a.f < 0.0 {
            self.sign = -self.sign;
            a.f = -a.f;
        }
        let b = Pair {
            t: t2,
            f: self.value(t2),
        };
        let start = self.max_gradient;
        let span = t2 - t1;
        if let Some(p) = self.iso.evaluate {
            if start > p[0] {
                self.max_gradient = start * p[2];
            }
        }
        let dt = self.max_gradient * self.vlength * span;
        let root = self.subdivide(a, b, dt, span, 1.0 / (self.vlength * span), 0)?;
        if self.iso.evaluate.is_some() {
            self.iso.record_evaluate(self.max_gradient, start);
        }
        Some(root)
    }

    /// Halves `[a, b]` (length `span`) while the end values allow a root within the
    /// gradient bound (`dt` is the largest change it allows over the interval).
    fn subdivide(
        &mut self,
        a: Pair,
        b: Pair,
        mut dt: f64,
        span: f64,
        len: f64,
        depth: u32,
    ) -> Option<f64> {
        let slope = ((b.f - a.f) * len).abs();
        self.gradient = self.gradient.max(slope);
        if let Some(p) = self.iso.evaluate {
            if self.max_gradient < slope * p[1] {
                self.max_gradient = slope * p[1] * p[1];
                dt = self.max_gradient * self.vlength * span;
            }
        }
        if span < self.iso.accuracy || depth >= MAX_DEPTH {
            return (b.f < 0.0).then_some(b.t);
        }
        if a.f + b.f - dt >= 0.0 {
            return None;
        }
        let (half, dt) = (span * 0.5, dt * 0.5);
        let t = a.t + half;
        let mid = Pair {
            t,
            f: self.value(t),
        };
        self.subdivide(a, mid, dt, half, len * 2.0, depth + 1)
            .or_else(|| self.subdivide(mid, b, dt, half, len * 2.0, depth + 1))
    }
}

/// The container box's slab test along `origin + t dir` from `t = 0`: entry and exit
/// distances with the faces crossed (no face when the ray starts inside).
pub(crate) fn box_span(
    origin: Vec3,
    dir: Vec3,
    min: Vec3,
    max: Vec3,
) -> Option<(f64, f64, Side, Side)> {
    let (mut tmin, mut tmax) = (0.0, BOUND_HUGE);
    let (mut smin, mut smax): (Side, Side) = (None, None);
    for k in 0..3 {
        let (o, d) = (origin[k], dir[k]);
        let face = |sign: f64| {
            let mut n = [0.0; 3];
            n[k] = sign;
            Some(Vec3::from_array(n))
        };
        let (near, far, near_face, far_face) = if d < -EPSILON {
            (max[k], min[k], face(1.0), face(-1.0))
        } else if d > EPSILON {
            (min[k], max[k], face(-1.0), face(1.0))
        } else {
            if o < min[k] || o > max[k] {
                return None;
            }
            continue;
        };
        let t = (far - o) / d;
        if t < tmin {
            return None;
        }
        if t <= tmax {
            (tmax, smax) = (t, far_face);
        }
        let t = (near - o) / d;
        if t >= tmin {
            if t > tmax {
                return None;
            }
            (tmin, smin) = (t, near_face);
        }
    }
    (tmax >= DEPTH_TOLERANCE).then_some((tmin, tmax, smin, smax))
}

/// The sphere container's chord along a unit-direction ray (entry may be negative).
pub(crate) fn sphere_span(ray: &Ray, center: Vec3, radius: f64) -> Option<(f64, f64)> {
    crate::math::ray::sphere_chord(ray.origin, ray.dir, center, radius)
}

#[cfg(test)]
mod tests;
