//! Determinism: every scene of `scenes/manifest.toml` renders to the same pixels with one
//! worker thread and with two, antialiasing off and on.

use lang::ParseOptions;
use render::film::Image;
use render::{render, RenderOptions};
use std::path::{Path, PathBuf};

const W: u32 = 80;
const H: u32 = 60;

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes")
}

/// The `path = "..."` values of the manifest's scene tables, resolved against it.
fn manifest_scenes() -> Vec<PathBuf> {
    let dir = scenes_dir();
    let text = std::fs::read_to_string(dir.join("manifest.toml")).expect("read manifest");
    let paths: Vec<PathBuf> = text
        .lines()
        .filter_map(|l| {
            let (key, value) = l.split_once('=')?;
            (key.trim() == "path").then(|| dir.join(value.trim().trim_matches('"')))
        })
        .collect();
    assert!(!paths.is_empty(), "no scene paths in the manifest");
    paths
}

/// POV-Ray's include folder, which the corpus scenes use for `colors.inc` and friends.
fn include_paths() -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::env::var_os("POVRAY_INCLUDE")
        .map(|v| std::env::split_paths(&v).collect())
        .unwrap_or_default();
    paths.push(PathBuf::from("/usr/share/povray-3.7/include"));
    paths
}

fn pixels(img: &Image) -> Vec<[u32; 4]> {
    let mut out = Vec::with_capacity((W * H) as usize);
    for y in 0..H {
        for x in 0..W {
            let p = img.get(x, y);
            out.push([p.r.to_bits(), p.g.to_bits(), p.b.to_bits(), p.t.to_bits()]);
        }
    }
    out
}

fn first_difference(a: &[[u32; 4]], b: &[[u32; 4]]) -> Option<(u32, u32)> {
    let i = a.iter().zip(b).position(|(p, q)| p != q)?;
    Some((i as u32 % W, i as u32 / W))
}

#[test]
fn manifest_scenes_render_identically_on_one_and_two_threads() {
    let mut library_paths = include_paths();
    let mut failures = Vec::new();
    for path in manifest_scenes() {
        let name = path.display().to_string();
        library_paths.insert(0, path.parent().unwrap().to_path_buf());
        let opts = ParseOptions {
            library_paths: library_paths.clone(),
            image_width: W,
            image_height: H,
            ..ParseOptions::default()
        };
        library_paths.remove(0);
        let out = lang::parse_file(&path, &opts);
        let Some(scene) = out.scene else {
            failures.push(format!("{name}: parse failed: {:?}", out.diagnostics));
            continue;
        };
        for antialias in [None, Some(0.3)] {
            let run = |threads| {
                let o = RenderOptions {
                    width: W,
                    height: H,
                    threads,
                    antialias,
                    ..RenderOptions::default()
                };
                pixels(&render(&scene, &o).image)
            };
            if let Some((x, y)) = first_difference(&run(1), &run(2)) {
                failures.push(format!("{name} (AA {antialias:?}): pixel {x},{y} differs"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
