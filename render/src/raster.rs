//! The image loop: primary rays through every pixel of the requested region, in
//! parallel on a local rayon pool whose threads take rows (or blocks) one at a time from
//! a shared counter. Without antialiasing rows are independent; with AA method 1
//! (§11.1) or 2 ([`adaptive`]) the image is cut into 32-pixel blocks like POV-Ray's
//! render blocks, each processed in order with its own border samples, so the result
//! does not depend on the thread count or scheduling.

mod adaptive;

use crate::colour::Rgb;
use crate::film::{Image, Pixel};
use crate::progress::Counter;
use crate::stats::Stats;
use crate::trace::{TraceColour, Tracer};
use crate::world::World;
use crate::RenderOptions;
use std::sync::atomic::{AtomicUsize, Ordering};

/// POV-Ray's default `Render_Block_Size`.
const BLOCK: u32 = 32;
/// Worker stack size: enough for 256 nested rays.
const STACK_BYTES: usize = 64 << 20;

/// The half-open pixel rectangle to render.
#[derive(Clone, Copy, Debug)]
struct Region {
    x0: u32,
    x1: u32,
    y0: u32,
    y1: u32,
}

impl Region {
    fn contains(&self, x: u32, y: u32) -> bool {
        (self.x0..self.x1).contains(&x) && (self.y0..self.y1).contains(&y)
    }

    fn of(opts: &RenderOptions) -> Region {
        let clampx = |v: Option<u32>, d: u32| v.unwrap_or(d).min(opts.width);
        let clampy = |v: Option<u32>, d: u32| v.unwrap_or(d).min(opts.height);
        Region {
            x0: clampx(opts.start_col, 0),
            x1: clampx(opts.end_col, opts.width),
            y0: clampy(opts.start_row, 0),
            y1: clampy(opts.end_row, opts.height),
        }
    }
}

/// Runs `f` on a local pool of `threads` workers (0: one per core), so that everything
/// it runs in parallel, the BVH builds of the world as well as the image loop, keeps to
/// `+WT`. Without a pool (when one cannot be made) `f` runs on rayon's global one.
pub fn in_pool<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> R {
    // Deep reflection/refraction chains (max_trace_level up to 256) recurse; give the
    // workers room for them.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .stack_size(STACK_BYTES)
        .build();
    match pool {
        Ok(pool) => pool.install(f),
        Err(_) => f(),
    }
}

/// Renders `world` into a fresh image on the threads of the current pool (see
/// [`in_pool`]); also returns the summed statistics.
pub fn render_image(world: &World, opts: &RenderOptions) -> (Image, Stats) {
    let mut image = Image::new(opts.width, opts.height);
    let region = Region::of(opts);
    if region.x0 >= region.x1 || region.y0 >= region.y1 {
        return (image, Stats::default());
    }
    let stats = match opts.antialias {
        Some(threshold) => render_aa(world, opts, region, threshold, &mut image),
        None => render_plain(world, opts, region, &mut image),
    };
    (image, stats)
}

fn to_pixel(c: TraceColour) -> Pixel {
    Pixel::new(c.rgb.r as f32, c.rgb.g as f32, c.rgb.b as f32, c.t as f32)
}

fn sample(tr: &mut Tracer, x: f64, y: f64, alpha: bool) -> TraceColour {
    match tr.world.camera.ray(x + 0.5, y + 0.5) {
        Some(ray) => tr.primary(&ray, alpha),
        // No ray for this position: black and fully transparent, as POV-Ray leaves it.
        None => TraceColour {
            rgb: crate::colour::Rgb::BLACK,
            t: 1.0,
        },
    }
}

fn render_plain(world: &World, opts: &RenderOptions, r: Region, image: &mut Image) -> Stats {
    let progress = Counter::new(opts.progress.as_ref(), u64::from(r.y1 - r.y0));
    let (rows, mut total) = share_units(world, (r.y1 - r.y0) as usize, |tr, i| {
        let y = r.y0 + i as u32;
        let row: Vec<Pixel> = (r.x0..r.x1)
            .map(|x| to_pixel(sample(tr, x as f64, y as f64, opts.output_alpha)))
            .collect();
        progress.tick();
        row
    });
    for (y, row) in (r.y0..).zip(rows) {
        total.pixels += row.len() as u64;
        image.row_mut(y)[r.x0 as usize..r.x1 as usize].copy_from_slice(&row);
    }
    total
}

