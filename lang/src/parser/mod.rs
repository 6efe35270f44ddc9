//! The directive and macro interpreter and the token-level API the scene grammar uses.
//!
//! CONTRACT (between the interpreter and `crate::scene`): `peek`/`next` return tokens after
//! every directive (`#if`, `#while`, `#declare`, `#include`, macro calls, …) has been
//! carried out, so the scene grammar never sees a directive. Identifiers that name values
//! are returned as `Ident` tokens; the grammar asks `ident_value` (or `take_ident_value`)
//! for their value.
//!
//! Submodules: [`stream`] (token source stack), `directives` (dispatch and the small
//! directives), `flow` (conditionals and loops), `declare` (`#declare`/`#local`/arrays),
//! `macros`, `include`, `fileio` (`#fopen`…), `expr` (expressions), `builtins` (built-in
//! functions), `objects` (`trace`, `min_extent`…), `strings`, `colour`, `describe` (token names in messages), `funcparse` (user
//! functions), `spline`, [`symbols`], [`value`], and `replay` / `replay_declare`, which
//! carry out expressions and declarations met again in a loop or macro body from a
//! record of their first reading.
//!
//! Depth: macro calls, includes and expression nesting are limited by counters
//! (`MAX_MACRO_DEPTH`, `MAX_INCLUDE_DEPTH`, expression nesting); the driver runs the parser
//! on a thread with a large stack so those limits, not the stack, end runaway input.

mod body;
mod builtins;
mod colour;
mod datetime;
mod declare;
pub mod describe;
mod directives;
mod expr;
mod fileio;
mod flow;
mod funcforms;
mod funcparse;
mod include;
mod macros;
mod objects;
mod replay;
mod replay_declare;
mod spline;
mod stream;
mod strings;
mod symbols;
pub mod value;

pub use crate::lexer::{Token, TokenKind};
pub use value::{Array, Value};

use crate::ast::{self, Colour};
use crate::diag::Diagnostic;
use crate::math::Vec3;
use crate::source::{SourceFile, SourceMap, Span};
use crate::ParseOptions;
use std::collections::HashSet;
use stream::Stream;
use symbols::Symbols;

pub type PResult<T> = Result<T, Box<Diagnostic>>;

/// How `#declare NAME = …` asks the scene grammar for a scene item (see `scene::parse_declared_item`).
pub type ItemHook = fn(&mut Parser) -> PResult<Option<Value>>;

/// Nested macro calls allowed before "runaway recursion" is reported.
pub const MAX_MACRO_DEPTH: usize = 300;
/// Directives and macro calls that may start while another one is still reading its
/// arguments (`#declare A = M(M(1))`): each is a level of recursion in the interpreter.
/// Above the macro limit, since every macro call in a `#declare` adds a level.
pub const MAX_NESTED_EXPANSIONS: u32 = 1000;
/// Nested include files allowed.
pub const MAX_INCLUDE_DEPTH: usize = 64;

pub struct Parser {
    pub(crate) stream: Stream,
    pub(crate) opts: ParseOptions,
    pub(crate) symbols: Symbols,
    diagnostics: Vec<Diagnostic>,
    warned: HashSet<(String, Option<Span>)>,
    /// The default texture (`#default {…}` changes it); the scene grammar copies it into
    /// objects that have no texture of their own.
    pub defaults: ast::Texture,
    pub(crate) version: f64,
    pub(crate) version_set: bool,
    /// The `noise_generator` a `global_settings` has set so far (functions called while
    /// parsing use it); `None` until one does.
    pub(crate) noise_generator: Option<u32>,
    assumed_gamma: Option<f64>,
    pub(crate) item_hook: ItemHook,
    /// Everything `#debug` printed, in order.
    pub(crate) debug_log: String,
    /// Where `#debug` text is echoed as it is produced, if anywhere.
    pub(crate) console: Option<crate::diag::DebugConsole>,
    pub(crate) rand_streams: Vec<u32>,
    pub(crate) expr_depth: u32,
    /// Directives and macro calls running inside another one's arguments.
    nesting: u32,
    /// Files opened by `#fopen`, by identifier.
    pub(crate) files: std::collections::HashMap<std::rc::Rc<str>, fileio::OpenFile>,
    /// Identifiers declared `deprecated`, by name.
    pub(crate) deprecated: std::collections::HashMap<std::rc::Rc<str>, declare::Deprecation>,
    /// The expression being recorded for replay, if any.
    pub(crate) recording: Option<replay::Recording>,
    /// Recorded expressions, replayed when their tokens come round again.
    pub(crate) tapes: replay::Tapes,
    /// Whether expressions met again in a loop or macro body are replayed from a record
    /// of their first reading.
    pub(crate) replay: bool,
}

