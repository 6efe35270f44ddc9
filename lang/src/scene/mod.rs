//! The scene grammar: objects, textures, camera, lights and settings, built into the AST on
//! top of the interpreter's token API (`crate::parser::Parser`).
//!
//! CONTRACT (with the interpreter): the interpreter calls `parse_scene` for the top level and
//! `parse_declared_item` for the right-hand side of `#declare`/`#local` when it starts with a
//! scene keyword. Skeleton: the scene-grammar owner replaces the bodies.

use crate::ast::Scene;
use crate::parser::{PResult, Parser, Value};

/// Parses top-level scene statements until end of input.
pub fn parse_scene(p: &mut Parser) -> PResult<Scene> {
    let _ = p;
    unimplemented!()
}

/// Parses a scene item (`sphere {…}`, `texture {…}`, `pigment {…}`, `finish {…}`,
/// `camera {…}`, `light_source {…}`, `transform {…}`, `color_map {…}`, …) as a value, when
/// the next token starts one. Returns `None` (consuming nothing) otherwise.
pub fn parse_declared_item(p: &mut Parser) -> PResult<Option<Value>> {
    let _ = p;
    unimplemented!()
}
