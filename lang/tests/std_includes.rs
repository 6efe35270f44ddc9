//! The standard include files shipped with POV-Ray 3.7 must go through the interpreter
//! (those that need scene items stop at the first one, since this test recognises none).

use lang::diag::{render_diagnostics, Severity, Style};
use lang::{expand_str, parse_str, ParseOptions};
use std::path::{Path, PathBuf};

const INCLUDE_DIR: &str = "/usr/share/povray-3.7/include";

fn expand_include(name: &str, after: &str) -> Option<lang::Expansion> {
    if !Path::new(INCLUDE_DIR).is_dir() {
        eprintln!("skipping: {INCLUDE_DIR} not installed");
        return None;
    }
    let opts = ParseOptions {
        library_paths: vec![PathBuf::from(INCLUDE_DIR)],
        ..Default::default()
    };
    let src = format!("#version 3.7;\n#include \"{name}\"\n{after}");
    Some(expand_str("main.pov", &src, &opts))
}

fn assert_clean(e: &lang::Expansion) {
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
}

#[test]
fn colors_inc_declares_colours_and_macros() {
    let after =
        "#debug vstr(3, Red, \",\", 0, 1)\n#debug vstr(3, CHSV2RGB(<120, 1, 1>), \",\", 0, 2)\n";
    let Some(e) = expand_include("colors.inc", after) else {
        return;
    };
    assert_clean(&e);
    assert!(
        e.tokens.is_empty(),
        "{:?}",
        &e.tokens[..e.tokens.len().min(10)]
    );
    assert_eq!(e.debug_output, "1.0,0.0,0.00.00,1.00,0.00");
}

#[test]
fn math_and_strings_includes() {
    for inc in ["math.inc", "strings.inc", "consts.inc"] {
        let Some(e) = expand_include(inc, "") else {
            return;
        };
        assert_clean(&e);
    }
}

/// The first error of a scene that includes `colors.inc`, `shapes.inc` and then `name`.
fn first_error_after_colors_and_shapes(name: &str) -> Option<String> {
    let opts = ParseOptions {
        library_paths: vec![PathBuf::from(INCLUDE_DIR)],
        ..Default::default()
    };
    let src = format!(
        "#version 3.7;\n#include \"colors.inc\"\n#include \"shapes.inc\"\n#include \"{name}\"\n"
    );
    let out = parse_str("main.pov", &src, &opts);
    let first = out
        .diagnostics
        .iter()
        .find(|d| d.severity == Severity::Error)?;
    Some(render_diagnostics(
        std::slice::from_ref(first),
        &out.sources,
        Style::PovRay,
    ))
}

#[test]
fn every_standard_include_parses_after_colors_and_shapes() {
    let Ok(entries) = std::fs::read_dir(INCLUDE_DIR) else {
        eprintln!("skipping: {INCLUDE_DIR} not installed");
        return;
    };
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".inc"))
        .collect();
    names.sort();
    assert_eq!(names.len(), 39, "{names:?}");
    let failures: Vec<String> = names
        .iter()
        .filter_map(|n| Some(format!("{n}: {}", first_error_after_colors_and_shapes(n)?)))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join(""));
}
