//! Reusable geometry for the renderer, kept apart from shading: rays, axis-aligned boxes
//! and polynomial root finding. Vectors and transforms come from [`lang::math`].

pub mod aabb;
pub mod ray;
pub mod roots;

pub use self::aabb::Aabb;
pub use self::ray::Ray;
pub use lang::math::{Transform, Vec3};
