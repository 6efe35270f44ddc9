//! `text { ttf "font" "string" thickness, offset }`: each character's TrueType outline
//! extruded from z = 0 to z = thickness, laid out as POV-Ray 3.7 lays it out (the first
//! glyph's left edge at the origin, then advance widths, the `kern` table and the
//! offset vector). A ray meets the front and back faces where the point is inside the
//! outline (an even-odd crossing count, as POV-Ray tests it) and the walls where its
//! projection crosses a line or quadratic spline of a contour.

use super::LocalHits;
use crate::math::{Aabb, Ray, Vec3};
use std::path::{Path, PathBuf};
use ttf_parser::{Face, GlyphId, OutlineBuilder};

const TOLERANCE: f64 = 1e-6;
const EPSILON: f64 = 1e-10;
const COEFF_LIMIT: f64 = 1e-20;

type P2 = [f64; 2];

/// One piece of a closed contour, in em units.
#[derive(Clone, Copy, Debug)]
enum Segment {
    Line(P2, P2),
    /// Start, control point, end.
    Quad(P2, P2, P2),
}

#[derive(Clone, Debug)]
struct Glyph {
    segments: Vec<Segment>,
    /// Where the glyph's origin is placed in the string.
    offset: P2,
}

#[derive(Clone, Debug)]
pub struct Text {
    glyphs: Vec<Glyph>,
    depth: f64,
    bounds: Aabb,
}

/// Collects an outline as segments scaled to em units.
struct Collect {
    scale: f64,
    start: P2,
    at: P2,
    out: Vec<Segment>,
}

impl Collect {
    fn p(&self, x: f32, y: f32) -> P2 {
        [x as f64 * self.scale, y as f64 * self.scale]
    }
}

impl OutlineBuilder for Collect {
    fn move_to(&mut self, x: f32, y: f32) {
        self.start = self.p(x, y);
        self.at = self.start;
    }
    fn line_to(&mut self, x: f32, y: f32) {
        let p = self.p(x, y);
        self.out.push(Segment::Line(self.at, p));
        self.at = p;
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let (c, p) = (self.p(x1, y1), self.p(x, y));
        self.out.push(Segment::Quad(self.at, c, p));
        self.at = p;
    }
    fn curve_to(&mut self, _: f32, _: f32, _: f32, _: f32, x: f32, y: f32) {
        // TrueType outlines have no cubics; a CFF font's are approximated by chords.
        self.line_to(x, y);
    }
    fn close(&mut self) {
        if self.at != self.start {
            self.out.push(Segment::Line(self.at, self.start));
        }
        self.at = self.start;
    }
}

/// Finds `name` as POV-Ray finds a font: as given, then in each library path, and then
/// the same again with `.ttf` and `.TTF` appended (its font extensions).
pub fn find_font(name: &str, library: &[PathBuf]) -> Option<PathBuf> {
    let given = Path::new(name);
    let dirs = || library.iter().filter(|_| given.is_relative());
    ["", ".ttf", ".TTF"]
        .into_iter()
        .map(|ext| format!("{name}{ext}"))
        .flat_map(|file| {
            std::iter::once(PathBuf::from(&file)).chain(dirs().map(move |d| d.join(&file)))
        })
        .find(|p| p.is_file())
}

/// The file of POV-Ray's built-in font `internal N`. POV-Ray compiles these four fonts
/// into its binary; the same files ship in its include folder, where we read them.
fn internal_font_file(id: i64) -> &'static str {
    match id {
        1 => "timrom.ttf",
        2 => "cyrvetic.ttf",
        3 => "crystal.ttf",
        // POV-Ray falls back to its logo font for any other number.
        _ => "povlogo.ttf",
    }
}

