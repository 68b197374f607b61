//! Factorisation of univariate polynomials over Q into irreducibles.
//!
//! Method (Zassenhaus): squarefree decomposition (Yun over Z with modular
//! gcds, [`super::zgcd`], skipped when `f mod p` is squarefree); for each
//! squarefree part, its primitive integer form `f`; a prime `p` not
//! dividing `lc(f)` with `f mod p` squarefree (the best of a few such
//! primes: fewest modular factors); the factorisation of `f mod p` by
//! Cantor–Zassenhaus ([`super::zp`]); multifactor Hensel lifting to
//! `p^(2^j) > 2 |lc f| 2^n ‖f‖₂` (the Landau–Mignotte bound: every factor of
//! `f` has coefficients below `2^n ‖f‖₂`, so `lc(f)/lc(g) · g` is the
//! symmetric residue of the product of its modular factors); and
//! recombination of subsets of the lifted factors by increasing size, each
//! candidate's primitive part tried by exact division.
//!
//! **Irreducibility argument.** Every irreducible factor of `f` over Z is
//! the primitive part of `lc · Π_{i∈S} gᵢ mod p^k` for exactly one subset
//! `S` of the modular factors (unique factorisation mod p, the bound). The
//! subsets tried are disjoint from those already used, in increasing size;
//! a candidate of size `s` that divides the current cofactor cannot be a
//! product of two or more irreducibles, since each of those would have a
//! subset of size `< s` that was tried before and would have been found.
//! When fewer than `2s` modular factors remain, the cofactor is
//! irreducible (a proper factorisation would give a subset of size `≤ r/2`).
//! So every returned factor is irreducible over Q (Gauss's lemma).
//!
//! Canonical form of the result: the content (a rational with the sign of
//! the input's leading coefficient) and the factors as primitive integer
//! polynomials (coefficients ascending, as elements of `Q`) with positive
//! leading coefficient, sorted by multiplicity, then degree, then
//! coefficients from the top.

use super::hensel::{self, ZPoly};
use super::Meter;
use crate::error::{Error, Result};
use crate::field::{BigInteger, RationalField};
use crate::poly::dense;
use crate::poly::zp::{self, odd_primes, Zp};
use std::cmp::Ordering;

/// A univariate factorisation: `(content, [(factor, multiplicity)])` in the
/// canonical form of the module documentation.
pub type UniFactors<E> = (E, Vec<(Vec<E>, u32)>);

/// The factorisation of the univariate polynomial `p` (coefficients
/// ascending) over Q into irreducibles: `p = content · Π fᵢ^eᵢ`, see the
/// module documentation for the form and the irreducibility argument.
/// The product is checked against `p`; [`Error::DivisionByZero`] for
/// `p = 0`.
pub fn factor_univariate<Q: RationalField>(q: &Q, p: &[Q::Elem]) -> Result<UniFactors<Q::Elem>> {
    factor_univariate_metered(q, p, &mut Meter::unlimited())
}

/// [`factor_univariate`] under a budget meter.
pub(crate) fn factor_univariate_metered<Q: RationalField>(
    q: &Q,
    p: &[Q::Elem],
    meter: &mut Meter,
) -> Result<UniFactors<Q::Elem>> {
    let mut p = p.to_vec();
    dense::trim(q, &mut p);
    if p.is_empty() {
        return Err(Error::DivisionByZero);
    }
    let prim = dense::integer_form(q, &p);
    let content = q.div(p.last().expect("nonzero"), prim.last().expect("nonzero"))?;
    let z_prim: ZPoly<Q::Int> = prim.iter().map(|c| to_integer(q, c)).collect();
    // Squarefree modulo a prime not dividing the leading coefficient
    // implies squarefree over Q (a square factor g^2 would survive mod p):
    // then Yun's rational gcds are not needed.
    let parts: Vec<(ZPoly<Q::Int>, u32)> = if z_prim.len() <= 1 {
        Vec::new()
    } else if squarefree_mod_some_prime(&z_prim) {
        vec![(z_prim.clone(), 1)]
    } else {
        super::zgcd::yun_z(&z_prim)
    };
    let mut zfactors: Vec<(ZPoly<Q::Int>, u32)> = Vec::new();
    for (z, e) in &parts {
        for g in factor_squarefree_z(z, meter)? {
            zfactors.push((g, *e));
        }
    }
    // Certify over Z: Π fᵢ^eᵢ = prim (and p = content · prim by the
    // construction of the integer form, checked below in Q).
    let mut prod: ZPoly<Q::Int> = vec![BigInteger::one()];
    for (f, e) in &zfactors {
        for _ in 0..*e {
            prod = hensel::mul(&prod, f);
        }
    }
    if prod != z_prim || dense::scale(q, &prim, &content) != p {
        return Err(Error::NotDivisible);
    }
    let mut factors: Vec<(Vec<Q::Elem>, u32)> =
        zfactors.iter().map(|(g, e)| (g.iter().map(|c| from_integer(q, c)).collect(), *e)).collect();
    factors.sort_by(|(a, ea), (b, eb)| ea.cmp(eb).then_with(|| cmp_dense(q, a, b)));
    Ok((content, factors))
}

