//! Coefficient rings and fields in the ring-object style.
//!
//! A ring value (for example [`QMal`]) carries the operations; its elements
//! are plain data (`QMal.add(&a, &b)`). One generic polynomial type, one
//! generic matrix type and one generic number-field type then serve Q on
//! either bignum backend, Q(α), and polynomial rings themselves.
//!
//! **Invariant:** every element handed out by a ring is in that ring's
//! canonical form (rationals in lowest terms with positive denominator,
//! number-field elements reduced modulo the minimal polynomial, ...), so
//! that `==` on elements is equality in the ring.

mod bigint;
pub mod biquad;
pub mod dense;
mod numfield;
mod rational_malachite;
mod rational_num;
pub mod real;

pub use bigint::BigInteger;
pub use biquad::{square_split, Biquad};
pub use numfield::NumberField;
pub use rational_malachite::QMal;
pub use rational_num::QNum;
pub use real::RealAlg;

use crate::error::Result;
use malachite_q::Rational;
use std::cmp::Ordering;
use std::fmt::Debug;

/// A commutative ring with unity, given by a ring object whose methods act on
/// plain-data elements. Ring objects and elements own their data
/// (`'static`), so that an algorithm may pick a faster route for one
/// concrete field at run time (the Gröbner entry point sends Q to F4).
pub trait Ring: Clone + Debug + Send + Sync + 'static {
    /// The element type. `==` is equality in the ring (canonical forms).
    type Elem: Clone + Debug + PartialEq + Send + Sync + 'static;

    /// The additive identity.
    fn zero(&self) -> Self::Elem;
    /// The multiplicative identity.
    fn one(&self) -> Self::Elem;
    /// The image of a machine integer.
    fn from_i64(&self, n: i64) -> Self::Elem;
    /// The image of a 128-bit integer (the integer fast paths of polynomial
    /// multiplication accumulate in `i128`).
    fn from_i128(&self, n: i128) -> Self::Elem {
        if let Ok(small) = i64::try_from(n) {
            return self.from_i64(small);
        }
        // n = hi * 2^64 + lo with 0 <= lo < 2^64.
        let hi = (n >> 64) as i64;
        let lo = (n as u128 & u64::MAX as u128) as u64;
        let two32 = self.from_i64(1 << 32);
        let two64 = self.mul(&two32, &two32);
        let lo_hi = self.mul(&self.from_i64((lo >> 32) as i64), &two32);
        let lo_elem = self.add(&lo_hi, &self.from_i64((lo & 0xffff_ffff) as i64));
        self.add(&self.mul(&self.from_i64(hi), &two64), &lo_elem)
    }
    /// Whether `a` is zero.
    fn is_zero(&self, a: &Self::Elem) -> bool;
    /// Whether `a` is one.
    fn is_one(&self, a: &Self::Elem) -> bool {
        *a == self.one()
    }
    /// `a + b`.
    fn add(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem;
    /// `a - b`.
    fn sub(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem;
    /// `-a`.
    fn neg(&self, a: &Self::Elem) -> Self::Elem;
    /// `a * b`.
    fn mul(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem;
    /// `a += b`.
    fn add_assign(&self, a: &mut Self::Elem, b: &Self::Elem) {
        *a = self.add(a, b);
    }
    /// `acc += a * b`, the inner step of every product and determinant.
    fn mul_add_assign(&self, acc: &mut Self::Elem, a: &Self::Elem, b: &Self::Elem) {
        let p = self.mul(a, b);
        self.add_assign(acc, &p);
    }
    /// `a^e` by repeated squaring.
    fn pow(&self, a: &Self::Elem, mut e: u64) -> Self::Elem {
        let mut base = a.clone();
        let mut acc = self.one();
        while e > 0 {
            if e & 1 == 1 {
                acc = self.mul(&acc, &base);
            }
            e >>= 1;
            if e > 0 {
                base = self.mul(&base, &base);
            }
        }
        acc
    }
    /// Exact division: `Some(q)` with `q * b == a`, or `None` when `b` does
    /// not divide `a` (in particular when `b` is zero and `a` is not).
    /// Bareiss elimination over polynomial rings rests on this.
    fn exact_div(&self, a: &Self::Elem, b: &Self::Elem) -> Option<Self::Elem>;
    /// The element as a machine integer when it is one (the fast integer
    /// paths of multiplication use it); `None` otherwise or when unknown.
    fn to_small_int(&self, _a: &Self::Elem) -> Option<i64> {
        None
    }
    /// Canonical plain text of an element: same element, same bytes.
    fn fmt_elem(&self, a: &Self::Elem) -> String;
    /// LaTeX of an element.
    fn fmt_latex(&self, a: &Self::Elem) -> String;
    /// Whether the printed element is a single signed atom (an integer or a
    /// fraction) that needs no parentheses as a coefficient.
    fn is_atomic(&self, _a: &Self::Elem) -> bool {
        true
    }
    /// Whether the printed form of `a` starts with a minus sign, so that a
    /// printer can write `x - 2` instead of `x + -2`.
    fn is_negative_display(&self, _a: &Self::Elem) -> bool {
        false
    }
}

/// A field: a ring in which every nonzero element has an inverse, and into
/// which Q embeds (every field of tetrapair has characteristic zero).
pub trait Field: Ring {
    /// `1 / a`, or [`Error::DivisionByZero`](crate::error::Error::DivisionByZero).
    fn inv(&self, a: &Self::Elem) -> Result<Self::Elem>;
    /// `a / b`, or [`Error::DivisionByZero`](crate::error::Error::DivisionByZero).
    fn div(&self, a: &Self::Elem, b: &Self::Elem) -> Result<Self::Elem> {
        Ok(self.mul(a, &self.inv(b)?))
    }
    /// The image of a decimal integer literal (any number of digits, optional
    /// leading `-`), parsed natively by the backend; `None` if malformed.
    fn from_decimal_str(&self, digits: &str) -> Option<Self::Elem>;
    /// The image of `n / d`, or division by zero.
    fn from_ratio(&self, n: i64, d: i64) -> Result<Self::Elem> {
        self.div(&self.from_i64(n), &self.from_i64(d))
    }
}

/// A procedure generic over the backends of Q, to run on a field known
/// only as a [`Field`] when that field is Q ([`as_rational`]).
pub trait OnRational {
    /// What the procedure returns.
    type Out;
    /// Run with `Q`, the caller's field's own type.
    fn run<Q: RationalField>(self) -> Self::Out;
}

/// `Some(v.run::<Q>())` when `F` is Q on one of the backends ([`QMal`],
/// [`QNum`]), `None` for any other field: the run-time choice that lets a
/// generic algorithm take a route proved over Q only (the Gröbner entry
/// point's F4) without naming a backend.
pub fn as_rational<F: Field, V: OnRational>(v: V) -> Option<V::Out> {
    use std::any::TypeId;
    let id = TypeId::of::<F>();
    if id == TypeId::of::<QMal>() {
        Some(v.run::<QMal>())
    } else if id == TypeId::of::<QNum>() {
        Some(v.run::<QNum>())
    } else {
        None
    }
}

/// Whether `F` is Q on one of the backends (see [`as_rational`]).
pub fn is_rational<F: Field>() -> bool {
    struct Yes;
    impl OnRational for Yes {
        type Out = ();
        fn run<Q: RationalField>(self) {}
    }
    as_rational::<F, Yes>(Yes).is_some()
}

/// The rational numbers on some bignum backend: ordered, with exact sign,
/// and convertible to the lingua franca [`Rational`] (malachite) for
/// interchange (intervals, printing of witnesses). Computations stay inside
/// the backend; conversion is for interfaces only.
pub trait RationalField: Field {
    /// The backend's big integers Z ⊂ Q, on which the integer algorithms
    /// (modular gcd, Zassenhaus factorisation, Hensel lifting) run.
    type Int: BigInteger;
    /// The integer value of `a` when `a` is an integer, else `None`.
    fn to_int(&self, a: &Self::Elem) -> Option<Self::Int>;
    /// The integer `z` as an element of Q.
    fn from_int(&self, z: &Self::Int) -> Self::Elem;
    /// The sign of `a`.
    fn sign(&self, a: &Self::Elem) -> Ordering;
    /// Compare two rationals.
    fn cmp(&self, a: &Self::Elem, b: &Self::Elem) -> Ordering {
        self.sign(&self.sub(a, b))
    }
    /// Whether `a` is an integer.
    fn is_integer(&self, a: &Self::Elem) -> bool;
    /// The element as a malachite [`Rational`].
    fn to_rational(&self, a: &Self::Elem) -> Rational;
    /// The element with the value of a malachite [`Rational`].
    fn from_rational(&self, q: &Rational) -> Self::Elem;
    /// A floating-point approximation (for plots and cross-checks only).
    fn to_f64(&self, a: &Self::Elem) -> f64;
    /// Numerator and denominator (positive) of `a` as elements (integers).
    fn numer_denom(&self, a: &Self::Elem) -> (Self::Elem, Self::Elem);
    /// The greatest common divisor of two integers (elements that are
    /// integers), nonnegative; used for contents of polynomials.
    fn gcd_int(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem;
    /// The least common multiple of two positive integers.
    fn lcm_int(&self, a: &Self::Elem, b: &Self::Elem) -> Self::Elem;
    /// A short name of the backend, for reports (`malachite`, `num`).
    fn backend_name(&self) -> &'static str;
}
