//! povrs-lang: the POV-Ray 3.7 scene description language.
//!
//! Pipeline: source text → [`lexer`] tokens → the directive and macro interpreter
//! (token-level: directives may appear inside any statement, macro bodies are replayed as
//! tokens) → scene grammar → [`ast::Scene`]. Nothing here knows about rendering.

pub mod ast;
pub mod diag;
pub mod math;
pub mod parser;
pub mod scene;
pub mod source;

use std::path::PathBuf;

/// What the front end needs from the command line.
#[derive(Clone, Debug, Default)]
pub struct ParseOptions {
    /// Searched in order after the current directory (`+L`, `Library_Path`).
    pub library_paths: Vec<PathBuf>,
    /// `Declare=NAME=VALUE`.
    pub declares: Vec<(String, f64)>,
    pub clock: f64,
    pub clock_on: bool,
    pub image_width: u32,
    pub image_height: u32,
    /// `+MV`: initial language version.
    pub initial_version: Option<f64>,
}

/// The result of parsing one scene: the scene when parsing succeeded, every diagnostic
/// (warnings included, in order), and the sources they point into.
#[derive(Debug)]
pub struct ParseOutput {
    pub scene: Option<ast::Scene>,
    pub diagnostics: Vec<diag::Diagnostic>,
    pub sources: source::SourceMap,
}
