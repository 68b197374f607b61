//! Multi-modular lifting: Chinese remaindering of the images of one basis
//! modulo several primes, and rational reconstruction of each coefficient
//! (Wang's half-extended Euclidean algorithm, bound `2·max(|a|, b)² < M`).
//!
//! Generic over the backend's big integers ([`BigInteger`], the
//! [`RationalField::Int`](crate::field::RationalField::Int) of the field),
//! so each backend lifts on its own arithmetic.
//!
//! Canonical form of a [`Lift`]: per basis element a map from monomial to
//! the residue in `0..M`, `M` the product of the primes used; a monomial
//! missing from one image has residue 0 there. A reconstructed coefficient
//! is a pair `(r, s)` with `s > 0` and `gcd(r, s) = 1`, so `==` on pairs
//! is equality of the rationals `r / s`.

use super::modp::Terms;
use crate::field::BigInteger;
use crate::poly::mono::Mono;
use std::collections::BTreeMap;

/// A reconstructed coefficient `r / s`: numerator `r`, denominator `s > 0`,
/// coprime.
pub(super) type Frac<I> = (I, I);

/// A reconstructed basis: per element its terms, monomial and coefficient.
pub(super) type Basis<I> = Vec<Vec<(Mono, Frac<I>)>>;

/// The images of one basis modulo the primes seen so far, combined.
#[derive(Clone, Debug)]
pub(super) struct Lift<I: BigInteger> {
    modulus: I,
    elems: Vec<BTreeMap<u128, I>>,
    /// The coefficient (element, monomial) that failed the last
    /// reconstruction: tried first, since until the modulus outgrows the
    /// largest coefficient that one almost always fails again.
    hint: Option<(usize, u128)>,
}

/// `1 / a mod p` for `a ≠ 0` and a prime `p < 2^31`.
fn inv_mod(a: u64, p: u64) -> u64 {
    let (mut base, mut e, mut acc) = (a % p, p - 2, 1u64);
    while e > 0 {
        if e & 1 == 1 {
            acc = acc * base % p;
        }
        base = base * base % p;
        e >>= 1;
    }
    acc
}

impl<I: BigInteger> Lift<I> {
    /// The lift of a single image modulo `p`.
    pub(super) fn new(image: &[Terms], p: u64) -> Lift<I> {
        let elems = image.iter().map(|g| g.iter().map(|&(m, c)| (m.0, I::from_u64(c))).collect()).collect();
        Lift { modulus: I::from_u64(p), elems, hint: None }
    }

    /// The number of bits of the modulus.
    pub(super) fn modulus_bits(&self) -> u64 {
        self.modulus.bits()
    }

    /// Combine with the image modulo a new prime `p` (same leading
    /// monomials, same number of elements: the caller groups images).
    pub(super) fn add(&mut self, image: &[Terms], p: u64) {
        debug_assert_eq!(image.len(), self.elems.len());
        let minv = inv_mod(self.modulus.mod_u64(p), p);
        for (acc, g) in self.elems.iter_mut().zip(image) {
            let new: BTreeMap<u128, u64> = g.iter().map(|&(m, c)| (m.0, c)).collect();
            // Monomials only in the new image start from residue 0.
            for m in new.keys() {
                acc.entry(*m).or_insert_with(I::zero);
            }
            for (m, a) in acc.iter_mut() {
                let b = new.get(m).copied().unwrap_or(0);
                let ar = a.mod_u64(p);
                let t = (b + p - ar) % p * minv % p;
                if t != 0 {
                    a.add_mul_assign(&self.modulus, &I::from_u64(t));
                }
            }
        }
        self.modulus.mul_assign(&I::from_u64(p));
    }

