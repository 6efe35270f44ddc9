//! Geometry: one module per primitive, each intersected in its own object space with
//! POV-Ray's depth tolerance, plus the object tree ([`node`]) that adds transforms,
//! `inverse`, `clipped_by` and CSG ([`csg`]).

pub mod bicubic;
pub mod blob;
mod blob_element;
mod blob_tree;
pub mod boxes;
pub mod cone;
pub mod csg;
pub mod cylinder;
pub mod disc;
mod fn_stack;
pub mod height_field;
mod hypercomplex;
pub mod isosurface;
pub mod julia;
pub mod lathe;
pub mod mesh;
pub mod node;
pub mod ovus;
pub mod parametric;
pub mod plane;
pub mod poly;
pub mod prism;
pub mod quadric;
pub mod quadric_bounds;
pub mod sor;
pub mod sphere;
pub mod spline2d;
pub mod superellipsoid;
pub mod sweep;
pub mod text;
pub mod torus;
pub mod triangle;

pub use self::node::{Hit, Leaf, Node};

use crate::math::{Aabb, Ray, Vec3};
use crate::stats::ShapeKind;
use lang::ast::NO_INDEX;

/// Up to [`LocalHits::CAPACITY`] object-space hits of one primitive: distance along the
/// (unit) object-space ray and the object-space normal there (not necessarily unit length).
/// A mesh face with a texture of its own also gives that texture's world material
/// (`NO_INDEX` otherwise: the object's).
#[derive(Clone, Copy, Debug)]
pub struct LocalHits {
    pub t: [f64; LocalHits::CAPACITY],
    pub n: [Vec3; LocalHits::CAPACITY],
    pub material: [u32; LocalHits::CAPACITY],
    /// What `uv_mapping` needs to know of the hit that only the intersection knows (see
    /// [`crate::uv_mapping`] for each shape's meaning). Written only by the shapes that
    /// have such data ([`LocalHits::push_uv`], [`LocalHits::push_face`]); other shapes'
    /// slots hold stale values that nothing reads.
    pub uv: [[f64; 2]; LocalHits::CAPACITY],
    pub len: usize,
    /// Object-space length of one world unit along the ray (`Ray::to_object`), 1 without
    /// a transform. Shapes whose POV-Ray code tests its depth tolerance in world units
    /// compare object-space distances with `tolerance * per_world`.
    pub per_world: f64,
}

impl Default for LocalHits {
    fn default() -> Self {
        LocalHits::EMPTY
    }
}

impl LocalHits {
    pub const EMPTY: LocalHits = LocalHits {
        t: [0.0; LocalHits::CAPACITY],
        n: [Vec3::ZERO; LocalHits::CAPACITY],
        material: [NO_INDEX; LocalHits::CAPACITY],
        uv: [[0.0; 2]; LocalHits::CAPACITY],
        len: 0,
        per_world: 1.0,
    };

    /// Enough for a ray through several walls of a lathe, sor or prism.
    pub const CAPACITY: usize = 16;

    /// Whether object-space distance `t` is, in world units, beyond `tolerance` and
    /// before POV-Ray's `MAX_DISTANCE` (the test POV-Ray's swept shapes make).
    #[inline]
    pub fn in_world_range(&self, t: f64, tolerance: f64) -> bool {
        let world = t / self.per_world;
        world > tolerance && world < crate::math::polysolve::MAX_DISTANCE
    }

    #[inline]
    pub fn push(&mut self, t: f64, n: Vec3) {
        self.push_material(t, n, NO_INDEX);
    }

    #[inline]
    pub fn push_material(&mut self, t: f64, n: Vec3, material: u32) {
        if self.len < Self::CAPACITY {
            self.t[self.len] = t;
            self.n[self.len] = n;
            self.material[self.len] = material;
            self.len += 1;
        }
    }

    /// A hit with its surface data for `uv_mapping`.
    #[inline]
    pub fn push_uv(&mut self, t: f64, n: Vec3, uv: [f64; 2]) {
        self.push_face(t, n, NO_INDEX, uv);
    }

    /// A mesh face's hit: its own material and its surface data.
    #[inline]
    pub fn push_face(&mut self, t: f64, n: Vec3, material: u32, uv: [f64; 2]) {
        if self.len < Self::CAPACITY {
            self.uv[self.len] = uv;
        }
        self.push_material(t, n, material);
    }
}

