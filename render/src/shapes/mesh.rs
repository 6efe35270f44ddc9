//! `mesh` and `mesh2`: indexed triangles in object space with a BVH of their own. The
//! arrays and the BVH are built once per mesh and shared by every copy of it; each copy
//! keeps only the world materials of its face textures. A mesh has an inside only with
//! `inside_vector`: a point is inside when a ray from it along that vector crosses the
//! surface an odd number of times, as in POV-Ray.

use super::triangle::{blend_normals, flat_normal, hit};
use super::LocalHits;
use crate::accel::bvh::{SlabRay, Tree};
use crate::accel::BoxTests;
use crate::math::{Aabb, Ray, Vec3};
use lang::ast::{MeshData, MeshUv, NO_INDEX};
use std::sync::Arc;

/// The shared part: the faces' vertex indices in the BVH's leaf order (so a leaf's
/// triangles sit together in memory), which face each is, and the BVH over them. Flat
/// normals are worked out for hit faces only.
#[derive(Debug)]
pub struct MeshGeometry {
    data: Arc<MeshData>,
    tree: Tree,
    /// Leaf position `k` is face `faces[k]` with vertices `corners[k]`.
    corners: Vec<[u32; 3]>,
    faces: Vec<u32>,
}

impl MeshGeometry {
    pub fn new(data: Arc<MeshData>) -> MeshGeometry {
        let v = &data.vertices;
        let (tree, faces) = Tree::build(data.faces.len(), |i| {
            let [a, b, c] = data.faces[i].vertices.map(|k| v[k as usize]);
            face_box(a, b, c)
        });
        let corners = faces
            .iter()
            .map(|&f| data.faces[f as usize].vertices)
            .collect();
        MeshGeometry {
            data,
            tree,
            corners,
            faces,
        }
    }

    /// Distance and barycentric (u, v) of the ray's hit with the face at leaf position
    /// `k`, if it is before `limit`. (Testing the face's box first cost more than the
    /// triangle test it saved.)
    #[inline]
    fn face_hit(&self, k: usize, ray: &Ray, limit: f64) -> Option<(f64, f64, f64)> {
        let [a, b, c] = self.corners[k].map(|i| self.data.vertices[i as usize]);
        hit(a, b - a, c - a, ray).filter(|h| h.0 <= limit)
    }

    fn normal(&self, i: u32, u: f64, v: f64) -> Vec3 {
        let face = &self.data.faces[i as usize];
        let [a, b, c] = face.vertices.map(|k| self.data.vertices[k as usize]);
        let flat = flat_normal(a, b, c).unwrap_or(Vec3::Z);
        if !face.is_smooth() {
            return flat;
        }
        let n = face.normals.map(|k| self.data.normals[k as usize]);
        blend_normals(n, u, v, flat)
    }
}

/// A face's exact box, tested before the face itself.
#[inline]
fn face_box(a: Vec3, b: Vec3, c: Vec3) -> Aabb {
    Aabb::new(a.min(b).min(c), a.max(b).max(c))
}

#[derive(Clone, Debug)]
pub struct Mesh {
    geometry: Arc<MeshGeometry>,
    inside_vector: Option<Vec3>,
    /// The world material of each of the mesh's textures, by texture index.
    materials: Vec<u32>,
    /// The faces' texture coordinates (`uv_mapping`); `None`: <0, 0> everywhere.
    uv: Option<Arc<MeshUv>>,
}

const KEPT: usize = LocalHits::CAPACITY;

/// The nearest hits found so far (distance, face, u, v), sorted by distance and then by
/// face, so that which hits are kept does not depend on the order faces are tested in.
struct Nearest {
    hits: [(f64, u32, f64, f64); KEPT],
    len: usize,
}

impl Default for Nearest {
    fn default() -> Self {
        Nearest {
            hits: [(0.0, 0, 0.0, 0.0); KEPT],
            len: 0,
        }
    }
}

impl Nearest {
    fn insert(&mut self, hit: (f64, u32, f64, f64)) {
        let before = |a: &(f64, u32, f64, f64), b: &(f64, u32, f64, f64)| (a.0, a.1) < (b.0, b.1);
        if self.len == KEPT && !before(&hit, &self.hits[KEPT - 1]) {
            return;
        }
        let mut k = self.len.min(KEPT - 1);
        while k > 0 && before(&hit, &self.hits[k - 1]) {
            self.hits[k] = self.hits[k - 1];
            k -= 1;
        }
        self.hits[k] = hit;
        self.len = (self.len + 1).min(KEPT);
    }

    /// Once the list is full, farther boxes need not be opened.
    fn limit(&self) -> f64 {
        if self.len == KEPT {
            self.hits[KEPT - 1].0
        } else {
            f64::INFINITY
        }
    }
}

impl Mesh {
    pub fn new(
        geometry: Arc<MeshGeometry>,
        inside_vector: Option<Vec3>,
        materials: Vec<u32>,
    ) -> Mesh {
        Mesh {
            geometry,
            inside_vector: inside_vector
                .filter(|v| v.length() > 0.0)
                .map(Vec3::normalize),
            materials,
            uv: None,
        }
    }

