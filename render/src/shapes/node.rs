//! The object tree the tracer intersects: leaves (a primitive with its transform,
//! `inverse` flag, clipping objects and material) and CSG nodes ([`super::csg`]).
//! All hits along a ray are collected, because CSG and clipping filter them by
//! inside tests of other objects.

use super::csg::Csg;
use super::{Geometry, LocalHits};
use crate::math::{Aabb, Ray, Transform, Vec3};
use crate::stats::Stats;
use lang::ast::NO_INDEX;
use lang::source::Span;
use std::cell::RefCell;

/// One surface crossing in world space.
#[derive(Clone, Copy, Debug)]
pub struct Hit<'w> {
    pub t: f64,
    pub point: Vec3,
    /// The primitive's object-space normal, not necessarily unit length: turned into the
    /// world normal by [`Hit::normal`] only for the hits the tracer keeps.
    local_normal: Vec3,
    pub leaf: &'w Leaf,
    /// Index into the world's materials: the leaf's, or a mesh face's own.
    pub material: u32,
    /// The primitive's surface data for `uv_mapping` ([`LocalHits::uv`]).
    pub uv: [f64; 2],
}

impl Hit<'_> {
    /// Where the leaf's textures are looked up: the point itself, or (u, v, 0) for a
    /// `uv_mapping` leaf.
    pub fn texture_point(&self) -> Vec3 {
        if self.leaf.uv_mapping {
            crate::uv_mapping::uv_point(self)
        } else {
            self.point
        }
    }

    /// Unit geometric normal as the primitive defines it (not yet flipped for `inverse`
    /// or towards the ray).
    pub fn normal(&self) -> Vec3 {
        match &self.leaf.transform {
            Some(tr) => tr.normal(self.local_normal),
            None => self.local_normal,
        }
        .normalize()
    }

    /// The normal with `inverse` applied: POV-Ray negates it for inverted objects.
    pub fn outward_normal(&self) -> Vec3 {
        if self.leaf.inverse {
            -self.normal()
        } else {
            self.normal()
        }
    }

    /// The outward normal turned to face a ray travelling along `dir`, and whether the ray
    /// met the surface from its back (inside) side.
    pub fn facing_normal(&self, dir: Vec3) -> (Vec3, bool) {
        let n = self.outward_normal();
        if n.dot(dir) > 0.0 {
            (-n, true)
        } else {
            (n, false)
        }
    }
}

#[derive(Clone, Debug)]
pub struct Leaf {
    pub geom: Geometry,
    /// Object → world; `None` when the identity.
    pub transform: Option<Transform>,
    pub inverse: bool,
    /// Index into the world's materials.
    pub material: u32,
    /// Identity of the interior for the ray's interior list.
    pub interior: u32,
    pub double_illuminate: bool,
    /// Index into the world's light-group light sets (0: in no light group).
    pub light_set: u32,
    /// The scene's lights do not light it (inside a light group without `global_lights`).
    pub no_global_lights: bool,
    /// `uv_mapping`: textures are looked up at the surface coordinates (`uv_mapping`).
    pub uv_mapping: bool,
    pub clip: Vec<Node>,
    /// Conservative box around the inside (infinite when inverted).
    pub bounds: Aabb,
    /// Conservative box around the surface: stays finite when the leaf is inverted, so
    /// rays that miss it skip the intersection test.
    pub surface: Aabb,
    /// Where the object was written (for `explain`).
    pub span: Option<Span>,
}

#[derive(Clone, Debug)]
pub enum Node {
    Leaf(Box<Leaf>),
    Csg(Csg),
}

impl Leaf {
    pub fn new(geom: Geometry, transform: Option<Transform>, material: u32, interior: u32) -> Leaf {
        let local = geom.bounds();
        let bounds = match &transform {
            Some(t) => local.transformed(t),
            None => local,
        };
        Leaf {
            geom,
            transform,
            inverse: false,
            material,
            interior,
            double_illuminate: false,
            light_set: 0,
            no_global_lights: false,
            uv_mapping: false,
            clip: Vec::new(),
            bounds,
            surface: bounds,
            span: None,
        }
    }

