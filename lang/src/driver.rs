//! Entry points: parse a scene file (or a string) into a [`ParseOutput`], or only expand
//! directives and macros into a token listing ([`Expansion`], for tests and debugging).
//!
//! Parsing runs on a thread with a large stack: nested macro calls and nested scene items
//! recurse in the interpreter, and their depth is limited by counters, not by the stack.

use crate::diag::Diagnostic;
use crate::parser::{PResult, Parser, TokenKind, Value};
use crate::source::{SourceFile, SourceMap, Span};
use crate::{scene, ParseOptions, ParseOutput};
use std::path::Path;

/// The deepest allowed macro recursion needs under 16 MiB in a debug build; this leaves
/// room for deeply nested scene items too. Only touched pages are committed.
const PARSER_STACK: usize = 256 << 20;

fn with_big_stack<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    std::thread::scope(|s| {
        let h = std::thread::Builder::new()
            .name("povrs-parser".into())
            .stack_size(PARSER_STACK)
            .spawn_scoped(s, f)
            .expect("cannot start the parser thread");
        h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))
    })
}

fn read_source(path: &Path) -> Result<SourceFile, Diagnostic> {
    let bytes = std::fs::read(path).map_err(|e| {
        Diagnostic::error(
            format!("Cannot open input file {}: {e}.", path.display()),
            None,
        )
    })?;
    let text = crate::source::decode(bytes);
    Ok(SourceFile::new(
        path.display().to_string(),
        path.to_path_buf(),
        text,
    ))
}

/// Parses the scene in `path` (its `#debug` output is echoed to stderr).
pub fn parse_file(path: &Path, opts: &ParseOptions) -> ParseOutput {
    match read_source(path) {
        Ok(file) => with_big_stack(|| parse_source(file, opts, true)),
        Err(d) => ParseOutput {
            scene: None,
            diagnostics: vec![d],
            sources: SourceMap::default(),
            debug_output: String::new(),
        },
    }
}

/// Parses scene text named `name` (for tests: `#debug` output is not echoed).
pub fn parse_str(name: &str, text: &str, opts: &ParseOptions) -> ParseOutput {
    let file = SourceFile::new(name.into(), name.into(), text.into());
    with_big_stack(|| parse_source(file, opts, false))
}

fn parse_source(file: SourceFile, opts: &ParseOptions, echo: bool) -> ParseOutput {
    let mut p = Parser::new(opts.clone(), file);
    p.set_echo_debug(echo);
    let result = scene::parse_scene(&mut p);
    let debug_output = p.debug_output().to_string();
    let (version, version_set) = (p.language_version(), p.version_set());
    let (scene, fatal) = match result {
        Ok(mut s) => {
            s.language_version = version;
            s.version_set = version_set;
            (Some(s), None)
        }
        Err(e) => (None, Some(e)),
    };
    let (diagnostics, sources) = p.finish(fatal);
    ParseOutput {
        scene,
        diagnostics,
        sources,
        debug_output,
    }
}

/// The tokens the scene grammar would see after every directive and macro call has been
/// carried out, with no scene items recognised (so `#declare` takes only expressions,
/// strings and arrays).
#[derive(Debug)]
pub struct Expansion {
    /// Each token spelt as `kind text` (`kw sphere`, `num 1.5`, `id Foo`, `str "a"`, `p {`).
    pub tokens: Vec<(String, Span)>,
    pub diagnostics: Vec<Diagnostic>,
    pub sources: SourceMap,
    pub debug_output: String,
}

fn no_items(_: &mut Parser) -> PResult<Option<Value>> {
    Ok(None)
}

fn spell(kind: &TokenKind) -> String {
    match kind {
        TokenKind::Keyword(k) => format!("kw {k}"),
        TokenKind::Ident(n) => format!("id {n}"),
        TokenKind::Float(v) => format!("num {v}"),
        TokenKind::Str(s) => format!("str {s:?}"),
        TokenKind::Punct(p) => format!("p {p}"),
        TokenKind::Eof => "eof".into(),
    }
}

fn expand(file: SourceFile, opts: &ParseOptions) -> Expansion {
    let mut p = Parser::new(opts.clone(), file);
    p.set_item_hook(no_items);
    let mut tokens = Vec::new();
    let fatal = loop {
        match p.next() {
            Ok(t) if t.kind == TokenKind::Eof => break None,
            Ok(t) => tokens.push((spell(&t.kind), t.span)),
            Err(e) => break Some(e),
        }
    };
    let debug_output = p.debug_output().to_string();
    let (diagnostics, sources) = p.finish(fatal);
    Expansion {
        tokens,
        diagnostics,
        sources,
        debug_output,
    }
}

/// Expands the directives and macros of scene text named `name`.
pub fn expand_str(name: &str, text: &str, opts: &ParseOptions) -> Expansion {
    let file = SourceFile::new(name.into(), name.into(), text.into());
    with_big_stack(|| expand(file, opts))
}

/// Expands the directives and macros of the file at `path`.
pub fn expand_file(path: &Path, opts: &ParseOptions) -> Expansion {
    match read_source(path) {
        Ok(file) => with_big_stack(|| expand(file, opts)),
        Err(d) => Expansion {
            tokens: Vec::new(),
            diagnostics: vec![d],
            sources: SourceMap::default(),
            debug_output: String::new(),
        },
    }
}
