//! The directive dispatcher, and the small directives: `#version`, `#debug`, `#warning`,
//! `#error`, `#render`, `#statistics`, `#default`.

use super::{PResult, Parser, Value};
use crate::lexer::TokenKind;
use crate::source::Span;

/// The highest `#version` accepted, ×100 as POV-Ray compares it.
const MAX_VERSION: i64 = 370;

impl Parser {
    /// Carries out the directive whose `#` (at `hash`) was just read.
    ///
    /// A directive met while another one reads its arguments runs inside it (`#declare A =
    /// M()` with directives in `M`), so input like `#while (1) #declare A = #end` nests
    /// without end: [`Parser::nested`] turns that into an error.
    // Kept out of `fill`, whose loop runs per token: inlined, its frame grew to 3 kB.
    #[inline(never)]
    pub(crate) fn directive(&mut self, hash: Span) -> PResult<()> {
        if self.replayed_declaration(hash) {
            return Ok(());
        }
        let msg = "Too deeply nested directives: a directive is left unfinished each time \
                   round (a #declare without a value inside a loop?).";
        self.nested(hash, msg, |p| p.directive_inner(hash))
    }

    fn directive_inner(&mut self, hash: Span) -> PResult<()> {
        let t = self.raw()?;
        let span = Span {
            start: hash.start,
            ..t.span
        };
        let TokenKind::Keyword(kw) = t.kind else {
            // POV-Ray ignores a '#' that is not followed by a directive.
            self.stream.unread();
            return Ok(());
        };
        match kw {
            "if" => self.dir_if(span),
            "ifdef" => self.dir_ifdef(span, false),
            "ifndef" => self.dir_ifdef(span, true),
            "else" | "elseif" => self.dir_else(span, kw),
            "end" => self.dir_end(span),
            "switch" => self.dir_switch(span),
            "case" | "range" => self.dir_case(span),
            "break" => self.dir_break(span),
            "while" => self.dir_while(span),
            "for" => self.dir_for(span),
            "declare" => self.declare_recorded(hash, t.span, false),
            "local" => self.declare_recorded(hash, t.span, true),
            "undef" => self.dir_undef(),
            "macro" => self.dir_macro(span),
            "include" => self.dir_include(span),
            "version" => self.dir_version(span),
            "debug" => self.dir_message(span, "debug"),
            "warning" => self.dir_message(span, "warning"),
            "error" => self.dir_message(span, "error"),
            "render" | "statistics" => self.dir_message(span, kw),
            "default" => self.parse_default_body(),
            "fopen" => self.dir_fopen(),
            "fclose" => self.dir_fclose(),
            "read" => self.dir_read(),
            "write" => self.dir_write(),
            _ => Err(self.error(format!("Unknown directive '#{kw}'."), span)),
        }
    }

    /// `#version N;`
    fn dir_version(&mut self, span: Span) -> PResult<()> {
        let v = self.parse_float()?;
        if (v * 100.0 + 0.5).floor() as i64 > MAX_VERSION {
            let v = super::fileio::format_g(v);
            return Err(self.error(
                format!("Your scene file requires POV-Ray version {v} or later!"),
                span,
            ));
        }
        self.version = (v * 100.0 + 0.5).floor() / 100.0;
        self.version_set = true;
        self.eat_punct(";")?;
        Ok(())
    }

    /// `#debug`, `#warning`, `#error`, `#render`, `#statistics` followed by a string.
    fn dir_message(&mut self, span: Span, kind: &str) -> PResult<()> {
        let text = super::strings::ascii_output(&self.parse_string()?).into_owned();
        match kind {
            "warning" => self.warn(text, span),
            "error" => {
                return Err(self.error(format!("Parse halted by #error directive: {text}"), span))
            }
            _ => {
                if kind != "debug" {
                    self.warn(
                        format!("#{kind} is not supported; text sent to the debug stream."),
                        span,
                    );
                }
                if let Some(c) = &mut self.console {
                    c.write(&text);
                }
                self.debug_log.push_str(&text);
            }
        }
        Ok(())
    }

    /// The `{ … }` of `#default` or of `default` written without `#` (the keyword consumed;
    /// POV-Ray's `Parse_Default`): each `texture`, `pigment`, `normal` or `finish` changes
    /// the default texture that later statements start from.
    pub fn parse_default_body(&mut self) -> PResult<()> {
        if !self.eat_punct("{")? {
            return Err(self.found_instead("Missing { after", "default"));
        }
        loop {
            match self.peek()?.kind {
                TokenKind::Punct("}") => {
                    self.next()?;
                    return Ok(());
                }
                TokenKind::Keyword("texture" | "pigment" | "normal" | "finish" | "camera") => {}
                _ => return Err(self.found_instead("No matching } in", "default")),
            }
            let at = self.peek()?.span;
            match (self.item_hook)(self)? {
                Some(Value::Texture(mut layers)) if !layers.is_empty() => {
                    self.defaults = layers.swap_remove(0);
                }
                Some(Value::Pigment(p)) => self.defaults.pigment = *p,
                Some(Value::Finish(f)) => self.defaults.finish = *f,
                Some(Value::Normal(n)) => self.defaults.normal = Some(*n),
                Some(Value::Camera(_)) => {
                    self.warn("A default camera is not supported yet; ignored.", at)
                }
                _ => return Err(self.found_instead("No matching } in", "default")),
            }
        }
    }
}