impl Parser {
    /// A parser reading `main` (already loaded) with the options of the command line.
    pub fn new(opts: ParseOptions, main: SourceFile) -> Parser {
        let mut sources = SourceMap::default();
        let name = main.name.clone();
        let id = sources.add(main);
        let stream = Stream::new(sources, id, opts.parse_timeout);
        let version_set = opts.initial_version.is_some();
        let replay = !opts.read_expressions_each_time;
        let mut p = Parser {
            stream,
            version: opts.initial_version.unwrap_or(3.7),
            opts,
            symbols: Symbols::default(),
            diagnostics: Vec::new(),
            warned: HashSet::new(),
            defaults: default_texture(),
            // `+MV` counts as a version setting, as in POV-Ray ("unless already specified
            // via an INI option").
            version_set,
            noise_generator: None,
            assumed_gamma: None,
            item_hook: crate::scene::parse_declared_item,
            debug_log: String::new(),
            console: None,
            rand_streams: Vec::new(),
            expr_depth: 0,
            nesting: 0,
            files: Default::default(),
            deprecated: Default::default(),
            recording: None,
            tapes: Default::default(),
            replay,
        };
        p.predeclare(&name);
        p
    }

    /// Replaces the hook `#declare` uses for scene items (tests and the token dump use one
    /// that never finds an item).
    pub fn set_item_hook(&mut self, hook: ItemHook) {
        self.item_hook = hook;
    }
    /// Whether `#debug` text is also printed to stderr as it is produced.
    pub fn set_echo_debug(&mut self, on: bool) {
        self.console = on.then(Default::default);
    }
    /// Everything `#debug` printed so far.
    pub fn debug_output(&self) -> &str {
        &self.debug_log
    }

    fn predeclare(&mut self, input_name: &str) {
        let o = &self.opts;
        // Outside an animation POV-Ray leaves the frame and clock-range identifiers at 0,
        // even when `+K` sets the clock (checked with povray +K0.5).
        let floats = [
            ("clock_delta", 0.0),
            ("frame_number", 0.0),
            ("initial_frame", 0.0),
            ("final_frame", 0.0),
            ("initial_clock", 0.0),
            ("final_clock", 0.0),
            ("image_width", o.image_width as f64),
            ("image_height", o.image_height as f64),
        ];
        let mut entries: Vec<(String, Value)> = floats
            .iter()
            .map(|&(n, v)| (n.to_string(), Value::Float(v)))
            .collect();
        entries.push(("input_file_name".into(), Value::Str(input_name.to_string())));
        entries.extend(
            o.declares
                .iter()
                .map(|(n, v)| (n.clone(), Value::Float(*v))),
        );
        for (n, v) in entries {
            self.symbols.declare(n.into(), symbols::Entry::Value(v));
        }
    }

