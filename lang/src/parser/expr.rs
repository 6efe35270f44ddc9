//! Numeric expressions (brief §10.2): floats and 2- to 5-term vectors with POV-Ray's
//! promotion, precedence from `?:` down to the `.x` postfix. Ordinary slots parse only the
//! arithmetic levels; parentheses, function arguments and conditions parse the full grammar.

use super::flow::EPSILON;
use super::replay::{Mode, Op};
use super::{PResult, Parser, Value};
use crate::ast::Colour;
use crate::lexer::TokenKind;

/// Parentheses, unary operators and calls nested deeper than this are an error, not a
/// stack overflow.
const MAX_NESTING: u32 = 400;

/// An expression value: `n` terms (1 = float, 5 = colour) in `c`, unused terms zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Num {
    pub n: usize,
    pub c: [f64; 5],
}

impl Num {
    pub fn float(v: f64) -> Num {
        Num {
            n: 1,
            c: [v, 0.0, 0.0, 0.0, 0.0],
        }
    }
    pub fn from_slice(v: &[f64]) -> Num {
        let mut c = [0.0; 5];
        let n = v.len().min(5);
        c[..n].copy_from_slice(&v[..n]);
        Num { n: n.max(1), c }
    }
    pub fn colour(c: Colour) -> Num {
        Num {
            n: 5,
            c: c.to_array(),
        }
    }
    /// POV-Ray's `Promote_Express`: a float fills every term, a shorter vector is padded
    /// with zeros (and a longer one cut).
    pub fn promote(self, n: usize) -> Num {
        if self.n == 1 {
            let mut c = [0.0; 5];
            c[..n].fill(self.c[0]);
            return Num { n, c };
        }
        let mut c = self.c;
        c[self.n.min(n)..].fill(0.0);
        Num { n, c }
    }
    pub fn to_value(self) -> Value {
        match self.n {
            1 => Value::Float(self.c[0]),
            5 => Value::colour(Colour::from_array(self.c)),
            n => Value::Vector(self.c[..n].to_vec()),
        }
    }
    pub fn from_value(v: &Value) -> Option<Num> {
        match v {
            Value::Float(f) => Some(Num::float(*f)),
            Value::Vector(v) => Some(Num::from_slice(v)),
            Value::Colour(c) => Some(Num::colour(*c)),
            _ => None,
        }
    }
    fn zip(self, o: Num, f: impl Fn(f64, f64) -> f64) -> Num {
        let n = self.n.max(o.n);
        let (a, b) = (self.promote(n), o.promote(n));
        let mut c = [0.0; 5];
        for (i, out) in c.iter_mut().enumerate().take(n) {
            *out = f(a.c[i], b.c[i]);
        }
        Num { n, c }
    }
    fn map(self, f: impl Fn(f64) -> f64) -> Num {
        let mut c = self.c;
        c[..self.n].iter_mut().for_each(|x| *x = f(*x));
        Num { n: self.n, c }
    }
    pub fn truth(b: bool) -> Num {
        Num::float(if b { 1.0 } else { 0.0 })
    }
    pub fn negate(self) -> Num {
        self.map(|v| -v)
    }
    /// `.gray`: the grey of the colour the value promotes to.
    pub fn gray(self) -> Num {
        let c = self.promote(5).c;
        Num::float(Colour::rgb(c[0], c[1], c[2]).grey())
    }
    /// A vector literal of `n` terms.
    pub fn vector(terms: impl Iterator<Item = f64>, n: usize) -> Num {
        let mut c = [0.0; 5];
        c.iter_mut().zip(terms).for_each(|(o, t)| *o = t);
        Num { n, c }
    }
}

/// A binary operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum BinOp {
    Mul,
    Div,
    Add,
    Sub,
    And,
    Or,
    Less,
    LessEq,
    Equal,
    NotEqual,
    GreaterEq,
    Greater,
}

