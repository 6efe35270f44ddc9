//! Pattern functions (§8.3, §8.5): a point in pattern space → a raw value, plus the
//! shared frequency/phase/wave pipeline. Discrete patterns return cell indices.

use crate::math::Vec3;
use lang::ast::{Pattern, PatternModifiers, Wave};

/// A pattern the renderer can evaluate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PatternFn {
    Checker,
    Hexagon,
    Brick {
        size: Vec3,
        mortar: f64,
    },
    Gradient(Vec3),
    Square,
    Triangular,
    Cubic,
    Planar,
    Spherical,
    Cylindrical,
    Boxed,
    Onion,
    Radial,
    Leopard,
    /// Without turbulence (which needs POV-Ray's noise).
    Wood,
    Marble,
    Spiral1 {
        arms: f64,
    },
    Spiral2 {
        arms: f64,
    },
}

impl PatternFn {
    /// The evaluable form of an AST pattern; `None` for solid colours and unsupported
    /// patterns.
    pub fn of(p: &Pattern) -> Option<PatternFn> {
        Some(match p {
            Pattern::Checker => PatternFn::Checker,
            Pattern::Hexagon => PatternFn::Hexagon,
            // POV-Ray stores the mortar 2e-10 smaller than written.
            Pattern::Brick { size, mortar } => PatternFn::Brick {
                size: *size,
                mortar: *mortar - 2e-10,
            },
            Pattern::Gradient(v) => PatternFn::Gradient(v.normalize()),
            Pattern::Square => PatternFn::Square,
            Pattern::Triangular => PatternFn::Triangular,
            Pattern::Cubic => PatternFn::Cubic,
            Pattern::Planar => PatternFn::Planar,
            Pattern::Spherical => PatternFn::Spherical,
            Pattern::Cylindrical => PatternFn::Cylindrical,
            Pattern::Boxed => PatternFn::Boxed,
            Pattern::Onion => PatternFn::Onion,
            Pattern::Radial => PatternFn::Radial,
            Pattern::Leopard => PatternFn::Leopard,
            Pattern::Wood => PatternFn::Wood,
            Pattern::Marble => PatternFn::Marble,
            Pattern::Spiral1 { arms } => PatternFn::Spiral1 { arms: *arms as f64 },
            Pattern::Spiral2 { arms } => PatternFn::Spiral2 { arms: *arms as f64 },
            // Solid colours, and the patterns the renderer does not evaluate yet.
            _ => return None,
        })
    }

    /// Whether the value is a cell index (picks from a list) rather than a map position.
    pub fn is_discrete(&self) -> bool {
        matches!(
            self,
            PatternFn::Checker
                | PatternFn::Hexagon
                | PatternFn::Brick { .. }
                | PatternFn::Square
                | PatternFn::Triangular
                | PatternFn::Cubic
        )
    }

    /// The pattern value at pattern-space point `q` (Evaluate_TPat): discrete patterns
    /// give their cell index as is; continuous ones go through frequency, phase and wave.
    pub fn value(&self, q: Vec3, m: &PatternModifiers) -> f64 {
        let raw = match *self {
            PatternFn::Checker => return checker(q),
            PatternFn::Hexagon => return hexagon(q),
            PatternFn::Brick { size, mortar } => return brick(q, size, mortar),
            PatternFn::Square => return square(q),
            PatternFn::Triangular => return triangular(q),
            PatternFn::Cubic => return cubic(q),
            PatternFn::Gradient(axis) => gradient(q, axis),
            PatternFn::Planar => clip_density(q.y.abs()),
            PatternFn::Spherical => clip_density(q.length()),
            PatternFn::Cylindrical => clip_density((q.x * q.x + q.z * q.z).sqrt()),
            PatternFn::Boxed => clip_density(q.x.abs().max(q.y.abs()).max(q.z.abs())),
            PatternFn::Onion => q.length() % 1.0,
            PatternFn::Radial => radial(q),
            PatternFn::Leopard => {
                let s = (q.x.sin() + q.y.sin() + q.z.sin()) / 3.0;
                s * s
            }
            PatternFn::Wood => (q.x * q.x + q.y * q.y).sqrt(),
            PatternFn::Marble => q.x,
            PatternFn::Spiral1 { arms } => q.z + spiral(q, arms),
            PatternFn::Spiral2 { arms } => {
                let rad = (q.x * q.x + q.y * q.y).sqrt();
                triangle_wave(rad) + triangle_wave(q.z + spiral(q, arms))
            }
        };
        shape(raw, m.frequency, m.phase, m.wave)
    }
}

