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
#[derive(Clone, Debug, Default)]
pub enum Class {
    #[default]
    Undeclared,
    Macro(Rc<Macro>),
    Numeric(Num),
    Other,
}

/// Slots of the class cache (a power of two).
const CACHE_SLOTS: usize = 128;

#[derive(Debug)]
pub struct Symbols {
    tables: Vec<FxHashMap<Rc<str>, Entry>>,
    /// The classes of recently looked-up identifiers, one slot per hash of the name: a
    /// token is looked up several times on its way through the interpreter (macro?
    /// string? number?), and a loop body reads the same few names on every pass. Only
    /// names that resolve to an entry of their own are cached (not a by-reference
    /// parameter of another name), so a change to a name's entries can only make that
    /// name's slot stale; it clears that slot, and popping a table clears its names'.
    cache: RefCell<Vec<Cached>>,
    /// Slots filled under another generation are empty: clearing them all is a bump.
    generation: u64,
    /// Emptied tables kept for reuse: a macro call pushes one, and allocating its hash
    /// table anew each time costs as much as the bindings.
    spare: Vec<FxHashMap<Rc<str>, Entry>>,
}

impl Default for Symbols {
    fn default() -> Self {
        Symbols {
            tables: vec![FxHashMap::default()],
            cache: RefCell::new(vec![Cached::default(); CACHE_SLOTS]),
            generation: 1,
            spare: Vec::new(),
        }
    }
}

/// One slot of the class cache.
#[derive(Clone, Debug, Default)]
struct Cached {
    generation: u64,
    key: Option<Rc<str>>,
    class: Class,
}

/// Caches the class of `entry`, which is becoming the entry that lookups of `name` find
/// (it is going into the innermost table that has `name`): a loop or a macro body reads
/// the name again right away.
fn cache_class(cache: &mut [Cached], generation: u64, name: &Rc<str>, entry: &Entry) {
    let class = match entry {
        Entry::Value(v) => Num::from_value(v).map_or(Class::Other, Class::Numeric),
        Entry::Macro(m) => Class::Macro(m.clone()),
        Entry::Uninitialized => Class::Other,
        // A reference stands for another name's entry: the slot stays empty.
        Entry::Ref { .. } => {
            cache[slot(name)].generation = 0;
            return;
        }
    };
    cache[slot(name)] = Cached {
        generation,
        key: Some(name.clone()),
        class,
    };
}

/// The cache slot of `name`: from its length and its first, second and last bytes, which
/// tell a scene's few hot names apart about as well as a full hash and cost far less.
/// They are mixed by a multiplication whose top bits pick the slot, so that one-letter
/// names (macro parameters, loop counters) do not crowd into a few slots.
fn slot(name: &str) -> usize {
    let b = name.as_bytes();
    let byte = |i: Option<&u8>| u64::from(i.copied().unwrap_or(0));
    let key = b.len() as u64 | byte(b.first()) << 16 | byte(b.get(1)) << 24 | byte(b.last()) << 32;
    let h = key.wrapping_mul(0x9e37_79b9_7f4a_7c15);
    (h >> (64 - CACHE_SLOTS.trailing_zeros())) as usize
}

impl Symbols {
    /// The class of `name`, from the cache when it holds it.
    #[cfg(test)]
    pub fn classify(&self, name: &str) -> Class {
        self.with_class(name, Class::clone)
    }
    /// Whether `name` is declared as something other than a macro or a number.
    pub fn is_other(&self, name: &str) -> bool {
        self.with_class(name, |c| matches!(c, Class::Other))
    }
    /// The value of `name` if it is a number.
    pub fn numeric(&self, name: &str) -> Option<Num> {
        self.with_class(name, |c| match c {
            Class::Numeric(n) => Some(*n),
            _ => None,
        })
    }
    /// The macro `name` names, if it names one.
    pub fn macro_named(&self, name: &str) -> Option<Rc<Macro>> {
        self.with_class(name, |c| match c {
            Class::Macro(m) => Some(m.clone()),
            _ => None,
        })
    }

    /// `f` of the class of `name`: the hot paths ask several questions of the same few
    /// names, and answering from a borrowed class spares copying it.
    #[inline]
    fn with_class<R>(&self, name: &str, f: impl FnOnce(&Class) -> R) -> R {
        let i = slot(name);
        {
            let cache = self.cache.borrow();
            let c = &cache[i];
            let hit = |k: &str| std::ptr::eq(k, name) || k == name;
            if c.generation == self.generation && c.key.as_deref().is_some_and(hit) {
                return f(&c.class);
            }
        }
        self.with_class_uncached(i, name, f)
    }

    /// `with_class` looking `name` up in the tables (and filling cache slot `i`).
    #[inline(never)]
    fn with_class_uncached<R>(&self, i: usize, name: &str, f: impl FnOnce(&Class) -> R) -> R {
        let Some((_, key, entry)) = self.find_below(self.tables.len(), name) else {
            return f(&Class::Undeclared);
        };
        let class = match entry {
            Entry::Macro(m) => Class::Macro(m.clone()),
            Entry::Value(v) => Num::from_value(v).map_or(Class::Other, Class::Numeric),
            _ => Class::Other,
        };
        let r = f(&class);
        // A reference resolves to another name, which the cache's key could not stand for.
        if std::ptr::eq(key.as_ref(), name) || **key == *name {
            self.cache.borrow_mut()[i] = Cached {
                generation: self.generation,
                key: Some(key.clone()),
                class,
            };
        }
        r
    }

