//! `height_field` as POV-Ray builds and traces it (hfield.cpp). The grid lives in pixel
//! space: x and z count pixels (z = 0 is the image's bottom row), y is the 16-bit height;
//! the shape's own space is that scaled into [0, 1]. Each cell holds two triangles split
//! along the diagonal from (x+1, z) to (x, z+1). Rays walk a grid of blocks of about √n
//! cells each, and inside a block the cells with a DDA; the bounding box starts at the
//! water level, which is what cuts the surface there. Smooth fields blend vertex normals
//! stored, as POV-Ray stores them, in 16-bit integers.

use super::LocalHits;
use crate::image::Image;
use crate::math::{Aabb, Ray, Vec3};

const EPSILON: f64 = 1e-10;
/// Padding of the bounding box and blocks, in height units.
const OFFSET: f64 = 0.001;
/// Nearest accepted distance.
const TOLERANCE: f64 = 1e-6;
/// The height range: y in [0, 1] of the shape's space is [0, 65536] of the grid.
const Y_SCALE: f64 = 65536.0;

#[derive(Clone, Copy, Debug)]
struct Block {
    xmin: usize,
    xmax: usize,
    zmin: usize,
    zmax: usize,
    ymin: f64,
    ymax: f64,
}

#[derive(Clone, Debug)]
pub struct HeightField {
    /// Grid points per row and per column.
    w: usize,
    h: usize,
    heights: Vec<u16>,
    /// Vertex normals ×32767, truncated, for smooth fields.
    normals: Option<Vec<[i16; 3]>>,
    /// Pixel-space bounding box.
    lo: Vec3,
    hi: Vec3,
    min_y: f64,
    max_y: f64,
    blocks: Vec<Block>,
    blocks_x: usize,
    blocks_z: usize,
    block_w: usize,
    block_d: usize,
}

/// The pixel-space ray for a hit search, with the distance range still open.
struct Walk<'a> {
    o: Vec3,
    d: Vec3,
    mindist: f64,
    maxdist: f64,
    out: &'a mut LocalHits,
}

impl HeightField {
    /// Builds the grid from `img` (rows top first). Needs at least 2 × 2 pixels.
    pub fn new(
        img: &Image,
        smooth: bool,
        water_level: f64,
        hierarchy: bool,
    ) -> Result<Self, String> {
        let (w, h) = (img.width, img.height);
        if w < 2 || h < 2 {
            return Err("height_field image must be at least 2 × 2 pixels".into());
        }
        let mut heights = Vec::with_capacity(w * h);
        for z in 0..h {
            heights.extend((0..w).map(|x| img.height_at(x, h - 1 - z)));
        }
        let min_y = f64::from(*heights.iter().min().unwrap_or(&0));
        let max_y = f64::from(*heights.iter().max().unwrap_or(&0));
        let lo = Vec3::new(0.0, min_y.max(Y_SCALE * water_level) - OFFSET, 0.0);
        let hi = Vec3::new(w as f64 - 1.0, max_y + OFFSET, h as f64 - 1.0);
        let mut hf = HeightField {
            w,
            h,
            heights,
            normals: None,
            lo,
            hi,
            min_y,
            max_y,
            blocks: Vec::new(),
            blocks_x: 1,
            blocks_z: 1,
            block_w: w,
            block_d: h,
        };
        if smooth {
            hf.normals = Some(hf.vertex_normals());
        }
        hf.build_blocks(hierarchy);
        Ok(hf)
    }

    #[inline]
    fn height(&self, x: usize, z: usize) -> f64 {
        f64::from(self.heights[z * self.w + x])
    }

    /// The last cell index along x and z (POV-Ray's `max_x`, `max_z`).
    fn max_cell(&self) -> (usize, usize) {
        (self.w - 2, self.h - 2)
    }

