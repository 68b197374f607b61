//! Squarefree decomposition over Q (characteristic zero): Yun's algorithm
//! in one variable at a time, with the content in that variable
//! decomposed recursively.

use super::Factorization;
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::poly::gcd::{content_in, gcd};
use crate::poly::ring::{Poly, PolyRing};

/// The squarefree decomposition `p = c · Π fᵢ^eᵢ` (fᵢ squarefree, pairwise
/// coprime, primitive with positive leading coefficient), certified by
/// multiplication. [`Error::DivisionByZero`] for `p = 0`.
pub fn squarefree<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>) -> Result<Factorization<Q::Elem>> {
    if p.is_zero() {
        return Err(Error::DivisionByZero);
    }
    let k = ring.coeff();
    let pp = ring.primitive_part(p);
    let content = k.div(&ring.leading_coeff(p), &ring.leading_coeff(&pp))?;
    let mut factors = Vec::new();
    decompose(ring, &pp, &mut factors);
    // Merge equal factors (a factor can arise once per multiplicity only,
    // but keep the form canonical regardless).
    let mut merged: Vec<(Poly<Q::Elem>, u32)> = Vec::new();
    for (f, e) in factors {
        match merged.iter_mut().find(|(g, _)| *g == f) {
            Some((_, m)) => *m += e,
            None => merged.push((f, e)),
        }
    }
    merged.sort_by_cached_key(|(f, e)| (*e, ring.fmt_elem(f)));
    let out = Factorization { content, factors: merged, irreducible: false };
    if out.expand(ring) != *p {
        return Err(Error::NotDivisible);
    }
    Ok(out)
}

/// Append the squarefree factors of the primitive polynomial `p`.
fn decompose<Q: RationalField>(ring: &PolyRing<Q>, p: &Poly<Q::Elem>, out: &mut Vec<(Poly<Q::Elem>, u32)>) {
    if ring.is_constant(p) {
        return;
    }
    let v = (0..ring.nvars()).find(|&i| ring.degree_in(p, i).unwrap_or(0) > 0).expect("nonconstant");
    let c = content_in(ring, p, v);
    decompose(ring, &c, out);
    let q = ring.primitive_part(&ring.exact_div(p, &c).expect("content divides"));
    // Yun: b = gcd(q, q'), c = q/b, d = q'/b - c'; a_i = gcd(c, d).
    let dq = ring.derivative(&q, v);
    let b = gcd(ring, &q, &dq);
    let mut cc = ring.exact_div(&q, &b).expect("gcd divides");
    let mut d = ring.sub(&ring.exact_div(&dq, &b).expect("gcd divides"), &ring.derivative(&cc, v));
    let mut i = 1u32;
    while !ring.is_constant(&cc) {
        let a = gcd(ring, &cc, &d);
        cc = ring.exact_div(&cc, &a).expect("gcd divides");
        d = ring.sub(&ring.exact_div(&d, &a).expect("gcd divides"), &ring.derivative(&cc, v));
        if !ring.is_constant(&a) {
            out.push((ring.primitive_part(&a), i));
        }
        i += 1;
    }
}
