//! `#declare`, `#local`, `#undef`, right-hand sides of any type, and arrays (creation,
//! initialisers, element access and element assignment).

use super::describe::COLOUR_KEYWORDS;
use super::expr::Num;
use super::symbols::Entry;
use super::{Array, PResult, Parser, Value};
use crate::lexer::TokenKind;
use crate::source::Span;
use std::rc::Rc;

/// A `deprecated [once] "message"` identifier.
#[derive(Debug)]
pub(crate) struct Deprecation {
    message: String,
    once: bool,
    warned: bool,
}

const SEMICOLON_REQUIRED: &str = "All #declares of float, vector, and color require semi-colon \
                                  ';' at end if the language version is set to 3.5 or higher.";

impl Parser {
    /// A function may only be declared onto a name that is free where it lands: POV-Ray
    /// refuses to turn another type's identifier into a function.
    fn check_function_target(
        &self,
        name: &str,
        local: bool,
        depth: usize,
        at: Span,
    ) -> PResult<()> {
        let old = if local {
            self.symbols.get_in(depth, name)
        } else {
            self.symbols.get(name)
        };
        match old {
            Some(v) if !matches!(v, Value::Function(_)) => {
                let msg = format!(
                    "Attempted to redefine {} as function identifier.",
                    v.type_name()
                );
                Err(self.error(msg, at))
            }
            _ => Ok(()),
        }
    }

    /// `#declare NAME [subscripts] = value [;]` (or `#local`).
    pub(crate) fn dir_declare(&mut self, local: bool) -> PResult<()> {
        // The table the directive belongs to: the value may end inside a macro call whose
        // table is still open.
        let depth = self.symbols.top();
        let mut t = self.raw()?;
        let mut deprecation = None;
        if t.kind == TokenKind::Keyword("deprecated") {
            // `deprecated [once] "message"`: every later use warns with the message.
            let once = self
                .stream
                .raw_peek()
                .is_some_and(|t| t.kind == TokenKind::Keyword("once"));
            if once {
                self.raw()?;
            }
            let message = self.parse_string()?;
            deprecation = Some(Deprecation {
                message,
                once,
                warned: false,
            });
            t = self.raw()?;
        }
        let name = match &t.kind {
            TokenKind::Ident(n) => n.clone(),
            other => {
                let found = self.describe(other);
                let msg = format!("Expected 'undeclared identifier', {found} found instead");
                return Err(self.error(msg, t.span));
            }
        };
        if let Some(d) = deprecation {
            self.deprecated.insert(name.clone(), d);
        }
        let subs = if self.peek_is_punct("[")? {
            Some(self.parse_subscripts()?)
        } else {
            None
        };
        // The class (cached, and wanted again when the value reads the name) settles the
        // common case without a lookup of its own.
        let maybe_function = self.symbols.is_other(&name);
        if subs.is_none()
            && maybe_function
            && matches!(self.symbols.get(&name), Some(Value::Function(_)))
        {
            let msg = "Redeclaring functions is not allowed - #undef the function first!";
            return Err(self.error(msg, t.span));
        }
        self.expect_punct("=")?;
        let value = self.parse_rvalue()?;
        if subs.is_none() && matches!(value, Value::Function(_)) {
            self.check_function_target(&name, local, depth, t.span)?;
        }
        let numeric = matches!(value, Value::Float(_) | Value::Vector(_) | Value::Colour(_));
        match subs {
            Some(idx) => self.assign_element(depth, &name, &idx, value, t.span)?,
            None if local => self.symbols.local_at(depth, name, Entry::Value(value)),
            None => self.symbols.declare_at(depth, name, Entry::Value(value)),
        }
        if numeric && self.version >= 3.5 {
            if !self.eat_punct(";")? {
                let at = self.peek()?.span;
                return Err(self.error(SEMICOLON_REQUIRED, at));
            }
        } else {
            self.eat_raw_semicolon()?;
        }
        Ok(())
    }

    /// Warns when `name`, used at `span`, was declared `deprecated`.
    pub(crate) fn note_use(&mut self, name: &str, span: Span) {
        let Some(d) = self.deprecated.get_mut(name) else {
            return;
        };
        if d.once && d.warned {
            return;
        }
        d.warned = true;
        let message = d.message.clone();
        self.warn(message, span);
    }

    /// Consumes an optional `;` without carrying out a directive that may follow it (so a
    /// long run of declarations without semicolons does not nest).
    fn eat_raw_semicolon(&mut self) -> PResult<()> {
        if self.stream.next_is_punct(";") {
            self.next()?;
        }
        Ok(())
    }

    /// `#undef NAME`.
    pub(crate) fn dir_undef(&mut self) -> PResult<()> {
        let t = self.raw()?;
        match &t.kind {
            TokenKind::Ident(n) => {
                if !self.symbols.undef(n) {
                    self.warn(
                        format!("Attempt to undef unknown identifier '{n}'."),
                        t.span,
                    );
                }
                Ok(())
            }
            other => {
                let msg = format!(
                    "Expected identifier, {} found instead",
                    self.describe(other)
                );
                Err(self.error(msg, t.span))
            }
        }
    }

