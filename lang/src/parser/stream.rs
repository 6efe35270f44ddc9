//! The token source stack: files and macro bodies, each a position in a [`Body`] of
//! tokens. `fill` pulls raw tokens, carries out directives and macro calls it meets, and
//! hands the first ordinary token to `peek`/`next`.

use super::body::{self, Body};
use super::flow::Cond;
use super::symbols::Macro;
use super::{PResult, Parser};
use crate::diag::{ChainLink, Diagnostic};
use crate::lexer::{self, Token, TokenKind, Tokens};
use crate::source::{FileId, SourceMap, Span};
use std::collections::HashMap;
use std::path::PathBuf;
use std::rc::Rc;
use std::time::{Duration, Instant};

pub(crate) enum FrameKind {
    /// An included (or the main) file; `error` is the lexical error its tokens stop at
    /// (a streamed body finds its own as it goes).
    File {
        error: Option<Box<Diagnostic>>,
    },
    Macro,
}

/// How a frame was entered. The diagnostic chain is made from these only when a
/// diagnostic needs it, so a macro call does not copy its name.
pub(crate) enum Link {
    Include { at: Span },
    Macro { mac: Rc<Macro>, at: Span },
}

impl Link {
    fn chain_link(&self) -> ChainLink {
        match self {
            Link::Include { at } => ChainLink::Include { at: *at },
            Link::Macro { mac, at } => ChainLink::Macro {
                name: mac.name.to_string(),
                at: *at,
            },
        }
    }
}

pub(crate) struct Frame {
    pub tokens: Body,
    pub pos: usize,
    /// Index of the end of the body (`usize::MAX` while a streamed file's is unknown).
    pub end: usize,
    pub kind: FrameKind,
    /// How this frame was entered (absent for the main file).
    pub link: Option<Link>,
    /// Open `#if`/`#while`/`#for`/`#switch` blocks of this frame, innermost last.
    pub conds: Vec<Cond>,
    /// Whether the frame pushed a symbol table that must be popped when it ends.
    pub own_table: bool,
}

type Lexed = (FileId, Tokens, Option<Box<Diagnostic>>);

pub struct Stream {
    sources: SourceMap,
    pub(crate) frames: Vec<Frame>,
    pub(crate) peeked: Option<Token>,
    pub(crate) last_span: Span,
    deadline: Option<(Instant, Duration)>,
    ticks: u32,
    cache: HashMap<PathBuf, Lexed>,
    /// A position of the top frame that must stay available though no open block holds
    /// it yet (a `#while` condition being read).
    pub(crate) hold: Option<usize>,
    /// Directives and macro calls started and frames left so far: while it stands
    /// still, the tokens read come one after another from one frame (see `replay`).
    pub(crate) events: u64,
}

impl Stream {
    pub(crate) fn new(sources: SourceMap, main: FileId, timeout: Option<Duration>) -> Stream {
        let mut s = Stream {
            sources,
            frames: Vec::new(),
            peeked: None,
            last_span: Span {
                file: main,
                start: 0,
                end: 0,
            },
            deadline: timeout.map(|d| (Instant::now() + d, d)),
            ticks: 0,
            cache: HashMap::new(),
            hold: None,
            events: 0,
        };
        let body = s.body(main);
        s.push_file(body, None);
        s
    }

    /// A big file is streamed; a small one is lexed whole.
    fn body(&self, id: FileId) -> (Body, Option<Box<Diagnostic>>) {
        let text = &self.sources.get(id).text;
        if text.len() >= body::STREAM_BYTES {
            return (Body::streamed(lexer::Cursor::new(id, text)), None);
        }
        let (tokens, error) = self.lex(id);
        (Body::Shared(tokens), error)
    }

    fn lex(&self, id: FileId) -> (Tokens, Option<Box<Diagnostic>>) {
        let mut l = lexer::lex(id, &self.sources.get(id).text);
        // An `Rc<Vec>` rather than an `Rc<[Token]>`: converting would copy every token, and
        // a million-triangle mesh has tens of millions of them.
        l.tokens.shrink_to_fit();
        (Rc::new(l.tokens), l.error)
    }

    pub(crate) fn sources(&self) -> &SourceMap {
        &self.sources
    }
    pub(crate) fn into_sources(self) -> SourceMap {
        self.sources
    }

    /// The body of an include file found at `path`, named `name` in messages: streamed if
    /// it is big, else as [`Self::load`] gives it.
    pub(crate) fn load_body(
        &mut self,
        name: String,
        path: PathBuf,
        text: String,
    ) -> (Body, Option<Box<Diagnostic>>) {
        if text.len() < body::STREAM_BYTES {
            let (_, tokens, error) = self.load(name, path, text);
            return (Body::Shared(tokens), error);
        }
        let file = crate::source::SourceFile::new(name, path, text);
        let id = self.sources.add(file);
        self.body(id)
    }

