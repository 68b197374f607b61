//! Big integers Z as the algorithms over Q need them, independent of the
//! bignum backend: the [`BigInteger`] trait.
//!
//! Each [`RationalField`](super::RationalField) names its integer type
//! ([`RationalField::Int`](super::RationalField::Int)): malachite's
//! `Integer` for [`QMal`](super::QMal), num's `BigInt` for
//! [`QNum`](super::QNum). The modular gcd, the Zassenhaus factoriser and
//! Hensel lifting are written once against this trait, so each backend
//! runs them on its own arithmetic and the two can check each other.
//!
//! Canonical form: a value is an integer, compared by value; the text is
//! the decimal numeral with a leading `-` for negatives (the same bytes on
//! every backend).

use std::cmp::Ordering;
use std::fmt::{Debug, Display};

/// An arbitrary-precision integer. Elements are plain values (no ring
/// object: Z is unique). Every operation is exact; the few with a
/// precondition (exact division, a positive modulus) say so and panic
/// only on a caller bug.
pub trait BigInteger: Clone + Debug + Display + Ord + Eq + Send + Sync + 'static {
    /// 0.
    fn zero() -> Self;
    /// 1.
    fn one() -> Self;
    /// The image of a machine integer.
    fn from_i64(n: i64) -> Self;
    /// The image of an unsigned machine integer.
    fn from_u64(n: u64) -> Self;
    /// The value if it fits an `i64`.
    fn to_i64(&self) -> Option<i64>;
    /// Whether the value is 0.
    fn is_zero(&self) -> bool;
    /// The sign: `Less`, `Equal` or `Greater` than zero.
    fn sign(&self) -> Ordering;
    /// Whether the value is negative.
    fn is_negative(&self) -> bool {
        self.sign() == Ordering::Less
    }
    /// `|a|`.
    fn abs(&self) -> Self;
    /// `-a`.
    fn neg(&self) -> Self;
    /// `a + b`.
    fn add(&self, b: &Self) -> Self;
    /// `a - b`.
    fn sub(&self, b: &Self) -> Self;
    /// `a * b`.
    fn mul(&self, b: &Self) -> Self;
    /// `a += b`.
    fn add_assign(&mut self, b: &Self);
    /// `a -= b`.
    fn sub_assign(&mut self, b: &Self);
    /// `a *= b`.
    fn mul_assign(&mut self, b: &Self);
    /// `a += b * c`, the inner step of every product.
    fn add_mul_assign(&mut self, b: &Self, c: &Self);
    /// `a -= b * c`, the inner step of every division.
    fn sub_mul_assign(&mut self, b: &Self, c: &Self);
    /// `a / b` for a nonzero `b` that divides `a` (a caller bug otherwise:
    /// the result is then unspecified).
    fn div_exact(&self, b: &Self) -> Self;
    /// Whether `b` divides `a` (`0` divides only `0`).
    fn divisible_by(&self, b: &Self) -> bool;
    /// `a mod m` in `[0, m)` for a positive `m`.
    fn modulo(&self, m: &Self) -> Self;
    /// The residue `a mod p` in `0..p` for a nonzero word `p`.
    fn mod_u64(&self, p: u64) -> u64;
    /// The nonnegative greatest common divisor (`gcd(0, 0) = 0`).
    fn gcd(&self, b: &Self) -> Self;
    /// `a⁻¹ mod m` in `[0, m)` for `m > 1`, or `None` when `a` is not a
    /// unit modulo `m`.
    fn mod_inverse(&self, m: &Self) -> Option<Self>;
    /// `a · 2^n`.
    fn shl(&self, n: u64) -> Self;
    /// `⌊a / 2^n⌋` for a nonnegative `a`.
    fn shr(&self, n: u64) -> Self;
    /// `⌊√a⌋` for a nonnegative `a`.
    fn floor_sqrt(&self) -> Self;
    /// The number of bits of `|a|` (0 for 0).
    fn bits(&self) -> u64;
    /// The value of a decimal numeral (optional leading `-`), or `None`.
    fn parse(s: &str) -> Option<Self>;
}