/// POV-Ray's `EPSILON`, added before `floor` so boundary points belong to the upper cell.
const EPSILON: f64 = 1e-10;

/// `checker`: parity of the unit cell, 0 or 1.
pub fn checker(p: Vec3) -> f64 {
    let sum = (p.x + EPSILON).floor() + (p.y + EPSILON).floor() + (p.z + EPSILON).floor();
    (sum as i64 & 1) as f64
}

/// `gradient V` with unit V: the projection, wrapped above 1.
pub fn gradient(p: Vec3, axis: Vec3) -> f64 {
    let v = p.dot(axis);
    if v > 1.0 {
        v % 1.0
    } else {
        v
    }
}

/// Fractional part in [0, 1) after truncation toward zero, as POV-Ray's brick code does.
fn frac_pos(v: f64) -> f64 {
    let f = v - v.trunc();
    if f < 0.0 {
        f + 1.0
    } else {
        f
    }
}

/// `brick`: 0 in the mortar, 1 in a brick. Rows of bricks alternate a half-brick offset
/// in x (ends) and z (faces).
pub fn brick(p: Vec3, size: Vec3, mortar: f64) -> f64 {
    let fudge = EPSILON + mortar;
    let (x, y, z) = (p.x + fudge, p.y + fudge, p.z + fudge);
    if frac_pos(y / size.y) <= mortar / size.y {
        return 0.0;
    }
    let odd_row = frac_pos(y / size.y * 0.5) <= 0.5;
    let mortar_x = mortar / size.x;
    let mortar_z = mortar / size.z;
    let end_x = if odd_row {
        frac_pos(x / size.x)
    } else {
        frac_pos(x / size.x + 0.5)
    };
    if end_x <= mortar_x {
        return 0.0;
    }
    let face_z = if odd_row {
        frac_pos(z / size.z + 0.5)
    } else {
        frac_pos(z / size.z)
    };
    if face_z <= mortar_z {
        return 0.0;
    }
    1.0
}

/// `hexagon`: tiles the XZ plane with three colours, values 0, 1, 2. The plane is cut
/// into a 6 × 6 grid of half-triangle blocks (x step 0.5, z step √3/2) in which the
/// colour depends on the block and, for the diagonal blocks, on the side of the diagonal.
pub fn hexagon(p: Vec3) -> f64 {
    const XF: f64 = 0.5;
    const ZF: f64 = 0.866025404;
    let x = p.x.abs();
    // Remap negative z without mirroring (the grid is 6 blocks = 6·√3/2 high).
    let z = if p.z < 0.0 {
        5.196152424 - p.z.abs()
    } else {
        p.z
    };
    let mut xs = x / XF;
    let mut zs = z / ZF;
    xs -= (xs / 6.0).floor() * 6.0;
    zs -= (zs / 6.0).floor() * 6.0;
    let xm = (xs.floor() as i64).rem_euclid(6);
    let zm = (zs.floor() as i64).rem_euclid(6);
    let v = match xm {
        0 | 5 => [0, 1, 1, 2, 2, 0][zm as usize],
        2 | 3 => [2, 2, 0, 0, 1, 1][zm as usize],
        _ => {
            let mut xl = xs - xm as f64;
            let zl = zs - zm as f64;
            if (xm + zm) % 2 == 1 {
                xl = 1.0 - xl;
            }
            if xl == 0.0 {
                xl = 0.0001;
            }
            if zl / xl < 1.0 {
                [0, 2, 1, 0, 2, 1][zm as usize]
            } else {
                [2, 1, 0, 2, 1, 0][zm as usize]
            }
        }
    };
    v as f64
}

/// The keyword of a pattern, for messages (`wood`, `spiral1`, …).
pub fn keyword(p: &Pattern) -> String {
    if let Pattern::Unsupported { keyword, .. } = p {
        return keyword.clone();
    }
    let debug = format!("{p:?}");
    let name: String = debug
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric())
        .collect();
    name.to_ascii_lowercase()
}