    /// `smooth_height_field`: each vertex's normal is the mean of the unit normals of the
    /// four triangles fanned around it from its grid neighbours.
    fn vertex_normals(&self) -> Vec<[i16; 3]> {
        let (xs, zs) = (self.w as i64 - 1, self.h as i64 - 1);
        let point = |x: i64, z: i64| -> Option<Vec3> {
            let ok = (0..=xs).contains(&x) && (0..=zs).contains(&z);
            ok.then(|| Vec3::new(x as f64, self.height(x as usize, z as usize), z as f64))
        };
        let mut out = Vec::with_capacity(self.w * self.h);
        for i in 0..=zs {
            for j in 0..=xs {
                let fans = [
                    ((j + 1, i), (j, i + 1)),
                    ((j, i + 1), (j - 1, i)),
                    ((j - 1, i), (j, i - 1)),
                    ((j, i - 1), (j + 1, i)),
                ];
                let v0 = point(j, i).unwrap_or(Vec3::ZERO);
                let mut n = Vec3::ZERO;
                for ((x1, z1), (x2, z2)) in fans {
                    if let (Some(v1), Some(v2)) = (point(x1, z1), point(x2, z2)) {
                        let mut nt = unit_or_up((v2 - v0).cross(v1 - v0));
                        if nt.y < 0.0 {
                            nt = -nt;
                        }
                        n += nt;
                    }
                }
                let n = unit_or_up(n);
                out.push([n.x, n.y, n.z].map(|c| (32767.0 * c) as i16));
            }
        }
        out
    }

    /// `build_hfield_blocks`: about √n cells a side, each with its height range.
    fn build_blocks(&mut self, hierarchy: bool) {
        let (mx, mz) = self.max_cell();
        let mut nx = ((mx as f64).sqrt() as usize).max(1);
        let mut nz = ((mz as f64).sqrt() as usize).max(1);
        let wx = ((mx + 2) as f64 / nx as f64).ceil() as usize;
        let wz = ((mz + 2) as f64 / nz as f64).ceil() as usize;
        if nx * wx < mx + 2 {
            nx += 1;
        }
        if nz * wz < mz + 2 {
            nz += 1;
        }
        if !hierarchy || (nx == 1 && nz == 1) {
            self.blocks = vec![Block {
                xmin: 0,
                xmax: mx,
                zmin: 0,
                zmax: mz,
                ymin: self.lo.y,
                ymax: self.hi.y,
            }];
            return;
        }
        let water = self.lo.y + OFFSET;
        for z in 0..nz {
            for x in 0..nx {
                let (xmin, zmin) = (x * wx, z * wz);
                let xmax = ((x + 1) * wx - 1).min(mx);
                let zmax = ((z + 1) * wz - 1).min(mz);
                let (mut ymin, mut ymax) = (f64::INFINITY, f64::NEG_INFINITY);
                for i in xmin..=(xmax + 1).min(self.w - 1) {
                    for j in zmin..=(zmax + 1).min(self.h - 1) {
                        let y = self.height(i, j);
                        ymin = ymin.min(y);
                        ymax = ymax.max(y);
                    }
                }
                self.blocks.push(Block {
                    xmin,
                    xmax,
                    zmin,
                    zmax,
                    ymin: ymin.max(water) - OFFSET,
                    ymax: ymax + OFFSET,
                });
            }
        }
        (self.blocks_x, self.blocks_z) = (nx, nz);
        (self.block_w, self.block_d) = (wx, wz);
    }

    /// Shape-space bounds.
    pub fn bounds(&self) -> Aabb {
        Aabb::new(self.to_unit(self.lo), self.to_unit(self.hi))
    }

    fn scale(&self) -> Vec3 {
        Vec3::new(self.w as f64 - 1.0, Y_SCALE, self.h as f64 - 1.0)
    }

    fn to_pixels(&self, p: Vec3) -> Vec3 {
        let s = self.scale();
        Vec3::new(p.x * s.x, p.y * s.y, p.z * s.z)
    }

    fn to_unit(&self, p: Vec3) -> Vec3 {
        let s = self.scale();
        Vec3::new(p.x / s.x, p.y / s.y, p.z / s.z)
    }

