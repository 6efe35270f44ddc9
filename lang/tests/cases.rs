//! Snapshot tests over `tests/cases`: `ok/*.pov` snapshot the expanded token stream and
//! `#debug` output; `err/*.pov` snapshot the diagnostics in both renderings (most after
//! expansion only; those whose error the scene grammar finds after a full parse).

use lang::diag::Diagnostic;
use lang::diag::{render_diagnostics, Severity, Style};
use lang::source::SourceMap;
use lang::{expand_file, parse_file, Expansion, ParseOptions};
use std::fmt::Write;
use std::path::{Path, PathBuf};

fn options() -> ParseOptions {
    ParseOptions {
        library_paths: vec![
            PathBuf::from("tests/cases/inc"),
            PathBuf::from("tests/cases/inc2"),
        ],
        ..Default::default()
    }
}

fn expand(rel: &str) -> Expansion {
    expand_file(Path::new(&format!("tests/cases/{rel}")), &options())
}

fn listing(e: &Expansion) -> String {
    let mut s = String::new();
    for (text, span) in &e.tokens {
        let (_, line, col) = e.sources.locate(*span);
        writeln!(s, "{line}:{col} {text}").unwrap();
    }
    s
}

fn ok_case(name: &str) {
    let e = expand(&format!("ok/{name}.pov"));
    let errors: Vec<_> = e
        .diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .cloned()
        .collect();
    assert!(
        errors.is_empty(),
        "{}",
        render_diagnostics(&errors, &e.sources, Style::Rustc)
    );
    let out = format!("--- tokens\n{}--- debug\n{}", listing(&e), e.debug_output);
    insta::assert_snapshot!(format!("ok_{name}"), out);
}

fn snapshot_failure(name: &str, diagnostics: &[Diagnostic], sources: &SourceMap) {
    assert_eq!(
        diagnostics.last().map(|d| d.severity),
        Some(Severity::Error),
        "{name} must fail"
    );
    let out = format!(
        "--- rustc\n{}--- povray\n{}",
        render_diagnostics(diagnostics, sources, Style::Rustc),
        render_diagnostics(diagnostics, sources, Style::PovRay)
    );
    insta::assert_snapshot!(format!("err_{name}"), out);
}

fn err_case(name: &str) {
    let e = expand(&format!("err/{name}.pov"));
    snapshot_failure(name, &e.diagnostics, &e.sources);
}

fn parsed_err_case(name: &str) {
    let out = parse_file(
        Path::new(&format!("tests/cases/err/{name}.pov")),
        &options(),
    );
    snapshot_failure(name, &out.diagnostics, &out.sources);
}

macro_rules! cases {
    ($runner:ident: $($name:ident),* $(,)?) => {
        $(#[test] fn $name() { $runner(stringify!($name)); })*
    };
}

mod ok {
    use super::ok_case;
    cases!(ok_case: tokens, directives, macros, expressions, splines_functions, includes_and_read);
}

mod err {
    use super::err_case;
    cases!(err_case: missing_include, syntax_error, undeclared_ident, macro_arg_count,
        runaway_recursion, unclosed_comment, bad_number, error_directive, unclosed_if,
        comparison_needs_parens, error_in_include, unterminated_string,
        array_out_of_range, array_uninitialized, string_in_expression, float_expected,
        string_expected, unclosed_macro, unclosed_paren, too_many_macro_args,
        uninitialized_macro_arg, include_recursion, nested_macro_error, fopen_missing,
        else_without_if, stray_end, function_syntax, function_unknown_call, function_arg_count,
        keyword_as_name, subscript_non_array, vector_component, builtin_arg_count, version_string,
        divide_by_zero, while_unclosed, read_past_end);
}

mod parsed_err {
    use super::parsed_err_case;
    cases!(parsed_err_case: bad_directive, deprecated_use, srgb_before_gamma);
}