    /// Loads the tokens of a file found at `path`, named `name` in messages; a file read
    /// again with the same text (an include in a loop) is not lexed again.
    pub(crate) fn load(&mut self, name: String, path: PathBuf, text: String) -> Lexed {
        if let Some(l) = self.cache.get(&path) {
            if self.sources.get(l.0).text == text {
                return l.clone();
            }
        }
        let id = self
            .sources
            .add(crate::source::SourceFile::new(name, path.clone(), text));
        let (tokens, error) = self.lex(id);
        let entry = (id, tokens, error);
        self.cache.insert(path, entry.clone());
        entry
    }

    pub(crate) fn push_file(
        &mut self,
        (tokens, error): (Body, Option<Box<Diagnostic>>),
        link: Option<Link>,
    ) {
        let own_table = link.is_some();
        let kind = FrameKind::File { error };
        self.frames.push(Frame {
            tokens,
            pos: 0,
            end: usize::MAX,
            kind,
            link,
            conds: Vec::new(),
            own_table,
        });
        self.settle();
    }

    /// Makes the token at the top frame's position available (lexing a streamed file
    /// further, and dropping what no open loop can go back to) and records the end of
    /// the body once it is known. Every move of a position forward ends here, so
    /// `raw_peek` can look without lexing.
    pub(crate) fn settle(&mut self) {
        let Some(f) = self.frames.last_mut() else {
            return;
        };
        if f.pos < f.end && f.tokens.get(f.pos).is_none() {
            let resume = f.conds.iter().filter_map(Cond::resume_pos);
            let keep = resume.chain(self.hold).fold(f.pos, usize::min);
            f.tokens.ensure(f.pos, Some(keep), &self.sources);
        }
        f.sync_end();
    }

    /// The token at index `i` of the top frame, lexing further without dropping any: for
    /// scans ahead (skipping a false branch or a macro body).
    pub(crate) fn top_token(&mut self, i: usize) -> Option<&Token> {
        let f = self.frames.last_mut()?;
        f.tokens.ensure(i, None, &self.sources);
        f.sync_end();
        f.tokens.get(i).filter(|_| i < f.end)
    }

    /// Whether the top frame's tokens may well be read again: a macro body, a loop body
    /// or a `#while` condition in a fully lexed body.
    pub(crate) fn revisits(&self) -> bool {
        let Some(f) = self.frames.last() else {
            return false;
        };
        matches!(f.tokens, Body::Shared(_))
            && (matches!(f.kind, FrameKind::Macro)
                || self.hold.is_some()
                || f.conds.iter().any(|c| c.resume_pos().is_some()))
    }

    /// The index in the top frame of the token just taken from it, if it has span `span`.
    pub(crate) fn top_index_of(&self, span: Span) -> Option<usize> {
        let f = self.frames.last()?;
        let i = f.pos.checked_sub(1)?;
        (f.tokens.get(i)?.span == span).then_some(i)
    }

    /// The top frame's token `i`, if the frame reaches that far and it is lexed.
    pub(crate) fn top_lexed(&self, i: usize) -> Option<&Token> {
        let f = self.frames.last()?;
        f.tokens.get(i).filter(|_| i < f.end)
    }

    /// The top frame with the source map beside it: for reading a streamed file's text
    /// straight from its cursor.
    pub(crate) fn top_and_sources(&mut self) -> (&mut Frame, &SourceMap) {
        let f = self.frames.last_mut();
        (
            f.expect("the main file frame is never popped"),
            &self.sources,
        )
    }

    /// Nested include files currently open (the main file not counted).
    pub(crate) fn include_depth(&self) -> usize {
        let files = self
            .frames
            .iter()
            .filter(|f| matches!(f.kind, FrameKind::File { .. }));
        files.count() - 1
    }
    pub(crate) fn macro_depth(&self) -> usize {
        self.frames
            .iter()
            .filter(|f| matches!(f.kind, FrameKind::Macro))
            .count()
    }

    pub(crate) fn top(&mut self) -> &mut Frame {
        self.frames
            .last_mut()
            .expect("the main file frame is never popped")
    }

    /// The include and macro chain, innermost first.
    pub(crate) fn chain(&self) -> Vec<ChainLink> {
        self.frames
            .iter()
            .rev()
            .filter_map(|f| f.link.as_ref().map(Link::chain_link))
            .collect()
    }

    /// The next raw token without consuming it or carrying out anything (used to tell a
    /// lone identifier argument from an expression, and for optional `;`, `[`, `{`).
    pub(crate) fn raw_peek(&self) -> Option<&Token> {
        // Exhausted frames are skipped: they end before their next token.
        let f = self.frames.iter().rev().find(|f| f.pos < f.end)?;
        f.tokens.get(f.pos)
    }