    pub fn hits<'w>(&'w self, ray: &Ray, stats: &mut Stats, out: &mut Vec<Hit<'w>>) {
        if !self.surface.hit(ray, f64::INFINITY) {
            return;
        }
        self.hits_unchecked(ray, stats, out);
    }

    /// [`Leaf::hits`] for a ray known to meet `self.bounds`.
    fn hits_in_bounds<'w>(&'w self, ray: &Ray, stats: &mut Stats, out: &mut Vec<Hit<'w>>) {
        if self.surface == self.bounds || self.surface.hit(ray, f64::INFINITY) {
            self.hits_unchecked(ray, stats, out);
        }
    }

    fn hits_unchecked<'w>(&'w self, ray: &Ray, stats: &mut Stats, out: &mut Vec<Hit<'w>>) {
        with_local_hits(|local| self.collect(ray, stats, local, out));
    }

    /// Intersects the primitive into `local` (empty on entry) and appends the accepted
    /// hits to `out`.
    fn collect<'w>(
        &'w self,
        ray: &Ray,
        stats: &mut Stats,
        local: &mut LocalHits,
        out: &mut Vec<Hit<'w>>,
    ) {
        let scale = self.intersect_local(ray, stats, local);
        for i in 0..local.len {
            let (t, n) = (local.t[i] / scale, local.n[i]);
            let hit = self.world_hit(ray, t, n, local.material[i], local.uv[i]);
            if self.clip.iter().all(|c| c.inside(hit.point)) {
                out.push(hit);
            }
        }
    }

    /// Intersects the primitive with `ray` in object space into `local` (empty on
    /// entry) and counts the test; returns the object-space length of one world unit,
    /// which divides the distances `local` holds.
    fn intersect_local(&self, ray: &Ray, stats: &mut Stats, local: &mut LocalHits) -> f64 {
        let scale = match &self.transform {
            Some(t) => {
                let (oray, len) = ray.to_object(t);
                local.per_world = len;
                self.geom.intersect(&oray, local);
                len
            }
            None => {
                self.geom.intersect(ray, local);
                1.0
            }
        };
        stats.count_test(self.geom.kind(), local.len > 0);
        scale
    }

    /// The hit at world distance `t` with object-space normal `n`, local material and
    /// surface data.
    fn world_hit<'w>(&'w self, ray: &Ray, t: f64, n: Vec3, material: u32, uv: [f64; 2]) -> Hit<'w> {
        Hit {
            t,
            point: ray.at(t),
            local_normal: n,
            leaf: self,
            material: match material {
                NO_INDEX => self.material,
                own => own,
            },
            uv,
        }
    }

    /// [`Node::nearest`] for an unclipped mesh, whose traversal culls by the nearest
    /// hit so far; `None` for other leaves.
    fn mesh_nearest<'w>(
        &'w self,
        ray: &Ray,
        min_t: f64,
        max_t: f64,
        stats: &mut Stats,
    ) -> Option<Option<Hit<'w>>> {
        let Geometry::Mesh(mesh) = &self.geom else {
            return None;
        };
        if !self.clip.is_empty() {
            return None;
        }
        let (oray, scale) = match &self.transform {
            Some(t) => ray.to_object(t),
            None => (*ray, 1.0),
        };
        // Loosened so that rounding in the division below never culls an accepted hit.
        let cull = max_t * scale * (1.0 + 1e-9);
        let found = mesh.nearest(&oray, cull, |t| (min_t..max_t).contains(&(t / scale)));
        stats.count_test(self.geom.kind(), found.is_some());
        Some(found.map(|(t, n, material, uv)| self.world_hit(ray, t / scale, n, material, uv)))
    }

    /// [`Node::nearest`] for an unclipped leaf other than a mesh, without collecting its
    /// hits: the first of the nearest ones in `[min_t, max_t)`, for a caller that has
    /// found that the ray meets `self.bounds`. `None` for the leaves it does not handle.
    pub fn nearest_direct<'w>(
        &'w self,
        ray: &Ray,
        min_t: f64,
        max_t: f64,
        stats: &mut Stats,
    ) -> Option<Option<Hit<'w>>> {
        if !self.clip.is_empty() || matches!(self.geom, Geometry::Mesh(_)) {
            return None;
        }
        if self.surface != self.bounds && !self.surface.hit(ray, f64::INFINITY) {
            return Some(None);
        }
        Some(with_local_hits(|local| {
            let scale = self.intersect_local(ray, stats, local);
            let mut best: Option<(usize, f64)> = None;
            for i in 0..local.len {
                let t = local.t[i] / scale;
                if t >= min_t && t < best.map_or(max_t, |b| b.1) {
                    best = Some((i, t));
                }
            }
            best.map(|(i, t)| self.world_hit(ray, t, local.n[i], local.material[i], local.uv[i]))
        }))
    }

    pub fn inside(&self, p: Vec3) -> bool {
        let q = match &self.transform {
            Some(t) => t.inv_point(p),
            None => p,
        };
        (self.geom.inside(q) != self.inverse) && self.clip.iter().all(|c| c.inside(p))
    }

    /// Where [`Leaf::inside`] can vary. Only closed primitives whose inside lies within
    /// their bounds qualify; an inverted one is constantly inside beyond its surface
    /// unless clipping makes that vary.
    fn region(&self) -> Region {
        let closed = matches!(
            self.geom,
            Geometry::Sphere(_)
                | Geometry::Box(_)
                | Geometry::Cylinder(_)
                | Geometry::Cone(_)
                | Geometry::Torus(_)
        );
        match (closed, self.inverse) {
            (true, false) => Region::within(self.bounds, false),
            (true, true) if self.clip.is_empty() => Region::within(self.surface, true),
            _ => Region::ANYWHERE,
        }
    }
}

