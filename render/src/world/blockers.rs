//! The shadow query: every surface a shadow ray crosses on its way to the light, found
//! in one traversal of the scene instead of one nearest-hit search per blocker.
//!
//! POV-Ray restarts its search from each transparent blocker. One search from the start
//! of the ray finds the same surfaces as long as each object's hits do not depend on
//! where the ray starts; objects for which that is not known (shapes that stop at their
//! first hit or march from the origin, `bounded_by`, big meshes whose hit buffer may
//! overflow) make the caller fall back to the restarted search.

use super::{Visibility, World};
use crate::accel::BoxTests;
use crate::math::{Ray, Vec3};
use crate::shapes::{Geometry, Hit, Node};
use crate::stats::Stats;

/// One surface along a shadow ray, with its object's scene index and its place among
/// that object's hits, which order coincident surfaces as the nearest-hit search does.
#[derive(Clone, Copy, Debug)]
pub struct Blocker<'w> {
    pub hit: Hit<'w>,
    object: u32,
    seq: u32,
}

/// How far [`World::blockers`] found the surfaces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reach {
    /// Every surface up to the end of the segment.
    All,
    /// Every surface up to and including the nearest opaque one; none beyond it.
    ToOpaque,
    /// An object on the way needs the restarted search; nothing was collected.
    Stepwise,
}

/// Whether one search from anywhere before a blocker finds the hits of `node` beyond it
/// just as a search restarted at the blocker would: shapes with closed-form hits, all of
/// them reported whatever the ray's origin.
pub(super) fn node_origin_independent(node: &Node) -> bool {
    match node {
        Node::Leaf(l) => {
            let analytic = matches!(
                l.geom,
                Geometry::Sphere(_)
                    | Geometry::Plane(_)
                    | Geometry::Box(_)
                    | Geometry::Cylinder(_)
                    | Geometry::Cone(_)
                    | Geometry::Disc(_)
                    | Geometry::Triangle(_)
                    | Geometry::SmoothTriangle(_)
                    | Geometry::Quadric(_)
            );
            analytic && l.clip.iter().all(node_origin_independent)
        }
        Node::Csg(c) => {
            c.children.iter().all(node_origin_independent)
                && c.clip.iter().all(node_origin_independent)
        }
    }
}

/// Whether `node` is a plane that the segment from `a` to `b` keeps clearly to one side
/// of, so that the plane's own test could find no hit between them: its rounding is far
/// below the margin. Planes are unbounded, so no box test spares shadow rays from them.
fn plane_misses(node: &Node, a: Vec3, b: Vec3) -> bool {
    let Node::Leaf(l) = node else { return false };
    let Geometry::Plane(p) = &l.geom else {
        return false;
    };
    let (a, b) = match &l.transform {
        Some(t) => (t.inv_point(a), t.inv_point(b)),
        None => (a, b),
    };
    let (sa, sb) = (p.normal.dot(a) - p.distance, p.normal.dot(b) - p.distance);
    let size = a.abs() + b.abs();
    let margin = 1e-9 * (1.0 + p.distance.abs() + size.x + size.y + size.z);
    (sa > margin && sb > margin) || (sa < -margin && sb < -margin)
}

/// The surfaces collected so far and the nearest opaque one.
struct Collect<'w, 'o> {
    out: &'o mut Vec<Blocker<'w>>,
    min_t: f64,
    max_t: f64,
    opaque: f64,
    stepwise: bool,
}

impl<'w> Collect<'w, '_> {
    /// The distance limit for box tests, widened by a few ulps as `Nearest::limit` is
    /// so that a surface level with the nearest opaque one is still found.
    fn limit(&self) -> f64 {
        if self.stepwise {
            return f64::NEG_INFINITY;
        }
        self.max_t.min(self.opaque + self.opaque.abs() * 1e-12)
    }

    fn offer(&mut self, world: &World, object: u32, hits: &[Hit<'w>]) {
        for (seq, h) in hits.iter().enumerate() {
            if h.t < self.min_t || h.t >= self.max_t || h.t > self.opaque {
                continue;
            }
            if world.materials[h.material as usize].opaque {
                self.opaque = h.t;
            }
            self.out.push(Blocker {
                hit: *h,
                object,
                seq: seq as u32,
            });
        }
    }
}