    /// How many symbol tables leaving the exhausted frames on top will pop (those frames
    /// end before the next raw token).
    pub(crate) fn ending_tables(&self) -> usize {
        self.frames
            .iter()
            .rev()
            .take_while(|f| f.pos >= f.end)
            .filter(|f| f.own_table)
            .count()
    }

    /// Steps the top frame back over the raw token just read (it must come from that frame).
    pub(crate) fn unread(&mut self) {
        let f = self.top();
        f.pos = f.pos.saturating_sub(1);
    }

    /// Whether the next token is the punctuation `p`, judged without carrying out a
    /// directive that may follow (the peeked token if there is one, else the raw one).
    pub(crate) fn next_is_punct(&self, p: &'static str) -> bool {
        let t = self.peeked.as_ref().or_else(|| self.raw_peek());
        t.is_some_and(|t| t.kind == TokenKind::Punct(p))
    }

    /// Whether the next token is the keyword `kw`, judged like [`Self::next_is_punct`].
    pub(crate) fn next_is_keyword(&self, kw: &str) -> bool {
        let t = self.peeked.as_ref().or_else(|| self.raw_peek());
        t.is_some_and(|t| matches!(t.kind, TokenKind::Keyword(k) if k == kw))
    }

    /// Counts work and fails once the parse timeout has passed.
    fn tick(&mut self) -> Result<(), String> {
        self.ticks = self.ticks.wrapping_add(1);
        if self.ticks.is_multiple_of(1024) {
            if let Some((deadline, d)) = self.deadline {
                if Instant::now() > deadline {
                    return Err(format!("Parse timeout: parsing took longer than {d:?}."));
                }
            }
        }
        Ok(())
    }

    /// The next raw token of the top frame, or `None` when that frame is exhausted.
    fn take_raw(&mut self) -> Option<Token> {
        let f = self.top();
        if f.pos >= f.end {
            return None;
        }
        let t = f.tokens.get(f.pos)?.clone();
        f.pos += 1;
        if matches!(f.tokens, Body::Streamed(_)) && f.tokens.get(f.pos).is_none() {
            self.settle();
        }
        Some(t)
    }
}

impl Parser {
    /// The next raw token (no directive processing), leaving exhausted frames as it goes.
    /// At the end of the main file it returns `Eof` without consuming it.
    pub(crate) fn raw(&mut self) -> PResult<Token> {
        loop {
            if let Err(m) = self.stream.tick() {
                let at = self.stream.last_span;
                return Err(self.error(m, at));
            }
            if let Some(t) = self.stream.take_raw() {
                return Ok(t);
            }
            self.stream.events += 1;
            if let Some(eof) = self.end_frame()? {
                return Ok(eof);
            }
        }
    }

    /// Leaves the exhausted top frame; `Some(Eof)` when it is the main file.
    #[inline(never)]
    fn end_frame(&mut self) -> PResult<Option<Token>> {
        let f = self.stream.top();
        let eof = f
            .tokens
            .get(f.end)
            .expect("the end of a frame is lexed")
            .clone();
        if let Body::Streamed(s) = &mut f.tokens {
            if let Some(e) = s.error.take() {
                f.kind = FrameKind::File { error: Some(e) };
            }
        }
        if let FrameKind::File { error: Some(e) } = &mut f.kind {
            let mut e = e.clone();
            e.chain = self.stream.chain();
            return Err(e);
        }
        if let Some(c) = self.stream.top().conds.last() {
            let span = c.span();
            let what = c.name();
            return Err(self.no_end(what, span));
        }
        if self.stream.frames.len() == 1 {
            return Ok(Some(eof));
        }
        self.pop_frame();
        Ok(None)
    }

    /// Drops the top frame and its symbol table.
    pub(crate) fn pop_frame(&mut self) {
        if let Some(f) = self.stream.frames.pop() {
            if f.own_table {
                self.symbols.pop();
            }
        }
    }

    /// The first ordinary token after carrying out directives and macro calls.
    pub(crate) fn fill(&mut self) -> PResult<Token> {
        loop {
            if let Some(t) = self.stream.peeked.take() {
                return Ok(t);
            }
            let t = self.raw()?;
            match &t.kind {
                TokenKind::Punct("#") => self.outside_recording(|p| p.directive(t.span))?,
                TokenKind::Ident(name) => match self.symbols.macro_named(name) {
                    Some(m) => self.outside_recording(|p| p.invoke_macro(m, t.span))?,
                    None => {
                        if !self.deprecated.is_empty() {
                            self.note_use(name, t.span);
                        }
                        return Ok(t);
                    }
                },
                _ => return Ok(t),
            }
        }
    }
}

impl Frame {
    fn sync_end(&mut self) {
        if self.end == usize::MAX {
            if let Some(end) = self.tokens.end() {
                self.end = end;
            }
        }
    }
}
