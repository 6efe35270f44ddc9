//! The lexer: turns one source file into a vector of tokens with spans, once per file.
//!
//! Lexing is eager, but a lexical error is not raised at once: POV-Ray tokenises lazily, so
//! an error is only fatal when the interpreter actually reaches it. [`Lexed`] therefore keeps
//! the tokens before the error and the error itself, which the token stream raises when it
//! runs into the end of the good tokens.

pub mod fxhash;
mod number;
mod plain;
pub mod reserved;

use crate::diag::Diagnostic;
use crate::source::{FileId, Span};
use fxhash::FxHashMap;
use number::Digits;
use std::rc::Rc;

#[derive(Clone, Debug, PartialEq)]
pub enum TokenKind {
    /// A reserved word, e.g. `sphere`.
    Keyword(&'static str),
    Ident(Rc<str>),
    Float(f64),
    /// A string literal as the tokenizer keeps it: `\"` is already a quote, every other
    /// backslash pair is still there (escapes are interpreted where the string is used).
    Str(Rc<str>),
    /// Punctuation and operators: `{ } ( ) [ ] < > <= >= = != ! & | + - * / ? : , . ;`
    /// and `# ' $ % ^ ~`.
    Punct(&'static str),
    Eof,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    pub kind: TokenKind,
    pub span: Span,
}

/// A file's tokens, shared by the frames and macros that replay them.
pub type Tokens = Rc<Vec<Token>>;

/// The tokens of one file; the last one is always `Eof`. When `error` is set, the tokens stop
/// where the error was found and the `Eof` stands for the error.
#[derive(Debug)]
pub struct Lexed {
    pub tokens: Vec<Token>,
    pub error: Option<Box<Diagnostic>>,
}

/// Tokenises `text` (file `file`).
pub fn lex(file: FileId, text: &str) -> Lexed {
    let mut cursor = Cursor::new(file, text);
    let mut tokens = Vec::with_capacity(text.len() / 4);
    loop {
        if let Some(error) = cursor.lex_into(text, &mut tokens, usize::MAX) {
            return Lexed { tokens, error };
        }
    }
}

/// A lexer that can stop and resume: big files are lexed a chunk at a time as the
/// interpreter reads them, so their tokens need not all be in memory at once.
#[derive(Debug)]
pub struct Cursor {
    file: FileId,
    pos: usize,
    /// Identifier names met so far, so that equal names share one allocation.
    names: FxHashMap<Rc<str>, ()>,
    done: bool,
}

impl Cursor {
    /// A cursor at the start of `text` (the text of file `file`).
    pub fn new(file: FileId, text: &str) -> Cursor {
        Cursor {
            file,
            // A UTF-8 byte-order mark is not part of the scene.
            pos: if text.starts_with('\u{feff}') { 3 } else { 0 },
            names: FxHashMap::default(),
            done: false,
        }
    }

    /// The file being lexed.
    pub fn file(&self) -> FileId {
        self.file
    }

    /// Whether the final `Eof` has been produced.
    pub fn done(&self) -> bool {
        self.done
    }

    /// Moves back to `pos`, where a token this cursor made starts: the tokens from there
    /// on are to be lexed again (or read by [`Self::plain_vectors`]).
    pub fn rewind(&mut self, pos: usize) {
        debug_assert!(pos <= self.pos && !self.done);
        self.pos = self.pos.min(pos);
    }

    /// A lexer over `text` (the cursor's file) from the cursor's position; the caller
    /// stores the position it reaches back.
    fn lexer<'a>(&'a mut self, text: &'a str) -> Lexer<'a> {
        Lexer {
            file: self.file,
            src: text.as_bytes(),
            text,
            pos: self.pos,
            names: &mut self.names,
        }
    }

    /// Appends up to `max` tokens of `text` (the same text on every call) to `out`. At the
    /// end of the file, or at a lexical error, it appends the `Eof` and returns the error
    /// (`Some(None)` for a clean end); `None` means there is more to lex.
    pub fn lex_into(
        &mut self,
        text: &str,
        out: &mut Vec<Token>,
        max: usize,
    ) -> Option<Option<Box<Diagnostic>>> {
        if self.done {
            return Some(None);
        }
        let mut lx = self.lexer(text);
        let mut n = 0;
        let result = loop {
            if n == max {
                break None;
            }
            match lx.token() {
                Ok(Some(t)) => out.push(t),
                Ok(None) => {
                    out.push(lx.eof(lx.pos));
                    break Some(None);
                }
                Err(e) => {
                    let at = e.span.map_or(lx.pos as u32, |s| s.start) as usize;
                    out.push(lx.eof(at));
                    break Some(Some(e));
                }
            }
            n += 1;
        };
        self.pos = lx.pos;
        self.done = result.is_some();
        result
    }
}

struct Lexer<'a> {
    file: FileId,
    src: &'a [u8],
    text: &'a str,
    pos: usize,
    names: &'a mut FxHashMap<Rc<str>, ()>,
}

type LResult<T> = Result<T, Box<Diagnostic>>;

impl Lexer<'_> {
    fn span(&self, start: usize, end: usize) -> Span {
        Span {
            file: self.file,
            start: start as u32,
            end: end as u32,
        }
    }
    fn eof(&self, at: usize) -> Token {
        Token {
            kind: TokenKind::Eof,
            span: self.span(at, at),
        }
    }
    fn err(&self, msg: &str, start: usize, end: usize) -> Box<Diagnostic> {
        Box::new(Diagnostic::error(msg, Some(self.span(start, end))))
    }
    fn at(&self, i: usize) -> u8 {
        self.src.get(i).copied().unwrap_or(0)
    }

