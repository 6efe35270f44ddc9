//! Looking images up at pattern-space points (imageutil.cpp): the planar, spherical,
//! cylindrical and torus projections, `once`, repeat and offset, the four interpolations,
//! and what `image_map` (a colour), `image_pattern` (a value) and `bump_map` (a normal)
//! make of the pixel found. Lookups allocate nothing.

use crate::image::{self, Image, Rgbft};
use crate::math::Vec3;
use lang::ast::{Colour, ImageMap, ImageUse};
use std::f64::consts::PI;
use std::sync::Arc;

const EPSILON: f64 = 1e-10;

/// An image with its mapping, ready for lookups.
#[derive(Clone, Debug)]
pub struct ImageLookup {
    image: Arc<Image>,
    /// The palette after `filter` / `transmit` edits, when there were some.
    palette: Option<Vec<Rgbft>>,
    map_type: u32,
    interpolate: u32,
    once: bool,
    usage: ImageUse,
    /// Repeat-scaled width and height (POV-Ray's `width`, `height`).
    width: f64,
    height: f64,
    iwidth: f64,
    iheight: f64,
    /// Offset in pixels, as POV-Ray stores it (negated).
    offset: [f64; 2],
    all_filter: f32,
    all_transmit: f32,
}

/// A pixel colour with its palette index (−1 without one), as `image_colour_at` gives.
struct Sample {
    c: [f64; 5],
    index: i32,
}

impl ImageLookup {
    /// Loads (or shares) the image of `m`, sampling a `function` image in `ctx`. Palette
    /// edits on an image without a palette add a warning to `warnings`, as POV-Ray
    /// refuses them.
    pub fn new(
        m: &ImageMap,
        ctx: &lang::function::Context,
        warnings: &mut Vec<String>,
    ) -> Result<ImageLookup, String> {
        let image = image::load_in(&m.source, ctx)?;
        let per_index = m.palette_edits.iter().any(|e| e.index.is_some());
        let palette = match image.palette() {
            Some(p) if !m.palette_edits.is_empty() => {
                Some(image::edited_palette(p, &m.palette_edits))
            }
            None if per_index => {
                warnings.push("filter or transmit by index needs a color-mapped image".into());
                None
            }
            _ => None,
        };
        let last_all = |transmit: bool| {
            m.palette_edits
                .iter()
                .rev()
                .find(|e| e.index.is_none() && e.transmit == transmit)
                .map_or(0.0, |e| e.value as f32)
        };
        let (iw, ih) = (image.width as f64, image.height as f64);
        Ok(ImageLookup {
            palette,
            map_type: m.map_type,
            interpolate: m.interpolate,
            once: m.once,
            usage: m.usage,
            width: f64::from((iw * m.repeat[0]) as f32),
            height: f64::from((ih * m.repeat[1]) as f32),
            iwidth: iw,
            iheight: ih,
            offset: [m.offset[0] * -iw, m.offset[1] * -ih],
            all_filter: last_all(false),
            all_transmit: last_all(true),
            image,
        })
    }

    /// Whether every colour the image_map gives is opaque.
    pub fn is_opaque(&self) -> bool {
        let clear = |c: &Rgbft| c[3] != 0.0 || c[4] != 0.0;
        let palette = self.palette.as_deref().or(self.image.palette());
        !self.once
            && !self.image.alpha
            && self.all_filter == 0.0
            && self.all_transmit == 0.0
            && !palette.is_some_and(|p| p.iter().any(clear))
    }

    /// `image_map`: the colour at `p`, clear white off the image.
    pub fn colour(&self, p: Vec3) -> Colour {
        let Some((x, y)) = self.map_pos(p) else {
            return Colour::rgbft(1.0, 1.0, 1.0, 0.0, 1.0);
        };
        let mut c = self.sample(x, y).c;
        if self.image.premultiplied {
            // The caller wants straight colours.
            let alpha = 1.0 - c[4];
            if alpha as f32 > EPSILON as f32 {
                c.iter_mut().take(3).for_each(|v| *v /= alpha);
            }
        }
        Colour::from_array(c)
    }

    /// `image_pattern`: grey (or alpha) value in [0, 1]; 0 off the image.
    pub fn value(&self, p: Vec3) -> f64 {
        let Some((x, y)) = self.map_pos(p) else {
            return 0.0;
        };
        let s = self.sample(x, y);
        let v = if self.usage == ImageUse::Alpha {
            if self.image.alpha {
                s.c[4]
            } else {
                s.c[0]
            }
        } else {
            grey(&s.c)
        };
        v.clamp(0.0, 1.0)
    }

