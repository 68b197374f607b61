//! The translation of least degree over the function field Q(a) (issue
//! #25 §1): on a component over Q(a) with no rational chart (the generic
//! box's curve on two quadrics, [`super::curve`]), the derived Cramer
//! quotient b = num/den (degree 8 over 8 in q) is replaced by a quotient
//! N/D of least degree in (w, x, y, z) with coefficients in Q[a], the same
//! function on the component (D·num − N·den in its prime P over Q(a),
//! D ∉ P).
//!
//! How it is *found* (any method would do; it is only a candidate until
//! checked):
//!
//! 1. At a rational parameter point a* where no leading coefficient (in
//!    Q[a]) of P's basis vanishes and den does not lie in the specialised
//!    prime, the numeric search of [`super::least::modulo`] on the
//!    specialised basis and quotient gives the least degree d there and a
//!    kernel vector: its nonzero coordinates are the *support* (which
//!    monomials of N1, N2, N3, D occur).
//! 2. Over Q(a), the same linear conditions NF(D·num_i − N_i·den) = 0
//!    restricted to the support (normal forms over Q(a) with lazy
//!    denominators, [`super::curve::normal_form`]): |S| − 1 rows
//!    independent at a* (so independent over Q(a)) are solved exactly
//!    over the field of rational functions in a ([`RatFuncField`]), the
//!    last coordinate of D set to 1. A point a* where the support's system
//!    has only the zero solution over Q(a) (a special point, with a lower
//!    degree than the generic one) is skipped for the next one.
//!
//! What makes it *proved* is the check over Q(a), the standard of the
//! Cramer form's proof: the twelve residual numerators of N/D
//! ([`super::curve::FieldProof::residuals_of`]) reduce to zero modulo P
//! over Q(a), and D's normal form does not ([`LeastTranslation::holds`]). It then
//! holds for every box off the special conditions (the zero sets of the
//! leading coefficients) wherever D does not vanish, like the Cramer form.
//!
//! Canonical form: N and D with coefficients in Z[a], the content (the gcd
//! in Q[a] of all their coefficients, then the integer content) 1, the
//! leading coefficient of D positive; written once for any
//! [`RationalField`], so the backends give the same bytes.

use super::curve::{normal_form, FieldProof, LcPower};
use super::least::{checked, modulo, LeastTranslation};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::matrix::{echelon::rref, Matrix};
use crate::mechanism::Vec3;
use crate::poly::gcd::{gcd_list, lcm};
use crate::poly::ratfun::{RatFunc, RatFuncField};
use crate::poly::{Order, Poly, PolyRing};
use std::collections::BTreeMap;

/// The number of main variables (w, x, y, z).
const MAIN: usize = 4;

/// The parameter points tried, in order: a_i = `POINTS[(t + i) % len]` at
/// try t (numerator, denominator; distinct, positive, unrelated).
const POINTS: [(i64, i64); 8] = [(7, 3), (11, 5), (17, 7), (23, 11), (29, 13), (5, 2), (31, 17), (13, 4)];

/// A translation b = N/D of least degree over Q(a) on a component with a
/// [`FieldProof`], with its check modulo the prime over Q(a) (see the
/// module documentation): the one [`LeastTranslation`] type of the
/// numeric charts (its `ring` the proof's Q[w, x, y, z, a…], its
/// `residuals` and `den_normal_form` modulo the prime over Q(a)), and the
/// point its support was found at. Reads as the [`LeastTranslation`]
/// (`Deref`).
#[derive(Clone, Debug)]
pub struct FieldLeast<Q: RationalField> {
    /// The form and its check.
    pub form: LeastTranslation<Q>,
    /// The parameter point the support was found at (as text, `a1 = 7/3`).
    pub found_at: Vec<String>,
}

impl<Q: RationalField> FieldLeast<Q> {
    /// The first residual whose normal form over Q(a) is nonzero, with that
    /// normal form as text (a rejected candidate's counterexample).
    pub fn counterexample(&self) -> Option<(String, String)> {
        let r = &self.form.ring;
        self.form.residuals.iter().find(|(_, p)| !p.is_zero()).map(|(n, p)| (n.clone(), r.fmt_elem(p)))
    }
}