impl Text {
    /// Reads the font and lays out the string; the message says why it cannot.
    pub fn load(t: &lang::ast::Text, library: &[PathBuf]) -> Result<Text, String> {
        let name = match &t.font {
            Some(name) => name.as_str(),
            None => internal_font_file(t.internal_font.unwrap_or(0)),
        };
        let path =
            find_font(name, library).ok_or_else(|| format!("Cannot open font file '{name}'."))?;
        let data =
            std::fs::read(&path).map_err(|e| format!("Cannot read font file '{name}': {e}"))?;
        let face =
            Face::parse(&data, 0).map_err(|e| format!("Invalid TrueType font '{name}': {e}"))?;
        Ok(Text::layout(&face, &t.string, t.thickness, t.offset))
    }

    fn layout(face: &Face, string: &str, depth: f64, offset: Vec3) -> Text {
        let upem = face.units_per_em() as f64;
        let unit = 1.0 / upem;
        let mut glyphs = Vec::new();
        let mut bounds = Aabb::EMPTY;
        let mut total = [0.0, 0.0];
        let mut last = GlyphId(0);
        let kern = kern_tables(face);
        for (i, ch) in string.chars().enumerate() {
            let id = glyph_index(face, ch);
            let mut collect = Collect {
                scale: unit,
                start: [0.0; 2],
                at: [0.0; 2],
                out: Vec::new(),
            };
            let bbox = face.outline_glyph(id, &mut collect);
            let (x_min, y_min, x_max, y_max) = bbox.map_or((0.0, 0.0, 0.0, 0.0), |b| {
                (
                    b.x_min as f64,
                    b.y_min as f64,
                    b.x_max as f64,
                    b.y_max as f64,
                )
            });
            let advance = face.glyph_hor_advance(id).unwrap_or(0) as f64;
            let lsb = face.glyph_hor_side_bearing(id).unwrap_or(0) as f64;
            let place = if i == 0 {
                let place = [-x_min * unit, 0.0];
                total[0] = (advance - lsb) * unit;
                place
            } else {
                let (kx, ky) = kerning(&kern, upem, last, id);
                let place = [total[0] + (lsb - x_min + kx) * unit, total[1] + ky * unit];
                total[0] += (advance + kx) * unit;
                place
            };
            total[0] += offset.x;
            total[1] += offset.y;
            last = id;
            let lo = Vec3::new(x_min * unit + place[0], y_min * unit + place[1], -TOLERANCE);
            let hi = Vec3::new(
                x_max * unit + place[0],
                y_max * unit + place[1],
                depth + TOLERANCE,
            );
            bounds = bounds.union(&Aabb::new(lo, hi));
            glyphs.push(Glyph {
                segments: collect.out,
                offset: place,
            });
        }
        Text {
            glyphs,
            depth,
            bounds,
        }
    }

    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        for g in &self.glyphs {
            let p = ray.origin - Vec3::new(g.offset[0], g.offset[1], 0.0);
            self.glyph_hits(g, p, ray.dir, out);
        }
    }

    fn glyph_hits(&self, g: &Glyph, p: Vec3, d: Vec3, out: &mut LocalHits) {
        let keep = |t: f64, out: &LocalHits| t / out.per_world > TOLERANCE;
        if d.z.abs() >= EPSILON {
            let t0 = -p.z / d.z;
            for (t, nz) in [(t0, -1.0), (t0 + self.depth / d.z, 1.0)] {
                if t > 0.0 && keep(t, out) && inside_glyph(p.x + t * d.x, p.y + t * d.y, g) {
                    out.push(t, Vec3::new(0.0, 0.0, nz));
                }
            }
        }
        if d.x.abs() < EPSILON && d.y.abs() < EPSILON {
            return;
        }
        let by_x = d.x.abs() >= EPSILON;
        let (a, b, c) = (d.y, -d.x, p.y * d.x - p.x * d.y);
        let wall = |t: f64, n: Vec3, out: &mut LocalHits| {
            let z = p.z + t * d.z;
            if z >= 0.0 && z <= self.depth && keep(t, out) {
                out.push(t, n);
            }
        };
        let along = |x: f64, y: f64| {
            if by_x {
                (x - p.x) / d.x
            } else {
                (y - p.y) / d.y
            }
        };
        for s in &g.segments {
            match *s {
                Segment::Line(s0, s1) => {
                    let (d0, d1) = (s1[0] - s0[0], s1[1] - s0[1]);
                    let den = d1 * d.x - d0 * d.y;
                    if den.abs() < EPSILON {
                        continue;
                    }
                    let u = (d.x * (p.y - s0[1]) - d.y * (p.x - s0[0])) / den;
                    if (0.0..=1.0).contains(&u) {
                        let t = along(s0[0] + u * d0, s0[1] + u * d1);
                        wall(t, Vec3::new(d1, -d0, 0.0), out);
                    }
                }
                Segment::Quad(s0, s1, s2) => {
                    let (xt, yt) = (
                        quad_coeffs(s0[0], s1[0], s2[0]),
                        quad_coeffs(s0[1], s1[1], s2[1]),
                    );
                    let coeffs = [
                        a * xt[0] + b * yt[0],
                        a * xt[1] + b * yt[1],
                        a * xt[2] + b * yt[2] + c,
                    ];
                    let mut roots = [0.0; 2];
                    let n = solve_quad(coeffs, &mut roots);
                    for &u in &roots[..n] {
                        let x = (u * xt[0] + xt[1]) * u + xt[2];
                        let y = (u * yt[0] + yt[1]) * u + yt[2];
                        let n = Vec3::new(2.0 * yt[0] * u + yt[1], -2.0 * xt[0] * u - xt[1], 0.0);
                        wall(along(x, y), n, out);
                    }
                }
            }
        }
    }

    pub fn inside(&self, p: Vec3) -> bool {
        p.z >= 0.0
            && p.z <= self.depth
            && self
                .glyphs
                .iter()
                .any(|g| inside_glyph(p.x - g.offset[0], p.y - g.offset[1], g))
    }

    pub fn bounds(&self) -> Aabb {
        self.bounds
    }
}

