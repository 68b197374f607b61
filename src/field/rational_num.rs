//! Q on the num backend: elements are [`num_rational::BigRational`], always
//! reduced with a positive denominator (num's own invariant after every
//! operation). An independent second backend: every identity that tetrapair
//! proves can be proved again here with unrelated bignum code.

use super::{BigInteger, Field, RationalField, Ring};
use crate::error::{Error, Result};
use malachite_q::Rational;
use num_bigint::{BigInt, Sign};
use num_integer::{Integer, Roots};
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::str::FromStr;

/// The field Q with num's big rationals (the second, independent backend).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct QNum;

impl Ring for QNum {
    type Elem = BigRational;

    fn zero(&self) -> BigRational {
        BigRational::zero()
    }
    fn one(&self) -> BigRational {
        BigRational::one()
    }
    fn from_i64(&self, n: i64) -> BigRational {
        BigRational::from_integer(BigInt::from(n))
    }
    fn from_i128(&self, n: i128) -> BigRational {
        BigRational::from_integer(BigInt::from(n))
    }
    fn is_zero(&self, a: &BigRational) -> bool {
        a.is_zero()
    }
    fn is_one(&self, a: &BigRational) -> bool {
        a.is_one()
    }
    fn add(&self, a: &BigRational, b: &BigRational) -> BigRational {
        a + b
    }
    fn sub(&self, a: &BigRational, b: &BigRational) -> BigRational {
        a - b
    }
    fn neg(&self, a: &BigRational) -> BigRational {
        -a
    }
    fn mul(&self, a: &BigRational, b: &BigRational) -> BigRational {
        a * b
    }
    fn add_assign(&self, a: &mut BigRational, b: &BigRational) {
        *a += b;
    }
    fn exact_div(&self, a: &BigRational, b: &BigRational) -> Option<BigRational> {
        if b.is_zero() {
            return if a.is_zero() { Some(BigRational::zero()) } else { None };
        }
        Some(a / b)
    }
    fn to_small_int(&self, a: &BigRational) -> Option<i64> {
        if !a.is_integer() {
            return None;
        }
        ToPrimitive::to_i64(a.numer())
    }
    fn fmt_elem(&self, a: &BigRational) -> String {
        // num prints integers without "/1", fractions as "n/d": the same
        // canonical text as malachite.
        a.to_string()
    }
    fn fmt_latex(&self, a: &BigRational) -> String {
        super::rational_malachite::latex_fraction(&a.to_string())
    }
    fn is_negative_display(&self, a: &BigRational) -> bool {
        a.is_negative()
    }
}

impl Field for QNum {
    fn inv(&self, a: &BigRational) -> Result<BigRational> {
        if a.is_zero() {
            return Err(Error::DivisionByZero);
        }
        Ok(a.recip())
    }
    fn div(&self, a: &BigRational, b: &BigRational) -> Result<BigRational> {
        if b.is_zero() {
            return Err(Error::DivisionByZero);
        }
        Ok(a / b)
    }
    fn from_decimal_str(&self, digits: &str) -> Option<BigRational> {
        if !super::rational_malachite::is_decimal_integer(digits) {
            return None;
        }
        BigInt::from_str(digits).ok().map(BigRational::from_integer)
    }
}