    /// `material_map`: which of `count` textures the image picks at `p` (imageutil.cpp
    /// `material_map`): the pixel's palette index, or its red × 255 without a palette;
    /// the first texture off a `once` image.
    pub fn material(&self, p: Vec3, count: usize) -> usize {
        let Some((x, y)) = self.map_pos(p) else {
            return 0;
        };
        // As POV-Ray takes it: premultiplied colours stay so.
        let s = self.sample(x, y);
        let number = if s.index == -1 {
            (s.c[0] * 255.0) as i64
        } else {
            i64::from(s.index)
        };
        material_number(number, count)
    }

    /// `bump_map`: the normal `n` tilted by the slope of the image around `p`.
    pub fn bump(&self, p: Vec3, n: Vec3, amount: f64) -> Vec3 {
        let Some((mut x, mut y)) = self.map_pos(p) else {
            return n;
        };
        let s1 = self.sample(x, y);
        x = rewrap(x - 1.0, self.iwidth);
        y = rewrap(y + 1.0, self.iheight);
        let s2 = self.sample(x, y);
        x = rewrap(x + 2.0, self.iwidth);
        let s3 = self.sample(x, y);
        let by_index =
            self.usage == ImageUse::Index && [&s1, &s2, &s3].iter().all(|s| s.index >= 0);
        let h = |s: &Sample| {
            amount
                * if by_index {
                    f64::from(s.index)
                } else {
                    grey(&s.c)
                }
        };
        let p1 = Vec3::new(0.0, h(&s1), 0.0);
        let p2 = Vec3::new(-1.0, h(&s2), 1.0);
        let p3 = Vec3::new(1.0, h(&s3), 1.0);
        let bump = (p3 - p2).cross(p1 - p2).normalize();
        let (mut yp, mut xp) = (n, n.cross(Vec3::Y));
        let mut len = xp.length();
        if len < EPSILON {
            yp = if (n.y - 1.0).abs() < EPSILON {
                Vec3::Y
            } else {
                -Vec3::Y
            };
            xp = Vec3::X;
            len = 1.0;
        }
        xp = xp * (1.0 / len);
        let zp = xp.cross(yp).normalize();
        xp * bump.x + yp * bump.y - zp * bump.z
    }

    /// `map_pos`: image coordinates of `p`, `None` off the image.
    fn map_pos(&self, p: Vec3) -> Option<(f64, f64)> {
        let (u, v) = match self.map_type {
            1 => self.spherical(p)?,
            2 => self.cylindrical(p)?,
            5 => self.torus(p)?,
            _ => self.planar(p)?,
        };
        let x = u + self.offset[0] + EPSILON;
        let y = v + self.offset[1] + EPSILON;
        if self.once && (x >= self.iwidth || y >= self.iheight || x < 0.0 || y < 0.0) {
            return None;
        }
        Some((wrap(x, self.iwidth), wrap(-y, self.iheight)))
    }

    /// The default orientation <1, −1, 0>: x along the width, y up the height.
    fn planar(&self, p: Vec3) -> Option<(f64, f64)> {
        if self.once && (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0) {
            return None;
        }
        Some((
            (p.x * self.width) % self.width,
            (p.y * self.height) % self.height,
        ))
    }

    fn spherical(&self, p: Vec3) -> Option<(f64, f64)> {
        let len = p.length();
        if len == 0.0 {
            return None;
        }
        let q = p * (1.0 / len);
        let phi = 0.5 + q.y.asin() / PI;
        let theta = angle_around_y(q.x, q.z).unwrap_or(0.0);
        Some((theta * self.width, phi * self.height))
    }

    fn cylindrical(&self, p: Vec3) -> Option<(f64, f64)> {
        if self.once && (p.y < 0.0 || p.y > 1.0) {
            return None;
        }
        let v = (p.y * self.height) % self.height;
        let len = p.length();
        if len == 0.0 {
            return None;
        }
        let theta = angle_around_y(p.x / len, p.z / len)?;
        Some((theta * self.width, v))
    }

    /// A torus of major radius 1 around y.
    fn torus(&self, p: Vec3) -> Option<(f64, f64)> {
        let theta = -angle_around_y(p.x, p.z)?;
        let len = (p.x * p.x + p.z * p.z).sqrt();
        let x = len - 1.0;
        let r = (x * x + p.y * p.y).sqrt();
        let mut phi = (-x / r).acos();
        if p.y > 0.0 {
            phi = 2.0 * PI - phi;
        }
        Some((-theta * self.width, phi / (2.0 * PI) * self.height))
    }

    /// `image_colour_at` without the premultiplication fix-up.
    fn sample(&self, x: f64, y: f64) -> Sample {
        match self.interpolate {
            2 | 4 => self.bilinear(x, y),
            3 => self.bicubic(x, y),
            _ => self.texel(x, y),
        }
    }

