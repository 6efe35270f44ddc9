//! povrs-render: turns a parsed [`lang::ast::Scene`] into a world with acceleration
//! structures, traces it the way POV-Ray 3.7 does, and writes the image. The `povrs`
//! command line lives in `cli`, its language server (`povrs lsp`) in [`lsp`].
//!
//! Entry point: [`render`] with [`RenderOptions`] → [`RenderResult`] (the [`film::Image`] in
//! linear working space, warnings as [`lang::diag::Diagnostic`]s, [`Stats`]); then
//! [`output::write_image`] encodes it in one of POV-Ray's formats.
//! [`queries::Geometry`] answers the parser's `min_extent`/`max_extent`/`inside`/`trace`
//! questions with the same shapes.
//!
//! Pipeline: [`world`] builds [`shapes`] trees (with [`material`]s, [`pigment`]s,
//! [`normal`]s), [`lighting`] and the [`camera`] from the AST and puts the top-level
//! objects in an [`accel`] structure (BVH by default, or a uniform grid); `raster` shoots
//! primary rays in parallel; [`trace`] recurses (reflection, refraction, [`interior`]
//! lists), `shading` and `shadow` light each hit; [`sky`] colours rays that escape and
//! [`fog`] tints every ray segment.
//! Features it cannot render yet are warned about through [`unsupported`].
//! [`explain::explain`] records the ray tree of one pixel.

pub mod accel;
pub mod camera;
pub mod cell_patterns;
pub mod cli;
pub mod colour;
pub mod density_file;
pub mod explain;
pub mod film;
pub mod fog;
pub mod fractal_patterns;
pub mod image;
pub mod image_map;
mod image_read;
mod image_tga;
pub mod interior;
pub mod jitter;
mod light_groups;
pub mod lighting;
pub mod lsp;
pub mod material;
pub mod math;
pub mod noise_normals;
pub mod noise_patterns;
pub mod normal;
pub mod output;
pub mod pattern_functions;
pub mod patterns;
pub mod pavement;
pub mod pigment;
pub mod progress;
pub mod queries;
mod raster;
mod serve;
mod shading;
mod shadow;
pub mod shapes;
pub mod sky;
pub mod stats;
pub mod surface_patterns;
pub mod tiling;
mod tiling_dodeca;
mod tiling_grids;
mod tiling_hex;
mod tiling_penrose;
pub mod trace;
pub mod unsupported;
pub mod uv_mapping;
pub mod warp;
pub mod world;

pub use stats::Stats;

use lang::ast::Scene;
use lang::diag::Diagnostic;

/// How to render: image size, threads, antialiasing and an optional sub-rectangle.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    /// Worker threads; 0 = all cores. The image does not depend on it.
    pub threads: usize,
    /// Antialiasing threshold (`+A0.3`); `None` = off.
    pub antialias: Option<f64>,
    /// `+R` (1..=9): the n×n supersampling grid of AA method 1, or the most times method 2
    /// halves a pixel (`depth - 1` subdivisions).
    pub aa_depth: u32,
    /// Antialiasing method (`+AM`): 1 non-adaptive, 2 adaptive.
    pub aa_method: u32,
    /// `Antialias_Gamma` (`+AG`, 2.5 by default): the gamma in which AA compares colours.
    pub aa_gamma: f64,
    /// Deterministic sub-pixel jitter for AA samples (`+J`).
    pub jitter: bool,
    /// Jitter amount (`+J0.5`), 1.0 by default.
    pub jitter_amount: f64,
    /// Keep transmit in the image so escaped primary rays become transparent (`+UA`).
    pub output_alpha: bool,
    /// Partial render, 0-based pixel rows/columns, half-open `[start, end)`; pixels outside
    /// stay black and opaque. `None` = image edge.
    pub start_row: Option<u32>,
    pub end_row: Option<u32>,
    pub start_col: Option<u32>,
    pub end_col: Option<u32>,
    /// Acceleration structure for the top-level objects (`--accel`); the image does not
    /// depend on it.
    pub accel: accel::AccelKind,
    /// Called as rows (or antialiasing blocks) finish; see [`progress`].
    pub progress: Option<progress::ProgressHook>,
    /// Searched for fonts after the current directory (the include search path).
    pub library_paths: Vec<std::path::PathBuf>,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 320,
            height: 240,
            threads: 0,
            antialias: None,
            aa_depth: 3,
            aa_method: 1,
            aa_gamma: 2.5,
            jitter: true,
            jitter_amount: 1.0,
            output_alpha: false,
            start_row: None,
            end_row: None,
            start_col: None,
            end_col: None,
            accel: accel::AccelKind::Bvh,
            progress: None,
            library_paths: Vec::new(),
        }
    }
}

/// What a render produced.
#[derive(Clone, Debug)]
pub struct RenderResult {
    /// Linear working-space colours (encode with [`output::OutputGamma::for_scene`]).
    pub image: film::Image,
    /// Unsupported features, each once per keyword and location, with warning severity.
    pub warnings: Vec<Diagnostic>,
    pub stats: Stats,
}

/// Renders `scene` as POV-Ray 3.7 would. The image is in working space; the same
/// options always give the same pixels, whatever the thread count.
pub fn render(scene: &Scene, opts: &RenderOptions) -> RenderResult {
    raster::in_pool(opts.threads, || {
        let paths = opts.library_paths.clone();
        let (world, mut warnings) =
            world::World::build_with_paths(scene, opts.width, opts.height, opts.accel, paths);
        let (image, stats) = raster::render_image(&world, opts);
        warnings.extend(world.render_warnings());
        drop_in_background(world);
        RenderResult {
            image,
            warnings,
            stats,
        }
    })
}

/// Frees `value` on a thread of its own: a big scene's world or AST takes milliseconds
/// to free, time the caller need not wait for (and a process about to exit never does).
pub fn drop_in_background<T: Send + 'static>(value: T) {
    std::thread::spawn(move || drop(value));
}