    /// A pixel-space normal in shape space (the inverse transpose of the scaling).
    fn normal_to_unit(&self, n: Vec3) -> Vec3 {
        self.to_pixels(n)
    }

    /// Hits along a shape-space ray (unit direction); distances are along that ray.
    pub fn intersect(&self, ray: &Ray, out: &mut LocalHits) {
        let o = self.to_pixels(ray.origin);
        let d = self.to_pixels(ray.dir);
        let Some((mut t0, t1)) = slab(o, d, self.lo, self.hi) else {
            return;
        };
        if t0 < TOLERANCE {
            t0 = TOLERANCE;
            if t0 > t1 {
                return;
            }
        }
        let start = o + d * t0;
        let mut walk = Walk {
            o,
            d,
            mindist: t0,
            maxdist: t1,
            out,
        };
        self.block_traversal(&mut walk, start);
    }

    /// `block_traversal`: walks the block grid, running the DDA in each block the ray can
    /// reach in height.
    fn block_traversal(&self, r: &mut Walk, start: Vec3) {
        let (dx, dy, dz) = (r.d.x, r.d.y, r.d.z);
        if dx.abs() < EPSILON && dz.abs() < EPSILON {
            let fary = if dy >= 0.0 { Y_SCALE } else { 0.0 };
            let (y1, y2) = (start.y.min(fary), start.y.max(fary));
            self.pixel(r, start.x as usize, start.z as usize, y1, y2);
            return;
        }
        if self.blocks.len() == 1 {
            self.dda(r, start, &self.blocks[0]);
            return;
        }
        let maxdv = if dx > dz { dx } else { dz };
        let (ymin, ymax) = (self.min_y - EPSILON, self.max_y + EPSILON);
        let (dx_zero, dz_zero) = (dx.abs() < EPSILON, dz.abs() < EPSILON);
        let (sx, sz) = (sign(dx), sign(dz));
        let mut x = (start.x / self.block_w as f64) as i64;
        let mut z = (start.z / self.block_d as f64) as i64;
        let (mut near_p, mut neary) = (start, start.y);
        loop {
            let Some(b) = self.blocks.get(z as usize * self.blocks_x + x as usize) else {
                return;
            };
            let k1 = match (dx_zero, sx >= 0) {
                (true, _) => f64::INFINITY,
                (false, true) => (b.xmax as f64 + 1.0 - r.o.x) / dx,
                (false, false) => (b.xmin as f64 - r.o.x) / dx,
            };
            let k2 = match (dz_zero, sz >= 0) {
                (true, _) => f64::INFINITY,
                (false, true) => (b.zmax as f64 + 1.0 - r.o.z) / dz,
                (false, false) => (b.zmin as f64 - r.o.z) / dz,
            };
            let x_ok = !dx_zero && k1 > 0.0;
            let (dist, nx, nz) = if dz_zero || (x_ok && k1 < k2 - EPSILON / maxdv) {
                (k1, x + sx, z)
            } else if x_ok && k1 < k2 + EPSILON / maxdv {
                (k1, x + sx, z + sz)
            } else {
                (k2, x, z + sz)
            };
            let far_p = r.o + r.d * dist;
            let (y1, y2) = (neary.min(far_p.y), neary.max(far_p.y));
            if y1 <= b.ymax + EPSILON && y2 >= b.ymin - EPSILON && self.dda(r, near_p, b) {
                return;
            }
            (x, z) = (nx, nz);
            (near_p, neary) = (far_p, far_p.y);
            let inside =
                (0..self.blocks_x as i64).contains(&x) && (0..self.blocks_z as i64).contains(&z);
            if !inside || neary < ymin || neary > ymax {
                return;
            }
        }
    }

