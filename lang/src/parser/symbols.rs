//! Symbol tables with POV-Ray's scoping (brief §10.3): table 0 is global, every macro call
//! and every included file pushes a table, lookups search from the innermost table out.
//! Macro parameters passed by reference are `Entry::Ref`s to the caller's entry.

use super::expr::Num;
use super::value::Value;
use crate::lexer::fxhash::FxHashMap;
use crate::lexer::Tokens;
use std::cell::RefCell;
use std::rc::Rc;

/// A recorded `#macro`: its parameters and the token range of its body.
#[derive(Debug)]
pub struct Macro {
    pub name: Rc<str>,
    pub params: Vec<Rc<str>>,
    pub tokens: Tokens,
    /// Body tokens are `tokens[start..end]` (the closing `#end` excluded).
    pub start: usize,
    pub end: usize,
}

// Entries live in hash maps and are rarely moved; boxing values would cost a pointer chase
// on every lookup.
#[allow(clippy::large_enum_variant)]
#[derive(Debug)]
pub enum Entry {
    Value(Value),
    Macro(Rc<Macro>),
    /// Created by a `#read` that met the end of its file: `#ifdef` sees it, but it has no
    /// value to use ("uninitialized identifier").
    Uninitialized,
    /// A by-reference macro parameter: the entry `name` in table `table`.
    Ref {
        table: usize,
        name: Rc<str>,
    },
}

/// What an identifier names, as far as the interpreter's hot paths need to know: whether
/// to expand a macro, and a number's value. Everything else takes the general lookup.
#[derive(Clone, Debug)]
pub enum Class {
    Undeclared,
    Macro(Rc<Macro>),
    Numeric(Num),
    Other,
}

#[derive(Debug)]
pub struct Symbols {
    tables: Vec<FxHashMap<Rc<str>, Entry>>,
    /// The class of the identifier looked up last, keyed by its name's allocation: a token
    /// is looked up several times on its way through the interpreter (macro? string?
    /// number?), and the lexer gives equal names of a file one allocation. Every change
    /// to the tables clears it.
    memo: RefCell<Option<(Rc<str>, Class)>>,
    /// Emptied tables kept for reuse: a macro call pushes one, and allocating its hash
    /// table anew each time costs as much as the bindings.
    spare: Vec<FxHashMap<Rc<str>, Entry>>,
}

impl Default for Symbols {
    fn default() -> Self {
        Symbols {
            tables: vec![FxHashMap::default()],
            memo: RefCell::new(None),
            spare: Vec::new(),
        }
    }
}

impl Symbols {
    /// The class of `name`, from the memo when `name` is the very string looked up last.
    pub fn classify(&self, name: &str) -> Class {
        if let Some((key, class)) = &*self.memo.borrow() {
            if std::ptr::eq(key.as_ref(), name) {
                return class.clone();
            }
        }
        let Some((_, key, entry)) = self.find_below(self.tables.len(), name) else {
            return Class::Undeclared;
        };
        let class = match entry {
            Entry::Macro(m) => Class::Macro(m.clone()),
            Entry::Value(v) => Num::from_value(v).map_or(Class::Other, Class::Numeric),
            _ => Class::Other,
        };
        // A reference resolves to another name, which the memo's key could not stand for.
        if std::ptr::eq(key.as_ref(), name) {
            *self.memo.borrow_mut() = Some((key.clone(), class.clone()));
        }
        class
    }

    fn changed(&mut self) {
        *self.memo.get_mut() = None;
    }

    pub fn push(&mut self) {
        self.changed();
        self.tables.push(self.spare.pop().unwrap_or_default());
    }
    pub fn pop(&mut self) {
        self.changed();
        if self.tables.len() > 1 {
            if let Some(mut t) = self.tables.pop() {
                // A table that grew big (an include's) is not worth keeping around.
                if t.capacity() <= 64 && self.spare.len() < 64 {
                    t.clear();
                    self.spare.push(t);
                }
            }
        }
    }
    /// The index of the innermost table.
    pub fn top(&self) -> usize {
        self.tables.len() - 1
    }

    /// Where `name` lives after following references: `(table, name)`.
    pub fn locate(&self, name: &str) -> Option<(usize, Rc<str>)> {
        self.locate_below(self.tables.len(), name)
    }

    /// `locate` ignoring tables from `limit` on.
    fn locate_below(&self, limit: usize, name: &str) -> Option<(usize, Rc<str>)> {
        let (t, key, _) = self.find_below(limit, name)?;
        Some((t, key.clone()))
    }

    /// The entry `name` resolves to from below table `limit`, with its table and key; one
    /// hash lookup per table searched, plus one per reference followed.
    fn find_below(&self, limit: usize, name: &str) -> Option<(usize, &Rc<str>, &Entry)> {
        let tables = &self.tables[..limit.min(self.tables.len())];
        let (t, (key, entry)) = tables
            .iter()
            .enumerate()
            .rev()
            .find_map(|(t, m)| Some((t, m.get_key_value(name)?)))?;
        self.follow(t, key, entry)
    }

