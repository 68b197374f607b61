//! The translation of least degree modulo a component's prime (issue #25
//! §1): on a normal-form chart ([`super::proofs`], S = Q[w, x, y, z], G the
//! reduced Gröbner basis of the prime P of the rotations, A of rank 3), the
//! derived translation b = num/den (a Cramer quotient, degree 8 over 8 on
//! the genus-1 curve of a generic box) is one function on the component
//! among many quotients N/D of polynomials: every (N, D) with
//! D·num − N·den ∈ P and D ∉ P is the same function there (S/P is a
//! domain). The least degree form is found by linear algebra:
//!
//! 1. For d = 0, 1, 2, …: N₁, N₂, N₃, D with unknown coefficients on the
//!    standard monomials of degree d (those divisible by no leading
//!    monomial of G). P is homogeneous and b of degree 0, so a form of
//!    degree ≤ d gives one homogeneous of a degree ≤ d, and the standard
//!    monomials represent S/P in each degree: no generality is lost.
//! 2. The conditions NF(D·num_i − N_i·den) = 0 (normal forms modulo G) are
//!    linear in the unknowns: one row per standard monomial of the normal
//!    forms, an exact system over Q solved by [`kernel`].
//! 3. A kernel vector with D ≠ 0 (D is a combination of standard
//!    monomials, so D ≠ 0 is D ∉ P): the smallest such d wins. Among the
//!    canonical kernel basis at that degree the vector with the fewest
//!    nonzero coefficients is taken (a heuristic: it is not a search over
//!    the whole kernel for the sparsest combination).
//! 4. The chosen form is checked by the same standard as the Cramer form:
//!    its twelve residual numerators ([`super::proofs::residuals_on`])
//!    reduce to zero modulo G, and D does not ([`LeastTranslation::holds`]).
//!
//! The search stops at the degree of den (where (num, den) itself is a
//! solution). Canonical form: N and D with integer coefficients of content
//! 1, the leading coefficient of D positive; written once for any
//! [`RationalField`], so the backends give the same bytes.

use super::curve::Fraction;
use super::proofs::{residuals_on, Chart, ComponentProof};
use crate::error::Result;
use crate::field::{RationalField, Ring};
use crate::matrix::{echelon::kernel, Matrix};
use crate::mechanism::Vec3;
use crate::poly::groebner::normal_form;
use crate::poly::{Poly, PolyRing};
use std::collections::BTreeMap;

/// A translation b = N/D of least degree on a normal-form chart, with its
/// check modulo the component's prime (see the module documentation).
#[derive(Clone, Debug)]
pub struct LeastTranslation<Q: RationalField> {
    /// The chart's ring S = Q[w, x, y, z].
    pub ring: PolyRing<Q>,
    /// N (standard monomials of degree `degree` only).
    pub num: Vec3<Q::Elem>,
    /// D (standard monomials of degree `degree` only; nonzero, so D ∉ P).
    pub den: Poly<Q::Elem>,
    /// The common degree of N and D.
    pub degree: u32,
    /// The degree of the derivation's Cramer quotient it replaces.
    pub cramer_degree: u32,
    /// The twelve residual numerators of N/D reduced modulo the prime.
    pub residuals: Vec<(String, Poly<Q::Elem>)>,
    /// The normal form of D modulo the prime.
    pub den_normal_form: Poly<Q::Elem>,
}

impl<Q: RationalField> LeastTranslation<Q> {
    /// Whether the check holds: every residual numerator reduces to zero
    /// modulo the prime and D does not.
    pub fn holds(&self) -> bool {
        self.residuals.iter().all(|(_, p)| p.is_zero()) && !self.den_normal_form.is_zero()
    }
    /// `b = (N1, N2, N3) / (D)`.
    pub fn text(&self) -> String {
        super::proofs::translation_text(&self.ring, &self.num, &self.den)
    }
    /// `b = \frac{1}{D}(N1, N2, N3)`.
    pub fn latex(&self) -> String {
        super::proofs::translation_latex(&self.ring, &self.num, &self.den)
    }
    /// D as text.
    pub fn den_text(&self) -> String {
        self.ring.fmt_elem(&self.den)
    }
}