    /// The right-hand side of a declaration or a macro argument: a scene item, an array, a
    /// string, a colour, a copy of a non-numeric identifier, or a numeric expression.
    pub(crate) fn parse_rvalue(&mut self) -> PResult<Value> {
        if let Some(v) = (self.item_hook)(self)? {
            return Ok(v);
        }
        if self.peek_is_string()? {
            return Ok(Value::Str(self.parse_string()?));
        }
        let t = self.peek()?.clone();
        match &t.kind {
            TokenKind::Keyword("array") => self.parse_array(),
            TokenKind::Keyword("function") => self.parse_function(),
            TokenKind::Keyword("spline") => self.parse_spline(),
            TokenKind::Keyword(k) if COLOUR_KEYWORDS.contains(k) => {
                Ok(Value::colour(self.parse_colour()?))
            }
            TokenKind::Ident(n) if self.is_opaque_value(n) => self.take_ident_value(),
            _ => Ok(self.parse_numeric()?.to_value()),
        }
    }

    /// Whether identifier `n` holds a value that expressions cannot use (so `#declare B = A;`
    /// copies it).
    fn is_opaque_value(&self, n: &str) -> bool {
        let next_is = |p: &'static str| {
            self.stream
                .raw_peek()
                .is_some_and(|t| t.kind == TokenKind::Punct(p))
        };
        if !self.symbols.is_other(n) {
            return false;
        }
        match self.symbols.get(n) {
            Some(Value::Array(a)) => {
                let element = a.sample();
                !next_is("[") || element.is_some_and(|v| Num::from_value(v).is_none())
            }
            // A call: evaluated (or reported) by the expression parser.
            Some(Value::Function(_) | Value::Spline(_) | Value::Unsupported { .. })
                if next_is("(") =>
            {
                false
            }
            Some(v) => Num::from_value(v).is_none(),
            None => false,
        }
    }

    /// `[i][j]…` subscripts (non-negative integers).
    pub(crate) fn parse_subscripts(&mut self) -> PResult<Vec<usize>> {
        let mut idx = Vec::new();
        // `next_is_punct`, not `eat_punct`: a directive after the last `]` must wait.
        while self.stream.next_is_punct("[") {
            self.next()?;
            let at = self.peek()?.span;
            let i = self.parse_full_numeric()?.c[0];
            self.expect_punct("]")?;
            if i < 0.0 {
                return Err(self.error("Negative subscript.", at));
            }
            idx.push(i as usize);
        }
        Ok(idx)
    }

    /// `array[d1][d2]… [{ … }]`.
    fn parse_array(&mut self) -> PResult<Value> {
        let open = self.expect_keyword("array")?;
        let mut dims = Vec::new();
        // `next_is_punct`, not `eat_punct`: a directive after the last `]` must wait.
        while self.stream.next_is_punct("[") {
            self.next()?;
            let at = self.peek()?.span;
            let d = self.parse_full_numeric()?.c[0];
            self.expect_punct("]")?;
            if !(1.0..=1e8).contains(&d) {
                return Err(self.error("Illegal array dimension.", at));
            }
            dims.push(d as usize);
        }
        if dims.is_empty() || dims.len() > 5 {
            return Err(self.error("An array needs 1 to 5 dimensions.", open));
        }
        let mut a = Array::new(dims);
        // Not `peek`: a directive after `array[N]` must not run before the declaration.
        if self.stream.next_is_punct("{") {
            let mut next = 0;
            self.array_init(&mut a, 0, &mut next)?;
        }
        Ok(Value::Array(Box::new(a)))
    }

    /// One `{ … }` level of an array initialiser, filling elements from `*next` on.
    fn array_init(&mut self, a: &mut Array, level: usize, next: &mut usize) -> PResult<()> {
        let open = self.expect_punct("{")?;
        let want = a.dims[level];
        let mut count = 0;
        while !self.peek_is_punct("}")? {
            if count == want {
                return Err(self.error("Too many elements in array initializer.", open));
            }
            if level + 1 < a.dims.len() {
                self.array_init(a, level + 1, next)?;
            } else {
                let v = self.parse_rvalue()?;
                a.set(*next, v);
                *next += 1;
            }
            count += 1;
            // Commas between elements are optional, as in POV-Ray.
            self.eat_punct(",")?;
        }
        self.expect_punct("}")?;
        if count < want {
            return Err(self.error("Array initializer has too few elements.", open));
        }
        Ok(())
    }

    fn assign_element(
        &mut self,
        depth: usize,
        name: &Rc<str>,
        idx: &[usize],
        v: Value,
        at: Span,
    ) -> PResult<()> {
        let Some(Value::Array(a)) = self.symbols.get_mut_at(depth, name) else {
            return Err(self.error(
                format!("Attempt to subscript non-array identifier '{name}'."),
                at,
            ));
        };
        let Some(i) = a.flat_index(idx) else {
            return Err(self.error("Array subscript out of range", at));
        };
        a.set(i, v);
        Ok(())
    }
}

/// Consumes an identifier (and its subscripts, for arrays) and returns a copy of its value.
pub(super) fn take_ident_value(p: &mut Parser) -> PResult<Value> {
    let t = p.peek()?.clone();
    let TokenKind::Ident(name) = &t.kind else {
        return Err(p.unexpected("identifier"));
    };
    let Some(v) = p.symbols.get(name) else {
        return Err(p.unexpected("declared identifier"));
    };
    if !matches!(v, Value::Array(_)) {
        let v = v.clone();
        p.next()?;
        return Ok(v);
    }
    p.next()?;
    if !p.stream.next_is_punct("[") {
        return Ok(p.symbols.get(name).cloned().expect("checked above"));
    }
    let idx = p.parse_subscripts()?;
    let Some(Value::Array(a)) = p.symbols.get(name) else {
        unreachable!("checked above")
    };
    match a.flat_index(&idx) {
        None => Err(p.error("Array subscript out of range", t.span)),
        Some(i) => match &a.items[i] {
            Some(v) => Ok(v.clone()),
            None => Err(p.error("Attempt to access uninitialized array element.", t.span)),
        },
    }
}
