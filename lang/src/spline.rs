//! POV-Ray splines (`spline { cubic_spline 0, <…>, 1, <…> … }`): entries sorted by
//! parameter and the four interpolation kinds of POV-Ray 3.7, which never extrapolate.

/// How a spline interpolates between its entries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SplineKind {
    Linear,
    Quadratic,
    /// `cubic_spline`: Catmull-Rom, defined between the second and next-to-last entries.
    Cubic,
    /// `natural_spline`: a natural cubic spline through every entry.
    Natural,
}

/// A spline with entries sorted by parameter; each value has up to 5 terms.
#[derive(Clone, Debug)]
pub struct Spline {
    pub kind: SplineKind,
    /// `(parameter, value)`, sorted by parameter, parameters distinct.
    pub entries: Vec<(f64, [f64; 5])>,
    /// The number of terms of the widest entry (2 to 5).
    pub terms: usize,
    /// Second-derivative coefficients of the natural spline, per entry, computed on first
    /// use (so a shared spline is evaluated without locking or copying).
    natural: std::sync::OnceLock<Vec<[f64; 5]>>,
}

impl Spline {
    pub fn new(kind: SplineKind) -> Spline {
        Spline {
            kind,
            entries: Vec::new(),
            terms: 2,
            natural: std::sync::OnceLock::new(),
        }
    }

    /// Adds an entry, replacing one with the same parameter.
    pub fn insert(&mut self, par: f64, value: [f64; 5], terms: usize) {
        self.terms = self.terms.max(terms);
        match self.entries.binary_search_by(|e| e.0.total_cmp(&par)) {
            Ok(i) => self.entries[i].1 = value,
            Err(i) => self.entries.insert(i, (par, value)),
        }
        self.natural = std::sync::OnceLock::new();
    }

    /// The same entries interpolated another way.
    pub fn with_kind(&self, kind: SplineKind) -> Spline {
        let mut s = self.clone();
        s.kind = kind;
        s.natural = std::sync::OnceLock::new();
        s
    }

    /// The index of the first entry whose parameter exceeds `p` (0 at or before the
    /// first, `len` at or after the last).
    fn segment_end(&self, p: f64) -> usize {
        let e = &self.entries;
        if p <= e[0].0 {
            0
        } else if p >= e[e.len() - 1].0 {
            e.len()
        } else {
            e.partition_point(|x| x.0 < p)
        }
    }

    /// The spline's value at `p`; `None` when it has no entries.
    pub fn eval(&self, p: f64) -> Option<[f64; 5]> {
        let n = self.entries.len();
        if n == 0 {
            return None;
        }
        if n == 1 {
            return Some(self.entries[0].1);
        }
        let i = self.segment_end(p);
        let e = &self.entries;
        let mut out = [0.0; 5];
        for (k, o) in out.iter_mut().enumerate() {
            *o = match self.kind {
                SplineKind::Cubic if n == 2 => (e[0].1[k] + e[1].1[k]) / 2.0,
                SplineKind::Cubic if i < 2 => e[1].1[k],
                SplineKind::Cubic if i >= n - 1 => e[n - 2].1[k],
                SplineKind::Cubic => catmull_rom(e, i - 1, k, p),
                _ if i == 0 => e[0].1[k],
                _ if i >= n => e[n - 1].1[k],
                SplineKind::Quadratic if n > 2 => quadratic(e, i.max(2) - 1, k, p),
                SplineKind::Natural => {
                    let c = self.natural.get_or_init(|| natural_coefficients(e));
                    natural(e, c, i - 1, k, p)
                }
                _ => linear(e, i - 1, k, p),
            };
        }
        Some(out)
    }
}

type Entries = [(f64, [f64; 5])];

fn linear(e: &Entries, i: usize, k: usize, p: f64) -> f64 {
    let ((p1, v1), (p2, v2)) = ((e[i].0, e[i].1[k]), (e[i + 1].0, e[i + 1].1[k]));
    v1 + (p - p1) * (v2 - v1) / (p2 - p1)
}

/// The parabola through entries `i-1`, `i`, `i+1`, evaluated at `p` (Lagrange form).
fn quadratic(e: &Entries, i: usize, k: usize, p: f64) -> f64 {
    let pts = [
        (e[i - 1].0, e[i - 1].1[k]),
        (e[i].0, e[i].1[k]),
        (e[i + 1].0, e[i + 1].1[k]),
    ];
    let mut sum = 0.0;
    for (a, &(pa, va)) in pts.iter().enumerate() {
        let mut w = 1.0;
        for (b, &(pb, _)) in pts.iter().enumerate() {
            if a != b {
                w *= (p - pb) / (pa - pb);
            }
        }
        sum += va * w;
    }
    sum
}