/// The glyph for `ch` from the first character map of POV-Ray's preference for ASCII
/// strings (Macintosh Roman, then Windows Unicode, Unicode, Windows symbol): fonts may
/// map a character to different (duplicate) glyphs in each, which changes kerning.
fn glyph_index(face: &Face, ch: char) -> GlyphId {
    use ttf_parser::PlatformId::{Macintosh, Unicode, Windows};
    let Some(cmap) = face.tables().cmap else {
        return GlyphId(0);
    };
    let order = [(Macintosh, 0), (Windows, 1), (Unicode, 3), (Windows, 0)];
    order
        .iter()
        .find_map(|&(platform, encoding)| {
            cmap.subtables
                .into_iter()
                .find(|t| t.platform_id == platform && t.encoding_id == encoding)
        })
        .and_then(|t| t.glyph_index(ch as u32))
        .unwrap_or(GlyphId(0))
}

/// A `kern` subtable of format 0: its coverage bits and pairs in file order.
struct KernTable {
    coverage: u16,
    pairs: Vec<(u16, u16, i16)>,
}

/// The font's format-0 kerning subtables, read from the raw table.
fn kern_tables(face: &Face) -> Vec<KernTable> {
    let raw = face.raw_face().table(ttf_parser::Tag::from_bytes(b"kern"));
    let Some(d) = raw else {
        return Vec::new();
    };
    let u16_at = |i: usize| d.get(i..i + 2).map(|b| u16::from_be_bytes([b[0], b[1]]));
    let mut tables = Vec::new();
    let count = u16_at(2).unwrap_or(0);
    let mut at = 4;
    for _ in 0..count {
        let (Some(len), Some(coverage), Some(n)) = (u16_at(at + 2), u16_at(at + 4), u16_at(at + 6))
        else {
            break;
        };
        if coverage >> 8 == 0 {
            let pairs = (0..n as usize)
                .map_while(|k| {
                    let p = at + 14 + 6 * k;
                    Some((u16_at(p)?, u16_at(p + 2)?, u16_at(p + 4)? as i16))
                })
                .collect();
            tables.push(KernTable { coverage, pairs });
        }
        at += (len as usize).max(6);
    }
    tables
}