    fn token(&mut self) -> LResult<Option<Token>> {
        self.skip_trivia()?;
        let start = self.pos;
        let Some(&c) = self.src.get(start) else {
            return Ok(None);
        };
        let kind = if c.is_ascii_alphabetic() || c == b'_' {
            self.word()
        } else if c.is_ascii_digit() || (c == b'.' && self.at(start + 1).is_ascii_digit()) {
            TokenKind::Float(self.number()?)
        } else if c == b'"' {
            TokenKind::Str(self.string()?)
        } else {
            TokenKind::Punct(self.punct()?)
        };
        Ok(Some(Token {
            kind,
            span: self.span(start, self.pos),
        }))
    }

    /// Skips whitespace, the characters POV-Ray ignores, and (nested) comments.
    fn skip_trivia(&mut self) -> LResult<()> {
        loop {
            match self.at(self.pos) {
                b' ' | b'\t' | b'\r' | b'\n' | 0x0c | 0x1a if self.pos < self.src.len() => {
                    self.pos += 1
                }
                0 if self.pos < self.src.len() => self.pos += 1,
                b'/' if self.at(self.pos + 1) == b'/' => {
                    while self.pos < self.src.len() && self.src[self.pos] != b'\n' {
                        self.pos += 1;
                    }
                }
                b'/' if self.at(self.pos + 1) == b'*' => self.block_comment()?,
                _ => return Ok(()),
            }
        }
    }

    fn block_comment(&mut self) -> LResult<()> {
        let start = self.pos;
        let mut depth = 0usize;
        while self.pos < self.src.len() {
            match (self.src[self.pos], self.at(self.pos + 1)) {
                (b'/', b'*') => {
                    depth += 1;
                    self.pos += 2;
                }
                (b'*', b'/') => {
                    depth -= 1;
                    self.pos += 2;
                    if depth == 0 {
                        return Ok(());
                    }
                }
                _ => self.pos += 1,
            }
        }
        Err(self.err("No */ closing comment found.", start, start + 2))
    }

    fn word(&mut self) -> TokenKind {
        let start = self.pos;
        while self.at(self.pos).is_ascii_alphanumeric() || self.at(self.pos) == b'_' {
            self.pos += 1;
        }
        let w = &self.text[start..self.pos];
        if let Some(k) = reserved::lookup(w) {
            return TokenKind::Keyword(k);
        }
        if let Some((name, _)) = self.names.get_key_value(w) {
            return TokenKind::Ident(name.clone());
        }
        let name: Rc<str> = Rc::from(w);
        self.names.insert(name.clone(), ());
        TokenKind::Ident(name)
    }