    /// `no_interpolation`: the pixel at (x, y), clamped with `once`, else wrapped.
    fn texel(&self, x: f64, y: f64) -> Sample {
        let img = &self.image;
        let (ix, iy) = if self.once {
            let clamp = |v: f64, n: usize| {
                if v < 0.0 {
                    0
                } else {
                    (v as usize).min(n - 1)
                }
            };
            (clamp(x, img.width), clamp(y, img.height))
        } else {
            let w = |v: f64, n: usize| (wrap(v, n as f64) as usize).min(n - 1);
            (w(x, img.width), w(y, img.height))
        };
        match img.index(ix, iy) {
            Some(i) => {
                let c = match &self.palette {
                    Some(p) => p.get(i as usize).copied().unwrap_or([0.0; 5]),
                    None => img.pixel(ix, iy),
                };
                Sample {
                    c: c.map(f64::from),
                    index: i32::from(i),
                }
            }
            None => {
                let mut c = img.pixel(ix, iy);
                c[3] += self.all_filter;
                c[4] += self.all_transmit;
                Sample {
                    c: c.map(f64::from),
                    index: -1,
                }
            }
        }
    }

    /// Bilinear (2) and normalised-distance (4) interpolation of four neighbours.
    fn bilinear(&self, x: f64, y: f64) -> Sample {
        let (x, y) = (x + 0.5, y + 0.5);
        let (ix, iy) = (x.trunc(), y.trunc());
        let (p, q) = (x - ix, y - iy);
        let corners = [
            (ix, iy),
            (ix - 1.0, iy),
            (ix, iy - 1.0),
            (ix - 1.0, iy - 1.0),
        ];
        let factors = if self.interpolate == 2 {
            [p * q, (1.0 - p) * q, p * (1.0 - q), (1.0 - p) * (1.0 - q)]
        } else {
            let sq = |a: f64, b: f64| a * a + b * b;
            let w = [
                1.0 / sq(1.0 - p, 1.0 - q),
                1.0 / sq(p, 1.0 - q),
                1.0 / sq(1.0 - p, q),
                1.0 / sq(p, q),
            ];
            let sum: f64 = w.iter().sum();
            w.map(|v| v / sum)
        };
        self.weighted(corners.iter().zip(factors))
    }

    fn bicubic(&self, x: f64, y: f64) -> Sample {
        let (x, y) = (x + 0.5, y + 0.5);
        let (ix, iy) = (x.trunc(), y.trunc());
        let (fx, fy) = (cubic(x - ix), cubic(y - iy));
        let mut c = [0.0; 5];
        let mut index = 0.0;
        for (i, wx) in fx.iter().enumerate() {
            for (j, wy) in fy.iter().enumerate() {
                let s = self.texel(ix + i as f64 - 2.0, iy + j as f64 - 2.0);
                let f = wx * wy;
                c.iter_mut().zip(s.c).for_each(|(a, b)| *a += b * f);
                index += f64::from(s.index) * f;
            }
        }
        Sample {
            c: c.map(|v| f64::from(v as f32)),
            index: index as i32,
        }
    }

    fn weighted<'a>(&self, parts: impl Iterator<Item = (&'a (f64, f64), f64)>) -> Sample {
        let mut c = [0.0; 5];
        let mut index = 0.0;
        for (&(x, y), f) in parts {
            let s = self.texel(x, y);
            c.iter_mut().zip(s.c).for_each(|(a, b)| *a += b * f);
            index += f64::from(s.index) * f;
        }
        Sample {
            c: c.map(|v| f64::from(v as f32)),
            index: index as i32,
        }
    }
}

/// The texture a material number picks from `count`: numbers above `count` wrap modulo
/// `count`, while `count` itself (and any number the list cannot reach) takes the last
/// texture, as POV-Ray's walk along its texture list stops there; negative ones the first.
fn material_number(number: i64, count: usize) -> usize {
    let n = count.max(1) as i64;
    let number = if number > n { number % n } else { number };
    number.clamp(0, n - 1) as usize
}

/// One step of `bump_map`'s walk to a neighbour pixel, kept on the image.
fn rewrap(v: f64, size: f64) -> f64 {
    if v < 0.0 {
        v + size
    } else if v >= size {
        v - size
    } else {
        v
    }
}

/// POV-Ray's `wrap`: `v` modulo `max`, into [0, max).
fn wrap(v: f64, max: f64) -> f64 {
    let mut r = v % max;
    if r < 0.0 {
        r += max;
    }
    if r >= max {
        r -= max;
    }
    r
}

/// The angle of (x, z) from +x towards +z over [0, 1); `None` at the axis.
fn angle_around_y(x: f64, z: f64) -> Option<f64> {
    let len = (x * x + z * z).sqrt();
    if len == 0.0 {
        return None;
    }
    let theta = if z == 0.0 {
        if x > 0.0 {
            0.0
        } else {
            PI
        }
    } else {
        let t = (x / len).acos();
        if z < 0.0 {
            2.0 * PI - t
        } else {
            t
        }
    };
    Some(theta / (2.0 * PI))
}

