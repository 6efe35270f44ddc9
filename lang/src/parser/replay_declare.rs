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
    local: bool,
    name: Rc<str>,
    value: Rc<Tape>,
    /// Tokens from the `#` to the `;`, both included.
    tokens: usize,
}

impl Parser {
    /// Whether a declaration may be replayed or recorded here.
    fn declarations_replay(&self) -> bool {
        // Before 3.5 the `;` is optional and the reading goes differently.
        self.replay && self.deprecated.is_empty() && self.version >= 3.5 && self.stream.revisits()
    }

    /// Carries out the declaration whose `#`, at `hash`, was just read, from its record;
    /// `false` when it has none or it has to be read (nothing was done then).
    pub(crate) fn replayed_declaration(&mut self, hash: Span) -> bool {
        if !self.declarations_replay() {
            return false;
        }
        let Some(at) = self.stream.top_index_of(hash) else {
            return false;
        };
        match self.tapes.declarations.get(&(hash.file.0, hash.start)) {
            Some(Some(d)) => {
                let d = d.clone();
                self.run_declaration(&d, at)
            }
            _ => false,
        }
    }

    /// `#declare` or `#local` (`local`), whose `#` is at `hash` and keyword at `keyword`;
    /// its first reading is recorded when it may be replayed later.
    pub(crate) fn declare_recorded(
        &mut self,
        hash: Span,
        keyword: Span,
        local: bool,
    ) -> PResult<()> {
        let key = (hash.file.0, hash.start);
        let at = self
            .stream
            .top_index_of(keyword)
            .and_then(|k| k.checked_sub(1));
        let at = at.filter(|&i| self.stream.top_lexed(i).is_some_and(|t| t.span == hash));
        let at = match at {
            Some(at)
                if self.declarations_replay() && !self.tapes.declarations.contains_key(&key) =>
            {
                at
            }
            _ => return self.dir_declare(local),
        };
        let events = self.stream.events;
        self.dir_declare(local)?;
        let d = self.declaration_read(at, events, local).map(Rc::new);
        self.tapes.declarations.insert(key, d);
        Ok(())
    }

    /// The record of the declaration just read from the `#` at index `at` of the top
    /// frame, if it can be replayed; `events` is the stream's count before it.
    fn declaration_read(&self, at: usize, events: u64, local: bool) -> Option<Declaration> {
        if self.stream.events != events || self.stream.peeked.is_some() {
            return None;
        }
        let end = self.stream.frames.last()?.pos;
        let kind = |i| self.stream.top_lexed(i).map(|t| &t.kind);
        // `#`, the keyword, the name, `=`: the expression starts at `at + 4`.
        let Some(TokenKind::Ident(name)) = kind(at + 2) else {
            return None;
        };
        if kind(at + 3) != Some(&TokenKind::Punct("=")) {
            return None;
        }
        let value = self.tapes.arithmetic(self.stream.top_lexed(at + 4)?.span)?;
        let semicolon = at + 4 + value.tokens;
        if semicolon + 1 != end || kind(semicolon) != Some(&TokenKind::Punct(";")) {
            return None;
        }
        // The value went the numeric way.
        self.symbols.numeric(name)?;
        Some(Declaration {
            local,
            name: name.clone(),
            value,
            tokens: end - at,
        })
    }

    /// Carries out `d`, whose `#` is at index `at` of the top frame; `false` when the
    /// declaration has to be read instead (nothing was done then).
    fn run_declaration(&mut self, d: &Declaration, at: usize) -> bool {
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
        if d.local {
            self.symbols.local_at(depth, d.name.clone(), entry);
        } else {
            self.symbols.declare_at(depth, d.name.clone(), entry);
        }
        self.stream.top().pos = at + d.tokens;
        self.stream.last_span = last;
        true
    }
}
