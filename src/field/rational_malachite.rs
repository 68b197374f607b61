//! Q on the malachite backend: elements are [`malachite_q::Rational`], always
//! in lowest terms with a positive denominator (malachite's own invariant).
//! This is the fast default of tetrapair.

use super::{Field, RationalField, Ring};
use crate::error::{Error, Result};
use malachite_base::num::arithmetic::traits::{Gcd, Lcm, Reciprocal, Sign};
use malachite_base::num::basic::traits::{One, Zero};
use malachite_base::num::conversion::traits::RoundingFrom;
use malachite_base::rounding_modes::RoundingMode;
use malachite_nz::integer::Integer;
use malachite_q::Rational;
use std::cmp::Ordering;
use std::str::FromStr;

/// The field Q with malachite rationals (the default backend).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct QMal;

impl Ring for QMal {
    type Elem = Rational;

    fn zero(&self) -> Rational {
        Rational::ZERO
    }
    fn one(&self) -> Rational {
        Rational::ONE
    }
    fn from_i64(&self, n: i64) -> Rational {
        Rational::from(n)
    }
    fn from_i128(&self, n: i128) -> Rational {
        Rational::from(Integer::from(n))
    }
    fn is_zero(&self, a: &Rational) -> bool {
        *a == Rational::ZERO
    }
    fn is_one(&self, a: &Rational) -> bool {
        *a == Rational::ONE
    }
    fn add(&self, a: &Rational, b: &Rational) -> Rational {
        a + b
    }
    fn sub(&self, a: &Rational, b: &Rational) -> Rational {
        a - b
    }
    fn neg(&self, a: &Rational) -> Rational {
        -a
    }
    fn mul(&self, a: &Rational, b: &Rational) -> Rational {
        a * b
    }
    fn add_assign(&self, a: &mut Rational, b: &Rational) {
        *a += b;
    }
    fn exact_div(&self, a: &Rational, b: &Rational) -> Option<Rational> {
        if self.is_zero(b) {
            return if self.is_zero(a) { Some(Rational::ZERO) } else { None };
        }
        Some(a / b)
    }
    fn to_small_int(&self, a: &Rational) -> Option<i64> {
        if *a.denominator_ref() != 1u32 {
            return None;
        }
        let n = Integer::try_from(a).ok()?;
        i64::try_from(&n).ok()
    }
    fn fmt_elem(&self, a: &Rational) -> String {
        a.to_string()
    }
    fn fmt_latex(&self, a: &Rational) -> String {
        latex_fraction(&a.to_string())
    }
    fn is_negative_display(&self, a: &Rational) -> bool {
        a.sign() == Ordering::Less
    }
}

/// LaTeX of a canonical fraction string `-n/d`: `-\frac{n}{d}`.
pub(crate) fn latex_fraction(s: &str) -> String {
    match s.split_once('/') {
        None => s.to_string(),
        Some((n, d)) => match n.strip_prefix('-') {
            Some(n) => format!("-\\frac{{{n}}}{{{d}}}"),
            None => format!("\\frac{{{n}}}{{{d}}}"),
        },
    }
}

impl Field for QMal {
    fn inv(&self, a: &Rational) -> Result<Rational> {
        if self.is_zero(a) {
            return Err(Error::DivisionByZero);
        }
        Ok(a.reciprocal())
    }
    fn div(&self, a: &Rational, b: &Rational) -> Result<Rational> {
        if self.is_zero(b) {
            return Err(Error::DivisionByZero);
        }
        Ok(a / b)
    }
    fn from_decimal_str(&self, digits: &str) -> Option<Rational> {
        if !is_decimal_integer(digits) {
            return None;
        }
        Integer::from_str(digits).ok().map(Rational::from)
    }
}

/// Whether `s` is an optional `-` followed by one or more ASCII digits.
pub(crate) fn is_decimal_integer(s: &str) -> bool {
    let body = s.strip_prefix('-').unwrap_or(s);
    !body.is_empty() && body.bytes().all(|b| b.is_ascii_digit())
}

impl RationalField for QMal {
    fn sign(&self, a: &Rational) -> Ordering {
        a.sign()
    }
    fn cmp(&self, a: &Rational, b: &Rational) -> Ordering {
        a.cmp(b)
    }
    fn is_integer(&self, a: &Rational) -> bool {
        *a.denominator_ref() == 1u32
    }
    fn to_rational(&self, a: &Rational) -> Rational {
        a.clone()
    }
    fn from_rational(&self, q: &Rational) -> Rational {
        q.clone()
    }
    fn to_f64(&self, a: &Rational) -> f64 {
        f64::rounding_from(a, RoundingMode::Nearest).0
    }
    fn numer_denom(&self, a: &Rational) -> (Rational, Rational) {
        let (n, d) = a.to_numerator_and_denominator();
        let n = Rational::from(n);
        let n = if a.sign() == Ordering::Less { -n } else { n };
        (n, Rational::from(d))
    }
    fn gcd_int(&self, a: &Rational, b: &Rational) -> Rational {
        let (na, nb) = (a.numerator_ref(), b.numerator_ref());
        Rational::from(na.gcd(nb))
    }
    fn lcm_int(&self, a: &Rational, b: &Rational) -> Rational {
        let (na, nb) = (a.numerator_ref(), b.numerator_ref());
        Rational::from(na.lcm(nb))
    }
    fn backend_name(&self) -> &'static str {
        "malachite"
    }
}
