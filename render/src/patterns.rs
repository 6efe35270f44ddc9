//! Pattern functions (§8.3, §8.5): a point in pattern space → a raw value, plus the
//! shared frequency/phase/wave pipeline. Discrete patterns return cell indices.

use crate::math::Vec3;
use lang::ast::{Pattern, PatternModifiers, Wave};

/// A pattern the renderer can evaluate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PatternFn {
    Checker,
    Hexagon,
    Brick { size: Vec3, mortar: f64 },
    Gradient(Vec3),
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
            Pattern::Solid(_) | Pattern::Unsupported { .. } => return None,
        })
    }

    /// Whether the value is a cell index (picks from a list) rather than a map position.
    pub fn is_discrete(&self) -> bool {
        !matches!(self, PatternFn::Gradient(_))
    }

    /// The pattern value at pattern-space point `q` (Evaluate_TPat): discrete patterns
    /// give their cell index as is; continuous ones go through frequency, phase and wave.
    pub fn value(&self, q: Vec3, m: &PatternModifiers) -> f64 {
        match *self {
            PatternFn::Checker => checker(q),
            PatternFn::Hexagon => hexagon(q),
            PatternFn::Brick { size, mortar } => brick(q, size, mortar),
            PatternFn::Gradient(axis) => shape(gradient(q, axis), m.frequency, m.phase, m.wave),
        }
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
