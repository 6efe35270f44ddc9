//! Reusable geometry for the renderer, kept apart from shading: rays, axis-aligned boxes
//! and polynomial root finding (closed forms, Sturm sequences). Vectors and transforms
//! come from [`lang::math`].

pub mod aabb;
pub mod polysolve;
pub mod ray;
pub mod roots;
pub mod sturm;

pub use self::aabb::Aabb;
pub use self::ray::Ray;
pub use lang::math::{Transform, Vec3};
