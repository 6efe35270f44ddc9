//! `spline { [Ident] [linear_spline|quadratic_spline|cubic_spline|natural_spline]
//! t, V … }` and spline calls `S(t [, kind])`.

use super::expr::Num;
use super::{PResult, Parser, Value};
use crate::lexer::TokenKind;
use crate::spline::{Spline, SplineKind};
use std::sync::Arc;

fn kind_of(kw: &str) -> Option<SplineKind> {
    Some(match kw {
        "linear_spline" => SplineKind::Linear,
        "quadratic_spline" => SplineKind::Quadratic,
        "cubic_spline" => SplineKind::Cubic,
        "natural_spline" => SplineKind::Natural,
        _ => return None,
    })
}

impl Parser {
    fn eat_spline_kind(&mut self) -> PResult<Option<SplineKind>> {
        let k = match self.peek()?.kind {
            TokenKind::Keyword(k) => kind_of(k),
            _ => None,
        };
        if k.is_some() {
            self.next()?;
        }
        Ok(k)
    }

    /// `spline { … }` (the keyword is next).
    pub(crate) fn parse_spline(&mut self) -> PResult<Value> {
        self.expect_keyword("spline")?;
        self.expect_punct("{")?;
        let mut s = Spline::new(SplineKind::Linear);
        if let TokenKind::Ident(n) = self.peek()?.kind.clone() {
            if let Some(Value::Spline(base)) = self.symbols.get(&n) {
                s = (**base).clone();
                self.next()?;
            }
        }
        if let Some(k) = self.eat_spline_kind()? {
            s = s.with_kind(k);
        }
        while !self.eat_punct("}")? {
            let par = self.parse_float()?;
            self.eat_punct(",")?;
            let v = self.parse_numeric()?;
            self.eat_punct(",")?;
            s.insert(par, v.c, v.n.max(2));
        }
        Ok(Value::Spline(Arc::new(s)))
    }

    /// A call `S(t [, kind])` of a spline identifier (`S` is next).
    pub(crate) fn call_spline(&mut self, s: &Spline) -> PResult<Num> {
        let at = self.next()?.span;
        self.expect_punct("(")?;
        let t = self.float_arg()?;
        let other;
        let mut s = s;
        if self.eat_punct(",")? {
            match self.eat_spline_kind()? {
                Some(k) => {
                    other = s.with_kind(k);
                    s = &other;
                }
                None => return Err(self.unexpected("spline type")),
            }
        }
        self.expect_punct(")")?;
        match s.eval(t) {
            Some(v) => Ok(Num::from_slice(&v[..s.terms])),
            None => Err(self.error("Spline has no entries.", at)),
        }
    }
}
