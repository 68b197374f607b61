//! Polynomials: sparse multivariate polynomials in a ring context with named
//! variables and a monomial order; division; printing and parsing;
//! rational functions.

pub mod div;
pub mod groebner;
pub mod mono;
pub mod mul;
mod ops;
pub mod print;
mod ring;

pub use mono::{Mono, Order, MAX_VARS};
pub use ring::{is_valid_var_name, Poly, PolyRing};