    /// The language version in force (`#version`, else `+MV`, else 3.7).
    pub fn language_version(&self) -> f64 {
        self.version
    }
    /// Records `assumed_gamma` (the scene grammar calls this for the first one): `srgb`
    /// colours are converted into this working gamma, and are an error before it is known.
    pub fn set_assumed_gamma(&mut self, gamma: f64) {
        self.assumed_gamma.get_or_insert(gamma);
    }
    /// The `assumed_gamma` set so far, if any.
    pub fn assumed_gamma(&self) -> Option<f64> {
        self.assumed_gamma
    }
    /// Whether any `#version` directive has been seen.
    pub fn version_set(&self) -> bool {
        self.version_set
    }

    /// The next token after directive expansion, without consuming it.
    pub fn peek(&mut self) -> PResult<&Token> {
        if self.stream.peeked.is_none() {
            let t = self.fill()?;
            self.stream.peeked = Some(t);
        }
        Ok(self.stream.peeked.as_ref().expect("just filled"))
    }
    /// The token the last `peek` returned, borrowed from the parser as a whole.
    pub(crate) fn peeked(&self) -> &Token {
        self.stream.peeked.as_ref().expect("peek was called")
    }
    /// Consumes and returns the next token after directive expansion.
    #[allow(clippy::should_implement_trait)] // the name is the scene grammar's contract
    pub fn next(&mut self) -> PResult<Token> {
        let t = match self.stream.peeked.take() {
            Some(t) => t,
            None => self.fill()?,
        };
        self.stream.last_span = t.span;
        self.tape_took();
        Ok(t)
    }
    /// The span of the token `next` returned last (for "ends here" spans and warnings).
    pub fn last_span(&self) -> Span {
        self.stream.last_span
    }
    /// Whether the next token is the keyword `kw` (consumes nothing).
    pub fn peek_is_keyword(&mut self, kw: &str) -> PResult<bool> {
        Ok(matches!(self.peek()?.kind, TokenKind::Keyword(k) if k == kw))
    }
    /// Whether the next token is the punctuation `p` (consumes nothing).
    pub fn peek_is_punct(&mut self, p: &str) -> PResult<bool> {
        Ok(matches!(self.peek()?.kind, TokenKind::Punct(k) if k == p))
    }
    /// Consumes the keyword if it is next.
    pub fn eat_keyword(&mut self, kw: &str) -> PResult<bool> {
        let hit = self.peek_is_keyword(kw)?;
        if hit {
            self.next()?;
        }
        Ok(hit)
    }
    /// Consumes the keyword `kw` only if it is the very next token, without carrying out a
    /// directive that may come first. For optional continuations of a declared item
    /// (`#declare T = texture{…} texture{…}`), where POV-Ray too leaves a following
    /// `#declare` for after the current one is stored.
    pub fn eat_keyword_before_directives(&mut self, kw: &str) -> PResult<bool> {
        let hit = self.stream.next_is_keyword(kw);
        if hit {
            self.next()?;
        }
        Ok(hit)
    }
    /// Consumes the keyword `kw` or fails with "Expected 'kw', X found instead".
    pub fn expect_keyword(&mut self, kw: &str) -> PResult<Span> {
        if self.peek_is_keyword(kw)? {
            return Ok(self.next()?.span);
        }
        Err(self.unexpected(&format!("'{kw}'")))
    }
    /// Consumes the punctuation if it is next.
    pub fn eat_punct(&mut self, p: &str) -> PResult<bool> {
        let hit = self.peek_is_punct(p)?;
        if hit {
            self.next()?;
        }
        Ok(hit)
    }
    /// Consumes the punctuation `p` or fails with "Expected 'p', X found instead".
    pub fn expect_punct(&mut self, p: &str) -> PResult<Span> {
        if self.peek_is_punct(p)? {
            return Ok(self.next()?.span);
        }
        Err(self.unexpected(&format!("'{p}'")))
    }

