//! Factorisation of univariate polynomials with rational coefficients over
//! a real quadratic field `K = Q(√d)` (Trager's norm method).
//!
//! For an irreducible `g ∈ Q[x]` (from [`super::factor_univariate`]) and
//! `α = √d`: find the least shift `s` in `0, 1, −1, 2, −2, …` for which the
//! norm `N(x) = g(x − sα) · g(x + sα) ∈ Q[x]` is squarefree; factor `N`
//! over Q; then the irreducible factors of `g(x − sα)` over `K` are
//! `gcd_K(g(x − sα), h)` for the irreducible factors `h` of `N`
//! (Trager 1976: with `N` squarefree, `h ↦ gcd(g_s, h)` is a bijection onto
//! the irreducible factors of `g_s` over `K`), shifted back by `x ↦ x + sα`.
//! So every returned factor is irreducible over `K`. The gcds are Euclid's
//! over the [`NumberField`] (a [`crate::field::Field`]).
//!
//! Canonical form: the leading coefficient of the input (a rational), and
//! monic factors over `K` (coefficients ascending, elements of `K`) with
//! their multiplicities, sorted by multiplicity, degree, then canonical
//! text. The product is checked against the input.

use super::univariate::factor_univariate;
use crate::error::{Error, Result};
use crate::field::{NumberField, RationalField, Ring};
use crate::poly::dense;

/// A factorisation over `Q(√d)`: `lead · Π fᵢ^eᵢ` with the `fᵢ` monic and
/// irreducible over `field`.
#[derive(Clone, Debug)]
pub struct QuadFactors<Q: RationalField> {
    /// The field `Q(√d)`.
    pub field: NumberField<Q>,
    /// The leading coefficient of the input.
    pub lead: Q::Elem,
    /// The monic irreducible factors over `field` with multiplicities.
    pub factors: Vec<(Vec<Vec<Q::Elem>>, u32)>,
}

impl<Q: RationalField> QuadFactors<Q> {
    /// The text `c * (f1)^e1 * …` in the variable `var`.
    pub fn to_text(&self, var: &str) -> String {
        let mut s = self.field.base().fmt_elem(&self.lead);
        for (f, e) in &self.factors {
            s.push_str(&format!(" * ({})", dense::to_text(&self.field, f, var)));
            if *e != 1 {
                s.push_str(&format!("^{e}"));
            }
        }
        s
    }
}

/// The factorisation of `p ∈ Q[x]` (coefficients ascending) into
/// irreducibles over `Q(√d)`, `d` a positive non-square integer (the
/// embedding of [`NumberField::sqrt`]; otherwise its error). See the module
/// documentation for the method and the form. [`Error::DivisionByZero`]
/// for `p = 0`.
pub fn factor_over_quadratic<Q: RationalField>(q: &Q, d: i64, p: &[Q::Elem]) -> Result<QuadFactors<Q>> {
    let k = NumberField::sqrt(q.clone(), d)?;
    let (_, fs) = factor_univariate(q, p)?;
    let lift = |f: &[Q::Elem]| -> Vec<Vec<Q::Elem>> { f.iter().map(|c| k.from_base(c.clone())).collect() };
    let mut out: Vec<(Vec<Vec<Q::Elem>>, u32)> = Vec::new();
    for (g, e) in &fs {
        for h in split(&k, &lift(g))? {
            out.push((h, *e));
        }
    }
    out.sort_by_cached_key(|(f, e)| (*e, f.len(), dense::to_text(&k, f, "x")));
    let lead = p.iter().rev().find(|c| !q.is_zero(c)).cloned().ok_or(Error::DivisionByZero)?;
    let mut prod = vec![k.from_base(lead.clone())];
    for (f, e) in &out {
        for _ in 0..*e {
            prod = dense::mul(&k, &prod, f);
        }
    }
    let mut want = lift(p);
    dense::trim(&k, &mut want);
    if prod != want {
        return Err(Error::FactorCheck { poly: dense::to_text(q, p, "x") });
    }
    Ok(QuadFactors { field: k, lead, factors: out })
}

/// The conjugate `a + bα ↦ a − bα` of a polynomial over `Q(√d)`.
fn conjugate<Q: RationalField>(k: &NumberField<Q>, f: &[Vec<Q::Elem>]) -> Vec<Vec<Q::Elem>> {
    f.iter()
        .map(|c| {
            k.from_coeffs(
                &c.iter()
                    .enumerate()
                    .map(|(i, x)| if i == 1 { k.base().neg(x) } else { x.clone() })
                    .collect::<Vec<_>>(),
            )
        })
        .collect()
}

/// The monic irreducible factors over `k` of `g`, irreducible over Q.
fn split<Q: RationalField>(k: &NumberField<Q>, g: &[Vec<Q::Elem>]) -> Result<Vec<Vec<Vec<Q::Elem>>>> {
    let q = k.base();
    if g.len() <= 2 {
        return Ok(vec![dense::monic(k, g)]);
    }
    for step in 0..64i64 {
        let s = if step % 2 == 1 { (step + 1) / 2 } else { -step / 2 };
        let sa = k.mul(&k.from_i64(s), &k.gen());
        let gs = dense::shift(k, g, &k.neg(&sa));
        let norm_k = dense::mul(k, &gs, &conjugate(k, &gs));
        let norm: Vec<Q::Elem> =
            norm_k.iter().map(|c| k.as_rational(c).ok_or(Error::NotDivisible)).collect::<Result<_>>()?;
        if dense::gcd(q, &norm, &dense::derivative(q, &norm)).len() != 1 {
            continue;
        }
        let (_, hs) = factor_univariate(q, &norm)?;
        if hs.len() == 1 {
            return Ok(vec![dense::monic(k, g)]);
        }
        let mut out = Vec::with_capacity(hs.len());
        for (h, _) in &hs {
            let hk: Vec<Vec<Q::Elem>> = h.iter().map(|c| k.from_base(c.clone())).collect();
            let f = dense::gcd(k, &gs, &hk);
            out.push(dense::monic(k, &dense::shift(k, &f, &sa)));
        }
        return Ok(out);
    }
    Err(Error::Unsupported { what: "no squarefree norm among 64 shifts".into() })
}