impl BigInteger for BigInt {
    fn zero() -> BigInt {
        Zero::zero()
    }
    fn one() -> BigInt {
        One::one()
    }
    fn from_i64(n: i64) -> BigInt {
        BigInt::from(n)
    }
    fn from_u64(n: u64) -> BigInt {
        BigInt::from(n)
    }
    fn to_i64(&self) -> Option<i64> {
        ToPrimitive::to_i64(self)
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn sign(&self) -> Ordering {
        match BigInt::sign(self) {
            Sign::Minus => Ordering::Less,
            Sign::NoSign => Ordering::Equal,
            Sign::Plus => Ordering::Greater,
        }
    }
    fn abs(&self) -> BigInt {
        Signed::abs(self)
    }
    fn neg(&self) -> BigInt {
        -self
    }
    fn add(&self, b: &BigInt) -> BigInt {
        self + b
    }
    fn sub(&self, b: &BigInt) -> BigInt {
        self - b
    }
    fn mul(&self, b: &BigInt) -> BigInt {
        self * b
    }
    fn add_assign(&mut self, b: &BigInt) {
        *self += b;
    }
    fn sub_assign(&mut self, b: &BigInt) {
        *self -= b;
    }
    fn mul_assign(&mut self, b: &BigInt) {
        *self *= b;
    }
    fn add_mul_assign(&mut self, b: &BigInt, c: &BigInt) {
        *self += b * c;
    }
    fn sub_mul_assign(&mut self, b: &BigInt, c: &BigInt) {
        *self -= b * c;
    }
    fn div_exact(&self, b: &BigInt) -> BigInt {
        self / b
    }
    fn divisible_by(&self, b: &BigInt) -> bool {
        if Zero::is_zero(b) {
            return Zero::is_zero(self);
        }
        Zero::is_zero(&(self % b))
    }
    fn modulo(&self, m: &BigInt) -> BigInt {
        self.mod_floor(m)
    }
    fn mod_u64(&self, p: u64) -> u64 {
        let r = (self % p).to_i128().expect("a remainder is below p");
        r.rem_euclid(p as i128) as u64
    }
    fn gcd(&self, b: &BigInt) -> BigInt {
        Integer::gcd(self, b)
    }
    fn mod_inverse(&self, m: &BigInt) -> Option<BigInt> {
        self.mod_floor(m).modinv(m)
    }
    fn shl(&self, n: u64) -> BigInt {
        self << n
    }
    fn shr(&self, n: u64) -> BigInt {
        self >> n
    }
    fn floor_sqrt(&self) -> BigInt {
        Roots::sqrt(self)
    }
    fn bits(&self) -> u64 {
        BigInt::bits(self)
    }
    fn parse(s: &str) -> Option<BigInt> {
        if !super::rational_malachite::is_decimal_integer(s) {
            return None;
        }
        BigInt::from_str(s).ok()
    }
}

impl RationalField for QNum {
    type Int = BigInt;

    fn to_int(&self, a: &BigRational) -> Option<BigInt> {
        a.is_integer().then(|| a.numer().clone())
    }
    fn from_int(&self, z: &BigInt) -> BigRational {
        BigRational::from_integer(z.clone())
    }
    fn sign(&self, a: &BigRational) -> Ordering {
        match a.numer().sign() {
            Sign::Minus => Ordering::Less,
            Sign::NoSign => Ordering::Equal,
            Sign::Plus => Ordering::Greater,
        }
    }
    fn cmp(&self, a: &BigRational, b: &BigRational) -> Ordering {
        a.cmp(b)
    }
    fn is_integer(&self, a: &BigRational) -> bool {
        a.is_integer()
    }
    fn to_rational(&self, a: &BigRational) -> Rational {
        // Interchange through the canonical decimal text keeps the two
        // backends' code paths unrelated.
        Rational::from_str(&a.to_string()).expect("num prints a valid rational")
    }
    fn from_rational(&self, q: &Rational) -> BigRational {
        BigRational::from_str(&q.to_string()).expect("malachite prints a valid rational")
    }
    fn to_f64(&self, a: &BigRational) -> f64 {
        a.to_f64().unwrap_or(f64::NAN)
    }
    fn numer_denom(&self, a: &BigRational) -> (BigRational, BigRational) {
        (BigRational::from_integer(a.numer().clone()), BigRational::from_integer(a.denom().clone()))
    }
    fn gcd_int(&self, a: &BigRational, b: &BigRational) -> BigRational {
        BigRational::from_integer(Integer::gcd(a.numer(), b.numer()))
    }
    fn lcm_int(&self, a: &BigRational, b: &BigRational) -> BigRational {
        BigRational::from_integer(a.numer().lcm(b.numer()))
    }
    fn backend_name(&self) -> &'static str {
        "num"
    }
}
