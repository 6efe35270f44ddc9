//! Acceleration structures. Finite top-level objects go into a [`bvh::Bvh`]; objects
//! without useful bounds (planes, inverted shapes) are tested separately by the caller.

pub mod bvh;

pub use self::bvh::Bvh;