    /// The error "Expected 'EXPECTED', <next token> found instead" at the next token (which
    /// is not consumed), with a "did you mean" help when the token is an unknown identifier.
    /// `expected` is quoted as POV-Ray does unless it already is: `"{"`, `"'{'"`,
    /// `"numeric expression"`, `"object"`.
    pub fn unexpected(&mut self, expected: &str) -> Box<Diagnostic> {
        let tok = match self.peek() {
            Ok(t) => t.clone(),
            Err(e) => return e,
        };
        let found = self.describe(&tok.kind);
        let quoted = if expected.starts_with('\'') {
            expected.to_string()
        } else {
            format!("'{expected}'")
        };
        let mut d = self.error(
            format!("Expected {quoted}, {found} found instead"),
            tok.span,
        );
        if let TokenKind::Ident(name) = &tok.kind {
            d.help = self.suggest(name);
        }
        d
    }

    /// "did you mean" help for an unknown identifier: the closest keyword or declared name.
    pub fn suggest(&self, name: &str) -> Option<String> {
        let lower = name.to_ascii_lowercase();
        let words = crate::lexer::reserved::RESERVED_WORDS.iter().copied();
        let best = words
            .chain(self.symbols.names())
            .filter(|&c| c != name)
            .map(|c| (strsim::levenshtein(&lower, &c.to_ascii_lowercase()), c))
            .filter(|&(d, c)| d <= (name.len().max(c.len()) / 3).max(1))
            .min_by_key(|&(d, c)| (d, strsim::levenshtein(name, c), c.len()))?;
        Some(format!("did you mean '{}'?", best.1))
    }

    /// The value of a declared identifier, if `name` is one.
    pub fn ident_value(&self, name: &str) -> Option<&Value> {
        self.symbols.get(name)
    }

    /// Consumes an identifier (with array subscripts `[i][j]` when it names an array) and
    /// returns a copy of its value; fails on anything else.
    pub fn take_ident_value(&mut self) -> PResult<Value> {
        declare::take_ident_value(self)
    }

    /// A float expression (POV-Ray's `Parse_Float`): the arithmetic levels only, so
    /// comparisons and `?:` need parentheses, as in POV-Ray.
    /// A vector or colour is an error, as in POV-Ray.
    pub fn parse_float(&mut self) -> PResult<f64> {
        let at = self.peek()?.span;
        let n = self.parse_numeric()?;
        if n.n > 1 {
            let at = Span {
                end: self.last_span().end,
                ..at
            };
            return Err(self.error("Float expected but vector or color expression found.", at));
        }
        Ok(n.c[0])
    }
    /// A vector expression; a float is promoted to all three components, a 2-D vector is
    /// padded with 0, extra components are dropped.
    pub fn parse_vector(&mut self) -> PResult<Vec3> {
        let n = self.parse_numeric()?.promote(3);
        Ok(Vec3::new(n.c[0], n.c[1], n.c[2]))
    }
    /// A float or vector expression, as written: `Value::Float` or `Value::Vector` (2 to 5
    /// components; colour identifiers give 5).
    pub fn parse_float_or_vector(&mut self) -> PResult<Value> {
        Ok(self.parse_numeric()?.to_value())
    }
    /// A full expression including comparisons, `&`, `|` and `?:` (what `#if` and
    /// parentheses allow), as a float or vector value.
    pub fn parse_full_expression(&mut self) -> PResult<Value> {
        Ok(self.parse_full_numeric()?.to_value())
    }
    /// A colour, with the whole colour syntax (`rgb…`, `color`, `red … transmit`, colour
    /// identifiers and expressions).
    pub fn parse_colour(&mut self) -> PResult<Colour> {
        colour::parse_colour(self, colour::Channels::All)
    }
    /// An RGB-only colour (light colours, `ambient`, `ambient_light`, …), as POV-Ray reads
    /// one: a float is spread over the three channels, and filter or transmit, which are
    /// dropped, draw POV-Ray's warning when non-zero.
    pub fn parse_rgb_colour(&mut self) -> PResult<Colour> {
        let c = colour::parse_colour(self, colour::Channels::Rgb)?;
        Ok(Colour::rgb(c.r, c.g, c.b))
    }
    /// A string expression (literal, string identifier or string function) with its
    /// escapes interpreted.
    pub fn parse_string(&mut self) -> PResult<String> {
        strings::parse_string(self)
    }
    /// Whether the next token starts a string expression.
    pub fn peek_is_string(&mut self) -> PResult<bool> {
        strings::starts_string(self)
    }
    /// Skips tokens up to and including the `}` that closes a block whose `{` was already
    /// consumed (directives inside are still carried out). For constructs the grammar does
    /// not support yet; pair it with `warn_unsupported`.
    pub fn skip_block(&mut self) -> PResult<()> {
        let open = self.last_span();
        let mut depth = 1usize;
        loop {
            let t = self.next()?;
            match t.kind {
                TokenKind::Punct("{") => depth += 1,
                TokenKind::Punct("}") => {
                    depth -= 1;
                    if depth == 0 {
                        return Ok(());
                    }
                }
                TokenKind::Eof => return Err(self.error("No matching } for this {.", open)),
                _ => {}
            }
        }
    }

