//! Parses each scene given twice, replaying recorded expressions and reading every
//! expression from its tokens, and reports any scene where the two differ in what they
//! print, warn, fail or build (a check on `parser::replay` over a whole corpus).
//!
//! With `--dump DIR` it also writes what each scene gave (replaying) to `DIR/NAME.txt`,
//! so that two builds of the interpreter can be compared scene by scene.
//!
//! `cargo run -p povrs-lang --release --example replay_check -- [-L DIR]... [--dump DIR]
//! SCENE.pov...`

use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let mut library_paths = Vec::new();
    let mut scenes = Vec::new();
    let mut dump = None;
    while let Some(a) = args.next() {
        match a.as_str() {
            "-L" => library_paths.extend(args.next().map(PathBuf::from)),
            "--dump" => dump = args.next().map(PathBuf::from),
            _ => scenes.push(PathBuf::from(a)),
        }
    }
    let mut differ = 0;
    for scene in &scenes {
        let parse = |each_time| {
            let opts = lang::ParseOptions {
                library_paths: library_paths.clone(),
                read_expressions_each_time: each_time,
                parse_timeout: Some(std::time::Duration::from_secs(60)),
                ..Default::default()
            };
            lang::parse_file(scene, &opts).observed()
        };
        let (replayed, read) = (parse(false), parse(true));
        if let (Some(dir), Some(name)) = (&dump, scene.file_name()) {
            let path = dir.join(name).with_extension("txt");
            if let Err(e) = std::fs::write(&path, &replayed) {
                eprintln!("{}: {e}", path.display());
            }
        }
        if replayed != read {
            differ += 1;
            println!("DIFFERS: {}", scene.display());
            if let Some(dir) = std::env::var_os("REPLAY_CHECK_DUMP") {
                let dir = PathBuf::from(dir);
                let _ = std::fs::write(dir.join("replayed.txt"), replayed);
                let _ = std::fs::write(dir.join("read.txt"), read);
            }
        }
    }
    println!("{} scenes, {differ} differ", scenes.len());
    std::process::exit(i32::from(differ > 0));
}
