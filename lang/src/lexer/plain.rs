//! Literal vectors read straight from the text: a mesh2's lists are millions of
//! `<x, y, z>,` that the interpreter would take exactly as written, so the parser may
//! have them without their tokens being made. The reading follows the lexer's own rules
//! (trivia, numbers, two-character operators), so the values are the tokens' values.

use super::{Cursor, Lexer, Token, TokenKind};
use crate::source::Span;

impl Cursor {
    /// Reads literal vectors `<x, y, z>,` of float literals (each maybe negated) straight
    /// from `text`, without making their tokens: they are exactly what the tokens would
    /// be. Reads up to `max` of them while `take`, given each and the token after its
    /// comma when that is a `<` or a `}` (else `None`), accepts them; stops, unmoved,
    /// before anything else. Returns how many it read and the span of the last comma.
    pub fn plain_vectors(
        &mut self,
        text: &str,
        max: usize,
        mut take: impl FnMut([f64; 3], Option<&Token>) -> bool,
    ) -> (usize, Option<Span>) {
        if self.done {
            return (0, None);
        }
        let mut lx = self.lexer(text);
        let (mut count, mut last) = (0, None);
        while count < max {
            let before = lx.pos;
            let read = lx.plain_vector();
            let accepted = read.is_some_and(|(v, _)| take(v, lx.lookahead().as_ref()));
            let Some((_, comma)) = read.filter(|_| accepted) else {
                lx.pos = before;
                break;
            };
            last = Some(lx.span(comma, comma + 1));
            count += 1;
        }
        self.pos = lx.pos;
        (count, last)
    }
}

impl Lexer<'_> {
    /// `<x, y, z>,` from here, read as the tokens would read it: the vector and where
    /// its comma is, with the position after the comma. `None` (the position anywhere)
    /// for anything else, a lexical error included.
    fn plain_vector(&mut self) -> Option<([f64; 3], usize)> {
        self.single(b'<')?;
        let mut c = [0.0; 3];
        for (k, close) in [b',', b',', b'>'].into_iter().enumerate() {
            self.skip_trivia().ok()?;
            let negate = self.at(self.pos) == b'-';
            if negate {
                self.pos += 1;
                self.skip_trivia().ok()?;
            }
            let d = self.at(self.pos);
            if !(d.is_ascii_digit() || (d == b'.' && self.at(self.pos + 1).is_ascii_digit())) {
                return None;
            }
            let v = self.number().ok()?;
            c[k] = if negate { -v } else { v };
            self.single(close)?;
        }
        Some((c, self.single(b',')?))
    }

    /// The one-character punctuation `c` next (not the start of `<=` or `>=`): consumes it
    /// and returns where it is.
    fn single(&mut self, c: u8) -> Option<usize> {
        self.skip_trivia().ok()?;
        let at = self.pos;
        let two = matches!(c, b'<' | b'>') && self.at(at + 1) == b'=';
        if self.at(at) != c || two || at >= self.src.len() {
            return None;
        }
        self.pos += 1;
        Some(at)
    }

    /// The next token if it is a `<` or a `}`, without moving.
    fn lookahead(&mut self) -> Option<Token> {
        let back = self.pos;
        let found = self.single(b'<').or_else(|| self.single(b'}'));
        self.pos = back;
        let at = found?;
        let kind = TokenKind::Punct(if self.src[at] == b'<' { "<" } else { "}" });
        Some(Token {
            kind,
            span: self.span(at, at + 1),
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::lexer::{lex, Cursor, TokenKind};
    use crate::source::FileId;
    use TokenKind::{Float, Punct};

    /// The vectors read from the start of `text` (with what `take` saw after each), and
    /// the kinds of the tokens lexed after them.
    fn read(text: &str) -> (Vec<[f64; 3]>, Vec<Option<TokenKind>>, Vec<TokenKind>) {
        let mut cursor = Cursor::new(FileId(0), text);
        let (mut got, mut after) = (Vec::new(), Vec::new());
        cursor.plain_vectors(text, usize::MAX, |v, next| {
            got.push(v);
            after.push(next.map(|t| t.kind.clone()));
            true
        });
        let mut out = Vec::new();
        while cursor.lex_into(text, &mut out, usize::MAX).is_none() {}
        (got, after, out.into_iter().map(|t| t.kind).collect())
    }

    #[test]
    fn vectors_are_read_as_their_tokens_and_the_rest_is_left() {
        let (v, after, rest) = read("<1, -2.5e1,/* c */ .5> ,\n< 3,4 , - 5>, <6,7,8>= 1");
        assert_eq!(v, [[1.0, -25.0, 0.5], [3.0, 4.0, -5.0]]);
        assert_eq!(after, [Some(Punct("<")), Some(Punct("<"))]);
        let want = [Punct("<"), Float(6.0), Punct(","), Float(7.0), Punct(",")];
        assert_eq!(rest[..5], want);
        assert_eq!(rest[5..7], [Float(8.0), Punct(">=")]);
    }

    #[test]
    fn anything_else_is_left_to_the_tokens() {
        for text in [
            "<= 1",
            "<1.2.3, 4, 5>,",
            "<1, /* 2, 3>,",
            "<x, 1, 2>,",
            "<1, 2, 3>",
            "<1, 2, 3, 4>,",
            "<--1, 2, 3>,",
        ] {
            let (v, _, rest) = read(text);
            assert!(v.is_empty(), "{text}");
            let whole: Vec<_> = lex(FileId(0), text)
                .tokens
                .into_iter()
                .map(|t| t.kind)
                .collect();
            assert_eq!(rest, whole, "{text}");
        }
        let (v, after, _) = read("<1,2,3>, } <4,5,6>, 1");
        assert_eq!((v.len(), after), (1, vec![Some(Punct("}"))]));
    }
}