/// Order of dense polynomials: degree, then coefficients from the top.
pub(crate) fn cmp_dense<Q: RationalField>(q: &Q, a: &[Q::Elem], b: &[Q::Elem]) -> Ordering {
    a.len().cmp(&b.len()).then_with(|| {
        for (x, y) in a.iter().rev().zip(b.iter().rev()) {
            let c = q.cmp(x, y);
            if c != Ordering::Equal {
                return c;
            }
        }
        Ordering::Equal
    })
}

/// The integer value of an integral rational (a caller bug otherwise:
/// callers pass integer forms).
pub(crate) fn to_integer<Q: RationalField>(q: &Q, c: &Q::Elem) -> Q::Int {
    q.to_int(c).expect("an integer form has integer coefficients")
}

/// The integer `c` as an element of Q.
pub(crate) fn from_integer<Q: RationalField>(q: &Q, c: &Q::Int) -> Q::Elem {
    q.from_int(c)
}

/// `a / b` in Z[x] when `b` divides `a` exactly, else `None`.
pub(crate) fn exact_div_z<Z: BigInteger>(a: &[Z], b: &[Z]) -> Option<ZPoly<Z>> {
    let db = b.len() - 1;
    if a.len() < b.len() {
        return if a.is_empty() { Some(Vec::new()) } else { None };
    }
    // Cheap filter: the constant terms (when b(0) != 0).
    if !b[0].is_zero() && !a[0].divisible_by(&b[0]) {
        return None;
    }
    let lb = &b[db];
    let mut r = a.to_vec();
    let mut qv = vec![Z::zero(); a.len() - db];
    for i in (db..a.len()).rev() {
        if r[i].is_zero() {
            continue;
        }
        if !r[i].divisible_by(lb) {
            return None;
        }
        let c = r[i].div_exact(lb);
        for j in 0..=db {
            r[i - db + j].sub_mul_assign(&c, &b[j]);
        }
        qv[i - db] = c;
    }
    r[..db].iter().all(|c| c.is_zero()).then(|| hensel::trim(qv))
}

/// The primitive part with positive leading coefficient.
pub(crate) fn primitive_z<Z: BigInteger>(a: &[Z]) -> ZPoly<Z> {
    let mut g = Z::zero();
    for c in a {
        g = g.gcd(c);
    }
    if a.last().is_some_and(|c| c.is_negative()) {
        g = g.neg();
    }
    a.iter().map(|c| c.div_exact(&g)).collect()
}

/// Whether `f` (integer coefficients, degree ≥ 1) is squarefree modulo
/// one of the first few odd primes not dividing its leading coefficient.
/// `true` proves `f` squarefree over Q; `false` proves nothing.
pub(crate) fn squarefree_mod_some_prime<Z: BigInteger>(f: &[Z]) -> bool {
    odd_primes().take(8).any(|p| {
        let z = Zp::new(p);
        let fz = hensel::to_zp(&z, f);
        fz.len() == f.len() && zp::gcd(&z, &fz, &zp::derivative(&z, &fz)).len() == 1
    })
}

