//! Primary rays (§4 of the semantics brief, tracepixel.cpp `CreateCameraRay`): the
//! perspective and orthographic projections, and the fisheye, ultra-wide-angle, omnimax,
//! panoramic, cylindrical and spherical ones. Pixel (i, j) is sampled at its centre.

use crate::math::{Ray, Vec3};
use lang::ast::{Camera as AstCamera, CameraKind};
use lang::diag::Diagnostic;
use std::f64::consts::{FRAC_PI_2, PI};

#[derive(Clone, Debug)]
pub struct Camera {
    kind: CameraKind,
    location: Vec3,
    direction: Vec3,
    right: Vec3,
    up: Vec3,
    len_right: f64,
    len_up: f64,
    aspect: f64,
    /// Full angle in degrees for the projections that use one.
    angle: f64,
    width: f64,
    height: f64,
}

impl Camera {
    /// Builds the camera for a `width` × `height` image.
    pub fn new(cam: &AstCamera, width: u32, height: u32, warnings: &mut Vec<Diagnostic>) -> Camera {
        let (len_right, len_up) = (cam.right.length(), cam.up.length());
        let (aspect, normalise) = match cam.kind {
            CameraKind::Cylinder(1 | 3) => (len_up, true),
            CameraKind::Cylinder(_) => (len_right, true),
            CameraKind::UltraWideAngle => (len_up / len_right, true),
            CameraKind::Omnimax | CameraKind::Fisheye => (len_right / len_up, true),
            _ => (len_right / len_up, false),
        };
        if let CameraKind::Cylinder(n) = cam.kind {
            if !(1..=4).contains(&n) {
                warnings.push(Diagnostic::warning(
                    format!("cylinder camera type {n} does not exist; using type 1"),
                    cam.span,
                ));
            }
        }
        let norm = |v: Vec3| if normalise { v.normalize() } else { v };
        let default_angle = if cam.kind == CameraKind::Spherical {
            360.0
        } else {
            90.0
        };
        Camera {
            kind: match cam.kind {
                CameraKind::Cylinder(n) if !(1..=4).contains(&n) => CameraKind::Cylinder(1),
                k => k,
            },
            location: cam.location,
            direction: norm(cam.direction),
            right: norm(cam.right),
            up: norm(cam.up),
            len_right,
            len_up,
            aspect,
            angle: cam.angle.unwrap_or(default_angle),
            width: width.max(1) as f64,
            height: height.max(1) as f64,
        }
    }

    pub fn location(&self) -> Vec3 {
        self.location
    }

    /// Whether ray origins vary over the image, so that the interiors containing the
    /// camera must be found per ray.
    pub fn moving_origin(&self) -> bool {
        matches!(
            self.kind,
            CameraKind::Orthographic | CameraKind::Cylinder(3 | 4)
        )
    }

    /// The ray through image position (`x`, `y`) in pixels from the top-left corner (the
    /// centre of pixel (i, j) is (i + 0.5, j + 0.5)); `None` where the projection traces
    /// nothing (outside a fisheye's circle).
    pub fn ray(&self, x: f64, y: f64) -> Option<Ray> {
        let (w, h) = (self.width, self.height);
        // Centred coordinates in [-0.5, 0.5] and [-1, 1], y up.
        let (cx, cy) = (x / w - 0.5, 0.5 - y / h);
        let (ux, uy) = (2.0 * x / w - 1.0, 1.0 - 2.0 * y / h);
        let (d, r, u) = (self.direction, self.right, self.up);
        let dir = |a: f64, b: f64, c: f64| r * a + u * b + d * c;
        let ray = |dir: Vec3| Some(Ray::new(self.location, dir));
        match self.kind {
            CameraKind::Perspective => ray(dir(cx, cy, 1.0)),
            CameraKind::Orthographic => Some(Ray::new(self.location + r * cx + u * cy, d)),
            CameraKind::Fisheye => {
                let (x0, y0) = (ux * self.len_right, uy * self.len_up);
                let (phi, rad) = polar(x0, y0)?;
                let theta = rad * self.angle.to_radians() * 0.5;
                ray(dir(
                    phi.cos() * theta.sin(),
                    phi.sin() * theta.sin(),
                    theta.cos(),
                ))
            }
            CameraKind::Omnimax => {
                let (x0, y0) = omnimax_square(ux, uy, self.aspect);
                let (phi, rad) = polar(x0, y0)?;
                let theta = 1.411269 * rad - 0.09439 * rad.powi(3) + 0.25674 * rad.powi(5);
                let (sx, sy, cyv) = (phi.sin(), theta.sin(), theta.cos());
                if sx * sy < (135.0f64).to_radians().tan() * cyv {
                    return None;
                }
                ray(dir(phi.cos() * sy, sx * sy, cyv))
            }
            CameraKind::Panoramic => {
                let a = (1.0 - x / w) * PI;
                let b = FRAC_PI_2 * uy;
                let ty = if (FRAC_PI_2 - b.abs()).abs() < 1e-10 {
                    2e10 * b.signum()
                } else {
                    b.tan()
                };
                ray(dir(a.cos(), ty, a.sin()))
            }
            CameraKind::UltraWideAngle => {
                let a = cx * self.angle.to_radians();
                let b = cy * self.angle.to_radians() * self.aspect;
                ray(dir(a.sin(), b.sin(), a.cos() * b.cos()))
            }
            CameraKind::Cylinder(n) => self.cylinder_ray(n, cx, cy),
            CameraKind::Spherical => {
                let v_angle = self.angle * 0.5;
                let lat = cy * v_angle.to_radians();
                let lon = cx * self.angle.to_radians();
                let v1 = axis_rotate(d, r, -lat);
                ray(axis_rotate(v1, u, lon))
            }
        }
    }

