//! Expression replay: a numeric expression read in a loop or macro body is recorded, the
//! first time its tokens are read, as a tape of the operations the expression parser
//! carried out; later passes over the same tokens run the tape instead of reading them.
//!
//! The parser, not this module, decides what the tokens mean, so a tape computes what a
//! fresh read would as long as the reading would go the same way. It does when the tokens
//! are the same (a tape is keyed by the span of its first token) and nothing ran between
//! them: no directive, no macro call, no change of frame before the last token the
//! expression took ([`super::stream::Stream::events`] counts those). Identifiers are
//! looked up again on every run; when one is no longer a number, an operand has the
//! wrong size, or an operation would warn or fail, the run gives up and the expression is
//! read the ordinary way, which reports what it finds. Anything the tape cannot express
//! (strings, user functions, arrays, most built-ins) poisons the recording.

use super::builtins::{checked_pow, checked_sqrt, vec3};
use super::expr::{truthy, BinOp, Num};
use super::symbols::Symbols;
use super::{PResult, Parser};
use crate::lexer::fxhash::FxHashMap;
use crate::lexer::TokenKind;
use crate::source::Span;
use std::rc::Rc;

/// One step of a tape; each pushes one value after popping its operands.
#[derive(Clone, Debug)]
pub(crate) enum Op {
    /// A literal or a built-in constant.
    Const(Num),
    /// A numeric identifier, looked up when the tape runs.
    Load(Rc<str>),
    Neg,
    Not,
    Binary(BinOp),
    /// `c ? a : b` (both branches are read, as the parser does).
    Select,
    /// `.x`, `.y`, … : term `i`, which must exist.
    Component(usize),
    Gray,
    /// `<a, b, …>` from the first term of each of `n` values.
    Vector(usize),
    /// A float function of one float argument.
    Unary(fn(f64) -> f64),
    /// `min`/`max` and friends: `n` float arguments folded from the left.
    Fold(fn(f64, f64) -> f64, usize),
    Sqrt,
    Pow,
    Mod,
    VLength,
    VDot,
}

impl Op {
    /// How many values the op pops.
    fn arity(&self) -> usize {
        match self {
            Op::Const(_) | Op::Load(_) => 0,
            Op::Neg | Op::Not | Op::Component(_) | Op::Gray | Op::Unary(_) => 1,
            Op::Sqrt | Op::VLength => 1,
            Op::Binary(_) | Op::Pow | Op::Mod | Op::VDot => 2,
            Op::Select => 3,
            Op::Vector(n) | Op::Fold(_, n) => *n,
        }
    }
}

/// Which entry point read the expression: the two stop at different operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Mode {
    /// `parse_full_numeric`: comparisons, `&`, `|` and `?:` too.
    Full,
    /// `parse_numeric`: the arithmetic levels.
    Arithmetic,
}

/// A recording in progress.
pub(crate) struct Recording {
    ops: Vec<Op>,
    poisoned: bool,
    /// `Stream::events` when the expression's first token was read.
    events: u64,
    /// `Stream::events` and the top frame's position when the last token was taken.
    last: Option<(u64, usize)>,
}

/// The deepest value stack a tape may need (deeper expressions are read each time).
const MAX_DEPTH: usize = 8;

/// A finished tape: its ops and how many tokens the expression spans.
pub(crate) struct Tape {
    ops: Box<[Op]>,
    pub tokens: usize,
    /// The punctuation the reading stopped at, if it stopped at one.
    stop: Option<&'static str>,
}

/// The tapes of a parse, by the first token's file and offset and the entry point;
/// `None` marks an expression found not to be replayable.
#[derive(Default)]
pub(crate) struct Tapes {
    map: FxHashMap<(u32, u32, Mode), Option<Rc<Tape>>>,
    /// Recorded declarations, by the directive keyword's file and offset.
    pub declarations: FxHashMap<(u32, u32), Option<Rc<super::replay_declare::Declaration>>>,
}

