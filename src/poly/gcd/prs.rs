//! The primitive pseudo-remainder-sequence gcd over Q: the simple, slow
//! reference that the modular gcd ([`super::modular`]) is tested against.
//!
//! The gcd of `a` and `b` in Q[x0, …, x(n-1)] is returned in the canonical
//! form of [`super::gcd`]: *primitive* (coprime integer coefficients) with
//! a *positive leading coefficient* in the ring's order, `gcd(0, 0) = 0`.
//!
//! Method: recursion on the main variable. A polynomial is viewed as a
//! polynomial in one variable `v` whose coefficients lie in the ring of the
//! other variables; its content (the gcd of those coefficients) is computed
//! recursively, and the gcd of the primitive parts by the primitive
//! pseudo-remainder sequence (each pseudo-remainder made primitive in `v`).
//! Gauss's lemma gives `gcd(a, b) = gcd(cont a, cont b) · gcd(pp a, pp b)`.
//! Slow on large inputs (the coefficients of the sequence swell), but every
//! step is exact and simple.

use crate::field::{RationalField, Ring};
use crate::poly::ring::{Poly, PolyRing};

/// The gcd of `a` and `b` by the primitive PRS: primitive, positive
/// leading coefficient; zero only when both are zero. Same answers as
/// [`super::gcd`], much slower; kept public for differential tests.
pub fn gcd_prs<Q: RationalField>(ring: &PolyRing<Q>, a: &Poly<Q::Elem>, b: &Poly<Q::Elem>) -> Poly<Q::Elem> {
    ring.primitive_part(&gcd_rec(ring, a, b))
}

/// The gcd of a list by [`gcd_prs`].
fn gcd_list<Q: RationalField>(ring: &PolyRing<Q>, ps: &[Poly<Q::Elem>]) -> Poly<Q::Elem> {
    let mut g = Poly::zero();
    for p in ps {
        g = gcd_prs(ring, &g, p);
        if ring.is_constant(&g) && !g.is_zero() {
            break;
        }
    }
    g
}

/// The content of `p` with respect to variable `v`, by [`gcd_prs`].
fn content_in<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize) -> Poly<Q::Elem> {
    let coeffs: Vec<Poly<Q::Elem>> = ring.coefficients_in(p, v).into_iter().map(|(_, c)| c).collect();
    // Start from the sparsest coefficient: it bounds the gcd soonest.
    let mut sorted = coeffs;
    sorted.sort_by_key(|c| c.nterms());
    gcd_list(ring, &sorted)
}

/// The primitive part of `p` with respect to `v`, by [`gcd_prs`].
fn primitive_part_in<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize) -> Poly<Q::Elem> {
    if p.is_zero() {
        return Poly::zero();
    }
    let c = content_in(ring, p, v);
    let q = ring.exact_div(p, &c).expect("the content divides the polynomial");
    ring.primitive_part(&q)
}

/// The variables that occur in `p`.
fn support<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Vec<bool> {
    let mut s = vec![false; ring.nvars()];
    for (m, _) in p.terms() {
        for (i, si) in s.iter_mut().enumerate() {
            if ring.exp(*m, i) > 0 {
                *si = true;
            }
        }
    }
    s
}

