//! Engine tests: fields, polynomials, gcd, factorisation, Gröbner bases, matrices.
//!
//! One test crate (one link of the library) with a module per area; shared
//! support lives in `tests/common`.

#[macro_use]
#[path = "../common/mod.rs"]
mod common;

mod backends;
mod biquad;
mod dense;
mod factor;
mod factor_cache;
mod factor_minors;
mod factor_real;
mod gcd;
mod groebner;
mod groebner_f4;
mod groebner_route;
mod matrix;
mod mono_order;
mod numfield;
mod parse;
mod poly_div;
mod poly_mul;
mod ratfun;
mod smoke;
