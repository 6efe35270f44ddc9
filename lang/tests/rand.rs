//! `rand(seed(N))` gives POV-Ray's sequence: the first 1000 values of several streams,
//! as printed by `#debug` in `data/rand.pov`, equal what POV-Ray 3.7 printed for the same
//! scene (`data/rand_povray.txt`, which names the command that made it).

use lang::diag::Severity;
use lang::{expand_file, ParseOptions};
use std::path::Path;

#[test]
fn rand_streams_match_povray() {
    let e = expand_file(Path::new("tests/data/rand.pov"), &ParseOptions::default());
    assert!(
        e.diagnostics.iter().all(|d| d.severity != Severity::Error),
        "{:?}",
        e.diagnostics
    );
    let expected = std::fs::read_to_string("tests/data/rand_povray.txt").unwrap();
    let expected: Vec<&str> = expected.lines().filter(|l| !l.starts_with('#')).collect();
    let got: Vec<&str> = e.debug_output.lines().collect();
    assert_eq!(expected.len(), 5 * 1001);
    assert_eq!(got.len(), expected.len());
    for (i, (g, x)) in got.iter().zip(&expected).enumerate() {
        assert_eq!(g, x, "line {i}");
    }
}