    /// Skips a run of digits, adding them to `to`; returns how many there were.
    fn digits(&mut self, to: &mut Digits) -> i64 {
        let start = self.pos;
        while let Some(&d @ b'0'..=b'9') = self.src.get(self.pos) {
            to.push(d);
            self.pos += 1;
        }
        (self.pos - start) as i64
    }

    fn number(&mut self) -> LResult<f64> {
        let start = self.pos;
        let mut digits = Digits::default();
        self.digits(&mut digits);
        let mut fraction = 0;
        if self.at(self.pos) == b'.' {
            self.pos += 1;
            fraction = self.digits(&mut digits);
            if self.at(self.pos) == b'.' && self.at(self.pos + 1).is_ascii_digit() {
                return Err(self.err(
                    "Unexpected additional '.' in floating-point number",
                    start,
                    self.pos + 1,
                ));
            }
        }
        let mut end = self.pos;
        let mut exponent = 0;
        // As in POV-Ray, `e` and a sign belong to the number even without exponent
        // digits (`1e+` is 1).
        if matches!(self.at(self.pos), b'e' | b'E') {
            self.pos += 1;
            let negative = self.at(self.pos) == b'-';
            if matches!(self.at(self.pos), b'+' | b'-') {
                self.pos += 1;
            }
            let mut exp = Digits::default();
            if self.digits(&mut exp) > 0 {
                end = self.pos;
                // A long exponent gives no fast value; `str::parse` then has it.
                exponent = exp
                    .int()
                    .map_or(i64::MAX, |e| e.min(i64::MAX as u64) as i64);
                exponent = if negative { -exponent } else { exponent };
            }
        }
        if let Some(v) = digits.fast_value(exponent.saturating_sub(fraction)) {
            return Ok(v);
        }
        self.text[start..end]
            .parse()
            .map_err(|_| self.err("Illegal floating-point number.", start, self.pos))
    }

    fn string(&mut self) -> LResult<Rc<str>> {
        let start = self.pos;
        self.pos += 1;
        let mut out = String::new();
        loop {
            let Some(&c) = self.src.get(self.pos) else {
                return Err(self.err("No end quote for string.", start, start + 1));
            };
            match c {
                b'"' => {
                    self.pos += 1;
                    return Ok(Rc::from(out));
                }
                b'\\' => match self.at(self.pos + 1) {
                    b'"' => {
                        out.push('"');
                        self.pos += 2;
                    }
                    b'\n' | b'\r' => {
                        return Err(self.err(
                            "Unterminated string literal: line break after backslash.",
                            self.pos,
                            self.pos + 1,
                        ))
                    }
                    _ if self.pos + 1 >= self.src.len() => {
                        return Err(self.err("No end quote for string.", start, start + 1))
                    }
                    _ => {
                        // Keep the pair; the character after the backslash never ends the
                        // string or starts another escape.
                        out.push('\\');
                        self.pos += 1;
                        let ch = self.text[self.pos..].chars().next().unwrap_or('\u{fffd}');
                        out.push(ch);
                        self.pos += ch.len_utf8();
                    }
                },
                _ => {
                    let ch = self.text[self.pos..].chars().next().unwrap_or('\u{fffd}');
                    out.push(ch);
                    self.pos += ch.len_utf8();
                }
            }
        }
    }

    fn punct(&mut self) -> LResult<&'static str> {
        let c = self.src[self.pos];
        let two = match (c, self.at(self.pos + 1)) {
            (b'<', b'=') => Some("<="),
            (b'>', b'=') => Some(">="),
            (b'!', b'=') => Some("!="),
            _ => None,
        };
        if let Some(p) = two {
            self.pos += 2;
            return Ok(p);
        }
        if let Some(p) = punct1(c) {
            self.pos += 1;
            return Ok(p);
        }
        let ch = self.text[self.pos..].chars().next().unwrap_or('\u{fffd}');
        let msg = format!(
            "Illegal character in input file, value is {:02x}.",
            ch as u32
        );
        Err(self.err(&msg, self.pos, self.pos + ch.len_utf8()))
    }
}