    /// Every coefficient reconstructed as a rational, or `None` when one
    /// has no reconstruction within the bound yet. Zero coefficients are
    /// dropped. The coefficient that failed last time is tried first, so a
    /// failing attempt usually costs one reconstruction, not all of them.
    pub(super) fn reconstruct(&mut self) -> Option<Basis<I>> {
        let bound = Bound::new(&self.modulus);
        if let Some((e, m)) = self.hint {
            if let Some(a) = self.elems[e].get(&m) {
                if !a.is_zero() && ratrecon_within(a, &self.modulus, &bound).is_none() {
                    return None;
                }
            }
        }
        let one = I::one();
        let mut out = Vec::with_capacity(self.elems.len());
        for (e, g) in self.elems.iter().enumerate() {
            let mut terms = Vec::with_capacity(g.len());
            // The lcm of the denominators found so far in this element, and
            // whether it is a unit modulo M.
            let mut den = I::one();
            let mut den_unit = true;
            for (m, a) in g {
                if a.is_zero() {
                    continue;
                }
                let known = if den_unit && den != one { self.with_denominator(a, &den, &bound) } else { None };
                let Some(f) = known.or_else(|| ratrecon_within(a, &self.modulus, &bound)) else {
                    self.hint = Some((e, *m));
                    return None;
                };
                if !den.divisible_by(&f.1) {
                    let h = den.gcd(&f.1);
                    den = den.mul(&f.1.div_exact(&h));
                    den_unit = den.gcd(&self.modulus) == one;
                }
                terms.push((Mono(*m), f));
            }
            out.push(terms);
        }
        Some(out)
    }

    /// The reconstruction of `a` when its denominator divides `den` (a unit
    /// modulo M): `x = a·den mod M` in the symmetric range is then the
    /// numerator over `den`, and `x / den` in lowest terms, when both parts
    /// are within the bound, is the unique reconstruction within the bound
    /// — the one the Euclidean algorithm finds, at the cost of one product and one
    /// division instead of a Euclidean algorithm. `None` when it is not
    /// within the bound (the caller then runs the Euclidean algorithm).
    fn with_denominator(&self, a: &I, den: &I, bound: &Bound<I>) -> Option<Frac<I>> {
        let mut x = a.mul(den).modulo(&self.modulus);
        if !bound.fits(&x) {
            x = x.sub(&self.modulus);
            if !bound.fits(&x) {
                return None;
            }
        }
        let h = x.gcd(den);
        let s = den.div_exact(&h);
        if !bound.fits(&s) {
            return None;
        }
        Some((x.div_exact(&h), s))
    }
}

/// The reconstruction bound of a modulus `m`: `|x| ≤ b` exactly when
/// `2x² < m`, with `b = ⌊√⌊(m − 1)/2⌋⌋` (so each test is a comparison, not
/// a square).
struct Bound<I> {
    b: I,
    neg_b: I,
}

impl<I: BigInteger> Bound<I> {
    fn new(m: &I) -> Bound<I> {
        let b = m.sub(&I::one()).shr(1).floor_sqrt();
        Bound { neg_b: b.neg(), b }
    }
    #[inline]
    fn fits(&self, x: &I) -> bool {
        *x <= self.b && *x >= self.neg_b
    }
}

/// The rational `r / s` with `r ≡ s·u (mod m)`, `2r² < m`, `0 < s`,
/// `2s² < m` and `gcd(r, s) = 1`, if there is one (`u` in `[0, m)`), with
/// the bound of `m` computed once.
fn ratrecon_within<I: BigInteger>(u: &I, m: &I, bound: &Bound<I>) -> Option<Frac<I>> {
    let fits = |x: &I| bound.fits(x);
    if fits(u) {
        return Some((u.clone(), I::one()));
    }
    let neg = u.sub(m);
    if fits(&neg) {
        return Some((neg, I::one()));
    }
    // The remainders r stay nonnegative (r0 = m > 0, r1 = u ≥ 0), so the
    // floor quotient is the Euclidean one.
    let (mut r0, mut r1) = (m.clone(), u.clone());
    let (mut s0, mut s1) = (I::zero(), I::one());
    while !fits(&r1) {
        if r1.is_zero() {
            return None;
        }
        let r2 = r0.modulo(&r1);
        let q = r0.sub(&r2).div_exact(&r1);
        let mut s2 = s0;
        s2.sub_mul_assign(&q, &s1);
        r0 = std::mem::replace(&mut r1, r2);
        s0 = std::mem::replace(&mut s1, s2);
    }
    if s1.is_zero() || !fits(&s1) {
        return None;
    }
    if r1.gcd(&s1) != I::one() {
        return None;
    }
    if s1.is_negative() {
        Some((r1.neg(), s1.neg()))
    } else {
        Some((r1, s1))
    }
}
