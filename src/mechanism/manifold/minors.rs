//! The fifteen 4×4 minors of [A|c] (claim C03, case rank A = 3), factored.
//!
//! The object: the minors Δ_S = det [A|c]_S for the row sets S of size 4
//! (canonical order of [`crate::matrix::minors`]), their gcd g (primitive,
//! positive leading coefficient, [`gcd_list`]) and the cofactors Δ_S / g.
//! Canonical text: one line per minor, `rows {i,j,k,l}: <factorisation>`
//! with factors in the canonical order of [`Factorization`].

use super::LinearModel;
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::matrix::minors;
use crate::matrix::Matrix;
use crate::poly::factor::{FactorCache, Factorization};
use crate::poly::gcd::gcd_list;
use crate::poly::groebner::decompose::{CoefficientDomain, Factorer};
use crate::poly::{Poly, PolyRing};

/// The generators of the ideal of the k×k minors of `m` over `domain`:
/// the nonzero minors, each made primitive over the domain (over Q(a) the
/// dropped contents are conditions), without repeats; `[1]` for k = 0.
/// The case analysis by rank ([`super::strata`], and over Q(a)
/// [`crate::mechanism::boxed::function_field`]) takes I_{r+1}([A|c]) and
/// I_r(A) from here.
pub fn minor_ideal<Q: RationalField, D: CoefficientDomain<Q>>(
    domain: &D,
    ring: &PolyRing<Q>,
    m: &Matrix<Poly<Q::Elem>>,
    k: usize,
    conditions: &mut Vec<Poly<Q::Elem>>,
) -> Result<Vec<Poly<Q::Elem>>> {
    if k == 0 {
        return Ok(vec![ring.one()]);
    }
    let mut out: Vec<Poly<Q::Elem>> = Vec::new();
    for mi in minors(ring, m, k)? {
        if mi.value().is_zero() {
            continue;
        }
        let v = domain.make_primitive(ring, mi.value(), conditions)?;
        if !out.contains(&v) {
            out.push(v);
        }
    }
    Ok(out)
}

/// One minor with its factorisation.
#[derive(Clone, Debug, PartialEq)]
pub struct FactoredMinor<E> {
    /// The row set (0-based, increasing).
    pub rows: Vec<usize>,
    /// The determinant.
    pub value: Poly<E>,
    /// Its factorisation (checked to expand to `value`).
    pub factors: Factorization<E>,
}

/// The factored 4×4 minors of [A|c], their gcd and cofactors.
#[derive(Clone, Debug, PartialEq)]
pub struct FactoredMinors<E> {
    /// The fifteen minors.
    pub minors: Vec<FactoredMinor<E>>,
    /// Their gcd.
    pub gcd: Poly<E>,
    /// The factorisation of the gcd.
    pub gcd_factors: Factorization<E>,
    /// Minor / gcd, in minor order.
    pub cofactors: Vec<Poly<E>>,
}

impl<E: Clone> FactoredMinors<E> {
    /// Whether every factorisation is certified into irreducibles.
    pub fn certified(&self) -> bool {
        self.gcd_factors.irreducible && self.minors.iter().all(|m| m.factors.irreducible)
    }
    /// The canonical text (see the module documentation).
    pub fn to_text<Q: RationalField<Elem = E>>(&self, model: &LinearModel<Q>) -> String {
        let r = &model.ring;
        let mut out = format!("gcd: {}\n", self.gcd_factors.to_text(r));
        for m in &self.minors {
            let rows: Vec<String> = m.rows.iter().map(|i| (i + 1).to_string()).collect();
            out.push_str(&format!("rows {{{}}}: {}\n", rows.join(","), m.factors.to_text(r)));
        }
        out
    }
}

/// The 4×4 minors of [A|c] for `model`, factored with `factor`; every
/// factorisation is checked to expand to its minor, and every cofactor to
/// be an exact quotient.
pub fn factored_minors<Q: RationalField>(
    model: &LinearModel<Q>,
    factor: Factorer<'_, Q>,
) -> Result<FactoredMinors<Q::Elem>> {
    let r = &model.ring;
    let ms = minors(r, &model.ac(), 4)?;
    let values: Vec<Poly<Q::Elem>> = ms.iter().map(|m| m.value().clone()).collect();
    let gcd = gcd_list(r, &values);
    if gcd.is_zero() {
        return Err(Error::DivisionByZero);
    }
    // One cache for the gcd and the cofactors: factors found once are
    // tried by trial division first (same factorisation, see FactorCache).
    let mut cache = FactorCache::new();
    let gcd_factors = cache.factor_by(r, &gcd, factor)?;
    let mut out = Vec::new();
    let mut cofactors = Vec::new();
    for m in ms {
        // Factor gcd and cofactor apart (cheaper, and the gcd's factors are
        // then shared), and merge.
        let cof = r.exact_div(m.value(), &gcd).ok_or(Error::NotDivisible)?;
        let f = merge(r, &gcd_factors, &cache.factor_by(r, &cof, factor)?);
        if f.expand(r) != *m.value() {
            return Err(Error::NotDivisible);
        }
        cofactors.push(cof);
        out.push(FactoredMinor { rows: m.rows().to_vec(), value: m.value().clone(), factors: f });
    }
    Ok(FactoredMinors { minors: out, gcd, gcd_factors, cofactors })
}

/// The product of two factorisations, in canonical order.
fn merge<Q: RationalField>(
    r: &crate::poly::PolyRing<Q>,
    a: &Factorization<Q::Elem>,
    b: &Factorization<Q::Elem>,
) -> Factorization<Q::Elem> {
    let k = r.coeff();
    let mut factors = a.factors.clone();
    for (f, e) in &b.factors {
        match factors.iter_mut().find(|(g, _)| g == f) {
            Some((_, m)) => *m += e,
            None => factors.push((f.clone(), *e)),
        }
    }
    factors.sort_by_cached_key(|(f, e)| (*e, r.fmt_elem(f)));
    Factorization { content: k.mul(&a.content, &b.content), factors, irreducible: a.irreducible && b.irreducible }
}
