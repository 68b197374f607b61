//! Polynomials: sparse multivariate polynomials in a ring context with named
//! variables and a monomial order; division; printing and parsing;
//! rational functions.

pub mod algebraic;
pub(crate) mod budget;
/// The dense univariate polynomials of [`crate::field::dense`], where
/// number fields need them.
pub use crate::field::dense;
pub mod div;
pub mod factor;
pub mod gcd;
pub mod groebner;
pub mod mono;
pub mod mul;
mod ops;
pub mod parse;
pub mod print;
pub mod ratfun;
mod ring;
pub mod zp;

pub use mono::{Mono, Order, MAX_VARS};
pub use parse::{parse, parse_fraction_with, parse_ratfun, parse_ratfun_with, parse_with, ConstFn};
pub use ratfun::{Frac, RatFunc, RatFuncField};
pub use ring::{is_valid_var_name, Poly, PolyRing, ProductItem};