    /// Forgets the cached class of `name`, whose entries are changing.
    fn changed(&mut self, name: &str) {
        self.cache.get_mut()[slot(name)].generation = 0;
    }

    /// A new, empty table changes no name's class.
    pub fn push(&mut self) {
        self.tables.push(self.spare.pop().unwrap_or_default());
    }
    pub fn pop(&mut self) {
        if self.tables.len() > 1 {
            if let Some(mut t) = self.tables.pop() {
                if t.len() > CACHE_SLOTS / 4 {
                    self.generation += 1;
                } else {
                    t.keys()
                        .for_each(|k| self.cache.get_mut()[slot(k)].generation = 0);
                }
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
        self.changed(name);
        let (t, n) = self.locate_below(depth + 1, name)?;
        self.changed(&n);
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
        self.changed(&name);
        let limit = (depth + 1).min(self.tables.len());
        // The common case, an entry that is not a reference, in one lookup per table.
        let innermost = limit == self.tables.len();
        for t in self.tables[..limit].iter_mut().rev() {
            match t.get_mut(&*name) {
                Some(Entry::Ref { .. }) => break,
                Some(e) => {
                    if innermost {
                        cache_class(self.cache.get_mut(), self.generation, &name, &entry);
                    }
                    *e = entry;
                    return;
                }
                None => {}
            }
        }
        let (t, n) = self.locate_below(limit, &name).unwrap_or((0, name));
        self.changed(&n);
        self.tables[t].insert(n, entry);
    }

    /// `#local`: creates or updates the entry in the innermost table (writing through a
    /// by-reference parameter).
    pub fn local(&mut self, name: Rc<str>, entry: Entry) {
        self.local_at(self.top(), name, entry);
    }

    /// `#local` into table `depth` (see `declare_at`).
    pub fn local_at(&mut self, depth: usize, name: Rc<str>, entry: Entry) {
        self.changed(&name);
        let depth = depth.min(self.top());
        let innermost = depth == self.top();
        match self.tables[depth].get_mut(&*name) {
            Some(Entry::Ref { .. }) => {}
            Some(e) => {
                if innermost {
                    cache_class(self.cache.get_mut(), self.generation, &name, &entry);
                }
                *e = entry;
                return;
            }
            None => {
                if innermost {
                    cache_class(self.cache.get_mut(), self.generation, &name, &entry);
                }
                self.tables[depth].insert(name, entry);
                return;
            }
        }
        let (t, n) = self.resolve(depth, name.clone()).unwrap_or((depth, name));
        self.changed(&n);
        self.tables[t].insert(n, entry);
    }

    /// Binds a macro parameter in the innermost table (never through a reference the
    /// name has further out).
    pub fn bind(&mut self, name: Rc<str>, entry: Entry) {
        cache_class(self.cache.get_mut(), self.generation, &name, &entry);
        let top = self.top();
        self.tables[top].insert(name, entry);
    }

    /// `#undef`: removes the innermost entry called `name`; false when there is none.
    pub fn undef(&mut self, name: &str) -> bool {
        self.changed(name);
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

    fn class_value(s: &Symbols, n: &str) -> Option<f64> {
        match s.classify(n) {
            Class::Numeric(v) => Some(v.c[0]),
            _ => None,
        }
    }

    #[test]
    fn cached_classes_follow_every_change() {
        let mut s = Symbols::default();
        let (x, y): (Rc<str>, Rc<str>) = ("X".into(), "Y".into());
        s.declare(x.clone(), f(1.0));
        s.declare(y.clone(), f(7.0));
        assert_eq!(class_value(&s, "X"), Some(1.0));
        assert_eq!(class_value(&s, &x), Some(1.0));
        s.declare("X".into(), f(2.0));
        assert_eq!(class_value(&s, &x), Some(2.0));
        assert_eq!(class_value(&s, &y), Some(7.0));
        s.push();
        s.local(x.clone(), Entry::Value(Value::Str("s".into())));
        assert!(matches!(s.classify(&x), Class::Other));
        s.bind(
            "P".into(),
            Entry::Ref {
                table: 0,
                name: y.clone(),
            },
        );
        assert_eq!(class_value(&s, "P"), Some(7.0));
        // A change to the referenced name shows through the reference.
        s.declare(y.clone(), f(8.0));
        assert_eq!(class_value(&s, "P"), Some(8.0));
        s.pop();
        assert_eq!(class_value(&s, &x), Some(2.0));
        assert!(matches!(s.classify("P"), Class::Undeclared));
        assert!(s.undef("X"));
        assert!(matches!(s.classify(&x), Class::Undeclared));
        // A parameter bound by reference to an outer entry of the same name.
        s.declare(x.clone(), f(3.0));
        assert_eq!(class_value(&s, &x), Some(3.0));
        s.push();
        s.bind(
            x.clone(),
            Entry::Ref {
                table: 0,
                name: x.clone(),
            },
        );
        assert_eq!(class_value(&s, &x), Some(3.0));
        s.local(x.clone(), f(4.0));
        assert_eq!(class_value(&s, &x), Some(4.0));
        s.bind(x.clone(), f(5.0));
        assert_eq!(class_value(&s, &x), Some(5.0));
        s.pop();
        assert_eq!(class_value(&s, &x), Some(4.0));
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