impl BinOp {
    /// The operator a punctuation token spells, with its level.
    fn from_punct(p: &str) -> Option<(BinOp, Level)> {
        Some(match p {
            "*" => (BinOp::Mul, Level::Multiplicative),
            "/" => (BinOp::Div, Level::Multiplicative),
            "+" => (BinOp::Add, Level::Additive),
            "-" => (BinOp::Sub, Level::Additive),
            "<" => (BinOp::Less, Level::Compare),
            "<=" => (BinOp::LessEq, Level::Compare),
            "=" => (BinOp::Equal, Level::Compare),
            "!=" => (BinOp::NotEqual, Level::Compare),
            ">=" => (BinOp::GreaterEq, Level::Compare),
            ">" => (BinOp::Greater, Level::Compare),
            "&" => (BinOp::And, Level::Logical),
            "|" => (BinOp::Or, Level::Logical),
            _ => return None,
        })
    }

    /// Whether `l / r` divides some term by zero (POV-Ray warns).
    pub fn divides_by_zero(self, l: &Num, r: &Num) -> bool {
        if self != BinOp::Div {
            return false;
        }
        let n = l.n.max(r.n);
        r.promote(n).c[..n].contains(&0.0)
    }

    /// `l op r`.
    pub fn apply(self, l: Num, r: Num) -> Num {
        if l.n == 1 && r.n == 1 {
            let (a, b) = (l.c[0], r.c[0]);
            // The common case, as `zip` would compute it.
            match self {
                BinOp::Mul => return Num::float(a * b),
                BinOp::Add => return Num::float(a + b),
                BinOp::Sub => return Num::float(a - b),
                BinOp::Div if b != 0.0 => return Num::float(a / b),
                _ => {}
            }
        }
        match self {
            BinOp::Mul => l.zip(r, |a, b| a * b),
            // POV-Ray answers any division by exactly zero with +HUGE_VAL, whatever the
            // sign of the dividend (`-1/0` and `0/0` print `inf`).
            BinOp::Div => l.zip(r, |a, b| if b == 0.0 { f64::INFINITY } else { a / b }),
            BinOp::Add => l.zip(r, |a, b| a + b),
            BinOp::Sub => l.zip(r, |a, b| a - b),
            BinOp::And => Num::truth(truthy(l.c[0]) && truthy(r.c[0])),
            BinOp::Or => Num::truth(truthy(l.c[0]) || truthy(r.c[0])),
            cmp => Num::truth(cmp.compare(l.c[0] - r.c[0])),
        }
    }

    /// `a OP b` given `d = a - b`, with POV-Ray's tolerance on the inclusive operators.
    fn compare(self, d: f64) -> bool {
        match self {
            BinOp::Less => d < 0.0,
            BinOp::LessEq => d <= EPSILON,
            BinOp::Equal => d.abs() <= EPSILON,
            BinOp::NotEqual => d.abs() > EPSILON,
            BinOp::GreaterEq => d >= -EPSILON,
            _ => d > 0.0,
        }
    }
}

/// Binary operator precedence, loosest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Level {
    Logical,
    Compare,
    Additive,
    Multiplicative,
}

impl Level {
    /// The level of the right operand of an operator at this level (`None`: a unary).
    fn tighter(self) -> Option<Level> {
        match self {
            Level::Logical => Some(Level::Compare),
            Level::Compare => Some(Level::Additive),
            Level::Additive => Some(Level::Multiplicative),
            Level::Multiplicative => None,
        }
    }
}

pub(crate) fn truthy(v: f64) -> bool {
    v.abs() > EPSILON
}

