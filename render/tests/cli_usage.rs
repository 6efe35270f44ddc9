//! `povrs` usage errors and help: everything decided before the scene is parsed.

mod cli_support;
use cli_support::{Scratch, TINY_SCENE};

#[test]
fn help_lists_the_switches() {
    let s = Scratch::new("help");
    let run = s.povrs(&["--help"]);
    assert_eq!(run.code, Some(0), "{run:?}");
    for sw in [
        "+I",
        "+O",
        "+W",
        "+H",
        "+A",
        "+L",
        "+WT",
        "Declare=",
        "check",
        "--message-format",
        "explain",
        "--pixel",
        "--accel",
        "--stats-json",
        "--progress",
    ] {
        assert!(
            run.stdout.contains(sw),
            "--help does not mention {sw}:\n{}",
            run.stdout
        );
    }
}

#[test]
fn absurd_sizes_are_clear_errors() {
    let s = Scratch::new("sizes");
    s.write("tiny.pov", TINY_SCENE);
    for args in [
        &["+W0", "tiny.pov"][..],
        &["+H70000", "tiny.pov"],
        &["-W", "-3", "tiny.pov"],
        &["+W99999999999999999999", "tiny.pov"],
    ] {
        let run = s.povrs(args);
        assert_eq!(run.code, Some(1), "{args:?}: {run:?}");
        assert!(
            run.stderr.contains("between 1 and 65536"),
            "{args:?}: {}",
            run.stderr
        );
    }
    let run = s.povrs(&["+W60000", "+H60000", "tiny.pov"]);
    assert_eq!(run.code, Some(1), "{run:?}");
    assert!(run.stderr.contains("GiB"), "{}", run.stderr);
    assert_eq!(s.files(), ["tiny.pov"]);
}

#[test]
fn missing_scene_and_ini_files_are_errors() {
    let s = Scratch::new("missing");
    let run = s.povrs(&["+Inowhere"]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("nowhere.pov"), "{}", run.stderr);
    let run = s.povrs(&["settings.ini"]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("settings.ini"), "{}", run.stderr);
    let run = s.povrs(&[]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("no scene file"), "{}", run.stderr);
    assert!(s.files().is_empty());
}

#[test]
fn standard_output_is_refused() {
    let s = Scratch::new("stdout");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["+Itiny", "+O-"]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("standard output"), "{}", run.stderr);
    assert!(run.stdout.is_empty());
}

#[test]
fn bad_switch_values_and_ini_lines_name_their_origin() {
    let s = Scratch::new("badvalues");
    s.write("tiny.pov", TINY_SCENE);
    let run = s.povrs(&["+Wwide", "tiny.pov"]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("+Wwide"), "{}", run.stderr);
    s.write("bad.ini", "Width=64\nAntialias=sometimes\n");
    let run = s.povrs(&["bad.ini", "tiny.pov"]);
    assert_eq!(run.code, Some(1));
    assert!(run.stderr.contains("bad.ini:2:"), "{}", run.stderr);
    assert_eq!(s.files(), ["bad.ini", "tiny.pov"]);
}
