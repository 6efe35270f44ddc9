//! One `povrs` run: find the scene, parse it, and (unless only checking) render it and
//! write the image, once per frame for an animation, each frame parsing the scene anew. Every problem is reported before returning; the image is written only
//! when there was no error, and atomically, so a failed run leaves no file behind.

use super::animation::{Animation, Frame};
use super::args::Mode;
use super::explain;
use super::options::Settings;
use super::paths;
use super::plan;
use super::progress;
use super::report::Reporter;
use super::stats_json;
use crate::stats::Stats;
use crate::RenderOptions;
use lang::ast::Scene;
use lang::source::SourceMap;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Marks a run that failed; the reason has already been reported.
#[derive(Debug)]
pub struct Failed;

/// What to do with the scene once it parsed.
enum Target {
    Check,
    /// Render options, and where each frame goes (`None` with `-F`).
    Image(RenderOptions, Option<Animation>),
    Explain(RenderOptions, (u32, u32)),
}

pub fn run(mode: Mode, s: &Settings, r: &mut Reporter) -> Result<(), Failed> {
    let scene_path = find_scene(s).map_err(|e| fail(r, e))?;
    let target = match mode {
        Mode::Check => Ok(Target::Check),
        Mode::Render => prepare_render(s).map(|(mut o, anim)| {
            o.library_paths = library_paths(s, &scene_path, std::env::var_os("POVRAY_INCLUDE"));
            Target::Image(o, anim)
        }),
        Mode::Explain => explain::prepare(s).map(|(o, px)| Target::Explain(o, px)),
    }
    .map_err(|e| fail(r, e))?;
    if let (Target::Explain(..), Some(note)) = (&target, explain::caveat(s)) {
        r.warning(note);
    }
    match target {
        Target::Image(opts, Some(anim)) => {
            for frame in &anim.frames {
                let scene_frame = Some((&anim, frame));
                let output = frame_output(s, &scene_path, scene_frame).map_err(|e| fail(r, e))?;
                if s.verbose {
                    r.info(&format!("Rendering frame {}", frame.number));
                }
                let (scene, mut sources) = parse(s, &scene_path, scene_frame, r)?;
                render_and_write(s, &scene, &mut sources, &opts, output, r)?;
            }
            Ok(())
        }
        Target::Image(opts, None) => {
            let output = frame_output(s, &scene_path, None).map_err(|e| fail(r, e))?;
            let (scene, mut sources) = parse(s, &scene_path, None, r)?;
            let written = render_and_write(s, &scene, &mut sources, &opts, output, r);
            crate::drop_in_background(scene);
            written
        }
        Target::Explain(opts, (x, y)) => {
            let (scene, mut sources) = parse(s, &scene_path, None, r)?;
            sources.reload();
            explain::print(&scene, &sources, &opts, x, y);
            Ok(())
        }
        Target::Check => parse(s, &scene_path, None, r).map(|_| ()),
    }
}

/// The scene, when it parsed without errors; diagnostics are reported either way. Each
/// animation frame parses the scene afresh with its own clock.
fn parse(
    s: &Settings,
    path: &Path,
    frame: Option<(&Animation, &Frame)>,
    r: &mut Reporter,
) -> Result<(Scene, SourceMap), Failed> {
    let library = library_paths(s, path, std::env::var_os("POVRAY_INCLUDE"));
    let started = Instant::now();
    let parsed = lang::parse_file(path, &plan::parse_options(s, library, frame));
    r.emit(&parsed.diagnostics, &parsed.sources);
    match parsed.scene {
        Some(scene) if r.error_count() == 0 => {
            if s.verbose {
                let time = seconds(started.elapsed());
                r.info(&format!("Parsed '{}' in {time}", path.display()));
            }
            let mut sources = parsed.sources;
            // Big generated scenes: free their text for the render (messages reload it).
            sources.unload_large(LARGE_SOURCE);
            Ok((scene, sources))
        }
        _ => {
            r.parse_failed();
            Err(Failed)
        }
    }
}

/// Source files longer than this are not kept in memory while rendering.
const LARGE_SOURCE: usize = 1 << 20;

