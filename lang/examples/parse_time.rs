//! Parses one scene file and prints how long the parse took, for profiling the front end
//! without the renderer (`valgrind --tool=callgrind` on it counts the interpreter alone).
//!
//! `cargo run -p povrs-lang --release --example parse_time -- scene.pov`

use std::time::Instant;

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: parse_time SCENE.pov");
        std::process::exit(2);
    };
    let start = Instant::now();
    let out = lang::parse_file(path.as_ref(), &lang::ParseOptions::default());
    let elapsed = start.elapsed();
    for d in out
        .diagnostics
        .iter()
        .filter(|d| d.severity == lang::diag::Severity::Error)
    {
        eprintln!("{}", d.message);
    }
    eprintln!("parse time: {:.3} s", elapsed.as_secs_f64());
    std::process::exit(if out.scene.is_some() { 0 } else { 1 });
}
