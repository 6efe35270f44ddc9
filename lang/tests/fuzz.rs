//! Quick fuzzing: mutated sample scenes and include files (see `support/mutate.rs`) go
//! through the lexer, the interpreter and the parser, which must end every one of them
//! with a result — no panic, no stack overflow, no hang, every error located.
//! `examples/fuzz.rs` runs the same check for as long as wanted.

mod support {
    pub mod mutate;
}

use std::time::Duration;
use support::mutate::{check, corpus, input, options};

/// Fixed, so that a failure here is reproduced by `examples/fuzz.rs --seed 1 --only I`.
const SEED: u64 = 1;
const INPUTS: u64 = 120;

#[test]
fn mutated_scenes_end_with_a_result() {
    // Mutated scenes may `#write` files: keep them out of the source tree.
    let scratch = std::env::temp_dir().join(format!("povrs-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    std::env::set_current_dir(&scratch).unwrap();
    let corpus = corpus();
    let opts = options(Duration::from_millis(500));
    for i in 0..INPUTS {
        let (name, text) = input(&corpus, SEED, i);
        if let Err(problem) = check(&name, &text, &opts) {
            panic!("input {i} (from {name}): {problem}");
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
}