impl World {
    /// The surfaces of shadow-casting objects along `ray` with distance in
    /// `[min_t, max_t)`, nearest first (at equal distance the object declared first, then
    /// the object's own order), up to the nearest opaque one. `scratch` is reused.
    pub fn blockers<'w>(
        &'w self,
        ray: &Ray,
        (min_t, max_t): (f64, f64),
        stats: &mut Stats,
        scratch: &mut Vec<Hit<'w>>,
        out: &mut Vec<Blocker<'w>>,
    ) -> Reach {
        out.clear();
        let mut c = Collect {
            out,
            min_t,
            max_t,
            opaque: f64::INFINITY,
            stepwise: false,
        };
        let mut test = |index: u32, c: &mut Collect<'w, '_>| -> f64 {
            let obj = &self.objects[index as usize];
            if !Visibility::Shadow.sees(&obj.flags) {
                return c.limit();
            }
            if !obj.origin_independent {
                c.stepwise = true;
                return c.limit();
            }
            scratch.clear();
            obj.node.hits_in_bounds(ray, stats, scratch);
            c.offer(self, index, scratch);
            c.limit()
        };
        let (a, b) = (ray.at(min_t), ray.at(max_t));
        for &i in &self.unbounded {
            if !plane_misses(&self.objects[i as usize].node, a, b) {
                test(i, &mut c);
            }
        }
        let mut boxes = BoxTests::default();
        let mut visited = 0u64;
        let limit = c.limit();
        if limit >= min_t {
            self.accel.traverse(ray, limit, &mut boxes, |item, _| {
                visited += 1;
                test(self.bvh_items[item as usize], &mut c)
            });
        }
        stats.count_boxes(boxes, self.bvh_items.len() as u64, visited);
        if c.stepwise {
            c.out.clear();
            return Reach::Stepwise;
        }
        let opaque = c.opaque;
        out.retain(|b| b.hit.t <= opaque);
        out.sort_unstable_by(|a, b| {
            (a.hit.t.total_cmp(&b.hit.t))
                .then(a.object.cmp(&b.object))
                .then(a.seq.cmp(&b.seq))
        });
        if opaque.is_finite() {
            Reach::ToOpaque
        } else {
            Reach::All
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn world(text: &str) -> World {
        let out = lang::parse_str("b.pov", text, &lang::ParseOptions::default());
        World::build(&out.scene.expect("scene parses"), 8, 8).0
    }

    fn along_z<'w>(w: &'w World, max_t: f64, out: &mut Vec<Blocker<'w>>) -> Reach {
        let ray = Ray::new(Vec3::new(0.0, 0.0, -10.0), Vec3::Z);
        let (mut stats, mut scratch) = (Stats::default(), Vec::new());
        w.blockers(&ray, (1e-3, max_t), &mut stats, &mut scratch, out)
    }

    const GLASS: &str = "pigment { rgbf <1, 1, 1, 0.9> }";

    #[test]
    fn surfaces_come_nearest_first_up_to_the_first_opaque_one() {
        let w = world(&format!(
            "sphere {{ <0, 0, 4>, 1 {GLASS} }} sphere {{ 0, 1 {GLASS} }}
             box {{ <-1, -1, 7>, <1, 1, 8> pigment {{ rgb 1 }} }} sphere {{ <0, 0, 9>, 0.5 }}"
        ));
        let mut out = Vec::new();
        assert_eq!(along_z(&w, 100.0, &mut out), Reach::ToOpaque);
        let ts: Vec<f64> = out.iter().map(|b| b.hit.t).collect();
        let want = [9.0, 11.0, 13.0, 15.0, 17.0];
        assert_eq!(ts.len(), want.len(), "{ts:?}");
        assert!(
            ts.iter().zip(want).all(|(t, w)| (t - w).abs() < 1e-9),
            "{ts:?}"
        );
        assert_eq!(along_z(&w, 12.0, &mut out), Reach::All);
        assert_eq!(out.len(), 2);
    }

    #[test]
    fn coincident_surfaces_keep_scene_order_and_no_shadow_objects_are_left_out() {
        let w = world(&format!(
            "sphere {{ 0, 1 {GLASS} }} sphere {{ 0, 1 {GLASS} }} sphere {{ <0, 0, 3>, 1 no_shadow }}"
        ));
        let mut out = Vec::new();
        assert_eq!(along_z(&w, 100.0, &mut out), Reach::All);
        assert_eq!(out.len(), 4);
        assert_eq!((out[0].object, out[1].object), (0, 1));
    }

    #[test]
    fn shapes_found_from_the_origin_only_ask_for_the_stepwise_search() {
        let w = world("torus { 1, 0.2 rotate 90*x pigment { rgbf 1 } }");
        let mut out = Vec::new();
        assert_eq!(along_z(&w, 100.0, &mut out), Reach::Stepwise);
        assert!(out.is_empty());
    }

    #[test]
    fn planes_beside_the_segment_are_skipped_and_crossed_ones_are_not() {
        let w = world("plane { y, -1 } plane { z, 0 }");
        let (a, b) = (Vec3::new(0.0, 0.0, -10.0), Vec3::new(0.0, 0.0, 10.0));
        assert!(plane_misses(&w.objects[0].node, a, b));
        assert!(!plane_misses(&w.objects[1].node, a, b));
    }
}