/// The twelve named residual numerators and the normal form of the
/// denominator, modulo the prime.
pub type Check<E> = (Vec<(String, Poly<E>)>, Poly<E>);

/// The check of a candidate b = num/den on a normal-form chart: its twelve
/// residual numerators and the normal form of den, modulo the prime (what
/// [`LeastTranslation::holds`] reads; for the negative controls).
pub fn check<Q: RationalField>(chart: &Chart<Q>, num: &Vec3<Q::Elem>, den: &Poly<Q::Elem>) -> Result<Check<Q::Elem>> {
    Ok((residuals_on(chart, num, den)?, normal_form(&chart.ring, den, &chart.ideal)?))
}

/// The exponent vectors of degree `d` in the first `n` variables of a ring
/// of `nvars` variables, in descending lexicographic order.
fn monomials(n: usize, nvars: usize, d: u32) -> Vec<Vec<u32>> {
    fn go(i: usize, n: usize, left: u32, cur: &mut Vec<u32>, out: &mut Vec<Vec<u32>>) {
        if i + 1 == n {
            cur[i] = left;
            out.push(cur.clone());
            cur[i] = 0;
            return;
        }
        for e in (0..=left).rev() {
            cur[i] = e;
            go(i + 1, n, left - e, cur, out);
        }
        cur[i] = 0;
    }
    let mut out = Vec::new();
    if n == 0 {
        if d == 0 {
            out.push(vec![0; nvars]);
        }
        return out;
    }
    let mut cur = vec![0; nvars];
    go(0, n, d, &mut cur, &mut out);
    out
}

/// The least degree translation of a proof on a normal-form chart (see the
/// module documentation); `None` for other charts (a rational
/// parameterisation, a conic, a rank below 3, a failed proof), or when the
/// least degree is that of the Cramer quotient.
pub fn least_translation<Q: RationalField>(proof: &ComponentProof<Q>) -> Result<Option<LeastTranslation<Q>>> {
    let chart = &proof.chart;
    if chart.ideal.is_empty() || chart.rank != 3 || !chart.free.is_empty() || !proof.holds() {
        return Ok(None);
    }
    let r = &chart.ring;
    let Some(found) = search(r, &chart.ideal, &proof.num, &proof.den)? else {
        return Ok(None);
    };
    let (num, den) = normalise(r, &found.monomials, &found.vector)?;
    let (residuals, den_normal_form) = check(chart, &num, &den)?;
    Ok(Some(LeastTranslation {
        ring: r.clone(),
        num,
        den,
        degree: found.degree,
        cramer_degree: found.cramer_degree,
        residuals,
        den_normal_form,
    }))
}

/// What the search of [`search`] finds: the least degree, the standard
/// monomials of that degree and the chosen kernel vector on the columns
/// N1, N2, N3, D (each on `monomials`).
#[derive(Clone, Debug)]
pub struct Found<E> {
    /// The least degree d.
    pub degree: u32,
    /// The degree of the quotient num/den searched from.
    pub cramer_degree: u32,
    /// The standard monomials of degree d (in the ring searched).
    pub monomials: Vec<Poly<E>>,
    /// The kernel vector with the fewest nonzero coefficients and D ≠ 0,
    /// of length 4·`monomials.len()`.
    pub vector: Vec<E>,
}

