//! Univariate factorisation over a real quadratic field Q(√d) (to come).

use super::univariate::UniFactors;
use crate::error::{Error, Result};
use crate::field::RationalField;

/// Placeholder (to come): factorisation over Q(√d).
pub fn factor_over_quadratic<Q: RationalField>(_q: &Q, _d: i64, _p: &[Q::Elem]) -> Result<UniFactors<Q::Elem>> {
    Err(Error::Unsupported { what: "factor_over_quadratic".into() })
}
