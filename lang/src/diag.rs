//! Diagnostics: errors and warnings with a primary span and the include and macro chain
//! that led to it. Rendering (rustc style or POV-Ray's one-line style) lives here too.

use crate::source::Span;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    Warning,
    Error,
}

/// One step of the chain that led to a diagnostic: "in macro X called here",
/// "in file included here".
#[derive(Clone, Debug, PartialEq)]
pub enum ChainLink {
    Include { at: Span },
    Macro { name: String, at: Span },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    pub severity: Severity,
    pub message: String,
    pub span: Option<Span>,
    /// Innermost first.
    pub chain: Vec<ChainLink>,
    pub help: Option<String>,
}

impl Diagnostic {
    pub fn error(message: impl Into<String>, span: Option<Span>) -> Diagnostic {
        Diagnostic { severity: Severity::Error, message: message.into(), span, chain: Vec::new(), help: None }
    }
    pub fn warning(message: impl Into<String>, span: Option<Span>) -> Diagnostic {
        Diagnostic { severity: Severity::Warning, message: message.into(), span, chain: Vec::new(), help: None }
    }
    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }
}
