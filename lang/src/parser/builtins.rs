//! Built-in numeric identifiers (`pi`, `x`, `clock`, …) and functions (`abs` … `rand`).
//! String functions live in `strings`; this module handles the ones returning numbers.

use super::expr::Num;
use super::replay::Op;
use super::{PResult, Parser, Value};
use crate::function::c_int;
use crate::lexer::TokenKind;
use crate::math::{Transform, Vec3};
use crate::source::Span;

pub(crate) fn vec3(n: Num) -> Vec3 {
    let n = n.promote(3);
    Vec3::new(n.c[0], n.c[1], n.c[2])
}
fn num3(v: Vec3) -> Num {
    Num::from_slice(&v.to_array())
}

/// `sqrt(a)`, or `None` for a negative `a` (an error); a NaN goes through.
pub(crate) fn checked_sqrt(a: f64) -> Option<f64> {
    (a >= 0.0 || a.is_nan()).then(|| a.sqrt())
}

/// `pow(a, b)`, or `None` for `pow(0, 0)` (an error).
pub(crate) fn checked_pow(a: f64, b: f64) -> Option<f64> {
    (a != 0.0 || b != 0.0).then(|| a.powf(b))
}

/// Whether a call of built-in `kw` can be recorded on a tape: its value depends only on
/// its numeric arguments, and reading it carries out nothing.
fn replayable(kw: &str) -> bool {
    matches!(
        kw,
        "pi" | "true" | "yes" | "on" | "false" | "no" | "off" | "x" | "y" | "z" | "u" | "v" | "t"
    ) || unary_function(kw).is_some()
        || matches!(
            kw,
            "sqrt"
                | "pow"
                | "mod"
                | "min"
                | "max"
                | "vlength"
                | "vdot"
                | "bitwise_and"
                | "bitwise_or"
                | "bitwise_xor"
        )
}

/// The float functions of one float argument that cannot fail.
fn unary_function(kw: &str) -> Option<fn(f64) -> f64> {
    Some(match kw {
        "abs" => f64::abs,
        "atan" => f64::atan,
        "cos" => f64::cos,
        "sin" => f64::sin,
        "tan" => f64::tan,
        "cosh" => f64::cosh,
        "sinh" => f64::sinh,
        "tanh" => f64::tanh,
        "acosh" => f64::acosh,
        "asinh" => f64::asinh,
        "atanh" => f64::atanh,
        "ceil" => f64::ceil,
        "floor" => f64::floor,
        "int" => |v| c_int(v) as f64,
        "exp" => f64::exp,
        "sqr" => |v| v * v,
        "radians" => f64::to_radians,
        "degrees" => f64::to_degrees,
        _ => return None,
    })
}

/// Days since 2000-01-01 00:00 UTC (POV-Ray's `now`).
fn days_since_2000() -> f64 {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64());
    (secs - 946_684_800.0) / 86_400.0
}

/// Rotation of `v` by `deg` degrees about `axis` (POV-Ray's `vaxis_rotate`).
fn axis_rotate(v: Vec3, axis: Vec3, deg: f64) -> Vec3 {
    let k = axis.normalize();
    let (s, c) = deg.to_radians().sin_cos();
    v * c + k.cross(v) * s + k * (k.dot(v) * (1.0 - c))
}

impl Parser {
    /// A built-in constant or numeric function named by keyword `kw` (the keyword is still
    /// the next token); `None` when `kw` is neither.
    pub(crate) fn builtin_numeric(&mut self, kw: &str) -> PResult<Option<Num>> {
        if self.recording.is_some() && !replayable(kw) {
            self.tape_poison();
        }
        let constant = match kw {
            "pi" => Some(Num::float(std::f64::consts::PI)),
            "true" | "yes" | "on" => Some(Num::float(1.0)),
            "false" | "no" | "off" => Some(Num::float(0.0)),
            "x" => Some(Num::from_slice(&[1.0, 0.0, 0.0])),
            "y" => Some(Num::from_slice(&[0.0, 1.0, 0.0])),
            "z" => Some(Num::from_slice(&[0.0, 0.0, 1.0])),
            "u" => Some(Num::from_slice(&[1.0, 0.0])),
            "v" => Some(Num::from_slice(&[0.0, 1.0])),
            "t" => Some(Num::from_slice(&[0.0, 0.0, 0.0, 1.0])),
            "version" => Some(Num::float(self.version)),
            "clock" => Some(Num::float(self.opts.clock)),
            "clock_on" => Some(Num::float(if self.opts.clock_on { 1.0 } else { 0.0 })),
            "now" => Some(Num::float(days_since_2000())),
            _ => None,
        };
        if let Some(c) = constant {
            self.next()?;
            self.tape_op(Op::Const(c));
            return Ok(constant);
        }
        let span = self.peek()?.span;
        if let Some(v) = self.float_function(kw, span)? {
            return Ok(Some(Num::float(v)));
        }
        self.vector_function(kw, span)
    }

