//! The translation of least degree modulo a component's prime (issue #25
//! §1): on a normal-form chart ([`super::proofs`], S = Q[w, x, y, z], G the
//! reduced Gröbner basis of the prime P of the rotations, A of rank 3), the
//! derived translation b = num/den (a Cramer quotient, its common factor cancelled: degree 6 over 6 on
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

/// A translation b = N/D of least degree on a chart, with its check (see
/// the module documentation): on a normal-form chart modulo the
/// component's prime ([`least_translation`]), on a conic's rational
/// parameterisation by substituting q(t) ([`super::short_translation`]).
/// One type and one search ([`search`]) for both.
#[derive(Clone, Debug)]
pub struct LeastTranslation<Q: RationalField> {
    /// The quaternion ring S = Q[w, x, y, z] (the chart's, or the model's
    /// for a rational parameterisation).
    pub ring: PolyRing<Q>,
    /// N (standard monomials of degree `degree` only).
    pub num: Vec3<Q::Elem>,
    /// D (standard monomials of degree `degree` only; nonzero, so D ∉ P).
    pub den: Poly<Q::Elem>,
    /// The common degree of N and D.
    pub degree: u32,
    /// The degree of the derived quotient it replaces (in q, or in t on a
    /// rational parameterisation).
    pub cramer_degree: u32,
    /// The twelve residual numerators of N/D reduced modulo the prime (at
    /// q(t) on a rational parameterisation; empty when D(q(t)) = 0).
    pub residuals: Vec<(String, Poly<Q::Elem>)>,
    /// The normal form of D modulo the prime (D(q(t)) on a rational
    /// parameterisation).
    pub den_normal_form: Poly<Q::Elem>,
}

impl<Q: RationalField> LeastTranslation<Q> {
    /// Whether the check holds: every residual numerator reduces to zero
    /// modulo the prime and D does not.
    pub fn holds(&self) -> bool {
        !self.residuals.is_empty() && self.residuals.iter().all(|(_, p)| p.is_zero()) && !self.den_normal_form.is_zero()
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
/// [`LeastTranslation::holds`] reads; for the negative controls). On a
/// rational parameterisation: [`check_on_parameterisation`].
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
    let Some(found) = modulo(r, &chart.ideal, &proof.num, &proof.den)? else {
        return Ok(None);
    };
    from_found(r, &found, |num, den| check(chart, num, den)).map(Some)
}

/// The translation of a search's result: N and D in canonical form
/// ([`normalise`]) and the chart's `check` of them.
pub fn from_found<Q: RationalField>(
    r: &PolyRing<Q>,
    found: &Found<Q::Elem>,
    check: impl FnOnce(&Vec3<Q::Elem>, &Poly<Q::Elem>) -> Result<Check<Q::Elem>>,
) -> Result<LeastTranslation<Q>> {
    checked(r, normalise(r, &found.monomials, &found.vector)?, found, check)
}

/// The translation N/D (of `ring`, in canonical form) of degree and
/// derived degree those of `found`, with the chart's `check` of it.
pub fn checked<Q: RationalField>(
    r: &PolyRing<Q>,
    (num, den): Fraction<Q::Elem>,
    found: &Found<Q::Elem>,
    check: impl FnOnce(&Vec3<Q::Elem>, &Poly<Q::Elem>) -> Result<Check<Q::Elem>>,
) -> Result<LeastTranslation<Q>> {
    let (residuals, den_normal_form) = check(&num, &den)?;
    Ok(LeastTranslation {
        ring: r.clone(),
        num,
        den,
        degree: found.degree,
        cramer_degree: found.cramer_degree,
        residuals,
        den_normal_form,
    })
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
    /// The chosen kernel vector with D ≠ 0, of length 4·`monomials.len()`.
    pub vector: Vec<E>,
}

/// Which kernel vector with D ≠ 0 the search takes at the least degree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pick {
    /// The one with the fewest nonzero coefficients among the canonical
    /// kernel basis (the first such).
    Sparsest,
    /// The first of the canonical kernel basis.
    First,
}

