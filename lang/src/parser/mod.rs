//! The directive and macro interpreter and the token-level API the scene grammar uses.
//!
//! CONTRACT (between the interpreter and `crate::scene`): `peek`/`next` return tokens after
//! every directive (`#if`, `#while`, `#declare`, `#include`, macro calls, …) has been
//! carried out, so the scene grammar never sees a directive. Identifiers that name values
//! are returned as `Ident` tokens; the grammar asks `ident_value` for their value.
//! Skeleton: the interpreter owner replaces the bodies.

use crate::ast::Colour;
use crate::diag::Diagnostic;
use crate::math::Vec3;
use crate::source::Span;

pub mod value;
pub use value::Value;

pub type PResult<T> = Result<T, Box<Diagnostic>>;

#[derive(Clone, Debug, PartialEq)]
pub enum TokenKind {
    /// A reserved word, e.g. `sphere`.
    Keyword(&'static str),
    Ident(std::rc::Rc<str>),
    Float(f64),
    Str(std::rc::Rc<str>),
    /// Punctuation and operators: `{ } ( ) [ ] < > <= >= = != ! & | + - * / ? : , . ;`
    Punct(&'static str),
    Eof,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    pub kind: TokenKind,
    pub span: Span,
}

pub struct Parser {
    _private: (),
}

#[allow(unused_variables)]
impl Parser {
    /// The next token after directive expansion, without consuming it.
    pub fn peek(&mut self) -> PResult<&Token> {
        unimplemented!()
    }
    pub fn next(&mut self) -> PResult<Token> {
        unimplemented!()
    }
    /// Consumes the keyword if it is next.
    pub fn eat_keyword(&mut self, kw: &str) -> PResult<bool> {
        unimplemented!()
    }
    pub fn expect_keyword(&mut self, kw: &str) -> PResult<Span> {
        unimplemented!()
    }
    /// Consumes the punctuation if it is next.
    pub fn eat_punct(&mut self, p: &str) -> PResult<bool> {
        unimplemented!()
    }
    pub fn expect_punct(&mut self, p: &str) -> PResult<Span> {
        unimplemented!()
    }
    /// The value of a declared identifier, if `name` is one.
    pub fn ident_value(&self, name: &str) -> Option<&Value> {
        unimplemented!()
    }
    /// A float expression (POV-Ray's `Parse_Float`).
    pub fn parse_float(&mut self) -> PResult<f64> {
        unimplemented!()
    }
    /// A vector expression; a float is promoted to all three components.
    pub fn parse_vector(&mut self) -> PResult<Vec3> {
        unimplemented!()
    }
    /// A colour, with the whole colour syntax (`rgb…`, `color`, `red … transmit`, colour
    /// identifiers and expressions).
    pub fn parse_colour(&mut self) -> PResult<Colour> {
        unimplemented!()
    }
    pub fn parse_string(&mut self) -> PResult<String> {
        unimplemented!()
    }
    /// An error at `span`, with the current include and macro chain attached.
    pub fn error(&self, message: impl Into<String>, span: Span) -> Box<Diagnostic> {
        unimplemented!()
    }
    /// Records a warning (with the chain); the same message at the same place is kept once.
    pub fn warn(&mut self, message: impl Into<String>, span: Span) {
        unimplemented!()
    }
}