    /// Runs `f` one expansion level deeper, or fails with `message` at `at` when that
    /// would pass [`MAX_NESTED_EXPANSIONS`] (so runaway input cannot exhaust the stack).
    pub(crate) fn nested<T>(
        &mut self,
        at: Span,
        message: &str,
        f: impl FnOnce(&mut Parser) -> PResult<T>,
    ) -> PResult<T> {
        if self.nesting >= MAX_NESTED_EXPANSIONS {
            return Err(self.error(message, at));
        }
        self.nesting += 1;
        let r = f(self);
        self.nesting -= 1;
        r
    }

    /// An error at `span`, with the current include and macro chain attached.
    pub fn error(&self, message: impl Into<String>, span: Span) -> Box<Diagnostic> {
        let mut d = Diagnostic::error(message, Some(span));
        d.chain = self.stream.chain();
        Box::new(d)
    }
    /// Records a warning (with the chain); the same message at the same place is kept once.
    pub fn warn(&mut self, message: impl Into<String>, span: Span) {
        self.record(Diagnostic::warning(message, Some(span)));
    }
    /// A warning POV-Ray shows as "Possible Parse Error" (once per message and place).
    pub fn warn_possible_error(&mut self, message: impl Into<String>, span: Span) {
        self.record(Diagnostic::possible_error(message, Some(span)));
    }
    fn record(&mut self, mut d: Diagnostic) {
        // A replay would not warn again.
        self.tape_poison();
        if self.warned.insert((d.message.clone(), d.span)) {
            d.chain = self.stream.chain();
            self.diagnostics.push(d);
        }
    }
    /// The warning "FEATURE is not supported by povrs; ignored." at `span`, once per place.
    pub fn warn_unsupported(&mut self, feature: &str, span: Span) {
        self.warn(
            format!("{feature} is not supported by povrs; ignored."),
            span,
        );
    }
    /// Warnings recorded so far.
    pub fn diagnostics(&self) -> &[Diagnostic] {
        &self.diagnostics
    }
    /// Ends parsing: every diagnostic (plus `fatal`, if any) and the source map.
    pub fn finish(mut self, fatal: Option<Box<Diagnostic>>) -> (Vec<Diagnostic>, SourceMap) {
        if let Some(c) = &mut self.console {
            c.flush();
        }
        let mut diags = self.diagnostics;
        diags.extend(fatal.map(|d| *d));
        (diags, self.stream.into_sources())
    }
    /// The files read so far.
    pub fn sources(&self) -> &SourceMap {
        self.stream.sources()
    }
}

/// POV-Ray's initial default texture: black "no pattern" pigment, no normal, default finish.
fn default_texture() -> ast::Texture {
    ast::Texture {
        pigment: ast::Pigment::solid(Colour::BLACK),
        normal: None,
        finish: ast::Finish::default(),
        pattern: None,
    }
}

#[cfg(test)]
mod tests;
