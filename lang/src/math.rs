//! Small linear algebra shared by the interpreter and the renderer: 3-vectors and
//! affine transforms in POV-Ray's row-vector convention (`p' = p · M`).

use std::ops::{Add, AddAssign, Div, Index, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3 {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl Vec3 {
    pub const ZERO: Vec3 = Vec3::new(0.0, 0.0, 0.0);
    pub const X: Vec3 = Vec3::new(1.0, 0.0, 0.0);
    pub const Y: Vec3 = Vec3::new(0.0, 1.0, 0.0);
    pub const Z: Vec3 = Vec3::new(0.0, 0.0, 1.0);

    pub const fn new(x: f64, y: f64, z: f64) -> Vec3 {
        Vec3 { x, y, z }
    }
    pub const fn splat(v: f64) -> Vec3 {
        Vec3::new(v, v, v)
    }
    pub fn dot(self, o: Vec3) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    pub fn cross(self, o: Vec3) -> Vec3 {
        Vec3::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }
    pub fn length(self) -> f64 {
        self.dot(self).sqrt()
    }
    /// Unit vector; the zero vector stays zero (POV-Ray's `vnormalize` behaviour).
    pub fn normalize(self) -> Vec3 {
        let l = self.length();
        if l > 0.0 {
            self / l
        } else {
            Vec3::ZERO
        }
    }
    pub fn mul_elem(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x * o.x, self.y * o.y, self.z * o.z)
    }
    pub fn min(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x.min(o.x), self.y.min(o.y), self.z.min(o.z))
    }
    pub fn max(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x.max(o.x), self.y.max(o.y), self.z.max(o.z))
    }
    pub fn abs(self) -> Vec3 {
        Vec3::new(self.x.abs(), self.y.abs(), self.z.abs())
    }
    pub fn max_component(self) -> f64 {
        self.x.max(self.y).max(self.z)
    }
    pub fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
    pub fn from_array(a: [f64; 3]) -> Vec3 {
        Vec3::new(a[0], a[1], a[2])
    }
}

impl Index<usize> for Vec3 {
    type Output = f64;
    fn index(&self, i: usize) -> &f64 {
        match i {
            0 => &self.x,
            1 => &self.y,
            _ => &self.z,
        }
    }
}

impl Add for Vec3 {
    type Output = Vec3;
    fn add(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}
impl AddAssign for Vec3 {
    fn add_assign(&mut self, o: Vec3) {
        *self = *self + o;
    }
}
impl Sub for Vec3 {
    type Output = Vec3;
    fn sub(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}
impl Mul<f64> for Vec3 {
    type Output = Vec3;
    fn mul(self, s: f64) -> Vec3 {
        Vec3::new(self.x * s, self.y * s, self.z * s)
    }
}
impl Mul<Vec3> for f64 {
    type Output = Vec3;
    fn mul(self, v: Vec3) -> Vec3 {
        v * self
    }
}
impl Div<f64> for Vec3 {
    type Output = Vec3;
    fn div(self, s: f64) -> Vec3 {
        Vec3::new(self.x / s, self.y / s, self.z / s)
    }
}
impl Neg for Vec3 {
    type Output = Vec3;
    fn neg(self) -> Vec3 {
        Vec3::new(-self.x, -self.y, -self.z)
    }
}

/// A 4×4 matrix acting on row vectors: the last row holds the translation.
pub type Mat4 = [[f64; 4]; 4];

const IDENTITY: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

fn mat_mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut r = [[0.0; 4]; 4];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    r
}

/// An affine transform with its inverse kept beside it, as POV-Ray keeps them, so that
/// neither ever has to be recomputed from the other.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    pub m: Mat4,
    pub inv: Mat4,
}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Transform {
    pub const IDENTITY: Transform = Transform {
        m: IDENTITY,
        inv: IDENTITY,
    };

    pub fn is_identity(&self) -> bool {
        self.m == IDENTITY
    }

    pub fn translate(v: Vec3) -> Transform {
        let mut m = IDENTITY;
        let mut inv = IDENTITY;
        m[3][..3].copy_from_slice(&v.to_array());
        inv[3][..3].copy_from_slice(&(-v).to_array());
        Transform { m, inv }
    }

    /// Scaling; callers replace zero factors first, as POV-Ray does with a warning.
    pub fn scale(v: Vec3) -> Transform {
        let mut m = IDENTITY;
        let mut inv = IDENTITY;
        for i in 0..3 {
            m[i][i] = v[i];
            inv[i][i] = 1.0 / v[i];
        }
        Transform { m, inv }
    }

    /// `rotate <a,b,c>` in degrees: about x, then y, then z.
    pub fn rotate(deg: Vec3) -> Transform {
        let mut t = Transform::IDENTITY;
        for axis in 0..3 {
            let a = deg[axis].to_radians();
            if a == 0.0 {
                continue;
            }
            let (s, c) = a.sin_cos();
            let mut m = IDENTITY;
            let (i, j) = match axis {
                0 => (1, 2),
                1 => (2, 0),
                _ => (0, 1),
            };
            m[i][i] = c;
            m[j][j] = c;
            m[i][j] = s;
            m[j][i] = -s;
            let mut inv = m;
            inv[i][j] = -s;
            inv[j][i] = s;
            t = t.then(&Transform { m, inv });
        }
        t
    }

    /// Builds a transform from a full matrix; `None` when it cannot be inverted.
    pub fn from_matrix(m: Mat4) -> Option<Transform> {
        invert(&m).map(|inv| Transform { m, inv })
    }

    /// `self` followed by `next` (POV-Ray's `Compose_Transforms`).
    pub fn then(&self, next: &Transform) -> Transform {
        Transform {
            m: mat_mul(&self.m, &next.m),
            inv: mat_mul(&next.inv, &self.inv),
        }
    }

    pub fn inverse(&self) -> Transform {
        Transform {
            m: self.inv,
            inv: self.m,
        }
    }

    pub fn point(&self, p: Vec3) -> Vec3 {
        apply_point(&self.m, p)
    }
    pub fn direction(&self, d: Vec3) -> Vec3 {
        apply_dir(&self.m, d)
    }
    pub fn inv_point(&self, p: Vec3) -> Vec3 {
        apply_point(&self.inv, p)
    }
    pub fn inv_direction(&self, d: Vec3) -> Vec3 {
        apply_dir(&self.inv, d)
    }
    /// Object-space normal to world space (inverse transpose); not normalised.
    pub fn normal(&self, n: Vec3) -> Vec3 {
        let i = &self.inv;
        Vec3::new(
            n.x * i[0][0] + n.y * i[0][1] + n.z * i[0][2],
            n.x * i[1][0] + n.y * i[1][1] + n.z * i[1][2],
            n.x * i[2][0] + n.y * i[2][1] + n.z * i[2][2],
        )
    }
}

