//! Factorisation with known factors: trial division by irreducible
//! factors already found (in earlier polynomials of a family, or given as
//! hints) before the general method runs on what is left.
//!
//! Why: the polynomials of one computation share factors. The fifteen
//! uncancelled minors of `[A | c]` (claim C03) each carry
//! `(w² + x² + y² + z²)⁵`, and the squarefree decomposition that finds that
//! power (multivariate gcds with a derivative) is nearly all of a cold
//! factorisation. Once one minor has given the factor, dividing the next
//! minor by it five times costs a fraction of a millisecond.
//!
//! **Soundness.** A [`FactorCache`] stores only factors that a
//! factorisation marked `irreducible` returned (canonical: primitive,
//! positive leading coefficient), so each stored factor is a proved
//! irreducible. [`FactorCache::factor`] divides `p` by each known `g` as
//! often as `g` divides exactly, giving `p = Π gᵢ^kᵢ · r` with no `gᵢ`
//! dividing `r`; then `r` is factored by the general method. The factors
//! of `r` are irreducible and none is an associate of a `gᵢ` (it would
//! divide `r`), so the union is the factorisation into pairwise coprime
//! irreducibles; by unique factorisation it is the one [`factor`] returns
//! (same canonical factors, multiplicities and content). The product is
//! checked against `p` before the result is returned, as in [`factor`].

use super::{factor_with, FactorBudget, Factorization};
use crate::error::{Error, Result};
use crate::field::{RationalField, Ring};
use crate::poly::ring::{Poly, PolyRing};

/// Proved irreducible factors found so far, tried by trial division
/// before each new factorisation (see the module documentation).
#[derive(Clone, Debug)]
pub struct FactorCache<E> {
    known: Vec<Poly<E>>,
}

impl<E> Default for FactorCache<E> {
    fn default() -> Self {
        FactorCache { known: Vec::new() }
    }
}

impl<E: Clone + PartialEq> FactorCache<E> {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// The known irreducible factors, in the order they were learned.
    pub fn known(&self) -> &[Poly<E>] {
        &self.known
    }

    /// Learn the factors of `f` when it is certified irreducible
    /// (`f.irreducible`); a factorisation that is only squarefree teaches
    /// nothing (its factors may be reducible). Private: only the results
    /// of the factorisation routines are learned, never a hand-made
    /// [`Factorization`].
    fn learn(&mut self, f: &Factorization<E>) {
        if !f.irreducible {
            return;
        }
        for (g, _) in &f.factors {
            if !self.known.contains(g) {
                self.known.push(g.clone());
            }
        }
    }

    /// Learn the irreducible factors of the hint `h` (factored by
    /// [`factor`](super::factor); a constant or zero hint teaches nothing).
    pub fn learn_poly<Q: RationalField<Elem = E>>(&mut self, ring: &PolyRing<Q>, h: &Poly<E>) -> Result<()> {
        if h.is_zero() || ring.is_constant(h) {
            return Ok(());
        }
        let f = factor_with(ring, h, &FactorBudget::default())?;
        self.learn(&f);
        Ok(())
    }

    /// The factorisation of `p` into irreducibles, as [`factor`](super::factor)
    /// returns it, with the known factors tried first; the new factors are
    /// learned.
    pub fn factor<Q: RationalField<Elem = E>>(&mut self, ring: &PolyRing<Q>, p: &Poly<E>) -> Result<Factorization<E>> {
        self.factor_by(ring, p, |r, q| factor_with(r, q, &FactorBudget::default()))
    }

    /// [`FactorCache::factor`] within a [`FactorBudget`] (the budget
    /// applies to the factorisation of the part left after trial division).
    pub fn factor_with<Q: RationalField<Elem = E>>(
        &mut self,
        ring: &PolyRing<Q>,
        p: &Poly<E>,
        budget: &FactorBudget,
    ) -> Result<Factorization<E>> {
        self.factor_by(ring, p, |r, q| factor_with(r, q, budget))
    }

    /// [`FactorCache::factor`] with `base` as the general method for the
    /// part left after trial division. The result is `irreducible` when
    /// `base`'s is; only then are its factors learned.
    pub fn factor_by<Q: RationalField<Elem = E>>(
        &mut self,
        ring: &PolyRing<Q>,
        p: &Poly<E>,
        base: impl FnOnce(&PolyRing<Q>, &Poly<E>) -> Result<Factorization<E>>,
    ) -> Result<Factorization<E>> {
        if p.is_zero() {
            return Err(Error::DivisionByZero);
        }
        let (found, rest) = divide_out(ring, &self.known, p);
        let base_f = base(ring, &rest)?;
        self.learn(&base_f);
        let mut factors = found;
        for (g, e) in &base_f.factors {
            match factors.iter_mut().find(|(h, _)| h == g) {
                Some((_, m)) => *m += e,
                None => factors.push((g.clone(), *e)),
            }
        }
        factors.sort_by_cached_key(|(f, e)| (*e, ring.fmt_elem(f)));
        let k = ring.coeff();
        let mut out = Factorization { content: k.one(), factors, irreducible: base_f.irreducible };
        let prod = out.expand(ring);
        out.content = k.div(&ring.leading_coeff(p), &ring.leading_coeff(&prod))?;
        if ring.scale(&prod, &out.content) != *p {
            return Err(Error::FactorCheck { poly: ring.fmt_elem(p) });
        }
        Ok(out)
    }
}

/// Factors with multiplicities.
type Factors<Q> = Vec<(Poly<<Q as Ring>::Elem>, u32)>;

/// Divide `p` by each of `known` as often as it divides exactly: the
/// dividing factors with their multiplicities and the quotient. A factor
/// of larger degree than the quotient in some variable is skipped without
/// a division.
fn divide_out<Q: RationalField>(
    ring: &PolyRing<Q>,
    known: &[Poly<Q::Elem>],
    p: &Poly<Q::Elem>,
) -> (Factors<Q>, Poly<Q::Elem>) {
    let n = ring.nvars();
    let mut rest = p.clone();
    let mut found = Vec::new();
    for g in known {
        let mut e = 0u32;
        loop {
            let fits = (0..n).all(|v| ring.degree_in(g, v).unwrap_or(0) <= ring.degree_in(&rest, v).unwrap_or(0));
            if !fits || ring.is_constant(&rest) {
                break;
            }
            match ring.exact_div(&rest, g) {
                Some(q) => {
                    rest = q;
                    e += 1;
                }
                None => break,
            }
        }
        if e > 0 {
            found.push((g.clone(), e));
        }
    }
    (found, rest)
}

/// The factorisation of `p` into irreducibles with the irreducible factors
/// of the `hints` tried first by trial division (see the module
/// documentation): the same result as [`factor`](super::factor), faster
/// when the hints carry repeated factors of `p`. Each hint is factored
/// itself first, so hints should be small (or already irreducible).
pub fn factor_with_hints<Q: RationalField>(
    ring: &PolyRing<Q>,
    p: &Poly<Q::Elem>,
    hints: &[Poly<Q::Elem>],
) -> Result<Factorization<Q::Elem>> {
    let mut cache = FactorCache::new();
    for h in hints {
        cache.learn_poly(ring, h)?;
    }
    cache.factor(ring, p)
}
