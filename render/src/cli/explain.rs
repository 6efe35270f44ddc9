//! `povrs explain scene.pov --pixel X,Y`: the ray tree of one pixel on stdout, with every
//! hit object located as `file:line:col`. The image settings (size, `+UA`, `--accel`) are
//! those of a render with the same switches, so the tree is that render's pixel.

use super::options::Settings;
use super::plan;
use crate::RenderOptions;
use lang::ast::Scene;
use lang::source::SourceMap;
use std::io::Write as _;

/// Why the tree may differ from a render with the same switches, if it may.
pub fn caveat(s: &Settings) -> Option<&'static str> {
    s.antialias
        .then_some("explain traces only the pixel's centre ray; antialiasing samples are not shown")
}

/// The render options and the pixel, checked against the image size before parsing.
pub fn prepare(s: &Settings) -> Result<(RenderOptions, (u32, u32)), String> {
    let (x, y) = s
        .pixel
        .ok_or("'povrs explain' needs --pixel X,Y (0-based, from the top left)")?;
    let opts = plan::render_options(s)?;
    if x >= opts.width || y >= opts.height {
        return Err(format!(
            "pixel {x},{y} is outside the {}x{} image",
            opts.width, opts.height
        ));
    }
    Ok((opts, (x, y)))
}

/// Traces the pixel and prints its tree.
pub fn print(scene: &Scene, sources: &SourceMap, opts: &RenderOptions, x: u32, y: u32) {
    let tree = crate::explain::explain(scene, opts, x, y);
    let text = tree.with_sources(sources).to_string();
    // A closed stdout (`| head`) is not an error worth reporting.
    let _ = std::io::stdout().lock().write_all(text.as_bytes());
}