    /// The mesh with its faces' texture coordinates.
    pub fn with_uv(mut self, uv: Option<Arc<MeshUv>>) -> Mesh {
        self.uv = uv;
        self
    }

    /// The texture coordinates of the hit on face `face` at barycentric (u, v) (as
    /// `Mesh::UVCoord`): the face's three uv vectors weighted by the barycentric
    /// coordinates; <0, 0> for a mesh without coordinates.
    fn face_uv(&self, face: u32, u: f64, v: f64) -> [f64; 2] {
        let Some(uv) = self.uv.as_deref() else {
            return [0.0; 2];
        };
        let corners = uv.faces.get(face as usize).copied().unwrap_or([0; 3]);
        let at = |k: u32| uv.vectors.get(k as usize).copied().unwrap_or([0.0; 2]);
        let [a, b, c] = corners.map(at);
        let w = [1.0 - u - v, u, v];
        [0, 1].map(|i| w[0] * a[i] + w[1] * b[i] + w[2] * c[i])
    }

    /// The nearest crossings, as many as [`LocalHits`] holds (a ray that crosses more
    /// keeps the nearest ones).
    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let g = &*self.geometry;
        let mut near = Nearest::default();
        let mut boxes = BoxTests::default();
        let r = SlabRay::new(ray);
        g.tree
            .traverse(ray, &r, f64::INFINITY, &mut boxes, |leaf, _, _| {
                for k in leaf {
                    if let Some((t, u, v)) = g.face_hit(k, ray, near.limit()) {
                        near.insert((t, g.faces[k], u, v));
                    }
                }
                near.limit()
            });
        for &(t, face, u, v) in &near.hits[..near.len] {
            let (n, uv) = (g.normal(face, u, v), self.face_uv(face, u, v));
            out.push_face(t, n, self.material(face), uv);
        }
    }

    /// The nearest crossing whose distance `accept`s, as (distance, normal, material,
    /// texture coordinates):
    /// the hit [`Mesh::intersect`]'s list would give first among those accepted, but
    /// found with the traversal limit shrinking to it, so farther subtrees are skipped.
    /// `cull` bounds the accepted distances from above (it may be loose).
    pub fn nearest(
        &self,
        ray: &Ray,
        cull: f64,
        accept: impl Fn(f64) -> bool,
    ) -> Option<(f64, Vec3, u32, [f64; 2])> {
        let g = &*self.geometry;
        let mut best: Option<(f64, u32, f64, f64)> = None;
        let r = SlabRay::new(ray);
        g.tree
            .traverse(ray, &r, cull, &mut BoxTests::default(), |leaf, limit, _| {
                let mut limit = limit;
                for k in leaf {
                    let Some((t, u, v)) = g.face_hit(k, ray, limit) else {
                        continue;
                    };
                    let face = g.faces[k];
                    let nearer = best.is_none_or(|b| (t, face) < (b.0, b.1));
                    if nearer && accept(t) {
                        best = Some((t, face, u, v));
                        limit = t;
                    }
                }
                limit
            });
        let (t, face, u, v) = best?;
        let uv = self.face_uv(face, u, v);
        Some((t, g.normal(face, u, v), self.material(face), uv))
    }

    /// The world material of face `face`, [`NO_INDEX`] for the object's own.
    fn material(&self, face: u32) -> u32 {
        match self.geometry.data.faces[face as usize].texture {
            NO_INDEX => NO_INDEX,
            k => self.materials[k as usize],
        }
    }

    /// Inside by the parity of the crossings along `inside_vector`; never without one.
    pub fn inside(&self, p: Vec3) -> bool {
        let Some(dir) = self.inside_vector else {
            return false;
        };
        let ray = Ray::new(p, dir);
        let g = &*self.geometry;
        let mut crossings = 0u32;
        let r = SlabRay::new(&ray);
        let mut boxes = BoxTests::default();
        g.tree
            .traverse(&ray, &r, f64::INFINITY, &mut boxes, |leaf, limit, _| {
                for k in leaf {
                    crossings += g.face_hit(k, &ray, limit).is_some() as u32;
                }
                limit
            });
        crossings % 2 == 1
    }

    pub fn bounds(&self) -> Aabb {
        self.geometry.tree.bounds()
    }

    pub fn is_patch(&self) -> bool {
        self.inside_vector.is_none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lang::ast::MeshFace;

    /// A unit cube's twelve faces, outward winding irrelevant.
    fn cube() -> Arc<MeshData> {
        let vertices = (0..8)
            .map(|i| Vec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        let quads = [
            [0, 1, 3, 2],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 3, 7, 6],
            [0, 2, 6, 4],
            [1, 3, 7, 5],
        ];
        let faces = quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .map(|vertices| MeshFace {
                vertices,
                normals: [NO_INDEX; 3],
                texture: NO_INDEX,
            })
            .collect();
        Arc::new(MeshData {
            vertices,
            normals: Vec::new(),
            faces,
        })
    }

    #[test]
    fn ray_through_a_closed_mesh_enters_and_leaves() {
        let mesh = Mesh::new(Arc::new(MeshGeometry::new(cube())), None, Vec::new());
        let mut hits = LocalHits::default();
        mesh.intersect(&Ray::new(Vec3::new(0.3, 0.4, -2.0), Vec3::Z), &mut hits);
        assert_eq!(hits.len, 2);
        assert!((hits.t[0] - 2.0).abs() < 1e-12 && (hits.t[1] - 3.0).abs() < 1e-12);
        assert_eq!(hits.material[0], NO_INDEX);
    }

    /// The nearest accepted hit is the first accepted one of the full list, and the
    /// traversal cut-off does not lose it.
    #[test]
    fn nearest_is_the_first_accepted_crossing() {
        let mesh = Mesh::new(Arc::new(MeshGeometry::new(cube())), None, Vec::new());
        for k in 0..40 {
            let f = k as f64;
            let (x, y) = ((f * 0.37) % 1.0 - 0.5, (f * 0.61) % 1.0 - 0.5);
            let dir = Vec3::new(x * 0.3, y * 0.3, 1.0);
            let ray = Ray::new(Vec3::new(0.5, 0.5, -2.0), dir);
            let mut all = LocalHits::default();
            mesh.intersect(&ray, &mut all);
            let ts = &all.t[..all.len];
            let first = mesh.nearest(&ray, f64::INFINITY, |_| true).map(|h| h.0);
            assert_eq!(first, ts.first().copied(), "ray {k}");
            let past = mesh
                .nearest(&ray, f64::INFINITY, |t| t > ts[0])
                .map(|h| h.0);
            let second = ts.iter().find(|&&t| t > ts[0]).copied();
            assert_eq!(past, second, "ray {k}");
            assert_eq!(mesh.nearest(&ray, ts[0] * 0.5, |_| true), None, "ray {k}");
        }
    }

    #[test]
    fn inside_needs_an_inside_vector() {
        let g = Arc::new(MeshGeometry::new(cube()));
        let open = Mesh::new(g.clone(), None, Vec::new());
        let closed = Mesh::new(g, Some(Vec3::new(0.3, 0.7, 1.0)), Vec::new());
        let centre = Vec3::splat(0.5);
        assert!(!open.inside(centre) && open.is_patch());
        assert!(closed.inside(centre));
        assert!(!closed.inside(Vec3::new(2.0, 0.5, 0.5)));
    }

    #[test]
    fn hits_carry_the_uv_interpolated_on_their_face() {
        let data = MeshData {
            vertices: vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::new(1.0, 1.0, 0.0)],
            faces: [[0, 1, 2], [1, 3, 2]]
                .map(|vertices| MeshFace {
                    vertices,
                    normals: [NO_INDEX; 3],
                    texture: NO_INDEX,
                })
                .into(),
            ..MeshData::default()
        };
        let uv = MeshUv {
            vectors: vec![[0.0, 0.0], [2.0, 0.0], [0.0, 4.0], [9.0, 9.0]],
            faces: vec![[0, 1, 2], [3, 3, 3]],
        };
        let geometry = Arc::new(MeshGeometry::new(Arc::new(data)));
        let mesh = Mesh::new(geometry, None, Vec::new()).with_uv(Some(Arc::new(uv)));
        let down = |x: f64, y: f64| Ray::new(Vec3::new(x, y, 1.0), -Vec3::Z);
        let mut hits = LocalHits::default();
        mesh.intersect(&down(0.25, 0.5), &mut hits);
        let [u, v] = hits.uv[0];
        assert!(
            hits.len == 1 && (u - 0.5).abs() < 1e-12 && (v - 2.0).abs() < 1e-12,
            "{u} {v}"
        );
        let nearest = mesh.nearest(&down(0.25, 0.5), f64::INFINITY, |_| true);
        assert_eq!(nearest.map(|h| h.3), Some(hits.uv[0]));
        let nearest = mesh.nearest(&down(0.75, 0.75), f64::INFINITY, |_| true);
        let [u, v] = nearest.map_or([0.0; 2], |h| h.3);
        assert!(
            (u - 9.0).abs() < 1e-12 && (v - 9.0).abs() < 1e-12,
            "{u} {v}"
        );
    }

    #[test]
    fn nearest_keeps_the_closest_in_order() {
        let mut n = Nearest::default();
        for i in (0..KEPT + 5).rev() {
            n.insert(((i * 2 % (KEPT + 5)) as f64, 0, 0.0, 0.0));
        }
        let ts: Vec<f64> = n.hits[..n.len].iter().map(|h| h.0).collect();
        let want: Vec<f64> = (0..KEPT).map(|i| i as f64).collect();
        assert_eq!(ts, want);
        assert_eq!(n.limit(), (KEPT - 1) as f64);
    }
}
