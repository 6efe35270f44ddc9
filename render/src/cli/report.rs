//! Everything `povrs` tells the user goes through a [`Reporter`] on stderr: diagnostics from
//! the parser and renderer (rendered by [`lang::diag`] in the chosen [`MessageFormat`]),
//! the command line's own errors and warnings, and the `+V` summary.

use super::options::MessageFormat;
use lang::diag::{render_diagnostics, Diagnostic, Severity, Style};
use lang::source::SourceMap;
use std::io::Write as _;

pub struct Reporter {
    format: MessageFormat,
    errors: usize,
}

impl Reporter {
    pub fn new(format: MessageFormat) -> Reporter {
        Reporter { format, errors: 0 }
    }

    pub fn error_count(&self) -> usize {
        self.errors
    }

    /// Diagnostics pointing into `sources`.
    pub fn emit(&mut self, diags: &[Diagnostic], sources: &SourceMap) {
        if diags.is_empty() {
            return;
        }
        self.errors += diags
            .iter()
            .filter(|d| d.severity == Severity::Error)
            .count();
        let style = match self.format {
            MessageFormat::Rustc => Style::Rustc,
            MessageFormat::Pov => Style::PovRay,
        };
        write_stderr(&render_diagnostics(diags, sources, style));
    }

    /// A problem with the command line or an INI file (no source location), in the same
    /// words in either format.
    pub fn error(&mut self, message: impl AsRef<str>) {
        self.errors += 1;
        write_stderr(&format!("error: {}\n", message.as_ref()));
    }

    pub fn warning(&mut self, message: impl AsRef<str>) {
        write_stderr(&format!("warning: {}\n", message.as_ref()));
    }

    /// Free text for `+V` (timings, statistics).
    pub fn info(&self, text: &str) {
        write_stderr(&format!("{text}\n"));
    }

    /// POV-Ray's closing line after failed parsing, in its message format only.
    pub fn parse_failed(&self) {
        if self.format == MessageFormat::Pov {
            self.info("Fatal error in parser: Cannot parse input.");
        }
    }

    /// POV-Ray's last line of a failed render, in its message format only.
    pub fn render_failed(&self) {
        if self.format == MessageFormat::Pov {
            self.info("Render failed");
        }
    }
}

fn write_stderr(text: &str) {
    // Nothing sensible is left to do when stderr itself fails.
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}
