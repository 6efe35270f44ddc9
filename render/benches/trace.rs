//! Micro-benchmarks of the tracer's inner loops (`cargo bench -p povrs-render`): one ray
//! against each kind of primitive, BVH build over a million triangles, and BVH traversal
//! of primary (coherent) and scattered (incoherent) rays through that mesh, finding the
//! nearest hit. Throughputs are printed per item: triangles for the build, rays for the
//! traversal.

use divan::counter::ItemsCount;
use divan::{black_box, Bencher};
use lang::ast::{MeshData, MeshFace, NO_INDEX};
use lang::math::Vec3;
use render::math::Ray;
use render::shapes::mesh::{Mesh, MeshGeometry};
use render::shapes::{boxes, sphere, torus, triangle, LocalHits};
use std::sync::{Arc, OnceLock};

fn main() {
    divan::main();
}

/// Rays from z = -5 towards a spread of points around the origin, all of them unit.
fn rays(n: usize, spread: f64) -> Vec<Ray> {
    (0..n)
        .map(|i| {
            let a = i as f64 * 2.399_963; // golden angle: an even, repeatable spread
            let r = spread * ((i as f64 + 0.5) / n as f64).sqrt();
            let target = Vec3::new(r * a.cos(), r * a.sin(), 0.0);
            let origin = Vec3::new(0.0, 0.0, -5.0);
            Ray::new(origin, (target - origin).normalize())
        })
        .collect()
}

fn shoot(b: Bencher, hit: impl Fn(&Ray, &mut LocalHits) + Sync) {
    let rays = rays(1024, 1.5);
    b.counter(ItemsCount::new(rays.len())).bench(|| {
        let mut n = 0;
        for r in &rays {
            let mut out = LocalHits::default();
            hit(black_box(r), &mut out);
            n += out.len;
        }
        n
    });
}

#[divan::bench]
fn ray_sphere(b: Bencher) {
    let s = sphere::Sphere {
        centre: Vec3::ZERO,
        radius: 1.0,
    };
    shoot(b, |r, out| s.intersect(r, out));
}

#[divan::bench]
fn ray_box(b: Bencher) {
    let s = boxes::BoxShape {
        min: Vec3::splat(-1.0),
        max: Vec3::splat(1.0),
    };
    shoot(b, |r, out| s.intersect(r, out));
}

#[divan::bench]
fn ray_triangle(b: Bencher) {
    let s = triangle::Triangle::new(
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
    )
    .expect("not degenerate");
    shoot(b, |r, out| s.intersect(r, out));
}

/// The torus is POV-Ray's quartic: each test solves a degree-4 polynomial.
#[divan::bench]
fn ray_quartic_torus(b: Bencher) {
    let s = torus::Torus {
        major: 1.0,
        minor: 0.4,
    };
    let tilt = |r: &Ray| Ray::new(r.origin, (r.dir + Vec3::new(0.0, 0.3, 0.0)).normalize());
    shoot(b, |r, out| s.intersect(&tilt(r), out));
}

const COLUMNS: u32 = 1000;
const ROWS: u32 = 500;

/// A rippled grid of `2 * COLUMNS * ROWS` = 1,000,000 triangles over [-1, 1]².
fn million_triangles() -> Arc<MeshData> {
    let w = COLUMNS + 1;
    let vertices = (0..=ROWS)
        .flat_map(|r| (0..w).map(move |c| (r, c)))
        .map(|(r, c)| {
            let (x, y) = (
                2.0 * c as f64 / COLUMNS as f64 - 1.0,
                2.0 * r as f64 / ROWS as f64 - 1.0,
            );
            Vec3::new(x, y, 0.05 * ((c * 7 + r * 13) % 17) as f64 / 17.0)
        })
        .collect();
    let face = |vertices| MeshFace {
        vertices,
        normals: [NO_INDEX; 3],
        texture: NO_INDEX,
    };
    let faces = (0..ROWS)
        .flat_map(|r| (0..COLUMNS).map(move |c| r * w + c))
        .flat_map(|a| [face([a, a + 1, a + w]), face([a + 1, a + w + 1, a + w])])
        .collect();
    Arc::new(MeshData {
        vertices,
        normals: Vec::new(),
        faces,
    })
}

fn big_mesh() -> &'static Mesh {
    static MESH: OnceLock<Mesh> = OnceLock::new();
    MESH.get_or_init(|| {
        Mesh::new(
            Arc::new(MeshGeometry::new(million_triangles())),
            None,
            Vec::new(),
        )
    })
}

#[divan::bench(sample_count = 3, sample_size = 1)]
fn bvh_build_1m_triangles(b: Bencher) {
    let data = million_triangles();
    b.counter(ItemsCount::new(data.faces.len()))
        .bench(|| MeshGeometry::new(data.clone()));
}

/// The nearest-hit query a render makes for a mesh outside CSG.
fn traverse(b: Bencher, rays: Vec<Ray>) {
    let mesh = big_mesh();
    b.counter(ItemsCount::new(rays.len())).bench(|| {
        let mut n = 0;
        for r in &rays {
            n += usize::from(
                mesh.nearest(black_box(r), f64::INFINITY, |_| true)
                    .is_some(),
            );
        }
        n
    });
}

/// Camera rays in raster order, as a render shoots them: neighbours take nearly the same
/// path down the tree, so the nodes they visit stay in cache.
#[divan::bench]
fn bvh_primary_rays_1m_mesh(b: Bencher) {
    traverse(b, primary_rays());
}

fn primary_rays() -> Vec<Ray> {
    let origin = Vec3::new(0.0, 0.0, -5.0);
    let side = 128;
    (0..side * side)
        .map(|i| {
            let (x, y) = ((i % side) as f64, (i / side) as f64);
            let target = Vec3::new(
                x / side as f64 * 1.8 - 0.9,
                0.9 - y / side as f64 * 1.8,
                0.0,
            );
            Ray::new(origin, (target - origin).normalize())
        })
        .collect()
}

/// The primary rays again, listing every crossing (up to [`LocalHits::CAPACITY`]), as
/// CSG and `inside_vector` need: the traversal limit never shrinks.
#[divan::bench]
fn bvh_primary_rays_1m_mesh_all_crossings(b: Bencher) {
    let mesh = big_mesh();
    let rays = primary_rays();
    b.counter(ItemsCount::new(rays.len())).bench(|| {
        let mut n = 0;
        for r in &rays {
            let mut out = LocalHits::default();
            mesh.intersect(black_box(r), &mut out);
            n += out.len;
        }
        n
    });
}

/// Rays in scattered directions from scattered points, as after a diffuse bounce.
#[divan::bench]
fn bvh_incoherent_rays_1m_mesh(b: Bencher) {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let rays = (0..16_384)
        .map(|_| {
            let origin = Vec3::new(next(), next(), 0.5 + next().abs());
            let dir = Vec3::new(next(), next(), -0.2 - next().abs()).normalize();
            Ray::new(origin, dir)
        })
        .collect();
    traverse(b, rays);
}
