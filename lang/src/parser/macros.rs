//! `#macro` definitions and macro calls: a call binds its arguments in a new symbol table
//! (single identifiers by reference, anything else by value) and pushes the body tokens as
//! a new frame. Nesting is limited so runaway recursion is an error, not a stack overflow.

use super::body::Body;
use super::stream::{Frame, FrameKind, Link};
use super::symbols::{Entry, Macro};
use super::{PResult, Parser, MAX_MACRO_DEPTH};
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

    fn raw_punct(&mut self, p: &str) -> PResult<()> {
        let t = self.raw()?;
        match t.kind {
            TokenKind::Punct(q) if q == p => Ok(()),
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
        // Commas are separators POV-Ray does not insist on: `(A B)` and `(A, B,)` are
        // accepted as well (shapes3.inc has a trailing comma).
        let mut params = Vec::new();
        loop {
            let t = self.raw()?;
            match &t.kind {
                TokenKind::Punct(")") => break,
                TokenKind::Punct(",") if !params.is_empty() => {}
                TokenKind::Ident(n) => params.push(n.clone()),
                other => {
                    let found = self.describe(other);
                    let msg = format!("Expected parameter name, {found} found instead");
                    return Err(self.error(msg, t.span));
                }
            }
        }
        let start = self.stream.top().pos;
        self.skip_to(&["end"], span, "macro")?;
        let f = self.stream.top();
        let (tokens, start, end) = f.tokens.share(start, f.pos - 2);
        let m = Macro {
            name: name.clone(),
            params,
            tokens,
            start,
            end,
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
        // The body's frame is pushed only after the arguments, so calls in arguments
        // (`M(M(M(1)))`) are limited by the expansion nesting, not by MAX_MACRO_DEPTH.
        let msg = "Too deeply nested macro calls in macro arguments.";
        let args = self.nested(at, msg, |p| p.macro_args(&m))?;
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
            tokens: Body::Shared(m.tokens.clone()),
            pos: m.start,
            end: m.end,
            kind: FrameKind::Macro,
            link: Some(Link::Macro { mac: m, at }),
            conds: Vec::new(),
            own_table: true,
        });
        Ok(())
    }

    /// The arguments of a call to `m`, up to and including the `)`.
    fn macro_args(&mut self, m: &Macro) -> PResult<Vec<Entry>> {
        let mut args = Vec::with_capacity(m.params.len());
        if self.eat_punct(")")? {
            return Ok(args);
        }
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
        Ok(args)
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
                // A name local to a macro whose body ends right here (`N(M(1))` where `M`
                // ends with its parameter) is passed by value: its table is about to go.
                let lasting =
                    self.symbols.top() - self.stream.ending_tables().min(self.symbols.top());
                return match self.symbols.locate(n) {
                    Some((table, name)) if table <= lasting => {
                        self.next()?;
                        Ok(Entry::Ref { table, name })
                    }
                    Some(_) => {
                        let v = self.symbols.get(n).cloned();
                        self.next()?;
                        let v = v.ok_or_else(|| self.unexpected("macro argument"))?;
                        Ok(Entry::Value(v))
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