/// Catmull-Rom weights of the four samples around fraction `p`.
fn cubic(p: f64) -> [f64; 4] {
    let q = 1.0 - p;
    [
        -0.5 * p * q * q,
        0.5 * q * (q * (3.0 * p + 1.0) + 1.0),
        0.5 * p * (p * (3.0 * q + 1.0) + 1.0),
        -0.5 * q * p * p,
    ]
}

/// POV-Ray's greyscale of a colour.
fn grey(c: &[f64; 5]) -> f64 {
    0.297 * c[0] + 0.589 * c[1] + 0.114 * c[2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::image::Pixels;

    fn lookup(pixels: Vec<Rgbft>, w: usize, interpolate: u32, once: bool) -> ImageLookup {
        let h = pixels.len() / w;
        let image = Arc::new(Image {
            width: w,
            height: h,
            pixels: Pixels::Direct(pixels),
            grey: false,
            max_value: 255,
            alpha: false,
            premultiplied: false,
        });
        ImageLookup {
            palette: None,
            map_type: 0,
            interpolate,
            once,
            usage: ImageUse::Colour,
            width: w as f64,
            height: h as f64,
            iwidth: w as f64,
            iheight: h as f64,
            offset: [0.0; 2],
            all_filter: 0.0,
            all_transmit: 0.0,
            image,
        }
    }

    const BLACK: Rgbft = [0.0; 5];
    const WHITE: Rgbft = [1.0, 1.0, 1.0, 0.0, 0.0];

    #[test]
    fn planar_maps_the_top_row_to_the_top_of_the_unit_square() {
        // 1×2 image: top row white, bottom black.
        let l = lookup(vec![WHITE, BLACK], 1, 0, false);
        assert_eq!(l.colour(Vec3::new(0.5, 0.75, 0.0)).r, 1.0);
        assert_eq!(l.colour(Vec3::new(0.5, 0.25, 0.0)).r, 0.0);
        // Repeats outside the square.
        assert_eq!(l.colour(Vec3::new(3.5, 1.75, 0.0)).r, 1.0);
    }

    #[test]
    fn once_leaves_clear_outside() {
        let l = lookup(vec![WHITE, BLACK], 1, 0, true);
        let c = l.colour(Vec3::new(1.5, 0.5, 0.0));
        assert_eq!((c.r, c.t), (1.0, 1.0));
        assert_eq!(l.value(Vec3::new(-0.5, 0.5, 0.0)), 0.0);
    }

    #[test]
    fn bilinear_blends_neighbours() {
        let l = lookup(vec![BLACK, WHITE], 2, 2, false);
        let mid = l.colour(Vec3::new(0.5, 0.5, 0.0)).r;
        assert!((mid - 0.5).abs() < 1e-6, "{mid}");
        let cubic_weights: f64 = cubic(0.3).iter().sum();
        assert!((cubic_weights - 1.0).abs() < 1e-12);
    }

    #[test]
    fn material_numbers_wrap_as_pov_ray_walks_its_list() {
        let picks: Vec<usize> = [-3, 0, 2, 4, 5, 6, 7, 13]
            .map(|n| material_number(n, 5))
            .into();
        assert_eq!(picks, [0, 0, 2, 4, 4, 1, 2, 3]);
        assert_eq!(material_number(9, 1), 0);
    }

    #[test]
    fn material_map_reads_red_of_an_image_without_palette() {
        // Red 4 and 2 (of 255, with a margin for the truncation) in a 2×1 image: number
        // 4 is the last of four textures, number 2 the third.
        let px = |r: f32| [(r + 0.5) / 255.0, 0.9, 0.9, 0.0, 0.0];
        let l = lookup(vec![px(4.0), px(2.0)], 2, 0, false);
        assert_eq!(l.material(Vec3::new(0.25, 0.5, 0.0), 4), 3);
        assert_eq!(l.material(Vec3::new(0.75, 0.5, 0.0), 4), 2);
        assert_eq!(l.material(Vec3::new(0.25, 0.5, 0.0), 3), 1);
        let once = lookup(vec![px(2.0)], 1, 0, true);
        assert_eq!(once.material(Vec3::new(1.5, 0.5, 0.0), 4), 0);
    }

    #[test]
    fn flat_bump_map_keeps_the_normal() {
        let l = lookup(vec![WHITE; 4], 2, 0, false);
        let n = l.bump(Vec3::new(0.3, 0.3, 0.0), Vec3::Z, 1.0).normalize();
        assert!((n - Vec3::Z).length() < 1e-9, "{n:?}");
    }
}