/// Runs `work` on units `0..count` on every thread of the current pool, each thread with
/// its own tracer, and returns the results in unit order with the summed statistics.
/// Threads take the next unit from a shared counter as they finish one, so they all stay
/// busy until the last units: rayon's adaptive splitting of a range can leave a thread
/// alone with a long unsplittable stretch of rows (on glass.pov one of two threads
/// idled for half the render). A unit's result does not depend on which thread traced
/// it, so the image does not depend on the thread count or the scheduling.
fn share_units<'w, T: Send>(
    world: &'w World,
    count: usize,
    work: impl Fn(&mut Tracer<'w>, usize) -> T + Sync,
) -> (Vec<T>, Stats) {
    let next = AtomicUsize::new(0);
    let per_thread = rayon::broadcast(|_| {
        let mut tr = Tracer::new(world);
        let mut done = Vec::new();
        loop {
            let unit = next.fetch_add(1, Ordering::Relaxed);
            if unit >= count {
                break;
            }
            done.push((unit, work(&mut tr, unit)));
        }
        (done, tr.stats)
    });
    let mut slots: Vec<Option<T>> = std::iter::repeat_with(|| None).take(count).collect();
    let mut total = Stats::default();
    for (done, stats) in per_thread {
        total += &stats;
        for (unit, result) in done {
            slots[unit] = Some(result);
        }
    }
    (slots.into_iter().flatten().collect(), total)
}

/// A colour with transmit, as AA averages it.
#[derive(Clone, Copy, Debug, Default)]
struct Sample {
    rgb: Rgb,
    t: f64,
}

impl Sample {
    fn of(c: TraceColour) -> Sample {
        Sample { rgb: c.rgb, t: c.t }
    }
    /// Σ|Δ| over r, g, b and transmit after the AA gamma encoding: working gamma decoded
    /// first, then encoded with `Antialias_Gamma`, together the power `exponent`.
    fn distance(&self, o: &Sample, exponent: f64) -> f64 {
        let e = |v: f64| v.max(0.0).powf(exponent);
        (e(self.rgb.r) - e(o.rgb.r)).abs()
            + (e(self.rgb.g) - e(o.rgb.g)).abs()
            + (e(self.rgb.b) - e(o.rgb.b)).abs()
            + (e(self.t) - e(o.t)).abs()
    }
}

struct AaParams {
    threshold: f64,
    /// See [`Sample::distance`].
    exponent: f64,
    depth: u32,
    jitter: f64,
    alpha: bool,
}

fn render_aa(
    world: &World,
    opts: &RenderOptions,
    r: Region,
    threshold: f64,
    image: &mut Image,
) -> Stats {
    let depth = opts.aa_depth.clamp(1, 9);
    let p = AaParams {
        threshold: threshold.clamp(0.0, 1.0),
        exponent: aa_exponent(world.settings.working_gamma, opts.aa_gamma),
        depth,
        jitter: if opts.jitter {
            opts.jitter_amount.clamp(0.0, 1.0) / depth as f64
        } else {
            0.0
        },
        alpha: opts.output_alpha,
    };
    let m2 = adaptive::M2Params {
        threshold: p.threshold,
        exponent: p.exponent,
        depth,
        jitter: if opts.jitter {
            opts.jitter_amount.clamp(0.0, 1.0) / ((1u32 << depth) + 1) as f64
        } else {
            0.0
        },
        alpha: p.alpha,
    };
    let trace_block = |tr: &mut Tracer, b: Region| match opts.aa_method {
        2 => adaptive::m2_block(tr, b, &m2),
        _ => aa_block(tr, b, &p),
    };
    let blocks = grid_blocks(r, opts.width, opts.height);
    let progress = Counter::new(opts.progress.as_ref(), blocks.len() as u64);
    let (done, mut total) = share_units(world, blocks.len(), |tr, i| {
        let px = trace_block(tr, blocks[i]);
        progress.tick();
        px
    });
    for (&b, px) in blocks.iter().zip(done) {
        let bw = (b.x1 - b.x0) as usize;
        for (j, y) in (b.y0..b.y1).enumerate() {
            for (i, x) in (b.x0..b.x1).enumerate() {
                if !r.contains(x, y) {
                    continue;
                }
                let s = px[j * bw + i];
                total.pixels += 1;
                image.set(x, y, to_pixel(TraceColour { rgb: s.rgb, t: s.t }));
            }
        }
    }
    total
}

