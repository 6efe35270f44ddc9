//! Shared helpers for tests that render the whole `scenes/manifest.toml` corpus: the
//! scene paths, parsing with POV-Ray's include folder, and exact pixel comparison.

#![allow(dead_code)] // each test file uses a different subset

use lang::ast::Scene;
use lang::ParseOptions;
use render::film::Image;
use std::path::{Path, PathBuf};

/// The `path = "..."` values of the manifest's scene tables, resolved against it.
pub fn manifest_scenes() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes");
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

/// Parses every manifest scene for a `width`×`height` render and hands it to `check`,
/// which names what differs; fails with every complaint (and parse failure) at once.
pub fn check_manifest_scenes(
    width: u32,
    height: u32,
    mut check: impl FnMut(&Scene) -> Vec<String>,
) {
    let mut failures = Vec::new();
    for path in manifest_scenes() {
        match parse_scene(&path, width, height) {
            Ok(scene) => {
                let name = path.display();
                failures.extend(check(&scene).into_iter().map(|f| format!("{name} {f}")));
            }
            Err(e) => failures.push(e),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Parses `path` for a `width`×`height` render, searching the scene's folder and POV-Ray's
/// include folder (`POVRAY_INCLUDE` first) like the conformance suite does.
pub fn parse_scene(path: &Path, width: u32, height: u32) -> Result<Scene, String> {
    let mut library_paths = vec![path.parent().unwrap().to_path_buf()];
    if let Some(v) = std::env::var_os("POVRAY_INCLUDE") {
        library_paths.extend(std::env::split_paths(&v));
    }
    library_paths.push(PathBuf::from("/usr/share/povray-3.7/include"));
    let opts = ParseOptions {
        library_paths,
        image_width: width,
        image_height: height,
        pattern_eval: Some(std::sync::Arc::new(render::pattern_functions::Patterns)),
        ..ParseOptions::default()
    };
    let out = lang::parse_file(path, &opts);
    out.scene
        .ok_or_else(|| format!("{}: parse failed: {:?}", path.display(), out.diagnostics))
}

/// The exact bits of every pixel, row by row.
pub fn pixels(img: &Image, width: u32, height: u32) -> Vec<[u32; 4]> {
    let mut out = Vec::with_capacity((width * height) as usize);
    for y in 0..height {
        for x in 0..width {
            let p = img.get(x, y);
            out.push([p.r.to_bits(), p.g.to_bits(), p.b.to_bits(), p.t.to_bits()]);
        }
    }
    out
}

/// The first pixel (x, y) where `a` and `b` differ.
pub fn first_difference(a: &[[u32; 4]], b: &[[u32; 4]], width: u32) -> Option<(u32, u32)> {
    let i = a.iter().zip(b).position(|(p, q)| p != q)? as u32;
    Some((i % width, i / width))
}
