//! The list of interiors a ray is inside (innermost last), kept in a fixed array so rays
//! can be copied without allocating; plus interior fading (§2.5).

use crate::colour::Rgb;
use lang::ast::Interior;

const CAPACITY: usize = 16;

#[derive(Clone, Copy, Debug, Default)]
pub struct InteriorList {
    ids: [u32; CAPACITY],
    len: u8,
}

impl PartialEq for InteriorList {
    fn eq(&self, o: &InteriorList) -> bool {
        self.ids() == o.ids()
    }
}
impl Eq for InteriorList {}

impl InteriorList {
    pub fn from_ids(ids: &[u32]) -> InteriorList {
        let mut l = InteriorList::default();
        for &id in ids {
            l.push(id);
        }
        l
    }
    /// Outermost first.
    pub fn ids(&self) -> &[u32] {
        &self.ids[..self.len as usize]
    }
    pub fn len(&self) -> usize {
        self.len as usize
    }
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    pub fn last(&self) -> Option<u32> {
        self.len.checked_sub(1).map(|i| self.ids[i as usize])
    }
    pub fn contains(&self, id: u32) -> bool {
        self.ids().contains(&id)
    }
    /// Adds `id` as the innermost interior; beyond the capacity the list stops growing,
    /// which only matters for absurdly deep nesting.
    pub fn push(&mut self, id: u32) {
        if (self.len as usize) < CAPACITY {
            self.ids[self.len as usize] = id;
            self.len += 1;
        }
    }
    /// Removes the innermost occurrence of `id`; false if absent.
    pub fn remove(&mut self, id: u32) -> bool {
        let n = self.len as usize;
        match self.ids[..n].iter().rposition(|&x| x == id) {
            Some(i) => {
                self.ids.copy_within(i + 1..n, i);
                self.len -= 1;
                true
            }
            None => false,
        }
    }
}

/// Attenuation of light that travelled `depth` inside `interior`; `shadow` rays also
/// require a positive `fade_power` (ComputeShadowTexture).
pub fn fade(interior: &Interior, depth: f64, shadow: bool) -> Rgb {
    let fd = interior.fade_distance;
    if fd.abs() <= 1e-10 || (shadow && interior.fade_power <= 0.0) {
        return Rgb::WHITE;
    }
    let fc = Rgb::of(&interior.fade_colour);
    if interior.fade_power >= 1000.0 {
        let k = depth / fd;
        (Rgb::WHITE - fc).map(|c| (-c * k).exp())
    } else {
        let k = 1.0 + (depth / fd).powf(interior.fade_power);
        fc + (Rgb::WHITE - fc) * (1.0 / k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lang::ast::Colour;

    #[test]
    fn push_remove_innermost() {
        let mut l = InteriorList::from_ids(&[1, 2, 1]);
        assert_eq!(l.last(), Some(1));
        assert!(l.remove(1));
        assert_eq!(l, InteriorList::from_ids(&[1, 2]));
        assert!(!l.remove(7));
    }

    #[test]
    fn fade_distance_alone_halves_towards_fade_colour() {
        let i = Interior {
            fade_distance: 2.0,
            fade_colour: Colour::rgb(1.0, 0.5, 0.0),
            ..Interior::default()
        };
        let f = fade(&i, 2.0, false);
        assert!((f.g - 0.75).abs() < 1e-12 && (f.b - 0.5).abs() < 1e-12);
        assert_eq!(fade(&i, 2.0, true), Rgb::WHITE);
    }
}
