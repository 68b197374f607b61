//! Factorisation of polynomials over Q into irreducibles: the squarefree
//! decomposition ([`squarefree`]), univariate factorisation by
//! Zassenhaus's method ([`factor_univariate`]: Cantor–Zassenhaus modulo a
//! prime, Hensel lifting, recombination), multivariate factorisation
//! ([`factor`]: evaluation, Hensel lifting in the other variables,
//! recombination), and univariate factorisation over a real quadratic
//! field ([`factor_over_quadratic`], Trager's norm method).
//!
//! Canonical form of a [`Factorization`]: `p = content · Π fᵢ^eᵢ` with
//! `content` a nonzero rational, each `fᵢ` primitive (coprime integer
//! coefficients) with a positive leading coefficient in the ring's order,
//! nonconstant, pairwise coprime, squarefree, the list sorted by
//! multiplicity and then by canonical text. **Invariant:** the product is
//! checked to equal the input exactly before a factorisation is returned.
//! [`squarefree`] returns `irreducible: false` (its factors are only
//! squarefree); [`factor`] returns `irreducible: true`, with the argument
//! for each factor's irreducibility in the documentation of
//! [`multivariate`] and [`univariate`].

mod hensel;
pub mod multivariate;
pub mod quadratic;
mod squarefree;
pub mod univariate;
mod zgcd;
mod zp;

pub use multivariate::{factor, factor_with};
pub use quadratic::{factor_over_quadratic, QuadFactors};
pub use squarefree::squarefree;
pub use univariate::{factor_univariate, UniFactors};

use crate::error::{BudgetKind, Error, Result};
use std::time::Instant;

/// Limits for [`factor_with`]; `None` means unlimited. Exceeding one gives
/// [`Error::BudgetExceeded`] with the matching [`BudgetKind`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FactorBudget {
    /// Wall-clock milliseconds ([`BudgetKind::Time`]), checked between steps.
    pub time_ms: Option<u64>,
    /// Terms of the input and of any recombination candidate
    /// ([`BudgetKind::Terms`]).
    pub terms: Option<usize>,
    /// Total degree of the input ([`BudgetKind::Degree`]).
    pub degree: Option<u64>,
    /// Subsets of modular or evaluation factors tried in recombination
    /// ([`BudgetKind::Subsets`]).
    pub subsets: Option<u64>,
}

/// The running account of a [`FactorBudget`].
pub(crate) struct Meter {
    budget: FactorBudget,
    start: Instant,
    subsets: u64,
}

impl Meter {
    /// A meter with the given limits, started now.
    pub fn new(budget: FactorBudget) -> Self {
        Meter { budget, start: Instant::now(), subsets: 0 }
    }
    /// A meter without limits.
    pub fn unlimited() -> Self {
        Self::new(FactorBudget::default())
    }
    /// Fail when the time limit has passed.
    pub fn time(&self) -> Result<()> {
        match self.budget.time_ms {
            Some(ms) if self.start.elapsed().as_millis() as u64 >= ms => {
                Err(Error::BudgetExceeded { what: BudgetKind::Time, limit: ms })
            }
            _ => Ok(()),
        }
    }
    /// Count one recombination subset (and check the time).
    pub fn subset(&mut self) -> Result<()> {
        self.subsets += 1;
        if let Some(n) = self.budget.subsets {
            if self.subsets > n {
                return Err(Error::BudgetExceeded { what: BudgetKind::Subsets, limit: n });
            }
        }
        self.time()
    }
    /// Fail when a polynomial has more terms than allowed.
    pub fn terms(&self, n: usize) -> Result<()> {
        match self.budget.terms {
            Some(t) if n > t => Err(Error::BudgetExceeded { what: BudgetKind::Terms, limit: t as u64 }),
            _ => Ok(()),
        }
    }
    /// Fail when the input degree is beyond the limit.
    pub fn degree(&self, d: u64) -> Result<()> {
        match self.budget.degree {
            Some(t) if d > t => Err(Error::BudgetExceeded { what: BudgetKind::Degree, limit: t }),
            _ => Ok(()),
        }
    }
}

use super::ring::{Poly, PolyRing};
use crate::field::{RationalField, Ring};

/// A factorisation `content · Π fᵢ^eᵢ` (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct Factorization<E> {
    /// The rational content (with the sign).
    pub content: E,
    /// The factors with their multiplicities, sorted canonically.
    pub factors: Vec<(Poly<E>, u32)>,
    /// Whether every factor is proved irreducible over Q (as [`factor`]
    /// does). `false` means the factors are only squarefree and pairwise
    /// coprime (as from [`squarefree`]).
    pub irreducible: bool,
}

impl<E: Clone> Factorization<E> {
    /// The text `c * (f1)^e1 * (f2)^e2 …` (exponent 1 omitted; just `c`
    /// for a constant).
    pub fn to_text<Q: RationalField<Elem = E>>(&self, ring: &PolyRing<Q>) -> String {
        let mut s = ring.coeff().fmt_elem(&self.content);
        for (f, e) in &self.factors {
            s.push_str(&format!(" * ({})", ring.fmt_elem(f)));
            if *e != 1 {
                s.push_str(&format!("^{e}"));
            }
        }
        s
    }
    /// The product `content · Π fᵢ^eᵢ`.
    pub fn expand<Q: RationalField<Elem = E>>(&self, ring: &PolyRing<Q>) -> Poly<E> {
        let mut p = ring.constant(self.content.clone());
        for (f, e) in &self.factors {
            p = ring.mul(&p, &ring.pow(f, *e as u64));
        }
        p
    }
}