/// The gcd up to a rational factor.
fn gcd_rec<Q: RationalField>(ring: &PolyRing<Q>, a: &Poly<Q::Elem>, b: &Poly<Q::Elem>) -> Poly<Q::Elem> {
    if a.is_zero() {
        return b.clone();
    }
    if b.is_zero() {
        return a.clone();
    }
    if ring.is_constant(a) || ring.is_constant(b) {
        return ring.one();
    }
    if a == b {
        return a.clone();
    }
    let sa = support(ring, a);
    let sb = support(ring, b);
    // A variable in one but not the other: the gcd lies in the coefficient
    // ring of that variable, so it divides the other's content.
    if let Some(v) = (0..ring.nvars()).find(|&i| sa[i] != sb[i]) {
        return if sa[v] {
            gcd_rec(ring, &content_in(ring, a, v), b)
        } else {
            gcd_rec(ring, a, &content_in(ring, b, v))
        };
    }
    // One variable in all: Euclid over Q on dense coefficient vectors.
    let used: Vec<usize> = (0..ring.nvars()).filter(|&i| sa[i]).collect();
    if let [v] = used[..] {
        let da = to_dense(ring, a, v);
        let db = to_dense(ring, b, v);
        return from_dense(ring, &crate::poly::dense::gcd(ring.coeff(), &da, &db), v);
    }
    // Main variable: the common one of least degree (shortest sequence).
    let v = (0..ring.nvars())
        .filter(|&i| sa[i])
        .min_by_key(|&i| ring.degree_in(a, i).unwrap_or(0).min(ring.degree_in(b, i).unwrap_or(0)))
        .expect("nonconstant polynomials have a variable");
    let ca = content_in(ring, a, v);
    let cb = content_in(ring, b, v);
    let c = gcd_prs(ring, &ca, &cb);
    let mut p = ring.primitive_part(&ring.exact_div(a, &ca).expect("content divides"));
    let mut q = ring.primitive_part(&ring.exact_div(b, &cb).expect("content divides"));
    if ring.degree_in(&p, v) < ring.degree_in(&q, v) {
        std::mem::swap(&mut p, &mut q);
    }
    loop {
        let r = prem(ring, &p, &q, v);
        if r.is_zero() {
            return ring.mul(&c, &q);
        }
        if ring.degree_in(&r, v) == Some(0) {
            return c;
        }
        p = q;
        q = primitive_part_in(ring, &r, v);
    }
}

/// The coefficient of `v^e` in `p`, a polynomial free of `v`.
fn coeff_of<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize, e: u32) -> Poly<Q::Elem> {
    let lay = ring.layout();
    let terms = p.terms().iter().filter(|(m, _)| lay.exp(*m, v) == e).map(|(m, c)| (lay.with_exp(*m, v, 0), c.clone()));
    ring.from_packed(terms.collect())
}

/// `x_v^k · p`, for `k` keeping every exponent in range (the caller knows
/// the result's degree in `v` is at most that of an existing polynomial).
fn shift_in<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize, k: u32) -> Poly<Q::Elem> {
    let lay = ring.layout();
    let terms = p.terms().iter().map(|(m, c)| (lay.with_exp(*m, v, lay.exp(*m, v) + k), c.clone())).collect();
    // Monomial orders are multiplicative, so the terms stay sorted.
    Poly { terms }
}

/// The pseudo-remainder of `p` by `q` in the variable `v` (`deg_v q ≥ 1`),
/// made primitive over Q after each step to keep the integers small (a
/// rational multiple of the classical pseudo-remainder).
pub fn prem<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, q: &Poly<Q::Elem>, v: usize) -> Poly<Q::Elem> {
    let dq = ring.degree_in(q, v).unwrap_or(0);
    let lq = coeff_of(ring, q, v, dq);
    let mut r = p.clone();
    while !r.is_zero() {
        let dr = ring.degree_in(&r, v).unwrap_or(0);
        if dr < dq {
            break;
        }
        let lr = coeff_of(ring, &r, v, dr);
        let t = shift_in(ring, &ring.mul(&lr, q), v, dr - dq);
        r = ring.primitive_part(&ring.sub(&ring.mul(&lq, &r), &t));
    }
    r
}

/// The coefficients of a polynomial in the single variable `v`, ascending.
fn to_dense<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, v: usize) -> Vec<Q::Elem> {
    let k = ring.coeff();
    let mut out = vec![k.zero(); ring.degree_in(p, v).unwrap_or(0) as usize + 1];
    for (m, c) in p.terms() {
        out[ring.exp(*m, v) as usize] = c.clone();
    }
    crate::poly::dense::trim(k, &mut out);
    out
}

/// The polynomial in variable `v` with the given ascending coefficients.
fn from_dense<Q: RationalField>(ring: &PolyRing<Q>, d: &[Q::Elem], v: usize) -> Poly<Q::Elem> {
    let lay = ring.layout();
    let terms = d.iter().enumerate().rev().filter(|(_, c)| !ring.coeff().is_zero(c));
    Poly { terms: terms.map(|(e, c)| (lay.with_exp(crate::poly::mono::Mono(0), v, e as u32), c.clone())).collect() }
}
