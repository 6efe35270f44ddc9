//! The tokens a frame reads: a shared, fully lexed vector (macro bodies, small files), or
//! a big file lexed a chunk at a time, whose tokens are dropped once read unless an open
//! loop may read them again. A million-triangle mesh2 would otherwise keep tens of
//! millions of tokens in memory for the whole parse.

use crate::diag::Diagnostic;
use crate::lexer::{Cursor, Token, Tokens};
use crate::source::SourceMap;
use std::rc::Rc;

/// Files at least this long are streamed rather than lexed whole.
pub(crate) const STREAM_BYTES: usize = 1 << 20;
/// Tokens lexed at a time for a streamed file.
const CHUNK: usize = 1 << 14;
/// Tokens kept behind the read position (the interpreter steps back over one at most).
const MARGIN: usize = 16;

pub(crate) enum Body {
    Shared(Tokens),
    Streamed(Box<Streamed>),
}

pub(crate) struct Streamed {
    cursor: Cursor,
    /// Tokens from index `base` of the file on.
    tokens: Vec<Token>,
    base: usize,
    /// The lexical error the file's tokens stop at, once the lexer has reached it.
    pub error: Option<Box<Diagnostic>>,
}

impl Body {
    /// A streamed body for a file the source map holds; nothing is lexed yet.
    pub fn streamed(cursor: Cursor) -> Body {
        Body::Streamed(Box::new(Streamed {
            cursor,
            tokens: Vec::new(),
            base: 0,
            error: None,
        }))
    }

    /// The token at index `i`, if it is lexed and not dropped.
    pub fn get(&self, i: usize) -> Option<&Token> {
        match self {
            Body::Shared(t) => t.get(i),
            Body::Streamed(s) => s.tokens.get(i.checked_sub(s.base)?),
        }
    }

    /// Index of the `Eof` token once it is known (always for a shared body).
    pub fn end(&self) -> Option<usize> {
        match self {
            Body::Shared(t) => Some(t.len() - 1),
            Body::Streamed(s) => s.cursor.done().then(|| s.base + s.tokens.len() - 1),
        }
    }

    /// Lexes until token `i` is available or the file has ended. With `keep_from`, tokens
    /// before that index (and the margin) may be dropped first.
    pub fn ensure(&mut self, i: usize, keep_from: Option<usize>, sources: &SourceMap) {
        let Body::Streamed(s) = self else {
            return;
        };
        while i >= s.base + s.tokens.len() && !s.cursor.done() {
            if let Some(keep) = keep_from {
                let drop = keep.saturating_sub(MARGIN).saturating_sub(s.base);
                // Only when most of the buffer goes: the move then costs little.
                if drop > 0 && drop * 2 >= s.tokens.len() {
                    s.tokens.drain(..drop);
                    s.base += drop;
                }
            }
            let text = &sources.get(s.cursor.file()).text;
            if let Some(e) = s.cursor.lex_into(text, &mut s.tokens, CHUNK) {
                s.error = e;
            }
        }
    }

    /// Tokens `start..=end` (lexed already) as a shared vector, with the new indices of
    /// `start` and `end`: a macro body outlives the streamed buffer it was read from.
    pub fn share(&self, start: usize, end: usize) -> (Tokens, usize, usize) {
        match self {
            Body::Shared(t) => (t.clone(), start, end),
            Body::Streamed(s) => {
                let range = start - s.base..=end - s.base;
                (Rc::new(s.tokens[range].to_vec()), 0, end - start)
            }
        }
    }
}
