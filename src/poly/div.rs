//! Division with remainder: by one polynomial and by a list (the
//! multivariate division algorithm for the ring's order), and exact
//! division that reports "not divisible" instead of guessing.
//!
//! The remainder `r` of `f` by `[g1, …, gs]` satisfies
//! `f = q1 g1 + … + qs gs + r` with no term of `r` divisible by any leading
//! monomial `lm(gi)`.

use super::ring::{Poly, PolyRing};
use crate::error::{Error, Result};
use crate::field::{Field, Ring};

/// Quotients and remainder of `f` by the list `gs`, over a field.
pub fn div_rem_list<F: Field>(
    ring: &PolyRing<F>,
    f: &Poly<F::Elem>,
    gs: &[Poly<F::Elem>],
) -> Result<(Vec<Poly<F::Elem>>, Poly<F::Elem>)> {
    if gs.iter().any(|g| g.is_zero()) {
        return Err(Error::DivisionByZero);
    }
    let k = ring.coeff();
    let lay = ring.layout();
    let leads: Vec<_> = gs.iter().map(|g| (g.terms[0].0, k.inv(&g.terms[0].1).expect("nonzero"))).collect();
    let mut qs: Vec<Vec<_>> = vec![Vec::new(); gs.len()];
    let mut rem = Vec::new();
    let mut p = f.clone();
    while let Some((m, c)) = p.terms.first().cloned() {
        match leads.iter().position(|(lm, _)| lay.divides(*lm, m)) {
            Some(i) => {
                let qm = lay.quotient(m, leads[i].0);
                let qc = k.mul(&c, &leads[i].1);
                let t = Poly { terms: vec![(qm, qc.clone())] };
                let prod = super::mul::mul_unchecked(ring, &t, &gs[i]);
                p = ring.sub(&p, &prod);
                qs[i].push((qm, qc));
            }
            None => {
                rem.push((m, c));
                p.terms.remove(0);
            }
        }
    }
    Ok((qs.into_iter().map(|terms| Poly { terms }).collect(), Poly { terms: rem }))
}

/// Quotient and remainder of `f` by one polynomial `g`, over a field.
pub fn div_rem<F: Field>(
    ring: &PolyRing<F>,
    f: &Poly<F::Elem>,
    g: &Poly<F::Elem>,
) -> Result<(Poly<F::Elem>, Poly<F::Elem>)> {
    let (mut qs, r) = div_rem_list(ring, f, std::slice::from_ref(g))?;
    Ok((qs.pop().expect("one quotient"), r))
}

/// Exact quotient `a / b` over any integral domain: `Some(q)` with
/// `q * b == a`, `None` when `b` does not divide `a` (or `b` is zero and
/// `a` is not).
pub(crate) fn exact_div<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Option<Poly<R::Elem>> {
    if b.is_zero() {
        return if a.is_zero() { Some(Poly::zero()) } else { None };
    }
    let k = ring.coeff();
    let lay = ring.layout();
    let (lm, lc) = (b.terms[0].0, &b.terms[0].1);
    let mut q = Vec::new();
    let mut p = a.clone();
    while let Some((m, c)) = p.terms.first().cloned() {
        if !lay.divides(lm, m) {
            return None;
        }
        let qc = k.exact_div(&c, lc)?;
        let qm = lay.quotient(m, lm);
        let t = Poly { terms: vec![(qm, qc.clone())] };
        p = ring.sub(&p, &super::mul::mul_unchecked(ring, &t, b));
        q.push((qm, qc));
    }
    Some(Poly { terms: q })
}

/// Exact division as a typed result: [`Error::NotDivisible`] when `b`
/// does not divide `a`, [`Error::DivisionByZero`] when `b` is zero.
pub fn divide_exact<R: Ring>(ring: &PolyRing<R>, a: &Poly<R::Elem>, b: &Poly<R::Elem>) -> Result<Poly<R::Elem>> {
    if b.is_zero() {
        return Err(Error::DivisionByZero);
    }
    exact_div(ring, a, b).ok_or(Error::NotDivisible)
}