impl<Q: RationalField> std::ops::Deref for FieldLeast<Q> {
    type Target = LeastTranslation<Q>;
    fn deref(&self) -> &LeastTranslation<Q> {
        &self.form
    }
}

/// The check over Q(a) of a candidate b = num/den on the component of
/// `proof`: its twelve residual numerators and D's normal form modulo the
/// prime over Q(a) (what [`LeastTranslation::holds`] reads; for the negative
/// controls too).
pub fn check_on_field<Q: RationalField>(
    proof: &FieldProof<Q>,
    num: &Vec3<Q::Elem>,
    den: &Poly<Q::Elem>,
) -> Result<super::least::Check<Q::Elem>> {
    let residuals = proof.residuals_of(num, den)?;
    let (_, den_normal_form) = normal_form(&proof.ring, proof.params, &proof.basis, den)?;
    Ok((residuals, den_normal_form))
}

/// The candidate N/D of least degree over Q(a) for the translation of
/// `proof`, found and checked as the module documentation says. `None`
/// where the proof does not hold, the translation is not unique (rank
/// below 3), no point of [`POINTS`] gives a degree below the Cramer
/// quotient's, or no tried point gives a solution over Q(a). A returned
/// candidate is proved only when [`LeastTranslation::holds`].
pub fn least_on_field<Q: RationalField>(proof: &FieldProof<Q>) -> Result<Option<FieldLeast<Q>>> {
    if !proof.holds() || !proof.free.is_empty() || proof.params.nx != MAIN {
        return Ok(None);
    }
    let r = &proof.ring;
    let k = r.coeff();
    let np = r.nvars() - MAIN;
    let target =
        PolyRing::new(k.clone(), &r.vars()[..MAIN].iter().map(|s| s.as_str()).collect::<Vec<_>>(), Order::Grevlex)?;
    let lcs: Vec<Poly<Q::Elem>> =
        proof.basis.iter().map(|b| proof.params.leading_coefficient(r, b)).collect::<Result<_>>()?;
    for attempt in 0..POINTS.len() {
        let at: Vec<Q::Elem> = (0..np)
            .map(|i| {
                let (p, q) = POINTS[(attempt + i) % POINTS.len()];
                k.from_ratio(p, q)
            })
            .collect::<Result<_>>()?;
        let mut images: Vec<Poly<Q::Elem>> = (0..MAIN).map(|i| target.gen(i)).collect();
        images.extend(at.iter().map(|v| target.constant(v.clone())));
        let ev = |p: &Poly<Q::Elem>| r.substitute(p, &target, &images);
        if lcs.iter().map(&ev).collect::<Result<Vec<_>>>()?.iter().any(|l| l.is_zero()) {
            continue;
        }
        let basis: Vec<Poly<Q::Elem>> = proof.basis.iter().map(&ev).collect::<Result<_>>()?;
        let num: Vec3<Q::Elem> = [ev(&proof.num[0])?, ev(&proof.num[1])?, ev(&proof.num[2])?];
        let den = ev(&proof.den)?;
        if crate::poly::groebner::normal_form(&target, &den, &basis)?.is_zero() {
            continue;
        }
        let Some(found) = modulo(&target, &basis, &num, &den)? else {
            return Ok(None);
        };
        let found_at: Vec<String> =
            (0..np).map(|i| format!("{} = {}", r.vars()[MAIN + i], k.fmt_elem(&at[i]))).collect();
        if let Some(fraction) = solve(proof, &target, &found, &at)? {
            let form = checked(r, fraction, &found, |num, den| check_on_field(proof, num, den))?;
            return Ok(Some(FieldLeast { form, found_at }));
        }
    }
    Ok(None)
}

/// The rows of the system over Q(a): (coordinate i, x-monomial) → the
/// entries on the support's columns.
type Rows<E> = BTreeMap<(usize, Vec<u32>), Vec<RatFunc<E>>>;

/// ∏ l_j^{e_j} in the parameter ring.
fn power<Q: RationalField>(pr: &PolyRing<Q>, lcs: &[Poly<Q::Elem>], e: &LcPower) -> Poly<Q::Elem> {
    let mut p = pr.one();
    for (l, &k) in lcs.iter().zip(e) {
        for _ in 0..k {
            p = pr.mul(&p, l);
        }
    }
    p
}

