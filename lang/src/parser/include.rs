//! `#include`: POV-Ray's search order (brief §10.6) — the current directory first, then each
//! library path in order, then the same again with `.inc` appended — and nesting limits.

use super::stream::Link;
use super::{PResult, Parser, MAX_INCLUDE_DEPTH};
use crate::lexer::TokenKind;
use crate::source::Span;
use std::path::{Path, PathBuf};

impl Parser {
    /// Finds `name` (trying each of `exts` appended when the name alone is not found):
    /// `(name as opened, path)`.
    pub(crate) fn find_file(&self, name: &str, exts: &[&str]) -> Option<(String, PathBuf)> {
        let given = Path::new(name);
        let cwd = (given.is_absolute() || !self.opts.sandboxed).then_some(None);
        let dirs: Vec<Option<&Path>> = if given.is_absolute() {
            vec![None]
        } else {
            cwd.into_iter()
                .chain(self.opts.library_paths.iter().map(|p| Some(p.as_path())))
                .collect()
        };
        for ext in std::iter::once(&"").chain(exts) {
            let file = format!("{name}{ext}");
            for dir in &dirs {
                let path = dir.map_or_else(|| PathBuf::from(&file), |d| d.join(&file));
                if path.is_file() && self.may_open(&path) {
                    return Some((path.to_string_lossy().into_owned(), path));
                }
            }
        }
        None
    }

    /// Whether a sandboxed scene may read `path`: only when, with links and `..` resolved,
    /// it lies inside one of the library paths.
    fn may_open(&self, path: &Path) -> bool {
        if !self.opts.sandboxed {
            return true;
        }
        let Ok(real) = path.canonicalize() else {
            return false;
        };
        self.opts
            .library_paths
            .iter()
            .filter_map(|root| root.canonicalize().ok())
            .any(|root| real.starts_with(root))
    }

    /// POV-Ray's "Possible Parse Error" before it fails to open a file.
    pub(crate) fn warn_not_found(&mut self, name: &str, at: Span) {
        self.warn_possible_error(
            format!("Cannot find file '{name}', even after trying to append file type extension."),
            at,
        );
    }

    /// `#include "file"`.
    pub(crate) fn dir_include(&mut self, span: Span) -> PResult<()> {
        let t = self.peek()?.clone();
        // A literal file name is used as written: no escape processing.
        let name = match &t.kind {
            TokenKind::Str(s) => {
                self.next()?;
                s.to_string()
            }
            _ => self.parse_string()?,
        };
        let at = Span {
            start: span.start,
            ..t.span
        };
        if self.stream.include_depth() >= MAX_INCLUDE_DEPTH {
            let msg = format!("Too many nested include files (more than {MAX_INCLUDE_DEPTH}).");
            return Err(self.error(msg, at));
        }
        let Some((opened, path)) = self.find_file(&name, &[".inc"]) else {
            self.warn_not_found(&name, t.span);
            return Err(self.error(format!("Cannot open include file {name}."), t.span));
        };
        let text = match std::fs::read(&path) {
            Ok(b) => crate::source::decode(b),
            Err(e) => {
                return Err(self.error(format!("Cannot open include file {name}: {e}."), t.span))
            }
        };
        let body = self.stream.load_body(opened, path, text);
        self.symbols.push();
        self.stream.push_file(body, Some(Link::Include { at }));
        Ok(())
    }
}