/// Where a pattern was written, when the AST knows.
pub fn span(p: &Pattern) -> Option<lang::source::Span> {
    match p {
        Pattern::Unsupported { span, .. } => *span,
        _ => None,
    }
}

/// POV-Ray's `CLIP_DENSITY`: 1 at the centre falling to 0 at distance 1, 0 beyond
/// (and 1 for negative input).
fn clip_density(r: f64) -> f64 {
    if r < 0.0 {
        1.0
    } else if r > 1.0 {
        0.0
    } else {
        1.0 - r
    }
}

/// `radial`: the angle around the y axis as a fraction of a turn, from 0.25.
fn radial(q: Vec3) -> f64 {
    if q.x.abs() < 0.001 && q.z.abs() < 0.001 {
        0.25
    } else {
        0.25 + (q.x.atan2(q.z) + std::f64::consts::PI) / std::f64::consts::TAU
    }
}

/// The radius plus the arms' share of the angle around z (spiral1 / spiral2).
fn spiral(q: Vec3, arms: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, TAU};
    let rad = (q.x * q.x + q.y * q.y).sqrt();
    let phi = if rad == 0.0 {
        0.0
    } else if q.x < 0.0 {
        3.0 * FRAC_PI_2 - (q.y / rad).asin()
    } else {
        FRAC_PI_2 + (q.y / rad).asin()
    };
    rad + arms * phi / TAU
}

fn triangle_wave(v: f64) -> f64 {
    let f = v - v.floor();
    if f < 0.5 {
        2.0 * f
    } else {
        2.0 * (1.0 - f)
    }
}

/// `square`: four colours on unit squares of the XZ plane.
fn square(q: Vec3) -> f64 {
    let odd_x = q.x.floor() as i64 & 1 == 1;
    let odd_z = q.z.floor() as i64 & 1 == 1;
    match (odd_x, odd_z) {
        (true, true) => 2.0,
        (true, false) => 3.0,
        (false, true) => 1.0,
        (false, false) => 0.0,
    }
}

/// `triangular`: six colours on equilateral triangles of the XZ plane (side 1).
fn triangular(q: Vec3) -> f64 {
    const SQRT3: f64 = 1.732_050_807_568_877_2;
    const SQRT3_2: f64 = 0.866_025_403_784_438_6;
    let mut xs = q.x - 3.0 * (q.x / 3.0).floor();
    let mut zs = q.z - SQRT3 * (q.z / SQRT3).floor();
    let a = xs.floor();
    xs -= a;
    let mirrored = zs >= SQRT3_2;
    if mirrored {
        zs = SQRT3 - zs;
    }
    let k = 1.0 - xs;
    let mut answer = if xs != 0.0 && k != 0.0 {
        match ((zs / xs) < SQRT3, (zs / k) < SQRT3) {
            (true, true) => 0.0,
            (false, true) => 1.0,
            (true, false) => 3.0,
            // Cannot happen below the mirror line; POV-Ray leaves it unset.
            (false, false) => 0.0,
        }
    } else {
        1.0
    };
    answer = if answer as i64 & 1 == 1 {
        (answer + 2.0 * a) % 6.0
    } else {
        (6.0 + answer - 2.0 * a) % 6.0
    };
    if mirrored {
        answer = 5.0 - answer;
    }
    answer
}

/// `cubic`: six colours for the six pyramids around the axes.
fn cubic(q: Vec3) -> f64 {
    let (ax, ay, az) = (q.x.abs(), q.y.abs(), q.z.abs());
    if q.x >= 0.0 && q.x >= ay && q.x >= az {
        0.0
    } else if q.y >= 0.0 && q.y >= ax && q.y >= az {
        1.0
    } else if q.z >= 0.0 && q.z >= ax && q.z >= ay {
        2.0
    } else if q.x < 0.0 && q.x <= -ay && q.x <= -az {
        3.0
    } else if q.y < 0.0 && q.y <= -ax && q.y <= -az {
        4.0
    } else {
        5.0
    }
}