/// A primitive in canonical or object-space form.
#[derive(Clone, Debug)]
pub enum Geometry {
    Sphere(sphere::Sphere),
    Plane(plane::Plane),
    Box(boxes::BoxShape),
    Cylinder(cylinder::Cylinder),
    Cone(cone::Cone),
    Torus(torus::Torus),
    Quadric(quadric::Quadric),
    Poly(poly::Poly),
    Disc(disc::Disc),
    Triangle(triangle::Triangle),
    SmoothTriangle(triangle::SmoothTriangle),
    Mesh(mesh::Mesh),
    Lathe(lathe::Lathe),
    Sor(sor::Sor),
    Prism(prism::Prism),
    Superellipsoid(superellipsoid::Superellipsoid),
    Blob(Box<blob::Blob>),
    Ovus(ovus::Ovus),
    SphereSweep(Box<sweep::SphereSweep>),
    BicubicPatch(Box<bicubic::BicubicPatch>),
    HeightField(Box<height_field::HeightField>),
    Isosurface(Box<isosurface::Isosurface>),
    JuliaFractal(Box<julia::Julia>),
    Text(Box<text::Text>),
    Parametric(Box<parametric::Parametric>),
}

impl Geometry {
    /// The SDL keyword of the shape.
    pub fn keyword(&self) -> &'static str {
        match self {
            Geometry::Sphere(_) => "sphere",
            Geometry::Plane(_) => "plane",
            Geometry::Box(_) => "box",
            Geometry::Cylinder(_) => "cylinder",
            Geometry::Cone(_) => "cone",
            Geometry::Torus(_) => "torus",
            Geometry::Quadric(_) => "quadric",
            Geometry::Poly(_) => "poly",
            Geometry::Disc(_) => "disc",
            Geometry::Triangle(_) => "triangle",
            Geometry::SmoothTriangle(_) => "smooth_triangle",
            Geometry::Mesh(_) => "mesh",
            Geometry::Lathe(_) => "lathe",
            Geometry::Sor(_) => "sor",
            Geometry::Prism(_) => "prism",
            Geometry::Superellipsoid(_) => "superellipsoid",
            Geometry::Blob(_) => "blob",
            Geometry::Ovus(_) => "ovus",
            Geometry::SphereSweep(_) => "sphere_sweep",
            Geometry::BicubicPatch(_) => "bicubic_patch",
            Geometry::HeightField(_) => "height_field",
            Geometry::Isosurface(_) => "isosurface",
            Geometry::JuliaFractal(_) => "julia_fractal",
            Geometry::Text(_) => "text",
            Geometry::Parametric(_) => "parametric",
        }
    }

    pub fn kind(&self) -> ShapeKind {
        match self {
            Geometry::Sphere(_) => ShapeKind::Sphere,
            Geometry::Plane(_) => ShapeKind::Plane,
            Geometry::Box(_) => ShapeKind::Box,
            Geometry::Cylinder(_) => ShapeKind::Cylinder,
            Geometry::Cone(_) => ShapeKind::Cone,
            Geometry::Torus(_) => ShapeKind::Torus,
            Geometry::Quadric(_) => ShapeKind::Quadric,
            Geometry::Poly(_) => ShapeKind::Poly,
            Geometry::Disc(_) => ShapeKind::Disc,
            Geometry::Triangle(_) => ShapeKind::Triangle,
            Geometry::SmoothTriangle(_) => ShapeKind::SmoothTriangle,
            Geometry::Mesh(_) => ShapeKind::Mesh,
            Geometry::Lathe(_) => ShapeKind::Lathe,
            Geometry::Sor(_) => ShapeKind::Sor,
            Geometry::Prism(_) => ShapeKind::Prism,
            Geometry::Superellipsoid(_) => ShapeKind::Superellipsoid,
            Geometry::Blob(_) => ShapeKind::Blob,
            Geometry::Ovus(_) => ShapeKind::Ovus,
            Geometry::SphereSweep(_) => ShapeKind::SphereSweep,
            Geometry::BicubicPatch(_) => ShapeKind::BicubicPatch,
            Geometry::HeightField(_) => ShapeKind::HeightField,
            Geometry::Isosurface(_) => ShapeKind::Isosurface,
            Geometry::JuliaFractal(_) => ShapeKind::JuliaFractal,
            Geometry::Text(_) => ShapeKind::Text,
            Geometry::Parametric(_) => ShapeKind::Parametric,
        }
    }

    /// Hits along an object-space ray with unit direction.
    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        match self {
            Geometry::Sphere(s) => s.intersect(ray, out),
            Geometry::Plane(s) => s.intersect(ray, out),
            Geometry::Box(s) => s.intersect(ray, out),
            Geometry::Cylinder(s) => s.intersect(ray, out),
            Geometry::Cone(s) => s.intersect(ray, out),
            Geometry::Torus(s) => s.intersect(ray, out),
            Geometry::Quadric(s) => s.intersect(ray, out),
            Geometry::Poly(s) => s.intersect(ray, out),
            Geometry::Disc(s) => s.intersect(ray, out),
            Geometry::Triangle(s) => s.intersect(ray, out),
            Geometry::SmoothTriangle(s) => s.intersect(ray, out),
            Geometry::Mesh(s) => s.intersect(ray, out),
            Geometry::Lathe(s) => s.intersect(ray, out),
            Geometry::Sor(s) => s.intersect(ray, out),
            Geometry::Prism(s) => s.intersect(ray, out),
            Geometry::Superellipsoid(s) => s.intersect(ray, out),
            Geometry::Blob(s) => s.intersect(ray, out),
            Geometry::Ovus(s) => s.intersect(ray, out),
            Geometry::SphereSweep(s) => s.intersect(ray, out),
            Geometry::BicubicPatch(s) => s.intersect(ray, out),
            Geometry::HeightField(s) => s.intersect(ray, out),
            Geometry::Isosurface(s) => s.intersect(ray, out),
            Geometry::JuliaFractal(s) => s.intersect(ray, out),
            Geometry::Text(s) => s.intersect(ray, out),
            Geometry::Parametric(s) => s.intersect(ray, out),
        }
    }

    /// Object-space inside test (before `inverse`).
    pub fn inside(&self, p: Vec3) -> bool {
        match self {
            Geometry::Sphere(s) => s.inside(p),
            Geometry::Plane(s) => s.inside(p),
            Geometry::Box(s) => s.inside(p),
            Geometry::Cylinder(s) => s.inside(p),
            Geometry::Cone(s) => s.inside(p),
            Geometry::Torus(s) => s.inside(p),
            Geometry::Quadric(s) => s.inside(p),
            Geometry::Poly(s) => s.inside(p),
            Geometry::Disc(s) => s.inside(p),
            Geometry::Mesh(s) => s.inside(p),
            Geometry::Lathe(s) => s.inside(p),
            Geometry::Sor(s) => s.inside(p),
            Geometry::Prism(s) => s.inside(p),
            Geometry::Superellipsoid(s) => s.inside(p),
            Geometry::Blob(s) => s.inside(p),
            Geometry::Ovus(s) => s.inside(p),
            Geometry::SphereSweep(s) => s.inside(p),
            Geometry::Isosurface(s) => s.inside(p),
            Geometry::JuliaFractal(s) => s.inside(p),
            Geometry::Text(s) => s.inside(p),
            Geometry::Parametric(s) => s.inside(p),
            Geometry::Triangle(_) | Geometry::SmoothTriangle(_) | Geometry::BicubicPatch(_) => {
                false
            }
            Geometry::HeightField(s) => s.inside(p),
        }
    }

    /// Object-space bounds; [`Aabb::INFINITE`] for unbounded shapes.
    pub fn bounds(&self) -> Aabb {
        match self {
            Geometry::Sphere(s) => s.bounds(),
            Geometry::Plane(_) | Geometry::Quadric(_) | Geometry::Poly(_) => Aabb::INFINITE,
            Geometry::Box(s) => s.bounds(),
            Geometry::Cylinder(s) => s.bounds(),
            Geometry::Cone(s) => s.bounds(),
            Geometry::Torus(s) => s.bounds(),
            Geometry::Disc(s) => s.bounds(),
            Geometry::Triangle(s) => s.bounds(),
            Geometry::SmoothTriangle(s) => s.bounds(),
            Geometry::Mesh(s) => s.bounds(),
            Geometry::Lathe(s) => s.bounds(),
            Geometry::Sor(s) => s.bounds(),
            Geometry::Prism(s) => s.bounds(),
            Geometry::Superellipsoid(s) => s.bounds(),
            Geometry::Blob(s) => s.bounds(),
            Geometry::Ovus(s) => s.bounds(),
            Geometry::SphereSweep(s) => s.bounds(),
            Geometry::BicubicPatch(s) => s.bounds(),
            Geometry::HeightField(s) => s.bounds(),
            Geometry::Isosurface(s) => s.bounds(),
            Geometry::JuliaFractal(s) => s.bounds(),
            Geometry::Text(s) => s.bounds(),
            Geometry::Parametric(s) => s.bounds(),
        }
    }

    /// Patch objects have no inside (POV-Ray warns when they are used in intersections).
    pub fn is_patch(&self) -> bool {
        match self {
            Geometry::Mesh(m) => m.is_patch(),
            _ => matches!(
                self,
                Geometry::Triangle(_)
                    | Geometry::SmoothTriangle(_)
                    | Geometry::Disc(_)
                    | Geometry::BicubicPatch(_)
            ),
        }
    }
}

/// An orthonormal frame with `w` along `axis` (used by cylinders, cones and discs).
pub(crate) fn frame(axis: Vec3) -> (Vec3, Vec3, Vec3) {
    let w = axis.normalize();
    let helper = if w.x.abs() < 0.9 { Vec3::X } else { Vec3::Y };
    let u = helper.cross(w).normalize();
    let v = w.cross(u);
    (u, v, w)
}
