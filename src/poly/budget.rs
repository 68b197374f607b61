//! The one budget meter of the engine: limits on time, terms, degree,
//! recombination subsets, critical pairs and basis size, and the running
//! account that every long computation (factorisation, Gröbner bases)
//! checks between its steps.
//!
//! The public budgets ([`crate::poly::factor::FactorBudget`],
//! [`crate::poly::groebner::Budget`]) convert into [`Limits`]; a limit
//! reached is [`Error::BudgetExceeded`] with the matching [`BudgetKind`].

use crate::error::{BudgetKind, Error, Result};
use std::time::{Duration, Instant};

/// Resource limits; `None` means unlimited.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Limits {
    /// Wall-clock time from the start ([`BudgetKind::Time`]).
    pub time: Option<Duration>,
    /// Terms of one polynomial ([`BudgetKind::Terms`]).
    pub terms: Option<u64>,
    /// Total degree of an input ([`BudgetKind::Degree`]).
    pub degree: Option<u64>,
    /// Recombination subsets tried ([`BudgetKind::Subsets`]).
    pub subsets: Option<u64>,
    /// Critical pairs reduced ([`BudgetKind::Pairs`]).
    pub pairs: Option<u64>,
    /// Polynomials in a basis under construction ([`BudgetKind::BasisSize`]).
    pub basis: Option<u64>,
}

/// The running account of a computation under [`Limits`]: the clock
/// started with it and the counts so far.
#[derive(Clone, Debug)]
pub(crate) struct Meter {
    limits: Limits,
    start: Instant,
    subsets: u64,
    pairs: u64,
}

/// `Err(BudgetExceeded)` when `n` is beyond `limit`.
fn check(what: BudgetKind, limit: Option<u64>, n: u64) -> Result<()> {
    match limit {
        Some(l) if n > l => Err(Error::BudgetExceeded { what, limit: l }),
        _ => Ok(()),
    }
}

impl Meter {
    /// A meter with the given limits, started now.
    pub fn new(limits: impl Into<Limits>) -> Meter {
        Meter { limits: limits.into(), start: Instant::now(), subsets: 0, pairs: 0 }
    }
    /// A meter without limits.
    pub fn unlimited() -> Meter {
        Meter::new(Limits::default())
    }
    /// Fail when the time limit has passed.
    pub fn time(&self) -> Result<()> {
        match self.limits.time {
            Some(d) if self.start.elapsed() >= d => {
                Err(Error::BudgetExceeded { what: BudgetKind::Time, limit: d.as_millis() as u64 })
            }
            _ => Ok(()),
        }
    }
    /// Count one recombination subset (and check the time).
    pub fn subset(&mut self) -> Result<()> {
        self.subsets += 1;
        check(BudgetKind::Subsets, self.limits.subsets, self.subsets)?;
        self.time()
    }
    /// Count one critical pair (and check the time).
    pub fn pair(&mut self) -> Result<()> {
        self.pairs += 1;
        check(BudgetKind::Pairs, self.limits.pairs, self.pairs)?;
        self.time()
    }
    /// Fail when a polynomial has more terms than allowed.
    pub fn terms(&self, n: usize) -> Result<()> {
        check(BudgetKind::Terms, self.limits.terms, n as u64)
    }
    /// Fail when an input degree is beyond the limit.
    pub fn degree(&self, d: u64) -> Result<()> {
        check(BudgetKind::Degree, self.limits.degree, d)
    }
    /// Fail when a basis under construction is larger than allowed.
    pub fn basis(&self, size: usize) -> Result<()> {
        check(BudgetKind::BasisSize, self.limits.basis, size as u64)
    }
}