/// Step 2 of the module documentation: the system over Q(a) restricted to
/// the support of `found` (a vector on the standard monomials of
/// `target`, at the point `at`), solved exactly; N/D in canonical form, or
/// `None` when its rank over Q(a) is not |S| − 1.
fn solve<Q: RationalField>(
    proof: &FieldProof<Q>,
    target: &PolyRing<Q>,
    found: &super::least::Found<Q::Elem>,
    at: &[Q::Elem],
) -> Result<Option<super::curve::Fraction<Q::Elem>>> {
    let r = &proof.ring;
    let k = r.coeff();
    let np = r.nvars() - MAIN;
    let m = found.monomials.len();
    let support: Vec<usize> = (0..4 * m).filter(|&c| !k.is_zero(&found.vector[c])).collect();
    let Some(&last) = support.last() else { return Ok(None) };
    if last < 3 * m {
        return Ok(None);
    }
    // The parameter ring Q[a…] (coefficients of the normal forms).
    let pr =
        PolyRing::new(k.clone(), &r.vars()[MAIN..].iter().map(|s| s.as_str()).collect::<Vec<_>>(), Order::Grevlex)?;
    let mut to_p: Vec<Poly<Q::Elem>> = vec![pr.zero(); MAIN];
    to_p.extend((0..np).map(|i| pr.gen(i)));
    let from_p: Vec<Poly<Q::Elem>> = (MAIN..MAIN + np).map(|i| r.gen(i)).collect();
    let lcs: Vec<Poly<Q::Elem>> = proof
        .basis
        .iter()
        .map(|b| proof.params.leading_coefficient(r, b).and_then(|l| r.substitute(&l, &pr, &to_p)))
        .collect::<Result<_>>()?;
    let monos: Vec<Vec<u32>> = found
        .monomials
        .iter()
        .map(|p| {
            let mut e = target.exps(p.terms()[0].0);
            e.resize(r.nvars(), 0);
            e
        })
        .collect();
    let mono = |j: usize| r.from_terms(vec![(monos[j].clone(), k.one())]);
    let nf = |f: &Poly<Q::Elem>| normal_form(r, proof.params, &proof.basis, f);
    // num_i ≡ r_i / l^{e_i} and den ≡ r_D / l^{e_D} once; the products by a
    // monomial are then reduced from there.
    let reduced_num: Vec<(LcPower, Poly<Q::Elem>)> = proof.num.iter().map(nf).collect::<Result<_>>()?;
    let reduced_den = nf(&proof.den)?;
    let rf = RatFuncField::new(pr.clone());
    // rows: (i, x-monomial) → entries on the support's columns.
    let mut rows: Rows<Q::Elem> = BTreeMap::new();
    let ns = support.len();
    let mut put = |i: usize, col: usize, base: &(LcPower, Poly<Q::Elem>), j: usize, sign: bool| -> Result<()> {
        let (e2, red) = nf(&r.mul(&mono(j)?, &base.1))?;
        let e: LcPower = base.0.iter().zip(&e2).map(|(a, b)| a + b).collect();
        let d = power(&pr, &lcs, &e);
        for (x, c) in proof.params.x_coefficients(r, &red)? {
            let c = r.substitute(&c, &pr, &to_p)?;
            let c = if sign { pr.neg(&c) } else { c };
            let row = rows.entry((i, x)).or_insert_with(|| vec![rf.zero(); ns]);
            row[col] = rf.try_add(&row[col], &rf.frac(c, d.clone())?)?;
        }
        Ok(())
    };
    for (col, &c) in support.iter().enumerate() {
        if c < 3 * m {
            put(c / m, col, &reduced_den, c % m, true)?;
        } else {
            for (i, base) in reduced_num.iter().enumerate() {
                put(i, col, base, c - 3 * m, false)?;
            }
        }
    }
    let rows: Vec<Vec<RatFunc<Q::Elem>>> = rows.into_values().collect();
    // The entries at the point, to choose |S| − 1 rows independent there.
    let at_point = |f: &RatFunc<Q::Elem>| -> Result<Q::Elem> {
        let ring1 = PolyRing::new(k.clone(), &["t"], Order::Grevlex)?;
        let consts: Vec<Poly<Q::Elem>> = at.iter().map(|v| ring1.constant(v.clone())).collect();
        let n = ring1.as_constant(&pr.substitute(&f.num, &ring1, &consts)?).unwrap_or_else(|| k.zero());
        let d = ring1.as_constant(&pr.substitute(&f.den, &ring1, &consts)?).unwrap_or_else(|| k.zero());
        k.div(&n, &d)
    };
    let transposed: Vec<Vec<Q::Elem>> =
        (0..ns).map(|c| rows.iter().map(|row| at_point(&row[c])).collect::<Result<Vec<_>>>()).collect::<Result<_>>()?;
    let chosen: Vec<usize> = rref(k, &Matrix::from_rows(transposed)?).pivots().to_vec();
    if chosen.len() != ns - 1 {
        return Ok(None);
    }
    // Solve M_{chosen, S∖last}·u = −M_{chosen, last} over Q(a).
    let nu = ns - 1;
    let mut a: Vec<Vec<RatFunc<Q::Elem>>> = chosen
        .iter()
        .map(|&ri| {
            let mut row: Vec<RatFunc<Q::Elem>> = rows[ri][..nu].to_vec();
            row.push(rf.neg(&rows[ri][nu]));
            row
        })
        .collect();
    for c in 0..nu {
        let Some(p) = (c..nu).find(|&i| !rf.is_zero(&a[i][c])) else {
            return Ok(None);
        };
        a.swap(c, p);
        let inv = rf.inv(&a[c][c])?;
        a[c] = a[c].iter().map(|x| rf.try_mul(x, &inv)).collect::<Result<_>>()?;
        let pivot_row = a[c].clone();
        for (i, row) in a.iter_mut().enumerate() {
            if i != c && !rf.is_zero(&row[c]) {
                let f = row[c].clone();
                for (x, p) in row.iter_mut().zip(&pivot_row).skip(c) {
                    *x = rf.try_sub(x, &rf.try_mul(&f, p)?)?;
                }
            }
        }
    }
    let mut coeffs: Vec<RatFunc<Q::Elem>> = a.iter().map(|row| row[nu].clone()).collect();
    coeffs.push(rf.one());
    // Clear the denominators and the content in Q[a].
    let l = coeffs.iter().fold(pr.one(), |acc, f| lcm(&pr, &acc, &f.den));
    let polys: Vec<Poly<Q::Elem>> = coeffs
        .iter()
        .map(|f| pr.exact_div(&l, &f.den).map(|q| pr.mul(&f.num, &q)).ok_or(Error::NotDivisible))
        .collect::<Result<_>>()?;
    let g = gcd_list(&pr, &polys);
    let polys: Vec<Poly<Q::Elem>> =
        polys.iter().map(|p| pr.exact_div(p, &g).ok_or(Error::NotDivisible)).collect::<Result<_>>()?;
    let mut num: Vec3<Q::Elem> = std::array::from_fn(|_| r.zero());
    let mut den = r.zero();
    for (&c, p) in support.iter().zip(&polys) {
        let term = r.mul(&pr.substitute(p, r, &from_p)?, &mono(c % m)?);
        if c < 3 * m {
            num[c / m] = r.add(&num[c / m], &term);
        } else {
            den = r.add(&den, &term);
        }
    }
    Ok(Some(canonical(r, num, den)?))
}

/// N and D with integer coefficients of content 1 (over all four), the
/// leading coefficient of D positive.
fn canonical<Q: RationalField>(
    r: &PolyRing<Q>,
    num: Vec3<Q::Elem>,
    den: Poly<Q::Elem>,
) -> Result<super::curve::Fraction<Q::Elem>> {
    let k = r.coeff();
    let all = || num.iter().chain(std::iter::once(&den)).flat_map(|p| p.terms().iter().map(|(_, c)| c));
    let mut l = k.one();
    for x in all() {
        l = k.lcm_int(&l, &k.numer_denom(x).1);
    }
    let g = all().map(|x| k.mul(x, &l)).fold(k.zero(), |acc, x| k.gcd_int(&acc, &x));
    let mut s = k.div(&l, &g)?;
    if k.sign(&r.leading_coeff(&den)) == std::cmp::Ordering::Less {
        s = k.neg(&s);
    }
    Ok((num.map(|p| r.scale(&p, &s)), r.scale(&den, &s)))
}