impl Tapes {
    /// The tape of the expression read by `parse_numeric` from the token at `first`.
    pub fn arithmetic(&self, first: Span) -> Option<Rc<Tape>> {
        let key = (first.file.0, first.start, Mode::Arithmetic);
        self.map.get(&key)?.clone()
    }
}

impl Recording {
    fn new(events: u64) -> Recording {
        Recording {
            ops: Vec::new(),
            poisoned: false,
            events,
            last: None,
        }
    }

    /// The tape, if the expression (whose first token is at `first`, and which stopped
    /// at token `stop`) can be replayed.
    fn finish(self, first: usize, stop: &TokenKind) -> Option<Tape> {
        let (events, end) = self.last?;
        if self.poisoned || events != self.events || end <= first {
            return None;
        }
        let (mut len, mut depth) = (0usize, 0usize);
        for op in self.ops.iter() {
            len = len.checked_sub(op.arity())? + 1;
            depth = depth.max(len);
        }
        (len == 1 && depth <= MAX_DEPTH).then(|| Tape {
            ops: self.ops.into_boxed_slice(),
            tokens: end - first,
            stop: match stop {
                TokenKind::Punct(p) => Some(p),
                _ => None,
            },
        })
    }
}

impl Tape {
    /// Runs the tape with the identifiers' current values; `None` when the ordinary read
    /// has to decide (an identifier that is no longer a number, a wrong-sized operand,
    /// an operation that warns or fails).
    pub fn run(&self, symbols: &Symbols) -> Option<Num> {
        let mut stack = [Num::float(0.0); MAX_DEPTH];
        let mut len = 0;
        for op in self.ops.iter() {
            // `finish` checked that the ops never pop more than was pushed, nor push
            // more than MAX_DEPTH.
            let v = match op {
                Op::Const(v) => *v,
                Op::Load(name) => symbols.numeric(name)?,
                Op::Neg => stack[len - 1].negate(),
                Op::Not => Num::truth(!truthy(stack[len - 1].c[0])),
                Op::Binary(b) => {
                    let (l, r) = (&stack[len - 2], &stack[len - 1]);
                    if b.divides_by_zero(l, r) {
                        return None;
                    }
                    b.apply(*l, *r)
                }
                Op::Component(i) => {
                    let v = &stack[len - 1];
                    Num::float(*v.c[..v.n].get(*i)?)
                }
                Op::Gray => stack[len - 1].gray(),
                Op::Unary(f) => Num::float(f(float(stack[len - 1])?)),
                Op::Sqrt => Num::float(checked_sqrt(float(stack[len - 1])?)?),
                Op::VLength => Num::float(vec3(stack[len - 1]).length()),
                _ => apply_many(op, &stack[len - op.arity()..len])?,
            };
            len -= op.arity();
            stack[len] = v;
            len += 1;
        }
        Some(stack[0])
    }
}

/// The float of a value that must be one (what `float_arg` insists on).
fn float(n: Num) -> Option<f64> {
    (n.n == 1).then_some(n.c[0])
}

/// The ops of more than one operand but `Binary`.
fn apply_many(op: &Op, a: &[Num]) -> Option<Num> {
    Some(match op {
        Op::Select => {
            if truthy(a[0].c[0]) {
                a[1]
            } else {
                a[2]
            }
        }
        Op::Vector(n) => Num::vector(a.iter().map(|v| v.c[0]), *n),
        Op::Fold(f, _) => {
            let mut acc = float(a[0])?;
            for v in &a[1..] {
                acc = f(acc, float(*v)?);
            }
            Num::float(acc)
        }
        Op::Pow => Num::float(checked_pow(float(a[0])?, float(a[1])?)?),
        Op::Mod => Num::float(float(a[0])? % float(a[1])?),
        Op::VDot => Num::float(vec3(a[0]).dot(vec3(a[1]))),
        // The single-operand ops are run in place.
        _ => return None,
    })
}

