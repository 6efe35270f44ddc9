//! `#macro` definitions and macro calls: a call binds its arguments in a new symbol table
//! (single identifiers by reference, anything else by value) and pushes the body tokens as
//! a new frame. Nesting is limited so runaway recursion is an error, not a stack overflow.

use super::stream::{Frame, FrameKind};
use super::symbols::{Entry, Macro};
use super::{PResult, Parser, MAX_MACRO_DEPTH};
use crate::diag::ChainLink;
use crate::lexer::TokenKind;
use crate::source::Span;
use std::rc::Rc;

impl Parser {
    fn raw_ident(&mut self, what: &str) -> PResult<(Rc<str>, Span)> {
        let t = self.raw()?;
        match &t.kind {
            TokenKind::Ident(n) => Ok((n.clone(), t.span)),
            other => {
                let msg = format!("Expected {what}, {} found instead", self.describe(other));
                Err(self.error(msg, t.span))
            }
        }
    }

    fn raw_punct(&mut self, p: &str) -> PResult<bool> {
        let t = self.raw()?;
        match t.kind {
            TokenKind::Punct(q) if q == p => Ok(true),
            TokenKind::Punct(",") if p == ")" => Ok(false),
            ref other => {
                let msg = format!("Expected '{p}', {} found instead", self.describe(other));
                Err(self.error(msg, t.span))
            }
        }
    }

    /// `#macro Name(P1, …) body #end`: records the body's token range.
    pub(crate) fn dir_macro(&mut self, span: Span) -> PResult<()> {
        let (name, _) = self.raw_ident("macro name")?;
        self.raw_punct("(")?;
        let mut params = Vec::new();
        if self
            .stream
            .raw_peek()
            .is_some_and(|t| t.kind == TokenKind::Punct(")"))
        {
            self.raw()?;
        } else {
            loop {
                params.push(self.raw_ident("parameter name")?.0);
                if self.raw_punct(")")? {
                    break;
                }
            }
        }
        let start = self.stream.top().pos;
        self.skip_to(&["end"], span, "macro")?;
        let f = self.stream.top();
        let m = Macro {
            name: name.clone(),
            params,
            tokens: f.tokens.clone(),
            start,
            end: f.pos - 2,
        };
        self.symbols.declare(name, Entry::Macro(Rc::new(m)));
        Ok(())
    }

    /// A call `Name(args)`; the name token has been consumed.
    pub(crate) fn invoke_macro(&mut self, m: Rc<Macro>, at: Span) -> PResult<()> {
        if self.stream.macro_depth() >= MAX_MACRO_DEPTH {
            let msg = format!(
                "Too many nested macro calls (more than {MAX_MACRO_DEPTH}) in macro '{}'; \
                 runaway recursion?",
                m.name
            );
            return Err(self.error(msg, at));
        }
        self.expect_punct("(")?;
        let mut args = Vec::with_capacity(m.params.len());
        if !self.eat_punct(")")? {
            // A missing comma is accepted while parameters remain, as in POV-Ray
            // (`Align_Object(Center_Object(O, x) -y, 0)`).
            loop {
                args.push(self.macro_arg()?);
                let more = self.eat_punct(",")?
                    || (args.len() < m.params.len() && !self.peek_is_punct(")")?);
                if !more {
                    break;
                }
            }
            self.expect_punct(")")?;
        }
        if args.len() != m.params.len() {
            let (want, got) = (m.params.len(), args.len());
            let msg = if got < want {
                format!("Expected {want} parameters but only {got} found.")
            } else {
                format!("Expected {want} parameters but {got} found.")
            };
            let span = Span {
                end: self.last_span().end,
                ..at
            };
            return Err(self.error(msg, span));
        }
        self.symbols.push();
        for (p, a) in m.params.iter().zip(args) {
            self.symbols.bind(p.clone(), a);
        }
        self.stream.frames.push(Frame {
            tokens: m.tokens.clone(),
            pos: m.start,
            end: m.end,
            kind: FrameKind::Macro,
            link: Some(ChainLink::Macro {
                name: m.name.to_string(),
                at,
            }),
            conds: Vec::new(),
            own_table: true,
        });
        Ok(())
    }

    /// One argument: a lone identifier is passed by reference, anything else by value.
    fn macro_arg(&mut self) -> PResult<Entry> {
        let t = self.peek()?.clone();
        if let TokenKind::Ident(n) = &t.kind {
            let lone = self
                .stream
                .raw_peek()
                .is_some_and(|r| matches!(r.kind, TokenKind::Punct(",") | TokenKind::Punct(")")));
            if lone {
                return match self.symbols.locate(n) {
                    Some((table, name)) => {
                        self.next()?;
                        Ok(Entry::Ref { table, name })
                    }
                    None => Err(self.error(
                        format!(
                            "Cannot pass uninitialized identifier '{n}' as macro parameter. \
                             Initialize identifier first."
                        ),
                        t.span,
                    )),
                };
            }
        }
        Ok(Entry::Value(self.parse_rvalue()?))
    }
}
