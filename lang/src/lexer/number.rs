//! Decimal literals to f64 without `str::parse` when that is safe (Clinger's fast path):
//! a mesh2 of a million triangles has millions of them, and most have few digits. The
//! result is the correctly rounded value, so it is bit for bit what `str::parse` gives;
//! the lexer falls back to `str::parse` for every other literal.

/// Powers of ten that an f64 holds exactly.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Mantissas up to this are exact in an f64.
const MAX_EXACT: u64 = 1 << 53;

/// The digits of a literal, before and after its point, as one integer.
#[derive(Default)]
pub(super) struct Digits {
    value: u64,
    /// Digits seen; past 19 `value` may have wrapped and is not used.
    count: u32,
}

impl Digits {
    pub fn push(&mut self, d: u8) {
        self.value = self
            .value
            .wrapping_mul(10)
            .wrapping_add(u64::from(d - b'0'));
        self.count += 1;
    }

    /// The digits as an integer, if they fit.
    pub fn int(&self) -> Option<u64> {
        (self.count <= 19).then_some(self.value)
    }

    /// The digits times 10^`exp10`, when one exact operand times or divided by another
    /// gives it: the operation then rounds the exact value once, correctly.
    pub fn fast_value(&self, exp10: i64) -> Option<f64> {
        let m = self.int().filter(|&m| m <= MAX_EXACT)? as f64;
        let pow = POW10.get(exp10.unsigned_abs() as usize)?;
        Some(if exp10 >= 0 { m * pow } else { m / pow })
    }
}

#[cfg(test)]
mod tests {
    use super::Digits;

    /// The fast value of a literal `int.frac` × 10^`exp`, if it has one.
    fn fast(int: &str, frac: &str, exp: i64) -> Option<f64> {
        let mut d = Digits::default();
        int.bytes().chain(frac.bytes()).for_each(|b| d.push(b));
        d.fast_value(exp - frac.len() as i64)
    }

    #[test]
    fn fast_values_are_those_of_str_parse() {
        // A deterministic spread of literals: short and long, with and without exponents.
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut hits = 0;
        for _ in 0..200_000 {
            let r = next();
            let int = (r % 10u64.pow((r >> 8) as u32 % 12)).to_string();
            let width = (r >> 16) as usize % 18;
            let frac = format!("{:0width$}", (r >> 20) % 10u64.pow(width as u32));
            let exp = ((r >> 40) % 61) as i64 - 30;
            let text = format!("{int}.{frac}e{exp}");
            if let Some(v) = fast(&int, &frac, exp) {
                hits += 1;
                assert_eq!(
                    v.to_bits(),
                    text.parse::<f64>().unwrap().to_bits(),
                    "{text}"
                );
            }
        }
        assert!(hits > 50_000, "{hits}");
    }

    #[test]
    fn long_or_far_literals_are_left_to_str_parse() {
        assert_eq!(fast("9007199254740993", "", 0), None);
        assert_eq!(fast("1", "", 23), None);
        assert_eq!(fast("1", "", -23), None);
        assert_eq!(fast("0", "00000000000000000001", 0), None);
        assert_eq!(fast("4", "9900", 0), Some(4.99));
        assert_eq!(fast("0", "0000", 0).map(f64::to_bits), Some(0));
    }
}
