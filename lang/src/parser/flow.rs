//! Conditionals and loops: `#if/#ifdef/#ifndef/#elseif/#else`, `#switch/#case/#range/
//! #break`, `#while`, `#for` and `#end`. False branches are skipped at token level (nesting
//! counted); loops rewind the frame to a saved token index.

use super::symbols::Entry;
use super::{PResult, Parser, Value};
use crate::lexer::TokenKind;
use crate::source::Span;
use std::rc::Rc;

/// POV-Ray's `EPSILON`: float equality tolerance in the language.
pub(crate) const EPSILON: f64 = 1e-10;

/// An open block in a frame.
#[derive(Debug)]
pub(crate) enum Cond {
    If {
        span: Span,
    },
    Switch {
        span: Span,
    },
    While {
        span: Span,
        cond_pos: usize,
    },
    For {
        span: Span,
        var: Rc<str>,
        end: f64,
        step: f64,
        body_pos: usize,
    },
}

impl Cond {
    pub fn span(&self) -> Span {
        match self {
            Cond::If { span } | Cond::Switch { span } => *span,
            Cond::While { span, .. } | Cond::For { span, .. } => *span,
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            Cond::If { .. } => "if",
            Cond::Switch { .. } => "switch",
            Cond::While { .. } => "while",
            Cond::For { .. } => "for",
        }
    }
    /// Where a loop goes back to: tokens from there on must stay available.
    pub fn resume_pos(&self) -> Option<usize> {
        match self {
            Cond::While { cond_pos, .. } => Some(*cond_pos),
            Cond::For { body_pos, .. } => Some(*body_pos),
            _ => None,
        }
    }
    fn breakable(&self) -> bool {
        !matches!(self, Cond::If { .. })
    }
}

/// Directives that open a block closed by `#end`.
const OPENERS: [&str; 7] = ["if", "ifdef", "ifndef", "while", "for", "switch", "macro"];

impl Parser {
    fn push_cond(&mut self, c: Cond) {
        self.stream.top().conds.push(c);
    }