    /// `dda_traversal` inside one block; `true` once the hit list is full.
    fn dda(&self, r: &mut Walk, start: Vec3, b: &Block) -> bool {
        let (mx, mz) = self.max_cell();
        let (xmin, zmin) = (b.xmin as i64, b.zmin as i64);
        let xmax = (b.xmax + 1).min(mx) as i64;
        let zmax = (b.zmax + 1).min(mz) as i64;
        let ymin = start.y.min(b.ymin) - EPSILON;
        let ymax = start.y.max(b.ymax) + EPSILON;
        let Some(px) = clamp_start(start.x, xmin, xmax) else {
            return false;
        };
        let Some(pz) = clamp_start(start.z, zmin, zmax) else {
            return false;
        };
        // Drive along the axis the ray moves along fastest; `a` is that axis, `c` the other.
        let x_drives = r.d.x.abs() >= r.d.z.abs();
        let (pa, pc, da, dc) = if x_drives {
            (px, pz, r.d.x, r.d.z)
        } else {
            (pz, px, r.d.z, r.d.x)
        };
        let (amin, amax, cmin, cmax) = if x_drives {
            (xmin, xmax, zmin, zmax)
        } else {
            (zmin, zmax, xmin, xmax)
        };
        let slack = if x_drives { 0.0 } else { EPSILON };
        let delta = (dc / da).abs();
        let (mut a, mut c) = (pa as i64, pc as i64);
        let (a0, c0) = (pa - pa.floor(), pc - pc.floor());
        let (sa, sc) = (sign(da), sign(dc));
        let along = if da >= 0.0 { 1.0 - a0 } else { a0 };
        let mut error = if dc >= 0.0 {
            c0 + delta * along - 1.0
        } else {
            -(c0 - delta * along)
        };
        let deltay = r.d.y / da.abs();
        let mut neary = start.y - (1.0 - along) * deltay;
        let mut fary = neary + deltay;
        let cell = |a: i64, c: i64| if x_drives { (a, c) } else { (c, a) };
        loop {
            let (y1, y2) = (neary.min(fary), neary.max(fary));
            let (x, z) = cell(a, c);
            if self.pixel(r, x as usize, z as usize, y1, y2) {
                return true;
            }
            if error > EPSILON {
                c += sc;
                if c < cmin || c > cmax {
                    break;
                }
                let (x, z) = cell(a, c);
                if self.pixel(r, x as usize, z as usize, y1, y2) {
                    return true;
                }
                error -= 1.0;
            } else if error > -EPSILON {
                c += sc;
                error -= 1.0;
            }
            a += sa;
            error += delta;
            neary = fary;
            fary += deltay;
            let in_y = neary >= ymin - slack && neary <= ymax + slack;
            if !(in_y && (amin..=amax).contains(&a) && (cmin..=cmax).contains(&c)) {
                break;
            }
        }
        false
    }

    /// `intersect_pixel`: the two triangles of cell (x, z) when the ray's height range
    /// [y1, y2] over the cell meets theirs. `true` once the hit list is full.
    fn pixel(&self, r: &mut Walk, x: usize, z: usize, y1: f64, y2: f64) -> bool {
        let (mx, mz) = self.max_cell();
        let (x, z) = (x.min(mx), z.min(mz));
        let h1 = self.height(x, z);
        let h2 = self.height(x + 1, z);
        let h3 = self.height(x, z + 1);
        let h4 = self.height(x + 1, z + 1);
        let (lo23, hi23) = (h2.min(h3), h2.max(h3));
        if h1.max(h4).max(hi23) < y1 || h1.min(h4).min(lo23) > y2 {
            return false;
        }
        let (fx, fz) = (x as f64, z as f64);
        if h1.max(hi23) >= y1 && h1.min(lo23) <= y2 {
            let p = Vec3::new(fx, h1, fz);
            let n = Vec3::new(h1 - h2, 1.0, h1 - h3);
            let inside = |s: f64, t: f64| s >= -0.0001 && t >= -0.0001 && s + t <= 1.0001;
            self.triangle(r, p, n, fx, fz, inside);
        }
        if h4.max(hi23) >= y1 && h4.min(lo23) <= y2 {
            let p = Vec3::new(fx + 1.0, h4, fz + 1.0);
            let n = Vec3::new(h3 - h4, 1.0, h2 - h4);
            let inside = |s: f64, t: f64| s <= 1.0001 && t <= 1.0001 && s + t >= 0.9999;
            self.triangle(r, p, n, fx, fz, inside);
        }
        r.out.len >= 4
    }

