//! The saturation `I : x^∞ = {f : x^k·f ∈ I for some k}` of a homogeneous
//! ideal by one of its ring's variables, by Bayer's theorem.
//!
//! The object: for `I` homogeneous, `V(I : x^∞)` is the closure of
//! `V(I) \ {x = 0}` (projectively: the components of `V(I)` not inside the
//! hyperplane `x = 0`). Method (Bayer 1982; Bayer–Stillman 1987): in
//! grevlex with `x` the **last** variable, a homogeneous `f` has `x | f`
//! exactly when `x | lm(f)`, so dividing each element of the reduced
//! Gröbner basis of `I` by its largest power of `x` gives a Gröbner basis of
//! `I : x^∞`. Canonical form of the result: the reduced Gröbner basis of
//! `I : x^∞` in the caller's ring and order.

use super::ideal::transport;
use super::{groebner_with, Options};
use crate::error::{Error, Result};
use crate::field::Field;
use crate::poly::mono::Order;
use crate::poly::ring::{Poly, PolyRing};

/// The reduced Gröbner basis, in `ring`'s order, of `(gens) : x_var^∞`
/// (see the module documentation), computed with `opts` (the grevlex basis
/// with `x_var` last, then the reduced basis of the quotients in `ring`).
/// Errors with [`Error::Unsupported`] when a generator is not homogeneous
/// (Bayer's theorem needs it), [`Error::Dimension`] when `var` is not a
/// variable of `ring`, and the errors of [`groebner_with`].
pub fn saturate_by_var<F: Field>(
    ring: &PolyRing<F>,
    gens: &[Poly<F::Elem>],
    var: usize,
    opts: &Options,
) -> Result<Vec<Poly<F::Elem>>> {
    let n = ring.nvars();
    if var >= n {
        return Err(Error::Dimension {
            op: "saturate_by_var",
            expected: format!("a variable index below {n}"),
            got: var.to_string(),
        });
    }
    if let Some(g) = gens.iter().find(|g| !is_homogeneous(ring, g)) {
        return Err(Error::Unsupported {
            what: format!(
                "saturation by a variable of an inhomogeneous generator ({} terms): Bayer's theorem needs homogeneous input",
                g.nterms()
            ),
        });
    }
    // The ring with `var` moved last, in grevlex.
    let order: Vec<usize> = (0..n).filter(|&i| i != var).chain([var]).collect();
    let names: Vec<&str> = order.iter().map(|&i| ring.vars()[i].as_str()).collect();
    let last = PolyRing::new(ring.coeff().clone(), &names, Order::Grevlex)?;
    let mut to_last = vec![0; n];
    for (pos, &i) in order.iter().enumerate() {
        to_last[i] = pos;
    }
    let moved = gens.iter().map(|g| transport(ring, &last, &to_last, g)).collect::<Result<Vec<_>>>()?;
    let basis = groebner_with(&last, &moved, opts)?;
    let quotients = basis.iter().map(|g| strip_last(&last, g)).collect::<Result<Vec<_>>>()?;
    let back = quotients.iter().map(|g| transport(&last, ring, &order, g)).collect::<Result<Vec<_>>>()?;
    groebner_with(ring, &back, opts)
}

/// `g` divided by the largest power of the last variable of `ring` that
/// divides it.
fn strip_last<F: Field>(ring: &PolyRing<F>, g: &Poly<F::Elem>) -> Result<Poly<F::Elem>> {
    let v = ring.nvars() - 1;
    let k = g.terms().iter().map(|(m, _)| ring.exp(*m, v)).min().unwrap_or(0);
    let terms = g
        .terms()
        .iter()
        .map(|(m, c)| {
            let mut e = ring.exps(*m);
            e[v] -= k;
            (e, c.clone())
        })
        .collect();
    ring.from_terms(terms)
}

/// Whether every term of `g` has the same total degree.
pub(crate) fn is_homogeneous<F: Field>(ring: &PolyRing<F>, g: &Poly<F::Elem>) -> bool {
    let deg = |m| ring.exps(m).iter().map(|&e| e as u64).sum::<u64>();
    let mut it = g.terms().iter().map(|(m, _)| deg(*m));
    match it.next() {
        None => true,
        Some(d) => it.all(|e| e == d),
    }
}