/// Steps 1–3 of the module documentation on the ring `r` with the
/// reduced Gröbner basis `ideal` of a prime: for d below the degree of
/// num/den, the linear system NF(D·num_i − N_i·den) = 0 on the standard
/// monomials of degree d, its exact kernel, the first d with a vector
/// whose D is nonzero (the one with fewest nonzero coefficients among the
/// canonical kernel basis). `None` when no degree below works.
pub fn search<Q: RationalField>(
    r: &PolyRing<Q>,
    ideal: &[Poly<Q::Elem>],
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<Option<Found<Q::Elem>>> {
    let k = r.coeff();
    let n = r.nvars();
    let heads: Vec<Vec<u32>> = ideal.iter().filter_map(|g| g.terms().first()).map(|(m, _)| r.exps(*m)).collect();
    let cramer_degree = num.iter().chain(std::iter::once(den)).filter_map(|p| r.degree(p)).max();
    let Some(cramer_degree) = cramer_degree.map(|d| d as u32) else {
        return Ok(None);
    };
    for d in 0..cramer_degree {
        let monos: Vec<Vec<u32>> = monomials(n, n, d)
            .into_iter()
            .filter(|e| !heads.iter().any(|h| h.iter().zip(e).all(|(a, b)| a <= b)))
            .collect();
        let m = monos.len();
        if m == 0 {
            continue;
        }
        let polys: Vec<Poly<Q::Elem>> =
            monos.iter().map(|e| r.from_terms(vec![(e.clone(), k.one())])).collect::<Result<_>>()?;
        // Columns: N1 (m), N2 (m), N3 (m), D (m); rows: (i, monomial) of
        // NF(D·num_i − N_i·den).
        let mut rows: BTreeMap<(usize, Vec<u32>), Vec<Q::Elem>> = BTreeMap::new();
        let mut put = |i: usize, col: usize, p: &Poly<Q::Elem>| {
            for (mono, cf) in p.terms() {
                let row = rows.entry((i, r.exps(*mono))).or_insert_with(|| vec![k.zero(); 4 * m]);
                row[col] = k.add(&row[col], cf);
            }
        };
        for (j, mono) in polys.iter().enumerate() {
            let times_den = r.neg(&normal_form(r, &r.mul(mono, den), ideal)?);
            for (i, ni) in num.iter().enumerate() {
                put(i, i * m + j, &times_den);
                put(i, 3 * m + j, &normal_form(r, &r.mul(mono, ni), ideal)?);
            }
        }
        if rows.is_empty() {
            continue;
        }
        let mat = Matrix::from_rows(rows.into_values().collect())?;
        let support = |v: &Vec<Q::Elem>| v.iter().filter(|x| !k.is_zero(x)).count();
        let Some(v) =
            kernel(k, &mat).into_iter().filter(|v| v[3 * m..].iter().any(|x| !k.is_zero(x))).min_by_key(|v| support(v))
        else {
            continue;
        };
        return Ok(Some(Found { degree: d, cramer_degree, monomials: polys, vector: v }));
    }
    Ok(None)
}

/// N and D from a kernel vector on the monomials `polys`: integer
/// coefficients of content 1, the leading coefficient of D positive.
fn normalise<Q: RationalField>(r: &PolyRing<Q>, polys: &[Poly<Q::Elem>], v: &[Q::Elem]) -> Result<Fraction<Q::Elem>> {
    let k = r.coeff();
    let m = polys.len();
    let mut l = k.one();
    for x in v {
        l = k.lcm_int(&l, &k.numer_denom(x).1);
    }
    let ints: Vec<Q::Elem> = v.iter().map(|x| k.mul(x, &l)).collect();
    let g = ints.iter().fold(k.zero(), |acc, x| k.gcd_int(&acc, x));
    let poly_of = |coeffs: &[Q::Elem]| -> Result<Poly<Q::Elem>> {
        let mut p = r.zero();
        for (mono, cf) in polys.iter().zip(coeffs) {
            p = r.add(&p, &r.scale(mono, &k.div(cf, &g)?));
        }
        Ok(p)
    };
    let mut num: Vec3<Q::Elem> = [poly_of(&ints[..m])?, poly_of(&ints[m..2 * m])?, poly_of(&ints[2 * m..3 * m])?];
    let mut den = poly_of(&ints[3 * m..])?;
    if k.sign(&r.leading_coeff(&den)) == std::cmp::Ordering::Less {
        den = r.neg(&den);
        num = num.map(|p| r.neg(&p));
    }
    Ok((num, den))
}