    /// One triangle of a cell: plane through `p` with normal `n`, kept where `inside`
    /// accepts the hit's offsets within the cell.
    fn triangle(
        &self,
        r: &mut Walk,
        p: Vec3,
        n: Vec3,
        fx: f64,
        fz: f64,
        inside: impl Fn(f64, f64) -> bool,
    ) {
        let dot = n.dot(r.d);
        if dot.abs() <= EPSILON {
            return;
        }
        let t = n.dot(p - r.o) / dot;
        if t < r.mindist || t > r.maxdist {
            return;
        }
        let s = r.o.x + t * r.d.x - fx;
        let u = r.o.z + t * r.d.z - fz;
        if !inside(s, u) {
            return;
        }
        let normal = match &self.normals {
            Some(_) => self.smooth_normal(r.o + r.d * t),
            None => self.normal_to_unit(n),
        };
        r.out.push(t, normal);
    }

    /// The smooth normal at pixel-space point `q`: the four corner normals blended
    /// bilinearly (each made unit in shape space first).
    fn smooth_normal(&self, q: Vec3) -> Vec3 {
        let Some(normals) = &self.normals else {
            return Vec3::Y;
        };
        let (mx, mz) = self.max_cell();
        let px = (q.x.max(0.0) as usize).min(mx);
        let pz = (q.z.max(0.0) as usize).min(mz);
        let (x, z) = (q.x - px as f64, q.z - pz as f64);
        let corner = |cx: usize, cz: usize| {
            let [a, b, c] = normals[cz * self.w + cx].map(f64::from);
            self.normal_to_unit(Vec3::new(a, b, c)).normalize()
        };
        let (n0, n1) = (corner(px, pz), corner(px + 1, pz));
        let (n2, n3) = (corner(px, pz + 1), corner(px + 1, pz + 1));
        let (u, v) = (1.0 - x, 1.0 - z);
        (n0 * u + n1 * x) * v + (n2 * u + n3 * x) * z
    }

    /// POV-Ray's inside test: below the surface of the triangle under the point (and
    /// below the water level), within the grid.
    pub fn inside(&self, p: Vec3) -> bool {
        let t = self.to_pixels(p);
        if t.x < 0.0 || t.x >= self.hi.x || t.z < 0.0 || t.z >= self.hi.z || t.y >= self.hi.y {
            return false;
        }
        let water = self.lo.y;
        if t.y < water {
            return true;
        }
        let (mut px, mut pz) = (t.x as usize, t.z as usize);
        let (x, z) = (t.x - px as f64, t.z - pz as f64);
        let hgt = |x: usize, z: usize| self.height(x.min(self.w - 1), z.min(self.h - 1)).max(water);
        let (origin, n) = if x + z < 1.0 {
            let (y1, y2, y3) = (hgt(px, pz), hgt(px + 1, pz), hgt(px, pz + 1));
            (
                Vec3::new(px as f64, y1, pz as f64),
                Vec3::new(y1 - y2, 1.0, y1 - y3),
            )
        } else {
            (px, pz) = (t.x.ceil() as usize, t.z.ceil() as usize);
            let (y1, y2, y3) = (
                hgt(px, pz),
                hgt(px.saturating_sub(1), pz),
                hgt(px, pz.saturating_sub(1)),
            );
            (
                Vec3::new(px as f64, y1, pz as f64),
                Vec3::new(y2 - y1, 1.0, y3 - y1),
            )
        };
        t.dot(n) < origin.dot(n)
    }
}

