//! RGB arithmetic for light transport. Pigments keep POV-Ray's five channels
//! ([`lang::ast::Colour`]); light, filters and accumulated results are plain RGB.

use lang::ast::Colour;
use std::ops::{Add, AddAssign, Mul, MulAssign, Sub};

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rgb {
    pub r: f64,
    pub g: f64,
    pub b: f64,
}

impl Rgb {
    pub const BLACK: Rgb = Rgb::new(0.0, 0.0, 0.0);
    pub const WHITE: Rgb = Rgb::new(1.0, 1.0, 1.0);

    pub const fn new(r: f64, g: f64, b: f64) -> Rgb {
        Rgb { r, g, b }
    }
    pub const fn splat(v: f64) -> Rgb {
        Rgb::new(v, v, v)
    }
    pub fn of(c: &Colour) -> Rgb {
        Rgb::new(c.r, c.g, c.b)
    }
    /// POV-Ray's luminance (`grey`).
    pub fn grey(self) -> f64 {
        0.297 * self.r + 0.589 * self.g + 0.114 * self.b
    }
    pub fn max_component(self) -> f64 {
        self.r.max(self.g).max(self.b)
    }
    pub fn max_abs_component(self) -> f64 {
        self.r.abs().max(self.g.abs()).max(self.b.abs())
    }
    /// Every channel within 1e-10 of zero (POV-Ray's `IsZero` tests on light colours).
    pub fn is_zero(self) -> bool {
        self.r.abs() < 1e-10 && self.g.abs() < 1e-10 && self.b.abs() < 1e-10
    }
    pub fn map(self, f: impl Fn(f64) -> f64) -> Rgb {
        Rgb::new(f(self.r), f(self.g), f(self.b))
    }
    pub fn zip(self, o: Rgb, f: impl Fn(f64, f64) -> f64) -> Rgb {
        Rgb::new(f(self.r, o.r), f(self.g, o.g), f(self.b, o.b))
    }
    pub fn sum_abs_diff(self, o: Rgb) -> f64 {
        (self.r - o.r).abs() + (self.g - o.g).abs() + (self.b - o.b).abs()
    }
}

impl Add for Rgb {
    type Output = Rgb;
    fn add(self, o: Rgb) -> Rgb {
        Rgb::new(self.r + o.r, self.g + o.g, self.b + o.b)
    }
}
impl AddAssign for Rgb {
    fn add_assign(&mut self, o: Rgb) {
        *self = *self + o;
    }
}
impl Sub for Rgb {
    type Output = Rgb;
    fn sub(self, o: Rgb) -> Rgb {
        Rgb::new(self.r - o.r, self.g - o.g, self.b - o.b)
    }
}
impl Mul for Rgb {
    type Output = Rgb;
    fn mul(self, o: Rgb) -> Rgb {
        Rgb::new(self.r * o.r, self.g * o.g, self.b * o.b)
    }
}
impl MulAssign for Rgb {
    fn mul_assign(&mut self, o: Rgb) {
        *self = *self * o;
    }
}
impl Mul<f64> for Rgb {
    type Output = Rgb;
    fn mul(self, s: f64) -> Rgb {
        Rgb::new(self.r * s, self.g * s, self.b * s)
    }
}