/// The kerning POV-Ray applies between glyphs `left` and `right`, in font units. It
/// scans each subtable's pairs in file order and gives up at the first pair whose left
/// glyph is past `left` (so it misses pairs of unsorted tables), and takes every
/// subtable's coverage from the first one.
fn kerning(tables: &[KernTable], upem: f64, left: GlyphId, right: GlyphId) -> (f64, f64) {
    const HORIZONTAL: u16 = 1;
    const MINIMUM: u16 = 2;
    const CROSS_STREAM: u16 = 4;
    const OVERRIDE: u16 = 8;
    let Some(first) = tables.first() else {
        return (0.0, 0.0);
    };
    let cov = first.coverage;
    let (mut x, mut y, mut min_x, mut min_y) = (0.0, 0.0, -upem, -upem);
    for t in tables.iter().filter(|_| cov & HORIZONTAL != 0) {
        for &(l, r, v) in &t.pairs {
            if l == left.0 && r == right.0 {
                let v = v as f64;
                let cross = cov & CROSS_STREAM != 0;
                if cov & MINIMUM != 0 {
                    *(if cross { &mut min_y } else { &mut min_x }) = v;
                } else {
                    let k = if cross { &mut y } else { &mut x };
                    if cross && v == -32768.0 {
                        *k = 0.0;
                    } else if cov & OVERRIDE != 0 {
                        *k = v;
                    } else {
                        *k += v;
                    }
                }
                break;
            }
            if l > left.0 {
                break;
            }
        }
    }
    (f64::max(x, min_x), f64::max(y, min_y))
}

/// `[s², s, 1]` coefficients of the quadratic Bézier through `p0`, `p1`, `p2`.
fn quad_coeffs(p0: f64, p1: f64, p2: f64) -> [f64; 3] {
    [p0 - 2.0 * p1 + p2, 2.0 * (p1 - p0), p0]
}

/// The roots in [0, 1] of `c[0] s² + c[1] s + c[2]`, POV-Ray's way (a tangent root,
/// with a discriminant below EPSILON, does not count).
fn solve_quad(c: [f64; 3], out: &mut [f64; 2]) -> usize {
    let (a, b, k) = (c[0], -c[1], c[2]);
    let ok = |q: f64| (0.0..=1.0).contains(&q);
    if a.abs() < COEFF_LIMIT {
        if b.abs() < COEFF_LIMIT {
            return 0;
        }
        let q = k / b;
        out[0] = q;
        return ok(q) as usize;
    }
    let d = b * b - 4.0 * a * k;
    if d < EPSILON {
        return 0;
    }
    let d = d.sqrt();
    let mut n = 0;
    for q in [(b + d) / (2.0 * a), (b - d) / (2.0 * a)] {
        if ok(q) {
            out[n] = q;
            n += 1;
        }
    }
    n
}

/// The even-odd crossing test along +x from `(x, y)`.
fn inside_glyph(x: f64, y: f64, g: &Glyph) -> bool {
    let mut crossings = 0u32;
    for s in &g.segments {
        crossings += match *s {
            Segment::Line(p0, p1) => line_crossing(x, y, p0, p1),
            Segment::Quad(p0, p1, p2) => curve_crossings(x, y, p0, p1, p2),
        };
    }
    crossings & 1 == 1
}