    /// Skips raw tokens of the current frame to the first directive in `stops` at nesting
    /// depth 0, consuming it; returns its keyword. `open` is the block being skipped.
    pub(crate) fn skip_to(
        &mut self,
        stops: &[&str],
        open: Span,
        what: &str,
    ) -> PResult<&'static str> {
        let mut depth = 0usize;
        let mut i = self.stream.top().pos;
        let mut hash = false;
        while let Some(t) = self.stream.top_token(i) {
            i += 1;
            match (&t.kind, hash) {
                (TokenKind::Keyword(k), true) => {
                    let k = *k;
                    if OPENERS.contains(&k) {
                        depth += 1;
                    } else if depth == 0 && stops.contains(&k) {
                        self.stream.top().pos = i;
                        self.stream.settle();
                        return Ok(k);
                    } else if k == "end" {
                        depth = depth.saturating_sub(1);
                    }
                    hash = false;
                }
                (kind, _) => hash = *kind == TokenKind::Punct("#"),
            }
        }
        let f = self.stream.top();
        f.pos = f.end;
        Err(self.no_end(what, open))
    }

    /// POV-Ray's "End of file reached but #end expected.", pointing at the open block.
    pub(crate) fn no_end(&self, what: &str, open: Span) -> Box<crate::diag::Diagnostic> {
        let mut d = self.error("End of file reached but #end expected.", open);
        d.help = Some(format!("this #{what} has no matching #end"));
        d
    }

    /// `( full-expression )` as a truth value.
    pub(crate) fn paren_condition(&mut self) -> PResult<bool> {
        self.expect_punct("(")?;
        let v = self.parse_full_numeric()?.c[0];
        self.expect_punct(")")?;
        Ok(v.abs() > EPSILON)
    }

    pub(crate) fn dir_if(&mut self, span: Span) -> PResult<()> {
        let c = self.paren_condition()?;
        self.if_chain(c, span)
    }

    fn if_chain(&mut self, mut c: bool, span: Span) -> PResult<()> {
        loop {
            if c {
                self.push_cond(Cond::If { span });
                return Ok(());
            }
            match self.skip_to(&["else", "elseif", "end"], span, "if")? {
                "else" => c = true,
                "elseif" => c = self.paren_condition()?,
                _ => return Ok(()),
            }
        }
    }

    /// `#ifdef (Name)` / `#ifndef (Name)`; the name is read without macro expansion.
    pub(crate) fn dir_ifdef(&mut self, span: Span, negate: bool) -> PResult<()> {
        self.expect_punct("(")?;
        let defined = self.raw_defined()?;
        self.expect_punct(")")?;
        self.if_chain(defined != negate, span)
    }

    /// Reads one raw identifier and tells whether it is declared (array elements too).
    pub(crate) fn raw_defined(&mut self) -> PResult<bool> {
        let t = self.raw()?;
        match &t.kind {
            TokenKind::Ident(n) => {
                let name = n.clone();
                if self.files.contains_key(&name) {
                    return Ok(true);
                }
                if !self.peek_is_punct("[")? {
                    return Ok(self.symbols.entry(&name).is_some());
                }
                let idx = self.parse_subscripts()?;
                Ok(match self.symbols.get(&name) {
                    Some(Value::Array(a)) => {
                        a.flat_index(&idx).is_some_and(|i| a.items[i].is_some())
                    }
                    _ => false,
                })
            }
            TokenKind::Keyword(_) => Ok(true),
            _ => Err(self.error(
                format!(
                    "Expected identifier, {} found instead",
                    self.describe(&t.kind)
                ),
                t.span,
            )),
        }
    }

    /// `#else`/`#elseif` met while running a branch: leave the `#if`, or fall through in a
    /// `#switch`.
    pub(crate) fn dir_else(&mut self, span: Span, kw: &str) -> PResult<()> {
        match self.stream.top().conds.last() {
            Some(Cond::If { span: open }) => {
                let open = *open;
                self.skip_to(&["end"], open, "if")?;
                self.stream.top().conds.pop();
                Ok(())
            }
            Some(Cond::Switch { .. }) if kw == "else" => Ok(()),
            _ => Err(self.error(format!("Mis-matched '#{kw}'."), span)),
        }
    }

    pub(crate) fn dir_end(&mut self, span: Span) -> PResult<()> {
        match self.stream.top().conds.pop() {
            None => Err(self.error("Mis-matched '#end'.", span)),
            Some(Cond::If { .. } | Cond::Switch { .. }) => Ok(()),
            Some(Cond::While { span, cond_pos }) => {
                self.stream.top().pos = cond_pos;
                self.while_test(span, cond_pos)
            }
            Some(Cond::For {
                span,
                var,
                end,
                step,
                body_pos,
            }) => {
                let v = match self.symbols.get(&var) {
                    Some(Value::Float(v)) => *v + step,
                    _ => {
                        return Err(self.error(
                            format!("#for loop variable '{var}' is no longer a float."),
                            span,
                        ))
                    }
                };
                self.for_test(
                    Cond::For {
                        span,
                        var,
                        end,
                        step,
                        body_pos,
                    },
                    v,
                    false,
                )
            }
        }
    }

    pub(crate) fn dir_while(&mut self, span: Span) -> PResult<()> {
        let cond_pos = self.stream.top().pos;
        self.while_test(span, cond_pos)
    }

    fn while_test(&mut self, span: Span, cond_pos: usize) -> PResult<()> {
        // The condition is read again at each pass: its tokens must not be dropped while
        // it is read, before the loop is open.
        let held = self.stream.hold.replace(cond_pos);
        let c = self.paren_condition();
        self.stream.hold = held;
        if c? {
            self.push_cond(Cond::While { span, cond_pos });
        } else {
            self.skip_to(&["end"], span, "while")?;
        }
        Ok(())
    }

    /// `#for (Ident, Start, End [, Step])`: inclusive end, bounds evaluated once.
    pub(crate) fn dir_for(&mut self, span: Span) -> PResult<()> {
        self.expect_punct("(")?;
        let t = self.raw()?;
        let TokenKind::Ident(var) = t.kind.clone() else {
            let found = self.describe(&t.kind);
            return Err(self.error(
                format!("Expected identifier, {found} found instead"),
                t.span,
            ));
        };
        self.expect_punct(",")?;
        let start = self.parse_full_numeric()?.c[0];
        self.expect_punct(",")?;
        let end = self.parse_full_numeric()?.c[0];
        let step = if self.eat_punct(",")? {
            self.parse_full_numeric()?.c[0]
        } else {
            1.0
        };
        self.expect_punct(")")?;
        if step == 0.0 {
            return Err(self.error("#for loop step must not be zero.", span));
        }
        let body_pos = self.stream.top().pos;
        self.for_test(
            Cond::For {
                span,
                var,
                end,
                step,
                body_pos,
            },
            start,
            true,
        )
    }

    /// Sets the loop variable to `v` and runs the body again if `v` is in range; otherwise
    /// skips the body when the loop is `starting` (at `#end` it is already behind us).
    fn for_test(&mut self, c: Cond, v: f64, starting: bool) -> PResult<()> {
        let Cond::For {
            span,
            var,
            end,
            step,
            body_pos,
        } = &c
        else {
            unreachable!()
        };
        self.symbols
            .local(var.clone(), Entry::Value(Value::Float(v)));
        let more = if *step > 0.0 { v <= *end } else { v >= *end };
        if more {
            self.stream.top().pos = *body_pos;
            self.push_cond(c);
        } else if starting {
            let span = *span;
            self.skip_to(&["end"], span, "for")?;
        }
        Ok(())
    }

    pub(crate) fn dir_switch(&mut self, span: Span) -> PResult<()> {
        self.expect_punct("(")?;
        let v = self.parse_full_numeric()?.c[0];
        self.expect_punct(")")?;
        let mut k = self.skip_to(&["case", "range", "else", "end"], span, "switch")?;
        loop {
            let hit = match k {
                "case" => {
                    self.expect_punct("(")?;
                    let a = self.parse_full_numeric()?.c[0];
                    self.expect_punct(")")?;
                    (v - a).abs() < EPSILON
                }
                "range" => {
                    self.expect_punct("(")?;
                    let lo = self.parse_full_numeric()?.c[0];
                    self.expect_punct(",")?;
                    let hi = self.parse_full_numeric()?.c[0];
                    self.expect_punct(")")?;
                    lo <= v && v <= hi
                }
                "else" => true,
                _ => return Ok(()),
            };
            if hit {
                self.push_cond(Cond::Switch { span });
                return Ok(());
            }
            k = self.skip_to(&["case", "range", "else", "end"], span, "switch")?;
        }
    }

    /// `#case`/`#range` met while running a clause: C-style fall-through, the condition is
    /// skipped without being evaluated.
    pub(crate) fn dir_case(&mut self, span: Span) -> PResult<()> {
        if !matches!(self.stream.top().conds.last(), Some(Cond::Switch { .. })) {
            return Err(self.error("Mis-matched '#case' or '#range'.", span));
        }
        self.expect_punct("(")?;
        let mut depth = 1;
        while depth > 0 {
            match self.raw()?.kind {
                TokenKind::Punct("(") => depth += 1,
                TokenKind::Punct(")") => depth -= 1,
                TokenKind::Eof => return Err(self.error("No matching ) for this (.", span)),
                _ => {}
            }
        }
        Ok(())
    }

    /// `#break`: leaves the innermost `#switch`, `#while` or `#for`, else the macro.
    pub(crate) fn dir_break(&mut self, span: Span) -> PResult<()> {
        let conds = &self.stream.top().conds;
        match conds.iter().rposition(Cond::breakable) {
            Some(i) => {
                let open = conds[i].span();
                for _ in i..conds.len() {
                    self.skip_to(&["end"], open, "switch")?;
                }
                self.stream.top().conds.truncate(i);
                Ok(())
            }
            None if self.stream.macro_depth() > 0
                && matches!(self.stream.top().kind, super::stream::FrameKind::Macro) =>
            {
                self.pop_frame();
                Ok(())
            }
            None => Err(self.error("Invalid context for #break", span)),
        }
    }
}
