//! Built-in functions that ask about an object's geometry: `min_extent`, `max_extent`,
//! `inside`, `trace`. The interpreter knows no geometry, so it forwards them to the
//! [`crate::ObjectQueries`] the front end installed (the renderer), if any.

use super::expr::Num;
use super::symbols::Entry;
use super::{PResult, Parser, Value};
use crate::ast::Object;
use crate::lexer::TokenKind;
use crate::math::Vec3;
use crate::source::Span;

fn num3(v: Vec3) -> Num {
    Num::from_slice(&v.to_array())
}

impl Parser {
    /// An object argument: an inline object or an object identifier.
    fn object_arg(&mut self) -> PResult<Object> {
        if let TokenKind::Ident(n) = self.peek()?.kind.clone() {
            if let Some(Value::Object(o)) = self.symbols.get(&n) {
                let o = (**o).clone();
                self.next()?;
                return Ok(o);
            }
        }
        match (self.item_hook)(self)? {
            Some(Value::Object(o)) => Ok(*o),
            _ => Err(self.unexpected("object identifier")),
        }
    }

    fn vector3(&mut self) -> PResult<Vec3> {
        let n = self.parse_full_numeric()?.promote(3);
        Ok(Vec3::new(n.c[0], n.c[1], n.c[2]))
    }

    /// `min_extent(O)`, `max_extent(O)`, `inside(O, P)`, `trace(O, A, B [, N])`; the keyword
    /// is next.
    pub(crate) fn object_function(&mut self, kw: &str, span: Span) -> PResult<Num> {
        let Some(q) = self.opts.object_queries.clone() else {
            let msg = format!("The function '{kw}' is not supported by povrs here.");
            return Err(self.error(msg, span));
        };
        self.next()?;
        self.expect_punct("(")?;
        let obj = self.object_arg()?;
        let v = match kw {
            "min_extent" | "max_extent" => {
                let (lo, hi) = q.extents(&obj);
                num3(if kw == "min_extent" { lo } else { hi })
            }
            "inside" => {
                self.expect_punct(",")?;
                let p = self.vector3()?;
                Num::float(if q.inside(&obj, p) { 1.0 } else { 0.0 })
            }
            _ => {
                self.expect_punct(",")?;
                let origin = self.vector3()?;
                self.expect_punct(",")?;
                let dir = self.vector3()?;
                let (hit, normal) = q
                    .trace(&obj, origin, dir)
                    .unwrap_or((Vec3::ZERO, Vec3::ZERO));
                if self.eat_punct(",")? {
                    let t = self.raw()?;
                    let TokenKind::Ident(name) = t.kind else {
                        return Err(
                            self.error("Expected identifier for the normal of trace.", t.span)
                        );
                    };
                    let normal = Value::Vector(normal.to_array().to_vec());
                    self.symbols.declare(name, Entry::Value(normal));
                }
                num3(hit)
            }
        };
        self.expect_punct(")")?;
        Ok(v)
    }
}
