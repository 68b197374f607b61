//! Multi-modular lifting: Chinese remaindering of the images of one basis
//! modulo several primes, and rational reconstruction of each coefficient
//! (Wang's half-extended Euclidean algorithm, bound `2·max(|a|, b)² < M`).
//!
//! Canonical form of a [`Lift`]: per basis element a map from monomial to
//! the residue in `0..M`, `M` the product of the primes used; a monomial
//! missing from one image has residue 0 there.

use super::modp::Terms;
use crate::poly::mono::Mono;
use malachite_base::num::arithmetic::traits::Gcd;
use malachite_base::num::basic::traits::{One, Zero};
use malachite_base::num::logic::traits::SignificantBits;
use malachite_nz::integer::Integer;
use malachite_nz::natural::Natural;
use malachite_q::Rational;
use std::collections::BTreeMap;

/// The images of one basis modulo the primes seen so far, combined.
#[derive(Clone, Debug)]
pub(super) struct Lift {
    modulus: Natural,
    elems: Vec<BTreeMap<u128, Natural>>,
}

/// `a mod p` as a machine word.
fn residue(a: &Natural, p: u64) -> u64 {
    u64::try_from(&(a % Natural::from(p))).expect("a residue is below p")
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

impl Lift {
    /// The lift of a single image modulo `p`.
    pub(super) fn new(image: &[Terms], p: u64) -> Lift {
        let elems = image.iter().map(|g| g.iter().map(|&(m, c)| (m.0, Natural::from(c))).collect()).collect();
        Lift { modulus: Natural::from(p), elems }
    }

    /// The number of primes' worth of bits in the modulus.
    pub(super) fn modulus_bits(&self) -> u64 {
        self.modulus.significant_bits()
    }

    /// Combine with the image modulo a new prime `p` (same leading
    /// monomials, same number of elements: the caller groups images).
    pub(super) fn add(&mut self, image: &[Terms], p: u64) {
        debug_assert_eq!(image.len(), self.elems.len());
        let minv = inv_mod(residue(&self.modulus, p), p);
        for (acc, g) in self.elems.iter_mut().zip(image) {
            let new: BTreeMap<u128, u64> = g.iter().map(|&(m, c)| (m.0, c)).collect();
            // Monomials only in the new image start from residue 0.
            for m in new.keys() {
                acc.entry(*m).or_insert(Natural::ZERO);
            }
            for (m, a) in acc.iter_mut() {
                let b = new.get(m).copied().unwrap_or(0);
                let ar = residue(a, p);
                let t = (b + p - ar) % p * minv % p;
                if t != 0 {
                    *a += &self.modulus * Natural::from(t);
                }
            }
        }
        self.modulus *= Natural::from(p);
    }

    /// Every coefficient reconstructed as a rational, or `None` when one
    /// has no reconstruction within the bound yet. Zero coefficients are
    /// dropped.
    pub(super) fn reconstruct(&self) -> Option<Vec<Vec<(Mono, Rational)>>> {
        self.elems
            .iter()
            .map(|g| {
                g.iter()
                    .filter(|(_, a)| **a != Natural::ZERO)
                    .map(|(m, a)| Some((Mono(*m), ratrecon(a, &self.modulus)?)))
                    .collect::<Option<Vec<_>>>()
            })
            .collect()
    }
}

/// The rational `r / s` with `r ≡ s·u (mod m)`, `2r² < m`, `0 < s`,
/// `2s² < m` and `gcd(r, s) = 1`, if there is one.
pub(super) fn ratrecon(u: &Natural, m: &Natural) -> Option<Rational> {
    let fits = |x: &Integer| {
        let a = x.unsigned_abs_ref();
        Natural::from(2u32) * a * a < *m
    };
    let u = Integer::from(u.clone());
    if fits(&u) {
        return Some(Rational::from(u));
    }
    let neg = u.clone() - Integer::from(m.clone());
    if fits(&neg) {
        return Some(Rational::from(neg));
    }
    let (mut r0, mut r1) = (Integer::from(m.clone()), u);
    let (mut s0, mut s1) = (Integer::ZERO, Integer::ONE);
    while !fits(&r1) {
        if r1 == Integer::ZERO {
            return None;
        }
        let q = &r0 / &r1;
        let r2 = &r0 - &q * &r1;
        let s2 = &s0 - &q * &s1;
        r0 = std::mem::replace(&mut r1, r2);
        s0 = std::mem::replace(&mut s1, s2);
    }
    if s1 == Integer::ZERO || !fits(&s1) {
        return None;
    }
    if (r1.unsigned_abs_ref()).gcd(s1.unsigned_abs_ref()) != Natural::ONE {
        return None;
    }
    Some(Rational::from_integers(r1, s1))
}