/// The irreducible factors over Z of a primitive squarefree `f` with
/// positive leading coefficient (Zassenhaus; see the module docs).
pub(crate) fn factor_squarefree_z<Z: BigInteger>(f: &[Z], meter: &mut Meter) -> Result<Vec<ZPoly<Z>>> {
    let n = f.len() - 1;
    if n <= 1 {
        return Ok(vec![f.to_vec()]);
    }
    // Choose the prime with the fewest modular factors among a few good ones.
    let mut best: Option<(Zp, usize, Vec<u64>)> = None;
    let mut good = 0;
    for p in odd_primes() {
        let z = Zp::new(p);
        let fz = hensel::to_zp(&z, f);
        if fz.len() != f.len() {
            continue;
        }
        let fm = zp::monic(&z, &fz);
        if zp::gcd(&z, &fm, &zp::derivative(&z, &fm)).len() != 1 {
            continue;
        }
        let count: usize = zp::distinct_degree(&z, &fm).iter().map(|(g, d)| (g.len() - 1) / d).sum();
        if best.as_ref().is_none_or(|b| count < b.1) {
            best = Some((z, count, fm));
        }
        good += 1;
        if count == 1 || good >= 5 {
            break;
        }
    }
    let (z, count, fm) = best.expect("some prime divides neither lc nor the discriminant");
    if count == 1 {
        return Ok(vec![f.to_vec()]);
    }
    let modular = zp::factor_squarefree(&z, &fm);
    // Landau–Mignotte: 2 |lc| 2^n (⌊√Σc²⌋ + 1).
    let bound = super::zgcd::mignotte_bound(f, &f[n]);
    let (m, lifted) = hensel::lift(&z, f, &modular, &bound);
    recombine(f, lifted, &m, meter)
}

/// Zassenhaus recombination of the lifted monic factors (mod `m`).
fn recombine<Z: BigInteger>(f: &[Z], lifted: Vec<ZPoly<Z>>, m: &Z, meter: &mut Meter) -> Result<Vec<ZPoly<Z>>> {
    let mut rest: Vec<ZPoly<Z>> = lifted;
    let mut cur = f.to_vec();
    let mut out = Vec::new();
    let mut s = 1;
    while 2 * s <= rest.len() {
        let mut found = None;
        let mut idx: Vec<usize> = (0..s).collect();
        'subsets: loop {
            meter.subset()?;
            let lc = cur.last().expect("nonzero").clone();
            let mut cand = vec![lc];
            for &i in &idx {
                cand = hensel::mul_mod(&cand, &rest[i], m);
            }
            let cand = hensel::symmetric(&cand, m);
            // A true candidate divides lc · cur, so its constant term
            // divides lc · cur(0): a cheap filter before the gcds of the
            // primitive part.
            let lc_f0 = cur[0].mul(cur.last().expect("nonzero"));
            let plausible = cand.len() >= 2
                && (cand[0].is_zero() && lc_f0.is_zero() || !cand[0].is_zero() && lc_f0.divisible_by(&cand[0]));
            let g = if plausible { primitive_z(&cand) } else { Vec::new() };
            if g.len() < 2 {
                // Not a factor; move on.
            } else if let Some(quo) = exact_div_z(&cur, &g) {
                found = Some((idx.clone(), g, quo));
                break 'subsets;
            }
            // Next subset of size s in lexicographic order.
            let r = rest.len();
            let mut k = s;
            loop {
                if k == 0 {
                    break 'subsets;
                }
                k -= 1;
                if idx[k] < r - s + k {
                    idx[k] += 1;
                    for l in k + 1..s {
                        idx[l] = idx[l - 1] + 1;
                    }
                    break;
                }
            }
        }
        match found {
            Some((idx, g, quo)) => {
                out.push(g);
                cur = quo;
                for &i in idx.iter().rev() {
                    rest.remove(i);
                }
            }
            None => s += 1,
        }
    }
    if cur.len() > 1 {
        out.push(primitive_z(&cur));
    }
    Ok(out)
}