/// Frequency, phase and wave shaping of a continuous pattern value (Evaluate_TPat).
pub fn shape(value: f64, frequency: f64, phase: f64, wave: Wave) -> f64 {
    let mut v = value;
    if frequency != 0.0 {
        v = (v * frequency + phase) % 1.00001;
    }
    if v < 0.0 {
        v -= v.floor();
    }
    let fr = v - v.floor();
    match wave {
        Wave::Ramp => v,
        Wave::Sine => (1.0 + (std::f64::consts::TAU * fr).sin()) * 0.5,
        Wave::Triangle => {
            if fr < 0.5 {
                2.0 * fr
            } else {
                2.0 * (1.0 - fr)
            }
        }
        Wave::Scallop => {
            let h = v * 0.5;
            (std::f64::consts::TAU * (h - h.floor())).sin().abs()
        }
        Wave::Cubic => v * v * (3.0 - 2.0 * v),
        Wave::Poly(e) => v.powf(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_continuous_patterns() {
        let m = PatternModifiers::default();
        let v = |f: PatternFn, p: Vec3| f.value(p, &m);
        assert!((v(PatternFn::Spherical, Vec3::new(0.0, 0.25, 0.0)) - 0.75).abs() < 1e-12);
        assert_eq!(v(PatternFn::Boxed, Vec3::splat(2.0)), 0.0);
        assert!((v(PatternFn::Radial, Vec3::new(0.0, 0.0, -1.0)) - 0.25).abs() < 1e-4);
        assert!((v(PatternFn::Onion, Vec3::new(1.5, 0.0, 0.0)) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn discrete_tilings_cover_their_colours() {
        let count = |f: fn(Vec3) -> f64, n: usize| {
            let mut seen = vec![false; n];
            for i in 0..400 {
                let p = Vec3::new(
                    (i % 20) as f64 * 0.37 - 3.0,
                    0.0,
                    (i / 20) as f64 * 0.41 - 4.0,
                );
                seen[f(p) as usize] = true;
            }
            seen.iter().filter(|&&s| s).count()
        };
        assert_eq!(count(square, 4), 4);
        assert_eq!(count(triangular, 6), 6);
        assert_eq!(cubic(Vec3::X), 0.0);
        assert_eq!(cubic(-Vec3::Z), 5.0);
    }

    #[test]
    fn keywords_for_messages() {
        assert_eq!(keyword(&Pattern::Checker), "checker");
        assert_eq!(keyword(&Pattern::Gradient(Vec3::X)), "gradient");
    }

    #[test]
    fn checker_parity_and_boundaries() {
        assert_eq!(checker(Vec3::splat(0.5)), 0.0);
        assert_eq!(checker(Vec3::new(1.5, 0.5, 0.5)), 1.0);
        assert_eq!(checker(Vec3::new(-0.5, 0.5, 0.5)), 1.0);
        // a point a hair below a boundary belongs to the upper cell
        assert_eq!(checker(Vec3::new(1.0 - 1e-11, 0.5, 0.5)), 1.0);
    }

    #[test]
    fn gradient_wraps_like_pov() {
        let g = |x: f64| {
            shape(
                gradient(Vec3::new(x, 0.0, 0.0), Vec3::X),
                1.0,
                0.0,
                Wave::Ramp,
            )
        };
        assert!((g(-0.25) - 0.75).abs() < 1e-4);
        assert_eq!(g(1.0), 1.0);
        assert_eq!(g(2.0), 0.0);
    }

    #[test]
    fn brick_default_mortar_and_brick() {
        let size = Vec3::new(8.0, 3.0, 4.5);
        assert_eq!(brick(Vec3::new(4.0, 0.0, 2.0), size, 0.5), 0.0);
        assert_eq!(brick(Vec3::new(4.0, 1.5, 1.0), size, 0.5), 1.0);
        assert_eq!(brick(Vec3::new(4.0, 1.5, 2.0), size, 0.5), 0.0);
    }

    #[test]
    fn hexagon_centre_cell_is_first_colour() {
        assert_eq!(hexagon(Vec3::ZERO), 0.0);
        let values: std::collections::BTreeSet<i64> = (0..40)
            .map(|i| hexagon(Vec3::new(i as f64 * 0.23, 0.0, i as f64 * 0.17)) as i64)
            .collect();
        assert_eq!(values.into_iter().collect::<Vec<_>>(), [0, 1, 2]);
    }
}