    /// A float argument (full expression, must be a single term).
    pub(crate) fn float_arg(&mut self) -> PResult<f64> {
        let at = self.peek()?.span;
        let v = self.parse_full_numeric()?;
        if v.n != 1 {
            return Err(self.error("Float expected but vector or color expression found.", at));
        }
        Ok(v.c[0])
    }
    fn vector_arg(&mut self) -> PResult<Vec3> {
        Ok(vec3(self.parse_full_numeric()?))
    }
    fn floats<const N: usize>(&mut self) -> PResult<[f64; N]> {
        self.next()?;
        self.expect_punct("(")?;
        let mut out = [0.0; N];
        for (i, o) in out.iter_mut().enumerate() {
            if i > 0 {
                self.expect_punct(",")?;
            }
            *o = self.float_arg()?;
        }
        self.expect_punct(")")?;
        Ok(out)
    }
    /// `(a, b, …)` with at least `min` float arguments, folded with `f`.
    fn fold_floats(&mut self, min: usize, f: fn(f64, f64) -> f64) -> PResult<f64> {
        self.next()?;
        self.expect_punct("(")?;
        let mut acc = self.float_arg()?;
        let mut n = 1;
        while self.eat_punct(",")? {
            acc = f(acc, self.float_arg()?);
            n += 1;
        }
        let close = self.expect_punct(")")?;
        if n < min {
            return Err(self.error(format!("Expected at least {min} arguments."), close));
        }
        self.tape_op(Op::Fold(f, n));
        Ok(acc)
    }
    fn string_arg(&mut self) -> PResult<String> {
        self.next()?;
        self.expect_punct("(")?;
        let s = self.parse_string()?;
        self.expect_punct(")")?;
        Ok(s)
    }

    fn domain_error(&self, msg: &str, span: Span) -> Box<crate::diag::Diagnostic> {
        self.error(msg.to_string(), span)
    }

