//! Greatest common divisors of multivariate polynomials over Q.
//!
//! The gcd of `a` and `b` in Q[x0, …, x(n-1)] is defined up to a nonzero
//! rational factor; the canonical representative returned here is
//! *primitive* (coprime integer coefficients) with a *positive leading
//! coefficient* in the ring's order, and `gcd(0, 0) = 0`. Being canonical,
//! it is the same polynomial on either rational backend and by either
//! algorithm.
//!
//! Algorithms: [`gcd`] is Brown's dense modular method ([`modular`]):
//! images modulo word-size primes, computed by evaluation and
//! interpolation down to Euclid in Z/p[x], combined by the Chinese
//! remainder theorem and certified by exact trial division over Q.
//! [`gcd_prs`] is the primitive pseudo-remainder sequence ([`prs`]):
//! simple, exact, slow on large inputs; it stays as the reference for
//! differential tests and as the fallback for degrees too close to the
//! packed-exponent limit for interpolation.

pub mod modular;
pub mod prs;

pub use prs::{gcd_prs, prem};

use super::ring::{Poly, PolyRing};
use crate::field::{RationalField, Ring};

/// The gcd of `a` and `b`: primitive, positive leading coefficient; zero
/// only when both are zero. Computed by the modular algorithm.
pub fn gcd<Q: RationalField>(ring: &PolyRing<Q>, a: &Poly<Q::Elem>, b: &Poly<Q::Elem>) -> Poly<Q::Elem> {
    if a.is_zero() {
        return ring.primitive_part(b);
    }
    if b.is_zero() {
        return ring.primitive_part(a);
    }
    if ring.is_constant(a) || ring.is_constant(b) {
        return ring.one();
    }
    if a == b {
        return ring.primitive_part(a);
    }
    match modular::gcd(ring, a, b) {
        Some(g) => g,
        None => gcd_prs(ring, a, b),
    }
}

/// The gcd of a list of polynomials (zero for an empty list), in the
/// canonical form of [`gcd`].
pub fn gcd_list<Q: RationalField>(ring: &PolyRing<Q>, ps: &[Poly<Q::Elem>]) -> Poly<Q::Elem> {
    let mut g = Poly::zero();
    for p in ps {
        g = gcd(ring, &g, p);
        if ring.is_constant(&g) && !g.is_zero() {
            break;
        }
    }
    g
}

/// The least common multiple `a·b / gcd(a, b)`, primitive with a positive
/// leading coefficient; zero if either is zero.
pub fn lcm<Q: RationalField>(ring: &PolyRing<Q>, a: &Poly<Q::Elem>, b: &Poly<Q::Elem>) -> Poly<Q::Elem> {
    if a.is_zero() || b.is_zero() {
        return Poly::zero();
    }
    let g = gcd(ring, a, b);
    let q = ring.exact_div(a, &g).expect("the gcd divides its argument");
    ring.primitive_part(&ring.mul(&q, b))
}

/// A gcd with its two cofactors: `(g, a/g, b/g)`.
pub type Cofactors<E> = (Poly<E>, Poly<E>, Poly<E>);

/// The gcd together with the cofactors: `(g, a/g, b/g)`, with `g` as in
/// [`gcd`]. For `a = b = 0` the cofactors are zero.
pub fn gcd_cofactors<Q: RationalField>(ring: &PolyRing<Q>, a: &Poly<Q::Elem>, b: &Poly<Q::Elem>) -> Cofactors<Q::Elem> {
    let g = gcd(ring, a, b);
    if g.is_zero() {
        return (g, Poly::zero(), Poly::zero());
    }
    let ca = ring.exact_div(a, &g).expect("the gcd divides a");
    let cb = ring.exact_div(b, &g).expect("the gcd divides b");
    (g, ca, cb)
}

/// The content of `p` with respect to variable `v`: the gcd of its
/// coefficients as a polynomial in `v` (a polynomial free of `v`), in the
/// canonical form of [`gcd`].
pub fn content_in<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize) -> Poly<Q::Elem> {
    let mut coeffs: Vec<Poly<Q::Elem>> = ring.coefficients_in(p, v).into_iter().map(|(_, c)| c).collect();
    // Start from the sparsest coefficient: it bounds the gcd soonest.
    coeffs.sort_by_key(|c| c.nterms());
    gcd_list(ring, &coeffs)
}

/// The primitive part of `p` with respect to `v`: `p / content_in(p, v)`,
/// made primitive over Q with a positive leading coefficient.
pub fn primitive_part_in<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize) -> Poly<Q::Elem> {
    if p.is_zero() {
        return Poly::zero();
    }
    let c = content_in(ring, p, v);
    let q = ring.exact_div(p, &c).expect("the content divides the polynomial");
    ring.primitive_part(&q)
}
