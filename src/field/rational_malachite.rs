//! Q on the malachite backend: elements are [`malachite_q::Rational`], always
//! in lowest terms with a positive denominator (malachite's own invariant).
//! This is the fast default of tetrapair.

use super::{BigInteger, Field, RationalField, Ring};
use crate::error::{Error, Result};
use malachite_base::num::arithmetic::traits::{
    AddMulAssign, DivExact, DivisibleBy, FloorSqrt, Gcd, Lcm, Mod, ModInverse, Reciprocal, Sign, SubMulAssign,
};
use malachite_base::num::basic::traits::{One, Zero};
use malachite_base::num::conversion::traits::RoundingFrom;
use malachite_base::num::logic::traits::SignificantBits;
use malachite_base::rounding_modes::RoundingMode;
use malachite_nz::integer::Integer;
use malachite_nz::natural::Natural;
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

impl BigInteger for Integer {
    fn zero() -> Integer {
        Integer::ZERO
    }
    fn one() -> Integer {
        Integer::ONE
    }
    fn from_i64(n: i64) -> Integer {
        Integer::from(n)
    }
    fn from_u64(n: u64) -> Integer {
        Integer::from(n)
    }
    fn to_i64(&self) -> Option<i64> {
        i64::try_from(self).ok()
    }
    fn is_zero(&self) -> bool {
        *self == Integer::ZERO
    }
    fn sign(&self) -> Ordering {
        Sign::sign(self)
    }
    fn abs(&self) -> Integer {
        Integer::from(self.unsigned_abs_ref().clone())
    }
    fn neg(&self) -> Integer {
        -self
    }
    fn add(&self, b: &Integer) -> Integer {
        self + b
    }
    fn sub(&self, b: &Integer) -> Integer {
        self - b
    }
    fn mul(&self, b: &Integer) -> Integer {
        self * b
    }
    fn add_assign(&mut self, b: &Integer) {
        *self += b;
    }
    fn sub_assign(&mut self, b: &Integer) {
        *self -= b;
    }
    fn mul_assign(&mut self, b: &Integer) {
        *self *= b;
    }
    fn add_mul_assign(&mut self, b: &Integer, c: &Integer) {
        AddMulAssign::add_mul_assign(self, b, c);
    }
    fn sub_mul_assign(&mut self, b: &Integer, c: &Integer) {
        SubMulAssign::sub_mul_assign(self, b, c);
    }
    fn div_exact(&self, b: &Integer) -> Integer {
        DivExact::div_exact(self, b)
    }
    fn divisible_by(&self, b: &Integer) -> bool {
        DivisibleBy::divisible_by(self, b)
    }
    fn modulo(&self, m: &Integer) -> Integer {
        self.mod_op(m)
    }
    fn mod_u64(&self, p: u64) -> u64 {
        u64::try_from(&self.mod_op(Integer::from(p))).expect("a residue is below p")
    }
    fn gcd(&self, b: &Integer) -> Integer {
        Integer::from(self.unsigned_abs_ref().gcd(b.unsigned_abs_ref()))
    }
    fn mod_inverse(&self, m: &Integer) -> Option<Integer> {
        let mn = Natural::try_from(m).ok()?;
        let cn = Natural::try_from(self.mod_op(m)).expect("a residue modulo a positive m is nonnegative");
        if cn == Natural::ZERO {
            return None;
        }
        cn.mod_inverse(mn).map(Integer::from)
    }
    fn shl(&self, n: u64) -> Integer {
        self << n
    }
    fn shr(&self, n: u64) -> Integer {
        self >> n
    }
    fn floor_sqrt(&self) -> Integer {
        FloorSqrt::floor_sqrt(self)
    }
    fn bits(&self) -> u64 {
        self.unsigned_abs_ref().significant_bits()
    }
    fn parse(s: &str) -> Option<Integer> {
        if !is_decimal_integer(s) {
            return None;
        }
        Integer::from_str(s).ok()
    }
}

impl RationalField for QMal {
    type Int = Integer;

    fn to_int(&self, a: &Rational) -> Option<Integer> {
        Integer::try_from(a).ok()
    }
    fn from_int(&self, z: &Integer) -> Rational {
        Rational::from(z)
    }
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