impl Parser {
    fn peek_punct(&mut self) -> PResult<Option<&'static str>> {
        Ok(match self.peek()?.kind {
            TokenKind::Punct(p) => Some(p),
            _ => None,
        })
    }

    pub(crate) fn nest<T>(&mut self, f: impl FnOnce(&mut Parser) -> PResult<T>) -> PResult<T> {
        if self.expr_depth >= MAX_NESTING {
            let at = self.peek()?.span;
            return Err(self.error("Expression nested too deeply.", at));
        }
        self.expr_depth += 1;
        let r = f(self);
        self.expr_depth -= 1;
        r
    }

    /// Levels 1–8: `c ? a : b`, `& |`, comparisons, arithmetic.
    pub(crate) fn parse_full_numeric(&mut self) -> PResult<Num> {
        self.replayed(Mode::Full, Parser::read_full_numeric)
    }

    fn read_full_numeric(&mut self) -> PResult<Num> {
        self.nest(|p| {
            let c = p.parse_binary(Level::Logical)?;
            if !p.eat_punct("?")? {
                return Ok(c);
            }
            let a = p.parse_full_numeric()?;
            p.expect_punct(":")?;
            let b = p.parse_full_numeric()?;
            p.tape_op(Op::Select);
            Ok(if truthy(c.c[0]) { a } else { b })
        })
    }

    /// Levels 4–8: what an ordinary float or vector slot accepts.
    pub(crate) fn parse_numeric(&mut self) -> PResult<Num> {
        self.replayed(Mode::Arithmetic, |p| p.parse_binary(Level::Additive))
    }

    /// The binary operators binding at least as tightly as `min`, by precedence climbing:
    /// one look at the next token per operator instead of one per grammar level. All
    /// levels are left-associative, comparisons too (`0 < M < 360` is `(0 < M) < 360`).
    fn parse_binary(&mut self, min: Level) -> PResult<Num> {
        // A string comparison stands where a comparison may start (`S != ""`); only `&`
        // and `|` may follow it. `ceiling` is the tightest operator still allowed here.
        let (mut l, mut ceiling) = if min <= Level::Compare && self.peek_is_string()? {
            (self.parse_string_compare()?, Level::Logical)
        } else {
            (self.parse_unary()?, Level::Multiplicative)
        };
        loop {
            let Some((op, level)) = self.peek_operator()? else {
                return Ok(l);
            };
            if level < min || level > ceiling {
                return Ok(l);
            }
            let at = self.next()?.span;
            let r = match level.tighter() {
                Some(next) => self.parse_binary(next)?,
                None => self.parse_unary()?,
            };
            if op.divides_by_zero(&l, &r) {
                self.warn("Divide by zero.", at);
            }
            l = op.apply(l, r);
            self.tape_op(Op::Binary(op));
            // The right operand took every tighter operator it could; one it left (after
            // a string comparison) ends this level too.
            ceiling = level;
        }
    }

    /// The binary operator that is the next token, with its level.
    fn peek_operator(&mut self) -> PResult<Option<(BinOp, Level)>> {
        let TokenKind::Punct(op) = self.peek()?.kind else {
            return Ok(None);
        };
        Ok(BinOp::from_punct(op))
    }

    fn parse_string_compare(&mut self) -> PResult<Num> {
        self.tape_poison();
        let a = self.parse_string()?;
        let Some(op @ ("<" | "<=" | "=" | "!=" | ">=" | ">")) = self.peek_punct()? else {
            return Err(self.unexpected("comparison operator after string"));
        };
        self.next()?;
        let b = self.parse_string()?;
        let (op, _) = BinOp::from_punct(op).expect("a comparison operator");
        Ok(Num::truth(op.compare(a.cmp(&b) as i32 as f64)))
    }

    fn parse_unary(&mut self) -> PResult<Num> {
        match self.peek_punct()? {
            Some("-") => {
                self.next()?;
                let v = self.nest(Parser::parse_unary)?;
                self.tape_op(Op::Neg);
                Ok(v.negate())
            }
            Some("+") => {
                self.next()?;
                self.nest(Parser::parse_unary)
            }
            Some("!") => {
                self.next()?;
                let v = self.nest(Parser::parse_unary)?;
                self.tape_op(Op::Not);
                Ok(Num::truth(!truthy(v.c[0])))
            }
            _ => self.parse_postfix(),
        }
    }

    fn parse_postfix(&mut self) -> PResult<Num> {
        let mut v = self.parse_primary()?;
        while self.peek_is_punct(".")? {
            let dot = self.next()?.span;
            let t = self.next()?;
            let i = match t.kind {
                TokenKind::Keyword("x" | "u" | "red") => 0,
                TokenKind::Keyword("y" | "v" | "green") => 1,
                TokenKind::Keyword("z" | "blue") => 2,
                TokenKind::Keyword("t" | "filter") => 3,
                TokenKind::Keyword("transmit") => 4,
                TokenKind::Keyword("gray") => {
                    v = v.gray();
                    self.tape_op(Op::Gray);
                    continue;
                }
                _ => {
                    let found = self.describe(&t.kind);
                    let msg = format!("Expected component after '.', {found} found instead");
                    return Err(self.error(msg, t.span));
                }
            };
            if i >= v.n {
                return Err(self.error("Bad operands for period operator.", dot));
            }
            v = Num::float(v.c[i]);
            self.tape_op(Op::Component(i));
        }
        Ok(v)
    }

    fn parse_primary(&mut self) -> PResult<Num> {
        match self.peek()?.kind {
            TokenKind::Float(v) => {
                self.next()?;
                self.tape_op(Op::Const(Num::float(v)));
                Ok(Num::float(v))
            }
            TokenKind::Punct("(") => {
                self.next()?;
                let v = self.nest(Parser::parse_full_numeric)?;
                self.expect_punct(")")?;
                Ok(v)
            }
            TokenKind::Punct("<") => self.nest(Parser::parse_vector_literal),
            TokenKind::Ident(_) => self.ident_numeric(),
            TokenKind::Keyword(k) => match self.nest(|p| p.builtin_numeric(k))? {
                Some(v) => Ok(v),
                None => Err(self.unexpected("numeric expression")),
            },
            _ => Err(self.unexpected("numeric expression")),
        }
    }

    /// `<a, b, …>` with 2 to 5 arithmetic components.
    fn parse_vector_literal(&mut self) -> PResult<Num> {
        let open = self.expect_punct("<")?;
        let mut c = [0.0; 5];
        let mut n = 0;
        loop {
            let at = self.peek()?.span;
            let v = self.parse_numeric()?;
            if n == 5 {
                return Err(self.error("Vector has more than 5 components.", at));
            }
            c[n] = v.c[0];
            n += 1;
            // Commas are optional in POV-Ray (`<1 0 0>`), and a trailing one is allowed.
            self.eat_punct(",")?;
            if self.peek_is_punct(">")? {
                break;
            }
        }
        self.expect_punct(">")?;
        if n < 2 {
            return Err(self.error("A vector needs at least 2 components.", open));
        }
        self.tape_op(Op::Vector(n));
        Ok(Num { n, c })
    }

    /// A declared identifier in a numeric expression.
    fn ident_numeric(&mut self) -> PResult<Num> {
        self.peek()?;
        let TokenKind::Ident(name) = &self.peeked().kind else {
            unreachable!()
        };
        if let Some(n) = self.symbols.numeric(name) {
            if self.recording.is_some() {
                let name = name.clone();
                self.tape_op(Op::Load(name));
            }
            self.next()?;
            return Ok(n);
        }
        self.tape_poison();
        let TokenKind::Ident(name) = self.peek()?.kind.clone() else {
            unreachable!()
        };
        match self.symbols.get(&name) {
            Some(Value::Array(_)) => {
                let at = self.peek()?.span;
                let v = self.take_ident_value()?;
                Num::from_value(&v).ok_or_else(|| {
                    let msg = format!(
                        "Expected numeric expression, {} found instead",
                        v.type_name()
                    );
                    self.error(msg, at)
                })
            }
            Some(Value::Function(f)) => {
                let f = f.clone();
                self.call_function(&f)
            }
            Some(Value::Spline(s)) => {
                let s = s.clone();
                self.call_spline(&s)
            }
            Some(Value::Unsupported { kind }) => {
                let msg = format!("{kind} values are not supported by povrs.");
                let at = self.peek()?.span;
                Err(self.error(msg, at))
            }
            _ => Err(self.unexpected("numeric expression")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn promotion_replicates_floats_and_pads_vectors() {
        let v = Num::from_slice(&[1.0, 2.0]);
        assert_eq!(v.promote(3).c, [1.0, 2.0, 0.0, 0.0, 0.0]);
        assert_eq!(Num::float(2.0).promote(3).c, [2.0, 2.0, 2.0, 0.0, 0.0]);
        let s = v.zip(Num::from_slice(&[1.0, 2.0, 3.0]), |a, b| a + b);
        assert_eq!((s.n, s.c[..3].to_vec()), (3, vec![2.0, 4.0, 3.0]));
    }
}
