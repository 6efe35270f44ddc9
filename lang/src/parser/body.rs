//! The tokens a frame reads: a shared, fully lexed vector (macro bodies, small files), or
//! a big file lexed a chunk at a time, whose tokens are dropped once read unless an open
//! loop may read them again. A million-triangle mesh2 would otherwise keep tens of
//! millions of tokens in memory for the whole parse.
//!
//! Long runs of literal vectors (a mesh2's lists) may also be read here straight from the
//! tokens, without the interpreter: see [`Parser::plain_vectors`].

use super::Parser;
use crate::diag::Diagnostic;
use crate::lexer::{Cursor, Token, TokenKind, Tokens};
use crate::math::Vec3;
use crate::source::SourceMap;
use std::rc::Rc;

/// Files at least this long are streamed rather than lexed whole.
pub(crate) const STREAM_BYTES: usize = 1 << 20;
/// Tokens lexed at a time for a streamed file.
const CHUNK: usize = 1 << 14;
/// Tokens kept behind the read position (the interpreter steps back over one at most).
const MARGIN: usize = 16;
/// Unread tokens a streamed body may drop to read their text directly: more than a
/// literal vector has, so that one cut by the end of a chunk does not stop the reading.
const REWIND: usize = 16;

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

    /// The lexed tokens from index `i` on (none if `i` is dropped or not lexed yet).
    pub fn from(&self, i: usize) -> &[Token] {
        let (tokens, first) = match self {
            Body::Shared(t) => (&t[..], Some(i)),
            Body::Streamed(s) => (&s.tokens[..], i.checked_sub(s.base)),
        };
        first.and_then(|f| tokens.get(f..)).unwrap_or(&[])
    }

    /// The cursor of a streamed body, to read the text from token `i` on directly; the
    /// few tokens lexed from there on (at most [`REWIND`]) are dropped for it.
    fn text_cursor(&mut self, i: usize) -> Option<&mut Cursor> {
        let Body::Streamed(s) = self else {
            return None;
        };
        let from = i.checked_sub(s.base)?;
        let unread = s.tokens.get(from..)?;
        if s.cursor.done() || unread.len() > REWIND {
            return None;
        }
        if let Some(first) = unread.first() {
            s.cursor.rewind(first.span.start as usize);
        }
        s.tokens.truncate(from);
        Some(&mut s.cursor)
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

impl Parser {
    /// The lexed tokens ahead in the top frame, up to its end, when nothing is peeked and
    /// no expression is open: no frame ends among them, and the interpreter would carry
    /// out nothing before a `#`, a macro name or an identifier, so a run of punctuation
    /// and float literals at their start means exactly what it says. Empty otherwise.
    fn plain_ahead(&self) -> &[Token] {
        let Some(f) = self.stream.frames.last() else {
            return &[];
        };
        if self.stream.peeked.is_some() || self.expr_depth != 0 || f.pos >= f.end {
            return &[];
        }
        let ahead = f.tokens.from(f.pos);
        &ahead[..ahead.len().min(f.end - f.pos)]
    }

    /// Reads up to `max` literal vectors, each with its comma, while they are plain tokens
    /// (see [`plain_vector`]) and `take`, given each vector and the token after its comma
    /// (`None` when it is not lexed yet), accepts them. Returns how many it read; what it
    /// did not read is left for the interpreter, which then gives the same values and
    /// diagnostics as ever.
    pub(crate) fn plain_vectors(
        &mut self,
        max: usize,
        mut take: impl FnMut(Vec3, Option<&Token>) -> bool,
    ) -> usize {
        self.unpeek_punct();
        let ahead = self.plain_ahead();
        let (mut used, mut count, mut refused) = (0, 0, false);
        while count < max {
            let Some((v, k)) = plain_vector(&ahead[used..]) else {
                break;
            };
            refused = !take(v, ahead.get(used + k));
            if refused {
                break;
            }
            used += k;
            count += 1;
        }
        self.skip_plain(used);
        if count < max && !refused {
            count += self.plain_text_vectors(max - count, |c, after| {
                take(Vec3::new(c[0], c[1], c[2]), after)
            });
        }
        self.stream.settle();
        count
    }

    /// Past the lexed tokens of a streamed file, [`Self::plain_vectors`] reads the text
    /// itself: a mesh2's lists are then never made into tokens. Only where no open loop
    /// may read them again (the tokens would not be there), and the vectors are then the
    /// file's next tokens.
    fn plain_text_vectors(
        &mut self,
        max: usize,
        take: impl FnMut([f64; 3], Option<&Token>) -> bool,
    ) -> usize {
        if self.stream.peeked.is_some() || self.expr_depth != 0 || self.stream.hold.is_some() {
            return 0;
        }
        let (f, sources) = self.stream.top_and_sources();
        let looping = f.conds.iter().any(|c| c.resume_pos().is_some());
        if looping || f.pos >= f.end {
            return 0;
        }
        let Some(cursor) = f.tokens.text_cursor(f.pos) else {
            return 0;
        };
        let text = &sources.get(cursor.file()).text;
        let (count, last) = cursor.plain_vectors(text, max, take);
        if let Some(span) = last {
            self.stream.last_span = span;
        }
        count
    }

    /// Gives a peeked punctuation token back to the top frame if that frame has just
    /// given it (a look for texture indices after a face peeks the next face's `<`):
    /// reading it again gives the same token and carries out nothing.
    fn unpeek_punct(&mut self) {
        let Some(
            t @ Token {
                kind: TokenKind::Punct(_),
                ..
            },
        ) = &self.stream.peeked
        else {
            return;
        };
        let Some(f) = self.stream.frames.last_mut() else {
            return;
        };
        if f.pos > 0 && f.pos <= f.end && f.tokens.get(f.pos - 1) == Some(t) {
            f.pos -= 1;
            self.stream.peeked = None;
        }
    }

    /// Consumes the first `n` tokens of [`Self::plain_ahead`], as `next` would have; the
    /// caller settles the stream.
    fn skip_plain(&mut self, n: usize) {
        if n == 0 {
            return;
        }
        let f = self.stream.top();
        let last = f.tokens.get(f.pos + n - 1).map(|t| t.span);
        f.pos += n;
        if let Some(span) = last {
            self.stream.last_span = span;
        }
    }
}

/// A literal `<x, y, z>` and the `,` after it at the start of `t`, each component a float
/// literal or a negated one: the vector and the number of tokens, comma included. Then the
/// interpreter would read the same vector (a `-` before a literal negates it, and the
/// comma ends the expression), so the tokens can be consumed as one.
fn plain_vector(t: &[Token]) -> Option<(Vec3, usize)> {
    let punct = |i: usize, p: &str| matches!(t.get(i), Some(Token { kind: TokenKind::Punct(q), .. }) if *q == p);
    if !punct(0, "<") {
        return None;
    }
    let mut c = [0.0; 3];
    let mut i = 1;
    for (k, close) in [",", ",", ">"].into_iter().enumerate() {
        let negate = punct(i, "-");
        i += negate as usize;
        let Some(Token {
            kind: TokenKind::Float(v),
            ..
        }) = t.get(i)
        else {
            return None;
        };
        c[k] = if negate { -v } else { *v };
        if !punct(i + 1, close) {
            return None;
        }
        i += 2;
    }
    punct(i, ",").then(|| (Vec3::new(c[0], c[1], c[2]), i + 1))
}