/// The one-character punctuation `c` is, if any.
fn punct1(c: u8) -> Option<&'static str> {
    Some(match c {
        b'{' => "{",
        b'}' => "}",
        b'(' => "(",
        b')' => ")",
        b'[' => "[",
        b']' => "]",
        b'<' => "<",
        b'>' => ">",
        b'=' => "=",
        b'!' => "!",
        b'&' => "&",
        b'|' => "|",
        b'+' => "+",
        b'-' => "-",
        b'*' => "*",
        b'/' => "/",
        b'?' => "?",
        b':' => ":",
        b',' => ",",
        b'.' => ".",
        b';' => ";",
        b'#' => "#",
        b'\'' => "'",
        b'$' => "$",
        b'%' => "%",
        b'^' => "^",
        b'~' => "~",
        b'@' => "@",
        b'`' => "`",
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(src: &str) -> Vec<TokenKind> {
        let l = lex(FileId(0), src);
        assert!(l.error.is_none(), "{:?}", l.error);
        l.tokens.into_iter().map(|t| t.kind).collect()
    }

    #[test]
    fn numbers_in_all_forms() {
        use TokenKind::Float as F;
        let k = kinds(".5 5. 1e2 2.5E-1 3 1.e1");
        assert_eq!(k[..6], [F(0.5), F(5.0), F(100.0), F(0.25), F(3.0), F(10.0)]);
    }

    #[test]
    fn byte_order_mark_is_skipped() {
        assert_eq!(kinds("\u{feff}a")[0], TokenKind::Ident(Rc::from("a")));
    }

    #[test]
    fn period_operator_after_vector() {
        let k = kinds("<1,2>.x");
        assert_eq!(k[5], TokenKind::Punct("."));
        assert_eq!(k[6], TokenKind::Keyword("x"));
    }

    #[test]
    fn nested_comments_and_two_char_operators() {
        let k = kinds("/* a /* b */ c */ a<=b // x\n!=");
        assert_eq!(k.len(), 5);
        assert_eq!(k[1], TokenKind::Punct("<="));
        assert_eq!(k[3], TokenKind::Punct("!="));
    }

    #[test]
    fn string_keeps_escapes_but_unquotes() {
        let k = kinds(r#""a\"b\n" "\\""#);
        assert_eq!(k[0], TokenKind::Str(Rc::from(r#"a"b\n"#)));
        assert_eq!(k[1], TokenKind::Str(Rc::from(r#"\\"#)));
    }

    #[test]
    fn lexing_in_chunks_gives_the_same_tokens() {
        let text = "#declare A = <1, 2.5e1>; // c\n sphere { A, \"s\" } A 1.2.3";
        let whole = lex(FileId(0), text);
        let mut cursor = Cursor::new(FileId(0), text);
        let mut out = Vec::new();
        let error = loop {
            if let Some(e) = cursor.lex_into(text, &mut out, 2) {
                break e;
            }
        };
        assert_eq!(out, whole.tokens);
        assert_eq!(error, whole.error);
        assert!(cursor.done() && cursor.lex_into(text, &mut out, 2) == Some(None));
    }

    #[test]
    fn errors_keep_the_tokens_before_them() {
        let l = lex(FileId(0), "a 1.2.3 b");
        assert_eq!(l.tokens.len(), 2);
        let e = l.error.unwrap();
        assert!(e.message.contains("additional '.'"));
        assert_eq!(e.span.unwrap().start, 2);
        assert!(lex(FileId(0), "/* /* */")
            .error
            .unwrap()
            .message
            .contains("*/"));
        assert!(lex(FileId(0), "\"abc").error.is_some());
    }
}