/// Hermite segment `i..i+1` with tangents averaged from the neighbouring chords.
fn catmull_rom(e: &Entries, i: usize, k: usize, p: f64) -> f64 {
    let slope = |a: usize| (e[a + 1].1[k] - e[a].1[k]) / (e[a + 1].0 - e[a].0);
    let dt = e[i + 1].0 - e[i].0;
    let u = (p - e[i].0) / dt;
    let m0 = (slope(i - 1) + slope(i)) / 2.0 * dt;
    let m1 = (slope(i + 1) + slope(i)) / 2.0 * dt;
    let (u2, u3) = (u * u, u * u * u);
    e[i].1[k] * (2.0 * u3 - 3.0 * u2 + 1.0)
        + e[i + 1].1[k] * (3.0 * u2 - 2.0 * u3)
        + m0 * (u3 - 2.0 * u2 + u)
        + m1 * (u3 - u2)
}

/// Second derivatives of the natural cubic spline (zero at both ends), per term.
fn natural_coefficients(e: &Entries) -> Vec<[f64; 5]> {
    let mut c = vec![[0.0; 5]; e.len()];
    if e.len() < 3 {
        return c;
    }
    for k in 0..5 {
        for (row, v) in c.iter_mut().zip(natural_column(e, k)) {
            row[k] = v;
        }
    }
    c
}

/// Term `k` of `natural_coefficients`: a tridiagonal solve.
fn natural_column(e: &Entries, k: usize) -> Vec<f64> {
    let n = e.len();
    let h: Vec<f64> = e.windows(2).map(|w| w[1].0 - w[0].0).collect();
    let b: Vec<f64> = e
        .windows(2)
        .zip(&h)
        .map(|(w, h)| (w[1].1[k] - w[0].1[k]) / h)
        .collect();
    let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
    u[1] = 2.0 * (h[0] + h[1]);
    v[1] = 6.0 * (b[1] - b[0]);
    for i in 2..n - 1 {
        u[i] = 2.0 * (h[i] + h[i - 1]) - h[i - 1] * h[i - 1] / u[i - 1];
        v[i] = 6.0 * (b[i] - b[i - 1]) - h[i - 1] * v[i - 1] / u[i - 1];
    }
    let mut c = vec![0.0; n];
    for i in (1..n - 1).rev() {
        c[i] = (v[i] - h[i] * c[i + 1]) / u[i];
    }
    c
}

fn natural(e: &Entries, c: &[[f64; 5]], i: usize, k: usize, p: f64) -> f64 {
    let h = e[i + 1].0 - e[i].0;
    let d = p - e[i].0;
    let (c0, c1) = (c[i][k], c[i + 1][k]);
    let slope = (e[i + 1].1[k] - e[i].1[k]) / h - h / 6.0 * (c1 + 2.0 * c0);
    e[i].1[k] + d * (slope + d * (c0 / 2.0 + d * (c1 - c0) / (6.0 * h)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spline(kind: SplineKind, pts: &[(f64, f64)]) -> Spline {
        let mut s = Spline::new(kind);
        for &(p, v) in pts {
            s.insert(p, [v, 0.0, 0.0, 0.0, 0.0], 2);
        }
        s
    }

    #[test]
    fn linear_interpolates_and_clamps() {
        let s = spline(SplineKind::Linear, &[(1.0, 10.0), (0.0, 0.0)]);
        assert_eq!(s.eval(0.25).unwrap()[0], 2.5);
        assert_eq!(s.eval(-1.0).unwrap()[0], 0.0);
        assert_eq!(s.eval(9.0).unwrap()[0], 10.0);
    }

    #[test]
    fn cubic_passes_through_inner_points_and_fits_a_line() {
        let pts = [(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (3.0, 3.0)];
        let s = spline(SplineKind::Cubic, &pts);
        assert!((s.eval(1.5).unwrap()[0] - 1.5).abs() < 1e-12);
        assert_eq!(s.eval(0.5).unwrap()[0], 1.0);
        let q = spline(SplineKind::Quadratic, &[(0.0, 0.0), (1.0, 1.0), (2.0, 4.0)]);
        assert!((q.eval(1.5).unwrap()[0] - 2.25).abs() < 1e-12);
        let n = spline(SplineKind::Natural, &pts);
        assert!((n.eval(2.5).unwrap()[0] - 2.5).abs() < 1e-12);
    }
}