    fn float_function(&mut self, kw: &str, span: Span) -> PResult<Option<f64>> {
        if let Some(f) = unary_function(kw) {
            let [a] = self.floats()?;
            self.tape_op(Op::Unary(f));
            return Ok(Some(f(a)));
        }
        let v = match kw {
            "acos" | "asin" => {
                let [a] = self.floats()?;
                if a.abs() > 1.0 {
                    self.warn(
                        format!("Domain error in {kw}; argument clamped to [-1,1]."),
                        span,
                    );
                }
                let a = a.clamp(-1.0, 1.0);
                if kw == "acos" {
                    a.acos()
                } else {
                    a.asin()
                }
            }
            "atan2" => {
                let [a, b] = self.floats()?;
                if a == 0.0 && b == 0.0 {
                    return Err(self.domain_error("Domain error in atan2!", span));
                }
                a.atan2(b)
            }
            "sqrt" => {
                let [a] = self.floats()?;
                let Some(v) = checked_sqrt(a) else {
                    return Err(self.domain_error(&format!("sqrt of negative number {a:.6}"), span));
                };
                self.tape_op(Op::Sqrt);
                v
            }
            "ln" | "log" => {
                let [a] = self.floats()?;
                if a <= 0.0 {
                    let msg = format!("{kw} of negative number {a:.6}");
                    return Err(self.domain_error(&msg, span));
                }
                if kw == "ln" {
                    a.ln()
                } else {
                    a.log10()
                }
            }
            "pow" => {
                let [a, b] = self.floats()?;
                let Some(v) = checked_pow(a, b) else {
                    return Err(self.domain_error("Domain error in pow: 0 to the power 0.", span));
                };
                self.tape_op(Op::Pow);
                v
            }
            "div" => {
                let [a, b] = self.floats()?;
                if b == 0.0 {
                    return Err(self.domain_error("Divide by zero in div.", span));
                }
                c_int(a / b) as f64
            }
            "mod" => {
                let [a, b] = self.floats()?;
                self.tape_op(Op::Mod);
                a % b
            }
            "min" => self.fold_floats(1, f64::min)?,
            "max" => self.fold_floats(1, f64::max)?,
            "bitwise_and" => self.fold_floats(2, |a, b| (c_int(a) & c_int(b)) as f64)?,
            "bitwise_or" => self.fold_floats(2, |a, b| (c_int(a) | c_int(b)) as f64)?,
            "bitwise_xor" => self.fold_floats(2, |a, b| (c_int(a) ^ c_int(b)) as f64)?,
            "strlen" => self.string_arg()?.chars().count() as f64,
            "asc" => self
                .string_arg()?
                .chars()
                .next()
                .map_or(0.0, |c| c as u32 as f64),
            "val" => {
                let s = self.string_arg()?;
                leading_float(&s)
            }
            "file_exists" => {
                let s = self.string_arg()?;
                if self.find_file(&s, &[]).is_some() {
                    1.0
                } else {
                    0.0
                }
            }
            "strcmp" => {
                self.next()?;
                self.expect_punct("(")?;
                let a = self.parse_string()?;
                self.expect_punct(",")?;
                let b = self.parse_string()?;
                self.expect_punct(")")?;
                c_strcmp(&a, &b) as f64
            }
            "vdot" | "vlength" => return self.vector_scalar(kw).map(Some),
            "defined" => {
                self.next()?;
                self.expect_punct("(")?;
                let d = self.raw_defined()?;
                self.expect_punct(")")?;
                if d {
                    1.0
                } else {
                    0.0
                }
            }
            "dimensions" | "dimension_size" => self.array_dimension(kw)?,
            "seed" => {
                let [a] = self.floats()?;
                self.rand_streams.push(c_int(a) as u32);
                (self.rand_streams.len() - 1) as f64
            }
            "rand" => {
                let [a] = self.floats()?;
                let Some(s) = self.rand_streams.get_mut(a as usize).filter(|_| a >= 0.0) else {
                    return Err(self.error("Illegal random number stream.", span));
                };
                *s = s.wrapping_mul(1_812_433_253).wrapping_add(12_345);
                *s as f64 / 4_294_967_295.0
            }
            _ => return Ok(None),
        };
        Ok(Some(v))
    }

    fn vector_scalar(&mut self, kw: &str) -> PResult<f64> {
        self.next()?;
        self.expect_punct("(")?;
        let a = self.vector_arg()?;
        let (v, op) = if kw == "vdot" {
            self.expect_punct(",")?;
            (a.dot(self.vector_arg()?), Op::VDot)
        } else {
            (a.length(), Op::VLength)
        };
        self.expect_punct(")")?;
        self.tape_op(op);
        Ok(v)
    }

    fn array_dimension(&mut self, kw: &str) -> PResult<f64> {
        self.next()?;
        self.expect_punct("(")?;
        let t = self.next()?;
        let dims = match &t.kind {
            TokenKind::Ident(n) => match self.symbols.get(n) {
                Some(Value::Array(a)) => a.dims.clone(),
                _ => {
                    return Err(self.error(
                        format!(
                            "Expected array identifier, {} found instead",
                            self.describe(&t.kind)
                        ),
                        t.span,
                    ))
                }
            },
            other => {
                return Err(self.error(
                    format!(
                        "Expected array identifier, {} found instead",
                        self.describe(other)
                    ),
                    t.span,
                ))
            }
        };
        let v = if kw == "dimensions" {
            dims.len() as f64
        } else {
            self.expect_punct(",")?;
            let at = self.peek()?.span;
            let d = self.float_arg()? as i64;
            match dims.get((d - 1).max(0) as usize).filter(|_| d >= 1) {
                Some(&n) => n as f64,
                None => return Err(self.error("Array dimension out of range.", at)),
            }
        };
        self.expect_punct(")")?;
        Ok(v)
    }

    /// `select(a, b, c [, d])`: a<0 → b; a=0 → c (or b when three args…); a>0 → d.
    fn select(&mut self) -> PResult<Num> {
        self.next()?;
        self.expect_punct("(")?;
        let a = self.float_arg()?;
        self.expect_punct(",")?;
        let b = self.parse_full_numeric()?;
        self.expect_punct(",")?;
        let c = self.parse_full_numeric()?;
        let d = if self.eat_punct(",")? {
            Some(self.parse_full_numeric()?)
        } else {
            None
        };
        self.expect_punct(")")?;
        Ok(match d {
            Some(_) if a == 0.0 => c,
            Some(d) if a > 0.0 => d,
            None if a >= 0.0 => c,
            _ => b,
        })
    }