fn render_and_write(
    s: &Settings,
    scene: &Scene,
    sources: &mut SourceMap,
    opts: &RenderOptions,
    output: Option<PathBuf>,
    r: &mut Reporter,
) -> Result<(), Failed> {
    let opts = &RenderOptions {
        progress: progress::hook(s.progress),
        ..opts.clone()
    };
    let started = Instant::now();
    let result = crate::render(scene, opts);
    let render_time = started.elapsed();
    if !result.warnings.is_empty() {
        sources.reload();
    }
    r.emit(&result.warnings, sources);
    if s.verbose {
        r.info(&stats_block(&result.stats, opts, render_time));
    }
    if let Some(path) = &s.stats_json {
        stats_json::write(&result.stats, path)
            .map_err(|e| fail(r, format!("cannot write '{}': {e}", path.display())))?;
    }
    let Some(path) = output else {
        return Ok(());
    };
    let encoding = plan::encoding(s, scene);
    crate::output::write_image(&result.image, &path, s.file_type, &encoding)
        .map_err(|e| fail(r, format!("cannot write '{}': {e}", path.display())))?;
    if s.verbose {
        r.info(&format!("Wrote '{}'", path.display()));
    }
    Ok(())
}

fn fail(r: &mut Reporter, message: String) -> Failed {
    r.error(message);
    Failed
}

fn find_scene(s: &Settings) -> Result<PathBuf, String> {
    let raw = s
        .input
        .as_deref()
        .ok_or("no scene file given (try 'povrs --help')")?;
    let library = library_paths(s, Path::new(raw), std::env::var_os("POVRAY_INCLUDE"));
    paths::locate_scene(raw, &library)
        .map_err(|expected| format!("cannot open scene file '{}'", expected.display()))
}

/// Everything about the image that can be checked before parsing: its size and the
/// frames of an animation.
fn prepare_render(s: &Settings) -> Result<(RenderOptions, Option<Animation>), String> {
    Ok((plan::render_options(s)?, s.animation.plan()?))
}

/// Where a frame (or the still, `None`) is written; `None` with `-F`.
fn frame_output(
    s: &Settings,
    scene: &Path,
    frame: Option<(&Animation, &Frame)>,
) -> Result<Option<PathBuf>, String> {
    if !s.output_to_file {
        return Ok(None);
    }
    let number = frame.map(|(a, f)| (f.number, a.digits));
    let ext = s.file_type.extension();
    paths::output_path(s.output.as_deref(), scene, ext, number).map(Some)
}

fn library_paths(s: &Settings, scene: &Path, env: Option<OsString>) -> Vec<PathBuf> {
    let system = Path::new(paths::SYSTEM_INCLUDE);
    paths::library_paths(&s.library_paths, scene, env.as_deref(), system)
}

fn seconds(d: Duration) -> String {
    format!("{:.3} s", d.as_secs_f64())
}

/// The `+V` summary of a render.
fn stats_block(st: &Stats, opts: &RenderOptions, time: Duration) -> String {
    let threads = match opts.threads {
        0 => "all cores".to_string(),
        n => format!("{n} thread{}", if n == 1 { "" } else { "s" }),
    };
    let mut lines = vec![
        format!(
            "Rendered {}x{} in {} ({threads})",
            opts.width,
            opts.height,
            seconds(time)
        ),
        format!("  Pixels:          {:>12}", st.pixels),
        format!("  AA samples:      {:>12}", st.aa_samples),
        format!("  Primary rays:    {:>12}", st.primary_rays),
        format!("  Reflected rays:  {:>12}", st.reflected_rays),
        format!("  Refracted rays:  {:>12}", st.refracted_rays),
        format!("  Shadow rays:     {:>12}", st.shadow_rays),
        format!("  Total rays:      {:>12}", st.total_rays()),
        format!("  Bailouts:        {:>12}", st.bailouts),
        format!("  Objects skipped: {:>12}", st.objects_skipped),
    ];
    for (kind, tests, hits) in st.per_shape() {
        let pct = if tests > 0 {
            100.0 * hits as f64 / tests as f64
        } else {
            0.0
        };
        lines.push(format!(
            "  {:<16} {tests:>12} tests {hits:>12} hits ({pct:.1}%)",
            kind.name()
        ));
    }
    lines.join("\n")
}