fn line_crossing(x: f64, y: f64, [x0, y0]: P2, [x1, y1]: P2) -> u32 {
    if y0 == y1 || (y0 < y) == (y1 < y) {
        return 0;
    }
    let (r0, r1) = (x0 > x, x1 > x);
    if r0 && r1 {
        return 1;
    }
    if !r0 && !r1 {
        return 0;
    }
    let m = (y1 - y0) / (x1 - x0);
    let b = (y1 - y) - m * (x1 - x);
    (b / m < EPSILON) as u32
}

fn curve_crossings(x: f64, y: f64, p0: P2, p1: P2, p2: P2) -> u32 {
    let (y0, y1, y2) = (p0[1], p1[1], p2[1]);
    if (y0 < y && y1 < y && y2 < y) || (y0 > y && y1 > y && y2 > y) {
        return 0;
    }
    let yt = quad_coeffs(y0, y1, y2);
    let mut roots = [0.0; 2];
    let n = solve_quad([yt[0], yt[1], yt[2] - y], &mut roots);
    // A root at an end only counts where y is really within the curve's span there.
    let valid = roots[..n].iter().copied().filter(|&u| {
        if u <= EPSILON {
            !((y <= y0 && y < y1) || (y >= y0 && y > y1))
        } else if u >= 1.0 - EPSILON {
            !((y < y2 && y < y1) || (y > y2 && y > y1))
        } else {
            true
        }
    });
    let xt = quad_coeffs(p0[0], p1[0], p2[0]);
    valid
        .filter(|&u| (xt[0] * u + xt[1]) * u + xt[2] > x)
        .count() as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    const FONT: &str = "/usr/share/povray-3.7/include/timrom.ttf";

    fn text(s: &str) -> Option<Text> {
        let data = std::fs::read(FONT).ok()?;
        let face = Face::parse(&data, 0).ok()?;
        Some(Text::layout(&face, s, 0.5, Vec3::ZERO))
    }

    #[test]
    fn a_square_contour_is_inside_only_within() {
        let g = Glyph {
            segments: vec![
                Segment::Line([0.0, 0.0], [1.0, 0.0]),
                Segment::Line([1.0, 0.0], [1.0, 1.0]),
                Segment::Quad([1.0, 1.0], [0.5, 1.5], [0.0, 1.0]),
                Segment::Line([0.0, 1.0], [0.0, 0.0]),
            ],
            offset: [0.0; 2],
        };
        assert!(inside_glyph(0.5, 0.5, &g) && inside_glyph(0.5, 1.2, &g));
        assert!(!inside_glyph(1.5, 0.5, &g) && !inside_glyph(0.5, 1.3, &g));
        let t = Text {
            glyphs: vec![g],
            depth: 0.5,
            bounds: Aabb::INFINITE,
        };
        let mut out = LocalHits::default();
        t.intersect(&Ray::new(Vec3::new(0.5, 0.5, -2.0), Vec3::Z), &mut out);
        assert_eq!(out.len, 2);
        assert_eq!((out.t[0], out.t[1]), (2.0, 2.5));
        let mut out = LocalHits::default();
        t.intersect(&Ray::new(Vec3::new(-2.0, 0.5, 0.25), Vec3::X), &mut out);
        assert_eq!(out.len, 2, "{:?}", &out.t[..out.len]);
        assert!(t.inside(Vec3::new(0.5, 0.5, 0.25)) && !t.inside(Vec3::new(0.5, 0.5, 0.6)));
    }

    #[test]
    fn a_string_starts_at_the_origin_and_advances() {
        let Some(t) = text("Hi") else {
            return; // POV-Ray's fonts are not installed here.
        };
        assert_eq!(t.glyphs.len(), 2);
        assert!(t.bounds.min.x.abs() < 1e-9, "{:?}", t.bounds);
        assert!(t.glyphs[1].offset[0] > 0.5);
        let mut out = LocalHits::default();
        // Through the left stem of the H.
        t.intersect(&Ray::new(Vec3::new(0.1, 0.3, -1.0), Vec3::Z), &mut out);
        assert_eq!(out.len, 2, "{:?}", &out.t[..out.len]);
    }
}