    fn vector_function(&mut self, kw: &str, span: Span) -> PResult<Option<Num>> {
        let v = match kw {
            "select" => return self.select().map(Some),
            "vcross" | "vrotate" => {
                self.next()?;
                self.expect_punct("(")?;
                let a = self.vector_arg()?;
                self.expect_punct(",")?;
                let b = self.vector_arg()?;
                self.expect_punct(")")?;
                if kw == "vcross" {
                    a.cross(b)
                } else {
                    Transform::rotate(b).direction(a)
                }
            }
            "vnormalize" => {
                self.next()?;
                self.expect_punct("(")?;
                let a = self.vector_arg()?;
                self.expect_punct(")")?;
                // POV-Ray tests the components, not the length, so a vector too short
                // for its length to be representable divides by zero.
                if a == Vec3::ZERO {
                    self.warn("Normalizing zero-length vector.", span);
                    Vec3::ZERO
                } else {
                    a / a.length()
                }
            }
            "vaxis_rotate" => {
                self.next()?;
                self.expect_punct("(")?;
                let a = self.vector_arg()?;
                self.expect_punct(",")?;
                let axis = self.vector_arg()?;
                self.expect_punct(",")?;
                let deg = self.float_arg()?;
                self.expect_punct(")")?;
                axis_rotate(a, axis, deg)
            }
            "inside" | "trace" | "min_extent" | "max_extent" => {
                return self.object_function(kw, span).map(Some)
            }
            "vturbulence" => self.vturbulence()?,
            _ => return Ok(None),
        };
        Ok(Some(num3(v)))
    }
}

impl Parser {
    /// `vturbulence(lambda, omega, octaves, V)`: POV-Ray's `DTurbulence` at `V`, with
    /// octaves clamped to 1..=10 and lambda, omega kept in single precision as POV-Ray's
    /// turbulence record holds them. A comma may follow `V`.
    fn vturbulence(&mut self) -> PResult<Vec3> {
        self.next()?;
        self.expect_punct("(")?;
        let lambda = self.float_arg()?;
        self.eat_punct(",")?;
        let omega = self.float_arg()?;
        self.eat_punct(",")?;
        let octaves = c_int(self.float_arg()?).clamp(1, 10) as u32;
        self.eat_punct(",")?;
        let p = self.vector_arg()?;
        self.eat_punct(",")?;
        self.expect_punct(")")?;
        let o = crate::noise::Octaves {
            octaves,
            omega: omega as f32 as f64,
            lambda: lambda as f32 as f64,
        };
        Ok(crate::noise::dturbulence(p, &o))
    }
}

/// C's `strcmp`: the difference of the first differing bytes (a string's end counts as 0).
fn c_strcmp(a: &str, b: &str) -> i32 {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    let at = |s: &[u8], i: usize| s.get(i).copied().unwrap_or(0) as i32;
    (0..a.len().max(b.len()))
        .map(|i| at(a, i) - at(b, i))
        .find(|&d| d != 0)
        .unwrap_or(0)
}

/// C's `atof`: the longest leading float of `s` (0 when there is none).
fn leading_float(s: &str) -> f64 {
    let s = s.trim_start();
    (1..=s.len())
        .rev()
        .filter(|&i| s.is_char_boundary(i))
        .find_map(|i| s[..i].parse::<f64>().ok())
        .unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_rotation_matches_rotate() {
        let r = axis_rotate(Vec3::X, Vec3::Y, 90.0);
        let q = Transform::rotate(Vec3::new(0.0, 90.0, 0.0)).direction(Vec3::X);
        assert!((r - q).length() < 1e-12, "{r:?} {q:?}");
    }

    #[test]
    fn strcmp_is_c_strcmp() {
        assert_eq!(c_strcmp("a", "abc"), -98);
        assert_eq!(c_strcmp("abc", "abd"), -1);
        assert_eq!(c_strcmp("abc", "abc"), 0);
    }

    #[test]
    fn val_reads_leading_number() {
        assert_eq!(leading_float(" 3.5abc"), 3.5);
        assert_eq!(leading_float("x"), 0.0);
    }

    #[test]
    fn truthiness_uses_epsilon() {
        use super::super::expr::truthy;
        assert!(!truthy(1e-11));
        assert!(truthy(1e-9));
    }
}