    fn resolve(&self, table: usize, name: Rc<str>) -> Option<(usize, Rc<str>)> {
        let (key, entry) = self.tables.get(table)?.get_key_value(&name)?;
        let (t, key, _) = self.follow(table, key, entry)?;
        Some((t, key.clone()))
    }

    /// Follows references from `entry` (key `key` in table `table`) to a real entry.
    fn follow<'s>(
        &'s self,
        mut table: usize,
        mut key: &'s Rc<str>,
        mut entry: &'s Entry,
    ) -> Option<(usize, &'s Rc<str>, &'s Entry)> {
        // Each reference points to a strictly outer table, so this terminates.
        loop {
            match entry {
                Entry::Ref { table: t, name: n } if *t < table => {
                    (key, entry) = self.tables.get(*t)?.get_key_value(n)?;
                    table = *t;
                }
                Entry::Ref { .. } => return None,
                _ => return Some((table, key, entry)),
            }
        }
    }

    pub fn entry(&self, name: &str) -> Option<&Entry> {
        let (_, _, e) = self.find_below(self.tables.len(), name)?;
        Some(e)
    }
    pub fn get(&self, name: &str) -> Option<&Value> {
        match self.entry(name)? {
            Entry::Value(v) => Some(v),
            _ => None,
        }
    }
    /// The value of `name` in table `depth` itself (after following a reference there).
    pub fn get_in(&self, depth: usize, name: &str) -> Option<&Value> {
        let (t, n) = self.resolve(depth.min(self.top()), Rc::from(name))?;
        match self.tables[t].get(&n)? {
            Entry::Value(v) => Some(v),
            _ => None,
        }
    }

    /// The value `name` has as seen from table `depth` (tables above it ignored).
    pub fn get_mut_at(&mut self, depth: usize, name: &str) -> Option<&mut Value> {
        self.changed();
        let (t, n) = self.locate_below(depth + 1, name)?;
        match self.tables[t].get_mut(&n)? {
            Entry::Value(v) => Some(v),
            _ => None,
        }
    }

    /// `#declare`: updates the innermost visible entry, else creates a global one.
    pub fn declare(&mut self, name: Rc<str>, entry: Entry) {
        self.declare_at(self.top(), name, entry);
    }

    /// `#declare` as seen from table `depth`: a declaration whose value came from a macro
    /// call must not land in that call's table, which is still open when the value ends.
    pub fn declare_at(&mut self, depth: usize, name: Rc<str>, entry: Entry) {
        self.changed();
        let (t, n) = self.locate_below(depth + 1, &name).unwrap_or((0, name));
        self.tables[t].insert(n, entry);
    }

    /// `#local`: creates or updates the entry in the innermost table (writing through a
    /// by-reference parameter).
    pub fn local(&mut self, name: Rc<str>, entry: Entry) {
        self.local_at(self.top(), name, entry);
    }

    /// `#local` into table `depth` (see `declare_at`).
    pub fn local_at(&mut self, depth: usize, name: Rc<str>, entry: Entry) {
        self.changed();
        let depth = depth.min(self.top());
        let (t, n) = self.resolve(depth, name.clone()).unwrap_or((depth, name));
        self.tables[t].insert(n, entry);
    }

    /// Binds a macro parameter in the innermost table without writing through.
    pub fn bind(&mut self, name: Rc<str>, entry: Entry) {
        self.changed();
        let top = self.top();
        self.tables[top].insert(name, entry);
    }

    /// `#undef`: removes the innermost entry called `name`; false when there is none.
    pub fn undef(&mut self, name: &str) -> bool {
        self.changed();
        let tables = self.tables.iter_mut().rev();
        tables.into_iter().any(|t| t.remove(name).is_some())
    }

    /// Every visible name, for "did you mean" suggestions.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.tables.iter().flat_map(|t| t.keys().map(|k| &**k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(v: f64) -> Entry {
        Entry::Value(Value::Float(v))
    }
    fn val(s: &Symbols, n: &str) -> f64 {
        match s.get(n) {
            Some(Value::Float(v)) => *v,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn declare_updates_innermost_existing_entry() {
        let mut s = Symbols::default();
        s.declare("X".into(), f(1.0));
        s.push();
        s.local("X".into(), f(2.0));
        s.declare("X".into(), f(3.0));
        assert_eq!(val(&s, "X"), 3.0);
        s.declare("Y".into(), f(4.0));
        s.pop();
        assert_eq!(val(&s, "X"), 1.0);
        assert_eq!(val(&s, "Y"), 4.0);
    }

    #[test]
    fn references_write_through() {
        let mut s = Symbols::default();
        s.declare("Q".into(), f(1.0));
        s.push();
        s.bind(
            "P".into(),
            Entry::Ref {
                table: 0,
                name: "Q".into(),
            },
        );
        s.declare("P".into(), f(2.0));
        assert_eq!(val(&s, "P"), 2.0);
        s.local("P".into(), f(5.0));
        s.pop();
        assert_eq!(val(&s, "Q"), 5.0);
        assert!(s.undef("Q"));
        assert!(s.get("Q").is_none());
    }
}