impl Parser {
    /// Records `op` when an expression is being recorded.
    pub(crate) fn tape_op(&mut self, op: Op) {
        if let Some(r) = &mut self.recording {
            r.ops.push(op);
        }
    }
    /// Marks the expression being recorded, if any, as one a tape cannot replay.
    pub(crate) fn tape_poison(&mut self) {
        if let Some(r) = &mut self.recording {
            r.poisoned = true;
        }
    }
    /// Notes that the expression being recorded took a token (called by `next`).
    #[inline]
    pub(crate) fn tape_took(&mut self) {
        if let Some(r) = &mut self.recording {
            let top = self.stream.frames.last().map_or(0, |f| f.pos);
            r.last = Some((self.stream.events, top));
        }
    }

    /// Runs `f` (a directive or a macro call met inside an expression) with no recording
    /// open, so the expressions it reads can have tapes of their own. The one it
    /// interrupts is spoiled anyway: the stream's events moved on.
    pub(crate) fn outside_recording<T>(&mut self, f: impl FnOnce(&mut Parser) -> T) -> T {
        self.stream.events += 1;
        let outer = self.recording.take();
        let r = f(self);
        self.recording = outer;
        r
    }

    /// A numeric expression read by `read` (the entry point `mode` names), replayed from
    /// its tape when the tokens have been read before.
    pub(crate) fn replayed(
        &mut self,
        mode: Mode,
        read: fn(&mut Parser) -> PResult<Num>,
    ) -> PResult<Num> {
        if self.recording.is_some()
            || !self.replay
            || !self.deprecated.is_empty()
            || !self.stream.revisits()
        {
            return read(self);
        }
        let first = self.peek()?.span;
        let Some(at) = self.stream.top_index_of(first) else {
            return read(self);
        };
        let key = (first.file.0, first.start, mode);
        match self.tapes.map.get(&key) {
            Some(Some(tape)) => {
                let tape = tape.clone();
                match self.run_tape(&tape, at)? {
                    Some(v) => Ok(v),
                    None => read(self),
                }
            }
            Some(None) => read(self),
            None => self.record_tape(key, at, read),
        }
    }

    fn record_tape(
        &mut self,
        key: (u32, u32, Mode),
        at: usize,
        read: fn(&mut Parser) -> PResult<Num>,
    ) -> PResult<Num> {
        self.recording = Some(Recording::new(self.stream.events));
        let v = read(self);
        let recording = self.recording.take().expect("the recording is still open");
        let v = v?;
        let stop = &self
            .stream
            .peeked
            .as_ref()
            .expect("reading stops at a look")
            .kind;
        let tape = recording.finish(at, stop).map(Rc::new);
        self.tapes.map.insert(key, tape);
        Ok(v)
    }

    /// Runs `tape` for the expression whose first token, already peeked, is at index
    /// `at` of the top frame, and leaves the stream where reading it would have.
    fn run_tape(&mut self, tape: &Tape, at: usize) -> PResult<Option<Num>> {
        let last = at + tape.tokens - 1;
        let Some(last_span) = self.stream.top_lexed(last).map(|t| t.span) else {
            return Ok(None);
        };
        let peeked = self.stream.peeked.take();
        self.stream.top().pos = last + 1;
        if !self.stops_as_recorded(tape) {
            self.stream.top().pos = at + 1;
            self.stream.peeked = peeked;
            return Ok(None);
        }
        let Some(v) = tape.run(&self.symbols) else {
            self.stream.top().pos = at + 1;
            self.stream.peeked = peeked;
            return Ok(None);
        };
        self.stream.last_span = last_span;
        // Reading stops at a look at the token after the expression, carrying out any
        // directive that comes first.
        self.peek()?;
        Ok(Some(v))
    }

    /// Whether reading would stop where it stopped when the tape was recorded: the next
    /// raw token (the frame may end first, as a macro body does) must be one that the
    /// reading looks at without carrying anything out, and one that cannot continue an
    /// expression unless it is the punctuation it stopped at then.
    fn stops_as_recorded(&self, tape: &Tape) -> bool {
        match self.stream.raw_peek().map(|t| &t.kind) {
            Some(TokenKind::Punct(p)) => *p != "#" && tape.stop == Some(*p),
            Some(TokenKind::Ident(name)) => self.symbols.macro_named(name).is_none(),
            Some(_) => true,
            None => false,
        }
    }
}