fn apply_point(m: &Mat4, p: Vec3) -> Vec3 {
    apply_dir(m, p) + Vec3::new(m[3][0], m[3][1], m[3][2])
}

fn apply_dir(m: &Mat4, d: Vec3) -> Vec3 {
    Vec3::new(
        d.x * m[0][0] + d.y * m[1][0] + d.z * m[2][0],
        d.x * m[0][1] + d.y * m[1][1] + d.z * m[2][1],
        d.x * m[0][2] + d.y * m[1][2] + d.z * m[2][2],
    )
}

/// Gauss-Jordan inversion with partial pivoting.
fn invert(m: &Mat4) -> Option<Mat4> {
    let mut a = *m;
    let mut inv = IDENTITY;
    for col in 0..4 {
        let pivot = (col..4).max_by(|&r, &s| a[r][col].abs().total_cmp(&a[s][col].abs()))?;
        if a[pivot][col].abs() < 1e-14 {
            return None;
        }
        a.swap(col, pivot);
        inv.swap(col, pivot);
        let p = a[col][col];
        for k in 0..4 {
            a[col][k] /= p;
            inv[col][k] /= p;
        }
        for r in 0..4 {
            if r != col {
                let f = a[r][col];
                if f != 0.0 {
                    for k in 0..4 {
                        a[r][k] -= f * a[col][k];
                        inv[r][k] -= f * inv[col][k];
                    }
                }
            }
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn rotations_follow_pov_conventions() {
        let z90 = Transform::rotate(Vec3::new(0.0, 0.0, 90.0));
        assert!(close(z90.point(Vec3::X), Vec3::Y));
        let y90 = Transform::rotate(Vec3::new(0.0, 90.0, 0.0));
        assert!(close(y90.point(Vec3::X), -Vec3::Z));
        let x90 = Transform::rotate(Vec3::new(90.0, 0.0, 0.0));
        assert!(close(x90.point(Vec3::Y), Vec3::Z));
        let xy = Transform::rotate(Vec3::new(90.0, 90.0, 0.0));
        assert!(close(xy.point(Vec3::X), -Vec3::Z));
    }

    #[test]
    fn composition_is_in_written_order() {
        let t = Transform::scale(Vec3::splat(2.0)).then(&Transform::translate(Vec3::X));
        assert!(close(t.point(Vec3::X), Vec3::new(3.0, 0.0, 0.0)));
        assert!(close(t.inv_point(Vec3::new(3.0, 0.0, 0.0)), Vec3::X));
    }

    #[test]
    fn matrix_inverse_round_trips() {
        let t = Transform::rotate(Vec3::new(10.0, 20.0, 30.0))
            .then(&Transform::scale(Vec3::new(1.0, 2.0, 3.0)))
            .then(&Transform::translate(Vec3::new(4.0, 5.0, 6.0)));
        let g = Transform::from_matrix(t.m).unwrap();
        let p = Vec3::new(0.3, -1.0, 2.0);
        assert!(close(g.inv_point(g.point(p)), p));
        assert!(close(t.inv_point(t.point(p)), p));
    }
}
