//! The world's material table while it is built. Objects get their material ids as the
//! build meets them, but their textures are compiled together at the end, in parallel:
//! with one texture per object (10,000 spheres) compiling them was half of the build.
//! Their warnings go back where a serial build would have put them, so the list is the
//! same whatever the thread count.

use super::Warnings;
use crate::material::Material;
use crate::noise_patterns::NoiseContext;
use lang::ast;
use lang::diag::Diagnostic;
use rayon::prelude::*;
use std::sync::Arc;

pub(super) struct MaterialTable<'s> {
    slots: Vec<Slot<'s>>,
    /// Warnings of deferred materials compiled so far: where they go in the build's
    /// warning list, the material's id, and the warnings.
    held: Vec<(usize, u32, Vec<Diagnostic>)>,
}

enum Slot<'s> {
    Ready(Material),
    Deferred {
        texture: &'s [ast::Texture],
        interior: Option<&'s [ast::Texture]>,
        /// The length of the warning list when the material was asked for.
        at: usize,
    },
}

impl<'s> MaterialTable<'s> {
    pub(super) fn new() -> MaterialTable<'s> {
        MaterialTable {
            slots: Vec::new(),
            held: Vec::new(),
        }
    }

    /// Adds a compiled material; returns its id.
    pub(super) fn push(&mut self, m: Material) -> u32 {
        self.slots.push(Slot::Ready(m));
        self.slots.len() as u32 - 1
    }

    /// Adds the material of `texture` (and `interior`) to be compiled later; `at` is the
    /// number of warnings so far. Returns its id.
    pub(super) fn defer(
        &mut self,
        texture: &'s [ast::Texture],
        interior: Option<&'s [ast::Texture]>,
        at: usize,
    ) -> u32 {
        self.slots.push(Slot::Deferred {
            texture,
            interior,
            at,
        });
        self.slots.len() as u32 - 1
    }

    /// Material `id`, compiled now if it was deferred.
    pub(super) fn get(&mut self, id: u32, noise: &Arc<NoiseContext>) -> &Material {
        let slot = &mut self.slots[id as usize];
        if let Slot::Deferred {
            texture,
            interior,
            at,
        } = *slot
        {
            let (m, ws) = compile(texture, interior, noise);
            self.held.push((at, id, ws));
            *slot = Slot::Ready(m);
        }
        match slot {
            Slot::Ready(m) => m,
            Slot::Deferred { .. } => unreachable!("compiled above"),
        }
    }

    /// Compiles the deferred materials in parallel and merges their warnings into
    /// `warnings`; returns the materials by id.
    pub(super) fn finish(
        mut self,
        noise: &Arc<NoiseContext>,
        warnings: &mut Warnings,
    ) -> Vec<Material> {
        let compiled: Vec<Option<(Material, Vec<Diagnostic>)>> = self
            .slots
            .par_iter()
            .map(|slot| match *slot {
                Slot::Ready(_) => None,
                Slot::Deferred {
                    texture, interior, ..
                } => Some(compile(texture, interior, noise)),
            })
            .collect();
        let mut materials = Vec::with_capacity(self.slots.len());
        for (id, (slot, done)) in self.slots.into_iter().zip(compiled).enumerate() {
            match (slot, done) {
                (Slot::Deferred { at, .. }, Some((m, ws))) => {
                    self.held.push((at, id as u32, ws));
                    materials.push(m);
                }
                (Slot::Ready(m), _) => materials.push(m),
                (Slot::Deferred { .. }, None) => unreachable!("every deferred slot compiled"),
            }
        }
        merge_held(warnings, self.held);
        materials
    }
}

fn compile(
    texture: &[ast::Texture],
    interior: Option<&[ast::Texture]>,
    noise: &Arc<NoiseContext>,
) -> (Material, Vec<Diagnostic>) {
    let mut ws = Vec::new();
    let m = Material::compile(texture, interior, noise, &mut ws);
    (m, ws)
}

/// Inserts each held list of warnings before the entry of `warnings` it was asked for
/// at, in the order the materials were asked for. Keeping the first of equal warnings in
/// that order keeps the same ones a serial build keeps: the first occurrence in the full
/// sequence is either a held warning or already the first among the others.
fn merge_held(warnings: &mut Warnings, mut held: Vec<(usize, u32, Vec<Diagnostic>)>) {
    if held.iter().all(|(_, _, ws)| ws.is_empty()) {
        return;
    }
    held.sort_by_key(|&(at, id, _)| (at, id));
    let others = std::mem::take(warnings).list;
    let mut held = held.into_iter().peekable();
    for (i, d) in others.into_iter().enumerate() {
        while let Some((_, _, ws)) = held.next_if(|h| h.0 <= i) {
            warnings.absorb(ws, None);
        }
        warnings.add(d);
    }
    for (_, _, ws) in held {
        warnings.absorb(ws, None);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn warning(text: &str) -> Diagnostic {
        Diagnostic::warning(text.to_string(), None)
    }

    fn messages(w: &Warnings) -> Vec<&str> {
        w.list.iter().map(|d| d.message.as_str()).collect()
    }

    #[test]
    fn held_warnings_go_where_they_were_asked_for_and_duplicates_keep_the_first() {
        let mut w = Warnings::default();
        for m in ["a", "b", "c"] {
            w.add(warning(m));
        }
        let held = vec![
            (3, 4, vec![warning("z")]),
            (1, 2, vec![warning("x"), warning("c")]),
            (1, 1, vec![warning("w")]),
            (0, 0, vec![warning("b")]),
        ];
        merge_held(&mut w, held);
        assert_eq!(messages(&w), ["b", "a", "w", "x", "c", "z"]);
    }
}