    fn cylinder_ray(&self, n: u8, cx: f64, cy: f64) -> Option<Ray> {
        let (d, r, u) = (self.direction, self.right, self.up);
        let angle = self.angle.to_radians();
        match n {
            1 => {
                let a = cx * angle;
                Some(Ray::new(
                    self.location,
                    r * a.sin() + u * (cy * self.aspect) + d * a.cos(),
                ))
            }
            2 => {
                let b = cy * angle;
                Some(Ray::new(
                    self.location,
                    r * (cx * self.aspect) + u * b.sin() + d * b.cos(),
                ))
            }
            3 => {
                let a = cx * angle;
                let origin = self.location + u * (cy * self.aspect);
                Some(Ray::new(origin, r * a.sin() + d * a.cos()))
            }
            _ => {
                let b = cy * angle;
                let origin = self.location + r * (cx * self.aspect);
                Some(Ray::new(origin, u * b.sin() + d * b.cos()))
            }
        }
    }
}

/// Angle and radius of (x, y) on the unit disc; `None` outside it.
fn polar(x: f64, y: f64) -> Option<(f64, f64)> {
    let rad = (x * x + y * y).sqrt();
    if rad > 1.0 {
        return None;
    }
    let phi = if rad == 0.0 {
        0.0
    } else if x < 0.0 {
        PI - (y / rad).asin()
    } else {
        (y / rad).asin()
    };
    Some((phi, rad))
}

/// Omnimax's fit of the image rectangle onto its dome projection.
fn omnimax_square(x: f64, y: f64, aspect: f64) -> (f64, f64) {
    const K: f64 = 1.283458;
    if aspect > 1.0 {
        if aspect > K {
            (x * aspect / K, (y - 1.0) / K + 1.0)
        } else {
            (x, (y - 1.0) / aspect + 1.0)
        }
    } else {
        (x, y / aspect)
    }
}

/// Rotates `p` about the unit-normalised `axis` by `angle` radians (POV-Ray's
/// `Compute_Axis_Rotation_Transform`).
fn axis_rotate(p: Vec3, axis: Vec3, angle: f64) -> Vec3 {
    let v = axis.normalize();
    let (s, c) = angle.sin_cos();
    p * c + v.cross(p) * s + v * (v.dot(p) * (1.0 - c))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cam(kind: CameraKind) -> Camera {
        let ast = AstCamera {
            kind,
            ..AstCamera::default()
        };
        Camera::new(&ast, 4, 2, &mut Vec::new())
    }

    #[test]
    fn perspective_rays_pass_through_pixel_centres() {
        let r = cam(CameraKind::Perspective).ray(0.5, 0.5).unwrap();
        let expect = Vec3::new((0.125 - 0.5) * 1.33, 0.25, 1.0).normalize();
        assert!((r.dir - expect).length() < 1e-12);
    }

    #[test]
    fn orthographic_rays_are_parallel() {
        let ast = AstCamera {
            kind: CameraKind::Orthographic,
            location: Vec3::new(0.0, 0.0, -10.0),
            right: Vec3::new(16.0, 0.0, 0.0),
            up: Vec3::new(0.0, 8.0, 0.0),
            ..AstCamera::default()
        };
        let cam = Camera::new(&ast, 16, 8, &mut Vec::new());
        let r = cam.ray(0.5, 0.5).unwrap();
        assert_eq!(r.dir, Vec3::Z);
        assert!((r.origin - Vec3::new(-7.5, 3.5, -10.0)).length() < 1e-12);
        assert!(cam.moving_origin());
    }

    #[test]
    fn fisheye_centre_looks_ahead_and_corners_trace_nothing() {
        let c = cam(CameraKind::Fisheye);
        assert!((c.ray(2.0, 1.0).unwrap().dir - Vec3::Z).length() < 1e-12);
        assert!(c.ray(0.0, 0.0).is_none());
    }

    #[test]
    fn axis_rotation_is_right_handed_about_the_axis() {
        let p = axis_rotate(Vec3::X, Vec3::Z, FRAC_PI_2);
        assert!((p - Vec3::Y).length() < 1e-12);
    }

    #[test]
    fn spherical_centre_and_edges() {
        let c = cam(CameraKind::Spherical);
        assert!((c.ray(2.0, 1.0).unwrap().dir - Vec3::Z).length() < 1e-12);
        // right edge: 180° of longitude → straight behind
        let back = c.ray(4.0, 1.0).unwrap().dir;
        assert!((back - -Vec3::Z).length() < 1e-9, "{back:?}");
    }
}
