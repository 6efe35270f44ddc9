//! Shared helpers for the `povrs` command-line tests: a scratch directory per test, running
//! the binary inside it, and reading a PNG header.

#![allow(dead_code)] // each test file uses a different subset

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicU32, Ordering};

/// A fresh directory under the system temp dir, removed when dropped.
pub struct Scratch {
    pub dir: PathBuf,
}

impl Scratch {
    pub fn new(tag: &str) -> Scratch {
        static COUNTER: AtomicU32 = AtomicU32::new(0);
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("povrs-cli-{tag}-{}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create scratch dir");
        Scratch { dir }
    }

    pub fn write(&self, name: &str, text: &str) -> PathBuf {
        let path = self.dir.join(name);
        std::fs::write(&path, text).expect("write scratch file");
        path
    }

    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// Names of the files in the directory, sorted (to prove nothing else was written).
    pub fn files(&self) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(&self.dir)
            .expect("read scratch dir")
            .map(|e| {
                e.expect("dir entry")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect();
        names.sort();
        names
    }

    /// Runs `povrs` in this directory without `POVRAY_INCLUDE` from the environment.
    pub fn povrs(&self, args: &[&str]) -> Run {
        self.povrs_with_include(args, None)
    }

    /// Runs `povrs` in this directory with `POVRAY_INCLUDE` set to `include` (or unset).
    pub fn povrs_with_include(&self, args: &[&str], include: Option<&Path>) -> Run {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_povrs"));
        cmd.args(args).current_dir(&self.dir);
        match include {
            Some(dir) => cmd.env("POVRAY_INCLUDE", dir),
            None => cmd.env_remove("POVRAY_INCLUDE"),
        };
        Run::from(cmd.output().expect("run povrs"))
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// The outcome of one `povrs` run.
#[derive(Debug)]
pub struct Run {
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
}

impl From<Output> for Run {
    fn from(o: Output) -> Run {
        Run {
            code: o.status.code(),
            stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
        }
    }
}

/// Width, height, bit depth and colour type from a PNG's IHDR chunk.
pub fn png_header(path: &Path) -> (u32, u32, u8, u8) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("read {}: {e}", path.display()));
    assert!(
        bytes.len() > 26,
        "{} is too short for a PNG",
        path.display()
    );
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    (be(16), be(20), bytes[24], bytes[25])
}

/// A small valid 3.7 scene using only core syntax.
pub const TINY_SCENE: &str = "\
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <5, 5, -5> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } }
";

/// Asserts that stderr has a rustc-style location `name:line:col`, shows `source_line`
/// and has a caret line after it.
pub fn assert_points_at(run: &Run, name: &str, line: u32, source_line: &str) {
    let err = &run.stderr;
    let prefix = format!("{name}:{line}:");
    let at = err
        .find(&prefix)
        .unwrap_or_else(|| panic!("no '{prefix}' in stderr:\n{err}"));
    let col = err[at + prefix.len()..]
        .chars()
        .take_while(char::is_ascii_digit)
        .count();
    assert!(col > 0, "no column after '{prefix}' in stderr:\n{err}");
    let lines: Vec<&str> = err.lines().collect();
    let src = lines
        .iter()
        .position(|l| l.ends_with(source_line))
        .unwrap_or_else(|| panic!("source line '{source_line}' not shown in stderr:\n{err}"));
    let caret = lines.get(src + 1).copied().unwrap_or("");
    assert!(
        caret.contains('^'),
        "no caret under the source line in stderr:\n{err}"
    );
}

/// The 8-bit samples of pixel (`x`, `y`) of a PNG, row 0 at the top.
pub fn pixel(path: &Path, x: usize, y: usize) -> Vec<u8> {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("open {}: {e}", path.display()));
    let mut reader = png::Decoder::new(file).read_info().expect("PNG header");
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("PNG data");
    let samples = info.color_type.samples();
    let start = y * info.line_size + x * samples;
    buf[start..start + samples].to_vec()
}