/// Where a node's inside test can vary: outside `bounds` (padded against rounding) it
/// is constantly `outside`. Lets CSG skip the children a ray never comes near.
#[derive(Clone, Copy, Debug)]
pub struct Region {
    pub bounds: Aabb,
    pub outside: bool,
}

impl Region {
    pub const ANYWHERE: Region = Region {
        bounds: Aabb::INFINITE,
        outside: false,
    };

    /// `bounds` padded by a relative margin, so that points computed on the box's faces
    /// (where inside tests may say yes) never fall outside it by rounding.
    pub fn within(bounds: Aabb, outside: bool) -> Region {
        if bounds.is_empty() || bounds.is_unbounded() {
            return Region { bounds, outside };
        }
        let scale = bounds.min.abs().max(bounds.max.abs());
        let pad = Vec3::splat(scale.x.max(scale.y).max(scale.z) * 1e-9 + 1e-9);
        Region {
            bounds: Aabb::new(bounds.min - pad, bounds.max + pad),
            outside,
        }
    }

    /// Whether the inside test can vary somewhere along `ray`.
    #[inline]
    pub fn touched_by(&self, ray: &Ray) -> bool {
        self.bounds.is_unbounded() || self.bounds.hit(ray, f64::INFINITY)
    }
}

impl Node {
    /// Appends every accepted hit along `ray` (any order, any positive distance).
    pub fn hits<'w>(&'w self, ray: &Ray, stats: &mut Stats, out: &mut Vec<Hit<'w>>) {
        match self {
            Node::Leaf(l) => l.hits(ray, stats, out),
            Node::Csg(c) => c.hits(ray, stats, out),
        }
    }

    /// [`Node::hits`] for a caller that has already found that the ray meets
    /// [`Node::bounds`] (a BVH over them) or that they are unbounded: the test is not
    /// repeated.
    pub fn hits_in_bounds<'w>(&'w self, ray: &Ray, stats: &mut Stats, out: &mut Vec<Hit<'w>>) {
        match self {
            Node::Leaf(l) => l.hits_in_bounds(ray, stats, out),
            Node::Csg(c) => c.hits_in_bounds(ray, stats, out),
        }
    }

    /// The nearest of [`Node::hits_in_bounds`]' hits with distance in `[min_t, max_t)`
    /// (the first listed among equally near ones), for a caller that has already found
    /// that the ray meets [`Node::bounds`]. `scratch` holds the hits of shapes that
    /// cannot find their nearest hit directly.
    pub fn nearest<'w>(
        &'w self,
        ray: &Ray,
        min_t: f64,
        max_t: f64,
        stats: &mut Stats,
        scratch: &mut Vec<Hit<'w>>,
    ) -> Option<Hit<'w>> {
        if let Node::Leaf(l) = self {
            if let Some(found) = l.mesh_nearest(ray, min_t, max_t, stats) {
                return found;
            }
        }
        scratch.clear();
        self.hits_in_bounds(ray, stats, scratch);
        let mut best: Option<Hit<'w>> = None;
        for h in scratch.iter() {
            if h.t >= min_t && h.t < best.map_or(max_t, |b| b.t) {
                best = Some(*h);
            }
        }
        best
    }

    pub fn inside(&self, p: Vec3) -> bool {
        match self {
            Node::Leaf(l) => l.inside(p),
            Node::Csg(c) => c.inside(p),
        }
    }

    pub fn bounds(&self) -> Aabb {
        match self {
            Node::Leaf(l) => l.bounds,
            Node::Csg(c) => c.bounds,
        }
    }

    /// Where [`Node::inside`] can vary.
    pub fn region(&self) -> Region {
        match self {
            Node::Leaf(l) => l.region(),
            Node::Csg(c) => c.region,
        }
    }

    /// `inverse`: flips the inside of a leaf; CSG nodes are rewritten by De Morgan.
    pub fn invert(self) -> Node {
        match self {
            Node::Leaf(mut l) => {
                l.inverse = !l.inverse;
                l.bounds = Aabb::INFINITE;
                Node::Leaf(l)
            }
            Node::Csg(c) => Node::Csg(c.inverted()),
        }
    }

    /// Restricts the node to the inside of `clips` and narrows its bounds accordingly.
    pub fn clip(self, clips: Vec<Node>) -> Node {
        if clips.is_empty() {
            return self;
        }
        let bound = clips
            .iter()
            .fold(Aabb::INFINITE, |b, c| b.intersection(&c.bounds()));
        match self {
            Node::Leaf(mut l) => {
                let own = match l.inverse {
                    false => super::quadric_bounds::clipped_quadric_bounds(&l, &clips),
                    true => None,
                };
                l.bounds = own.unwrap_or(l.bounds).intersection(&bound);
                l.surface = l.surface.intersection(&bound);
                l.clip.extend(clips);
                Node::Leaf(l)
            }
            Node::Csg(mut c) => {
                c.bounds = c.bounds.intersection(&bound);
                c.clip.extend(clips);
                c.region = c.clipped_region();
                Node::Csg(c)
            }
        }
    }

    /// The leaf whose inside contains `p`, searching CSG children in order.
    pub fn leaf_containing(&self, p: Vec3) -> Option<&Leaf> {
        match self {
            Node::Leaf(l) => l.inside(p).then_some(&**l),
            Node::Csg(c) => {
                if !c.inside(p) {
                    return None;
                }
                c.children.iter().find_map(|ch| ch.leaf_containing(p))
            }
        }
    }

    /// Visits every leaf.
    pub fn for_each_leaf(&self, f: &mut impl FnMut(&Leaf)) {
        match self {
            Node::Leaf(l) => f(l),
            Node::Csg(c) => c.children.iter().for_each(|ch| ch.for_each_leaf(f)),
        }
    }
}

