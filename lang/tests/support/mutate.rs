//! Deterministic fuzzing inputs: a corpus of real scenes and include files, and mutations
//! of them (byte flips, token deletion, duplication and swaps, truncation). Shared by the
//! quick fuzz test (`tests/fuzz.rs`) and the long-running `examples/fuzz.rs`.
//!
//! Input `i` of seed `s` depends only on `(s, i)` and the corpus, so any failure is
//! reproduced by its pair.

#![allow(dead_code)] // each user takes a different part

use lang::diag::Severity;
use lang::lexer::lex;
use lang::source::FileId;
use lang::{expand_str, parse_str, ParseOptions};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

pub const EXAMPLES_DIR: &str = "/usr/share/doc/povray/examples";
pub const INCLUDE_DIR: &str = "/usr/share/povray-3.7/include";

/// xorshift64*: small, fast and the same everywhere.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Scenes and include files to mutate, sorted by path. Falls back to a few built-in
/// snippets when POV-Ray's files are not installed.
pub fn corpus() -> Vec<(PathBuf, String)> {
    let mut paths = Vec::new();
    for dir in [EXAMPLES_DIR, INCLUDE_DIR] {
        collect(Path::new(dir), &mut paths);
    }
    paths.sort();
    let mut out: Vec<(PathBuf, String)> = paths
        .into_iter()
        .filter_map(|p| {
            let bytes = std::fs::read(&p).ok()?;
            Some((p, String::from_utf8_lossy(&bytes).into_owned()))
        })
        .collect();
    if out.is_empty() {
        for (i, s) in FALLBACK.iter().enumerate() {
            out.push((PathBuf::from(format!("fallback{i}.pov")), s.to_string()));
        }
    }
    out
}

const FALLBACK: &[&str] = &[
    "#declare A = array[3] {1, 2, 3};\n#for (I, 0, 2) #debug str(A[I], 0, 1) #end\n\
     #macro M(X) sphere { X, 1 pigment { rgb X } } #end\nM(<1, 2, 3>)\n",
    "camera { location <0, 1, -4> look_at 0 }\nlight_source { <5, 5, -5> color rgb 1 }\n\
     #declare F = function(x, y) { sin(x) * cos(y) }\nbox { -1, 1 scale F(1, 2) }\n",
    "#version 3.7;\n#switch (2) #case (1) #debug \"a\" #break #range (2, 3) #debug \"b\" #end\n\
     #declare S = spline { linear_spline 0, <0,0,0>, 1, <1,1,1> }\n#debug vstr(3, S(0.5), \",\", 0, 2)\n",
];

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            collect(&p, out);
        } else if p
            .extension()
            .is_some_and(|x| x == "pov" || x == "inc" || x == "mcr")
        {
            out.push(p);
        }
    }
}

/// Bytes that make interesting replacements: delimiters, operators, digits, quotes,
/// comment starters, a directive hash and non-ASCII.
const SPICE: &[u8] = b"{}[]()<>,;=+-*/?:!&|.#\"\\0123456789eE_xyz \n\t\x00\xc3\xa9";

/// Whole words and fragments to insert at token boundaries: directives, block openers,
/// and constructs that recurse or loop.
#[rustfmt::skip]
const WORDS: &[&str] = &[
    "#declare X = ", "#local ", "#macro M(A) ", "#end ", "#if (", "#else ", "#while (1) ",
    "#for (I, 0, 9) ", "#switch (", "#case (", "#break ", "#include \"", "#undef ", "#version ",
    "#fopen F \"f.txt\" read ", "#read (F, V) ", "#debug ", "#error ", "M(", "array[", "] ",
    "{ ", "} ", "( ", ") ", "< ", "> ", ", ", "; ", "function { ", "spline { ", "object { ",
    "union { ", "pigment { ", "texture { ", "sphere { ", "1e999 ", "-1 ", "0 ", "\"", "/*",
    "//", "concat(", "str(", "vstr(3, ", "chr(", "substr(", "dimensions(", "defined(", "rand(",
    "seed(", "x.", ".x ", "[1] ", "[-1] ", "[9999999999] ", "pow(10, 400) ",
];

/// Token boundaries (start offsets of maximal runs of non-space and of space).
fn tokens(b: &[u8]) -> Vec<usize> {
    let mut starts = vec![0];
    for i in 1..b.len() {
        if b[i].is_ascii_whitespace() != b[i - 1].is_ascii_whitespace() {
            starts.push(i);
        }
    }
    starts.push(b.len());
    starts
}

