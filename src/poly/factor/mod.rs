//! Factorisation of polynomials over Q into irreducibles: the squarefree
//! decomposition ([`squarefree`]), univariate factorisation by
//! Zassenhaus's method ([`factor_univariate`]: Cantor–Zassenhaus modulo a
//! prime, Hensel lifting, recombination), multivariate factorisation
//! ([`factor`]: evaluation, Hensel lifting in the other variables,
//! recombination), and univariate factorisation over a real quadratic
//! field ([`factor_over_quadratic`], Trager's norm method), and
//! factorisation of families of polynomials that share factors
//! ([`FactorCache`], [`factor_with_hints`]: trial division by irreducible
//! factors already known before the general method).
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

mod cache;
mod hensel;
mod modlift;
pub mod multivariate;
pub mod quadratic;
mod squarefree;
pub mod univariate;
mod zgcd;

pub use cache::{factor_with_hints, FactorCache};
pub use multivariate::{factor, factor_with};
pub use quadratic::{factor_over_quadratic, QuadFactors};
pub use squarefree::squarefree;
pub use univariate::{factor_univariate, UniFactors};

use super::budget::Limits;
pub(crate) use super::budget::Meter;
use std::time::Duration;

/// Limits for [`factor_with`]; `None` means unlimited. Exceeding one gives
/// [`Error::BudgetExceeded`](crate::error::Error::BudgetExceeded) with the matching
/// [`BudgetKind`](crate::error::BudgetKind).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FactorBudget {
    /// Wall-clock milliseconds ([`BudgetKind::Time`](crate::error::BudgetKind::Time)), checked between steps.
    pub time_ms: Option<u64>,
    /// Terms of the input and of any recombination candidate
    /// ([`BudgetKind::Terms`](crate::error::BudgetKind::Terms)).
    pub terms: Option<usize>,
    /// Total degree of the input ([`BudgetKind::Degree`](crate::error::BudgetKind::Degree)).
    pub degree: Option<u64>,
    /// Subsets of modular or evaluation factors tried in recombination
    /// ([`BudgetKind::Subsets`](crate::error::BudgetKind::Subsets)).
    pub subsets: Option<u64>,
}

impl From<FactorBudget> for Limits {
    fn from(b: FactorBudget) -> Limits {
        Limits {
            time: b.time_ms.map(Duration::from_millis),
            terms: b.terms.map(|t| t as u64),
            degree: b.degree,
            subsets: b.subsets,
            ..Limits::default()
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
