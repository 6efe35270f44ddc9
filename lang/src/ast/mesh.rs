//! `mesh` and `mesh2` as POV-Ray keeps them: shared vertex and normal arrays, faces that
//! index into them, and the per-face textures. The arrays sit behind an `Arc`, so that
//! every `object { MyMesh … }` copy shares one set of triangles, as POV-Ray's copies do.

use super::Texture;
use crate::math::Vec3;
use std::sync::Arc;

/// A face index that is not there (a flat face's normals, a face without texture).
pub const NO_INDEX: u32 = u32::MAX;

/// One triangle: three vertex indices, three normal indices ([`NO_INDEX`] for a flat
/// face), and an index into [`Mesh::textures`] ([`NO_INDEX`]: the mesh's own texture).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MeshFace {
    pub vertices: [u32; 3],
    pub normals: [u32; 3],
    pub texture: u32,
}

impl MeshFace {
    pub fn is_smooth(&self) -> bool {
        self.normals[0] != NO_INDEX
    }
}

/// The geometry of a mesh, in object space. Vertices and normals are rounded to single
/// precision (POV-Ray stores them as floats); normals are unit length. Degenerate faces
/// were dropped while parsing, and a face is smooth only when its three normals differ.
#[derive(Clone, Debug, Default)]
pub struct MeshData {
    pub vertices: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub faces: Vec<MeshFace>,
}

/// The texture coordinates of a mesh's faces (`uv_vectors`, and `uv_indices` in mesh2):
/// three indices into `vectors` per face, in the order of [`MeshData::faces`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshUv {
    pub vectors: Vec<[f64; 2]>,
    pub faces: Vec<[u32; 3]>,
}

#[derive(Clone, Debug)]
pub struct Mesh {
    pub data: Arc<MeshData>,
    /// The textures faces refer to. Unlike the arrays they are the object's own: the
    /// transforms written after the mesh move them with it.
    pub textures: Vec<Texture>,
    /// `inside_vector`: the direction of the ray whose crossings decide the inside.
    /// Without one the mesh is a patch with no inside.
    pub inside_vector: Option<Vec3>,
    /// The faces' texture coordinates, shared by copies like `data`; `None` when the
    /// mesh gives none (POV-Ray then puts every point at uv <0, 0>).
    pub uv: Option<Arc<MeshUv>>,
}