/// One random edit of `b`.
fn mutate_once(rng: &mut Rng, b: &mut Vec<u8>) {
    if b.is_empty() {
        b.push(SPICE[rng.below(SPICE.len())]);
        return;
    }
    let t = tokens(b);
    let tok = |rng: &mut Rng| {
        let i = rng.below(t.len() - 1);
        t[i]..t[i + 1]
    };
    match rng.below(10) {
        0 | 1 => {
            let i = rng.below(b.len());
            b[i] = SPICE[rng.below(SPICE.len())];
        }
        2 => {
            let r = tok(rng);
            b.drain(r);
        }
        3 => {
            let r = tok(rng);
            let copy = b[r.clone()].to_vec();
            b.splice(r.start..r.start, copy);
        }
        4 => {
            let (r1, r2) = (tok(rng), tok(rng));
            let (a, c) = if r1.start <= r2.start {
                (r1, r2)
            } else {
                (r2, r1)
            };
            if a.end <= c.start {
                let mut out = b[..a.start].to_vec();
                out.extend_from_slice(&b[c.clone()]);
                out.extend_from_slice(&b[a.end..c.start]);
                out.extend_from_slice(&b[a.clone()]);
                out.extend_from_slice(&b[c.end..]);
                *b = out;
            }
        }
        5 => {
            let i = rng.below(b.len());
            b.insert(i, SPICE[rng.below(SPICE.len())]);
        }
        6 | 7 => {
            let at = tok(rng).start;
            let w = WORDS[rng.below(WORDS.len())].as_bytes();
            b.splice(at..at, w.iter().copied());
        }
        8 => {
            // A long stretch repeated: deeper nesting, longer loops.
            let (r1, r2) = (tok(rng), tok(rng));
            let (lo, hi) = (r1.start.min(r2.start), r1.end.max(r2.end));
            let copy = b[lo..hi].to_vec();
            b.splice(hi..hi, copy);
        }
        _ => b.truncate(rng.below(b.len())),
    }
}

/// Input `index` of `seed`: the name of the file it came from and its mutated text.
pub fn input(corpus: &[(PathBuf, String)], seed: u64, index: u64) -> (String, String) {
    let mut rng = Rng::new(seed ^ index.wrapping_mul(0xD1B5_4A32_D192_ED03));
    let (path, text) = &corpus[rng.below(corpus.len())];
    let mut b = text.as_bytes().to_vec();
    // Mostly a few edits (the input stays close to a real scene), sometimes many.
    let edits = if rng.below(4) == 0 { 30 } else { 4 };
    for _ in 0..1 + rng.below(edits) {
        mutate_once(&mut rng, &mut b);
    }
    let name = path
        .file_name()
        .map_or("fuzz.pov".into(), |n| n.to_string_lossy().into_owned());
    (name, String::from_utf8_lossy(&b).into_owned())
}

/// Options for fuzzing: the scene's own folder and the standard includes as library paths,
/// a short timeout.
pub fn options(timeout: Duration) -> ParseOptions {
    ParseOptions {
        library_paths: vec![PathBuf::from(INCLUDE_DIR), PathBuf::from(EXAMPLES_DIR)],
        image_width: 160,
        image_height: 120,
        parse_timeout: Some(timeout),
        ..Default::default()
    }
}

/// Runs the lexer, the interpreter (token expansion) and the full parser on `text`.
/// Returns a problem description for a hang (stopping well after the timeout) or an
/// error without a location; panics and stack overflows show up as themselves.
pub fn check(name: &str, text: &str, opts: &ParseOptions) -> Result<(), String> {
    // A loop that never polls the parse timeout would hang the test run itself, so the
    // check runs on its own thread and a watchdog reports it instead of waiting forever.
    let limit = opts.parse_timeout.unwrap_or(Duration::from_secs(10)) * 10 + Duration::from_secs(5);
    let (name_owned, text_owned, opts_owned) = (name.to_string(), text.to_string(), opts.clone());
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(check_unwatched(&name_owned, &text_owned, &opts_owned));
    });
    match rx.recv_timeout(limit) {
        Ok(result) => result,
        Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
            Err(format!("hang: no result after {limit:?}"))
        }
        Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
            Err("the check panicked".to_string())
        }
    }
}

fn check_unwatched(name: &str, text: &str, opts: &ParseOptions) -> Result<(), String> {
    let lexed = lex(FileId(0), text);
    std::hint::black_box(&lexed);
    let limit = opts.parse_timeout.unwrap_or(Duration::from_secs(10)) * 5 + Duration::from_secs(1);
    let start = Instant::now();
    let e = expand_str(name, text, opts);
    if start.elapsed() > limit {
        return Err(format!("expansion took {:?}", start.elapsed()));
    }
    let located = |d: &lang::diag::Diagnostic| d.severity == Severity::Warning || d.span.is_some();
    if let Some(d) = e.diagnostics.iter().find(|d| !located(d)) {
        return Err(format!("error without a location: {}", d.message));
    }
    let start = Instant::now();
    let out = parse_str(name, text, opts);
    if start.elapsed() > limit {
        return Err(format!("parsing took {:?}", start.elapsed()));
    }
    if let Some(d) = out.diagnostics.iter().find(|d| !located(d)) {
        return Err(format!("error without a location: {}", d.message));
    }
    Ok(())
}