/// The images whose coefficients must cancel for a monomial m of N and D:
/// (the image of m·den, the images of m·num_i), polynomials of the ring of
/// the conditions; the row of coordinate i reads D·image(m·num_i) −
/// N_i·image(m·den) (up to one sign for all rows).
pub type Images<E> = (Poly<E>, Vec3<E>);

/// The one search of this module (steps 1–3 of the module documentation)
/// over an image map: N1, N2, N3, D with unknown coefficients on the
/// monomials of degree d in the variables `vars` of `r` divisible by no
/// exponent vector of `heads` (the leading monomials of the prime's
/// basis in `r`), for d in `degrees`; the conditions D·num_i − N_i·den ↦ 0
/// read through `image` (normal forms modulo the prime on a normal-form
/// chart, [`modulo`]; substitution of a rational parameterisation on a
/// conic, [`on_parameterisation`]), one row per (i, monomial of the
/// ring `cond` of the images); the first d whose exact kernel has a
/// vector with D ≠ 0, chosen by `pick`. `cramer_degree` is recorded.
#[allow(clippy::too_many_arguments)]
pub fn search<Q: RationalField>(
    r: &PolyRing<Q>,
    vars: &[usize],
    heads: &[Vec<u32>],
    degrees: impl Iterator<Item = u32>,
    pick: Pick,
    cond: &PolyRing<Q>,
    cramer_degree: u32,
    mut image: impl FnMut(&Poly<Q::Elem>) -> Result<Images<Q::Elem>>,
) -> Result<Option<Found<Q::Elem>>> {
    let k = r.coeff();
    for d in degrees {
        let monos: Vec<Vec<u32>> = monomials(vars.len(), vars.len(), d)
            .into_iter()
            .map(|e| {
                let mut full = vec![0; r.nvars()];
                for (j, &v) in vars.iter().enumerate() {
                    full[v] = e[j];
                }
                full
            })
            .filter(|e| !heads.iter().any(|h| h.iter().zip(e).all(|(a, b)| a <= b)))
            .collect();
        let m = monos.len();
        if m == 0 {
            continue;
        }
        let polys: Vec<Poly<Q::Elem>> =
            monos.iter().map(|e| r.from_terms(vec![(e.clone(), k.one())])).collect::<Result<_>>()?;
        // Columns: N1 (m), N2 (m), N3 (m), D (m); rows: (i, monomial of the
        // images).
        let mut rows: BTreeMap<(usize, Vec<u32>), Vec<Q::Elem>> = BTreeMap::new();
        let mut put = |i: usize, col: usize, p: &Poly<Q::Elem>| {
            for (mono, cf) in p.terms() {
                let row = rows.entry((i, cond.exps(*mono))).or_insert_with(|| vec![k.zero(); 4 * m]);
                row[col] = k.add(&row[col], cf);
            }
        };
        for (j, mono) in polys.iter().enumerate() {
            let (times_den, times_num) = image(mono)?;
            let times_den = cond.neg(&times_den);
            for (i, ni) in times_num.iter().enumerate() {
                put(i, i * m + j, &times_den);
                put(i, 3 * m + j, ni);
            }
        }
        if rows.is_empty() {
            continue;
        }
        let mat = Matrix::from_rows(rows.into_values().collect())?;
        let support = |v: &Vec<Q::Elem>| v.iter().filter(|x| !k.is_zero(x)).count();
        let mut with_d = kernel(k, &mat).into_iter().filter(|v| v[3 * m..].iter().any(|x| !k.is_zero(x)));
        let chosen = match pick {
            Pick::Sparsest => with_d.min_by_key(|v| support(v)),
            Pick::First => with_d.next(),
        };
        let Some(v) = chosen else {
            continue;
        };
        return Ok(Some(Found { degree: d, cramer_degree, monomials: polys, vector: v }));
    }
    Ok(None)
}

