//! Values an identifier can hold.

use crate::ast;
use crate::math::Transform;

#[derive(Clone, Debug)]
pub enum Value {
    Float(f64),
    /// 2 to 5 components.
    Vector(Vec<f64>),
    Colour(ast::Colour),
    Str(String),
    Object(Box<ast::Object>),
    Texture(Vec<ast::Texture>),
    Pigment(ast::Pigment),
    Finish(ast::Finish),
    Normal(ast::Normal),
    Interior(ast::Interior),
    Camera(ast::Camera),
    Light(ast::Light),
    Transform(Transform),
    ColourMap(Vec<(f64, ast::PigmentEntry)>),
}
