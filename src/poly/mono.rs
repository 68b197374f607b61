//! Packed monomials: the exponent vector of a term, packed into one `u128`.
//!
//! A ring with `n` variables gives each exponent `bits = min(32, 128 / n)`
//! bits; variable 0 occupies the most significant field, so that comparing
//! two packed words as integers is the lexicographic order with
//! x0 > x1 > … . Multiplying monomials is adding words, which is exact as
//! long as no field overflows; the polynomial ring checks degrees before it
//! multiplies, so no carry ever crosses a field.

use std::cmp::Ordering;

/// A packed exponent vector. Its meaning (field width, number of fields)
/// belongs to the ring that made it; on its own it is plain data.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Mono(pub(crate) u128);

/// A monomial order. Terms of a polynomial are stored in descending order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Order {
    /// Lexicographic with x0 > x1 > … .
    Lex,
    /// Graded reverse lexicographic (total degree first, then the smaller
    /// exponent of the last variable wins).
    Grevlex,
    /// A block (elimination) order: grevlex on the first `first` variables,
    /// then, to break ties, grevlex on the remaining ones. Any monomial
    /// involving the first block is larger than every monomial free of it,
    /// which is what elimination of those variables needs.
    Block {
        /// Number of variables in the first block.
        first: u8,
    },
}

/// The packing layout of a ring's monomials.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Layout {
    /// Number of variables.
    pub n: usize,
    /// Bits per exponent.
    pub bits: u32,
}

/// The largest number of variables a ring may have (4 bits per exponent).
pub const MAX_VARS: usize = 32;

impl Layout {
    pub fn new(n: usize) -> Layout {
        let bits = if n == 0 { 32 } else { (128 / n as u32).min(32) };
        Layout { n, bits }
    }
    /// The largest exponent one variable may carry.
    #[inline]
    pub fn max_exp(&self) -> u64 {
        (1u64 << self.bits) - 1
    }
    #[inline]
    pub(crate) fn shift(&self, i: usize) -> u32 {
        128 - self.bits * (i as u32 + 1)
    }
    /// Exponent of variable `i` in `m`.
    #[inline]
    pub fn exp(&self, m: Mono, i: usize) -> u32 {
        ((m.0 >> self.shift(i)) as u64 & self.max_exp()) as u32
    }
    /// Pack an exponent vector; the caller has checked each entry against
    /// [`Layout::max_exp`].
    pub fn pack(&self, exps: &[u32]) -> Mono {
        debug_assert_eq!(exps.len(), self.n);
        let mut w = 0u128;
        for (i, &e) in exps.iter().enumerate() {
            debug_assert!(e as u64 <= self.max_exp());
            w |= (e as u128) << self.shift(i);
        }
        Mono(w)
    }
    /// Unpack into an exponent vector.
    pub fn unpack(&self, m: Mono) -> Vec<u32> {
        (0..self.n).map(|i| self.exp(m, i)).collect()
    }
    /// Total degree.
    #[inline]
    pub fn degree(&self, m: Mono) -> u64 {
        (0..self.n).map(|i| self.exp(m, i) as u64).sum()
    }
    /// `m` with the exponent of variable `i` replaced by `e`.
    pub fn with_exp(&self, m: Mono, i: usize, e: u32) -> Mono {
        let s = self.shift(i);
        let mask = (self.max_exp() as u128) << s;
        Mono((m.0 & !mask) | ((e as u128) << s))
    }
    /// Whether `a` divides `b` (every exponent of `a` at most that of `b`).
    #[inline]
    pub fn divides(&self, a: Mono, b: Mono) -> bool {
        (0..self.n).all(|i| self.exp(a, i) <= self.exp(b, i))
    }
    /// `b / a`, for `a` dividing `b`.
    #[inline]
    pub fn quotient(&self, b: Mono, a: Mono) -> Mono {
        Mono(b.0 - a.0)
    }
    /// Compare in the given order.
    #[inline]
    pub fn cmp(&self, order: Order, a: Mono, b: Mono) -> Ordering {
        match order {
            Order::Lex => a.0.cmp(&b.0),
            Order::Grevlex => self.grevlex_range(a, b, 0, self.n),
            Order::Block { first } => {
                let k = (first as usize).min(self.n);
                self.grevlex_range(a, b, 0, k).then_with(|| self.grevlex_range(a, b, k, self.n))
            }
        }
    }
    /// Grevlex comparison restricted to the variables `lo..hi`.
    #[inline]
    fn grevlex_range(&self, a: Mono, b: Mono, lo: usize, hi: usize) -> Ordering {
        if lo >= hi {
            return Ordering::Equal;
        }
        let deg = |m: Mono| (lo..hi).map(|i| self.exp(m, i) as u64).sum::<u64>();
        let (da, db) = (deg(a), deg(b));
        if da != db {
            return da.cmp(&db);
        }
        // The last variable of lo..hi where the exponents differ is the one
        // whose field holds the lowest differing bit of the fields lo..hi
        // (variable hi − 1 has the least significant of them).
        let top = self.shift(lo) + self.bits;
        let bottom = self.shift(hi - 1);
        let window = (if top >= 128 { !0u128 } else { (1u128 << top) - 1 }) & (!0u128 << bottom);
        let diff = (a.0 ^ b.0) & window;
        if diff == 0 {
            return Ordering::Equal;
        }
        let i = hi - 1 - ((diff.trailing_zeros() - bottom) / self.bits) as usize;
        self.exp(b, i).cmp(&self.exp(a, i))
    }
}
