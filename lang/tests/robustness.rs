//! Bad input never panics or hangs the interpreter: random token soup built from the
//! directive vocabulary goes through `expand_str` with a timeout.

use lang::{expand_str, ParseOptions};
use std::time::Duration;

const WORDS: &[&str] = &[
    "#if", "#ifdef", "#ifndef", "#else", "#elseif", "#end", "#while", "#for", "#switch", "#case",
    "#range", "#break", "#declare", "#local", "#undef", "#macro", "#include", "#version", "#debug",
    "#fopen", "#read", "#write", "(", ")", "{", "}", "[", "]", "<", ">", ",", ";", "=", "+", "-",
    "*", "/", "?", ":", "!", "&", "|", ".", "1", "0", "2.5", "A", "B", "M", "x", "\"s\"", "array",
    "function", "spline", "rgb", "concat", "str", "pi", "sphere", "/*", "//", "\"", "1.2.3", "\\",
];

/// A deterministic pseudo-random token sequence.
fn soup(seed: u32, len: usize) -> String {
    let mut s = seed;
    let mut out = String::new();
    for _ in 0..len {
        s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        out.push_str(WORDS[(s >> 8) as usize % WORDS.len()]);
        out.push(' ');
    }
    out
}

#[test]
fn random_token_soup_ends_with_a_result() {
    let opts = ParseOptions {
        parse_timeout: Some(Duration::from_millis(200)),
        ..Default::default()
    };
    for seed in 0..400 {
        let src = soup(seed, 12 + (seed as usize % 60));
        // Common prefixes make deeper structures likely.
        let src = format!("#declare A = 1; #macro M(P) P #end {src}");
        let e = expand_str("soup.pov", &src, &opts);
        assert!(e.tokens.len() < 100_000, "seed {seed}");
    }
}
