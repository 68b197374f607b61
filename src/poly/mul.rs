//! Polynomial multiplication, the hot path of the engine.
//!
//! Reference algorithm: accumulate every product of terms in a hash map,
//! then sort once. Faster representations replace it where benchmarks show
//! they pay; this one stays as the naive reference for differential tests.

use super::mono::Mono;
use super::ring::{Poly, PolyRing};
use crate::field::Ring;
use std::collections::HashMap;

/// `a * b` without the overflow check (the caller has run
/// [`PolyRing::check_mul`]).
pub(crate) fn mul_unchecked<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Poly<R::Elem> {
    mul_naive(ring, a, b)
}

/// The naive reference product: every pair of terms, hash accumulation.
pub fn mul_naive<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Poly<R::Elem> {
    if a.is_zero() || b.is_zero() {
        return Poly::zero();
    }
    let k = ring.coeff();
    let mut acc: HashMap<Mono, R::Elem> = HashMap::with_capacity(a.nterms() * b.nterms() / 2 + 1);
    for (ma, ca) in a.terms() {
        for (mb, cb) in b.terms() {
            let m = Mono(ma.0 + mb.0);
            match acc.get_mut(&m) {
                Some(c) => k.mul_add_assign(c, ca, cb),
                None => {
                    acc.insert(m, k.mul(ca, cb));
                }
            }
        }
    }
    ring.collect_hash(acc)
}