/// The leading exponent vectors of a basis in `r`.
pub fn heads<Q: RationalField>(r: &PolyRing<Q>, basis: &[Poly<Q::Elem>]) -> Vec<Vec<u32>> {
    basis.iter().filter_map(|g| g.terms().first()).map(|(m, _)| r.exps(*m)).collect()
}

/// The largest degree in q of num and den (0 for all zero).
pub fn degree_of<Q: RationalField>(r: &PolyRing<Q>, num: &Vec3<Q::Elem>, den: &Poly<Q::Elem>) -> u32 {
    num.iter().chain(std::iter::once(den)).filter_map(|p| r.degree(p)).max().unwrap_or(0) as u32
}

/// The search on a normal-form chart: every variable of `r`, the
/// conditions NF(D·num_i − N_i·den) modulo the reduced Gröbner basis
/// `ideal`, degrees below that of num/den, the sparsest kernel vector.
pub fn modulo<Q: RationalField>(
    r: &PolyRing<Q>,
    ideal: &[Poly<Q::Elem>],
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<Option<Found<Q::Elem>>> {
    if num.iter().all(|p| p.is_zero()) && den.is_zero() {
        return Ok(None);
    }
    let cramer_degree = degree_of(r, num, den);
    let vars: Vec<usize> = (0..r.nvars()).collect();
    search(r, &vars, &heads(r, ideal), 0..cramer_degree, Pick::Sparsest, r, cramer_degree, |mono| {
        let times_den = normal_form(r, &r.mul(mono, den), ideal)?;
        let times_num = [
            normal_form(r, &r.mul(mono, &num[0]), ideal)?,
            normal_form(r, &r.mul(mono, &num[1]), ideal)?,
            normal_form(r, &r.mul(mono, &num[2]), ideal)?,
        ];
        Ok((times_den, times_num))
    })
}

/// The search on a rational parameterisation q(t) of a conic (the
/// chart's `q`, polynomials of its ring): N and D polynomials of the
/// quaternion ring `r` in its free coordinates `vars` (standard for the
/// prime's `basis`), the conditions N_i(q(t))·den(t) − num_i(t)·D(q(t)) = 0
/// in the chart's ring, degrees 1 to `max_degree`, the first kernel
/// vector.
pub fn on_parameterisation<Q: RationalField>(
    r: &PolyRing<Q>,
    vars: &[usize],
    basis: &[Poly<Q::Elem>],
    chart: &Chart<Q>,
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
    max_degree: u32,
) -> Result<Option<Found<Q::Elem>>> {
    let cr = &chart.ring;
    let cramer_degree = degree_of(cr, num, den);
    search(r, vars, &heads(r, basis), 1..=max_degree, Pick::First, cr, cramer_degree, |mono| {
        let at_t = r.substitute(mono, cr, &chart.q)?;
        let times_num = [cr.mul(&at_t, &num[0]), cr.mul(&at_t, &num[1]), cr.mul(&at_t, &num[2])];
        // The rows read N_i·den − num_i·D: the negated convention of
        // `search` (the same kernel).
        Ok((cr.neg(&cr.mul(&at_t, den)), times_num.map(|p| cr.neg(&p))))
    })
}

/// The check of a candidate b = N(q)/D(q) on a rational chart: q(t)
/// substituted, the twelve residual numerators of
/// [`super::proofs::residuals_on`] and D(q(t)) (zero residuals and a
/// nonzero D(q(t)) prove it there).
pub fn check_on_parameterisation<Q: RationalField>(
    r: &PolyRing<Q>,
    chart: &Chart<Q>,
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<Check<Q::Elem>> {
    let on = |p: &Poly<Q::Elem>| r.substitute(p, &chart.ring, &chart.q);
    let (nt, dt) = ([on(&num[0])?, on(&num[1])?, on(&num[2])?], on(den)?);
    if dt.is_zero() {
        return Ok((Vec::new(), dt));
    }
    Ok((residuals_on(chart, &nt, &dt)?, dt))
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
