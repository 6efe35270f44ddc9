//! Declaration replay: a `#declare NAME = expression;` (or `#local`) met again in a loop
//! or macro body is carried out from a record of its first reading, when that reading
//! took its tokens one after another with nothing carried out between them and its
//! expression has a tape (see `replay`). The name, the `=`, the expression and the `;`
//! are then the same tokens, so only what the state can change is checked again: the
//! language version, whether the name may be declared, and the tape's own checks.
//! Whatever fails a check is read the ordinary way.

use super::replay::Tape;
use super::symbols::Entry;
use super::{PResult, Parser};
use crate::lexer::TokenKind;
use crate::source::Span;
use std::rc::Rc;

/// A declaration that can be replayed.
pub(crate) struct Declaration {
    name: Rc<str>,
    value: Rc<Tape>,
    /// Tokens from the directive's keyword to the `;`, both included.
    tokens: usize,
}

impl Parser {
    /// `#declare` or `#local` (`local`) whose keyword, at `keyword`, was just read.
    pub(crate) fn declare_replayed(&mut self, keyword: Span, local: bool) -> PResult<()> {
        // Before 3.5 the `;` is optional and the reading goes differently.
        if !self.replay
            || !self.deprecated.is_empty()
            || self.version < 3.5
            || !self.stream.revisits()
        {
            return self.dir_declare(local);
        }
        let Some(at) = self.stream.top_index_of(keyword) else {
            return self.dir_declare(local);
        };
        let key = (keyword.file.0, keyword.start);
        match self.tapes.declarations.get(&key) {
            Some(Some(d)) => {
                let d = d.clone();
                if !self.run_declaration(&d, at, local) {
                    self.dir_declare(local)?;
                }
                Ok(())
            }
            Some(None) => self.dir_declare(local),
            None => {
                let events = self.stream.events;
                self.dir_declare(local)?;
                let d = self.declaration_read(at, events).map(Rc::new);
                self.tapes.declarations.insert(key, d);
                Ok(())
            }
        }
    }

    /// The record of the declaration just read from the keyword at index `at` of the top
    /// frame, if it can be replayed; `events` is the stream's count before it.
    fn declaration_read(&self, at: usize, events: u64) -> Option<Declaration> {
        if self.stream.events != events || self.stream.peeked.is_some() {
            return None;
        }
        let end = self.stream.frames.last()?.pos;
        let kind = |i| self.stream.top_lexed(i).map(|t| &t.kind);
        let Some(TokenKind::Ident(name)) = kind(at + 1) else {
            return None;
        };
        if kind(at + 2) != Some(&TokenKind::Punct("=")) {
            return None;
        }
        let value = self.tapes.arithmetic(self.stream.top_lexed(at + 3)?.span)?;
        let semicolon = at + 3 + value.tokens;
        if semicolon + 1 != end || kind(semicolon) != Some(&TokenKind::Punct(";")) {
            return None;
        }
        // The value went the numeric way.
        self.symbols.numeric(name)?;
        Some(Declaration {
            name: name.clone(),
            value,
            tokens: end - at,
        })
    }

    /// Carries out `d`, whose keyword is at index `at` of the top frame; `false` when
    /// the declaration has to be read instead (nothing was done then).
    fn run_declaration(&mut self, d: &Declaration, at: usize, local: bool) -> bool {
        let Some(last) = self.stream.top_lexed(at + d.tokens - 1).map(|t| t.span) else {
            return false;
        };
        // A name declared as something else may be a function, which cannot be redeclared.
        if self.symbols.is_other(&d.name) {
            return false;
        }
        let Some(v) = d.value.run(&self.symbols) else {
            return false;
        };
        let depth = self.symbols.top();
        let entry = Entry::Value(v.to_value());
        if local {
            self.symbols.local_at(depth, d.name.clone(), entry);
        } else {
            self.symbols.declare_at(depth, d.name.clone(), entry);
        }
        self.stream.top().pos = at + d.tokens;
        self.stream.last_span = last;
        true
    }
}