thread_local! {
    /// Each thread's primitive hit buffer, reused so that no intersection test pays for
    /// clearing its [`LocalHits::CAPACITY`] slots (shapes only read what they pushed).
    static LOCAL_HITS: RefCell<LocalHits> = const { RefCell::new(LocalHits::EMPTY) };
}

/// Runs `f` with an empty [`LocalHits`]: the thread's buffer, or a fresh one should a
/// shape ever intersect leaves while the buffer is in use.
fn with_local_hits<R>(f: impl FnOnce(&mut LocalHits) -> R) -> R {
    LOCAL_HITS.with(|cell| match cell.try_borrow_mut() {
        Ok(mut local) => {
            local.len = 0;
            local.per_world = 1.0;
            f(&mut local)
        }
        Err(_) => f(&mut LocalHits::default()),
    })
}

/// Keeps the elements of `v[start..]` that satisfy `keep`, preserving order.
pub(crate) fn retain_from<T: Copy>(v: &mut Vec<T>, start: usize, mut keep: impl FnMut(&T) -> bool) {
    let mut w = start;
    for r in start..v.len() {
        if keep(&v[r]) {
            v[w] = v[r];
            w += 1;
        }
    }
    v.truncate(w);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::sphere::Sphere;

    fn unit_sphere(t: Option<Transform>) -> Leaf {
        Leaf::new(
            Geometry::Sphere(Sphere {
                centre: Vec3::ZERO,
                radius: 1.0,
            }),
            t,
            0,
            0,
        )
    }

    #[test]
    fn transformed_leaf_reports_world_distances_and_normals() {
        let t =
            Transform::scale(Vec3::new(2.0, 1.0, 1.0)).then(&Transform::translate(Vec3::Z * 10.0));
        let leaf = unit_sphere(Some(t));
        let mut out = Vec::new();
        leaf.hits(
            &Ray::new(Vec3::new(-10.0, 0.0, 10.0), Vec3::X),
            &mut Stats::default(),
            &mut out,
        );
        assert_eq!(out.len(), 2);
        assert!((out[0].t - 8.0).abs() < 1e-9);
        assert!((out[0].normal() - -Vec3::X).length() < 1e-9);
        assert!(leaf.inside(Vec3::new(1.5, 0.0, 10.0)));
    }

    #[test]
    fn clipping_discards_outside_hits() {
        let clip = Node::Leaf(Box::new(Leaf::new(
            Geometry::Plane(crate::shapes::plane::Plane {
                normal: Vec3::Z,
                distance: 0.0,
            }),
            None,
            0,
            0,
        )));
        let node = Node::Leaf(Box::new(unit_sphere(None))).clip(vec![clip]);
        let mut out = Vec::new();
        node.hits(
            &Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z),
            &mut Stats::default(),
            &mut out,
        );
        assert_eq!(out.len(), 1);
        assert!((out[0].t - 4.0).abs() < 1e-12);
    }
}
