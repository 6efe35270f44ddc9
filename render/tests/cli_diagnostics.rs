//! Broken scenes: `povrs` reports where (rustc style with the source line and a caret, or
//! POV-Ray's one-line style), exits with 1 and writes no image.

mod cli_support;
use cli_support::{assert_points_at, Scratch, TINY_SCENE};

const BROKEN_LINE: &str = "sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } ]";

fn broken_scene(s: &Scratch) {
    s.write(
        "broken.pov",
        &format!(
            "#version 3.7;\ncamera {{ location <0, 0, -4> look_at <0, 0, 0> }}\n{BROKEN_LINE}\n"
        ),
    );
}

#[test]
fn syntax_error_shows_location_source_and_caret() {
    let s = Scratch::new("syntax");
    broken_scene(&s);
    let run = s.povrs(&["+Ibroken.pov", "+Obroken.png", "+W32", "+H24"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(run.stderr.contains("error"), "{}", run.stderr);
    assert_points_at(&run, "broken.pov", 3, BROKEN_LINE);
    assert_eq!(
        s.files(),
        ["broken.pov"],
        "no image or temporary file may be left"
    );
}

#[test]
fn missing_include_is_an_error_at_the_include() {
    let s = Scratch::new("include");
    let line = "#include \"no_such_file_anywhere.inc\"";
    s.write(
        "inc.pov",
        &format!("#version 3.7;\n{line}\nsphere {{ 0, 1 }}\n"),
    );
    let run = s.povrs(&["inc.pov", "+W16", "+H16"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(
        run.stderr.contains("no_such_file_anywhere.inc"),
        "{}",
        run.stderr
    );
    assert_points_at(&run, "inc.pov", 2, line);
    assert_eq!(s.files(), ["inc.pov"]);
}

#[test]
fn unknown_identifier_is_an_error_at_its_use() {
    let s = Scratch::new("ident");
    let line = "sphere { 0, 1 pigment { color NoSuchColour } }";
    s.write(
        "ident.pov",
        &format!("#version 3.7;\ncamera {{ location -4*z }}\n{line}\n"),
    );
    let run = s.povrs(&["ident.pov", "-o", "ident.png", "-W", "16", "-H", "16"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(run.stderr.contains("NoSuchColour"), "{}", run.stderr);
    assert_points_at(&run, "ident.pov", 3, line);
    assert_eq!(s.files(), ["ident.pov"]);
}

#[test]
fn pov_message_format_is_one_line_per_message() {
    let s = Scratch::new("povfmt");
    broken_scene(&s);
    let run = s.povrs(&["--message-format", "pov", "broken.pov", "+W16", "+H16"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(
        run.stderr
            .contains("File 'broken.pov' line 3: Parse Error: "),
        "{}",
        run.stderr
    );
    assert!(!run.stderr.contains('^'), "{}", run.stderr);
    assert!(
        run.stderr
            .ends_with("Fatal error in parser: Cannot parse input.\nRender failed\n"),
        "{}",
        run.stderr
    );
}

#[test]
fn check_parses_without_rendering() {
    let s = Scratch::new("check");
    s.write("tiny.pov", TINY_SCENE);
    broken_scene(&s);
    let run = s.povrs(&["check", "tiny.pov"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    let run = s.povrs(&["check", "broken.pov"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert_points_at(&run, "broken.pov", 3, BROKEN_LINE);
    assert_eq!(s.files(), ["broken.pov", "tiny.pov"]);
}

#[test]
fn parse_timeout_stops_endless_loops() {
    let s = Scratch::new("timeout");
    s.write("loop.pov", "#version 3.7;\n#while (1)\n#end\n");
    let started = std::time::Instant::now();
    let run = s.povrs(&["loop.pov", "--parse-timeout", "0.5", "+W8", "+H8"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(
        started.elapsed().as_secs() < 30,
        "the timeout was not applied"
    );
    assert!(run.stderr.contains("loop.pov:2:"), "{}", run.stderr);
    assert_eq!(s.files(), ["loop.pov"]);
}
