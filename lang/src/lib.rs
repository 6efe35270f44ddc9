//! povrs-lang: the POV-Ray 3.7 scene description language.
//!
//! Pipeline: source text → [`lexer`] tokens → the directive and macro interpreter
//! ([`parser`], token-level: directives may appear inside any statement, macro bodies are
//! replayed as tokens) → scene grammar ([`scene`]) → [`ast::Scene`]. Nothing here knows
//! about rendering.

pub mod ast;
pub mod diag;
mod driver;
pub mod function;
pub mod lexer;
pub mod math;
pub mod noise;
pub mod parser;
pub mod scene;
pub mod source;
pub mod spline;

pub use driver::{expand_file, expand_str, parse_file, parse_str, Expansion};

use std::path::PathBuf;
use std::time::Duration;

/// Geometry questions scenes ask about objects at parse time (`min_extent`, `max_extent`,
/// `inside`, `trace`). The language crate knows no geometry; the renderer implements this
/// and installs it in [`ParseOptions::object_queries`].
pub trait ObjectQueries: Send + Sync + std::fmt::Debug {
    /// The bounding box of the object in world space, `(min, max)`.
    fn extents(&self, obj: &ast::Object) -> (math::Vec3, math::Vec3);
    /// Whether `p` is inside the object.
    fn inside(&self, obj: &ast::Object, p: math::Vec3) -> bool;
    /// The first hit of the ray from `origin` along `dir`: `(point, normal)`.
    fn trace(
        &self,
        obj: &ast::Object,
        origin: math::Vec3,
        dir: math::Vec3,
    ) -> Option<(math::Vec3, math::Vec3)>;
}

/// Evaluation of `function { pattern {…} }` and `function { pigment {…} }`. Patterns are
/// the renderer's business; it implements this and installs it in
/// [`ParseOptions::pattern_eval`]. Without it such functions parse, but calling one is
/// an error.
pub trait PatternEval: Send + Sync + std::fmt::Debug {
    /// The value of `pattern`'s pattern (with its modifiers and transform; its colours
    /// are unused) as a function of the point; `Err` names what cannot be evaluated.
    fn pattern(&self, pattern: &ast::Pigment) -> Result<function::PatternValue, String>;
    /// The colour of `pigment` as a function of the point.
    fn pigment(&self, pigment: &ast::Pigment) -> Result<function::PigmentValue, String>;
}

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
    /// Parsing that takes longer than this stops with an error (endless `#while` loops).
    pub parse_timeout: Option<Duration>,
    /// Answers `min_extent`, `max_extent`, `inside` and `trace`; without it they are errors.
    pub object_queries: Option<std::sync::Arc<dyn ObjectQueries>>,
    /// Evaluates pattern and pigment functions; without it calling one is an error.
    pub pattern_eval: Option<std::sync::Arc<dyn PatternEval>>,
    /// Confines an untrusted scene (`povrs serve`): files are found only in
    /// `library_paths` (not the current directory) and must lie inside one of them, and
    /// `#fopen` / `#write` are refused.
    pub sandboxed: bool,
    /// Reads every numeric expression from its tokens each time, never replaying the
    /// record of an earlier reading (the output is the same; this is for checking that).
    pub read_expressions_each_time: bool,
}

/// The result of parsing one scene: the scene when parsing succeeded, every diagnostic
/// (warnings included, in order), and the sources they point into.
#[derive(Debug)]
pub struct ParseOutput {
    pub scene: Option<ast::Scene>,
    pub diagnostics: Vec<diag::Diagnostic>,
    pub sources: source::SourceMap,
    /// Everything `#debug` printed (also echoed to stderr by `parse_file`).
    pub debug_output: String,
}

impl ParseOutput {
    /// Everything a user can observe of the parse, as text: what `#debug` printed, each
    /// diagnostic with its place, and the scene. Two parses agree when these do (for
    /// checking that a faster way of parsing changes nothing).
    pub fn observed(&self) -> String {
        let diags: Vec<String> = self
            .diagnostics
            .iter()
            .map(|d| format!("{:?} {:?} {}", d.severity, d.span, d.message))
            .collect();
        format!(
            "debug:\n{}\ndiagnostics:\n{}\nscene:\n{:?}",
            self.debug_output,
            diags.join("\n"),
            self.scene
        )
    }
}
