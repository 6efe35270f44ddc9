//! Long-running fuzzer: the quick check of `tests/fuzz.rs` over as many mutated inputs as
//! time allows. Every panic is caught, reported with its reproducer and saved as
//! `crash-SEED-INDEX.pov` in the scratch folder; a stack overflow aborts the process, and
//! `current.txt` in the scratch folder then names the input to replay with `--only`.
//!
//! `cargo run -p povrs-lang --release --example fuzz -- [--seed S] [--seconds N] [--only I]`
//!
//! It runs in a fresh folder under the system temp directory, since mutated scenes may
//! `#write` files.

#[path = "../tests/support/mutate.rs"]
mod mutate;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

struct Args {
    seed: u64,
    seconds: u64,
    only: Option<u64>,
}

fn args() -> Args {
    let mut a = Args {
        seed: 1,
        seconds: 600,
        only: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let value = it.next().and_then(|v| v.parse::<u64>().ok());
        match (flag.as_str(), value) {
            ("--seed", Some(v)) => a.seed = v,
            ("--seconds", Some(v)) => a.seconds = v,
            ("--only", Some(v)) => a.only = Some(v),
            _ => {
                eprintln!("usage: fuzz [--seed S] [--seconds N] [--only I]");
                std::process::exit(2);
            }
        }
    }
    a
}

/// Checks input `i`; a problem or panic is described.
fn run(corpus: &[(std::path::PathBuf, String)], seed: u64, i: u64) -> Result<(), String> {
    let (name, text) = mutate::input(corpus, seed, i);
    let opts = mutate::options(Duration::from_secs(2));
    let result = catch_unwind(AssertUnwindSafe(|| mutate::check(&name, &text, &opts)));
    let problem = match result {
        Ok(Ok(())) => return Ok(()),
        Ok(Err(p)) => p,
        Err(_) => "panic".to_string(),
    };
    let file = format!("crash-{seed}-{i}.pov");
    let _ = std::fs::write(&file, &text);
    Err(format!(
        "input {i} (from {name}): {problem}; saved as {file}"
    ))
}

fn main() {
    let a = args();
    let scratch = std::env::temp_dir().join(format!("povrs-fuzz-{}", a.seed));
    std::fs::create_dir_all(&scratch).expect("cannot make the scratch folder");
    std::env::set_current_dir(&scratch).expect("cannot enter the scratch folder");
    let corpus = mutate::corpus();
    if let Some(i) = a.only {
        println!("{}", mutate::input(&corpus, a.seed, i).1);
        std::process::exit(i32::from(run(&corpus, a.seed, i).is_err()));
    }
    println!(
        "seed {}, {} corpus files, in {}",
        a.seed,
        corpus.len(),
        scratch.display()
    );
    let (start, limit) = (Instant::now(), Duration::from_secs(a.seconds));
    let (mut tried, mut failed, mut report) = (0u64, 0u64, Instant::now());
    while start.elapsed() < limit {
        if report.elapsed() > Duration::from_secs(30) {
            println!(
                "at {tried} inputs, {failed} failures, {:?}",
                start.elapsed()
            );
            report = Instant::now();
        }
        // Written before each input, so that an abort leaves the culprit's index behind.
        let _ = std::fs::write("current.txt", tried.to_string());
        if let Err(e) = run(&corpus, a.seed, tried) {
            println!("FAIL {e}");
            failed += 1;
        }
        tried += 1;
    }
    println!(
        "tried {tried} inputs in {:.0} s (seed {}): {failed} failures",
        start.elapsed().as_secs_f64(),
        a.seed
    );
}