/// The DDA's start coordinate nudged onto the block, `None` when it is clearly off it.
fn clamp_start(p: f64, min: i64, max: i64) -> Option<f64> {
    let (lo, hi) = (min as f64, max as f64 + 1.0);
    if p < lo {
        (p >= lo - OFFSET).then_some(lo)
    } else if p > hi - EPSILON {
        (p <= hi + EPSILON).then_some(hi - EPSILON)
    } else {
        Some(p)
    }
}

fn sign(v: f64) -> i64 {
    if v < 0.0 {
        -1
    } else if v > 0.0 {
        1
    } else {
        0
    }
}

fn unit_or_up(v: Vec3) -> Vec3 {
    let len = v.length();
    if len > EPSILON {
        v * (1.0 / len)
    } else {
        Vec3::Y
    }
}

/// Entry and exit distances of the ray through box [lo, hi].
fn slab(o: Vec3, d: Vec3, lo: Vec3, hi: Vec3) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for a in 0..3 {
        if d[a].abs() < EPSILON {
            if o[a] < lo[a] || o[a] > hi[a] {
                return None;
            }
            continue;
        }
        let (mut n, mut f) = ((lo[a] - o[a]) / d[a], (hi[a] - o[a]) / d[a]);
        if n > f {
            std::mem::swap(&mut n, &mut f);
        }
        t0 = t0.max(n);
        t1 = t1.min(f);
        if t0 > t1 || t1 < 0.0 {
            return None;
        }
    }
    Some((t0, t1))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A w×h grey image with heights from `f(x, row)`.
    fn field(w: usize, h: usize, f: impl Fn(usize, usize) -> f32, smooth: bool) -> HeightField {
        let img = Image::grey16(w, h, (0..w * h).map(|i| f(i % w, i / w)));
        HeightField::new(&img, smooth, 0.0, true).unwrap()
    }

    fn first_hit(hf: &HeightField, o: Vec3, d: Vec3) -> Option<(f64, Vec3)> {
        let mut out = LocalHits::default();
        hf.intersect(&Ray::new(o, d.normalize()), &mut out);
        (0..out.len)
            .map(|i| (out.t[i], out.n[i]))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }

    #[test]
    fn flat_field_is_hit_from_above_at_its_height() {
        let hf = field(40, 30, |_, _| 0.5, false);
        let (t, n) = first_hit(&hf, Vec3::new(0.3, 2.0, 0.6), -Vec3::Y).expect("hit");
        // 0.5 × 65535 truncates to 32767.
        assert!((t - (2.0 - 32767.0 / 65536.0)).abs() < 1e-9, "{t}");
        assert!(n.normalize().y > 0.999);
        assert!(hf.inside(Vec3::new(0.3, 0.2, 0.6)));
        assert!(!hf.inside(Vec3::new(0.3, 0.7, 0.6)));
    }

    #[test]
    fn slanted_rays_through_many_blocks_find_a_ramp() {
        // Height rises with x; image rows do not matter.
        let hf = field(100, 100, |x, _| x as f32 / 99.0, true);
        assert!(hf.blocks.len() > 1);
        let o = Vec3::new(-0.5, 0.6, 0.4);
        let (t, n) = first_hit(&hf, o, Vec3::new(1.0, -0.1, 0.05)).expect("hit");
        let p = o + Vec3::new(1.0, -0.1, 0.05).normalize() * t;
        assert!((p.y - p.x * 65535.0 / 65536.0).abs() < 1e-3, "{p:?}");
        assert!(n.x < 0.0 && n.y > 0.0, "{n:?}");
    }

    #[test]
    fn rows_run_from_the_image_bottom() {
        // Top row high, bottom row low: high z is the top of the image.
        let hf = field(3, 3, |_, row| if row == 0 { 1.0 } else { 0.0 }, false);
        assert_eq!(hf.height(1, 2), 65535.0);
        assert_eq!(hf.height(1, 0), 0.0);
    }
}