/// The power that takes a working-space value to `Antialias_Gamma` space; a gamma of 0 or
/// less leaves the AA comparison in linear light, as POV-Ray does.
fn aa_exponent(working_gamma: f64, aa_gamma: f64) -> f64 {
    if aa_gamma > 0.0 {
        working_gamma / aa_gamma
    } else {
        working_gamma
    }
}

/// The render blocks that touch `r`. Blocks sit on the image's 32-pixel grid, not the
/// region's, and are traced whole: a pixel's AA decision depends on its left and upper
/// neighbours inside the block, so only whole grid blocks make a region render
/// byte-identical to the same pixels of a full render.
fn grid_blocks(r: Region, width: u32, height: u32) -> Vec<Region> {
    let mut blocks = Vec::new();
    let mut by = r.y0 / BLOCK * BLOCK;
    while by < r.y1 {
        let mut bx = r.x0 / BLOCK * BLOCK;
        while bx < r.x1 {
            blocks.push(Region {
                x0: bx,
                x1: (bx + BLOCK).min(width),
                y0: by,
                y1: (by + BLOCK).min(height),
            });
            bx += BLOCK;
        }
        by += BLOCK;
    }
    blocks
}

/// NonAdaptiveSupersamplingM1 for one block: the row above and the column left of the
/// block are sampled but never supersampled; each pixel is compared with its (possibly
/// already supersampled) left and upper neighbours.
fn aa_block(tr: &mut Tracer, b: Region, p: &AaParams) -> Vec<Sample> {
    let (bw, bh) = ((b.x1 - b.x0) as usize + 1, (b.y1 - b.y0) as usize + 1);
    // Grid with one extra row (top) and column (left) of border samples.
    let mut px = vec![Sample::default(); bw * bh];
    let mut done = vec![false; bw * bh];
    let at = |i: usize, j: usize| j * bw + i;
    for i in 0..bw {
        let x = b.x0 as f64 - 1.0 + i as f64;
        px[at(i, 0)] = Sample::of(sample(tr, x, b.y0 as f64 - 1.0, p.alpha));
        done[at(i, 0)] = true;
    }
    for j in 1..bh {
        let y = (b.y0 as usize + j - 1) as f64;
        px[at(0, j)] = Sample::of(sample(tr, b.x0 as f64 - 1.0, y, p.alpha));
        done[at(0, j)] = true;
        for i in 1..bw {
            let x = (b.x0 as usize + i - 1) as f64;
            px[at(i, j)] = Sample::of(sample(tr, x, y, p.alpha));
            let (l, t, c) = (at(i - 1, j), at(i, j - 1), at(i, j));
            let left_diff = px[l].distance(&px[c], p.exponent) >= p.threshold;
            let top_diff = px[t].distance(&px[c], p.exponent) >= p.threshold;
            if left_diff && !done[l] {
                px[l] = supersample(tr, x - 1.0, y, px[l], p);
                done[l] = true;
            }
            if top_diff && !done[t] {
                px[t] = supersample(tr, x, y - 1.0, px[t], p);
                done[t] = true;
            }
            if left_diff || top_diff {
                px[c] = supersample(tr, x, y, px[c], p);
                done[c] = true;
            }
        }
    }
    let mut out = Vec::with_capacity((bw - 1) * (bh - 1));
    for j in 1..bh {
        out.extend_from_slice(&px[at(1, j)..at(bw, j)]);
    }
    out
}

/// SupersampleOnePixel: an n×n grid around the pixel centre, jittered, averaged with the
/// centre sample already taken.
fn supersample(tr: &mut Tracer, x: f64, y: f64, centre: Sample, p: &AaParams) -> Sample {
    let n = p.depth;
    let step = 1.0 / n as f64;
    let mut acc = centre;
    for sy in 0..n {
        for sx in 0..n {
            let ox = -0.5 + (sx as f64 + 0.5) * step;
            let oy = -0.5 + (sy as f64 + 0.5) * step;
            let (jx, jy) = if p.jitter > 0.0 {
                crate::jitter::jitter2d(x + ox, y + oy)
            } else {
                (0.0, 0.0)
            };
            let s = sample(tr, x + ox + jx * p.jitter, y + oy + jy * p.jitter, p.alpha);
            acc.rgb += s.rgb;
            acc.t += s.t;
            tr.stats.aa_samples += 1;
        }
    }
    let k = 1.0 / (n * n + 1) as f64;
    Sample {
        rgb: acc.rgb * k,
        t: acc.t * k,
    }
}
